/*
 * transient_exact.c: exact discretisation with first-order hold.
 *
 * With z = [x; v], z' = A z + B f, A = [0 I; −M⁻¹K −M⁻¹C], B = [0; M⁻¹],
 * and f linear over a step, z(t+h) = Φ z + Γ0 f(t) + Γ1 (f(t+h) − f(t)),
 * where Φ, Γ0, Γ1 are the top blocks of exp([Ah Bh 0; 0 0 I; 0 0 0]) (the
 * augmented-matrix trick of C. Van Loan, IEEE TAC 23(3), 1978). Exact for
 * forces that are linear over a step; the driver splits steps at the corners of
 * the loads, so steps, ramps, rectangular and triangular pulses and tables
 * (piecewise linear) are exact wherever their corners fall.
 *
 * Harmonic and unbalance loads F sin(Ωt + φ) b are not held: each is generated
 * exactly by the oscillator s' = Ωc, c' = −Ωs appended to the state, so the
 * step adds G_s sin(Ωt + φ) + G_c cos(Ωt + φ), the last two columns of
 * exp([Ah F B b h 0; 0 0 Ωh; 0 −Ωh 0]). The response to them is exact at any dt.
 * A half-sine pulse is such an oscillator (Ω = π/d, φ = −Ω t0) switched on
 * over the pieces inside [t0, t0 + d].
 *
 * The propagator (Φ, Γ0, Γ1, G_s, G_c) of the output step is made in init;
 * those of the pieces of split steps are made on first use into a few cached
 * slots on workspace allocated in init, so a step allocates nothing.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/model/system.h"
#include "response/transient_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"
#include "base/expm_internal.h"
#include "vibra/base/expm.h"

/* The propagator of one step length. */
typedef struct exact_prop {
    double h;              /* s; NAN while the slot is empty */
    double *Phi, *G0, *G1; /* 2n×2n, 2n×n, 2n×n */
    double *Gs, *Gc;       /* 2n×nh: response columns of the oscillators */
    double *rot;           /* 2×nh: cos Ωh, sin Ωh */
} exact_prop;

/* Slots: the output step, and pieces of split steps (round robin). Pieces of a
 * table sampled off the grid repeat a few lengths, which the slots keep. */
#define N_PROP 5

typedef struct exact_state {
    size_t n;
    exact_prop prop[N_PROP];
    size_t next_slot;  /* 1 .. N_PROP-1: the slot a new piece length takes */
    double *E, *X, *w; /* 4n×4n each, expm workspace VB_EXPM_WORK(4n) */
    lapack_int *ipiv;  /* 4n */
    double *z, *zn, *f0, *df;
    double t_f0;           /* time of the held force cached in f0 (NAN: none) */
    vb_loads rest;         /* the loads that are held (shallow copies: tables not owned) */
    size_t nh;             /* oscillators: harmonic loads and half-sine pulses */
    double *omega, *phase; /* nh each, rad/s and rad */
    double *t_on, *t_off;  /* nh each: the oscillator acts while t_piece is inside */
    double *bh;            /* n×nh: their force vectors F Tᵀe_dof */
} exact_state;

static void prop_free(exact_prop *p)
{
    free(p->Phi);
    free(p->G0);
    free(p->G1);
    free(p->Gs);
    free(p->Gc);
    free(p->rot);
}

static int prop_alloc(exact_prop *p, size_t n, size_t nh)
{
    size_t m = 2 * n;
    p->h = NAN;
    p->Phi = vb_malloc(m * m * sizeof(double));
    p->G0 = vb_malloc(m * n * sizeof(double)), p->G1 = vb_malloc(m * n * sizeof(double));
    p->Gs = vb_util_zeros(m * (nh + 1)), p->Gc = vb_util_zeros(m * (nh + 1));
    p->rot = vb_util_zeros(2 * (nh + 1));
    return p->Phi && p->G0 && p->G1 && p->Gs && p->Gc && p->rot ? VB_OK : VB_ENOMEM;
}

static void exact_free(void *p)
{
    exact_state *s = p;
    if (!s) return;
    for (int k = 0; k < N_PROP; k++)
        prop_free(&s->prop[k]);
    free(s->E);
    free(s->X);
    free(s->w);
    free(s->ipiv);
    free(s->z);
    free(s->zn);
    free(s->f0);
    free(s->df);
    free(s->rest.load);
    free(s->omega);
    free(s->phase);
    free(s->t_on);
    free(s->t_off);
    free(s->bh);
    free(s);
}

static int is_oscillator(const vb_load *l)
{
    return l->kind == VB_LOAD_HARMONIC || l->kind == VB_LOAD_UNBALANCE ||
           (l->kind == VB_LOAD_PULSE && l->shape == VB_PULSE_HALF_SINE);
}

/* Oscillator j from load l: amplitude vector, Ω, φ and the time it acts. */
static void add_oscillator(exact_state *s, const vb_tr_problem *pb, const vb_load *l)
{
    size_t n = pb->n, j = s->nh++;
    vb_system_t_row(pb->sys, l->dof, s->bh + j * n); /* Tᵀ e_dof = row dof of T */
    for (size_t k = 0; k < n; k++)
        s->bh[j * n + k] *= l->amplitude;
    if (l->kind == VB_LOAD_PULSE) {
        s->omega[j] = VB_PI / l->duration_s, s->phase[j] = -s->omega[j] * l->t0_s;
        s->t_on[j] = l->t0_s, s->t_off[j] = l->t0_s + l->duration_s;
    } else {
        s->omega[j] = VB_TWO_PI * l->freq_hz, s->phase[j] = l->phase_rad;
        s->t_on[j] = -INFINITY, s->t_off[j] = INFINITY;
    }
}

/* Split the loads into the held ones (s->rest) and the oscillators. */
static int split_loads(exact_state *s, const vb_tr_problem *pb)
{
    const vb_loads *L = pb->loads;
    size_t n = pb->n, nh = 0;
    for (size_t i = 0; i < L->n; i++)
        nh += is_oscillator(&L->load[i]);
    s->rest.load = vb_malloc((L->n - nh + 1) * sizeof(vb_load));
    s->omega = vb_malloc((nh + 1) * sizeof(double)),
    s->phase = vb_malloc((nh + 1) * sizeof(double));
    s->t_on = vb_malloc((nh + 1) * sizeof(double)), s->t_off = vb_malloc((nh + 1) * sizeof(double));
    s->bh = vb_util_zeros(n * (nh + 1));
    if (!s->rest.load || !s->omega || !s->phase || !s->t_on || !s->t_off || !s->bh)
        return VB_ENOMEM;
    for (size_t i = 0; i < L->n; i++) {
        const vb_load *l = &L->load[i];
        if (is_oscillator(l))
            add_oscillator(s, pb, l);
        else
            s->rest.load[s->rest.n++] = *l;
    }
    for (int k = 0; k < N_PROP; k++)
        if (prop_alloc(&s->prop[k], n, nh)) return VB_ENOMEM;
    return VB_OK;
}

/* G_s, G_c of oscillator j for step h from exp of the (2n+2) augmented matrix. */
static int harmonic_columns(exact_state *s, const vb_tr_problem *pb, double h, size_t j,
                            exact_prop *P, vb_error *err)
{
    size_t n = pb->n, m = 2 * n, N = m + 2;
    double *E = s->E, *X = s->X;
    memset(E, 0, N * N * sizeof(double));
    for (size_t i = 0; i < n; i++) {
        VB_AT(E, N, i, n + i) = h;
        double bi = 0;
        for (size_t k = 0; k < n; k++) {
            VB_AT(E, N, n + i, k) = -h * VB_AT(pb->MinvK, n, i, k);
            VB_AT(E, N, n + i, n + k) = -h * VB_AT(pb->MinvC, n, i, k);
            bi += VB_AT(pb->Minv, n, i, k) * s->bh[j * n + k];
        }
        VB_AT(E, N, n + i, m) = h * bi;
    }
    VB_AT(E, N, m, m + 1) = s->omega[j] * h;
    VB_AT(E, N, m + 1, m) = -s->omega[j] * h;
    int st = vb_expm_work(N, E, X, s->w, s->ipiv, err);
    for (size_t i = 0; st == VB_OK && i < m; i++) {
        P->Gs[j * m + i] = VB_AT(X, N, i, m);
        P->Gc[j * m + i] = VB_AT(X, N, i, m + 1);
    }
    P->rot[2 * j] = cos(s->omega[j] * h);
    P->rot[2 * j + 1] = sin(s->omega[j] * h);
    return st;
}

/* The augmented matrix of the file comment for step h, size 4n. */
static void augmented(const vb_tr_problem *pb, double h, double *E)
{
    size_t n = pb->n, N = 4 * n;
    memset(E, 0, N * N * sizeof(double));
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

/* Fill P with the propagator of step h (on the state's workspace). */
static int prop_make(exact_state *s, const vb_tr_problem *pb, double h, exact_prop *P,
                     vb_error *err)
{
    size_t n = pb->n, N = 4 * n, m = 2 * n;
    P->h = NAN;
    augmented(pb, h, s->E);
    int st = vb_expm_work(N, s->E, s->X, s->w, s->ipiv, err);
    for (size_t j = 0; st == VB_OK && j < m; j++)
        for (size_t i = 0; i < m; i++)
            VB_AT(P->Phi, m, i, j) = VB_AT(s->X, N, i, j);
    for (size_t j = 0; st == VB_OK && j < n; j++)
        for (size_t i = 0; i < m; i++) {
            VB_AT(P->G0, m, i, j) = VB_AT(s->X, N, i, m + j);
            VB_AT(P->G1, m, i, j) = VB_AT(s->X, N, i, m + n + j);
        }
    for (size_t j = 0; st == VB_OK && j < s->nh; j++)
        st = harmonic_columns(s, pb, h, j, P, err);
    if (st == VB_OK) P->h = h;
    return st;
}

static int prop_get(exact_state *s, const vb_tr_problem *pb, double h, const exact_prop **P,
                    vb_error *err)
{
    for (int k = 0; k < N_PROP; k++)
        if (vb_tr_same_h(pb, s->prop[k].h, h)) {
            *P = &s->prop[k];
            return VB_OK;
        }
    exact_prop *q = &s->prop[s->next_slot];
    s->next_slot = s->next_slot + 1 < N_PROP ? s->next_slot + 1 : 1;
    *P = q;
    return prop_make(s, pb, h, q, err);
}

static int exact_init(void **state, const vb_tr_problem *pb, const double *x0, const double *v0,
                      vb_error *err)
{
    (void)x0, (void)v0;
    size_t n = pb->n, N = 4 * n, m = 2 * n;
    exact_state *s = vb_calloc(1, sizeof *s);
    int st = VB_OK;
    if (s) {
        s->n = n;
        s->t_f0 = NAN;
        s->next_slot = 1;
        s->E = vb_malloc(N * N * sizeof(double)), s->X = vb_malloc(N * N * sizeof(double));
        s->w = vb_malloc(VB_EXPM_WORK(N) * sizeof(double));
        s->ipiv = vb_malloc(N * sizeof(lapack_int));
        s->z = vb_util_zeros(m), s->zn = vb_util_zeros(m);
        s->f0 = vb_util_zeros(n), s->df = vb_util_zeros(n);
    }
    if (!s || !s->E || !s->X || !s->w || !s->ipiv || !s->z || !s->zn || !s->f0 || !s->df ||
        split_loads(s, pb))
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (st == VB_OK) st = prop_make(s, pb, pb->h, &s->prop[0], err);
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

/* The held forces at both ends of the step into f0 and pb->f, on its piece. */
static void held_forces(exact_state *s, vb_tr_problem *pb, double t, double t1)
{
    size_t n = s->n;
    if (s->rest.n == 0) { /* only oscillators (or no loads): nothing is held */
        memset(pb->f, 0, n * sizeof(double));
        return;
    }
    if (pb->at_corner || s->t_f0 != t) /* else f0 holds the previous step's end force */
        vb_loads_eval_piece(&s->rest, pb->sys, t, pb->t_piece, s->f0, pb->fwork);
    vb_loads_eval_piece(&s->rest, pb->sys, t1, pb->t_piece, pb->f, pb->fwork);
}

/* Add the oscillators acting on this piece to zn and their force at t1 to pb->f. */
static void add_oscillators(exact_state *s, const exact_prop *P, vb_tr_problem *pb, double t)
{
    size_t n = s->n, m = 2 * n;
    for (size_t j = 0; j < s->nh; j++) {
        if (!(pb->t_piece > s->t_on[j] && pb->t_piece < s->t_off[j]) && !isnan(pb->t_piece))
            continue;
        double th = s->omega[j] * t + s->phase[j], sn = sin(th), cs = cos(th);
        double s1 = sn * P->rot[2 * j] + cs * P->rot[2 * j + 1]; /* sin(Ω t1 + φ) */
        for (size_t i = 0; i < m; i++)
            s->zn[i] += P->Gs[j * m + i] * sn + P->Gc[j * m + i] * cs;
        for (size_t i = 0; i < n; i++)
            pb->f[i] += s->bh[j * n + i] * s1; /* total f(t1) */
    }
}

static int exact_step(void *p, vb_tr_problem *pb, double t, double h, double *x, double *v,
                      double *a, vb_error *err)
{
    exact_state *s = p;
    size_t n = s->n, m = 2 * n;
    const exact_prop *P = NULL;
    int st = prop_get(s, pb, h, &P, err);
    if (st) return st;
    double t1 = t + h;
    held_forces(s, pb, t, t1);
    for (size_t i = 0; i < n; i++)
        s->df[i] = pb->f[i] - s->f0[i];
    memcpy(s->z, x, n * sizeof(double));
    memcpy(s->z + n, v, n * sizeof(double));
    memset(s->zn, 0, m * sizeof(double));
    gemv_add(m, m, P->Phi, s->z, s->zn);
    gemv_add(m, n, P->G0, s->f0, s->zn);
    gemv_add(m, n, P->G1, s->df, s->zn);
    memcpy(s->f0, pb->f, n * sizeof(double));
    s->t_f0 = t1;
    add_oscillators(s, P, pb, t);
    memcpy(x, s->zn, n * sizeof(double));
    memcpy(v, s->zn + n, n * sizeof(double));
    vb_tr_accel_f(pb, pb->f, x, v, a);
    return VB_OK;
}

const vb_integrator vb_integrator_exact = {
    .name = "exact", .init = exact_init, .step = exact_step, .restart = NULL, .free = exact_free};
