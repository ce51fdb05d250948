/*
 * vibra/base/expm.h: the matrix exponential.
 *
 * vb_expm computes e^A by Padé 13 with scaling and squaring (N. J. Higham,
 * "The scaling and squaring method for the matrix exponential revisited",
 * SIAM J. Matrix Anal. Appl. 26(4), 2005); the exact-discretisation
 * integrator of vibra/response/transient.h is built on it. The caller owns A
 * and E.
 */
#ifndef VIBRA_EXPM_H
#define VIBRA_EXPM_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* e^A of the n×n column-major A into E (n×n). VB_EINVAL for n == 0,
 * VB_ENOMEM, VB_ESINGULAR if the Padé denominator is singular. Validated against rotations and nilpotent matrices
 * (tests/response/test_transient.c). */
int vb_expm(size_t n, const double *A, double *E, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
