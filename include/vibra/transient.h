/*
 * vibra/transient.h: time response of an assembled system to loads.
 *
 * M x'' + C x' + K x = f(t) over the retained DOFs, f from a vb_loads (forces
 * through Tᵀ, ground acceleration as −M r a_g, so with ground motion x is the
 * motion relative to the ground), from the initial conditions of the vb_loads.
 * Impulses are velocity jumps M⁻¹ p applied at the output time nearest their
 * t0 (exact when t0 is a multiple of dt, as t0 = 0 is).
 *
 * Methods (a const table of integrators, as GSL's step types):
 *   exact     exact discretisation of the state-space equations for input
 *             that is linear between output times (first-order hold), via the
 *             matrix exponential of an augmented matrix (Padé 13, scaling and
 *             squaring); exact at the sample times for tabulated loads, and
 *             second order in dt for smooth ones
 *   newmark   Newmark-β, β and γ settable (average acceleration β = 1/4,
 *             γ = 1/2, the default; linear acceleration β = 1/6, γ = 1/2);
 *             second order when γ = 1/2, first order otherwise
 *   hht       Hilber–Hughes–Taylor α ∈ [−1/3, 0], β = (1−α)²/4, γ = 1/2 − α;
 *             second order, damps high modes
 *   rk45      adaptive Dormand–Prince 5(4) with FSAL and its 4th-order dense
 *             output (the method of MATLAB's ode45), error weight
 *             1/(rtol |y| + atol); fixed-step 5th order when adaptive is 0
 *   analytic  the closed-form SDOF response: free (under-, critically and
 *             over-damped), harmonic and unbalance forcing (transient plus
 *             steady state; the undamped resonant case grows linearly), steps
 *             and impulses. One-DOF systems only; other loads VB_EUNSUPPORTED.
 *
 * Results stream to a sink called at t = 0, dt, 2 dt, ... duration with the
 * displacement, velocity and acceleration at the retained DOFs (the arrays
 * are only valid during the call), so long runs hold no history. A sink
 * returning non-zero stops the run with that status.
 *
 * Validated in tests/test_transient.c against the closed forms (the issue's
 * SDOF cases, ζ = 0.1, 1, 2, forced and resonant), the observed convergence
 * orders (slope of log error vs log dt), the energy conservation of average
 * acceleration on an undamped system, and exactness for tabulated loads.
 */
#ifndef VIBRA_TRANSIENT_H
#define VIBRA_TRANSIENT_H

#include <stddef.h>

#include "vibra/error.h"
#include "vibra/load.h"
#include "vibra/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_transient_method {
    VB_TRANSIENT_EXACT,
    VB_TRANSIENT_NEWMARK,
    VB_TRANSIENT_HHT,
    VB_TRANSIENT_RK45,
    VB_TRANSIENT_ANALYTIC
} vb_transient_method;

typedef struct vb_transient_opts {
    vb_transient_method method; /* default exact */
    double duration_s;          /* > 0 */
    double dt_s;                /* output (and fixed-step) interval, 0 < dt <= duration; reduced
                                   to duration/ceil(duration/dt) so the steps fit exactly */
    double beta, gamma;         /* Newmark, default 1/4 and 1/2 */
    double alpha;               /* HHT, in [−1/3, 0], default −0.05 */
    double rtol, atol;          /* rk45, default 1e-8 and 1e-12 */
    int adaptive;               /* rk45: 1 (default) adaptive, 0 fixed step dt */
    size_t max_steps;           /* rk45: limit on accepted+rejected steps, default 10^8 */
    /* Fixed-step methods (newmark, hht): dt must be <= T_min/steps_per_period for the
     * shortest natural period T_min, else VB_ERANGE ("step too large for the
     * requested accuracy"); 0 disables the check. All methods: a harmonic load needs
     * as many steps per period. Default 10. Conditionally stable Newmark parameters
     * are always checked against their stability limit. */
    double steps_per_period;
} vb_transient_opts;

vb_transient_opts vb_transient_opts_default(void);

/* Called at each output time; x, v, a have n = sys->n entries. */
typedef int (*vb_transient_sink)(void *user, double t_s, size_t n, const double *x, const double *v,
                                 const double *a);

/* Integrate and stream to sink. Errors: VB_ERANGE for duration or dt not > 0,
 * dt > duration, a step too large (see steps_per_period), bad β, γ, α;
 * VB_EUNSUPPORTED for analytic with more than one DOF or an unsupported load;
 * VB_EMAXSTEPS, VB_ENOCONV (rk45 step size underflow), VB_ESINGULAR. */
int vb_transient_solve(const vb_system *sys, const vb_loads *loads, const vb_transient_opts *opts,
                       vb_transient_sink sink, void *user, vb_error *err);

/* "exact", "newmark", "hht", "rk45", "analytic"; lookup returns -1 if unknown. */
const char *vb_transient_method_name(vb_transient_method m);
int vb_transient_method_from_name(const char *name);

/* e^A of the n×n column-major A into E (Higham's Padé 13 with scaling and
 * squaring, N. J. Higham, SIAM J. Matrix Anal. Appl. 26(4), 2005). Validated
 * against rotations and nilpotent matrices (tests/test_transient.c). */
int vb_expm(size_t n, const double *A, double *E, vb_error *err);

#ifdef __cplusplus
}
#endif
#endif
