/*
 * vibra/modal/modes_sparse.h: the lowest modes, or the modes in a frequency
 * band, of a large sparse model (vb_sparse_system) by shift-invert Lanczos.
 *
 * Solves K φ = λ M φ (λ = ω²) for a few eigenpairs with ARPACK's implicitly
 * restarted Lanczos (dsaupd/dseupd, mode 3): the operator is
 * OP = (K − σM)⁻¹ M, self-adjoint in the M inner product, whose largest
 * eigenvalues ν = 1/(λ − σ) belong to the λ nearest the shift σ. K − σM is
 * factored once by CHOLMOD (vibra/base/sparse.h); each Lanczos step costs one
 * sparse solve and one product with M. M may be singular (massless DOFs: the
 * infinite eigenvalues have ν = 0 and are never found; the start vector is
 * OP applied to a fixed vector, so it lies in the range of OP).
 *   Lowest N: σ < 0 slightly below the spectrum (σ = −shift_rel · g, g a
 *     Gershgorin bound of M⁻¹K over the DOFs with mass), so K − σM is positive
 *     definite even with rigid-body modes (Cholesky); with negative stiffness
 *     σ moves down until the Cholesky succeeds.
 *   Band [f_lo, f_hi] Hz: the Sturm counts (negative pivots of LDLᵀ of
 *     K − λ_lo M and K − λ_hi M, λ = (2πf)²) give how many eigenvalues the
 *     band holds; σ at the band's centre in λ makes those exactly the ones
 *     nearest σ, so ARPACK is asked for that many and the result is known
 *     complete (VB_ENOCONV when fewer converge).
 * Each mode carries its scaled residual
 *   ρ = ‖Kφ − λMφ‖₂ / ((‖K‖₁ + |λ| ‖M‖₁) ‖φ‖₂);
 * modes whose ρ exceeds opts.residual_tol make the solve fail (VB_ENOCONV).
 * Shapes are M-normalised (φᵀMφ = 1) with their largest entry positive.
 * Participation for ground motion: Γ_j = φ_jᵀ M r, effective mass Γ_j².
 * Memory: the factor (refused with VB_ENOMEM and the estimate, before the
 * numeric factorisation, when it exceeds the available memory), plus
 * n·(ncv + N) doubles of Lanczos basis and shapes; never n².
 *
 * The caller owns the vb_modes_sparse and frees it with vb_modes_sparse_free.
 * Validated (tests/modal/test_modes_sparse.c) against the closed form of a
 * fixed-edge rectangular lattice of masses and springs, the dense vb_modal_solve
 * (frequencies to 1e-10 relative, shapes by residual and M-orthogonality),
 * rigid-body modes of a free chain, and massless DOFs against the dense
 * condensed result.
 */
#ifndef VIBRA_MODAL_MODES_SPARSE_H
#define VIBRA_MODAL_MODES_SPARSE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/base/progress.h"
#include "vibra/modal/modal.h"
#include "vibra/model/system.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_modes_sparse_opts {
    /* Lowest n_modes modes (> 0), used when band_hz is not set. Default 10. */
    size_t n_modes;
    /* Band [f_lo, f_hi] Hz, 0 <= f_lo < f_hi, used when use_band = 1. Default unset. */
    int use_band;
    double band_hz[2];
    /* Lanczos vectors (ARPACK ncv); 0: max(3N, 20), at most n (3N restarts less
     * than 2N + 1 and takes fewer solves in all; see docs/modes.md). */
    size_t ncv;
    /* ARPACK restarts (iparam[2]). Default 1000. */
    size_t max_iter;
    /* ARPACK's relative tolerance on the Ritz values of OP; 0: machine precision.
     * Default 1e-12: the eigenvalue error is of the order of the residual squared, so
     * frequencies still agree to ~1e-13 (measured on the lattice), with a third
     * fewer solves than 0; the residual check below guards the shapes. */
    double tol;
    /* Relative size of the negative shift for the lowest modes: σ = −shift_rel · g. Default 1e-6.
     */
    double shift_rel;
    /* Largest accepted scaled residual ρ (see above). Default 1e-8. */
    double residual_tol;
    /* |λ| <= rigid_rtol · g is a rigid-body mode. Default 1e-9. */
    double rigid_rtol;
    /* Reports: done = operator applications, total = 0 (unknown). */
    vb_progress progress;
} vb_modes_sparse_opts;

vb_modes_sparse_opts vb_modes_sparse_opts_default(void);

typedef struct vb_modes_sparse {
    size_t n_modes;         /* modes found (ascending λ) */
    size_t n;               /* DOFs of the system (every model DOF kept) */
    vb_mode_kind *kind;     /* n_modes */
    double *lambda;         /* n_modes: ω², rad²/s² */
    double *omega_rad_s;    /* sqrt(|λ|): 0 for rigid; growth rate for unstable */
    double *freq_hz;        /* ω/2π; 0 for rigid and unstable */
    double *period_s;       /* 1/f; 0 for rigid and unstable */
    double *shape;          /* n×n_modes column-major, M-normalised, largest entry positive */
    double *participation;  /* n_modes: Γ_j */
    double *effective_mass; /* n_modes: kg */
    double *residual;       /* n_modes: scaled residual ρ_j */
    double total_mass;      /* rᵀ M r, kg */
    double sigma;           /* the shift used, rad²/s² */
    int band;               /* 1 if the modes are those of a band */
    double band_hz[2];      /* the band, when band = 1 */
    size_t sturm_count;     /* band: eigenvalues in it by the Sturm counts */
    size_t iterations;      /* ARPACK restarts */
    size_t op_applications; /* solves with the factor */
    size_t factor_bytes;    /* memory of the factor of K − σM */
    size_t ncv;             /* Lanczos vectors used */
} vb_modes_sparse;

/* The modes asked for in opts (NULL: the lowest 10) of sys. Errors:
 * VB_EINVAL (n_modes 0 or >= the DOFs with mass, a bad band), VB_ENOMEM
 * (with the estimate when the factor would not fit in memory), VB_ENOCONV
 * (ARPACK stopped short: the message says how many modes converged, after how
 * many iterations; or a residual above residual_tol), VB_ENOTPOSDEF /
 * VB_ESINGULAR (no usable shift), VB_ELAPACK (another ARPACK failure). */
int vb_modes_sparse_solve(const vb_sparse_system *sys, const vb_modes_sparse_opts *opts,
                          vb_modes_sparse *modes, vb_error *err);
void vb_modes_sparse_free(vb_modes_sparse *modes);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
