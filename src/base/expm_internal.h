/*
 * expm_internal.h: the matrix exponential on caller workspace (library-internal, not installed), for
 * integrators that need e^A inside a step and must not allocate there.
 */
#ifndef VIBRA_EXPM_INTERNAL_H
#define VIBRA_EXPM_INTERNAL_H

#include <lapacke.h>
#include <stddef.h>

#include "vibra/base/error.h"

/* Doubles of workspace vb_expm_work needs for an n×n matrix. */
#define VB_EXPM_WORK(n) (8 * (n) * (n))

/* vb_expm (vibra/base/expm.h) with w of VB_EXPM_WORK(n) doubles and
 * ipiv of n entries from the caller; allocates nothing. E and A distinct. */
int vb_expm_work(size_t n, const double *A, double *E, double *w, lapack_int *ipiv, vb_error *err);

#endif
