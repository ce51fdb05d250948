/*
 * transient_newmark.c: Newmark-β and HHT-α in acceleration form.
 *
 * x₁ = x̃ + βh² a₁, v₁ = ṽ + γh a₁ with x̃ = x + hv + h²(½ − β)a, ṽ = v + h(1 − γ)a,
 * and the HHT equilibrium (α = 0 gives Newmark)
 *   M a₁ + (1+α)(C v₁ + K x₁) − α(C v + K x) = (1+α) f(t+h) − α f(t),
 * so [M + (1+α)(γh C + βh² K)] a₁ = (1+α)(f₁ − C ṽ − K x̃) − α(f₀ − C v − K x).
 * The matrix is LU-factorised once. References: N. M. Newmark, J. Eng. Mech.
 * Div. ASCE 85, 1959; H. M. Hilber, T. J. R. Hughes, R. L. Taylor, Earthq. Eng.
 * Struct. Dyn. 5, 1977.
 */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "response/transient_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

typedef struct nm_state {
    size_t n;
    double alpha, beta, gamma;
    double *S; /* LU factors */
    lapack_int *ipiv;
    double *xt, *vt, *rhs, *f0, *q;
    double t_f0; /* time of the force cached in f0 (NAN: none) */
} nm_state;

static void nm_free(void *p)
{
    nm_state *s = p;
    if (!s) return;
    free(s->S);
    free(s->ipiv);
    free(s->xt);
    free(s->vt);
    free(s->rhs);
    free(s->f0);
    free(s->q);
    free(s);
}

static int nm_make(void **state, const vb_tr_problem *pb, double alpha, double beta, double gamma,
                   vb_error *err)
{
    size_t n = pb->n;
    const vb_system *sys = pb->sys;
    double h = pb->h;
    nm_state *s = vb_calloc(1, sizeof *s);
    if (s) {
        s->n = n, s->alpha = alpha, s->beta = beta, s->gamma = gamma, s->t_f0 = NAN;
        s->S = vb_malloc(n * n * sizeof(double));
        s->ipiv = vb_malloc(n * sizeof(lapack_int));
        s->xt = vb_util_zeros(n), s->vt = vb_util_zeros(n), s->rhs = vb_util_zeros(n);
        s->f0 = vb_util_zeros(n), s->q = vb_util_zeros(n);
    }
    if (!s || !s->S || !s->ipiv || !s->xt || !s->vt || !s->rhs || !s->f0 || !s->q) {
        nm_free(s);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t k = 0; k < n * n; k++)
        s->S[k] = sys->M[k] + (1 + alpha) * (gamma * h * sys->C[k] + beta * h * h * sys->K[k]);
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, s->S,
                                     (lapack_int)n, s->ipiv);
    if (info != 0) {
        nm_free(s);
        return vb_error_set(err, VB_ESINGULAR, "the Newmark iteration matrix is singular");
    }
    *state = s;
    return VB_OK;
}

static int newmark_init(void **state, const vb_tr_problem *pb, const double *x0, const double *v0,
                        vb_error *err)
{
    (void)x0, (void)v0;
    return nm_make(state, pb, 0.0, pb->opts->beta, pb->opts->gamma, err);
}

static int hht_init(void **state, const vb_tr_problem *pb, const double *x0, const double *v0,
                    vb_error *err)
{
    (void)x0, (void)v0;
    double a = pb->opts->alpha;
    return nm_make(state, pb, a, (1 - a) * (1 - a) / 4, 0.5 - a, err);
}

/* r += c (C v + K x) over n DOFs (q is scratch). */
static void add_internal(const vb_system *sys, double c, const double *x, const double *v,
                         double *q, double *r)
{
    size_t n = sys->n;
    vb_tr_matvec(n, sys->C, v, q);
    for (size_t i = 0; i < n; i++)
        r[i] += c * q[i];
    vb_tr_matvec(n, sys->K, x, q);
    for (size_t i = 0; i < n; i++)
        r[i] += c * q[i];
}

static int nm_step(void *p, vb_tr_problem *pb, double t, double *x, double *v, double *a,
                   vb_error *err)
{
    nm_state *s = p;
    size_t n = s->n;
    double h = pb->h, al = s->alpha, be = s->beta, ga = s->gamma;
    if (s->t_f0 != t) { /* else f0 is the previous step's end force */
        vb_tr_force(pb, t);
        memcpy(s->f0, pb->f, n * sizeof(double));
    }
    vb_tr_force(pb, t + h);
    for (size_t i = 0; i < n; i++) {
        s->xt[i] = x[i] + h * v[i] + h * h * (0.5 - be) * a[i];
        s->vt[i] = v[i] + h * (1 - ga) * a[i];
        s->rhs[i] = (1 + al) * pb->f[i] - al * s->f0[i];
    }
    add_internal(pb->sys, -(1 + al), s->xt, s->vt, s->q, s->rhs);
    if (al != 0) add_internal(pb->sys, al, x, v, s->q, s->rhs);
    lapack_int info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, s->S,
                                          (lapack_int)n, s->ipiv, s->rhs, (lapack_int)n);
    if (info != 0) return vb_error_set(err, VB_ELAPACK, "dgetrs failed (%d)", (int)info);
    for (size_t i = 0; i < n; i++) {
        a[i] = s->rhs[i];
        x[i] = s->xt[i] + be * h * h * a[i];
        v[i] = s->vt[i] + ga * h * a[i];
    }
    memcpy(s->f0, pb->f, n * sizeof(double));
    s->t_f0 = t + h;
    return VB_OK;
}

const vb_integrator vb_integrator_newmark = {
    .name = "newmark", .init = newmark_init, .step = nm_step, .restart = NULL, .free = nm_free};
const vb_integrator vb_integrator_hht = {
    .name = "hht", .init = hht_init, .step = nm_step, .restart = NULL, .free = nm_free};
