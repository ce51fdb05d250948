/*
 * csc_sum.c: union patterns and linear combinations of symmetric CSC matrices
 * (see csc_sum_impl.h).
 *
 * The union is made by vb_csc_from_triplets on the terms' entries (both
 * triangles for full storage) with zero values, which sorts and merges them;
 * each entry's position is then found by binary search in its column.
 * Cost O(nnz log nnz_col), memory O(nnz) triplets once.
 */
#include "response/csc_sum_impl.h"

#include <stdlib.h>
#include <string.h>

#include "vibra/base/alloc.h"

void vb_csc_sum_free(vb_csc_sum *s)
{
    if (!s) return;
    vb_csc_free(s->pat);
    for (size_t t = 0; t < VB_CSC_SUM_MAX; t++)
        free(s->pos[t]), free(s->mirror[t]);
    memset(s, 0, sizeof *s);
}

/* Position of (i, j) in pat, which holds it. */
static int64_t find(const vb_csc *pat, int64_t i, int64_t j)
{
    int64_t lo = pat->colptr[j], hi = pat->colptr[j + 1] - 1;
    while (lo < hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if (pat->rowind[mid] < i)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

static int check_terms(size_t n_terms, const vb_csc *const *terms, size_t *n, size_t *nt,
                       int full, vb_error *err)
{
    *n = 0, *nt = 0;
    int any = 0;
    if (n_terms == 0 || n_terms > VB_CSC_SUM_MAX)
        return vb_error_set(err, VB_EINVAL, "a sparse sum takes 1 to %d terms",
                            (int)VB_CSC_SUM_MAX);
    for (size_t t = 0; t < n_terms; t++) {
        const vb_csc *a = terms[t];
        if (!a) continue;
        if (!a->symmetric || a->n_rows != a->n_cols || (any && a->n_rows != *n))
            return vb_error_set(err, VB_EINVAL,
                                "sparse sum: the matrices must be square, symmetric and of one "
                                "size");
        *n = a->n_rows, any = 1;
        *nt += full ? 2 * a->nnz : a->nnz;
    }
    if (!any) return vb_error_set(err, VB_EINVAL, "sparse sum: no matrix given");
    return VB_OK;
}

/* The triplets of every term (mirrored too when full), values zero. */
static void gather(size_t n_terms, const vb_csc *const *terms, int full, int64_t *row, int64_t *col,
                   size_t *nt)
{
    size_t k = 0;
    for (size_t t = 0; t < n_terms; t++) {
        const vb_csc *a = terms[t];
        for (size_t j = 0; a && j < a->n_cols; j++)
            for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
                row[k] = a->rowind[p], col[k++] = (int64_t)j;
                if (full && a->rowind[p] != (int64_t)j) row[k] = (int64_t)j, col[k++] = a->rowind[p];
            }
    }
    *nt = k;
}

static int map_term(vb_csc_sum *s, size_t t, int full)
{
    const vb_csc *a = s->term[t];
    size_t nz = a->nnz ? a->nnz : 1;
    s->pos[t] = vb_malloc(nz * sizeof(int64_t));
    if (full) s->mirror[t] = vb_malloc(nz * sizeof(int64_t));
    if (!s->pos[t] || (full && !s->mirror[t])) return VB_ENOMEM;
    for (size_t j = 0; j < a->n_cols; j++)
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
            int64_t i = a->rowind[p];
            s->pos[t][p] = find(s->pat, i, (int64_t)j);
            if (full) s->mirror[t][p] = i == (int64_t)j ? -1 : find(s->pat, (int64_t)j, i);
        }
    return VB_OK;
}

int vb_csc_sum_init(vb_csc_sum *s, size_t n_terms, const vb_csc *const *terms, int full,
                    vb_error *err)
{
    memset(s, 0, sizeof *s);
    size_t n, nt;
    int st = check_terms(n_terms, terms, &n, &nt, full, err);
    if (st) return st;
    int64_t *row = vb_malloc((nt ? nt : 1) * sizeof *row);
    int64_t *col = vb_malloc((nt ? nt : 1) * sizeof *col);
    double *val = vb_calloc(nt ? nt : 1, sizeof *val);
    if (!row || !col || !val) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (st == VB_OK) {
        gather(n_terms, terms, full, row, col, &nt);
        st = vb_csc_from_triplets(n, n, !full, nt, row, col, val, &s->pat, err);
    }
    free(row), free(col), free(val);
    s->n_terms = n_terms;
    for (size_t t = 0; st == VB_OK && t < n_terms; t++) {
        s->term[t] = terms[t];
        if (terms[t] && map_term(s, t, full)) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    if (st) vb_csc_sum_free(s);
    return st;
}

void vb_csc_sum_values(const vb_csc_sum *s, const double *coef, double *values)
{
    memset(values, 0, s->pat->nnz * sizeof *values);
    for (size_t t = 0; t < s->n_terms; t++) {
        const vb_csc *a = s->term[t];
        if (!a || coef[t] == 0) continue;
        double c = coef[t];
        for (size_t p = 0; p < a->nnz; p++) {
            double v = c * a->values[p];
            values[s->pos[t][p]] += v;
            if (s->mirror[t] && s->mirror[t][p] >= 0) values[s->mirror[t][p]] += v;
        }
    }
}
