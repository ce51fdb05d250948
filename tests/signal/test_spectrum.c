/*
 * test_spectrum.c: Welch spectra, scaling, integration, peaks and
 * spectrograms against closed forms and properties (windows: test_window.c).
 *
 * References (tests/data/README.md): Parseval's theorem; the PSD of white
 * noise of variance s^2 is 2 s^2 / fs.
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/signal/spectrum.h"

#define PI 3.14159265358979323846

static double *sine(size_t n, double fs, double f, double a, double phase)
{
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = a * sin(2 * PI * f * (double)i / fs + phase);
    return x;
}

/* A sine of amplitude A reads A (peak scaling) with the flat-top window at any
 * offset from a bin centre. scipy's flat-top has its worst scallop loss at half
 * a bin, 0.1125 % (|W(0.5)|/W(0) = 0.998875, computed from the coefficients),
 * so the highest bin is within 0.12 % and the interpolated peak within 0.1 %. */
Test(spectrum, flattop_reads_sine_amplitude_within_0p1_percent)
{
    const double fs = 2000, A = 2.385;
    const size_t n = 32768;
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.window.kind = VB_WINDOW_FLATTOP;
    o.scaling = VB_SCALE_PEAK;
    o.nfft = 2048;
    for (int j = 0; j < 5; j++) {
        double f = (200.0 + 0.125 * j) * fs / (double)o.nfft;
        double *x = sine(n, fs, f, A, 0.3);
        vb_spectrum s;
        cr_assert_eq(vb_spectrum_compute(n, x, fs, &o, &s, NULL), VB_OK);
        double peak = 0;
        for (size_t k = 0; k < s.n_bins; k++)
            peak = fmax(peak, s.value[k]);
        check_close(peak, A, 1.2e-3, 0);
        vb_peak pk;
        size_t np = 0;
        vb_spectrum_peaks(&s, &o.window, 0, fs / 2, 0, 1, &pk, &np);
        cr_assert_eq(np, 1);
        /* exact tone response: limited only by leakage from -f (1e-5 measured) */
        check_close(pk.value, A, 1e-4, 0);
        check_close(pk.freq_hz, f, 0, 1e-3 * s.df_hz);
        vb_spectrum_free(&s);
        free(x);
    }
}

Test(spectrum, rms_scaling_and_hann_interpolated_peak)
{
    const double fs = 1000, A = 1.7, f = 123.37;
    const size_t n = 16384;
    double *x = sine(n, fs, f, A, 1.1);
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.scaling = VB_SCALE_RMS;
    o.nfft = 1024;
    vb_spectrum s;
    cr_assert_eq(vb_spectrum_compute(n, x, fs, &o, &s, NULL), VB_OK);
    vb_peak pk[3];
    size_t np = 0;
    vb_spectrum_peaks(&s, &o.window, 1, 500, 0, 3, pk, &np);
    cr_assert(np >= 1);
    /* exact Hann two-bin formula: frequency to 1e-3 of a bin, amplitude to 1e-4
     * (what is left is leakage from the image at -f) */
    check_close(pk[0].freq_hz, f, 0, 1e-3 * s.df_hz);
    check_close(pk[0].value, A / sqrt(2), 1e-4, 0);
    check_close(s.enbw_bins, 1.5, 1e-12, 0);
    check_close(s.coherent_gain, 0.5, 1e-12, 0);
    vb_spectrum_free(&s);
    o.window.kind = VB_WINDOW_BLACKMAN_HARRIS; /* 4-term closed-form response */
    o.scaling = VB_SCALE_PEAK;
    cr_assert_eq(vb_spectrum_compute(n, x, fs, &o, &s, NULL), VB_OK);
    vb_spectrum_peaks(&s, &o.window, 1, 500, 0, 3, pk, &np);
    check_close(pk[0].freq_hz, f, 0, 1e-3 * s.df_hz);
    check_close(pk[0].value, A, 1e-4, 0);
    vb_spectrum_free(&s);
    free(x);
}

/* Parseval: one rectangular segment, no detrend: sum PSD df = mean square. */
Test(spectrum, parseval_single_segment)
{
    unsigned long long st = 12345;
    const size_t n = 4096;
    double *x = malloc(n * sizeof *x), ms = 0;
    for (size_t i = 0; i < n; i++)
        x[i] = test_rand(&st) - 0.3, ms += x[i] * x[i];
    ms /= (double)n;
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.window.kind = VB_WINDOW_RECT;
    o.nfft = n;
    o.detrend = 0;
    vb_spectrum s;
    cr_assert_eq(vb_spectrum_compute(n, x, 512.0, &o, &s, NULL), VB_OK);
    double sum = 0;
    for (size_t k = 0; k < s.n_bins; k++)
        sum += s.value[k] * s.df_hz;
    check_close(sum, ms, 1e-12, 0);
    vb_spectrum_free(&s);
    free(x);
}

/* Uniform white noise of variance 1/12 a^2: one-sided PSD 2 var / fs, with
 * Hann/Welch; the band sum equals the variance (power preserved). 400
 * averages of 1024 bins: the mean over bins has relative spread ~ 1e-3. */
Test(spectrum, white_noise_psd_level_and_power)
{
    unsigned long long st = 987654321;
    const size_t n = 204800;
    const double fs = 2560, a = 3.7, var = a * a / 12;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = a * (test_rand(&st) - 0.5);
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = 1024;
    vb_spectrum s;
    cr_assert_eq(vb_spectrum_compute(n, x, fs, &o, &s, NULL), VB_OK);
    cr_assert_eq(s.n_averages, (n - 1024) / 512 + 1);
    double mean = 0, sum = 0;
    for (size_t k = 1; k + 1 < s.n_bins; k++)
        mean += s.value[k], sum += s.value[k] * s.df_hz;
    mean /= (double)(s.n_bins - 2);
    check_close(mean, 2 * var / fs, 0.01, 0);
    check_close(sum, var, 0.01, 0);
    vb_spectrum_free(&s);
    o.scaling = VB_SCALE_ASD;
    cr_assert_eq(vb_spectrum_compute(n, x, fs, &o, &s, NULL), VB_OK);
    check_close(s.value[100], sqrt(2 * var / fs), 0.3, 0); /* one bin: chi-square spread */
    vb_spectrum_free(&s);
    free(x);
}

/* acceleration A sin(w t) at a bin centre: velocity amplitude A / w,
 * displacement A / w^2 (exact with the rectangular window). */
Test(spectrum, integration_of_a_sine)
{
    const double fs = 1024, f = 64, A = 9.81;
    const size_t n = 8192;
    double *x = sine(n, fs, f, A, 0.2);
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.window.kind = VB_WINDOW_RECT;
    o.scaling = VB_SCALE_PEAK;
    o.nfft = 1024;
    vb_spectrum s;
    cr_assert_eq(vb_spectrum_compute(n, x, fs, &o, &s, NULL), VB_OK);
    size_t k = (size_t)(f / s.df_hz);
    check_close(s.value[k], A, 1e-12, 0);
    cr_assert_eq(vb_spectrum_integrate(&s, 1, 2.0, NULL), VB_OK);
    check_close(s.value[k], A / (2 * PI * f), 1e-12, 0);
    cr_assert_eq(vb_spectrum_integrate(&s, 1, 2.0, NULL), VB_OK);
    check_close(s.value[k], A / pow(2 * PI * f, 2), 1e-12, 0);
    cr_assert_eq(s.value[1], 0); /* 1 Hz < 2 Hz cut */
    vb_spectrum_free(&s);
    o.scaling = VB_SCALE_PSD;
    cr_assert_eq(vb_spectrum_compute(n, x, fs, &o, &s, NULL), VB_OK);
    double p0 = s.value[k];
    cr_assert_eq(vb_spectrum_integrate(&s, 2, 2.0, NULL), VB_OK);
    check_close(s.value[k], p0 / pow(2 * PI * f, 4), 1e-12, 0);
    cr_assert_eq(vb_spectrum_integrate(&s, 3, 2.0, NULL), VB_EINVAL);
    cr_assert_eq(vb_spectrum_integrate(&s, 1, 0.0, NULL), VB_EINVAL);
    vb_spectrum_free(&s);
    free(x);
}

Test(spectrum, streaming_blocks_equal_one_call_and_averaging_modes)
{
    unsigned long long st = 42;
    const size_t n = 50000;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = test_rand(&st) + sin(0.1 * (double)i);
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = 512;
    o.overlap = 0.75;
    vb_spectrum one, blk;
    cr_assert_eq(vb_spectrum_compute(n, x, 100, &o, &one, NULL), VB_OK);
    vb_spectrum_plan *p;
    cr_assert_eq(vb_spectrum_plan_create(&o, 100, &p, NULL), VB_OK);
    for (size_t i = 0; i < n;) {
        size_t m = 1 + (size_t)(test_rand(&st) * 1500);
        if (m > n - i) m = n - i;
        vb_spectrum_plan_push(p, m, x + i);
        i += m;
    }
    cr_assert_eq(vb_spectrum_plan_result(p, &blk, NULL), VB_OK);
    cr_assert_eq(blk.n_averages, one.n_averages);
    for (size_t k = 0; k < one.n_bins; k++)
        check_close(blk.value[k], one.value[k], 1e-12, 0);
    vb_spectrum_plan_free(p);
    vb_spectrum hold, expo;
    o.average = VB_AVG_PEAK_HOLD;
    cr_assert_eq(vb_spectrum_compute(n, x, 100, &o, &hold, NULL), VB_OK);
    for (size_t k = 0; k < one.n_bins; k++)
        cr_assert(hold.value[k] >= one.value[k] * (1 - 1e-12));
    o.average = VB_AVG_EXPONENTIAL;
    o.exp_count = 1; /* weight 1: the last segment alone */
    cr_assert_eq(vb_spectrum_compute(n, x, 100, &o, &expo, NULL), VB_OK);
    for (size_t k = 0; k < one.n_bins; k++)
        cr_assert(expo.value[k] <= hold.value[k] * (1 + 1e-12));
    vb_spectrum_free(&one);
    vb_spectrum_free(&blk);
    vb_spectrum_free(&hold);
    vb_spectrum_free(&expo);
    free(x);
}

Test(spectrum, bad_input)
{
    double x[100] = {0};
    vb_spectrum s;
    vb_spectrum_opts o = vb_spectrum_opts_default();
    vb_error err;
    vb_error_clear(&err);
    o.nfft = 128;
    cr_assert_eq(vb_spectrum_compute(100, x, 10, &o, &s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "larger than the record"));
    o.nfft = 64;
    cr_assert_eq(vb_spectrum_compute(100, x, 0, &o, &s, NULL), VB_EINVAL);
    cr_assert_eq(vb_spectrum_compute(100, x, -5, &o, &s, NULL), VB_EINVAL);
    x[50] = NAN;
    cr_assert_eq(vb_spectrum_compute(100, x, 10, &o, &s, NULL), VB_EINVAL);
    x[50] = 0;
    o.overlap = 1.0;
    cr_assert_eq(vb_spectrum_compute(100, x, 10, &o, &s, NULL), VB_EINVAL);
}

/* A tone that jumps from 50 to 150 Hz half-way: early frames peak at 50 Hz,
 * late ones at 150 Hz; frame times are segment centres. */
Test(spectrogram, tone_switch)
{
    const double fs = 1000;
    const size_t n = 8000;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = sin(2 * PI * (i < n / 2 ? 50 : 150) * (double)i / fs);
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = 500;
    o.overlap = 0;
    o.scaling = VB_SCALE_PEAK;
    vb_spectrogram g;
    cr_assert_eq(vb_spectrogram_compute(n, x, fs, &o, &g, NULL), VB_OK);
    cr_assert_eq(g.n_frames, 16);
    check_close(g.time_s[0], 0.25, 1e-12, 0);
    for (size_t j = 0; j < g.n_frames; j++) {
        size_t best = 0;
        for (size_t k = 0; k < g.n_bins; k++)
            if (g.value[j * g.n_bins + k] > g.value[j * g.n_bins + best]) best = k;
        check_close(g.freq_hz[best], j < 8 ? 50 : 150, 0, 1e-9);
        check_close(g.value[j * g.n_bins + best], 1, 1e-9, 0);
    }
    vb_spectrogram_free(&g);
    free(x);
}
