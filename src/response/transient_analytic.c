/*
 * transient_analytic.c: closed-form response of a one-DOF system, used as the
 * reference for the integrators.
 *
 * m x'' + c x' + k x = f(t), ωn = √(k/m), ζ = c/(2√(km)). Free response g(t)
 * of (x0, v0):
 *   ζ < 1: e^{−ζωn t}(x0 cos ωd t + (v0 + ζωn x0)/ωd sin ωd t)
 *   ζ = 1: e^{−ωn t}(x0 + (v0 + ωn x0) t)
 *   ζ > 1: A e^{s1 t} + B e^{s2 t}, s1,2 = −ζωn ± ωn√(ζ² − 1),
 *          A = (v0 − s2 x0)/(s1 − s2), B = (s1 x0 − v0)/(s1 − s2)
 * Harmonic F sin(Ωt + φ): steady state Im(F e^{i(Ωt+φ)}/(k − mΩ² + icΩ)), plus
 * the free response that cancels its initial value and velocity; undamped at
 * resonance the particular solution is −F/(2mωn) t cos(ωn t + φ). A step F at
 * t0 adds (F/k)(1 − g₁(t − t0)), g₁ the free response of (1, 0); an impulse p
 * at t0 adds (p/m) g₂(t − t0), g₂ that of (0, 1). Reference: S. S. Rao,
 * Mechanical Vibrations, 6th ed., §2.6 and §3.3-3.4.
 */
#include <float.h>
#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "vibra/model/system.h"
#include "response/transient_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

/* |Ω − ωn| <= RESONANT_RTOL ωn with c = 0 uses the resonant particular solution:
 * the regular one loses ε/δ to cancellation, the resonant one errs by δωn t. */
#define RESONANT_RTOL 1e-8

typedef struct an_state {
    double m, c, k, wn, zeta;
    double x0, v0;
    double r0; /* ground-motion influence of the DOF (1 translation, 0 rotation) */
    const vb_loads *loads;
    double *scale; /* T row of each model DOF (one entry): the load factor on the DOF */
    size_t n_full;
} an_state;

typedef struct xva {
    double x, v, a;
} xva;

/* Free response of (x0, v0) at t >= 0. */
static xva free_resp(const an_state *s, double x0, double v0, double t)
{
    double wn = s->wn, z = s->zeta, x, v;
    if (fabs(z - 1) <= 4 * DBL_EPSILON) {
        double e = exp(-wn * t), b = v0 + wn * x0;
        x = e * (x0 + b * t);
        v = e * (b - wn * (x0 + b * t));
    } else if (z < 1) {
        double wd = wn * sqrt(1 - z * z), sg = z * wn, e = exp(-sg * t);
        double B = (v0 + sg * x0) / wd, cs = cos(wd * t), sn = sin(wd * t);
        x = e * (x0 * cs + B * sn);
        v = e * (-sg * (x0 * cs + B * sn) + wd * (-x0 * sn + B * cs));
    } else {
        double q = wn * sqrt(z * z - 1), s1 = -z * wn + q, s2 = -z * wn - q;
        double A = (v0 - s2 * x0) / (s1 - s2), B = (s1 * x0 - v0) / (s1 - s2);
        x = A * exp(s1 * t) + B * exp(s2 * t);
        v = A * s1 * exp(s1 * t) + B * s2 * exp(s2 * t);
    }
    xva r = {x, v, -(s->c * v + s->k * x) / s->m};
    return r;
}

/* Response to F sin(Ωt + φ) from rest at t = 0. */
static xva harmonic(const an_state *s, double F, double W, double ph, double t)
{
    xva p, p0;
    if (s->c == 0 && fabs(W - s->wn) <= RESONANT_RTOL * s->wn) {
        double g = -F / (2 * s->m * s->wn), w = s->wn, th = w * t + ph;
        p = (xva){g * t * cos(th), g * (cos(th) - w * t * sin(th)),
                  g * (-2 * w * sin(th) - w * w * t * cos(th))};
        p0 = (xva){0, g * cos(ph), 0};
    } else {
        double complex X = F / (s->k - s->m * W * W + I * s->c * W);
        double complex e = cexp(I * (W * t + ph)), e0 = cexp(I * ph);
        p = (xva){cimag(X * e), cimag(I * W * X * e), cimag(-W * W * X * e)};
        p0 = (xva){cimag(X * e0), cimag(I * W * X * e0), 0};
    }
    xva h = free_resp(s, -p0.x, -p0.v, t);
    return (xva){p.x + h.x, p.v + h.v, p.a + h.a};
}

static void add(xva *r, xva d, double f)
{
    r->x += f * d.x, r->v += f * d.v, r->a += f * d.a;
}

/* Response from rest to a unit step at τ = 0: (1/k)(1 − g₁(τ)); 0 for τ < 0. */
static xva step_resp(const an_state *s, double tau)
{
    if (tau < 0) return (xva){0, 0, 0};
    xva g = free_resp(s, 1.0, 0.0, tau);
    return (xva){(1 - g.x) / s->k, -g.v / s->k, -g.a / s->k};
}

/* Response from rest to a unit ramp F = τ: the integral of the step response,
 * (1/k)(τ + (m g₁'(τ) + c(g₁(τ) − 1))/k) since ∫g₁ = −(m g₁' + c(g₁ − 1))/k. */
static xva ramp_resp(const an_state *s, double tau)
{
    if (tau < 0) return (xva){0, 0, 0};
    xva g = free_resp(s, 1.0, 0.0, tau);
    double x = (tau + (s->m * g.v + s->c * (g.x - 1)) / s->k) / s->k;
    return (xva){x, (1 - g.x) / s->k, -g.v / s->k};
}

/* A table (zero outside its samples) as steps at its ends and ramps at its kinks. */
static void table_resp(const an_state *s, const vb_load *l, double t, double f, xva *r)
{
    size_t n = l->n_samples;
    add(r, step_resp(s, t - l->t_s[0]), f * l->value[0]);
    add(r, step_resp(s, t - l->t_s[n - 1]), -f * l->value[n - 1]);
    double before = 0;
    for (size_t i = 0; i < n; i++) {
        double after =
            i + 1 < n ? (l->value[i + 1] - l->value[i]) / (l->t_s[i + 1] - l->t_s[i]) : 0;
        add(r, ramp_resp(s, t - l->t_s[i]), f * (after - before));
        before = after;
    }
}

/* Pulses as sums of steps, ramps and started sines. */
static void pulse_resp(const an_state *s, const vb_load *l, double t, double f, xva *r)
{
    double a = l->amplitude * f, d = l->duration_s, tau = t - l->t0_s;
    if (l->shape == VB_PULSE_RECTANGULAR) {
        add(r, step_resp(s, tau), a);
        add(r, step_resp(s, tau - d), -a);
    } else if (l->shape == VB_PULSE_TRIANGULAR) {
        add(r, ramp_resp(s, tau), 2 * a / d);
        add(r, ramp_resp(s, tau - d / 2), -4 * a / d);
        add(r, ramp_resp(s, tau - d), 2 * a / d);
    } else { /* a sin(πτ/d) on [0, d] = started sines at 0 and d (sin(Ω(τ−d)) = −sin Ωτ) */
        double W = VB_PI / d;
        if (tau >= 0) add(r, harmonic(s, a, W, 0, tau), 1);
        if (tau >= d) add(r, harmonic(s, a, W, 0, tau - d), 1);
    }
}

static void load_resp(const an_state *s, const vb_load *l, double t, xva *r)
{
    double f = l->kind == VB_LOAD_GROUND ? -s->m * s->r0 : s->scale[l->dof], tau = t - l->t0_s;
    switch (l->kind) {
    case VB_LOAD_HARMONIC:
    case VB_LOAD_UNBALANCE:
        add(r, harmonic(s, l->amplitude, VB_TWO_PI * l->freq_hz, l->phase_rad, t), f);
        break;
    case VB_LOAD_STEP:
        add(r, step_resp(s, tau), f * l->amplitude);
        break;
    case VB_LOAD_RAMP:
        add(r, ramp_resp(s, tau), f * l->rate);
        add(r, ramp_resp(s, t - l->t1_s), -f * l->rate);
        break;
    case VB_LOAD_IMPULSE:
        if (tau >= 0) add(r, free_resp(s, 0.0, 1.0, tau), f * l->amplitude / s->m);
        break;
    case VB_LOAD_PULSE:
        pulse_resp(s, l, t, f, r);
        break;
    case VB_LOAD_TABLE:
    case VB_LOAD_GROUND:
        table_resp(s, l, t, f, r);
        break;
    }
}

static xva response(const an_state *s, double t)
{
    xva r = free_resp(s, s->x0, s->v0, t);
    for (size_t i = 0; i < s->loads->n; i++)
        load_resp(s, &s->loads->load[i], t, &r);
    return r;
}

static int check_supported(const vb_tr_problem *pb, vb_error *err)
{
    if (pb->n != 1)
        return vb_error_set(err, VB_EUNSUPPORTED,
                            "the analytic method needs a one-DOF model (this one has %zu)", pb->n);
    if (!(pb->sys->K[0] > 0))
        return vb_error_set(err, VB_EUNSUPPORTED, "the analytic method needs k > 0");
    return VB_OK;
}

static void an_free(void *p)
{
    an_state *s = p;
    if (s) free(s->scale);
    free(s);
}

static int an_init(void **state, const vb_tr_problem *pb, const double *x0, const double *v0,
                   vb_error *err)
{
    int st = check_supported(pb, err);
    if (st) return st;
    an_state *s = vb_calloc(1, sizeof *s);
    if (!s) return vb_error_set(err, VB_ENOMEM, "out of memory");
    const vb_system *sys = pb->sys;
    s->m = sys->M[0], s->c = sys->C[0], s->k = sys->K[0];
    s->wn = sqrt(s->k / s->m);
    s->zeta = s->c / (2 * sqrt(s->k * s->m));
    s->x0 = x0[0], s->v0 = v0[0], s->r0 = sys->r[0];
    s->loads = pb->loads;
    s->n_full = sys->n_full;
    if (!(s->scale = vb_malloc(sys->n_full * sizeof(double)))) {
        free(s);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t d = 0; d < sys->n_full; d++)
        vb_system_t_row(sys, (long)d, &s->scale[d]);
    *state = s;
    return VB_OK;
}

static int an_step(void *p, vb_tr_problem *pb, double t, double h, double *x, double *v, double *a,
                   vb_error *err)
{
    (void)err, (void)pb;
    xva r = response(p, t + h);
    x[0] = r.x, v[0] = r.v, a[0] = r.a;
    return VB_OK;
}

const vb_integrator vb_integrator_analytic = {.name = "analytic",
                                              .handles_loads = 1,
                                              .init = an_init,
                                              .step = an_step,
                                              .restart = NULL,
                                              .free = an_free};
