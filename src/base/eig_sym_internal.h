/*
 * eig_sym_internal.h: the generalised symmetric eigenproblem, shared by the
 * model area (modal damping, natural frequencies of a vb_system) and the modal
 * area (library-internal, not installed; see util_internal.h).
 */
#ifndef VIBRA_EIG_SYM_INTERNAL_H
#define VIBRA_EIG_SYM_INTERNAL_H

#include <stddef.h>

#include "vibra/base/error.h"

/* Default relative size below which an eigenvalue counts as zero (a rigid
 * mode): |λ| <= rtol · max |λ| (vb_modal_opts.rigid_rtol). */
#define VB_EIG_RIGID_RTOL 1e-10

/* Generalised symmetric eigenproblem K φ = λ M φ (both n×n column-major, M
 * positive definite, inputs untouched). Fills lambda (n, ascending) and phi
 * (n×n, mass-normalised columns). Exploits structure: diagonal M is scaled
 * away (dsyevd, or dstevd when the scaled K is tridiagonal, as for chains);
 * otherwise dsygvd. VB_EINVAL for n == 0 or a non-finite entry, VB_ENOTPOSDEF
 * for an M that is not positive definite, VB_ELAPACK for no convergence. */
int vb_eig_sym_solve(size_t n, const double *M, const double *K, double *lambda, double *phi,
                     vb_error *err);

/* The size under which an eigenvalue of lambda (n) is zero (a rigid mode):
 * max(rigid_rtol, 100 n ε) · max |λ_j|. */
double vb_eig_sym_zero_tol(size_t n, const double *lambda, double rigid_rtol);

/* vb_eig_sym_solve, then ω_j = √λ_j (rad/s) into omega (n, ascending) for the
 * elastic modes and 0 for the rigid (|λ_j| <= vb_eig_sym_zero_tol) and unstable
 * (λ_j < 0) ones; phi (n×n) receives the mass-normalised shapes. */
int vb_eig_sym_omega(size_t n, const double *M, const double *K, double rigid_rtol,
                     double *omega, double *phi, vb_error *err);

#endif
