/*
 * cmd_oma.c: `vibra oma SIGNALS`: operational modal analysis of a
 * multi-channel response record (FDD, EFDD, SSI-cov; vibra/ident/oma.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "plotopt.h"
#include "record_args.h"
#include "signal_cli.h" /* cli_parse_size */
#include "vibra/ident/oma.h"
#include "vibra/io/signal_io.h"
#include "vibra/write/oma_write.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_oma.h"
#include "vibra/report/report_oma.h"
#endif

static struct {
    const char *method, *nfft, *band, *order_max, *channels, *fs, *format, *report, *modes;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    {"method", CLI_CHOICE, &opt.method, NULL, "fdd|efdd|ssi-cov",
     "frequency-domain decomposition, enhanced FDD (damping from the SDOF bell), or "
     "covariance-driven stochastic subspace identification (default efdd)"},
    {"nfft", CLI_STRING, &opt.nfft, "N", NULL,
     "FDD, EFDD: Welch segment length (default 2048, Hann window, 50 % overlap)"},
    {"band", CLI_STRING, &opt.band, "A:B", NULL, "analyse [A, B] Hz only (default 0 to Nyquist)"},
    {"order-max", CLI_STRING, &opt.order_max, "N", NULL,
     "SSI-cov: highest model order of the stabilisation diagram (default 40; orders 2, 4, ...)"},
    {"modes", CLI_STRING, &opt.modes, "N", NULL, "FDD, EFDD: keep the N highest peaks only"},
    {"channels", CLI_STRING, &opt.channels, "a,b,c", NULL,
     "use these channels (names or 1-based numbers; default all)"},
    {"fs", CLI_STRING, &opt.fs, "HZ", NULL, "sample rate (needed when the file gives none)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json",
     "output format (default table; json is the identified-modes file `vibra correlate` reads)"},
    CLI_PLOT_OPTIONS(opt.plot),
    {"report", CLI_STRING, &opt.report, "FILE.html", NULL,
     "write an HTML report (singular values or stabilisation diagram, modes, auto-MAC)"},
};

static int parse_opts(vb_oma_opts *o)
{
    *o = vb_oma_opts_default();
    vb_error err;
    vb_error_clear(&err);
    if (opt.method && vb_oma_method_parse(opt.method, &o->method, &err)) return cli_report(&err);
    int s;
    if ((s = cli_parse_size("oma", "nfft", opt.nfft, &o->nfft))) return s;
    if ((s = cli_parse_size("oma", "order-max", opt.order_max, &o->order_max))) return s;
    if ((s = cli_parse_size("oma", "modes", opt.modes, &o->n_modes_max))) return s;
    if (opt.order_max && o->order_max < o->order_min)
        return cli_fail(2, "oma: --order-max must be at least %zu, not '%s'", o->order_min,
                        opt.order_max);
    if (opt.band) {
        double v[3];
        size_t n = 0;
        if ((s = cli_parse_range("oma", "band", opt.band, v, &n))) return s;
        if (n != 2 || !(v[0] >= 0) || !(v[1] > v[0]))
            return cli_fail(2, "oma: --band takes A:B in Hz with 0 <= A < B, not '%s'", opt.band);
        o->band_lo_hz = v[0];
        o->band_hi_hz = v[1];
    }
    return 0;
}

/* The channels named in --channels (all without it) as a new signal. */
static int pick_channels(vb_signal *all, vb_signal **out)
{
    vb_error err;
    vb_error_clear(&err);
    if (!opt.channels) {
        *out = all;
        return 0;
    }
    size_t idx[256], n = 0;
    char buf[1024];
    if (strlen(opt.channels) >= sizeof buf)
        return cli_fail(2, "oma: --channels is too long");
    strcpy(buf, opt.channels);
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        if (n == 256) return cli_fail(2, "oma: --channels: at most 256 channels");
        if (vb_signal_find_channel(all, tok, &idx[n++], &err)) return cli_report(&err);
    }
    vb_signal *sig = NULL;
    if (vb_signal_create(all->n_samples, n, all->fs_hz, &sig, &err)) return cli_report(&err);
    for (size_t c = 0; c < n; c++) {
        memcpy(vb_signal_channel(sig, c), vb_signal_channel(all, idx[c]),
               all->n_samples * sizeof(double));
        if (vb_signal_set_name(sig, c, all->names[idx[c]], &err)) {
            vb_signal_free(sig);
            return cli_report(&err);
        }
    }
    memcpy(sig->unit, all->unit, sizeof sig->unit);
    vb_signal_free(all);
    *out = sig;
    return 0;
}

static int load(const char *path, vb_signal **sig)
{
    vb_signal_read_opts ro = vb_signal_read_opts_default();
    if (opt.fs) {
        char *end = NULL;
        ro.fs_hz = strtod(opt.fs, &end);
        if (end == opt.fs || *end || !(ro.fs_hz > 0) || !isfinite(ro.fs_hz))
            return cli_fail(2, "oma: --fs must be a finite number > 0, not '%s'", opt.fs);
    }
    vb_error err;
    vb_error_clear(&err);
    vb_signal *all = NULL;
    if (vb_signal_read(path, &ro, &all, &err)) return cli_report(&err);
    int s = pick_channels(all, sig);
    if (s && *sig != all) vb_signal_free(all);
    return s;
}

static int outputs(const char *path, const vb_signal *sig, const vb_oma_opts *o,
                   const vb_oma_result *r)
{
#ifdef VIBRA_HAVE_PLOT
    vb_error err;
    vb_error_clear(&err);
    if (cli_plot_wanted(&opt.plot)) {
        vb_figure *fig = NULL;
        int st = vb_plot_oma_figure(r, &fig, &err);
        if ((st = cli_plot_built("oma", &opt.plot, st, fig, &err))) return st;
    }
    if (opt.report) {
        vb_report *doc = NULL;
        int st = vb_report_create("Operational modal analysis", path, &doc, &err);
        if (!st) st = vb_report_oma(doc, sig, o, r, &err);
        if (!st) st = vb_report_write(doc, opt.report, &err);
        vb_report_free(doc);
        if (st) return cli_report(&err);
    }
    return 0;
#else
    (void)path, (void)sig, (void)o, (void)r;
    return opt.report ? cli_fail(2, "oma: --report needs vibra built with PLplot") : 0;
#endif
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.format = "table";
    cli_plot_reset(&opt.plot);
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_oma, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "oma: give one SIGNALS file (see 'vibra oma --help')");
    if ((s = cli_plot_check("oma", &opt.plot)) >= 0) return s;
    vb_oma_opts o;
    if ((s = parse_opts(&o))) return s;
    vb_signal *sig = NULL;
    if ((s = load(pos[0], &sig))) return s;
    vb_oma_result r;
    vb_error err;
    vb_error_clear(&err);
    if (vb_oma_identify(sig, &o, &r, &err)) {
        vb_error_locate(&err, pos[0], 0, 0, NULL);
        s = cli_report(&err);
        vb_signal_free(sig);
        return s;
    }
    s = outputs(pos[0], sig, &o, &r);
    if (!s) {
        int w = strcmp(opt.format, "json") == 0 ? vb_oma_write_json(stdout, sig, &o, &r)
                                                : vb_oma_write_table(stdout, sig, &o, &r);
        if (w == VB_ENOMEM)
            s = cli_fail(1, "oma: out of memory");
        else if (w)
            s = cli_write_failed("oma", w);
    }
    vb_oma_result_free(&r);
    vb_signal_free(sig);
    return s;
}

const cli_command cmd_oma = {
    .name = "oma",
    .run = run,
    .summary = "operational modal analysis: modes from response-only records (FDD, EFDD, SSI-cov)",
    .usage = "SIGNALS [--method fdd|efdd|ssi-cov] [--nfft N] [--band A:B] [--order-max N]\n"
             "       [--channels a,b,c] [--format table|json] [--plot F] [--report F.html]",
    .details = "Natural frequencies, damping ratios and mode shapes from the channels of one\n"
               "record (CSV with a time column or --fs, UFF 58, MAT) measured under broadband,\n"
               "stationary excitation. FDD picks peaks of the first singular value of the\n"
               "cross-spectral density matrix; EFDD adds damping from the SDOF bell's\n"
               "autocorrelation; SSI-cov fits state-space models of increasing order to the\n"
               "output correlations and keeps the poles its stabilisation diagram selects.\n"
               "Shapes are scaled to a largest component of 1 + 0i; see docs/oma.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
