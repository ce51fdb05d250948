/*
 * vibra/signal/damping_id.h: damping identified from measurements: logarithmic
 * decrement of a free decay, half-power bandwidth of a resonance, and a
 * least-squares fit of one exponentially decaying sinusoid.
 *
 * Results are plain structs with no owned memory.
 */
#ifndef VIBRA_DAMPING_ID_H
#define VIBRA_DAMPING_ID_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_logdec_opts {
    double min_ratio; /* use peaks down to min_ratio x the first peak, (0, 1); 0.01 */
    size_t skip;      /* peaks to skip at the start (impact transient); 0 */
} vb_logdec_opts;

vb_logdec_opts vb_logdec_opts_default(void);

typedef struct vb_logdec {
    double zeta;          /* from the least-squares slope: zeta = d / sqrt(4 pi^2 + d^2) */
    double delta;         /* log decrement per cycle, least squares over all peaks */
    double delta_n_cycle; /* (1/N) ln(x_0 / x_N), first and last peak used */
    double zeta_n_cycle;
    double delta_spread;   /* standard deviation of the cycle-by-cycle decrements */
    double freq_hz;        /* undamped natural frequency f_d / sqrt(1 - zeta^2) */
    double damped_freq_hz; /* 1 / mean peak spacing */
    size_t n_peaks;
} vb_logdec;

/* Positive peaks of a free decay x (parabolic sub-sample refinement), one per
 * cycle, then ln x_i = a - d i by least squares. Successive peaks of
 * A e^(-zeta wn t) sin(wd t + phi) are exactly one damped period apart, so
 * d = 2 pi zeta / sqrt(1 - zeta^2) exactly. Validated: zeta = 0.01, 0.05, 0.2
 * within 1 % (tests). VB_EINVAL: fewer than 3 usable peaks. */
int vb_damping_logdec(size_t n, const double *x, double fs_hz, const vb_logdec_opts *opts,
                      vb_logdec *out, vb_error *err);

typedef struct vb_halfpower {
    double zeta;         /* exact for a viscous SDOF receptance (below) */
    double zeta_simple;  /* (f2 - f1) / (2 f_peak), the textbook approximation */
    double freq_hz;      /* natural frequency f_peak / sqrt(1 - 2 zeta^2) */
    double peak_freq_hz; /* interpolated crossing-based peak, Hz */
    double peak_value;
    double f1_hz, f2_hz; /* where |H| = peak / sqrt 2 (linear interpolation) */
} vb_halfpower;

/* Half-power bandwidth of the largest peak of |H| (or an amplitude spectrum)
 * at freq_hz[0..n) within [f_min_hz, f_max_hz] (0, 0: everywhere). With q =
 * (f2^2 - f1^2) / (f2^2 + f1^2), zeta = sqrt((1 - 1/sqrt(1 + q^2)) / 2), the
 * exact inverse for the receptance of a viscously damped SDOF. VB_EINVAL
 * when a half-power point lies outside the data. Validated: analytic SDOF
 * FRFs with zeta = 0.01, 0.05, 0.2 (tests). */
int vb_damping_halfpower(size_t n, const double *freq_hz, const double *mag, double f_min_hz,
                         double f_max_hz, vb_halfpower *out, vb_error *err);

typedef struct vb_decay_fit {
    double zeta, freq_hz, damped_freq_hz;
    double sigma_1_s;    /* decay rate zeta wn, 1/s */
    double rms_residual; /* of the one-step prediction, signal units */
} vb_decay_fit;

/* Fit x[k] = a1 x[k-1] + a2 x[k-2] + b by least squares (linear prediction,
 * i.e. Prony's method for one damped sinusoid plus an offset); the roots
 * z = exp((-sigma +- i wd) / fs) of z^2 - a1 z - a2 give sigma and wd.
 * Exact for a noise-free decay; VB_ENOCONV when the roots are not a decaying
 * complex pair. Validated: zeta = 0.01, 0.05, 0.2 (tests). */
int vb_damping_fit(size_t n, const double *x, double fs_hz, vb_decay_fit *out, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
