/*
 * cmd_analyze.c: `vibra analyze SIGNAL`: shaft orders, gear mesh, bearing
 * envelope lines and a list of findings with their evidence.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "machine_args.h"
#include "signal_cli.h"
#include "signal_plot.h"
#include "vibra/signal/diagnose.h"
#include "vibra/write/signal_write.h"

static struct {
    const char *format;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    CLI_SIGNAL_OPTIONS,
    CLI_MACHINE_OPTIONS,
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
    CLI_PLOT_OPTIONS(opt.plot),
};

static int analyze(const char *path, const vb_signal *sig, const vb_diagnose_opts *o)
{
    vb_diagnosis d;
    vb_error err;
    vb_error_clear(&err);
    if (vb_diagnose(sig->n_samples, sig->data, sig->fs_hz, o, &d, &err)) {
        vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    vb_diagnosis_context c = {path, sig->names[0], o->has_bearing, o->bearing};
    vb_outfile of;
    int s = cli_output_open(&of);
    if (!s)
        s = cli_output_close(&of, strcmp(opt.format, "json") == 0
                                      ? vb_diagnosis_write_json(of.f, &d, &c)
                                      : vb_diagnosis_write_table(of.f, &d, &c));
    if (!s && cli_plot_wanted(&opt.plot)) {
        char title[256];
        snprintf(title, sizeof title, "%s: %s at %.5g rpm%s", path, sig->names[0], 60 * d.shaft_hz,
                 d.shaft_estimated ? " (estimated)" : "");
        s = cli_plot_diagnosis(&opt.plot, &d, title);
    }
    if (!s && d.shaft_estimated)
        cli_warn("analyze: running speed %.5g rpm is an estimate (give --rpm)", 60 * d.shaft_hz);
    vb_diagnosis_free(&d);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    cli_plot_reset(&opt.plot);
    opt.format = "table";
    cli_signal_args_reset();
    cli_machine_args_reset();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_analyze, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "analyze: give one SIGNAL file (see 'vibra analyze --help')");
    vb_diagnose_opts o;
    if ((s = cli_machine_opts("analyze", &o))) return s;
    if ((s = cli_plot_check("analyze", &opt.plot)) >= 0) return s;
    vb_signal *sig = NULL;
    if ((s = cli_load_channel("analyze", pos[0], &sig))) return s;
    double k;
    if (!cli_is_accel(sig->unit, &k))
        s = cli_fail(2,
                     "analyze: '%s' channel '%s' is in %s: the diagnosis needs an acceleration "
                     "(m/s^2, g; set with --unit)",
                     pos[0], sig->names[0], sig->unit);
    cli_accel_to_si(sig);
    if (!s) s = analyze(pos[0], sig, &o);
    vb_signal_free(sig);
    return s;
}

const cli_command cmd_analyze = {
    .name = "analyze",
    .run = run,
    .summary = "fault diagnosis: orders, gear mesh, bearing envelope lines, findings",
    .usage =
        "SIGNAL [--fs F] [--channel C] [--rpm R] [--gear-teeth Z1,Z2] "
        "[--bearing BPFO=..,BPFI=..,BSF=..,FTF=.. | --bearing-geometry n=..,d=..,D=..,angle=..] "
        "[--format table|json]",
    .details =
        "Velocity spectrum (mm/s rms) lines at 0.5x, 1x, 2x, 3x; gear mesh GMF = Z1 x shaft\n"
        "with harmonics and +-1x sidebands; with bearing data, the Hilbert envelope\n"
        "spectrum of a band (--env-band, or the one of largest spectral kurtosis) with\n"
        "lines at BPFO, BPFI (+-1x), BSF, FTF and harmonics. A line counts when it\n"
        "stands 4x above the median floor around it. Findings name the fault (unbalance,\n"
        "misalignment, looseness, gear mesh, outer race, inner race, ball, cage) with the\n"
        "line that supports it. Input acceleration in m/s^2 or g (--unit g).",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
