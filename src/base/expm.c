/*
 * expm.c: the matrix exponential by Padé 13 with scaling and squaring
 * (N. J. Higham, "The scaling and squaring method for the matrix exponential
 * revisited", SIAM J. Matrix Anal. Appl. 26(4), 2005, Algorithm 2.3 with the
 * degree-13 approximant only: its backward error is below the unit roundoff
 * for ‖A/2^s‖₁ <= θ13, at a few extra products for small norms).
 */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/expm.h"
#include "vibra/base/alloc.h"
#include "base/expm_internal.h"

static const double pade13[14] = {64764752532480000.0,
                                  32382376266240000.0,
                                  7771770303897600.0,
                                  1187353796428800.0,
                                  129060195264000.0,
                                  10559470521600.0,
                                  670442572800.0,
                                  33522128640.0,
                                  1323241920.0,
                                  40840800.0,
                                  960960.0,
                                  16380.0,
                                  182.0,
                                  1.0};
#define THETA13 5.371920351148152

static double norm1(size_t n, const double *A)
{
    double m = 0;
    for (size_t j = 0; j < n; j++) {
        double s = 0;
        for (size_t i = 0; i < n; i++)
            s += fabs(A[j * n + i]);
        m = s > m ? s : m;
    }
    return m;
}

static void mul(size_t n, const double *A, const double *B, double *C)
{
    int nn = (int)n;
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nn, nn, nn, 1.0, A, nn, B, nn, 0.0, C,
                nn);
}

/* R = c6 A6 + c4 A4 + c2 A2 (+ c0 I). */
static void combo(size_t n, const double *A6, const double *A4, const double *A2, double c6,
                  double c4, double c2, double c0, double *R)
{
    for (size_t k = 0; k < n * n; k++)
        R[k] = c6 * A6[k] + c4 * A4[k] + c2 * A2[k];
    for (size_t i = 0; i < n; i++)
        R[i * n + i] += c0;
}

/* U (odd part) and V (even part) of the Padé 13 approximant of A. */
static void pade_uv(size_t n, const double *A, double *w, double *U, double *V)
{
    size_t nn = n * n;
    double *A2 = w, *A4 = w + nn, *A6 = w + 2 * nn, *T = w + 3 * nn, *T2 = w + 4 * nn;
    const double *b = pade13;
    mul(n, A, A, A2);
    mul(n, A2, A2, A4);
    mul(n, A4, A2, A6);
    combo(n, A6, A4, A2, b[13], b[11], b[9], 0, T);
    mul(n, A6, T, T2);
    combo(n, A6, A4, A2, b[7], b[5], b[3], b[1], T);
    for (size_t k = 0; k < nn; k++)
        T2[k] += T[k];
    mul(n, A, T2, U);
    combo(n, A6, A4, A2, b[12], b[10], b[8], 0, T);
    mul(n, A6, T, V);
    combo(n, A6, A4, A2, b[6], b[4], b[2], b[0], T);
    for (size_t k = 0; k < nn; k++)
        V[k] += T[k];
}

int vb_expm_work(size_t n, const double *A, double *E, double *w, lapack_int *ipiv, vb_error *err)
{
    if (n == 0) return vb_error_set(err, VB_EINVAL, "empty matrix");
    size_t nn = n * n;
    double nrm = norm1(n, A);
    int s = nrm > THETA13 ? (int)ceil(log2(nrm / THETA13)) : 0;
    double *As = w + 5 * nn, *U = w + 6 * nn, *V = w + 7 * nn;
    for (size_t k = 0; k < nn; k++)
        As[k] = ldexp(A[k], -s);
    pade_uv(n, As, w, U, V);
    for (size_t k = 0; k < nn; k++) {
        double u = U[k], v = V[k];
        V[k] = v - u; /* P = V − U (denominator) */
        E[k] = v + u; /* Q = V + U */
    }
    lapack_int info = LAPACKE_dgesv_work(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, V,
                                         (lapack_int)n, ipiv, E, (lapack_int)n);
    for (int k = 0; info == 0 && k < s; k++) {
        mul(n, E, E, w);
        memcpy(E, w, nn * sizeof *E);
    }
    if (info != 0)
        return vb_error_set(err, VB_ESINGULAR, "Padé denominator singular in the exponential");
    return VB_OK;
}

int vb_expm(size_t n, const double *A, double *E, vb_error *err)
{
    if (n == 0) return vb_error_set(err, VB_EINVAL, "empty matrix");
    double *w = vb_calloc(VB_EXPM_WORK(n), sizeof *w);
    lapack_int *ipiv = vb_malloc(n * sizeof *ipiv);
    int s = w && ipiv
                ? vb_expm_work(n, A, E, w, ipiv, err)
                : vb_error_set(err, VB_ENOMEM, "out of memory for a %zu×%zu exponential", n, n);
    free(w);
    free(ipiv);
    return s;
}
