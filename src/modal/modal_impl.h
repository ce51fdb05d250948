/*
 * modal_impl.h: modal routines shared inside the library (not installed).
 */
#ifndef VIBRA_MODAL_IMPL_H
#define VIBRA_MODAL_IMPL_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/model/model.h"

/* Generalised symmetric eigenproblem K φ = λ M φ (both n×n column-major, M
 * positive definite, inputs untouched). Fills lambda (n, ascending) and phi
 * (n×n, mass-normalised columns). Exploits structure: diagonal M is scaled
 * away (dsyevd, or dstevd when the scaled K is tridiagonal, as for chains);
 * otherwise dsygvd. */
int vb_modal_eig(size_t n, const double *M, const double *K, double *lambda, double *phi,
                 vb_error *err);

/* Add modal damping to sys->C: C += M Φ diag(2 ζ_j ω_j) Φᵀ M, with ζ_j =
 * zeta[0] when n_zeta == 1 and zeta[j] otherwise; rigid and unstable modes get
 * none. */
int vb_modal_damping_matrix(vb_system *sys, const double *zeta, size_t n_zeta, vb_error *err);

#endif
