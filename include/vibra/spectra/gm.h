/*
 * vibra/spectra/gm.h: ground-motion intensity measures of an acceleration record.
 *
 * For n samples of ground acceleration a (m/s²) at step dt:
 *   PGA   max |a| (the record as given, uncorrected)
 *   PGV, PGD  max |v|, max |d| of the velocity and displacement from exact
 *         integration of the piecewise-linear acceleration (v, d start at 0),
 *         after a baseline correction: the least-squares polynomial
 *         c1 t + ... + cp t^p (no constant, so v(0) = 0 stays) fitted to the
 *         velocity is removed from it, and its derivative and integral from
 *         the acceleration and displacement. p = baseline_order (default 2,
 *         the usual quadratic velocity baseline; 0 = no correction).
 *   Arias intensity  Ia = π/(2g) ∫ a² dt  (m/s, g = 9.80665 m/s²)
 *   CAV   ∫ |a| dt  (m/s)
 *   D5-95 significant duration: time between 5 % and 95 % of the final
 *         Arias intensity on the Husid curve H(t) = ∫₀ᵗ a² dt (linear
 *         interpolation between samples)
 *   Tp    predominant period: the period of the largest 5 %-damped PSA on
 *         200 log-spaced periods from 0.02 to 4 s (vibra/rspec.h).
 * The integrals of a² and |a| follow opts.integration:
 *   VB_GM_SAMPLES (default) sample sums, the rectangle rule: ∫a² dt = dt Σ a_i²,
 *         ∫|a| dt = dt Σ |a_i|, H(t_i) = dt Σ_{j<=i} a_j². The record is taken
 *         as band-limited (samples of a smooth signal, as vibra rspec does),
 *         for which this is the accurate rule; it is the one of PEER's and
 *         D. M. Boore's programs and of eqsig (trapezoid, the same but for
 *         half the end samples).
 *   VB_GM_LINEAR  exact integrals of the linear interpolant between samples:
 *         dt (a0² + a0 a1 + a1²)/3 per step (∫|a| split at zero crossings).
 *         It is lower than the sample sum by Σ dt (Δa)²/6, 0.7 % on the eqsig
 *         test record.
 *
 * Validated (tests/test_gm.c): a sine record's closed-form PGV, PGD, Arias
 * intensity, CAV and D5-95 under both rules; a pure polynomial baseline error
 * removed to rounding; Tp of a harmonic record; on the eqsig test record,
 * Arias intensity, CAV and D5-95 against eqsig's values (issue 9).
 */
#ifndef VIBRA_GM_H
#define VIBRA_GM_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_gm_integration {
    VB_GM_SAMPLES, /* rectangle rule dt Σ (default) */
    VB_GM_LINEAR   /* exact on the linear interpolant */
} vb_gm_integration;

typedef struct vb_gm_opts {
    int baseline_order;            /* 0..3, default 2 */
    vb_gm_integration integration; /* of a² and |a|: default VB_GM_SAMPLES */
    double tp_zeta;                /* damping of the Tp spectrum, default 0.05 */
    double tp_min_s, tp_max_s;     /* Tp period range, default 0.02 and 4 s */
} vb_gm_opts;

vb_gm_opts vb_gm_opts_default(void);

typedef struct vb_gm {
    double pga_m_s2, t_pga_s;
    double pgv_m_s, t_pgv_s;
    double pgd_m, t_pgd_s;
    double arias_m_s;
    double cav_m_s;
    double d5_95_s, t5_s, t95_s;
    double predominant_period_s;
    int baseline_order;            /* the correction applied to PGV and PGD */
    vb_gm_integration integration; /* the rule of Arias intensity, CAV and D5-95 */
} vb_gm;

/* "samples", "linear"; lookup returns -1 if unknown. */
const char *vb_gm_integration_name(vb_gm_integration rule);
int vb_gm_integration_from_name(const char *name);

int vb_gm_solve(size_t n, double dt_s, const double *accel_m_s2, const vb_gm_opts *opts, vb_gm *out,
                vb_error *err);

/* Velocity (m/s) and displacement (m) histories, n each (caller's arrays),
 * with the baseline correction of order p (0 = none). */
int vb_gm_integrate(size_t n, double dt_s, const double *accel_m_s2, int baseline_order,
                    double *vel_m_s, double *disp_m, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
