/*
 * sdof_step_internal.h: the exact single-degree-of-freedom step and band-limited
 * resampling shared by the response-spectrum, shock-spectrum and
 * ground-motion modules (library-internal, not installed; see
 * base/util_internal.h).
 *
 * vb_sdof_pl_coeffs gives the exact one-step map of
 *     u'' + 2 ζ ω u' + ω² u = f(t),   0 <= ζ < 1, ω > 0,
 * when f is linear between samples (Nigam & Jennings 1969; the coefficients
 * are Chopra, Dynamics of Structures, Table 5.2.1, divided by the mass):
 *     u_{i+1} = a11 u_i + a12 v_i + b11 f_i + b12 f_{i+1}
 *     v_{i+1} = a21 u_i + a22 v_i + b21 f_i + b22 f_{i+1}
 * For ground motion f = -a_g (relative displacement u). The b terms lose
 * about eps/(ω dt)² relative accuracy to cancellation when ω dt is small
 * (about 1e-10 at ω dt = 1e-3).
 *
 * vb_resample_up interpolates a record band-limitedly (FFT over the record
 * and max(64, n/4) zeros, rounded up to an even 2^a 3^b 5^c; the spectrum
 * zero padded; unnormalised FFTW transforms scaled once) by an integer
 * factor: out[k·factor] = x[k] to rounding, out has factor·(n-1)+1 samples.
 */
#ifndef VIBRA_SDOF_STEP_INTERNAL_H
#define VIBRA_SDOF_STEP_INTERNAL_H

#include <stddef.h>

typedef struct vb_pl_coeffs {
    double a11, a12, a21, a22; /* state transition */
    double b11, b12, b21, b22; /* load at the start and end of the step */
} vb_pl_coeffs;

void vb_sdof_pl_coeffs(double omega_rad_s, double zeta, double dt_s, vb_pl_coeffs *c);

/* out must hold factor·(n-1)+1 doubles. VB_OK or VB_ENOMEM. Not thread-safe
 * (FFTW planning): call it outside parallel regions. */
int vb_resample_up(size_t n, const double *x, size_t factor, double *out);

#endif
