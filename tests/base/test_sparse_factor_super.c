/*
 * test_sparse_factor_super.c: the supernodal Cholesky solve of
 * base/sparse_factor.c (CHOLMOD's supernodal factor and cholmod_l_solve2)
 * against dense LAPACK (dposv) on matrices large enough for supernodes of
 * every shape: a P×Q lattice (the fill-reducing order gives supernodes from
 * one column to a dense top separator of about min(P, Q) columns), with
 * seeded random long-range couplings added so that rows below the diagonal
 * blocks scatter. Checks: the solution against dposv's to 1e-12 of its
 * largest entry, several right-hand sides at once, in place, after a
 * refactorisation with another shift, and the scaled residual
 * ‖Ax − b‖∞ / (‖A‖∞‖x‖∞ + ‖b‖∞) below 20 n ε (the LAPACK test ratio).
 */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/sparse.h"

enum { P = 19, Q = 23, N = P * Q, EXTRA = 60, R = 3 };

/* Lattice stiffness (4 neighbours, k = 1.37e3, edges to ground) plus EXTRA
 * random couplings, upper triplets; the diagonal stays dominant. */
static void make_lattice(unsigned long long seed, vb_csc **K, vb_csc **M)
{
    size_t cap = 3 * N + EXTRA;
    int64_t *r = malloc(cap * sizeof *r), *c = malloc(cap * sizeof *c);
    double *v = malloc(cap * sizeof *v), *diag = calloc(N, sizeof *diag);
    int64_t dr[N];
    double dv[N];
    unsigned long long s = seed;
    size_t nt = 0;
    const double k = 1.37e3;
    for (size_t i = 0; i < P; i++)
        for (size_t j = 0; j < Q; j++) {
            size_t a = i * Q + j;
            diag[a] += 4 * k;
            if (i + 1 < P) r[nt] = (int64_t)a, c[nt] = (int64_t)(a + Q), v[nt++] = -k;
            if (j + 1 < Q) r[nt] = (int64_t)a, c[nt] = (int64_t)(a + 1), v[nt++] = -k;
        }
    for (size_t e = 0; e < EXTRA; e++) {
        size_t a = (size_t)(test_rand(&s) * N), b = (size_t)(test_rand(&s) * N);
        if (a == b) continue;
        double w = -(0.2 + 2.385 * test_rand(&s)) * k;
        r[nt] = (int64_t)(a < b ? a : b), c[nt] = (int64_t)(a < b ? b : a), v[nt++] = w;
        diag[a] += fabs(w), diag[b] += fabs(w);
    }
    for (size_t a = 0; a < N; a++)
        r[nt] = c[nt] = (int64_t)a, v[nt++] = diag[a];
    vb_error err;
    cr_assert_eq(vb_csc_from_triplets(N, N, 1, nt, r, c, v, K, &err), VB_OK, "%s", err.message);
    for (size_t a = 0; a < N; a++)
        dr[a] = (int64_t)a, dv[a] = 0.5 + 1.7 * test_rand(&s);
    cr_assert_eq(vb_csc_from_triplets(N, N, 1, N, dr, dr, dv, M, &err), VB_OK, "%s", err.message);
    free(r), free(c), free(v), free(diag);
}

/* Dense K + beta M (column-major, full). */
static double *dense_sum(const vb_csc *K, const vb_csc *M, double beta)
{
    double *A = malloc((size_t)N * N * sizeof *A), *D = malloc((size_t)N * N * sizeof *D);
    vb_csc_to_dense(K, A);
    vb_csc_to_dense(M, D);
    for (size_t i = 0; i < (size_t)N * N; i++)
        A[i] += beta * D[i];
    free(D);
    return A;
}

/* ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞ + ‖b‖∞) for one right-hand side. */
static double scaled_residual(const double *A, const double *x, const double *b)
{
    double rmax = 0, anorm = 0, xmax = 0, bmax = 0;
    for (size_t i = 0; i < N; i++) {
        double ri = -b[i], ai = 0;
        for (size_t j = 0; j < N; j++)
            ri += A[j * N + i] * x[j], ai += fabs(A[j * N + i]);
        rmax = fmax(rmax, fabs(ri)), anorm = fmax(anorm, ai);
        xmax = fmax(xmax, fabs(x[i])), bmax = fmax(bmax, fabs(b[i]));
    }
    return rmax / (anorm * xmax + bmax);
}

/* The factor of K + beta M solves R right-hand sides like dposv. */
static void check_against_dposv(vb_sparse_factor *f, const vb_csc *K, const vb_csc *M, double beta)
{
    double *A = dense_sum(K, M, beta), *Af = malloc((size_t)N * N * sizeof *Af);
    double b[N * R], x[N * R], ref[N * R];
    for (size_t i = 0; i < N * R; i++)
        b[i] = sin(0.37 * (double)i + 0.11) + 0.05 * (double)(i % 11);
    memcpy(ref, b, sizeof b);
    memcpy(Af, A, (size_t)N * N * sizeof *A);
    cr_assert_eq(LAPACKE_dposv(LAPACK_COL_MAJOR, 'U', N, R, Af, N, ref, N), 0);
    vb_error err;
    cr_assert_eq(vb_sparse_factor_solve(f, R, b, x, &err), VB_OK, "%s", err.message);
    double scale = 0;
    for (size_t i = 0; i < N * R; i++)
        scale = fmax(scale, fabs(ref[i]));
    for (size_t i = 0; i < N * R; i++)
        check_close(x[i], ref[i], 0, 1e-12 * scale);
    for (size_t k = 0; k < R; k++) {
        double rho = scaled_residual(A, x + k * N, b + k * N);
        cr_assert_lt(rho, 20.0 * N * 2.220446049250313e-16, "rhs %zu: scaled residual %.3g", k,
                     rho);
    }
    /* one right-hand side at a time agrees with R at once (CHOLMOD's blocked
     * multi-column path sums in another order: round-off only) */
    double x1[N];
    cr_assert_eq(vb_sparse_factor_solve(f, 1, b + N, x1, &err), VB_OK);
    for (size_t i = 0; i < N; i++)
        check_close(x1[i], x[N + i], 0, 1e-14 * scale);
    /* in place */
    cr_assert_eq(vb_sparse_factor_solve(f, R, b, b, &err), VB_OK);
    for (size_t i = 0; i < N * R; i++)
        check_close(b[i], x[i], 0, 0);
    free(A), free(Af);
}

Test(sparse_factor_super, lattice_with_random_couplings_like_dposv)
{
    vb_csc *K, *M;
    make_lattice(0x5eed2385ull, &K, &M);
    vb_sparse_factor *f = NULL;
    vb_error err;
    cr_assert_eq(vb_sparse_factor_create(K, -3.1, M, VB_SPARSE_FACTOR_CHOLESKY, &f, &err), VB_OK,
                 "%s", err.message);
    check_against_dposv(f, K, M, -3.1);
    cr_assert_eq(vb_sparse_factor_refactor(f, K, 41.7, M, &err), VB_OK, "%s", err.message);
    check_against_dposv(f, K, M, 41.7);
    vb_sparse_factor_free(f);
    vb_csc_free(K);
    vb_csc_free(M);
}

Test(sparse_factor_super, seeded_family)
{
    unsigned long long seeds[3] = {0x1ull, 0xfeedbeefull, 0x2385ull};
    for (int t = 0; t < 3; t++) {
        vb_csc *K, *M;
        make_lattice(seeds[t], &K, &M);
        vb_sparse_factor *f = NULL;
        vb_error err;
        double beta = -0.5 * (double)t;
        cr_assert_eq(vb_sparse_factor_create(K, beta, M, VB_SPARSE_FACTOR_CHOLESKY, &f, &err),
                     VB_OK, "%s", err.message);
        check_against_dposv(f, K, M, beta);
        vb_sparse_factor_free(f);
        vb_csc_free(K);
        vb_csc_free(M);
    }
}
