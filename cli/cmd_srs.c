/*
 * cmd_srs.c: `vibra srs SIGNAL`: shock response spectrum of a pulse.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "plotopt.h"
#include "record_args.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_spectra.h"
#endif
#include "vibra/write/spectra_write.h"
#include "vibra/spectra/srs.h"
#include "vibra/base/alloc.h"

static struct {
    cli_record_args rec;
    double fs, q, damping, per_octave, pulse_end;
    const char *freqs, *peak, *quantity, *format;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    {"units", CLI_CHOICE, &opt.rec.units, NULL, "g|m/s2|gal",
     "units of the values in the file (default: as its header states)"},
    {"fs", CLI_DOUBLE, &opt.fs, "HZ", NULL, "sampling rate of a one-column file, Hz"},
    {"column", CLI_STRING, &opt.rec.column, "N|NAME", NULL,
     "value column after the time column of a text file, by number or header name (default 1)"},
    {"q", CLI_DOUBLE, &opt.q, "Q", NULL, "quality factor, zeta = 1/(2Q) (default 10)"},
    {"damping", CLI_DOUBLE, &opt.damping, "Z", NULL, "damping ratio instead of --q"},
    {"freqs", CLI_STRING, &opt.freqs, "F1:F2", NULL,
     "natural frequencies, Hz (default 10:10000, capped at fs/10)"},
    {"per-octave", CLI_DOUBLE, &opt.per_octave, "N", NULL, "frequencies per octave (default 12)"},
    {"peak", CLI_CHOICE, &opt.peak, NULL, "maximax|primary|residual|positive|negative",
     "which peak (default maximax)"},
    {"quantity", CLI_CHOICE, &opt.quantity, NULL,
     "absolute-acceleration|pseudo-velocity|relative-displacement",
     "response quantity (default absolute-acceleration)"},
    {"pulse-end", CLI_DOUBLE, &opt.pulse_end, "S", NULL,
     "end of the primary interval, s (default: the last sample)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
    CLI_PLOT_OPTIONS(opt.plot),
};

/* The pseudo-velocity spectrum of the chosen peak on tripartite paper. */
static int plot(const char *path, const vb_record *r, size_t nf, const double *f,
                const vb_srs_opts *so, vb_srs_peak peak)
{
#ifdef VIBRA_HAVE_PLOT
    vb_srs_opts o = *so;
    o.quantity = VB_SRS_PSEUDO_VEL;
    vb_srs srs;
    vb_error err;
    vb_error_clear(&err);
    if (vb_srs_solve(r->n, 1 / r->dt_s, r->accel_m_s2, nf, f, &o, &srs, &err))
        return cli_fail(vb_status_exit_code(err.status), "srs: %s", err.message);
    double *psv = vb_malloc(nf * sizeof *psv);
    if (!psv) {
        vb_srs_free(&srs);
        return cli_fail(1, "srs: out of memory");
    }
    for (size_t i = 0; i < nf; i++)
        psv[i] = vb_srs_value(&srs, peak, i);
    const char *base = strrchr(path, '/'), *label = vb_srs_peak_name(peak);
    char title[512];
    snprintf(title, sizeof title, "Shock response spectrum (Q = %.3g): %s", 1 / (2 * o.zeta),
             base ? base + 1 : path);
    const double *curves[1] = {psv};
    vb_tripartite t = {title, nf, f, 1, 1, curves, &label};
    vb_figure *fig = NULL;
    int st = vb_plot_tripartite_figure(&t, &fig, &err);
    int s = cli_plot_built("srs", &opt.plot, st, fig, &err);
    free(psv);
    vb_srs_free(&srs);
    return s;
#else
    (void)path, (void)r, (void)nf, (void)f, (void)so, (void)peak;
    return 0; /* cli_plot_check refused --plot already */
#endif
}

static int frequencies(double fs, double **f, size_t *n)
{
    double v[3] = {10, fmin(10000, fs / 10), 0};
    size_t k = 2;
    if (opt.freqs && cli_parse_range("srs", "freqs", opt.freqs, v, &k)) return 2;
    if (k != 2) return cli_fail(2, "srs: --freqs takes F1:F2");
    vb_error err;
    vb_error_clear(&err);
    if (vb_srs_freqs_octave(v[0], v[1], opt.per_octave, f, n, &err))
        return cli_fail(vb_status_exit_code(err.status), "srs: %s%s", err.message,
                        opt.freqs || err.status == VB_ENOMEM
                            ? ""
                            : " (the signal's fs/10 is below 10 Hz: give --freqs)");
    return 0;
}

static int solve(const char *path, const vb_record *r)
{
    double fs = 1 / r->dt_s, *f = NULL;
    size_t nf = 0;
    int s = frequencies(fs, &f, &nf);
    if (s) return s;
    vb_srs_opts o = vb_srs_opts_default();
    o.zeta = opt.damping >= 0 ? opt.damping : 1 / (2 * opt.q);
    o.pulse_end_s = opt.pulse_end;
    vb_srs_peak peak;
    vb_srs_peak_parse(opt.peak, &peak, NULL);
    vb_srs_quantity_parse(opt.quantity, &o.quantity, NULL);
    vb_srs srs;
    vb_error err;
    vb_error_clear(&err);
    if (vb_srs_solve(r->n, fs, r->accel_m_s2, nf, f, &o, &srs, &err)) {
        free(f);
        return cli_fail(vb_status_exit_code(err.status), "srs: %s", err.message);
    }
    if (srs.n_undersampled)
        cli_warn("srs: %zu frequencies above fs/10 = %g Hz (ISO 18431-4 asks fs >= 10 fn)",
                 srs.n_undersampled, fs / 10);
    if (cli_plot_wanted(&opt.plot) && (s = plot(path, r, nf, f, &o, peak))) {
        vb_srs_free(&srs);
        free(f);
        return s;
    }
    vb_record_info in = {path, r};
    int w = strcmp(opt.format, "json") == 0 ? vb_srs_write_json(stdout, &in, &srs, peak)
                                            : vb_srs_write_csv(stdout, &in, &srs, peak);
    vb_srs_free(&srs);
    free(f);
    return w ? cli_write_failed("srs", w) : 0;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    cli_record_args_reset(&opt.rec);
    opt.q = 10;
    opt.damping = -1;
    opt.per_octave = 12;
    opt.pulse_end = -1;
    opt.peak = "maximax";
    opt.quantity = "absolute-acceleration";
    opt.format = "csv";
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_srs, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if ((s = cli_plot_check("srs", &opt.plot)) >= 0) return s;
    if (npos != 1) return cli_fail(2, "srs: give one SIGNAL file (see 'vibra srs --help')");
    if (!(opt.q > 0.5)) return cli_fail(2, "srs: --q must be above 0.5 (zeta below 1)");
    if (opt.fs < 0 || (opt.fs > 0 && !(1 / opt.fs > 0)))
        return cli_fail(2, "srs: --fs must be positive");
    opt.rec.dt_s = opt.fs > 0 ? 1 / opt.fs : 0;
    vb_record r;
    if ((s = cli_load_record("srs", pos[0], &opt.rec, &r))) return s;
    s = solve(pos[0], &r);
    vb_record_free(&r);
    return s;
}

const cli_command cmd_srs = {
    .name = "srs",
    .run = run,
    .summary = "shock response spectrum of a base-acceleration pulse (ISO 18431-4)",
    .usage = "SIGNAL [--fs F] [--q 10 | --damping Z] [--freqs 10:10000 --per-octave 12] "
             "[--peak maximax|primary|residual|positive|negative] [--quantity ...]",
    .details = "Smallwood's ramp-invariant filter per natural frequency; the signal is\n"
               "followed by zeros for one natural period so residual peaks are seen.\n"
               "Primary peaks are those up to --pulse-end (default the last sample).\n"
               "The signal is read like a record (text/CSV with a time column, or one\n"
               "column with --fs) and converted to m/s2; pseudo-velocity is in m/s and\n"
               "relative displacement in m.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
