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

/* FRF CSV (first column freq_hz): magnitude from a *_mag column, or |re, im|. */
static int frf_magnitude(const vb_signal *sig, double **mag)
{
    size_t cm = sig->n_channels, cre = cm, cim = cm;
    for (size_t c = 1; c < sig->n_channels; c++) {
        const char *n = sig->names[c];
        size_t len = strlen(n);
        if (len >= 4 && strcmp(n + len - 4, "_mag") == 0 && cm == sig->n_channels) cm = c;
        if (len >= 3 && strcmp(n + len - 3, "_re") == 0) cre = c;
        if (len >= 3 && strcmp(n + len - 3, "_im") == 0) cim = c;
    }
    if (cm == sig->n_channels && (cre == cm || cim == cm)) cm = 1;
    *mag = vb_malloc(sig->n_samples * sizeof **mag);
    if (!*mag) return cli_fail(1, "damping: out of memory");
    for (size_t i = 0; i < sig->n_samples; i++)
        (*mag)[i] = cm < sig->n_channels
                        ? fabs(vb_signal_channel(sig, cm)[i])
                        : hypot(vb_signal_channel(sig, cre)[i], vb_signal_channel(sig, cim)[i]);
    return 0;
}

static int halfpower_frf(const char *path, vb_halfpower *hp, double lo, double hi)
{
    vb_signal_read_opts o;
    int s = cli_signal_read_opts("damping", &o);
    if (s) return s;
    o.fs_hz = 1; /* rows are frequencies, not samples */
    o.channel = NULL;
    vb_error err;
    vb_error_clear(&err);
    vb_signal *sig = NULL;
    if (vb_signal_read(path, &o, &sig, &err)) return cli_report(&err);
    double *mag = NULL;
    if (sig->n_channels < 2)
        s = cli_fail(2, "damping: '%s': an FRF file needs freq_hz and a magnitude", path);
    if (!s) s = frf_magnitude(sig, &mag);
    if (!s && vb_damping_halfpower(sig->n_samples, sig->data, mag, lo, hi, hp, &err)) {
        vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    }
    free(mag);
    vb_signal_free(sig);
    return s;
}

static int is_frf_file(const char *path)
{
    vb_signal_read_opts o = vb_signal_read_opts_default();
    o.fs_hz = 1;
    vb_signal_reader *r = NULL;
    if (vb_signal_reader_open(path, &o, &r, NULL)) return 0;
    const char *n = vb_signal_reader_name(r, 0);
    int yes = strcmp(n, "freq_hz") == 0 || strcmp(n, "freq") == 0 || strcmp(n, "f_hz") == 0;
    vb_signal_reader_close(r);
    return yes;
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
    if (strcmp(opt.method, "halfpower") == 0 && is_frf_file(path)) {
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
               "cycle-by-cycle decrements. halfpower: on an FRF CSV (first column freq_hz, as\n"
               "`vibra frf-estimate` writes) or on sqrt(PSD) of a response to broadband input;\n"
               "zeta from the half-power points, exact for a viscous SDOF receptance. fit:\n"
               "least-squares linear prediction of one damped sinusoid (Prony).",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
