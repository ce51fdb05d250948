/*
 * vibra/signal/spectrum.h: averaged spectra (Welch), spectrograms, peaks and
 * frequency-domain integration of one channel; the windows are
 * vibra/signal/window.h.
 *
 * Scaling, stated once for every result (x in unit U, fs in Hz, N = nfft,
 * w the window, S1 = sum w, S2 = sum w^2, X_k the unnormalised DFT of the
 * windowed, mean-removed segment, one-sided: bins k = 0..N/2, df = fs/N):
 *   power P_k = c_k |X_k|^2 with c_k = 2 except c_0 = c_{N/2} = 1, averaged
 *   over segments (linear mean, peak hold or exponential);
 *   VB_SCALE_RMS   sqrt(P_k) / S1                  U rms    (coherent-gain corrected)
 *   VB_SCALE_PEAK  sqrt(2 P_k) / S1 (k interior)   U peak   (a sine of amplitude A
 *                                                  at bin k reads A)
 *   VB_SCALE_PSD   P_k / (fs S2)                   U^2/Hz   (ENBW corrected: the sum
 *                                                  of PSD * df is the mean square)
 *   VB_SCALE_ASD   sqrt(PSD)                       U/sqrt(Hz)
 * Coherent gain = S1/N; ENBW = N S2 / S1^2 bins (times df in Hz). A tone
 * between bins reads low by the window's scallop loss (flat-top: < 0.01 dB;
 * Hann: up to 1.42 dB), which vb_spectrum_peaks corrects by interpolation.
 *
 * The plan is opaque (FFTW plan, window and buffers made once at create); feed
 * it blocks of any size with vb_spectrum_plan_push (bounded memory), then take
 * the result. The caller frees plans (vb_spectrum_plan_free) and results
 * (vb_spectrum_free, vb_spectrogram_free).
 */
#ifndef VIBRA_SPECTRUM_H
#define VIBRA_SPECTRUM_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/signal/window.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* ---- averaged spectra ------------------------------------------------- */

typedef enum vb_scaling { VB_SCALE_PEAK, VB_SCALE_RMS, VB_SCALE_PSD, VB_SCALE_ASD } vb_scaling;
typedef enum vb_average { VB_AVG_LINEAR, VB_AVG_PEAK_HOLD, VB_AVG_EXPONENTIAL } vb_average;

typedef struct vb_spectrum_opts {
    vb_window window;   /* default Hann */
    size_t nfft;        /* segment length, >= 8 (any size; powers of 2 fastest); 4096 */
    double overlap;     /* fraction of a segment shared with the next, [0, 0.95]; 0.5 */
    vb_average average; /* linear */
    double exp_count;   /* exponential averaging: weight 1/exp_count for a new
                           segment, >= 1; 8 */
    vb_scaling scaling; /* VB_SCALE_PSD */
    int detrend;        /* 1: remove each segment's mean (as scipy.signal.welch); 1 */
    int measure;        /* 1: plan with FFTW_MEASURE (slower to plan, faster for many
                           segments); 0: FFTW_ESTIMATE; 0 */
} vb_spectrum_opts;

vb_spectrum_opts vb_spectrum_opts_default(void);

/* What a scaling is, stated once for every writer and label (the formulas
 * above): one entry per vb_scaling. */
typedef struct vb_scaling_info {
    vb_scaling scaling;
    const char *name;   /* "peak", "rms", "psd", "asd" */
    int density;        /* 1: per Hz, ENBW corrected (PSD, ASD); 0: an amplitude,
                           coherent-gain corrected (peak, RMS) */
    int root;           /* 1: square root of power (amplitudes, ASD); 0: power (PSD) */
    int peak;           /* 1: a sine's amplitude (sqrt 2 times the RMS on interior bins) */
    int unit_power;     /* power of the signal unit in the values: 2 for the PSD, else 1 */
    const char *column; /* CSV column, %s = the unit token of power unit_power:
                           "amplitude_peak_%s", "psd_%s_per_hz" */
    const char *axis;   /* axis label, %s = the unit: "amplitude, peak (%s)" */
    const char *words;  /* one line for output headers */
} vb_scaling_info;

/* The entry of s, NULL if s is not a vb_scaling. */
const vb_scaling_info *vb_scaling_describe(vb_scaling s);

/* Scaling names and the words for output: "peak", "rms", "psd", "asd". */
const char *vb_scaling_name(vb_scaling s);
const char *vb_average_name(vb_average a);
/* The scaling or averaging named s (as the _name functions give them);
 * VB_EINVAL naming the choices otherwise. */
int vb_scaling_parse(const char *s, vb_scaling *scaling, vb_error *err);
int vb_average_parse(const char *s, vb_average *average, vb_error *err);

typedef struct vb_spectrum {
    size_t n_bins;   /* nfft / 2 + 1 */
    double df_hz;    /* fs / nfft */
    double *freq_hz; /* n_bins: k df */
    double *value;   /* n_bins, in the scaling below */
    vb_scaling scaling;
    size_t n_averages; /* segments used */
    size_t nfft;
    double fs_hz;
    double coherent_gain; /* S1 / N */
    double enbw_bins;     /* N S2 / S1^2 */
    double enbw_hz;       /* enbw_bins * df */
    int integrated;       /* 0 none, 1 once (velocity), 2 twice (displacement) */
    double f_low_cut_hz;  /* integration: bins below are set to 0 */
} vb_spectrum;

typedef struct vb_spectrum_plan vb_spectrum_plan;

/* VB_EINVAL for bad options (nfft < 8, overlap out of range, fs <= 0). */
int vb_spectrum_plan_create(const vb_spectrum_opts *opts, double fs_hz, vb_spectrum_plan **out,
                            vb_error *err);
/* Append n samples (finite) of the record; whole segments are transformed. */
void vb_spectrum_plan_push(vb_spectrum_plan *p, size_t n, const double *x);
/* Segments transformed so far. */
size_t vb_spectrum_plan_count(const vb_spectrum_plan *p);
/* The averaged spectrum so far. VB_EINVAL when not one whole segment was pushed
 * ("nfft larger than the record"). */
int vb_spectrum_plan_result(const vb_spectrum_plan *p, vb_spectrum *out, vb_error *err);
void vb_spectrum_plan_free(vb_spectrum_plan *p);

/* One call: plan, push x[0..n), result. VB_EINVAL also when nfft > n or a
 * sample is not finite. */
int vb_spectrum_compute(size_t n, const double *x, double fs_hz, const vb_spectrum_opts *opts,
                        vb_spectrum *out, vb_error *err);
void vb_spectrum_free(vb_spectrum *s);

/* Integrate in the frequency domain: divide by (2 pi f)^times (amplitudes) or
 * (2 pi f)^(2 times) (PSD), zero below f_low_cut_hz (> 0) and at DC. times = 1:
 * acceleration -> velocity, 2: -> displacement. Exact for a sine at a bin
 * centre (tests). VB_EINVAL for times not 1 or 2, f_low_cut_hz <= 0. */
int vb_spectrum_integrate(vb_spectrum *s, int times, double f_low_cut_hz, vb_error *err);

/* ---- peaks ------------------------------------------------------------- */

typedef struct vb_peak {
    double freq_hz; /* interpolated */
    double value;   /* interpolated, in the spectrum's scaling */
    size_t bin;     /* the local-maximum bin */
} vb_peak;

/* Up to max_peaks local maxima of s above min_value in [f_min_hz, f_max_hz],
 * largest first, into peaks; *n_found set. Interpolation: for cosine-sum
 * windows (all but Kaiser) the tone offset d solves |W(1-d)|/|W(d)| = ratio of
 * the two largest bins, with W the window's closed-form tone response (Hann:
 * d = (2r - 1)/(r + 1)), and the value is a_k / |W(d)| (integrated spectra
 * are multiplied back by (2 pi f)^p first); for Kaiser a parabola through
 * the log values of three bins.
 * Validated: off-bin sines with Hann, flat-top, Blackman-Harris (tests). */
void vb_spectrum_peaks(const vb_spectrum *s, const vb_window *w, double f_min_hz, double f_max_hz,
                       double min_value, size_t max_peaks, vb_peak *peaks, size_t *n_found);
/* The largest peak of s within freq_hz +- tol_hz: a bin above its lower and not
 * below its upper neighbour, interpolated as in vb_spectrum_peaks (w may be
 * NULL: Gaussian interpolation), whose interpolated frequency is in the window
 * too; its value, and its frequency in *at_hz (may be NULL). A window that only
 * holds the skirt of a line outside it has no peak: then 0 and *at_hz = NAN, so
 * the result never lies outside the window (issue 9). */
double vb_spectrum_max_near(const vb_spectrum *s, const vb_window *w, double freq_hz, double tol_hz,
                            double *at_hz);

/* ---- spectrogram ------------------------------------------------------- */

typedef struct vb_spectrogram {
    size_t n_frames, n_bins;
    double df_hz, dt_s; /* bin spacing; time between frame starts */
    double *time_s;     /* n_frames: centre time of each segment */
    double *freq_hz;    /* n_bins */
    double *value;      /* n_bins x n_frames column-major: value[frame * n_bins + k] */
    vb_scaling scaling;
} vb_spectrogram;

/* Short-time spectra, one per segment (no averaging), in opts' scaling. */
int vb_spectrogram_compute(size_t n, const double *x, double fs_hz, const vb_spectrum_opts *opts,
                           vb_spectrogram *out, vb_error *err);
void vb_spectrogram_free(vb_spectrogram *s);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
