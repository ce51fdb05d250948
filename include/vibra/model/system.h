/*
 * vibra/model/system.h: a model assembled into M, C, K (vb_system), and the
 * condensation that maps its DOFs back to the model's.
 *
 * vb_model_assemble turns a model into a vb_system: dense column-major M, C, K
 * over the DOFs that carry mass. Massless DOFs are condensed out statically
 * (Guyan): K_c = K_rr - K_rm K_mm^-1 K_mr, and C_c = T' C T with the same
 * transformation T = [I; -K_mm^-1 K_mr], which is exact for K and the usual
 * approximation for C. The recovery matrix R = -K_mm^-1 K_mr is kept so that
 * responses can be recovered at every DOF (vb_system_expand).
 * Rigid gear meshes are constraints applied first: each driven DOF turns as
 * a fixed multiple of an independent one (theta_d = gear_ratio · theta_root),
 * so M, C, K are G' M G, G' C G, G' K G over the independent DOFs before the
 * condensation, and T = G [I; R] overall. Every DOF so removed is listed in
 * sys->geared, and the functions below include it.
 * The caller owns the vb_system and frees it with vb_system_free.
 *
 * A model DOF is either retained (index i in sys->dof) or condensed (index k
 * in sys->massless, displacement R(k,:) · x). vb_system_t_row and
 * vb_system_t_apply_transpose apply rows of T and Tᵀ vector by vector without
 * allocating, for use inside time steps. Validated (tests/model/test_load.c,
 * tests/modal/test_modal.c) against closed-form chains.
 */
#ifndef VIBRA_SYSTEM_H
#define VIBRA_SYSTEM_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/model/model.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* The assembled system over the n DOFs that carry mass (column-major n×n). */
typedef struct vb_system {
    size_t n;                /* retained (massive) DOFs */
    size_t n_full;           /* all DOFs of the model */
    size_t *dof;             /* dof[i]: model DOF index of retained DOF i */
    vb_dof_kind *kind;       /* kind[i] of retained DOF i */
    double *M, *C, *K;       /* n×n, column-major; C includes the damping model */
    size_t n_massless;       /* condensed (massless) DOFs */
    size_t *massless;        /* massless[i]: model DOF index of condensed DOF i */
    double *R;               /* n_massless×n: condensed displacements = R · retained ones
                                (R = -K_mm^-1 K_mr); see vb_system_expand */
    double *r;               /* n: ground-motion influence vector, 1 on translational DOFs */
    size_t n_geared;         /* DOFs removed by rigid gear meshes */
    size_t *geared;          /* geared[j]: model DOF index of removed DOF j */
    size_t *gear_root;       /* gear_root[j]: model DOF (retained or massless) it follows */
    double *gear_ratio;      /* theta of geared[j] = gear_ratio[j] * theta of gear_root[j] */
    int has_damping;         /* 1 if C is not identically zero */
    int damping_model_modal; /* 1 if C came (partly) from modal ratios */
    double loss_factor;      /* hysteretic loss factor of the model (frequency domain) */
} vb_system;

/* Validate (see vb_model_validate) and assemble model into sys. Fails with
 * VB_ESINGULAR if the massless part cannot be condensed (a massless node with
 * no path to a massive DOF or ground), VB_EMODEL for an invalid model (a loop
 * of rigid gear meshes included) or a
 * modal-damping list whose length is neither 1 nor the number of modes. */
int vb_model_assemble(vb_model *model, vb_system *sys, vb_error *err);
void vb_system_free(vb_system *sys);

/* Responses at every model DOF from responses at the retained DOFs:
 * Y (n_full×ncols, column-major, rows in model DOF order) = T X for X
 * (n×ncols), where T = [I; R] in model order. Cost O(n_full·ncols) plus
 * O(n_massless·n·ncols) for the condensed rows; allocates nothing. */
void vb_system_expand(const vb_system *sys, size_t ncols, const double *X, double *Y);

/* Total translational mass r' M r, kg. */
double vb_system_total_mass(const vb_system *sys);

/* Row d of T (n entries): the retained displacements' weights in model DOF d. */
void vb_system_t_row(const vb_system *sys, long d, double *row);

/* f (n) = Tᵀ g for g at every model DOF (n_full): forces onto the retained DOFs. */
void vb_system_t_apply_transpose(const vb_system *sys, const double *g, double *f);

/* (T r)_d: how model DOF d moves when the ground translates by 1 (1 for a
 * translational DOF, 0 for a rotation). */
double vb_system_influence(const vb_system *sys, long d);

/* Natural frequencies ω_r (rad/s) of the elastic undamped modes into omega
 * (sys->n entries, ascending; 0 for rigid and unstable modes). */
int vb_system_natural_omega(const vb_system *sys, double *omega, vb_error *err);

/* A model assembled in sparse form, for models too large for dense storage.
 * Unlike vb_system nothing is condensed: every DOF but those removed by rigid
 * gear meshes is kept (massless DOFs included, where M has an empty row and
 * column), so the sparsity survives; solvers handle a singular M exactly
 * (shift-invert eigensolvers never invert M; direct FRF solves keep the
 * massless equations as constraints). M, K (and C when the model has damping)
 * are symmetric CSC with the upper triangle stored. Modal damping ratios
 * cannot be a sparse C: they stay in zeta_modal for the modal solvers. */
typedef struct vb_sparse_system {
    size_t n;               /* DOFs kept */
    size_t n_full;          /* all DOFs of the model */
    size_t *dof;            /* dof[i]: model DOF index of kept DOF i */
    vb_dof_kind *kind;      /* kind of kept DOF i */
    vb_csc *M, *K;          /* n×n symmetric */
    vb_csc *C;              /* n×n symmetric (element dampers + Rayleigh + matrices' C); NULL if none */
    double *r;              /* n: ground-motion influence vector, 1 on translational DOFs */
    size_t n_massless;      /* kept DOFs with no mass (empty row of M) */
    int has_damping;        /* 1 if C is not NULL */
    size_t n_zeta_modal;    /* modal damping ratios of the model (0 if none) */
    const double *zeta_modal; /* points into the model's damping.zeta (not owned) */
    double loss_factor;     /* hysteretic loss factor (frequency domain) */
} vb_sparse_system;

/* Validate and assemble model into sys in sparse form (see vb_sparse_system):
 * memory O(nnz). Elements, stiffness blocks, flexible gear meshes and the
 * model's whole matrices are stamped as triplets; rigid gear meshes are
 * VB_EUNSUPPORTED in sparse form for now. */
int vb_model_assemble_sparse(vb_model *model, vb_sparse_system *sys, vb_error *err);
void vb_sparse_system_free(vb_sparse_system *sys);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
