/*
 * sparse.c: compressed sparse column matrices (vibra/base/sparse.h): building
 * from triplets, products, lookup. The factorisations are in sparse_factor.c.
 *
 * Triplets are turned into CSC by a counting sort on the column and a sort of
 * each column's rows (insertion sort: a column of an assembled lumped or finite
 * element model holds a handful of entries), then duplicates are summed in
 * place. Cost O(nt + n_cols) plus the per-column sorts; memory nt entries.
 * Validated in tests/base/test_sparse.c against dense assembly of the same
 * triplets and by y = Ax against the dense product.
 */
#include "vibra/base/sparse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/alloc.h"

void vb_csc_free(vb_csc *a)
{
    if (!a) return;
    free(a->colptr);
    free(a->rowind);
    free(a->values);
    free(a);
}

static vb_csc *csc_alloc(size_t n_rows, size_t n_cols, size_t nnz)
{
    vb_csc *a = vb_calloc(1, sizeof *a);
    if (!a) return NULL;
    a->n_rows = n_rows;
    a->n_cols = n_cols;
    a->nnz = nnz;
    a->colptr = vb_calloc(n_cols + 1, sizeof *a->colptr);
    a->rowind = vb_malloc((nnz ? nnz : 1) * sizeof *a->rowind);
    a->values = vb_malloc((nnz ? nnz : 1) * sizeof *a->values);
    if (!a->colptr || !a->rowind || !a->values) {
        vb_csc_free(a);
        return NULL;
    }
    return a;
}

static int check_triplets(size_t n_rows, size_t n_cols, size_t nt, const int64_t *row,
                          const int64_t *col, const double *val, vb_error *err)
{
    for (size_t k = 0; k < nt; k++) {
        if (row[k] < 0 || (uint64_t)row[k] >= n_rows || col[k] < 0 || (uint64_t)col[k] >= n_cols)
            return vb_error_set(err, VB_EINVAL,
                                "sparse entry %zu: index (%lld, %lld) outside a %zu x %zu matrix",
                                k + 1, (long long)row[k], (long long)col[k], n_rows, n_cols);
        if (!isfinite(val[k]))
            return vb_error_set(err, VB_EINVAL, "sparse entry %zu (%lld, %lld): value not finite",
                                k + 1, (long long)row[k], (long long)col[k]);
    }
    return VB_OK;
}

/* Sort column entries [lo, hi) by row, carrying values (insertion sort). */
static void sort_column(int64_t *r, double *v, size_t lo, size_t hi)
{
    for (size_t i = lo + 1; i < hi; i++) {
        int64_t ri = r[i];
        double vi = v[i];
        size_t j = i;
        while (j > lo && r[j - 1] > ri) {
            r[j] = r[j - 1];
            v[j] = v[j - 1];
            j--;
        }
        r[j] = ri;
        v[j] = vi;
    }
}

/* Sum duplicate rows within each (sorted) column, compacting in place. */
static void sum_duplicates(vb_csc *a)
{
    size_t w = 0, start = 0;
    for (size_t j = 0; j < a->n_cols; j++) {
        size_t end = (size_t)a->colptr[j + 1];
        size_t col_start = w;
        for (size_t k = start; k < end; k++) {
            if (w > col_start && a->rowind[w - 1] == a->rowind[k]) {
                a->values[w - 1] += a->values[k];
            } else {
                a->rowind[w] = a->rowind[k];
                a->values[w] = a->values[k];
                w++;
            }
        }
        start = end;
        a->colptr[j + 1] = (int64_t)w;
    }
    a->nnz = w;
}

int vb_csc_from_triplets(size_t n_rows, size_t n_cols, int symmetric, size_t nt,
                         const int64_t *row, const int64_t *col, const double *val,
                         vb_csc **out, vb_error *err)
{
    *out = NULL;
    if (symmetric && n_rows != n_cols)
        return vb_error_set(err, VB_EINVAL, "a symmetric sparse matrix must be square (%zu x %zu)",
                            n_rows, n_cols);
    int st = check_triplets(n_rows, n_cols, nt, row, col, val, err);
    if (st) return st;
    vb_csc *a = csc_alloc(n_rows, n_cols, nt);
    if (!a) return vb_error_set(err, VB_ENOMEM, "out of memory for a sparse matrix of %zu entries", nt);
    a->symmetric = symmetric ? 1 : 0;
    for (size_t k = 0; k < nt; k++) {
        int64_t c = symmetric && row[k] > col[k] ? row[k] : col[k];
        a->colptr[c + 1]++;
    }
    for (size_t j = 0; j < n_cols; j++) a->colptr[j + 1] += a->colptr[j];
    int64_t *next = vb_malloc((n_cols ? n_cols : 1) * sizeof *next);
    if (!next) {
        vb_csc_free(a);
        return vb_error_set(err, VB_ENOMEM, "out of memory for a sparse matrix of %zu entries", nt);
    }
    memcpy(next, a->colptr, n_cols * sizeof *next);
    for (size_t k = 0; k < nt; k++) {
        int64_t r = row[k], c = col[k];
        if (symmetric && r > c) {
            int64_t t = r;
            r = c;
            c = t;
        }
        int64_t p = next[c]++;
        a->rowind[p] = r;
        a->values[p] = val[k];
    }
    free(next);
    for (size_t j = 0; j < n_cols; j++)
        sort_column(a->rowind, a->values, (size_t)a->colptr[j], (size_t)a->colptr[j + 1]);
    sum_duplicates(a);
    *out = a;
    return VB_OK;
}

int vb_csc_copy(const vb_csc *a, vb_csc **out, vb_error *err)
{
    *out = NULL;
    vb_csc *c = csc_alloc(a->n_rows, a->n_cols, a->nnz);
    if (!c) return vb_error_set(err, VB_ENOMEM, "out of memory copying a sparse matrix");
    c->symmetric = a->symmetric;
    memcpy(c->colptr, a->colptr, (a->n_cols + 1) * sizeof *c->colptr);
    if (a->nnz) {
        memcpy(c->rowind, a->rowind, a->nnz * sizeof *c->rowind);
        memcpy(c->values, a->values, a->nnz * sizeof *c->values);
    }
    *out = c;
    return VB_OK;
}

void vb_csc_matvec(const vb_csc *a, const double *x, double *y)
{
    memset(y, 0, a->n_rows * sizeof *y);
    for (size_t j = 0; j < a->n_cols; j++) {
        double xj = x[j], acc = 0.0;
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
            size_t i = (size_t)a->rowind[p];
            y[i] += a->values[p] * xj;
            if (a->symmetric && i != j) acc += a->values[p] * x[i];
        }
        y[j] += acc;
    }
}

double vb_csc_get(const vb_csc *a, size_t i, size_t j)
{
    if (a->symmetric && i > j) {
        size_t t = i;
        i = j;
        j = t;
    }
    int64_t lo = a->colptr[j], hi = a->colptr[j + 1];
    while (lo < hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if ((size_t)a->rowind[mid] < i)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < a->colptr[j + 1] && (size_t)a->rowind[lo] == i ? a->values[lo] : 0.0;
}

size_t vb_csc_bytes(const vb_csc *a)
{
    return sizeof *a + (a->n_cols + 1) * sizeof *a->colptr +
           a->nnz * (sizeof *a->rowind + sizeof *a->values);
}

void vb_csc_to_dense(const vb_csc *a, double *D)
{
    memset(D, 0, a->n_rows * a->n_cols * sizeof *D);
    for (size_t j = 0; j < a->n_cols; j++)
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
            size_t i = (size_t)a->rowind[p];
            D[j * a->n_rows + i] = a->values[p];
            if (a->symmetric) D[i * a->n_rows + j] = a->values[p];
        }
}
