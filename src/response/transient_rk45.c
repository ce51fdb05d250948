/*
 * transient_rk45.c: Dormand–Prince 5(4) with FSAL, step-size control and dense
 * output, on the first-order form y = [x; v], y' = [v; M⁻¹(f − C v − K x)].
 *
 * Tableau and the continuous extension from J. R. Dormand, P. J. Prince,
 * J. Comput. Appl. Math. 6, 1980, and E. Hairer, S. P. Nørsett, G. Wanner,
 * Solving ODEs I, 2nd ed., §II.4-II.6 (the DOPRI5 dense output). GSL's
 * odeiv2 has no Dormand–Prince 5(4) stepper (rkf45 is Fehlberg, rk8pd the
 * 8(7) pair), so the stepper is written here in GSL's style. The error norm is
 * the RMS of e_i/(atol + rtol max(|y_i|, |y_new_i|)); a step is accepted when it
 * is <= 1, and the next step is h·clamp(0.9 err^(−1/5), 0.2, 5).
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "response/transient_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
static const double a21 = 1.0 / 5;
static const double a31 = 3.0 / 40, a32 = 9.0 / 40;
static const double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
static const double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                    a54 = -212.0 / 729;
static const double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                    a65 = -5103.0 / 18656;
static const double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                    a76 = 11.0 / 84;
static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                    e6 = 22.0 / 525, e7 = -1.0 / 40;
static const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                    d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                    d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

typedef struct rk_state {
    size_t m;      /* 2n */
    double tc, hc; /* time of y, next step size */
    double tp, hp; /* the last accepted step [tp, tp + hp] for dense output */
    size_t steps;
    double *y, *yn, *ys, *k[7], *r[5];
} rk_state;

static void rk_free(void *p)
{
    rk_state *s = p;
    if (!s) return;
    free(s->y);
    free(s->yn);
    free(s->ys);
    for (int i = 0; i < 7; i++)
        free(s->k[i]);
    for (int i = 0; i < 5; i++)
        free(s->r[i]);
    free(s);
}

static void deriv(vb_tr_problem *pb, double t, const double *y, double *dy)
{
    size_t n = pb->n;
    memcpy(dy, y + n, n * sizeof(double));
    vb_tr_accel(pb, t, y, y + n, dy + n);
}

/* ys = y + h Σ c_j k_j over the given stages. */
static void stage(const rk_state *s, double h, const double *c, int nk, double *ys)
{
    for (size_t i = 0; i < s->m; i++) {
        double acc = 0;
        for (int j = 0; j < nk; j++)
            acc += c[j] * s->k[j][i];
        ys[i] = s->y[i] + h * acc;
    }
}

/* One Dormand–Prince step of size h from (tc, y) into yn and k[1..6]; returns the error norm. */
static double dp_step(rk_state *s, vb_tr_problem *pb, double h)
{
    const double r2[] = {a21}, r3[] = {a31, a32}, r4[] = {a41, a42, a43},
                 r5[] = {a51, a52, a53, a54}, r6[] = {a61, a62, a63, a64, a65},
                 r7[] = {a71, 0, a73, a74, a75, a76};
    const double *rows[] = {r2, r3, r4, r5, r6}, cs[] = {c2, c3, c4, c5, 1.0};
    for (int st = 0; st < 5; st++) {
        stage(s, h, rows[st], st + 1, s->ys);
        deriv(pb, s->tc + cs[st] * h, s->ys, s->k[st + 1]);
    }
    stage(s, h, r7, 6, s->yn);
    deriv(pb, s->tc + h, s->yn, s->k[6]);
    const vb_transient_opts *o = pb->opts;
    double sum = 0;
    for (size_t i = 0; i < s->m; i++) {
        double e = h * (e1 * s->k[0][i] + e3 * s->k[2][i] + e4 * s->k[3][i] + e5 * s->k[4][i] +
                        e6 * s->k[5][i] + e7 * s->k[6][i]);
        double sc = o->atol + o->rtol * fmax(fabs(s->y[i]), fabs(s->yn[i]));
        sum += (e / sc) * (e / sc);
    }
    return sqrt(sum / (double)s->m);
}

/* Dense-output coefficients of the accepted step [tc, tc + h]. */
static void dense(rk_state *s, double h)
{
    for (size_t i = 0; i < s->m; i++) {
        double dy = s->yn[i] - s->y[i], bs = h * s->k[0][i] - dy;
        s->r[0][i] = s->y[i];
        s->r[1][i] = dy;
        s->r[2][i] = bs;
        s->r[3][i] = dy - h * s->k[6][i] - bs;
        s->r[4][i] = h * (d1 * s->k[0][i] + d3 * s->k[2][i] + d4 * s->k[3][i] + d5 * s->k[4][i] +
                          d6 * s->k[5][i] + d7 * s->k[6][i]);
    }
}

static void accept(rk_state *s, double h)
{
    dense(s, h);
    s->tp = s->tc, s->hp = h;
    s->tc += h;
    double *t = s->y;
    s->y = s->yn, s->yn = t;
    t = s->k[0], s->k[0] = s->k[6], s->k[6] = t; /* FSAL */
}

/* Advance (tc, y) past tend with adaptive steps (not beyond t_final). */
static int adaptive_to(rk_state *s, vb_tr_problem *pb, double tend, double t_final, vb_error *err)
{
    while (s->tc < tend) {
        double h = fmin(s->hc, t_final - s->tc);
        if (h <= 16 * DBL_EPSILON * fabs(s->tc) || !(h > 0))
            return vb_error_set(err, VB_ENOCONV, "rk45 step size underflow at t = %g s", s->tc);
        if (++s->steps > pb->opts->max_steps)
            return vb_error_set(err, VB_EMAXSTEPS, "rk45 exceeded %zu steps at t = %g s",
                                pb->opts->max_steps, s->tc);
        double e = dp_step(s, pb, h);
        double fac = e > 0 ? 0.9 * pow(e, -0.2) : 5.0;
        fac = fmin(5.0, fmax(0.2, fac));
        if (e <= 1.0) {
            accept(s, h);
            s->hc = h * fac;
        } else {
            s->hc = h * fmin(1.0, fac);
        }
    }
    return VB_OK;
}

/* y at t in the last accepted step, into out. */
static void interpolate(const rk_state *s, double t, double *out)
{
    double th = (t - s->tp) / s->hp, th1 = 1 - th;
    for (size_t i = 0; i < s->m; i++)
        out[i] = s->r[0][i] +
                 th * (s->r[1][i] + th1 * (s->r[2][i] + th * (s->r[3][i] + th1 * s->r[4][i])));
}

/* Hairer's starting step: 0.01 ‖y‖/‖y'‖ in the error weights, within (0, h_out]. */
static double first_step(const rk_state *s, const vb_tr_problem *pb)
{
    double d0 = 0, d1n = 0;
    const vb_transient_opts *o = pb->opts;
    for (size_t i = 0; i < s->m; i++) {
        double sc = o->atol + o->rtol * fabs(s->y[i]);
        d0 += (s->y[i] / sc) * (s->y[i] / sc);
        d1n += (s->k[0][i] / sc) * (s->k[0][i] / sc);
    }
    double h = (d0 < 1e-10 || d1n < 1e-10) ? 1e-6 : 0.01 * sqrt(d0 / d1n);
    return fmin(h, pb->h);
}

static void rk_restart(void *p, vb_tr_problem *pb, double t, const double *x, const double *v)
{
    rk_state *s = p;
    size_t n = pb->n;
    memcpy(s->y, x, n * sizeof(double));
    memcpy(s->y + n, v, n * sizeof(double));
    s->tc = t;
    deriv(pb, t, s->y, s->k[0]);
    if (pb->opts->adaptive) s->hc = first_step(s, pb);
}

static int rk_init(void **state, const vb_tr_problem *pb, const double *x0, const double *v0,
                   vb_error *err)
{
    size_t m = 2 * pb->n;
    rk_state *s = vb_calloc(1, sizeof *s);
    int ok = s != NULL;
    if (ok) {
        s->m = m;
        s->y = vb_util_zeros(m), s->yn = vb_util_zeros(m), s->ys = vb_util_zeros(m);
        ok = s->y && s->yn && s->ys;
        for (int i = 0; i < 7; i++)
            ok = (s->k[i] = vb_util_zeros(m)) && ok;
        for (int i = 0; i < 5; i++)
            ok = (s->r[i] = vb_util_zeros(m)) && ok;
    }
    if (!ok) {
        rk_free(s);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    rk_restart(s, (vb_tr_problem *)pb, 0.0, x0, v0);
    *state = s;
    return VB_OK;
}

static int rk_step(void *p, vb_tr_problem *pb, double t, double h, double *x, double *v, double *a,
                   vb_error *err)
{
    rk_state *s = p;
    size_t n = pb->n;
    double t1 = t + h;
    if (!pb->opts->adaptive) {
        dp_step(s, pb, h);
        accept(s, h);
        memcpy(s->ys, s->y, s->m * sizeof(double));
    } else { /* never past the next corner of the loads */
        int st = adaptive_to(s, pb, t1 * (1 - 4 * DBL_EPSILON), pb->t_break, err);
        if (st) return st;
        interpolate(s, t1, s->ys);
    }
    memcpy(x, s->ys, n * sizeof(double));
    memcpy(v, s->ys + n, n * sizeof(double));
    vb_tr_accel(pb, t1, x, v, a);
    return VB_OK;
}

const vb_integrator vb_integrator_rk45 = {
    .name = "rk45", .init = rk_init, .step = rk_step, .restart = rk_restart, .free = rk_free};
