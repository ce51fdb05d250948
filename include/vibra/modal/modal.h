/*
 * vibra/modal/modal.h: natural frequencies, mode shapes, damped modes, participation.
 *
 * vb_modal_solve takes an assembled vb_system and fills a vb_modes: the
 * undamped modes of K φ = ω² M φ, ascending, mass-normalised (φᵀ M φ = 1),
 * each classified as elastic, rigid-body (ω = 0 within tolerance) or unstable
 * (ω² < 0 from negative stiffness; then omega_rad_s holds the growth rate
 * sqrt(-ω²) and no frequency is reported). When the system is damped, the
 * damped modes of M, C, K are added: natural frequency, damping ratio and
 * damped frequency per mode, from the state-space eigenproblem in modal
 * coordinates, so non-proportional damping works.
 *
 * Participation for ground motion along the translational DOFs (influence
 * vector r = 1 on each translational DOF): Γ_j = φ_jᵀ M r / φ_jᵀ M φ_j and
 * effective mass m_j = (φ_jᵀ M r)² / φ_jᵀ M φ_j, summing to rᵀ M r.
 *
 * The caller owns the vb_modes and frees it with vb_modes_free.
 *
 * Validated (tests/test_modal.c) against closed forms (SDOF, two-DOF, uniform
 * shear buildings n = 1..10), the scaled residual |KΦ - MΦΛ|/(|K||Φ| n ε) < 20
 * and |ΦᵀMΦ - I| < 1e-12 n, and the effective-mass sum.
 */
#ifndef VIBRA_MODAL_H
#define VIBRA_MODAL_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/model/system.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_mode_kind {
    VB_MODE_ELASTIC, /* ω > 0 */
    VB_MODE_RIGID,   /* ω = 0 within tolerance: a free-body motion */
    VB_MODE_UNSTABLE /* ω² < 0: divergent, from negative stiffness */
} vb_mode_kind;

typedef enum vb_damped_kind {
    VB_DAMPED_NONE,           /* no damping in the system */
    VB_DAMPED_UNDERDAMPED,    /* a complex pair: 0 <= zeta < 1 */
    VB_DAMPED_OVERDAMPED,     /* two real roots: zeta >= 1, damped frequency 0 */
    VB_DAMPED_NOT_OSCILLATORY /* rigid-body or unstable mode: zeta and frequency 0 */
} vb_damped_kind;

typedef struct vb_modal_opts {
    /* Relative tolerance for a rigid-body mode: |ω²| <= rigid_rtol · max|ω²|.
     * Default 1e-10 (raised to 100 n ε where that is larger). */
    double rigid_rtol;
    /* Compute damped modes when the system has damping. Default 1. */
    int damped;
} vb_modal_opts;

vb_modal_opts vb_modal_opts_default(void);

typedef struct vb_modes {
    size_t n;                    /* number of modes = retained DOFs */
    size_t n_full;               /* DOFs of the model, massless ones included */
    vb_mode_kind *kind;          /* n */
    double *lambda;              /* n: eigenvalues ω², rad²/s², ascending */
    double *omega_rad_s;         /* n: sqrt(|ω²|); 0 for rigid; growth rate for unstable */
    double *freq_hz;             /* n: ω/2π; 0 for rigid and unstable (writers print no
                                    frequency, JSON null, for an unstable mode) */
    double *period_s;            /* n: 1/f; 0 where there is no period (rigid, unstable) */
    double *shape;               /* n×n column-major: mode j in column j, at retained DOFs,
                                    mass-normalised, largest entry positive */
    double *shape_full;          /* n_full×n: the same modes at every model DOF (vb_system_expand);
                                    the same array as shape when no DOF is massless */
    double *participation;       /* n: Γ_j */
    double *effective_mass;      /* n: kg (0 contribution from rotational DOFs) */
    double total_mass;           /* rᵀ M r, kg */
    int damped;                  /* 1 if the damped arrays below are filled */
    vb_damped_kind *damped_kind; /* n */
    double *zeta;                /* n: damping ratio */
    double *damped_omega_n_rad_s; /* n: |λ| of the damped root (natural frequency) */
    double *damped_freq_hz;       /* n: Im λ / 2π */
    int proportional;             /* 1 if ΦᵀCΦ was diagonal (classical damping) */
} vb_modes;

/* Solve the modal problem of sys. opts may be NULL for the defaults.
 * Errors: VB_ENOTPOSDEF if M is not positive definite (with LAPACK's reason),
 * VB_ELAPACK if an eigensolver fails to converge, VB_ENOMEM. */
int vb_modal_solve(const vb_system *sys, const vb_modal_opts *opts, vb_modes *modes, vb_error *err);
void vb_modes_free(vb_modes *modes);

/* Name of a mode kind: "elastic", "rigid", "unstable". */
const char *vb_mode_kind_name(vb_mode_kind kind);
/* Name of a damped kind: "none", "underdamped", "overdamped", "not oscillatory". */
const char *vb_damped_kind_name(vb_damped_kind kind);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
