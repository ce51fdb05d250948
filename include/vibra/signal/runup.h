/*
 * vibra/signal/runup.h: run-up and coast-down analysis: shaft speed from a
 * tacho pulse train or an rpm record, computed order tracking (resampling to
 * uniform shaft angle), order spectra, order tracks and critical speeds.
 *
 * Speed law. The shaft angle theta(t) (rad) is a piecewise-cubic Hermite
 * curve through knots (t_k, theta_k):
 *   - from tacho pulses: t_k the edge times, theta_k = 2 pi k / N (N pulses
 *     per revolution, theta = 0 at the first pulse); the knot slopes are the
 *     monotone PCHIP slopes of Fritsch & Carlson (1980) with the
 *     Fritsch-Butland weighted harmonic mean at interior knots and the
 *     shape-preserving three-point formula at the ends (as
 *     scipy.interpolate.PchipInterpolator), so theta is strictly increasing;
 *   - from an rpm record: theta_k by trapezoidal integration of
 *     omega_k = 2 pi rpm_k / 60, slopes omega_k (exact for a speed linear
 *     between knots). Only the first span where rpm > 0 is used: a run that
 *     reaches standstill ends there.
 * There is no extrapolation: times before the first or after the last knot
 * are outside the analysis.
 *
 * Tacho edges. A rising edge is where the tacho crosses level L upwards after
 * having been below L - H (a Schmitt trigger with hysteresis H); its time is
 * the linear interpolation between the two samples that straddle L, exact for
 * a signal linear between them. Defaults: L = (min + max) / 2 of the channel
 * (mid-range), H = 10 % of max - min.
 *
 * Stage 1. When the highest tracked frequency (largest order times highest
 * speed) is far below fs, the record is first low-passed by a linear-phase
 * Kaiser-windowed sinc FIR (90 dB, pass 0.26 fs/D, stop fs/(2D), odd length,
 * delay removed exactly) and decimated by D so that fs/D >= 4.4 times that
 * frequency (with keep_spectra, S/4 orders count as tracked); fs below means
 * fs/D from here on.
 *
 * Resampling. Output samples are at uniform angle, S per revolution
 * (samples_per_rev), at theta_j = 2 pi j / S from the first pulse; their times
 * t_j solve theta(t_j) = theta_j (Newton on the cubic, bracketed). The value
 * y_j = sum_i x_i h(t_j - i/fs) / sum_i h(t_j - i/fs) is band-limited
 * interpolation with a windowed-sinc kernel
 *   h(tau) = sinc(2 fc tau) w(2 fc tau / Z),  |2 fc tau| < Z,
 *   w Kaiser (beta = 7.857, 80 dB), Z = 8 zero crossings each side,
 * whose cutoff follows the speed: fc = 0.75 * (S/2) * f_rot(t_j), capped at
 * 0.75 fs/2. The kernel is therefore the anti-alias low-pass filter too: every
 * sample is filtered to below the angle-domain Nyquist (S/2 orders) at its own
 * speed, and hence at the lowest speed of the span. The passband reaches
 * 0.69 fc, i.e. S/4 orders (amplitude error measured 1.4e-4 at S/4, below
 * 7e-5 up to 0.22 S, phase 1e-3 deg): orders above S/4 are refused
 * (VB_EINVAL naming the order and the limit), as are orders whose frequency
 * at the highest speed exceeds fs/4 (the time-domain passband). The kernel is
 * tabulated (1024 points per zero crossing, linear interpolation, relative
 * error < 2e-5). Validated: a pure order comes back within 2e-4 (tests).
 *
 * Order spectra. Blocks of R revolutions (block_revs; N = R S samples, no
 * overlap, starting at whole revolutions) that lie wholly inside the data
 * and the speed law. Each block is Hann-windowed (periodic) and transformed;
 * order k/R is bin k, so order n (integer) is bin n R exactly. Amplitude is
 * peak: a = 2 |X_k| / sum w, so x = A cos(n theta - phi) reads A. Phase is the
 * lag behind the tacho pulse: phi = -arg X_k (deg, so x = A cos(n theta - phi)
 * gives +phi), unwrapped along each track from the first block (whose value
 * is in (-180, 180]). A block's rpm is its mean speed: 60 R / (duration).
 *
 * Critical speeds. Local maxima of the 1x (first order) track, strictly above
 * both neighbours and above peak_floor times the track's largest value; the
 * speed and the amplitude are refined by a parabola through the three blocks.
 * N1 < Nc < N2 are where the track first falls to A_max / sqrt 2 on each
 * side, linearly interpolated between the blocks that straddle it; a peak
 * whose half-power point is not reached on both sides is not reported. The
 * amplification factor is AF = Nc / (N2 - N1) (API 684 half-power method,
 * approximate: for a damped SDOF it tends to 1/(2 zeta) as zeta -> 0), and
 * the phase change is phi(N2) - phi(N1) (about 90 deg for a mode), phases
 * interpolated linearly too.
 *
 * Streaming. vb_order_plan holds the speed law and a window of input samples
 * just wide enough for the kernel at the current speed, so a record of any
 * length is processed in memory bounded by the kernel width at the lowest
 * speed plus one block (tracks and order spectra grow by one row per block).
 *
 * Ownership: the caller frees what create/compute functions give
 * (vb_speed_law_free, vb_order_plan_free, vb_order_result_free, free() for
 * edge and critical-speed arrays).
 *
 * Validated (tests/signal/test_tacho.c, test_runup.c) against: exact edges of
 * linear crossings; a pure order in angle; a synthetic linear run-up whose 1x
 * is the unbalance response of a damped SDOF (A = e r^2 / sqrt((1-r^2)^2 +
 * (2 zeta r)^2), tan phi = 2 zeta r / (1 - r^2), peak at r = 1 /
 * sqrt(1 - 2 zeta^2)).
 */
#ifndef VIBRA_RUNUP_H
#define VIBRA_RUNUP_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* ---- tacho edges ------------------------------------------------------ */

typedef struct vb_tacho_opts {
    double level;      /* trigger level in the channel's unit; NAN: mid-range; NAN */
    double hysteresis; /* H >= 0 in the channel's unit; NAN: 10 % of the range; NAN */
} vb_tacho_opts;

vb_tacho_opts vb_tacho_opts_default(void);

/* Rising-edge times (s from the first sample, t = i / fs) of x[0..n) into a
 * malloc'ed *edges_s (caller frees), *n_edges set. VB_EINVAL for n < 2,
 * fs <= 0, a non-finite sample, a constant channel, H < 0; VB_ENOMEM. Fewer
 * than two edges is not an error here (the speed law refuses it). */
int vb_tacho_edges(size_t n, const double *x, double fs_hz, const vb_tacho_opts *opts,
                   double **edges_s, size_t *n_edges, vb_error *err);

/* ---- speed law -------------------------------------------------------- */

typedef struct vb_speed_law vb_speed_law;

/* From n_edges pulse times (strictly increasing), pulses_per_rev >= 1.
 * VB_EINVAL when fewer than two pulses ("fewer than two tacho pulses") or the
 * times do not increase (naming the pulse). */
int vb_speed_law_from_pulses(size_t n_edges, const double *edges_s, unsigned pulses_per_rev,
                             vb_speed_law **out, vb_error *err);
/* From speed samples rpm[k] at time_s[k] (strictly increasing; VB_EINVAL
 * naming the 1-based index that does not). The first span with rpm > 0 is
 * used; VB_EINVAL when it holds fewer than two samples. */
int vb_speed_law_from_rpm(size_t n, const double *time_s, const double *rpm, vb_speed_law **out,
                          vb_error *err);
void vb_speed_law_free(vb_speed_law *law);

/* The time span [t0, t1] the law covers (s). */
void vb_speed_law_span(const vb_speed_law *law, double *t0_s, double *t1_s);
/* Angle (rad) and speed (rpm) at t_s inside the span (clamped to it). */
double vb_speed_law_angle(const vb_speed_law *law, double t_s);
double vb_speed_law_rpm(const vb_speed_law *law, double t_s);
/* Lowest and highest rpm: the lowest mean speed between two knots, the
 * highest of those and of the knot speeds. */
void vb_speed_law_range(const vb_speed_law *law, double *rpm_min, double *rpm_max);

/* ---- order tracking --------------------------------------------------- */

typedef struct vb_order_opts {
    size_t samples_per_rev; /* S, even, >= 8; 64 */
    size_t block_revs;      /* R revolutions per order spectrum, >= 1; 8 */
    size_t n_orders;        /* orders to track, >= 1; 1 */
    const double *orders;   /* n_orders multiples of 1/R in (0, S/4]; NULL: {1} */
    int keep_spectra;       /* 1: keep every block's order spectrum (amplitude); 0 */
} vb_order_opts;

vb_order_opts vb_order_opts_default(void);

typedef struct vb_order_result {
    size_t n_blocks, n_orders;
    double *orders;      /* n_orders */
    double *rpm;         /* n_blocks: mean speed of each block */
    double *time_s;      /* n_blocks: time of each block's middle revolution angle */
    double *amplitude;   /* n_orders x n_blocks: amplitude[o * n_blocks + b], peak */
    double *phase_deg;   /* same layout: lag behind the pulse, unwrapped per order */
    size_t n_order_bins; /* S R / 2 + 1 when spectra kept, else 0 */
    double order_step;   /* 1 / R */
    double *spectra;     /* n_order_bins x n_blocks: spectra[b * n_order_bins + k] or NULL */
    size_t samples_per_rev, block_revs;
} vb_order_result;

typedef struct vb_order_plan vb_order_plan;

/* A plan for a signal sampled at fs_hz, resampled along law (which must
 * outlive the plan). VB_EINVAL for bad options, an order above S/4 or whose
 * frequency at the highest speed exceeds fs/4 (the messages name the order
 * and the limit); VB_ENOMEM. */
int vb_order_plan_create(const vb_order_opts *opts, double fs_hz, const vb_speed_law *law,
                         vb_order_plan **out, vb_error *err);
/* Append the next n samples (finite) of the record, sample 0 at t = 0.
 * VB_ENOMEM; VB_EINVAL for a non-finite sample. */
int vb_order_plan_push(vb_order_plan *p, size_t n, const double *x, vb_error *err);
/* The tracks of the blocks finished so far (copied into out). VB_EINVAL
 * when no block was complete ("record shorter than one block of R revolutions
 * inside the tacho span"). */
int vb_order_plan_result(const vb_order_plan *p, vb_order_result *out, vb_error *err);
void vb_order_plan_free(vb_order_plan *p);
void vb_order_result_free(vb_order_result *r);

/* One call: plan, push x[0..n), result. */
int vb_order_track(size_t n, const double *x, double fs_hz, const vb_speed_law *law,
                   const vb_order_opts *opts, vb_order_result *out, vb_error *err);

/* ---- critical speeds -------------------------------------------------- */

typedef struct vb_runup_critical {
    double rpm;               /* Nc, parabola-refined */
    double amplitude;         /* peak amplitude, parabola-refined */
    double phase_deg;         /* track phase at Nc (linear interpolation) */
    double rpm_low, rpm_high; /* N1, N2 half-power speeds */
    double amplification;     /* AF = Nc / (N2 - N1) */
    double phase_change_deg;  /* phi(N2) - phi(N1) */
} vb_runup_critical;

typedef struct vb_runup_critical_opts {
    double peak_floor; /* a peak must exceed this fraction of the track's maximum, [0, 1); 0.1 */
} vb_runup_critical_opts;

vb_runup_critical_opts vb_runup_critical_opts_default(void);

/* Critical speeds on track order_index of r (blocks taken in rpm order after
 * sorting, so a coast-down reads like a run-up), into a malloc'ed *out (caller
 * frees; NULL when none), *n_found set. VB_EINVAL for a bad index or option. */
int vb_runup_critical_speeds(const vb_order_result *r, size_t order_index,
                             const vb_runup_critical_opts *opts, vb_runup_critical **out,
                             size_t *n_found, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
