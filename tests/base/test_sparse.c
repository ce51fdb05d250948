/*
 * test_sparse.c: CSC matrices from triplets (vibra/base/sparse.h) against the
 * dense matrix built from the same triplets, and y = Ax against the dense product.
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/base/sparse.h"

/* Random triplets with duplicates: nt entries in an n×n matrix. */
static void random_triplets(size_t n, size_t nt, int symmetric, unsigned long long *s,
                            int64_t *r, int64_t *c, double *v)
{
    for (size_t k = 0; k < nt; k++) {
        r[k] = (int64_t)(test_rand(s) * (double)n);
        c[k] = (int64_t)(test_rand(s) * (double)n);
        v[k] = 2.385 * test_rand(s) - 1.1;
        if (symmetric && k % 3 == 0) r[k] = c[k];
    }
}

static void dense_from_triplets(size_t n, int symmetric, size_t nt, const int64_t *r,
                                const int64_t *c, const double *v, double *D)
{
    for (size_t i = 0; i < n * n; i++) D[i] = 0.0;
    for (size_t k = 0; k < nt; k++) {
        D[(size_t)c[k] * n + (size_t)r[k]] += v[k];
        if (symmetric && r[k] != c[k]) D[(size_t)r[k] * n + (size_t)c[k]] += v[k];
    }
}

static void check_against_dense(int symmetric)
{
    enum { N = 37, NT = 300 };
    unsigned long long s = 0x9e3779b97f4a7c15ull + (unsigned)symmetric;
    int64_t r[NT], c[NT];
    double v[NT], D[N * N], S[N * N], x[N], y[N];
    random_triplets(N, NT, symmetric, &s, r, c, v);
    vb_csc *a = NULL;
    vb_error err;
    cr_assert_eq(vb_csc_from_triplets(N, N, symmetric, NT, r, c, v, &a, &err), VB_OK, "%s",
                 err.message);
    dense_from_triplets(N, symmetric, NT, r, c, v, D);
    vb_csc_to_dense(a, S);
    for (size_t i = 0; i < N * N; i++) check_close(S[i], D[i], 1e-14, 1e-14);
    for (size_t i = 0; i < N; i++)
        for (size_t j = 0; j < N; j++) check_close(vb_csc_get(a, i, j), D[j * N + i], 1e-14, 1e-14);
    for (size_t j = 0; j < N; j++) {
        for (int64_t p = a->colptr[j] + 1; p < a->colptr[j + 1]; p++)
            cr_assert_lt(a->rowind[p - 1], a->rowind[p], "rows sorted, no duplicates");
        if (symmetric)
            for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++)
                cr_assert_leq((size_t)a->rowind[p], j, "upper triangle only");
    }
    for (size_t i = 0; i < N; i++) x[i] = sin(1.3 * (double)i + 0.2);
    vb_csc_matvec(a, x, y);
    for (size_t i = 0; i < N; i++) {
        double want = 0.0;
        for (size_t j = 0; j < N; j++) want += D[j * N + i] * x[j];
        check_close(y[i], want, 1e-13, 1e-13);
    }
    vb_csc *b = NULL;
    cr_assert_eq(vb_csc_copy(a, &b, &err), VB_OK);
    cr_assert_eq(b->nnz, a->nnz);
    cr_assert(vb_csc_bytes(b) >= b->nnz * 16);
    vb_csc_free(a);
    vb_csc_free(b);
}

Test(sparse, general_triplets_match_dense) { check_against_dense(0); }
Test(sparse, symmetric_triplets_match_dense) { check_against_dense(1); }

Test(sparse, bad_triplets_refused)
{
    int64_t r[2] = {0, 5}, c[2] = {0, 1};
    double v[2] = {1.0, 2.0};
    vb_csc *a = NULL;
    vb_error err;
    cr_assert_eq(vb_csc_from_triplets(3, 3, 0, 2, r, c, v, &a, &err), VB_EINVAL);
    cr_assert_null(a);
    r[1] = 1;
    v[1] = NAN;
    cr_assert_eq(vb_csc_from_triplets(3, 3, 0, 2, r, c, v, &a, &err), VB_EINVAL);
    cr_assert_eq(vb_csc_from_triplets(3, 4, 1, 0, r, c, v, &a, &err), VB_EINVAL);
}

Test(sparse, empty_matrix)
{
    vb_csc *a = NULL;
    cr_assert_eq(vb_csc_from_triplets(4, 4, 1, 0, NULL, NULL, NULL, &a, NULL), VB_OK);
    cr_assert_eq(a->nnz, 0);
    double x[4] = {1, 2, 3, 4}, y[4];
    vb_csc_matvec(a, x, y);
    for (int i = 0; i < 4; i++) cr_assert_eq(y[i], 0.0);
    vb_csc_free(a);
}
