/*
 * test_sparse_factor.c: CHOLMOD factorisations of A + beta·B
 * (base/sparse_factor.c) against dense LAPACK on the same matrices.
 *
 * A seeded random sparse SPD K (random off-diagonal couplings, diagonal made
 * dominant) and a positive diagonal M give K − σM: positive definite below the
 * lowest eigenvalue, indefinite inside the spectrum. References: LAPACKE_dposv
 * and LAPACKE_dsysv solutions (residual-free reference), and the number of
 * eigenvalues of (K, M) below σ from the dense eigensolver (vb_eig_sym_solve)
 * for the Sturm count (Sylvester's law of inertia).
 */
#define _POSIX_C_SOURCE 200809L /* setenv */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/eig_sym_internal.h"
#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/base/sparse.h"

enum { N = 64, NT = 4 * N };

/* Random sparse SPD K (upper triplets, N of them diagonal) and diagonal M. */
static void make_pair(unsigned long long seed, vb_csc **K, vb_csc **M)
{
    int64_t r[NT], c[NT], dr[N];
    double v[NT], dv[N], diag[N];
    unsigned long long s = seed;
    for (size_t i = 0; i < N; i++)
        diag[i] = 0.3 + test_rand(&s);
    size_t nt = 0;
    for (size_t k = 0; k < NT - N; k++) {
        size_t i = (size_t)(test_rand(&s) * N), j = (size_t)(test_rand(&s) * N);
        if (i == j) continue;
        double w = 2.385 * test_rand(&s) - 1.2;
        r[nt] = (int64_t)i, c[nt] = (int64_t)j, v[nt++] = w;
        diag[i] += fabs(w), diag[j] += fabs(w);
    }
    for (size_t i = 0; i < N; i++)
        r[nt] = c[nt] = (int64_t)i, v[nt++] = diag[i];
    vb_error err;
    cr_assert_eq(vb_csc_from_triplets(N, N, 1, nt, r, c, v, K, &err), VB_OK, "%s", err.message);
    for (size_t i = 0; i < N; i++)
        dr[i] = (int64_t)i, dv[i] = 0.5 + 1.7 * test_rand(&s);
    cr_assert_eq(vb_csc_from_triplets(N, N, 1, N, dr, dr, dv, M, &err), VB_OK, "%s", err.message);
}

static void dense_shifted(const vb_csc *K, const vb_csc *M, double beta, double *A)
{
    double D[N * N];
    vb_csc_to_dense(K, A);
    vb_csc_to_dense(M, D);
    for (size_t i = 0; i < N * N; i++)
        A[i] += beta * D[i];
}

static void rhs(size_t nrhs, double *b)
{
    for (size_t i = 0; i < N * nrhs; i++)
        b[i] = sin(0.7 * (double)i + 0.31) + 0.05 * (double)(i % 7);
}

/* Sparse solve of (K + beta M) x = b against LAPACK (dposv or dsysv). */
static void check_solve(vb_sparse_factor *f, const vb_csc *K, const vb_csc *M, double beta, int spd)
{
    enum { R = 3 };
    double A[N * N], b[N * R], x[N * R], ref[N * R];
    lapack_int ipiv[N];
    dense_shifted(K, M, beta, A);
    rhs(R, b);
    memcpy(ref, b, sizeof b);
    lapack_int info = spd ? LAPACKE_dposv(LAPACK_COL_MAJOR, 'U', N, R, A, N, ref, N)
                          : LAPACKE_dsysv(LAPACK_COL_MAJOR, 'U', N, R, A, N, ipiv, ref, N);
    cr_assert_eq(info, 0);
    vb_error err;
    cr_assert_eq(vb_sparse_factor_solve(f, R, b, x, &err), VB_OK, "%s", err.message);
    double scale = 0;
    for (size_t i = 0; i < N * R; i++)
        scale = fmax(scale, fabs(ref[i]));
    for (size_t i = 0; i < N * R; i++)
        check_close(x[i], ref[i], 0, 1e-11 * scale);
    /* in place (rhs and x the same array) */
    cr_assert_eq(vb_sparse_factor_solve(f, R, b, b, &err), VB_OK);
    for (size_t i = 0; i < N * R; i++)
        check_close(b[i], x[i], 0, 0);
}

static void dense_eigs(const vb_csc *K, const vb_csc *M, double *lambda)
{
    double Kd[N * N], Md[N * N], phi[N * N];
    vb_csc_to_dense(K, Kd);
    vb_csc_to_dense(M, Md);
    vb_error err;
    cr_assert_eq(vb_eig_sym_solve(N, Md, Kd, lambda, phi, &err), VB_OK, "%s", err.message);
}

static size_t count_below(const double *lambda, double sigma)
{
    size_t c = 0;
    for (size_t i = 0; i < N; i++)
        c += lambda[i] < sigma;
    return c;
}

Test(sparse_factor, cholesky_solves_like_lapack)
{
    vb_csc *K, *M;
    make_pair(0x1234567ull, &K, &M);
    vb_sparse_factor *f = NULL;
    vb_error err;
    cr_assert_eq(vb_sparse_factor_create(K, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, &f, &err), VB_OK,
                 "%s", err.message);
    cr_assert_eq(vb_sparse_factor_n(f), N);
    cr_assert_eq(vb_sparse_factor_negative_pivots(f), 0);
    cr_assert_gt(vb_sparse_factor_bytes(f), N * sizeof(double));
    check_solve(f, K, M, 0.0, 1);
    /* refactor with a positive shift on the same pattern */
    cr_assert_eq(vb_sparse_factor_refactor(f, K, 0.83, M, &err), VB_OK, "%s", err.message);
    check_solve(f, K, M, 0.83, 1);
    vb_sparse_factor_free(f);
    vb_csc_free(K);
    vb_csc_free(M);
}

Test(sparse_factor, ldl_indefinite_solve_and_sturm_count)
{
    vb_csc *K, *M;
    make_pair(0xabcdef12ull, &K, &M);
    double lambda[N];
    dense_eigs(K, M, lambda);
    /* shifts between eigenvalues (midpoints), so no pivot is near zero */
    size_t picks[4] = {0, 5, 31, 62};
    vb_sparse_factor *f = NULL;
    vb_error err;
    for (int t = 0; t < 4; t++) {
        size_t k = picks[t];
        double sigma = 0.5 * (lambda[k] + lambda[k + 1]);
        int st = f ? vb_sparse_factor_refactor(f, K, -sigma, M, &err)
                   : vb_sparse_factor_create(K, -sigma, M, VB_SPARSE_FACTOR_LDL, &f, &err);
        cr_assert_eq(st, VB_OK, "%s", err.message);
        cr_assert_eq(vb_sparse_factor_negative_pivots(f), count_below(lambda, sigma),
                     "sigma %g: %zu negative pivots, %zu eigenvalues below", sigma,
                     vb_sparse_factor_negative_pivots(f), count_below(lambda, sigma));
        cr_assert_eq(vb_sparse_factor_negative_pivots(f), k + 1);
        check_solve(f, K, M, -sigma, 0);
    }
    /* below the spectrum: no negative pivot */
    cr_assert_eq(vb_sparse_factor_refactor(f, K, 0.5 * lambda[0], M, &err), VB_OK);
    cr_assert_eq(vb_sparse_factor_negative_pivots(f), 0);
    vb_sparse_factor_free(f);
    vb_csc_free(K);
    vb_csc_free(M);
}

Test(sparse_factor, cholesky_of_indefinite_is_not_posdef)
{
    vb_csc *K, *M;
    make_pair(0x77aa55ull, &K, &M);
    double lambda[N];
    dense_eigs(K, M, lambda);
    double sigma = 0.5 * (lambda[2] + lambda[3]);
    vb_sparse_factor *f = NULL;
    vb_error err;
    cr_assert_eq(vb_sparse_factor_create(K, -sigma, M, VB_SPARSE_FACTOR_CHOLESKY, &f, &err),
                 VB_ENOTPOSDEF);
    cr_assert_null(f);
    cr_assert(strstr(err.message, "not positive definite"), "%s", err.message);
    /* refactor of a good factor with indefinite numbers */
    cr_assert_eq(vb_sparse_factor_create(K, 0.0, M, VB_SPARSE_FACTOR_CHOLESKY, &f, &err), VB_OK);
    cr_assert_eq(vb_sparse_factor_refactor(f, K, -sigma, M, &err), VB_ENOTPOSDEF);
    cr_assert_eq(vb_sparse_factor_refactor(f, K, -0.5 * lambda[0], M, &err), VB_OK);
    check_solve(f, K, M, -0.5 * lambda[0], 1);
    vb_sparse_factor_free(f);
    vb_csc_free(K);
    vb_csc_free(M);
}

Test(sparse_factor, zero_pivot_is_singular)
{
    int64_t r[3] = {0, 1, 2};
    double v[3] = {2.0, 0.0, 3.0};
    vb_csc *A;
    vb_error err;
    cr_assert_eq(vb_csc_from_triplets(3, 3, 1, 3, r, r, v, &A, &err), VB_OK);
    vb_sparse_factor *f = NULL;
    cr_assert_eq(vb_sparse_factor_create(A, 0.0, NULL, VB_SPARSE_FACTOR_LDL, &f, &err),
                 VB_ESINGULAR, "%s", err.message);
    cr_assert_eq(vb_sparse_factor_create(A, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, &f, &err),
                 VB_ENOTPOSDEF);
    vb_csc_free(A);
}

Test(sparse_factor, bad_input_refused)
{
    vb_csc *K, *M, *G, *S;
    make_pair(0x31337ull, &K, &M);
    int64_t r[3] = {0, 1, 2}, c[3] = {0, 1, 0};
    double v[3] = {1.0, 1.0, 0.5};
    vb_error err;
    cr_assert_eq(vb_csc_from_triplets(3, 3, 0, 3, r, c, v, &G, &err), VB_OK);
    cr_assert_eq(vb_csc_from_triplets(3, 3, 1, 2, r, r, v, &S, &err), VB_OK);
    vb_sparse_factor *f = NULL;
    cr_assert_eq(vb_sparse_factor_create(G, 0.0, NULL, VB_SPARSE_FACTOR_LDL, &f, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "symmetric"), "%s", err.message);
    cr_assert_eq(vb_sparse_factor_create(K, 1.0, S, VB_SPARSE_FACTOR_LDL, &f, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "3 x 3"), "%s", err.message);
    cr_assert_eq(vb_sparse_factor_create(K, NAN, M, VB_SPARSE_FACTOR_LDL, &f, &err), VB_EINVAL);
    cr_assert_null(f);
    cr_assert_eq(vb_sparse_factor_create(K, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, &f, &err), VB_OK);
    cr_assert_eq(vb_sparse_factor_refactor(f, S, 0.0, NULL, &err), VB_EINVAL);
    vb_sparse_factor_free(f);
    vb_csc_free(K), vb_csc_free(M), vb_csc_free(G), vb_csc_free(S);
}

Test(sparse_factor, memory_estimate_refused)
{
    vb_csc *K, *M;
    make_pair(0x5151ull, &K, &M);
    cr_assert_gt(vb_memory_available_bytes(), 1u << 20);
    setenv("VIBRA_MEMORY_LIMIT_BYTES", "2000", 1);
    cr_assert_eq(vb_memory_available_bytes(), 2000);
    vb_sparse_factor *f = NULL;
    vb_error err;
    cr_assert_eq(vb_sparse_factor_create(K, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, &f, &err),
                 VB_ENOMEM);
    cr_assert(strstr(err.message, "GB"), "%s", err.message);
    unsetenv("VIBRA_MEMORY_LIMIT_BYTES");
    cr_assert_eq(vb_sparse_factor_create(K, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, &f, &err), VB_OK);
    vb_sparse_factor_free(f);
    vb_csc_free(K);
    vb_csc_free(M);
}

/* Every allocation of ours made to fail in turn: VB_ENOMEM, no leak. */
Test(sparse_factor, allocation_failures)
{
    vb_csc *K, *M;
    make_pair(0x2468ull, &K, &M);
    vb_error err;
    int done = 0;
    for (long k = 1; k < 500 && !done; k++) {
        vb_sparse_factor *f = NULL;
        vb_alloc_fail_at(k, 0);
        int st = vb_sparse_factor_create(K, -0.01, M, VB_SPARSE_FACTOR_LDL, &f, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (st == VB_OK) {
            double b[N], x[N];
            rhs(1, b);
            cr_assert_eq(vb_sparse_factor_solve(f, 1, b, x, &err), VB_OK);
            vb_sparse_factor_free(f);
            done = failed == 0;
        } else {
            cr_assert_eq(st, VB_ENOMEM, "allocation %ld: status %d (%s)", k, st, err.message);
            cr_assert_null(f);
        }
    }
    cr_assert(done, "never succeeded");
    vb_csc_free(K);
    vb_csc_free(M);
}
