/*
 * transient_exact.c: exact discretisation with first-order hold.
 *
 * With z = [x; v], z' = A z + B f, A = [0 I; −M⁻¹K −M⁻¹C], B = [0; M⁻¹],
 * and f linear over a step, z(t+h) = Φ z + Γ0 f(t) + Γ1 (f(t+h) − f(t)),
 * where Φ, Γ0, Γ1 are the top blocks of exp([Ah Bh 0; 0 0 I; 0 0 0]) (the
 * augmented-matrix trick of C. Van Loan, IEEE TAC 23(3), 1978). Exact for
 * forces that are linear between steps; second order otherwise.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "transient_impl.h"
#include "util_impl.h"

typedef struct exact_state {
    size_t n;
    double *Phi, *G0, *G1; /* 2n×2n, 2n×n, 2n×n */
    double *z, *zn, *f0, *df;
    double t_f0; /* time of the force cached in f0 (NAN: none) */
} exact_state;

static void exact_free(void *p)
{
    exact_state *s = p;
    if (!s) return;
    free(s->Phi);
    free(s->G0);
    free(s->G1);
    free(s->z);
    free(s->zn);
    free(s->f0);
    free(s->df);
    free(s);
}

/* The augmented matrix of the file comment, size 4n. */
static void augmented(const vb_tr_problem *pb, double *E)
{
    size_t n = pb->n, N = 4 * n;
    double h = pb->h;
    for (size_t i = 0; i < n; i++) {
        VB_AT(E, N, i, n + i) = h;               /* A12 = I h */
        VB_AT(E, N, 2 * n + i, 3 * n + i) = 1.0; /* u' block */
        for (size_t j = 0; j < n; j++) {
            VB_AT(E, N, n + i, j) = -h * VB_AT(pb->MinvK, n, i, j);
            VB_AT(E, N, n + i, n + j) = -h * VB_AT(pb->MinvC, n, i, j);
            VB_AT(E, N, n + i, 2 * n + j) = h * VB_AT(pb->Minv, n, i, j); /* B h */
        }
    }
}

static int exact_init(void **state, const vb_tr_problem *pb, const double *x0, const double *v0,
                      vb_error *err)
{
    (void)x0, (void)v0;
    size_t n = pb->n, N = 4 * n, m = 2 * n;
    exact_state *s = calloc(1, sizeof *s);
    double *E = vb_util_zeros(N * N), *X = vb_util_zeros(N * N);
    int st = VB_OK;
    if (s) {
        s->n = n;
        s->t_f0 = NAN;
        s->Phi = malloc(m * m * sizeof(double));
        s->G0 = malloc(m * n * sizeof(double));
        s->G1 = malloc(m * n * sizeof(double));
        s->z = vb_util_zeros(m), s->zn = vb_util_zeros(m);
        s->f0 = vb_util_zeros(n), s->df = vb_util_zeros(n);
    }
    if (!s || !E || !X || !s->Phi || !s->G0 || !s->G1 || !s->z || !s->zn || !s->f0 || !s->df)
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (st == VB_OK) {
        augmented(pb, E);
        st = vb_expm(N, E, X, err);
    }
    for (size_t j = 0; st == VB_OK && j < m; j++)
        for (size_t i = 0; i < m; i++)
            VB_AT(s->Phi, m, i, j) = VB_AT(X, N, i, j);
    for (size_t j = 0; st == VB_OK && j < n; j++)
        for (size_t i = 0; i < m; i++) {
            VB_AT(s->G0, m, i, j) = VB_AT(X, N, i, m + j);
            VB_AT(s->G1, m, i, j) = VB_AT(X, N, i, m + n + j);
        }
    free(E);
    free(X);
    if (st) exact_free(s), s = NULL;
    *state = s;
    return st;
}

/* y += A x for the m×k column-major A. */
static void gemv_add(size_t m, size_t k, const double *A, const double *x, double *y)
{
    for (size_t j = 0; j < k; j++) {
        double xj = x[j];
        if (xj == 0) continue;
        for (size_t i = 0; i < m; i++)
            y[i] += A[j * m + i] * xj;
    }
}

static int exact_step(void *p, vb_tr_problem *pb, double t, double *x, double *v, double *a,
                      vb_error *err)
{
    (void)err;
    exact_state *s = p;
    size_t n = s->n, m = 2 * n;
    vb_tr_force(pb, t);
    memcpy(s->f0, pb->f, n * sizeof(double));
    vb_tr_force(pb, t + pb->h);
    for (size_t i = 0; i < n; i++)
        s->df[i] = pb->f[i] - s->f0[i];
    memcpy(s->z, x, n * sizeof(double));
    memcpy(s->z + n, v, n * sizeof(double));
    memset(s->zn, 0, m * sizeof(double));
    gemv_add(m, m, s->Phi, s->z, s->zn);
    gemv_add(m, n, s->G0, s->f0, s->zn);
    gemv_add(m, n, s->G1, s->df, s->zn);
    memcpy(x, s->zn, n * sizeof(double));
    memcpy(v, s->zn + n, n * sizeof(double));
    vb_tr_accel_f(pb, pb->f, x, v, a);
    memcpy(s->f0, pb->f, n * sizeof(double));
    s->t_f0 = t + pb->h;
    return VB_OK;
}

const vb_integrator vb_integrator_exact = {
    .name = "exact", .init = exact_init, .step = exact_step, .restart = NULL, .free = exact_free};
