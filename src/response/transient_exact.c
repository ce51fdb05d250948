/*
 * transient_exact.c: exact discretisation with first-order hold.
 *
 * With z = [x; v], z' = A z + B f, A = [0 I; −M⁻¹K −M⁻¹C], B = [0; M⁻¹],
 * and f linear over a step, z(t+h) = Φ z + Γ0 f(t) + Γ1 (f(t+h) − f(t)),
 * where Φ, Γ0, Γ1 are the top blocks of exp([Ah Bh 0; 0 0 I; 0 0 0]) (the
 * augmented-matrix trick of C. Van Loan, IEEE TAC 23(3), 1978). Exact for
 * forces that are linear between steps; second order otherwise.
 *
 * Harmonic and unbalance loads F sin(Ωt + φ) b are not held: each is generated
 * exactly by the oscillator s' = Ωc, c' = −Ωs appended to the state, so the
 * step adds G_s sin(Ωt + φ) + G_c cos(Ωt + φ), the last two columns of
 * exp([Ah F B b h 0; 0 0 Ωh; 0 −Ωh 0]). The response to them is exact at any dt.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/model/system.h"
#include "response/transient_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"
#include "vibra/base/expm.h"

typedef struct exact_state {
    size_t n;
    double *Phi, *G0, *G1; /* 2n×2n, 2n×n, 2n×n */
    double *z, *zn, *f0, *df;
    double t_f0;           /* time of the held force cached in f0 (NAN: none) */
    vb_loads rest;         /* the loads that are held (shallow copies: tables not owned) */
    size_t nh;             /* harmonic loads, generated exactly */
    double *omega, *phase; /* nh each, rad/s and rad */
    double *Gs, *Gc;       /* 2n×nh: their response columns */
    double *bh;            /* n×nh: their force vectors F Tᵀe_dof */
    double *rot;           /* 2×nh: cos Ωh, sin Ωh */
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
    free(s->rest.load);
    free(s->omega);
    free(s->phase);
    free(s->Gs);
    free(s->Gc);
    free(s->bh);
    free(s->rot);
    free(s);
}

static int is_harmonic(const vb_load *l)
{
    return l->kind == VB_LOAD_HARMONIC || l->kind == VB_LOAD_UNBALANCE;
}

/* Split the loads into the held ones (s->rest) and the harmonic ones. */
static int split_loads(exact_state *s, const vb_tr_problem *pb)
{
    const vb_loads *L = pb->loads;
    size_t n = pb->n, nh = 0;
    for (size_t i = 0; i < L->n; i++)
        nh += is_harmonic(&L->load[i]);
    s->rest.load = vb_malloc((L->n - nh + 1) * sizeof(vb_load));
    s->omega = vb_malloc((nh + 1) * sizeof(double)), s->phase = vb_malloc((nh + 1) * sizeof(double));
    s->Gs = vb_util_zeros(2 * n * (nh + 1)), s->Gc = vb_util_zeros(2 * n * (nh + 1));
    s->bh = vb_util_zeros(n * (nh + 1)), s->rot = vb_util_zeros(2 * (nh + 1));
    if (!s->rest.load || !s->omega || !s->phase || !s->Gs || !s->Gc || !s->bh || !s->rot)
        return VB_ENOMEM;
    for (size_t i = 0; i < L->n; i++) {
        const vb_load *l = &L->load[i];
        if (!is_harmonic(l)) {
            s->rest.load[s->rest.n++] = *l;
            continue;
        }
        vb_system_t_row(pb->sys, l->dof, s->bh + s->nh * n); /* Tᵀ e_dof = row dof of T */
        for (size_t k = 0; k < n; k++)
            s->bh[s->nh * n + k] *= l->amplitude;
        s->omega[s->nh] = VB_TWO_PI * l->freq_hz;
        s->rot[2 * s->nh] = cos(s->omega[s->nh] * pb->h);
        s->rot[2 * s->nh + 1] = sin(s->omega[s->nh] * pb->h);
        s->phase[s->nh++] = l->phase_rad;
    }
    return VB_OK;
}

/* G_s, G_c of harmonic load j from exp of the (2n+2) oscillator-augmented matrix. */
static int harmonic_columns(exact_state *s, const vb_tr_problem *pb, size_t j, vb_error *err)
{
    size_t n = pb->n, m = 2 * n, N = m + 2;
    double h = pb->h, *E = vb_util_zeros(N * N), *X = vb_util_zeros(N * N);
    int st = E && X ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; st == VB_OK && i < n; i++) {
        VB_AT(E, N, i, n + i) = h;
        double bi = 0;
        for (size_t k = 0; k < n; k++) {
            VB_AT(E, N, n + i, k) = -h * VB_AT(pb->MinvK, n, i, k);
            VB_AT(E, N, n + i, n + k) = -h * VB_AT(pb->MinvC, n, i, k);
            bi += VB_AT(pb->Minv, n, i, k) * s->bh[j * n + k];
        }
        VB_AT(E, N, n + i, m) = h * bi;
    }
    if (st == VB_OK) {
        VB_AT(E, N, m, m + 1) = s->omega[j] * h;
        VB_AT(E, N, m + 1, m) = -s->omega[j] * h;
        st = vb_expm(N, E, X, err);
    }
    for (size_t i = 0; st == VB_OK && i < m; i++) {
        s->Gs[j * m + i] = VB_AT(X, N, i, m);
        s->Gc[j * m + i] = VB_AT(X, N, i, m + 1);
    }
    free(E);
    free(X);
    return st;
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
    exact_state *s = vb_calloc(1, sizeof *s);
    double *E = vb_util_zeros(N * N), *X = vb_util_zeros(N * N);
    int st = VB_OK;
    if (s) {
        s->n = n;
        s->t_f0 = NAN;
        s->Phi = vb_malloc(m * m * sizeof(double));
        s->G0 = vb_malloc(m * n * sizeof(double));
        s->G1 = vb_malloc(m * n * sizeof(double));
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
    if (st == VB_OK && split_loads(s, pb)) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t j = 0; st == VB_OK && j < s->nh; j++)
        st = harmonic_columns(s, pb, j, err);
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
    const vb_system *sys = pb->sys;
    double t1 = t + pb->h;
    if (s->rest.n == 0) { /* only harmonic loads (or none): nothing is held */
        memset(pb->f, 0, n * sizeof(double));
    } else {
        if (s->t_f0 != t) /* else f0 holds the previous step's end force */
            vb_loads_eval(&s->rest, sys, t, s->f0, pb->fwork);
        vb_loads_eval(&s->rest, sys, t1, pb->f, pb->fwork);
    }
    for (size_t i = 0; i < n; i++)
        s->df[i] = pb->f[i] - s->f0[i];
    memcpy(s->z, x, n * sizeof(double));
    memcpy(s->z + n, v, n * sizeof(double));
    memset(s->zn, 0, m * sizeof(double));
    gemv_add(m, m, s->Phi, s->z, s->zn);
    gemv_add(m, n, s->G0, s->f0, s->zn);
    gemv_add(m, n, s->G1, s->df, s->zn);
    memcpy(s->f0, pb->f, n * sizeof(double));
    s->t_f0 = t1;
    for (size_t j = 0; j < s->nh; j++) {
        double th = s->omega[j] * t + s->phase[j], sn = sin(th), cs = cos(th);
        double s1 = sn * s->rot[2 * j] + cs * s->rot[2 * j + 1]; /* sin(Ω t1 + φ) */
        for (size_t i = 0; i < m; i++)
            s->zn[i] += s->Gs[j * m + i] * sn + s->Gc[j * m + i] * cs;
        for (size_t i = 0; i < n; i++)
            pb->f[i] += s->bh[j * n + i] * s1; /* total f(t1) */
    }
    memcpy(x, s->zn, n * sizeof(double));
    memcpy(v, s->zn + n, n * sizeof(double));
    vb_tr_accel_f(pb, pb->f, x, v, a);
    return VB_OK;
}

const vb_integrator vb_integrator_exact = {
    .name = "exact", .init = exact_init, .step = exact_step, .restart = NULL, .free = exact_free};
