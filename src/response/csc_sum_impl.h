/*
 * csc_sum_impl.h: linear combinations c_0 A_0 + c_1 A_1 + c_2 A_2 of
 * symmetric CSC matrices on the union of their patterns (not installed; used by
 * frf_sparse.c and transient_sparse.c).
 *
 * vb_csc_sum_init builds the union pattern once, stored as the upper triangle
 * (full = 0: a symmetric vb_csc, as CHOLMOD takes it) or as both triangles
 * (full = 1: an unsymmetric vb_csc, as UMFPACK takes it), and for every stored
 * entry of each term where it lands (and, for full storage, where its mirror
 * lands). vb_csc_sum_values then fills the values of any combination in
 * O(nnz) without allocating, so a factorisation per frequency or per step size
 * only rewrites numbers. Explicit zeros of the terms stay in the pattern.
 */
#ifndef VIBRA_CSC_SUM_IMPL_H
#define VIBRA_CSC_SUM_IMPL_H

#include <stddef.h>
#include <stdint.h>

#include "vibra/base/error.h"
#include "vibra/base/sparse.h"

#define VB_CSC_SUM_MAX 3

typedef struct vb_csc_sum {
    vb_csc *pat;                          /* the union; values overwritten by _values */
    size_t n_terms;
    const vb_csc *term[VB_CSC_SUM_MAX];   /* NULL terms are skipped */
    int64_t *pos[VB_CSC_SUM_MAX];         /* entry p of term t lands at pat->values[pos[t][p]] */
    int64_t *mirror[VB_CSC_SUM_MAX];      /* full storage: where its mirror lands (-1 on the
                                             diagonal); NULL otherwise */
} vb_csc_sum;

/* Terms: n_terms (<= VB_CSC_SUM_MAX) square symmetric matrices of one size,
 * NULL allowed (at least one not NULL). VB_EINVAL for mismatched sizes or an
 * unsymmetric term, VB_ENOMEM. The terms must outlive s. */
int vb_csc_sum_init(vb_csc_sum *s, size_t n_terms, const vb_csc *const *terms, int full,
                    vb_error *err);
/* values (pat->nnz entries) = Σ coef[t] · term t (terms that are NULL ignored). */
void vb_csc_sum_values(const vb_csc_sum *s, const double *coef, double *values);
void vb_csc_sum_free(vb_csc_sum *s);

#endif
