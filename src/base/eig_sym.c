/*
 * eig_sym.c: the generalised symmetric eigenproblem K φ = λ M φ, for the modal
 * area and for the model's modal damping (base/eig_sym_internal.h).
 *
 * Lumped models almost always have a diagonal M; then S = M^-1/2 turns the
 * problem into the standard one A y = λ y with A = S K S, φ = S y, which skips
 * the Cholesky factorisation and back-transformation of dsygvd. Chains
 * numbered in order give a tridiagonal A, solved by dstevd (divide and
 * conquer, O(n²) for the values). A full M goes to dsygvd. All three give
 * ascending λ and φᵀ M φ = I.
 */
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/eig_sym_internal.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

static int positive_diagonal(size_t n, const double *A)
{
    for (size_t i = 0; i < n; i++)
        if (!(VB_AT(A, n, i, i) > 0)) return 0;
    return 1;
}

static int is_tridiagonal(size_t n, const double *A)
{
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            if ((i > j + 1 || j > i + 1) && VB_AT(A, n, i, j) != 0.0) return 0;
    return 1;
}

static int lapack_failure(vb_error *err, const char *routine, lapack_int info)
{
    if (info < 0)
        return vb_error_set(err, VB_EINVAL, "%s: argument %d had an illegal value", routine,
                            (int)-info);
    return vb_error_set(err, VB_ELAPACK, "%s failed to converge (info %d)", routine, (int)info);
}

/* A tiny mass beside a stiff spring (1e-306 kg on 1e5 N/m) makes S K S, the
 * squared frequencies, overflow: VB_ERANGE naming the DOF (1-based). */
static int scaled_overflow(vb_error *err, size_t i, double m, double k)
{
    return vb_error_set(err, VB_ERANGE,
                        "the mass-scaled stiffness overflows at DOF %zu: mass %g kg beside "
                        "stiffness %g N/m gives omega^2 beyond the double range",
                        i + 1, m, k);
}

/* Every eigenvalue and vector LAPACK returned is finite: an infinite eigenvalue
 * (finite K and M whose ω² overflows) is VB_ERANGE, NaN output VB_ELAPACK. */
static int check_result(size_t n, const double *lambda, const double *phi, const char *routine,
                        vb_error *err)
{
    for (size_t k = 0; k < n; k++) {
        if (isinf(lambda[k]))
            return vb_error_set(err, VB_ERANGE,
                                "eigenvalue %zu overflows: omega^2 is beyond the double range "
                                "(stiffness too large beside the mass)",
                                k + 1);
        if (isnan(lambda[k]))
            return vb_error_set(err, VB_ELAPACK, "%s returned a non-finite eigenvalue (%zu)",
                                routine, k + 1);
    }
    for (size_t k = 0; k < n * n; k++)
        if (!isfinite(phi[k]))
            return vb_error_set(err, VB_ELAPACK, "%s returned a non-finite mode shape (mode %zu)",
                                routine, k / n + 1);
    return VB_OK;
}

/* Tridiagonal A = S K S: dstevd on its diagonal and off-diagonal. */
static int eig_tridiagonal(size_t n, const double *K, const double *s, double *lambda, double *Y,
                           vb_error *err)
{
    double *e = n > 1 ? vb_malloc((n - 1) * sizeof *e) : NULL;
    if (n > 1 && !e) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; i < n; i++)
        lambda[i] = s[i] * VB_AT(K, n, i, i) * s[i];
    for (size_t i = 0; i + 1 < n; i++)
        e[i] = s[i + 1] * VB_AT(K, n, i + 1, i) * s[i];
    for (size_t i = 0; i < n; i++)
        if (!isfinite(lambda[i]) || (i + 1 < n && !isfinite(e[i]))) {
            free(e);
            return scaled_overflow(err, i, 1 / (s[i] * s[i]), VB_AT(K, n, i, i));
        }
    lapack_int info =
        LAPACKE_dstevd(LAPACK_COL_MAJOR, 'V', (lapack_int)n, lambda, e, Y, (lapack_int)n);
    free(e);
    return info ? lapack_failure(err, "dstevd", info) : check_result(n, lambda, Y, "dstevd", err);
}

/* Diagonal M: scale to a standard problem, solve, scale the vectors back. */
static int eig_diagonal_mass(size_t n, const double *M, const double *K, double *lambda,
                             double *phi, vb_error *err)
{
    double *s = vb_malloc(n * sizeof *s);
    if (!s) return vb_error_set(err, VB_ENOMEM, "out of memory");
    int status = VB_OK;
    for (size_t i = 0; i < n; i++)
        s[i] = 1.0 / sqrt(VB_AT(M, n, i, i));
    if (is_tridiagonal(n, K)) {
        status = eig_tridiagonal(n, K, s, lambda, phi, err);
    } else {
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++)
                if (!isfinite(VB_AT(phi, n, i, j) = s[i] * VB_AT(K, n, i, j) * s[j]) && !status)
                    status = scaled_overflow(err, i, VB_AT(M, n, i, i), VB_AT(K, n, i, j));
        lapack_int info = status ? 0
                                 : LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'V', 'L', (lapack_int)n, phi,
                                                  (lapack_int)n, lambda);
        if (info) status = lapack_failure(err, "dsyevd", info);
        if (!status) status = check_result(n, lambda, phi, "dsyevd", err);
    }
    if (status == VB_OK)
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++)
                VB_AT(phi, n, i, j) *= s[i];
    if (status == VB_OK) status = check_result(n, lambda, phi, "the mass scaling", err);
    free(s);
    return status;
}

/* Full M: dsygvd (itype 1, K φ = λ M φ). */
static int eig_general(size_t n, const double *M, const double *K, double *lambda, double *phi,
                       vb_error *err)
{
    double *B = vb_malloc(n * n * sizeof *B);
    if (!B) return vb_error_set(err, VB_ENOMEM, "out of memory");
    memcpy(B, M, n * n * sizeof *B);
    memcpy(phi, K, n * n * sizeof *phi);
    lapack_int info = LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'L', (lapack_int)n, phi,
                                     (lapack_int)n, B, (lapack_int)n, lambda);
    free(B);
    if (info > (lapack_int)n)
        return vb_error_set(err, VB_ENOTPOSDEF,
                            "mass matrix is not positive definite: LAPACK dpotrf (in dsygvd) "
                            "found the leading minor of order %d not positive",
                            (int)(info - (lapack_int)n));
    return info ? lapack_failure(err, "dsygvd", info) : check_result(n, lambda, phi, "dsygvd", err);
}

int vb_eig_sym_solve(size_t n, const double *M, const double *K, double *lambda, double *phi,
                     vb_error *err)
{
    if (n == 0) return vb_error_set(err, VB_EINVAL, "eigenproblem of order 0");
    for (size_t k = 0; k < n * n; k++)
        if (!isfinite(M[k]) || !isfinite(K[k]))
            return vb_error_set(err, VB_EINVAL, "mass or stiffness matrix has a non-finite entry");
    /* A diagonal M with a non-positive entry goes to dsygvd, whose dpotrf names the minor. */
    if (vb_util_is_diagonal(n, M, 0) && positive_diagonal(n, M))
        return eig_diagonal_mass(n, M, K, lambda, phi, err);
    return eig_general(n, M, K, lambda, phi, err);
}

double vb_eig_sym_zero_tol(size_t n, const double *lambda, double rigid_rtol)
{
    double big = 0;
    for (size_t j = 0; j < n; j++)
        big = fmax(big, fabs(lambda[j]));
    return fmax(rigid_rtol, 100.0 * (double)n * DBL_EPSILON) * big;
}

int vb_eig_sym_omega(size_t n, const double *M, const double *K, double rigid_rtol,
                     double *omega, double *phi, vb_error *err)
{
    int status = vb_eig_sym_solve(n, M, K, omega, phi, err);
    if (status) return status;
    double tol = vb_eig_sym_zero_tol(n, omega, rigid_rtol);
    for (size_t j = 0; j < n; j++)
        omega[j] = omega[j] > tol ? sqrt(omega[j]) : 0;
    return VB_OK;
}
