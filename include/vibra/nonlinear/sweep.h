/*
 * vibra/nonlinear/sweep.h: brute-force bifurcation diagrams of a periodically
 * forced nonlinear system by time integration (parameter sweeps).
 *
 * At each value p_j of the parameter (Ω, the harmonic load's amplitude or the
 * mean load on one DOF) the equations of vibra/nonlinear/nl_system.h are
 * integrated (vibra/nonlinear/nl_flow.h, adaptive DOPRI5) from t = 0 over
 * settle_periods + record_periods forcing periods T = 2π/Ω. The state after
 * the settling periods is sampled once per period, at t = (P + k) T,
 * k = 1..Q (stroboscopic Poincaré section, phase Ωt = 0 mod 2π), and the
 * largest |x_i| over the Q recorded periods is found between output samples:
 * the flow's dense output gives x and v at samples_per_period points per
 * period, and on every sample interval the cubic Hermite interpolant of (x, v)
 * is maximised in closed form (its derivative is a quadratic). For a harmonic
 * of amplitude A the error is at most (2π/N)⁴/384 · A (N samples per period:
 * 2.4e-7 A at the default N = 64), plus the dense output's own error
 * (4th order, well under rtol).
 *
 * Starts. VB_SWEEP_CONTINUE (default): each value starts from the final state
 * of the previous value in the same direction (the first from the model's
 * initial conditions), so the sweep follows one branch until it ends and
 * jumps, and up and down sweeps show the hysteresis. Ending every run at a
 * whole number of periods puts the forcing phase back at 0, so restarting the
 * clock at t = 0 with the new Ω is continuous. VB_SWEEP_FIXED: every value
 * starts from the model's initial conditions (independent runs).
 *
 * Threads (OpenMP): with CONTINUE and direction BOTH, the up and down sweeps
 * run on two threads; with FIXED, the values are shared over n_threads
 * threads. Each run uses its own flow and its own shallow copy of the system,
 * and depends on nothing else, so results are bit-identical for any thread
 * count.
 *
 * Parameters (VB_SWEEP_*):
 *   OMEGA        Ω in rad/s (> 0): the copy's omega; unbalance forces follow Ω².
 *   AMPLITUDE    the harmonic load amplitude A (>= 0): f_cos, f_sin scaled by
 *                A / A_model, A_model = max_i |(f_cos_i, f_sin_i)| of the model
 *                (its harmonic load's amplitude); unbalance loads unchanged.
 *   STATIC_LOAD  the mean force on retained DOF `dof` (N or N·m): f_static[dof]
 *                replaced by the value; other mean loads unchanged.
 *
 * The result is owned by the caller: free with vb_sweep_free.
 *
 * Validated (tests/nonlinear/test_sweep.c): a linear SDOF's max equals
 * |H(Ω)| F (1e-6 relative, also for unbalance forcing meΩ²) and its Poincaré
 * points the closed-form steady state x(kT), v(kT); NLvib's Duffing example
 * swept up drops within one grid step of the single-term harmonic-balance
 * upper fold and swept down rises at the lower fold; fixed starts from the
 * model's initial conditions reach either branch; the QZS isolator of the
 * background study gives its period-1, period-n and chaotic windows (positive
 * Lyapunov exponent), its mean-load regimes and its jumps; results are
 * bit-identical on 1 and 3 threads; bench/nl_sweep.sh agrees with SciPy's
 * solve_ivp to 3e-12.
 */
#ifndef VIBRA_SWEEP_H
#define VIBRA_SWEEP_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/base/progress.h"
#include "vibra/nonlinear/nl_flow.h"
#include "vibra/nonlinear/nl_system.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_sweep_param {
    VB_SWEEP_OMEGA,      /* "omega" */
    VB_SWEEP_AMPLITUDE,  /* "amplitude" */
    VB_SWEEP_STATIC_LOAD /* "static_load" */
} vb_sweep_param;

typedef enum vb_sweep_direction {
    VB_SWEEP_UP,   /* "up": from the lower end of the range to the upper */
    VB_SWEEP_DOWN, /* "down" */
    VB_SWEEP_BOTH  /* "both": up, then down (two runs of the grid) */
} vb_sweep_direction;

typedef enum vb_sweep_start {
    VB_SWEEP_CONTINUE, /* "continue": from the previous value's final state */
    VB_SWEEP_FIXED     /* "fixed": every value from the model's initial state */
} vb_sweep_start;

typedef struct vb_sweep_opts {
    vb_sweep_param param;         /* default VB_SWEEP_OMEGA */
    double from, to;              /* the range, from < to, finite; no default (0, 0) */
    size_t n_points;              /* grid values, evenly spaced, >= 2; default 100 */
    vb_sweep_direction direction; /* default VB_SWEEP_UP */
    vb_sweep_start start;         /* default VB_SWEEP_CONTINUE */
    size_t settle_periods;        /* periods integrated before recording, default 200 */
    size_t record_periods;        /* Poincaré points per value, >= 1, default 20 */
    size_t samples_per_period;    /* dense-output samples for the maximum, >= 8, default 64 */
    long dof;                     /* STATIC_LOAD: retained DOF index; -1 (default): the DOF
                                     carrying the harmonic load (must be a single one) */
    int n_threads;                /* 0 (default): OpenMP's maximum; 1: no threads */
    vb_nl_flow_opts flow;         /* default vb_nl_flow_opts_default() (rtol 1e-9) */
    vb_progress progress;         /* runs done of all runs, after each run (from the
                                     threads running them); default none */
} vb_sweep_opts;

vb_sweep_opts vb_sweep_opts_default(void);

/* Results, one run per (direction, value): runs 0 .. n_points − 1 are the
 * first direction in its sweep order, then (BOTH) the down sweep. */
typedef struct vb_sweep {
    vb_sweep_param param;
    size_t n_runs;    /* n_points, or 2 n_points with BOTH */
    size_t n;         /* retained DOFs (= nls->n) */
    size_t n_record;  /* Poincaré points per run (= record_periods) */
    long dof;         /* STATIC_LOAD: the retained DOF swept; -1 otherwise */
    double *value;    /* n_runs: parameter value of run r */
    int *direction;   /* n_runs: VB_SWEEP_UP or VB_SWEEP_DOWN */
    double *omega;    /* n_runs: Ω of run r, rad/s */
    double *poincare; /* n_runs × n_record × 2n: y = [x; v] at t = (P + k) T of run r,
                         at poincare + (r·n_record + k)·2n */
    double *max_abs;  /* n_runs × n: largest |x_i| over the recorded periods, at r·n + i */
} vb_sweep;

/* Sweep nls (periodic forcing required; not modified) with opts (NULL:
 * defaults, which lack a range). Errors: VB_EINVAL naming the option (range
 * not from < to or not finite, Ω <= 0 anywhere in an OMEGA range, amplitude
 * < 0, n_points < 2, record_periods < 1, samples_per_period < 8, dof out of
 * range), VB_EINVAL for a system without periodic forcing or without a
 * harmonic load (AMPLITUDE; OMEGA also accepts unbalance loads) or, for
 * STATIC_LOAD with dof = −1, with harmonic loads on several DOFs or none;
 * VB_EUNSUPPORTED located at the element's line (key
 * friction.regularisation) for exact Coulomb friction; a
 * flow's error (VB_ENOCONV, VB_EMAXSTEPS, VB_ERANGE for a diverging solution)
 * prefixed with the parameter value it happened at (the lowest failing run of
 * the first direction). On error *out is empty. */
int vb_sweep_solve(const vb_nl_system *nls, const vb_sweep_opts *opts, vb_sweep *out,
                   vb_error *err);
void vb_sweep_free(vb_sweep *s);

/* The period of run r's Poincaré set in forcing periods: the smallest p in
 * 1 .. n_record/2 with |y_(k+p) − y_k| <= tol · (1 + max |y|) for every k and
 * state entry (tol > 0, e.g. 1e-4); 0 if there is none (quasi-periodic,
 * chaotic or not settled). */
size_t vb_sweep_period(const vb_sweep *s, size_t r, double tol);

/* "omega", "amplitude", "static_load"; vb_sweep_param_parse: VB_EINVAL for others. */
const char *vb_sweep_param_name(vb_sweep_param p);
int vb_sweep_param_parse(const char *name, vb_sweep_param *p);
/* "up", "down", "both". */
const char *vb_sweep_direction_name(vb_sweep_direction d);
int vb_sweep_direction_parse(const char *name, vb_sweep_direction *d);
/* "continue", "fixed". */
int vb_sweep_start_parse(const char *name, vb_sweep_start *s);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
