/*
 * cmd_damping.c: `vibra damping SIGNAL --method logdec|halfpower|fit`:
 * damping ratio and natural frequency from a free decay, a resonance in a
 * spectrum, or a measured FRF (the CSV `vibra frf-estimate` writes).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "signal_cli.h"
#include "vibra/signal/damping_id.h"
#include "vibra/io/freq_table.h"
#include "vibra/write/signal_write.h"
#include "vibra/base/alloc.h"

static struct {
    const char *method, *format, *band, *skip;
    double min_ratio;
} opt;

static const cli_option options[] = {
    CLI_SIGNAL_OPTIONS,
    {"method", CLI_CHOICE, &opt.method, NULL, "logdec|halfpower|fit",
     "log decrement of a free decay, half-power bandwidth, damped-sinusoid fit"},
    {"band", CLI_STRING, &opt.band, "LO-HI", NULL, "halfpower: look for the peak in LO-HI Hz"},
    {"min-ratio", CLI_DOUBLE, &opt.min_ratio, "R", NULL,
     "logdec: use peaks down to R x the first (default 0.01)"},
    {"skip", CLI_STRING, &opt.skip, "N", NULL, "logdec: skip the first N peaks"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
};

/* Half-power on a frequency table (vibra frf, frf-estimate, spectrum): the
 * magnitude column as vb_freq_table_read picks it (|H|, never re). */
static int halfpower_frf(const char *path, vb_halfpower *hp, double lo, double hi)
{
    vb_error err;
    vb_error_clear(&err);
    vb_freq_table t;
    if (vb_freq_table_read(path, cli_sig.channel, &t, &err)) return cli_report(&err);
    int s = 0;
    if (vb_damping_halfpower(t.n, t.freq_hz, t.magnitude, lo, hi, hp, &err)) {
        vb_error_locate(&err, path, 0, 0, t.source);
        s = cli_report(&err);
    }
    vb_freq_table_free(&t);
    return s;
}

/* Half-power on sqrt(PSD) of a response to broadband excitation. */
static int halfpower_signal(const vb_signal *sig, vb_halfpower *hp, double lo, double hi)
{
    vb_spectrum_opts so = vb_spectrum_opts_default();
    so.nfft = 16384;
    while (so.nfft > sig->n_samples / 4 && so.nfft > 256)
        so.nfft /= 2;
    vb_spectrum psd;
    vb_error err;
    vb_error_clear(&err);
    if (vb_spectrum_compute(sig->n_samples, sig->data, sig->fs_hz, &so, &psd, &err))
        return cli_report(&err);
    for (size_t k = 0; k < psd.n_bins; k++)
        psd.value[k] = sqrt(psd.value[k]);
    int s = vb_damping_halfpower(psd.n_bins, psd.freq_hz, psd.value, lo, hi, hp, &err)
                ? cli_report(&err)
                : 0;
    vb_spectrum_free(&psd);
    return s;
}

static int run_method(const char *path, vb_logdec *ld, vb_halfpower *hp, vb_decay_fit *fit,
                      int *which)
{
    double lo = 0, hi = 0;
    if (opt.band && cli_parse_band("damping", "band", opt.band, &lo, &hi)) return 2;
    if (strcmp(opt.method, "halfpower") == 0 && vb_freq_table_detect(path)) {
        *which = 1;
        return halfpower_frf(path, hp, lo, hi);
    }
    vb_signal *sig = NULL;
    int s = cli_load_channel("damping", path, &sig);
    if (s) return s;
    vb_error err;
    vb_error_clear(&err);
    if (strcmp(opt.method, "logdec") == 0) {
        vb_logdec_opts lo_opts = vb_logdec_opts_default();
        lo_opts.min_ratio = opt.min_ratio;
        s = cli_parse_size("damping", "skip", opt.skip, &lo_opts.skip);
        if (!s && vb_damping_logdec(sig->n_samples, sig->data, sig->fs_hz, &lo_opts, ld, &err))
            s = 1;
        *which = 0;
    } else if (strcmp(opt.method, "halfpower") == 0) {
        *which = 1;
        s = halfpower_signal(sig, hp, lo, hi);
    } else {
        *which = 2;
        if (vb_damping_fit(sig->n_samples, sig->data, sig->fs_hz, fit, &err)) s = 1;
    }
    if (s == 1) {
        vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    }
    vb_signal_free(sig);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.format = "table";
    opt.min_ratio = 0.01;
    cli_signal_args_reset();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_damping, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "damping: give one SIGNAL file (see 'vibra damping --help')");
    if (!opt.method) return cli_fail(2, "damping: give --method logdec|halfpower|fit");
    if (!(opt.min_ratio > 0 && opt.min_ratio < 1))
        return cli_fail(2, "damping: --min-ratio must be in (0, 1)");
    vb_logdec ld;
    vb_halfpower hp;
    vb_decay_fit fit;
    int which = 0;
    if ((s = run_method(pos[0], &ld, &hp, &fit, &which))) return s;
    vb_outfile of;
    if ((s = cli_output_open(&of))) return s;
    return cli_output_close(&of, vb_damping_write(of.f, strcmp(opt.format, "json") == 0, pos[0],
                                                  which == 0 ? &ld : NULL, which == 1 ? &hp : NULL,
                                                  which == 2 ? &fit : NULL));
}

const cli_command cmd_damping = {
    .name = "damping",
    .run = run,
    .summary = "damping ratio from a free decay, a resonance or a measured FRF",
    .usage = "SIGNAL --method logdec|halfpower|fit [--fs F] [--channel C] [--band LO-HI] "
             "[--format table|json]",
    .details = "logdec: successive positive peaks of a free decay, zeta from the least-squares\n"
               "slope of ln(peak) per cycle (and the n-cycle formula), with the spread of the\n"
               "cycle-by-cycle decrements. halfpower: on a frequency table (first column\n"
               "freq_hz: the CSV of vibra frf, frf-estimate or spectrum; the magnitude is |H|\n"
               "from abs, *_mag or re/im, or the spectrum column, or --channel) or on\n"
               "sqrt(PSD) of a response to broadband input;\n"
               "zeta from the half-power points, exact for a viscous SDOF receptance. fit:\n"
               "least-squares linear prediction of one damped sinusoid (Prony).",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
