/*
 * vibra/nonlinear/hbm.h: periodic responses of a nonlinear system by multi-
 * harmonic balance (HBM), continued in the forcing frequency by pseudo-
 * arclength continuation, with stability (Hill's method or the monodromy
 * matrix) and bifurcation detection.
 *
 * Unknowns. With the forcing frequency Ω and the sub-harmonic order ν (1, or
 * N for period-N responses), the base frequency is w = Ω/ν and every retained
 * DOF i is expanded as
 *   x_i(t) = c0_i + Σ_{h=1..H} (a_hi cos hwt + b_hi sin hwt).
 * The coefficient vector X has L = 2H + 1 blocks of n entries:
 *   X[k·n + i], k = 0: c0, k = 2h − 1: a_h, k = 2h: b_h.
 * Residual (Galerkin projection of M x'' + C x' + K x + f_nl = F(t)):
 *   R_0   = K c0 + F_0(f_nl) − f_static,
 *   R_a,h = (K − h²w²M) a_h + hwC b_h + F_a,h(f_nl) − [h = ν](f_cos + Ω² u_cos),
 *   R_b,h = (K − h²w²M) b_h − hwC a_h + F_b,h(f_nl) − [h = ν](f_sin + Ω² u_sin),
 * with the forcing of vibra/nonlinear/nl_system.h. Alternating frequency–time
 * (AFT): x(t_j) and x'(t_j) at N_t equidistant samples over one base period by
 * inverse real FFTs, the element forces there (vb_nl_element_force), and their
 * Fourier coefficients F_0 = mean, F_a,h = (2/N_t) Σ f cos, F_b,h = (2/N_t) Σ f sin
 * by a forward real FFT (FFTW r2c/c2r, plans made once in vb_hbm_create with
 * FFTW_ESTIMATE; unnormalised transforms, scaled as just written). N_t avoids
 * aliasing for polynomial laws of degree p: N_t >= 2(p + 1)H + 1 (cubic and Van
 * der Pol p = 3, polynomial its degree; the exact bound is (p + 1)H + 1, the
 * factor 2 is margin), p = 7 for the non-polynomial laws (qzs, gap, friction,
 * quadratic damping, belt: their aliasing error falls with N_t but never
 * vanishes), at least 64, rounded up to a power of two.
 * Jacobians are analytic: ∂F/∂X is the discrete Galerkin projection
 * E diag(∂f/∂Δ) D + w E diag(∂f/∂Δ̇) D ∇ (D: coefficients → samples, E: its
 * inverse projection, ∇: d/dθ on coefficients) assembled from the DFT of the
 * sampled derivatives (products of harmonics are sums of harmonics), so it is
 * exactly the derivative of the discrete residual; ∂R/∂Ω likewise.
 *
 * Continuation (vb_hbm_cont_*, the shape of GSL's multiroot solvers: create,
 * set, iterate, free). Unknowns y = (X/x_ref, Ω/Ω_ref), scaled by the start
 * point's amplitude and frequency; a tangent predictor y + s t (t from the
 * bordered Jacobian [J_X J_Ω; t_prevᵀ] t = [0; 1], normalised, oriented along
 * t_prev), a Newton corrector on the augmented system [R; tᵀ(y − y_pred)] = 0
 * (the pseudo-arclength condition: turning points pass because the Jacobian
 * stays regular at folds). A step is accepted when the tangent turned by less
 * than acos(0.99) ≈ 8°. Step control: s × grow after convergence in at
 * most 4 iterations, s / 2 after a failed corrector, between ds_min and
 * ds_max; the last point lands exactly on the range end (a Newton solve at
 * fixed Ω). The start is a Newton solve at Ω_start from the underlying linear
 * solution.
 *
 * Stability (vb_hbm_hill). Hill's method: a perturbation e^{σt} p(t) with p
 * in the same Fourier basis gives the quadratic eigenproblem
 *   (J_X + σ Δ1 + σ² Δ2) p = 0,  Δ2 = I_L ⊗ M,  Δ1 = 2w(∇ ⊗ M) + I_L ⊗ C + E diag(∂f/∂Δ̇) D,
 * solved as a 2nL linear eigenproblem (dgeev). Of its 2nL eigenvalues the 2n
 * with the smallest |Im σ| are the Floquet exponents (the imaginary-part
 * criterion of Moore 2005; the others are the same exponents shifted by ikw
 * plus truncation artefacts, which sit at large |Im σ|), multipliers
 * λ = exp(σ 2π/w). The monodromy alternative integrates the variational
 * equations over one period from the HBM state at t = 0 (vb_nl_monodromy).
 *
 * Bifurcations between neighbouring branch points: a sign change of dΩ/ds is a
 * fold; otherwise a change of vb_floquet_classify's count of real multipliers
 * > 1 is a symmetry-breaking (branch) point, of real ones < −1 a period
 * doubling, of complex pairs a Neimark–Sacker bifurcation. Each is located by
 * the Illinois (regula falsi) method on its test function along the arclength
 * (dΩ/ds, or the modulus − 1 of the multiplier that crossed).
 *
 * References: M. Krack, J. Gross, Harmonic Balance for Nonlinear Vibration
 * Problems, Springer 2019 (AFT, continuation, NLvib); G. Moore, Floquet theory
 * as a computational tool, SIAM J. Numer. Anal. 42 (2005) 2522; A. Lazarus,
 * O. Thomas, A harmonic-based method for computing the stability of periodic
 * solutions of dynamical systems, C. R. Mécanique 338 (2010) 510; T. Detroux
 * et al., The harmonic balance method for bifurcation analysis, CMAME 296
 * (2015) 18.
 *
 * Ownership: vb_hbm_create's solver keeps pointers to the system (which must
 * outlive it); vb_hbm_branch results are the caller's, freed by
 * vb_hbm_branch_free. Not thread-safe per solver: one vb_hbm per thread.
 *
 * Validated in tests/nonlinear/test_hbm*.c against the single-term cubic of the
 * Duffing oscillator (H = 1, to 1e-10, folds to 1e-8), long time integration
 * at stable points (1e-6; 1-DOF and 2-DOF), convergence in H, finite
 * differences of the Jacobians, Hill against monodromy multipliers (1e-8),
 * NLvib's Duffing example, a 1/3 sub-harmonic confirmed as a period-3 orbit,
 * period doublings (monodromy multiplier at −1, a period-2 orbit of the
 * flow), symmetry breaking (+1 on a branch without even harmonics),
 * Neimark–Sacker points of the forced Van der Pol oscillator at the averaging
 * amplitude √2, and backbones against the exact elliptic-integral period.
 */
#ifndef VIBRA_HBM_H
#define VIBRA_HBM_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/base/progress.h"
#include "vibra/nonlinear/floquet.h"
#include "vibra/nonlinear/nl_system.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_hbm_floquet {
    VB_HBM_FLOQUET_NONE,      /* no stability */
    VB_HBM_FLOQUET_HILL,      /* Hill's method (default) */
    VB_HBM_FLOQUET_MONODROMY, /* monodromy matrix of one period of the flow */
    VB_HBM_FLOQUET_BOTH       /* both; Hill decides, the difference is reported */
} vb_hbm_floquet;

typedef struct vb_hbm_opts {
    size_t harmonics;   /* H >= 1, default 7 */
    size_t subharmonic; /* ν >= 1: base frequency Ω/ν (period-ν responses), default 1;
                           H >= ν is needed (the forcing is harmonic ν) */
    size_t samples;     /* AFT samples per period; 0 (default): chosen as above; else
                           >= 2H + 1 */
    double tol; /* Newton: ‖R‖₂ <= tol · r_ref (r_ref = ‖forcing‖ + ‖K X‖ at the
                   start), default 1e-11 */
    size_t max_newton;      /* Newton iterations per corrector, default 12 */
    double ds;              /* initial step in scaled arclength, 0 (default): 1/50 of the
                               range in Ω/Ω_ref */
    double ds_min, ds_max;  /* 0 (default): ds/1e4 and 20·ds */
    double grow;            /* step growth after fast convergence, default 1.5 */
    size_t max_points;      /* VB_EMAXSTEPS beyond it, default 20000 */
    vb_hbm_floquet floquet; /* default VB_HBM_FLOQUET_HILL */
    double floquet_tol;     /* vb_floquet_classify's tol, default 1e-6 */
    int locate;             /* 1 (default): detect and locate bifurcations */
    double flow_rtol;       /* monodromy integration tolerances, default 1e-10 */
    double flow_atol;       /*   and 1e-12 */
    vb_progress progress;   /* branch points so far (total 0: not known ahead), after each
                               continuation step of vb_hbm_branch_solve; default none */
} vb_hbm_opts;

vb_hbm_opts vb_hbm_opts_default(void);

typedef struct vb_hbm vb_hbm;

/* A solver for nls (periodic forcing required: VB_EUNSUPPORTED otherwise, and
 * for exact Coulomb friction, whose force has no derivative; VB_EMODEL naming
 * file, line and key for a friction element with regularisation 0).
 * VB_EINVAL for H < 1, ν < 1, H < ν, samples < 2H + 1. */
int vb_hbm_create(const vb_nl_system *nls, const vb_hbm_opts *opts, vb_hbm **out, vb_error *err);
void vb_hbm_free(vb_hbm *hbm);

/* Sizes: n·(2H + 1) coefficients; the AFT sample count N_t. */
size_t vb_hbm_size(const vb_hbm *hbm);
size_t vb_hbm_samples(const vb_hbm *hbm);

/* R (size), and when not NULL J = ∂R/∂X (size × size, column-major) and
 * dR = ∂R/∂Ω (size), at coefficients X and forcing frequency omega > 0. */
void vb_hbm_residual(vb_hbm *hbm, const double *X, double omega, double *R, double *J, double *dR);

/* Newton at fixed omega from X (in/out). VB_ENOCONV with the residual and the
 * iteration count when ‖R‖ > tol · r_ref after max_newton iterations (with
 * step halving on growth). *res_norm (may be NULL) gets ‖R‖₂. */
int vb_hbm_solve(vb_hbm *hbm, double omega, double *X, double *res_norm, vb_error *err);

/* The underlying linear solution at omega (every element force left out). */
void vb_hbm_linear_guess(const vb_hbm *hbm, double omega, double *X);

/* A start on a sub-harmonic branch (ν > 1), where the linear solution has no
 * Ω/ν content and Newton from it stays on the period-1 solution: the linear
 * solution plus amp·cos(w t + φ) on DOF dof for φ = 0, 30, ..., 330 degrees,
 * each polished by vb_hbm_solve; the first whose harmonic-1 amplitude on dof
 * exceeds amp/100 is returned in X. VB_ENOCONV if none converges so. */
int vb_hbm_seed_subharmonic(vb_hbm *hbm, double omega, size_t dof, double amp, double *X,
                            vb_error *err);

/* Floquet multipliers (2n, sorted by decreasing modulus) of the periodic
 * solution X at omega by Hill's method or by the monodromy matrix (method
 * HILL or MONODROMY). */
int vb_hbm_multipliers(vb_hbm *hbm, vb_hbm_floquet method, const double *X, double omega,
                       double *mult_re, double *mult_im, vb_error *err);

/* x_i(t) and its largest |x_i| over one period, found between the AFT samples
 * (Newton on dx/dθ = 0 from every local maximum of the sampled |x|). */
double vb_hbm_eval(const vb_hbm *hbm, const double *X, size_t dof, double theta);
double vb_hbm_max_abs(const vb_hbm *hbm, const double *X, size_t dof);
/* The state y = (x(0), x'(0)) (2n) of the periodic solution X at omega at t = 0,
 * the start of one period of the flow (vibra/nonlinear/nl_flow.h). */
void vb_hbm_initial_state(const vb_hbm *hbm, const double *X, double omega, double *y);
/* θ = w t, the phase of the base frequency (x at time t is vb_hbm_eval(.., w t)). */

/* ---- continuation (create, set, iterate, free) ---- */

/* Start at omega_start (Newton from the linear solution: VB_ENOCONV naming the
 * residual if it fails) heading for omega_end; both > 0 (VB_EINVAL). */
int vb_hbm_cont_set(vb_hbm *hbm, double omega_start, double omega_end, vb_error *err);
/* The same from the guess X0 (size entries; NULL: the linear solution). */
int vb_hbm_cont_set_from(vb_hbm *hbm, const double *X0, double omega_start, double omega_end,
                         vb_error *err);
/* One predictor–corrector step (halving the step until the corrector
 * converges: VB_ENOCONV below ds_min). Returns VB_OK; vb_hbm_cont_done tells
 * when the range end has been reached (the last point sits on it). */
int vb_hbm_cont_iterate(vb_hbm *hbm, vb_error *err);
int vb_hbm_cont_done(const vb_hbm *hbm);
/* The current point: coefficients (size, valid until the next call), Ω, and
 * dΩ/ds of the unit tangent in scaled coordinates; corrector iterations used. */
const double *vb_hbm_cont_point(const vb_hbm *hbm, double *omega, double *domega_ds,
                                size_t *iterations);

/* ---- the whole branch ---- */

typedef enum vb_hbm_bif_type {
    VB_HBM_BIF_FOLD,
    VB_HBM_BIF_PERIOD_DOUBLING,
    VB_HBM_BIF_SYMMETRY_BREAKING,
    VB_HBM_BIF_NEIMARK_SACKER
} vb_hbm_bif_type;

/* "fold", "period-doubling", "symmetry-breaking", "neimark-sacker". */
const char *vb_hbm_bif_name(vb_hbm_bif_type type);

typedef struct vb_hbm_bifurcation {
    vb_hbm_bif_type type;
    double omega_rad_s; /* forcing frequency at the located point */
    size_t after;       /* it lies between branch points after and after + 1 */
    double *a1;         /* n: first-harmonic (forcing harmonic) amplitude per DOF (owned) */
    double *xmax;       /* n: max |x_i(t)| there (owned) */
    double *coeffs;     /* n·L coefficients there (owned) */
} vb_hbm_bifurcation;

typedef struct vb_hbm_branch {
    size_t n;           /* retained DOFs */
    size_t harmonics;   /* H */
    size_t subharmonic; /* ν */
    size_t samples;     /* N_t */
    vb_hbm_floquet floquet;
    size_t n_points;
    double *omega_rad_s;       /* n_points */
    double *coeffs;            /* n_points × n·L: point p at coeffs + p·n·L */
    double *a1;                /* n_points × n: √(a_ν² + b_ν²) per DOF */
    double *xmax;              /* n_points × n: max |x_i(t)| */
    int *stable;               /* n_points: 1 stable, 0 unstable, -1 not computed */
    double *mult_re, *mult_im; /* n_points × 2n multipliers (NULL without stability) */
    double *mono_diff;    /* BOTH: n_points, | max|λ| Hill − max|λ| monodromy | (else NULL) */
    double max_mono_diff; /* BOTH: largest of mono_diff away from bifurcations; else 0 */
    size_t n_bif;
    vb_hbm_bifurcation *bif;
    size_t newton_iterations; /* total corrector iterations along the branch */
} vb_hbm_branch;

/* Continue from omega_start to omega_end, with stability and bifurcations as
 * opts said. Errors of vb_hbm_cont_set / _iterate / vb_hbm_multipliers. On
 * failure the branch holds nothing. */
int vb_hbm_branch_solve(vb_hbm *hbm, double omega_start, double omega_end, vb_hbm_branch *out,
                        vb_error *err);
/* The same from the guess X0 at omega_start (NULL: the linear solution). */
int vb_hbm_branch_solve_from(vb_hbm *hbm, const double *X0, double omega_start, double omega_end,
                             vb_hbm_branch *out, vb_error *err);
void vb_hbm_branch_free(vb_hbm_branch *b);

/* ---- backbone curves (nonlinear normal modes) ----
 *
 * The unforced conservative system (C, every velocity-dependent element and
 * the loads left out) has one-parameter families of periodic orbits, the
 * nonlinear normal modes, each growing out of a linear mode r. Unknowns: the
 * coefficients X and the frequency w; the phase is fixed by b_1 = 0 on the
 * reference DOF d, the family parameter by a_1 = a on it; the HB equations
 * of a conservative system are one short of determining them (energy is
 * conserved), which the unfolding term ξ M x' removes (ξ is an unknown that
 * stays 0 on the solution; F. J. Muñoz-Almaraz et al., Physica D 181 (2003) 1).
 * Newton from the previous point extrapolated linearly in a; the first point
 * starts from the linear mode shape a φ_r / φ_r[d] at ω_r. With a cubic spring
 * the backbone tends to ω² = k/m + ¾(k3/m)a² (single term) and, with many
 * harmonics, to the exact period of the conservative oscillator (tested
 * against the elliptic-integral period). */
typedef struct vb_hbm_backbone {
    size_t n, harmonics, n_points;
    size_t mode, dof;    /* linear mode (0-based, ascending ω) and reference DOF */
    double *omega_rad_s; /* n_points: frequency w of the free vibration */
    double *a;           /* n_points: a_1 of the reference DOF (the parameter) */
    double *xmax;        /* n_points × n: max |x_i(t)| */
    double *coeffs;      /* n_points × n(2H + 1) */
    double max_xi;       /* largest |ξ| along the curve (a check: ~0) */
} vb_hbm_backbone;

/* n_points (>= 2) amplitudes a from a_start to a_end (both > 0) of mode
 * `mode` on DOF dof. VB_EINVAL for bad arguments or a mode without motion
 * on dof (or no elastic mode `mode`), VB_ENOCONV naming the amplitude where
 * Newton failed (after halving the step 8 times). The caller frees out with
 * vb_hbm_backbone_free. The solver must have subharmonic 1. */
int vb_hbm_backbone_solve(vb_hbm *hbm, size_t mode, size_t dof, double a_start, double a_end,
                          size_t n_points, vb_hbm_backbone *out, vb_error *err);
void vb_hbm_backbone_free(vb_hbm_backbone *bb);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
