/*
 * vibra/spectra/srs.h: shock response spectra (SRS) of a base-acceleration pulse.
 *
 * For each natural frequency fn, a single-degree-of-freedom oscillator with
 * damping ratio ζ (ζ = 1/(2Q)) is driven by the base acceleration x(t) by the
 * ramp-invariant digital filter of Smallwood (1981), the method of ISO
 * 18431-4: the input is taken as linear between samples, so the outputs are
 * exact at the samples for such an input.
 *   absolute acceleration: Smallwood's filter, with E = exp(-ζωT),
 *     K = ωd T, C = E cos K, S = E sin K, S' = S/K:
 *     y_i = (1-S') x_i + 2(S'-C) x_{i-1} + (E²-S') x_{i-2} + 2C y_{i-1} - E² y_{i-2}
 *   relative displacement z (m for x in m/s²): the ramp-invariant filter of
 *     the same oscillator, coefficients from the exact piecewise-linear step
 *     (sdof_impl.h) written as a second-order recursion;
 *   pseudo-velocity: ω z (m/s).
 * The filter runs over the signal and then over zeros for one natural period
 * past its end (long enough for the largest free-vibration peak, which
 * comes in the first cycle since it decays). Peaks at times t <= pulse end
 * are primary, later ones residual; each is kept as a positive (largest
 * value) and negative (largest magnitude of a negative value) peak:
 *   maximax = max of all four, primary, residual, positive, negative.
 * The caller owns the vb_srs and frees it with vb_srs_free.
 *
 * Validated (tests/test_srs.c): the undamped half-sine shock spectrum
 * (closed-form primary and residual curves; π/2 at fn·τ = 0.5, √3 at
 * fn·τ = 1, maximax 1.7685 near fn·τ = 0.81), the rectangular pulse, and the
 * absolute-acceleration filter against the exact piecewise-linear state.
 */
#ifndef VIBRA_SRS_H
#define VIBRA_SRS_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_srs_quantity {
    VB_SRS_ABS_ACCEL = 0, /* absolute acceleration, the input's units */
    VB_SRS_PSEUDO_VEL,    /* ω z, m/s for input in m/s² */
    VB_SRS_REL_DISP       /* z, m for input in m/s² */
} vb_srs_quantity;

typedef enum vb_srs_peak {
    VB_SRS_MAXIMAX = 0,
    VB_SRS_PRIMARY,
    VB_SRS_RESIDUAL,
    VB_SRS_POSITIVE,
    VB_SRS_NEGATIVE
} vb_srs_peak;

typedef struct vb_srs_opts {
    double zeta;              /* damping ratio, 0 <= ζ < 1; default 0.05 (Q = 10) */
    vb_srs_quantity quantity; /* default VB_SRS_ABS_ACCEL */
    double pulse_end_s;       /* end of the primary interval, s from the first
                                 sample; default -1: the last sample */
} vb_srs_opts;

vb_srs_opts vb_srs_opts_default(void);

typedef struct vb_srs {
    size_t n;        /* frequencies */
    double *freq_hz; /* n */
    vb_srs_quantity quantity;
    double zeta;
    /* n each, all >= 0: largest positive and largest negative (magnitude)
     * values during the pulse (primary) and after it (residual) */
    double *primary_pos, *primary_neg, *residual_pos, *residual_neg;
    size_t n_undersampled; /* frequencies above fs/10 (ISO 18431-4 asks fs >= 10 fn) */
} vb_srs;

/* SRS of n >= 2 samples x (base acceleration) at sampling rate fs_hz > 0, at
 * nf frequencies 0 < f < fs/2. VB_EINVAL names a bad argument. */
int vb_srs_solve(size_t n, double fs_hz, const double *x, size_t nf, const double *freq_hz,
                 const vb_srs_opts *opts, vb_srs *out, vb_error *err);
void vb_srs_free(vb_srs *srs);

/* The spectrum value of peak kind `peak` at frequency index i. */
double vb_srs_value(const vb_srs *srs, vb_srs_peak peak, size_t i);

/* Frequencies f0·2^(k/per_octave) up to f1 (inclusive, to 1e-9 relative):
 * malloc'ed array in *freq_hz (the caller frees it), count in *n. */
int vb_srs_freqs_octave(double f0_hz, double f1_hz, double per_octave, double **freq_hz, size_t *n,
                        vb_error *err);

/* "maximax", "primary", ...; and "absolute-acceleration", "pseudo-velocity",
 * "relative-displacement". Parse: VB_EINVAL for unknown names. */
const char *vb_srs_peak_name(vb_srs_peak peak);
const char *vb_srs_quantity_name(vb_srs_quantity q);
int vb_srs_peak_parse(const char *s, vb_srs_peak *peak, vb_error *err);
int vb_srs_quantity_parse(const char *s, vb_srs_quantity *q, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
