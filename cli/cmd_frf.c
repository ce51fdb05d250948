/*
 * cmd_frf.c: `vibra frf MODEL --input DOF --output DOF`: frequency response functions.
 */
#include <math.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "load_args.h"
#include "vibra/response/frf.h"
#include "vibra/write/response_write.h"
#include "plotopt.h"
#include "frf_sparse_cli.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_response.h"
#endif

static struct {
    const char *input, *output, *quantity, *method, *format, *write;
    double from_hz, to_hz, points;
    int log, peaks, no_refine, nyquist;
    int sparse, dense; /* the large-model path (frf_sparse_cli.c) */
    double modal_cutoff; /* sparse --method modal: modes below this multiple of --to-hz */
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    {"input", CLI_STRING, &opt.input, "DOF", NULL,
     "DOF where the force acts (not needed for base transmissibility)"},
    {"output", CLI_STRING, &opt.output, "DOF", NULL,
     "DOF whose response is measured (not needed for force-transmissibility)"},
    {"quantity", CLI_CHOICE, &opt.quantity, NULL,
     "receptance|mobility|accelerance|transmissibility|relative-transmissibility|force-"
     "transmissibility",
     "what H is (default receptance); transmissibility: absolute motion over base motion"},
    {"from-hz", CLI_DOUBLE, &opt.from_hz, "A", NULL, "start frequency, Hz (default 0)"},
    {"to-hz", CLI_DOUBLE, &opt.to_hz, "B", NULL,
     "end frequency, Hz (default twice the highest natural frequency)"},
    {"points", CLI_DOUBLE, &opt.points, "N", NULL, "grid points before refinement (default 1000)"},
    {"log", CLI_FLAG, &opt.log, NULL, NULL, "logarithmic grid (needs --from-hz > 0)"},
    {"method", CLI_CHOICE, &opt.method, NULL, "direct|modal",
     "complex solve per frequency, or modal superposition (default direct)"},
    {"peaks", CLI_FLAG, &opt.peaks, NULL, NULL,
     "list the resonances (frequency, amplitude, phase, Q and zeta from the half-power points)"},
    {"no-refine", CLI_FLAG, &opt.no_refine, NULL, NULL,
     "keep the plain grid (no resonance refinement, no peaks)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
    {"write", CLI_STRING, &opt.write, "FILE", NULL, "write to FILE instead of standard output"},
    CLI_PLOT_OPTIONS(opt.plot),
    {"nyquist", CLI_FLAG, &opt.nyquist, NULL, NULL,
     "with --plot: the Nyquist plot instead of the Bode plot (magnitude over phase)"},
    {"sparse", CLI_FLAG, &opt.sparse, NULL, NULL,
     "sparse direct solves (--method modal: modes below 2 f_top plus residual flexibility), "
     "for large models (automatic above 2000 DOFs; needs --to-hz; no refinement or peaks; "
     "see docs/frf.md)"},
    {"dense", CLI_FLAG, &opt.dense, NULL, NULL, "use the dense path whatever the size"},
    {"modal-cutoff", CLI_DOUBLE, &opt.modal_cutoff, "X", NULL,
     "sparse --method modal: sum the modes below X times --to-hz (default 2, > 1)"},
};

/* The large-model path, when --sparse or the model's size asks for it. */
static int sparse_hook(const char *path, int *handled)
{
    cli_frf_sparse_args a = {.sparse = opt.sparse,
                             .dense = opt.dense,
                             .input = opt.input,
                             .output = opt.output,
                             .quantity = opt.quantity,
                             .method = opt.method,
                             .format = opt.format,
                             .write = opt.write,
                             .from_hz = opt.from_hz,
                             .modal_cutoff = opt.modal_cutoff,
                             .to_hz = opt.to_hz,
                             .points = opt.points,
                             .log = opt.log,
                             .peaks = opt.peaks,
                             .plot = cli_plot_wanted(&opt.plot)};
    return cli_frf_sparse_run(path, &a, handled);
}

static int build_opts(vb_frf_opts *o)
{
    *o = vb_frf_opts_default();
    vb_error err;
    if (vb_frf_quantity_parse(opt.quantity, &o->quantity, &err))
        return cli_fail(2, "frf: --quantity: %s", err.message);
    if (vb_frf_method_parse(opt.method, &o->method, &err))
        return cli_fail(2, "frf: --method: %s", err.message);
    o->from_hz = opt.from_hz;
    o->to_hz = opt.to_hz;
    o->log_spacing = opt.log;
    o->refine = !opt.no_refine;
    if (!(opt.points >= 2 && opt.points <= 1e8 && opt.points == floor(opt.points)))
        return cli_fail(2, "frf: --points must be a whole number >= 2");
    o->points = (size_t)opt.points;
    if (opt.to_hz != 0 && !(opt.from_hz < opt.to_hz))
        return cli_fail(2, "frf: the range needs --from-hz < --to-hz (got %g and %g)", opt.from_hz,
                        opt.to_hz);
    if (opt.from_hz < 0) return cli_fail(2, "frf: --from-hz must be >= 0");
    return -1;
}

/* Input and output DOF indices as the quantity needs them. */
static int resolve(const char *path, const vb_model *model, vb_frf_quantity q, long *in, long *out)
{
    int base = q == VB_FRF_TRANSMISSIBILITY || q == VB_FRF_RELATIVE_TRANSMISSIBILITY;
    *in = *out = -1;
    if (!base && !opt.input) return cli_fail(2, "frf: give --input DOF");
    if (q != VB_FRF_FORCE_TRANSMISSIBILITY && !opt.output)
        return cli_fail(2, "frf: give --output DOF");
    if (!base && (*in = cli_find_dof("frf", path, model, opt.input)) < 0) return 2;
    if (q == VB_FRF_FORCE_TRANSMISSIBILITY && !opt.output)
        *out = *in;
    else if ((*out = cli_find_dof("frf", path, model, opt.output)) < 0)
        return 2;
    if (base && opt.input) cli_warn("frf: --input is ignored for base excitation");
    return -1;
}

/* Why f has no peaks (NULL when it has some). */
static const char *peaks_note(const vb_system *sys, const vb_frf *f, const vb_frf_opts *fo)
{
    if (f->n_peaks) return NULL;
    if (!fo->refine) return "--no-refine skips the resonance search";
    if (!sys->has_damping && sys->loss_factor == 0)
        return "the model is undamped, so every resonance is infinite and has no peak value, Q "
               "or zeta; add dampers or a damping model (damping: modal, rayleigh or "
               "loss_factor)";
    return "no resonance lies in the frequency range";
}

static int write(const vb_frf *f, const vb_frf_labels *l)
{
    vb_outfile o;
    int s = cli_file_open(&o, opt.write);
    if (s) return s;
    if (strcmp(opt.format, "json") == 0)
        s = vb_frf_write_json(o.f, f, l);
    else if (opt.peaks)
        s = vb_frf_write_peaks_csv(o.f, f, l);
    else
        s = vb_frf_write_csv(o.f, f, l);
    if (s) s = cli_write_failed("frf", s);
    return cli_file_close(&o, s);
}

/* The --plot figure (Bode, or Nyquist), titled "quantity, input -> output". */
static int plot(const vb_frf *f, const vb_frf_labels *l)
{
#ifdef VIBRA_HAVE_PLOT
    char title[256];
    snprintf(title, sizeof title, "%s, %s -> %s", vb_frf_quantity_name(f->quantity),
             l->input ? l->input : "ground motion", l->output ? l->output : "ground");
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int st = vb_plot_frf_figure(f, title, opt.nyquist, &fig, &err);
    return cli_plot_built("frf", &opt.plot, st, fig, &err);
#else
    (void)f, (void)l;
    return 0; /* cli_plot_check refused --plot already */
#endif
}

static int check_plot_option(void)
{
    if (opt.nyquist && !cli_plot_wanted(&opt.plot))
        return cli_fail(2, "frf: --nyquist needs --plot FILE");
    return cli_plot_check("frf", &opt.plot);
}

static void defaults(void)
{
    memset(&opt, 0, sizeof opt);
    opt.quantity = "receptance";
    opt.method = "direct";
    opt.format = "csv";
    opt.points = 1000;
    opt.modal_cutoff = 2.0;
}

static int run(int argc, char **argv)
{
    defaults();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_frf, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "frf: give one MODEL file (see 'vibra frf --help')");
    vb_frf_opts fo;
    if ((s = build_opts(&fo)) >= 0 || (s = check_plot_option()) >= 0) return s;
    int handled = 0;
    if ((s = sparse_hook(pos[0], &handled)) || handled) return s;
    vb_model *model = NULL;
    vb_system sys;
    if ((s = cli_load_system(pos[0], &model, &sys))) return s;
    long in, out;
    s = resolve(pos[0], model, fo.quantity, &in, &out);
    vb_frf f;
    vb_error err;
    vb_error_clear(&err);
    if (s < 0 && vb_frf_solve(&sys, in, out, &fo, &f, &err)) {
        s = cli_report(&err);
    } else if (s < 0) {
        if (fo.method == VB_FRF_MODAL && !f.modal_exact)
            cli_warn("frf: the damping is not classical; modal superposition keeps only the "
                     "diagonal of Phi'C Phi (use --method direct for the exact FRF)");
        vb_frf_labels l = {in >= 0 ? model->dofs[in].name : NULL,
                           fo.quantity == VB_FRF_FORCE_TRANSMISSIBILITY ? NULL
                                                                        : model->dofs[out].name,
                           vb_frf_method_name(fo.method), NULL};
        l.peaks_note = peaks_note(&sys, &f, &fo);
        if (l.peaks_note && opt.peaks) cli_warn("frf: no peaks: %s", l.peaks_note);
        s = write(&f, &l);
        if (s == 0 && cli_plot_wanted(&opt.plot)) s = plot(&f, &l);
        vb_frf_free(&f);
    }
    vb_system_free(&sys);
    vb_model_free(model);
    return s < 0 ? 0 : s;
}

const cli_command cmd_frf = {
    .name = "frf",
    .run = run,
    .summary = "frequency response: receptance, mobility, accelerance, transmissibility",
    .usage = "MODEL --input DOF --output DOF [--quantity Q] [--from-hz A --to-hz B --points N "
             "--log] [--method direct|modal] [--peaks] [--format csv|json] [--write FILE] "
             "[--plot F [--nyquist]] [--plot-data F.csv] [--sparse | --dense]",
    .details = "H(w) = output/input from the dynamic stiffness K(1 + i eta) + i w C - w^2 M\n"
               "(eta: damping.loss_factor). The grid is refined around every resonance so the\n"
               "tabulated peak is the true maximum; --peaks lists each with Q and zeta from\n"
               "the half-power bandwidth. CSV columns freq_hz,re,im,abs,phase_deg; the unit\n"
               "of abs is in the header comment. Transmissibility is for base motion along\n"
               "every translational DOF; force-transmissibility is the force put on the\n"
               "ground per unit force at --input.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
