/*
 * cmd_spectrum.c: `vibra spectrum SIGNAL`: averaged spectrum (Welch) or
 * spectrogram of one channel, with its scaling stated.
 *
 * The averaged spectrum streams the file through the reader in blocks, so a
 * recording of any length is processed in bounded memory; the spectrogram
 * loads the channel.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "signal_cli.h"
#include "signal_plot.h"
#include "vibra/write/signal_write.h"
#include "vibra/signal/spectrum.h"
#include "vibra/base/alloc.h"

static struct {
    const char *window, *nfft, *average, *scaling, *integrate, *format, *peaks;
    cli_plot_opts plot;
    double overlap, low_cut_hz, exp_count;
    int spectrogram;
} opt;

static const cli_option options[] = {
    CLI_SIGNAL_OPTIONS,
    {"window", CLI_STRING, &opt.window, "W", NULL,
     "hann (default), hamming, flattop, blackman-harris, kaiser:B, rect (periodic forms)"},
    {"nfft", CLI_STRING, &opt.nfft, "N", NULL,
     "segment length (default 4096, or the largest power of two a shorter record holds)"},
    {"overlap", CLI_DOUBLE, &opt.overlap, "F", NULL,
     "segment overlap fraction 0..0.95 (default 0.5)"},
    {"average", CLI_CHOICE, &opt.average, NULL, "linear|peak-hold|exponential",
     "averaging of segment power spectra (default linear)"},
    {"exp-count", CLI_DOUBLE, &opt.exp_count, "N", NULL,
     "exponential averaging: a new segment weighs 1/N (default 8)"},
    {"scaling", CLI_CHOICE, &opt.scaling, NULL, "peak|rms|psd|asd",
     "peak or RMS amplitude, PSD (unit^2/Hz) or ASD (default peak)"},
    {"integrate", CLI_CHOICE, &opt.integrate, NULL, "velocity|displacement",
     "integrate acceleration in the frequency domain"},
    {"low-cut", CLI_DOUBLE, &opt.low_cut_hz, "HZ", NULL,
     "integration: lines below this are zeroed (default 2 Hz)"},
    {"peaks", CLI_STRING, &opt.peaks, "N", NULL, "list the N largest peaks (JSON; default 10)"},
    {"spectrogram", CLI_FLAG, &opt.spectrogram, NULL, NULL,
     "short-time spectra per segment (CSV time_s,freq_hz,value)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
    CLI_PLOT_OPTIONS(opt.plot),
};

/* Axis label of a spectrum in unit: "amplitude, peak (m/s)", "PSD ((m/s^2)^2/Hz)". */
static void axis_label(vb_scaling sc, const char *unit, char *buf, size_t n)
{
    const vb_scaling_info *d = vb_scaling_describe(sc);
    snprintf(buf, n, d ? d->axis : "%s", unit);
}

static int build_opts(vb_spectrum_opts *so)
{
    vb_error err;
    vb_error_clear(&err);
    *so = vb_spectrum_opts_default();
    so->measure = 1;
    if (vb_window_parse(opt.window, &so->window, &err))
        return cli_fail(2, "spectrum: --window: %s", err.message);
    if (cli_parse_size("spectrum", "nfft", opt.nfft, &so->nfft)) return 2;
    so->overlap = opt.overlap;
    so->exp_count = opt.exp_count;
    if (vb_average_parse(opt.average, &so->average, &err))
        return cli_fail(2, "spectrum: --average: %s", err.message);
    if (vb_scaling_parse(opt.scaling, &so->scaling, &err))
        return cli_fail(2, "spectrum: --scaling: %s", err.message);
    if (!(opt.overlap >= 0 && opt.overlap <= 0.95))
        return cli_fail(2, "spectrum: --overlap must be in [0, 0.95], not %g", opt.overlap);
    if (!(opt.low_cut_hz > 0)) return cli_fail(2, "spectrum: --low-cut must be > 0");
    if (!(opt.exp_count >= 1)) return cli_fail(2, "spectrum: --exp-count must be >= 1");
    return 0;
}

static int write_spectrum(const char *path, const cli_stream *st, vb_spectrum *sp,
                          const vb_spectrum_opts *so)
{
    size_t npk = 10;
    if (cli_parse_size("spectrum", "peaks", opt.peaks, &npk)) return 2;
    vb_peak *pk = vb_calloc(npk, sizeof *pk);
    size_t found = 0;
    if (!pk) return cli_fail(1, "spectrum: out of memory");
    vb_spectrum_peaks(sp, &so->window, sp->df_hz, sp->fs_hz / 2, 0, npk, pk, &found);
    char unit[VB_SIGNAL_UNIT_MAX + 8];
    vb_unit_integrated(st->unit, sp->integrated, unit, sizeof unit);
    vb_spectrum_context c = {path,        st->channel, unit,  &so->window,
                             so->overlap, so->average, found, pk};
    vb_outfile of;
    int s = cli_output_open(&of);
    if (!s) {
        int w = strcmp(opt.format, "json") == 0 ? vb_spectrum_write_json(of.f, sp, &c)
                                                : vb_spectrum_write_csv(of.f, sp, &c);
        s = cli_output_close(&of, w);
    }
    if (!s && cli_plot_wanted(&opt.plot)) {
        char label[96], title[256];
        axis_label(sp->scaling, unit, label, sizeof label);
        snprintf(title, sizeof title, "%s: %s", path, st->channel);
        s = cli_plot_spectrum(&opt.plot, sp, title, label, pk, found);
    }
    free(pk);
    return s;
}

static int integrate_times(void)
{
    if (!opt.integrate) return 0;
    return strcmp(opt.integrate, "velocity") == 0 ? 1 : 2;
}

static int averaged(const char *path, const vb_spectrum_opts *so)
{
    cli_stream st;
    int s = cli_stream_open("spectrum", path, &st);
    if (s) return s;
    cli_sinks k = {NULL, 1.0, NULL, NULL, so, !opt.nfft};
    if (opt.integrate && cli_is_accel(st.unit, &k.plan_scale))
        snprintf(st.unit, sizeof st.unit, "m/s^2");
    else if (opt.integrate)
        cli_warn("spectrum: unit '%s' is not an acceleration; integrating anyway", st.unit);
    vb_error err;
    vb_error_clear(&err);
    vb_spectrum sp = {0};
    s = cli_stream_pump(&st, &k);
    if (!s && vb_spectrum_plan_result(k.plan, &sp, &err)) {
        vb_error_locate(&err, path, 0, 0, err.status == VB_EINVAL ? "nfft" : NULL);
        s = cli_report(&err);
    }
    if (!s && integrate_times() &&
        vb_spectrum_integrate(&sp, integrate_times(), opt.low_cut_hz, &err))
        s = cli_report(&err);
    if (!s) s = write_spectrum(path, &st, &sp, so);
    vb_spectrum_free(&sp);
    vb_spectrum_plan_free(k.plan);
    cli_stream_close(&st);
    return s;
}

static int spectrogram(const char *path, const vb_spectrum_opts *so)
{
    vb_signal *sig = NULL;
    int s = cli_load_channel("spectrum", path, &sig);
    if (s) return s;
    vb_error err;
    vb_error_clear(&err);
    vb_spectrogram g;
    if (vb_spectrogram_compute(sig->n_samples, sig->data, sig->fs_hz, so, &g, &err)) {
        vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    } else {
        vb_spectrum_context c = {path,        sig->names[0], sig->unit, &so->window,
                                 so->overlap, so->average,   0,         NULL};
        vb_outfile of;
        if (!(s = cli_output_open(&of)))
            s = cli_output_close(&of, vb_spectrogram_write_csv(of.f, &g, &c));
        if (!s && cli_plot_wanted(&opt.plot)) {
            char label[96], title[256];
            snprintf(label, sizeof label, "dB re 1 %s%s", sig->unit,
                     g.scaling == VB_SCALE_PSD ? "^2/Hz" : "");
            snprintf(title, sizeof title, "%s: %s", path, sig->names[0]);
            s = cli_plot_spectrogram(&opt.plot, &g, title, label);
        }
        vb_spectrogram_free(&g);
    }
    vb_signal_free(sig);
    return s;
}

static void reset(void)
{
    memset(&opt, 0, sizeof opt);
    cli_plot_reset(&opt.plot);
    opt.window = "hann";
    opt.average = "linear";
    opt.scaling = "peak";
    opt.format = "csv";
    opt.overlap = 0.5;
    opt.low_cut_hz = 2.0;
    opt.exp_count = 8;
    cli_signal_args_reset();
}

static int run(int argc, char **argv)
{
    reset();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_spectrum, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1)
        return cli_fail(2, "spectrum: give one SIGNAL file (see 'vibra spectrum --help')");
    vb_spectrum_opts so;
    if ((s = build_opts(&so))) return s;
    if ((s = cli_plot_check("spectrum", &opt.plot)) >= 0) return s;
    if (opt.spectrogram) {
        if (opt.integrate)
            return cli_fail(2, "spectrum: --integrate does not apply to --spectrogram");
        if (strcmp(opt.format, "json") == 0)
            return cli_fail(2, "spectrum: --spectrogram writes CSV only");
        return spectrogram(pos[0], &so);
    }
    return averaged(pos[0], &so);
}

const cli_command cmd_spectrum = {
    .name = "spectrum",
    .run = run,
    .summary = "averaged spectrum (Welch) or spectrogram of a signal, scaling stated",
    .usage = "SIGNAL [--fs F] [--channel C] [--window W] [--nfft N] [--overlap 0.5] "
             "[--average A] [--scaling S] [--integrate velocity|displacement] [--format csv|json]",
    .details = "One-sided spectra of periodic-windowed, mean-removed segments. peak/rms scale by\n"
               "the window's coherent gain (a sine of amplitude A reads A, or A/sqrt 2, at its\n"
               "line); psd/asd by its ENBW (sum of psd * df = mean square). The CSV starts with\n"
               "'#' lines stating the scaling; its value column names quantity and unit\n"
               "(amplitude_peak_m_s2, psd_m2_s4_per_hz, amplitude_rms_m_s after --integrate).\n"
               "Files: CSV/text, WAV and other libsndfile formats, MATLAB .mat, UFF 58/58b.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
