/*
 * cmd_analyze.c: `vibra analyze SIGNAL`: shaft orders, gear mesh, bearing
 * envelope lines and a list of findings with their evidence.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "signal_cli.h"
#include "signal_plot.h"
#include "vibra/diagnose.h"
#include "vibra/signal_write.h"

static struct {
    const char *rpm, *gear, *bearing, *geometry, *env_band, *nfft, *format;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    CLI_SIGNAL_OPTIONS,
    {"rpm", CLI_STRING, &opt.rpm, "R", NULL,
     "running speed in rpm (else estimated from the spectrum, and said so)"},
    {"gear-teeth", CLI_STRING, &opt.gear, "Z1,Z2", NULL,
     "teeth of the gear on the measured shaft and of its mate"},
    {"bearing", CLI_STRING, &opt.bearing, "BPFO=..,BPFI=..,BSF=..,FTF=..", NULL,
     "bearing defect frequencies as orders of shaft speed"},
    {"bearing-geometry", CLI_STRING, &opt.geometry, "n=..,d=..,D=..,angle=..", NULL,
     "rolling elements, element and pitch diameter (one unit), contact angle (deg)"},
    {"env-band", CLI_STRING, &opt.env_band, "LO-HI", NULL,
     "envelope band-pass in Hz (default: chosen by spectral kurtosis)"},
    {"nfft", CLI_STRING, &opt.nfft, "N", NULL, "spectrum segment length (default from the speed)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
    CLI_PLOT_OPTIONS(opt.plot),
};

static int parse_gear(vb_diagnose_opts *o)
{
    char *end = NULL;
    errno = 0;
    long z1 = strtol(opt.gear, &end, 10), z2 = 0;
    if (end != opt.gear && *end == ',') {
        const char *p = end + 1;
        z2 = strtol(p, &end, 10);
        if (end == p) z2 = -1;
    }
    if (*end || errno || z1 < 1 || z1 > 100000 || z2 < 0 || z2 > 100000)
        return cli_fail(2, "analyze: --gear-teeth needs Z1 or Z1,Z2 (positive integers), not '%s'",
                        opt.gear);
    o->gear_teeth[0] = (int)z1;
    o->gear_teeth[1] = (int)z2;
    return 0;
}

static int parse_bearing(vb_diagnose_opts *o)
{
    if (opt.bearing && opt.geometry)
        return cli_fail(2, "analyze: give --bearing or --bearing-geometry, not both");
    if (opt.bearing) {
        static const char *const keys[] = {"BPFO", "BPFI", "BSF", "FTF", NULL};
        double v[4] = {0};
        int seen[4] = {0};
        if (cli_parse_kv("analyze", "bearing", opt.bearing, keys, v, seen)) return 2;
        for (int i = 0; i < 4; i++)
            if (!seen[i] || !(v[i] > 0))
                return cli_fail(2, "analyze: --bearing needs %s > 0 (orders of shaft speed)",
                                keys[i]);
        o->bearing = (vb_bearing_orders){v[0], v[1], v[2], v[3]};
    } else if (opt.geometry) {
        static const char *const keys[] = {"n", "d", "D", "angle", NULL};
        double v[4] = {0};
        int seen[4] = {0};
        if (cli_parse_kv("analyze", "bearing-geometry", opt.geometry, keys, v, seen)) return 2;
        if (!seen[0] || !seen[1] || !seen[2] || v[0] != floor(v[0]))
            return cli_fail(2, "analyze: --bearing-geometry needs n (integer), d and D");
        vb_bearing_geometry g = {(int)v[0], v[1], v[2], v[3]};
        vb_error err;
        vb_error_clear(&err);
        if (vb_bearing_orders_from_geometry(&g, &o->bearing, &err))
            return cli_fail(2, "analyze: --bearing-geometry: %s", err.message);
    } else {
        return 0;
    }
    o->has_bearing = 1;
    return 0;
}

static int build(vb_diagnose_opts *o)
{
    *o = vb_diagnose_opts_default();
    if (opt.rpm) {
        char *end = NULL;
        double r = strtod(opt.rpm, &end);
        if (end == opt.rpm || *end || !isfinite(r) || !(r > 0))
            return cli_fail(2, "analyze: --rpm must be a number > 0, not '%s'", opt.rpm);
        o->shaft_hz = r / 60.0;
    }
    if (opt.gear && parse_gear(o)) return 2;
    if (parse_bearing(o)) return 2;
    if (opt.env_band && cli_parse_band("analyze", "env-band", opt.env_band, &o->envelope.f_lo_hz,
                                       &o->envelope.f_hi_hz))
        return 2;
    if (cli_parse_size("analyze", "nfft", opt.nfft, &o->nfft)) return 2;
    return 0;
}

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
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_analyze, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "analyze: give one SIGNAL file (see 'vibra analyze --help')");
    vb_diagnose_opts o;
    if ((s = build(&o))) return s;
    if ((s = cli_plot_check("analyze", &opt.plot)) >= 0) return s;
    vb_signal *sig = NULL;
    if ((s = cli_load_channel("analyze", pos[0], &sig))) return s;
    double k;
    if (!cli_is_accel(sig->unit, &k))
        s = cli_fail(2, "analyze: needs an acceleration (--unit m/s^2 or g), not '%s'", sig->unit);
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
