/*
 * cmd_hbm.c: `vibra hbm MODEL`: periodic responses of a nonlinear model by
 * harmonic balance, continued over the forcing frequency, with stability and
 * bifurcations (vibra/nonlinear/hbm.h), as CSV or JSON, and the
 * frequency-response curve with --plot.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "record_args.h"
#include "commands.h"
#include "load_args.h"
#include "plotopt.h"
#include "progress_line.h"
#include "signal_cli.h"
#include "vibra/nonlinear/hbm.h"
#include "vibra/write/hbm_write.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_hbm.h"
#endif

#define TWO_PI 6.283185307179586476925
/* Default range around the model's load frequency Ω_load. */
#define RANGE_LO 0.5
#define RANGE_HI 1.5

static struct {
    const char *harmonics, *omega, *freq_hz, *dof, *floquet, *subharmonic, *samples, *format;
    const char *plot_y, *mode;
    int backbone;
    double seed;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    {"harmonics", CLI_STRING, &opt.harmonics, "H", NULL,
     "harmonics of the base frequency in the expansion, >= 1 (default: vb_hbm_opts_default, "
     "docs/hbm.md)"},
    {"omega", CLI_STRING, &opt.omega, "A:B", NULL,
     "forcing frequency range in rad/s, from A to B (either direction; default 0.5 to 1.5 "
     "times the model's load frequency)"},
    {"freq-hz", CLI_STRING, &opt.freq_hz, "A:B", NULL, "the same range in Hz"},
    {"dof", CLI_STRING, &opt.dof, "D", NULL,
     "the DOF reported in the CSV and drawn (default: every DOF with mass; the first is drawn)"},
    {"floquet", CLI_CHOICE, &opt.floquet, NULL, "hill|monodromy|both|none",
     "stability by Hill's method (default), the monodromy matrix, both (cross-checked: the "
     "largest difference is reported) or none"},
    {"subharmonic", CLI_STRING, &opt.subharmonic, "N", NULL,
     "period-N responses on the Omega/N basis (the forcing is harmonic N; needs H >= N)"},
    {"seed", CLI_DOUBLE, &opt.seed, "AMP", NULL,
     "with --subharmonic: amplitude of the Omega/N motion the start is seeded with (default 1)"},
    {"samples", CLI_STRING, &opt.samples, "N", NULL,
     "time samples per period of the alternating frequency-time scheme (default: enough for "
     "the elements' polynomial degree, see docs/hbm.md)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json",
     "output format (default csv; both carry 17 significant digits)"},
    {"backbone", CLI_FLAG, &opt.backbone, NULL, NULL,
     "add the backbone curve (the free conservative vibration of --mode, damping and loads "
     "left out) up to the branch's largest amplitude: JSON backbone, drawn on --plot"},
    {"mode", CLI_STRING, &opt.mode, "R", NULL,
     "--backbone: the linear mode it grows from (default 1)"},
    {"plot-y", CLI_CHOICE, &opt.plot_y, NULL, "a1|max",
     "--plot: the first-harmonic amplitude (default) or the largest |x|"},
    CLI_PLOT_OPTIONS(opt.plot),
};

/* "A:B" into two finite numbers > 0 (cli_parse_range does the numbers).
 * Returns -1 or the exit status. */
static int parse_range(const char *name, const char *text, double scale, double *a, double *b)
{
    double v[3];
    size_t n = 0;
    if (!strchr(text, ':')) return cli_fail(2, "hbm: --%s: expected A:B, got '%s'", name, text);
    int st = cli_parse_range("hbm", name, text, v, &n);
    if (st) return st;
    if (n != 2) return cli_fail(2, "hbm: --%s: expected A:B, got '%s'", name, text);
    if (!(v[0] > 0) || !(v[1] > 0))
        return cli_fail(2, "hbm: --%s: frequencies must be > 0, got '%s'", name, text);
    if (v[0] == v[1]) return cli_fail(2, "hbm: --%s: empty range '%s'", name, text);
    *a = v[0] * scale;
    *b = v[1] * scale;
    return -1;
}

static int range(const vb_nl_system *nls, const char *path, double *a, double *b)
{
    if (opt.omega && opt.freq_hz) return cli_fail(2, "hbm: give --omega or --freq-hz, not both");
    if (opt.omega) return parse_range("omega", opt.omega, 1.0, a, b);
    if (opt.freq_hz) return parse_range("freq-hz", opt.freq_hz, TWO_PI, a, b);
    if (!(nls->omega > 0))
        return cli_fail(2,
                        "hbm: '%s': no harmonic or unbalance load to take the frequency from; "
                        "give --omega A:B",
                        path);
    *a = RANGE_LO * nls->omega;
    *b = RANGE_HI * nls->omega;
    return -1;
}

static int options_to_lib(vb_hbm_opts *o)
{
    if (opt.harmonics && cli_parse_size("hbm", "harmonics", opt.harmonics, &o->harmonics)) return 2;
    if (opt.subharmonic && cli_parse_size("hbm", "subharmonic", opt.subharmonic, &o->subharmonic))
        return 2;
    if (opt.samples && cli_parse_size("hbm", "samples", opt.samples, &o->samples)) return 2;
    if (o->subharmonic > o->harmonics)
        return cli_fail(2, "hbm: --subharmonic %zu needs --harmonics >= %zu", o->subharmonic,
                        o->subharmonic);
    static const struct {
        const char *name;
        vb_hbm_floquet f;
    } fl[] = {{"hill", VB_HBM_FLOQUET_HILL},
              {"monodromy", VB_HBM_FLOQUET_MONODROMY},
              {"both", VB_HBM_FLOQUET_BOTH},
              {"none", VB_HBM_FLOQUET_NONE}};
    for (size_t k = 0; k < sizeof fl / sizeof fl[0]; k++)
        if (opt.floquet && strcmp(opt.floquet, fl[k].name) == 0) o->floquet = fl[k].f;
    return 0;
}

/* Retained index of --dof, or -1 (all); -2 after an error message. */
static long reported_dof(const char *path, const vb_model *model, const vb_nl_system *nls)
{
    if (!opt.dof) return -1;
    long d = cli_find_dof("hbm", path, model, opt.dof);
    if (d < 0) return -2;
    for (size_t i = 0; i < nls->n; i++)
        if ((long)nls->sys.dof[i] == d) return (long)i;
    cli_fail(2, "hbm: '%s': DOF '%s' has no mass (it is condensed out)", path, opt.dof);
    return -2;
}

#define BACKBONE_POINTS 60
#define BACKBONE_FROM   0.005 /* first amplitude, of the branch's largest */

/* The backbone up to the branch's largest first-harmonic amplitude on the
 * reported DOF. Returns 0 or the exit status after the message. */
static int backbone(const char *path, vb_hbm *h, const vb_hbm_branch *b, long dof,
                    vb_hbm_backbone *bb)
{
    size_t mode = 1, d = dof >= 0 ? (size_t)dof : 0;
    if (opt.mode && cli_parse_size("hbm", "mode", opt.mode, &mode)) return 2;
    double amax = 0;
    for (size_t p = 0; p < b->n_points; p++)
        amax = fmax(amax, b->a1[p * b->n + d]);
    if (!(amax > 0)) return cli_fail(2, "hbm: --backbone: the branch has no amplitude on that DOF");
    vb_error err;
    vb_error_clear(&err);
    if (vb_hbm_backbone_solve(h, mode - 1, d, BACKBONE_FROM * amax, amax, BACKBONE_POINTS, bb,
                              &err)) {
        vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    return 0;
}

static int plot_branch(const vb_nl_system *nls, const vb_hbm_branch *b, const vb_hbm_backbone *bb,
                       long dof)
{
#ifdef VIBRA_HAVE_PLOT
    if (!cli_plot_wanted(&opt.plot)) return 0;
    vb_error err;
    vb_error_clear(&err);
    vb_hbm_plot_opts po = vb_hbm_plot_opts_default();
    po.dof = dof >= 0 ? (size_t)dof : 0;
    po.use_max = opt.plot_y && strcmp(opt.plot_y, "max") == 0;
    po.freq_hz = opt.freq_hz != NULL;
    double *x = NULL, *y = NULL;
    vb_series extra;
    if (bb && bb->n_points) {
        x = calloc(bb->n_points, sizeof *x);
        y = calloc(bb->n_points, sizeof *y);
        if (!x || !y) {
            free(x), free(y);
            return cli_fail(1, "hbm: out of memory");
        }
        for (size_t p = 0; p < bb->n_points; p++) {
            x[p] = po.freq_hz ? bb->omega_rad_s[p] / TWO_PI : bb->omega_rad_s[p];
            y[p] = po.use_max ? bb->xmax[p * bb->n + po.dof] : bb->a[p];
        }
        extra = (vb_series){.label = "backbone",
                            .n = bb->n_points,
                            .x = x,
                            .y = y,
                            .style = VB_SERIES_LINE,
                            .color = 6,
                            .dashed = 1};
        po.n_extra = 1;
        po.extra = &extra;
    }
    vb_figure *fig = NULL;
    int s = vb_plot_hbm_figure(nls, b, &po, &fig, &err);
    free(x), free(y);
    return cli_plot_built("hbm", &opt.plot, s, fig, &err);
#else
    (void)nls, (void)b, (void)bb, (void)dof;
    return 0;
#endif
}

static int write_branch(const vb_nl_system *nls, const vb_hbm_branch *b, const vb_hbm_backbone *bb,
                        long dof)
{
    if (strcmp(opt.format, "json") == 0) return vb_hbm_write_json_backbone(stdout, nls, b, bb);
    if (b->floquet == VB_HBM_FLOQUET_BOTH)
        printf("# floquet: Hill against monodromy, largest difference of max |multiplier| away "
               "from bifurcations: %.3g\n",
               b->max_mono_diff);
    int s = vb_hbm_write_csv(stdout, nls, b, dof);
    size_t i = dof >= 0 ? (size_t)dof : 0;
    for (size_t k = 0; k < b->n_bif && !s; k++)
        printf("# %s at omega_rad_s = %.10g, %s_a1 = %.10g\n", vb_hbm_bif_name(b->bif[k].type),
               b->bif[k].omega_rad_s, vb_nl_dof_name(nls, i), b->bif[k].a1[i]);
    return s;
}

static int solve(const char *path, const vb_model *model, const vb_nl_system *nls)
{
    vb_hbm_opts o = vb_hbm_opts_default();
    double a, b;
    int s;
    if ((s = options_to_lib(&o))) return s;
    cli_progress pl;
    o.progress = (vb_progress){cli_progress_cb, &pl};
    if ((s = range(nls, path, &a, &b)) >= 0) return s;
    s = 0;
    long dof = reported_dof(path, model, nls);
    if (dof == -2) return 2;
    vb_error err;
    vb_error_clear(&err);
    vb_hbm *h = NULL;
    if (vb_hbm_create(nls, &o, &h, &err)) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    double *X0 = NULL;
    vb_hbm_branch br;
    memset(&br, 0, sizeof br);
    if (o.subharmonic > 1) {
        X0 = calloc(vb_hbm_size(h), sizeof *X0);
        if (!X0)
            s = cli_fail(1, "hbm: out of memory");
        else if (vb_hbm_seed_subharmonic(h, a, dof >= 0 ? (size_t)dof : 0,
                                         isnan(opt.seed) ? 1.0 : opt.seed, X0, &err)) {
            vb_error_locate(&err, path, 0, 0, NULL);
            s = cli_report(&err);
        }
    }
    cli_progress_begin(&pl, "hbm", 0, "points"); /* on stderr (progress_line.h) */
    int bs = s ? s : vb_hbm_branch_solve_from(h, X0, a, b, &br, &err);
    cli_progress_end(&pl);
    if (!s && bs) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    }
    vb_hbm_backbone bb;
    memset(&bb, 0, sizeof bb);
    if (!s && opt.backbone) s = backbone(path, h, &br, dof, &bb);
    const vb_hbm_backbone *bbp = opt.backbone ? &bb : NULL;
    if (!s) s = plot_branch(nls, &br, bbp, dof);
    if (!s && (s = write_branch(nls, &br, bbp, dof))) s = cli_write_failed("hbm", s);
    vb_hbm_backbone_free(&bb);
    vb_hbm_branch_free(&br);
    free(X0);
    vb_hbm_free(h);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.format = "csv";
    opt.seed = NAN;
    cli_plot_reset(&opt.plot);
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_hbm, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "hbm: give one MODEL file (see 'vibra hbm --help')");
    if ((s = cli_plot_check("hbm", &opt.plot)) >= 0) return s;
    if (!isnan(opt.seed) && !(opt.seed > 0)) return cli_fail(2, "hbm: --seed must be > 0");
    vb_model *model = NULL;
    vb_loads loads;
    vb_nl_system *nls = NULL;
    if ((s = cli_load_nonlinear(pos[0], &model, &loads, &nls))) return s;
    s = solve(pos[0], model, nls);
    vb_nl_system_free(nls);
    vb_loads_free(&loads);
    vb_model_free(model);
    return s;
}

const cli_command cmd_hbm = {
    .name = "hbm",
    .run = run,
    .summary = "harmonic balance of a nonlinear model: frequency response with stability and "
               "bifurcations",
    .usage = "MODEL [--harmonics H] [--omega A:B | --freq-hz A:B] [--dof D] "
             "[--floquet hill|monodromy|both|none] [--subharmonic N [--seed AMP]] [--samples N] "
             "[--format csv|json] [--backbone [--mode R]] [--plot FILE] [--plot-y a1|max]",
    .details =
        "Multi-harmonic balance of the periodic response to the model's harmonic (and static)\n"
        "loads, the load's frequency being continued from A to B by pseudo-arclength\n"
        "continuation (folds pass). Nonlinear forces by alternating frequency-time on FFTW\n"
        "plans, analytic Jacobians. Stability by Hill's method or the monodromy matrix;\n"
        "folds, period doublings, symmetry-breaking and Neimark-Sacker bifurcations are\n"
        "located on the branch (CSV: '#' lines at the end; JSON: bifurcations).\n"
        "CSV columns omega_rad_s,freq_hz,<dof>_a1,<dof>_max,stable: a1 is the amplitude of\n"
        "the forcing harmonic, max the largest |x(t)|. See docs/hbm.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
