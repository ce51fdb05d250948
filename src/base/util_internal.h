/*
 * util_internal.h: small helpers shared inside the library only (not installed).
 *
 * A *_internal.h header is library-internal: any area at the same or a higher
 * rank may include it (tests/layering.sh checks the ranks), it is never
 * installed and its functions are hidden in the shared library. A *_impl.h
 * header stays inside its own folder.
 */
#ifndef VIBRA_UTIL_INTERNAL_H
#define VIBRA_UTIL_INTERNAL_H

#include <stddef.h>

#define VB_PI     3.14159265358979323846
#define VB_TWO_PI (2.0 * VB_PI)

/* Column-major element (i, j) of a matrix with leading dimension ld. */
#define VB_AT(a, ld, i, j) ((a)[(size_t)(j) * (size_t)(ld) + (size_t)(i)])

/* OpenMP pragmas that vanish (without unknown-pragma warnings) when the
 * compiler has no OpenMP: VB_OMP("omp simd"). */
#ifdef _OPENMP
#define VB_OMP(x) _Pragma(x)
#else
#define VB_OMP(x)
#endif

/* malloc'ed copy of s, NULL if s is NULL or memory is short. */
char *vb_util_strdup(const char *s);

/* Grow *p (holding *cap items of size item_size) to at least need items,
 * doubling. Returns VB_OK or VB_ENOMEM (then *p is unchanged). */
int vb_util_grow(void **p, size_t *cap, size_t need, size_t item_size);

/* 1 if the n×n column-major A is diagonal: every off-diagonal |a_ij| <=
 * rtol · max |a_ii| (rtol = 0: exactly zero off the diagonal). */
int vb_util_is_diagonal(size_t n, const double *A, double rtol);

/* calloc of n doubles that returns NULL for n == 0 as well as for no memory;
 * callers test n > 0 first. */
double *vb_util_zeros(size_t n);

#endif
