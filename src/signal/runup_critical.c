/*
 * runup_critical.c: critical speeds from an order track (vibra/signal/runup.h):
 * peaks of the amplitude against rpm, their half-power speeds, amplification
 * factor AF = Nc / (N2 - N1) and phase change, as API 684 (2005, sec. 2.8,
 * "amplification factor", half-power method on a Bode plot) reads them from
 * coast-down data.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/alloc.h"
#include "vibra/signal/runup.h"

vb_runup_critical_opts vb_runup_critical_opts_default(void)
{
    vb_runup_critical_opts o = {0.1};
    return o;
}

typedef struct track {
    size_t n;
    double *x, *a, *ph; /* rpm, amplitude, phase, rpm ascending */
} track;

typedef struct keyed {
    double rpm;
    size_t i;
} keyed;

static int by_rpm(const void *a, const void *b)
{
    const keyed *u = a, *v = b;
    if (u->rpm != v->rpm) return (u->rpm > v->rpm) - (u->rpm < v->rpm);
    return (u->i > v->i) - (u->i < v->i);
}

static int sorted(const vb_order_result *r, size_t o, track *t)
{
    size_t n = r->n_blocks;
    keyed *idx = vb_calloc(n, sizeof *idx);
    t->n = n;
    t->x = vb_calloc(3 * n, sizeof *t->x);
    if (!idx || !t->x) {
        free(idx);
        free(t->x);
        return VB_ENOMEM;
    }
    t->a = t->x + n, t->ph = t->x + 2 * n;
    for (size_t i = 0; i < n; i++)
        idx[i] = (keyed){r->rpm[i], i};
    qsort(idx, n, sizeof *idx, by_rpm);
    for (size_t i = 0; i < n; i++) {
        t->x[i] = r->rpm[idx[i].i];
        t->a[i] = r->amplitude[o * n + idx[i].i];
        t->ph[i] = r->phase_deg[o * n + idx[i].i];
    }
    free(idx);
    return VB_OK;
}

/* Linear interpolation of y between samples i and i+1 at x. */
static double lerp_at(const track *t, const double *y, size_t i, double x)
{
    double d = t->x[i + 1] - t->x[i];
    double f = d > 0 ? (x - t->x[i]) / d : 0.5;
    return y[i] + f * (y[i + 1] - y[i]);
}

/* rpm where the track falls to thr walking from peak i by dir (-1, +1); 0 when
 * the end comes first or a value above the peak does (another peak's band). */
static int half_power(const track *t, size_t i, int dir, double thr, double *at, size_t *seg)
{
    for (size_t j = i;;) {
        if ((dir < 0 && j == 0) || (dir > 0 && j + 1 == t->n)) return 0;
        size_t k = dir < 0 ? j - 1 : j + 1;
        if (t->a[k] > t->a[i]) return 0;
        if (t->a[k] <= thr) {
            size_t lo = dir < 0 ? k : j; /* segment lo .. lo+1 straddles thr */
            double f = (thr - t->a[lo]) / (t->a[lo + 1] - t->a[lo]);
            *at = t->x[lo] + f * (t->x[lo + 1] - t->x[lo]);
            *seg = lo;
            return 1;
        }
        j = k;
    }
}

/* Parabola through points i-1, i, i+1: vertex abscissa and value. */
static void vertex(const track *t, size_t i, double *xv, double *yv)
{
    double x0 = t->x[i - 1], x1 = t->x[i], x2 = t->x[i + 1];
    double y0 = t->a[i - 1], y1 = t->a[i], y2 = t->a[i + 1];
    double d1 = (y1 - y0) / (x1 - x0), d2 = (y2 - y1) / (x2 - x1), a = (d2 - d1) / (x2 - x0);
    *xv = x1, *yv = y1;
    if (!(a < 0) || !isfinite(a)) return;
    double x = 0.5 * (x0 + x1 - d1 / a);
    if (!(x > x0 && x < x2)) return;
    *xv = x;
    *yv = y0 + d1 * (x - x0) + a * (x - x0) * (x - x1);
}

static int peak_at(const track *t, size_t i, vb_runup_critical *c)
{
    double xv, yv, n1, n2;
    size_t s1, s2;
    vertex(t, i, &xv, &yv);
    double thr = yv / sqrt(2.0);
    if (!half_power(t, i, -1, thr, &n1, &s1) || !half_power(t, i, +1, thr, &n2, &s2)) return 0;
    size_t sc = xv >= t->x[i] ? i : i - 1;
    c->rpm = xv;
    c->amplitude = yv;
    c->phase_deg = lerp_at(t, t->ph, sc, xv);
    c->rpm_low = n1;
    c->rpm_high = n2;
    c->amplification = xv / (n2 - n1);
    c->phase_change_deg = lerp_at(t, t->ph, s2, n2) - lerp_at(t, t->ph, s1, n1);
    return 1;
}

int vb_runup_critical_speeds(const vb_order_result *r, size_t order_index,
                             const vb_runup_critical_opts *opts, vb_runup_critical **out,
                             size_t *n_found, vb_error *err)
{
    vb_runup_critical_opts o = opts ? *opts : vb_runup_critical_opts_default();
    *out = NULL, *n_found = 0;
    if (order_index >= r->n_orders)
        return vb_error_set(err, VB_EINVAL, "order index %zu: the result tracks %zu orders",
                            order_index, r->n_orders);
    if (!(o.peak_floor >= 0 && o.peak_floor < 1))
        return vb_error_set(err, VB_EINVAL, "peak floor must be in [0, 1), not %g", o.peak_floor);
    track t;
    if (sorted(r, order_index, &t))
        return vb_error_set(err, VB_ENOMEM, "out of memory for critical speeds");
    double amax = 0;
    for (size_t i = 0; i < t.n; i++)
        amax = fmax(amax, t.a[i]);
    vb_runup_critical *c = t.n >= 3 ? vb_calloc(t.n / 2 + 1, sizeof *c) : NULL;
    if (t.n >= 3 && !c) {
        free(t.x);
        return vb_error_set(err, VB_ENOMEM, "out of memory for critical speeds");
    }
    size_t nf = 0;
    for (size_t i = 1; i + 1 < t.n; i++)
        if (t.a[i] > t.a[i - 1] && t.a[i] > t.a[i + 1] && t.a[i] >= o.peak_floor * amax &&
            t.x[i + 1] > t.x[i - 1] && peak_at(&t, i, &c[nf]))
            nf++;
    free(t.x);
    if (nf == 0) {
        free(c);
        c = NULL;
    }
    *out = c, *n_found = nf;
    return VB_OK;
}
