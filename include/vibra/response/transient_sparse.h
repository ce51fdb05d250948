/*
 * vibra/response/transient_sparse.h: Newmark-β and HHT-α time response of a
 * large sparse model.
 *
 * M a + C v + K x = f(t) over every DOF of a vb_sparse_system (massless ones
 * included), f from a vb_loads: forces on their DOFs, ground acceleration as
 * −M r a_g (x then relative to the ground), impulses as velocity jumps, the
 * initial conditions of the vb_loads. The schemes, the splitting of steps at
 * the corners of the loads and the one-sided load values there are those of
 * vibra/response/transient.h (newmark, hht), in acceleration form:
 *
 *   x̃ = x + h v + h²(½ − β) a,  ṽ = v + h(1 − γ) a,
 *   [M + (1+α)(γh C + βh² K)] a₁ = (1+α)(f₁ − C ṽ − K x̃) − α(f₀ − C v − K x),
 *   x₁ = x̃ + βh² a₁,  v₁ = ṽ + γh a₁          (α = 0: Newmark)
 *
 * The effective matrix is factored once per step length (the output step,
 * and the pieces of steps split at load corners: a few cached factors) by a
 * sparse Cholesky factorisation (vibra/base/sparse.h; LDLᵀ if it is not
 * positive definite), so a step costs two sparse products and one pair of
 * triangular solves: O(nnz(L)). The state is three n-vectors; results stream
 * to a vb_transient_sink with only the selected DOFs, so no n × steps history
 * is ever held.
 *
 * Massless DOFs (empty rows of M) keep their equations: the effective matrix
 * stays nonsingular (its massless block is βh²(1+α)K_mm + ...). The initial
 * acceleration solves M_rr a_r = f_r − (C v + K x)_r on the DOFs with mass, and
 * the massless DOFs start on their static constraint K_mm y_m = −K_mr y_r (y =
 * x, v, a; x with the force on them), so an undamped massless DOF follows
 * x_m = −K_mm⁻¹(K_mr x_r − f_m) at every step, as the dense path's Guyan
 * condensation gives it; with dampers on massless DOFs the sparse path solves
 * the uncondensed equations exactly where condensation approximates C.
 *
 * Unlike the dense driver, no highest-mode step rule is applied (it would need
 * the largest eigenvalue): only the unconditionally stable parameters are
 * accepted (Newmark 2β ≥ γ ≥ ½; HHT always), and harmonic loads keep the
 * steps_per_period rule.
 *
 * The caller owns loads, sink data and out_dofs; nothing is kept after the call.
 *
 * Validated (tests/response/test_transient_sparse.c) against the dense Newmark
 * and HHT of vibra/response/transient.h on example models (1e-10 relative),
 * second-order convergence against a closed form, and the energy conservation
 * of undamped average-acceleration Newmark.
 */
#ifndef VIBRA_TRANSIENT_SPARSE_H
#define VIBRA_TRANSIENT_SPARSE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/base/progress.h"
#include "vibra/model/load.h"
#include "vibra/model/system.h"
#include "vibra/response/transient.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_transient_sparse_opts {
    vb_transient_method method; /* VB_TRANSIENT_NEWMARK (default) or VB_TRANSIENT_HHT */
    double duration_s;          /* > 0, default 1 */
    double dt_s;                /* output and step interval, 0 < dt <= duration, default 1e-3;
                                   reduced to duration/ceil(duration/dt) */
    double beta, gamma;         /* Newmark, default 1/4 and 1/2 (2β ≥ γ ≥ ½ required) */
    double alpha;               /* HHT, in [−1/3, 0], default −0.05 */
    double steps_per_period;    /* a harmonic load needs dt <= period/steps_per_period;
                                   default 10, 0 disables */
    size_t n_out;               /* DOFs reported to the sink; 0 (default): every kept DOF */
    const long *out_dofs;       /* n_out model DOF indices, in the order the sink gets them */
    vb_progress progress;       /* reports steps done of the total; default none */
} vb_transient_sparse_opts;

vb_transient_sparse_opts vb_transient_sparse_opts_default(void);

/* Integrate and stream to sink: x, v, a at the n_out selected DOFs (or all
 * sys->n kept DOFs, in kept order) at t = 0, dt, ..., duration. A sink
 * returning non-zero stops the run with that status.
 * Errors: VB_ERANGE for duration, dt, β, γ, α out of range or a step too long
 * for a harmonic load; VB_EUNSUPPORTED for another method or conditionally
 * stable Newmark parameters; VB_EINVAL for a bad output DOF; VB_EMODEL
 * (located at its line) for an initial condition on a massless DOF;
 * VB_ENOTPOSDEF if M on the DOFs with mass is not positive definite;
 * VB_ESINGULAR if the massless block of K or the effective matrix is singular;
 * VB_ENOMEM. */
int vb_transient_sparse_solve(const vb_sparse_system *sys, const vb_loads *loads,
                              const vb_transient_sparse_opts *opts, vb_transient_sink sink,
                              void *user, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
