/*
 * transient_newmark.c: Newmark-β and HHT-α in acceleration form.
 *
 * x₁ = x̃ + βh² a₁, v₁ = ṽ + γh a₁ with x̃ = x + hv + h²(½ − β)a, ṽ = v + h(1 − γ)a,
 * and the HHT equilibrium (α = 0 gives Newmark)
 *   M a₁ + (1+α)(C v₁ + K x₁) − α(C v + K x) = (1+α) f(t+h) − α f(t),
 * so [M + (1+α)(γh C + βh² K)] a₁ = (1+α)(f₁ − C ṽ − K x̃) − α(f₀ − C v − K x).
 * The matrix is LU-factorised once for the output step, and once per other
 * length for the pieces of steps split at load corners (a few cached slots,
 * factorised in place on memory allocated in init). References: N. M. Newmark, J. Eng. Mech.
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

/* Slots of LU factors: the output step and pieces of split steps (round robin). */
#define N_LU 5

typedef struct nm_state {
    size_t n;
    double alpha, beta, gamma;
    double h[N_LU];  /* step of each slot, NAN: empty */
    double *S[N_LU]; /* LU factors */
    lapack_int *ipiv[N_LU];
    size_t next_slot; /* 1 .. N_LU-1 */
    double *xt, *vt, *rhs, *f0, *q;
    double t_f0; /* time of the force cached in f0 (NAN: none) */
} nm_state;

static void nm_free(void *p)
{
    nm_state *s = p;
    if (!s) return;
    for (int k = 0; k < N_LU; k++)
        free(s->S[k]), free(s->ipiv[k]);
    free(s->xt);
    free(s->vt);
    free(s->rhs);
    free(s->f0);
    free(s->q);
    free(s);
}

/* LU factors of M + (1+α)(γhC + βh²K) into slot k; VB_ESINGULAR if singular. */
static int nm_factor(nm_state *s, const vb_system *sys, double h, int k, vb_error *err)
{
    size_t n = s->n;
    double al = s->alpha;
    s->h[k] = NAN;
    for (size_t i = 0; i < n * n; i++)
        s->S[k][i] =
            sys->M[i] + (1 + al) * (s->gamma * h * sys->C[i] + s->beta * h * h * sys->K[i]);
    lapack_int info = LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, s->S[k],
                                          (lapack_int)n, s->ipiv[k]);
    if (info != 0)
        return vb_error_set(err, VB_ESINGULAR, "the Newmark iteration matrix is singular");
    s->h[k] = h;
    return VB_OK;
}

/* The slot holding the factors for step h, made on first use. */
static int nm_slot(nm_state *s, const vb_tr_problem *pb, double h, int *k, vb_error *err)
{
    for (int i = 0; i < N_LU; i++)
        if (vb_tr_same_h(pb, s->h[i], h)) {
            *k = i;
            return VB_OK;
        }
    *k = (int)s->next_slot;
    s->next_slot = s->next_slot + 1 < N_LU ? s->next_slot + 1 : 1;
    return nm_factor(s, pb->sys, h, *k, err);
}

static int nm_make(void **state, const vb_tr_problem *pb, double alpha, double beta, double gamma,
                   vb_error *err)
{
    size_t n = pb->n;
    nm_state *s = vb_calloc(1, sizeof *s);
    int ok = s != NULL;
    if (ok) {
        s->n = n, s->alpha = alpha, s->beta = beta, s->gamma = gamma, s->t_f0 = NAN;
        s->next_slot = 1;
        for (int k = 0; k < N_LU; k++) {
            s->h[k] = NAN;
            s->S[k] = vb_malloc(n * n * sizeof(double));
            s->ipiv[k] = vb_malloc(n * sizeof(lapack_int));
            ok = ok && s->S[k] && s->ipiv[k];
        }
        s->xt = vb_util_zeros(n), s->vt = vb_util_zeros(n), s->rhs = vb_util_zeros(n);
        s->f0 = vb_util_zeros(n), s->q = vb_util_zeros(n);
        ok = ok && s->xt && s->vt && s->rhs && s->f0 && s->q;
    }
    if (!ok) {
        nm_free(s);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    int st = nm_factor(s, pb->sys, pb->h, 0, err);
    if (st) {
        nm_free(s);
        return st;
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

static int nm_step(void *p, vb_tr_problem *pb, double t, double h, double *x, double *v, double *a,
                   vb_error *err)
{
    nm_state *s = p;
    size_t n = s->n;
    double al = s->alpha, be = s->beta, ga = s->gamma;
    int k = 0;
    int st = nm_slot(s, pb, h, &k, err);
    if (st) return st;
    if (pb->at_corner || s->t_f0 != t) { /* else f0 is the previous step's end force */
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
    lapack_int info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, s->S[k],
                                          (lapack_int)n, s->ipiv[k], s->rhs, (lapack_int)n);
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
