/*
 * tacho.c: tacho edge times and the shaft's speed law (vibra/signal/runup.h).
 *
 * Edges: a Schmitt trigger (armed below L - H, fires on the upward crossing
 * of L) with the crossing time linearly interpolated between the straddling
 * samples. Speed law: piecewise-cubic Hermite angle through the pulses with
 * PCHIP slopes (Fritsch & Carlson 1980, "Monotone piecewise cubic
 * interpolation", SIAM J. Numer. Anal. 17, 238-246; the weighted harmonic
 * mean of Fritsch & Butland 1984 at interior knots, as SciPy's
 * PchipInterpolator), or through an rpm record integrated by the trapezoidal
 * rule with the speeds as slopes.
 */
#include <math.h>
#include <stdlib.h>

#include "signal/runup_impl.h"
#include "vibra/base/alloc.h"

#define TWO_PI 6.28318530717958647692

vb_tacho_opts vb_tacho_opts_default(void)
{
    vb_tacho_opts o = {NAN, NAN};
    return o;
}

/* Range of x; one multiply per sample checks finiteness (0 * Inf and
 * 0 * NaN are NaN), the failing sample is looked for only then. */
static int range_of(size_t n, const double *x, double *lo, double *hi, vb_error *err)
{
    double a = x[0], b = x[0], z = 0;
    for (size_t i = 0; i < n; i++) {
        double v = x[i];
        z += 0 * v;
        a = v < a ? v : a;
        b = v > b ? v : b;
    }
    if (z != 0 || !isfinite(a) || !isfinite(b)) {
        size_t i = 0;
        while (i < n && isfinite(x[i]))
            i++;
        return vb_error_set(err, VB_EINVAL, "tacho sample %zu is not finite", i + 1);
    }
    *lo = a, *hi = b;
    return VB_OK;
}

static int push_edge(double **e, size_t *n, size_t *cap, double t)
{
    if (*n == *cap) {
        size_t c = *cap ? 2 * *cap : 256;
        double *p = vb_realloc_array(*e, c, sizeof *p);
        if (!p) return VB_ENOMEM;
        *e = p, *cap = c;
    }
    (*e)[(*n)++] = t;
    return VB_OK;
}

int vb_tacho_edges(size_t n, const double *x, double fs_hz, const vb_tacho_opts *opts,
                   double **edges_s, size_t *n_edges, vb_error *err)
{
    vb_tacho_opts o = opts ? *opts : vb_tacho_opts_default();
    *edges_s = NULL, *n_edges = 0;
    if (n < 2) return vb_error_set(err, VB_EINVAL, "tacho channel has fewer than two samples");
    if (!(fs_hz > 0 && isfinite(fs_hz)))
        return vb_error_set(err, VB_EINVAL, "tacho sample rate must be > 0");
    double lo = 0, hi = 0;
    int s = range_of(n, x, &lo, &hi, err);
    if (s) return s;
    if (!(hi > lo))
        return vb_error_set(err, VB_EINVAL, "tacho channel is constant (%g): no pulses", lo);
    double level = isnan(o.level) ? 0.5 * (lo + hi) : o.level;
    double hyst = isnan(o.hysteresis) ? 0.1 * (hi - lo) : o.hysteresis;
    if (!isfinite(level) || !(hyst >= 0) || !isfinite(hyst))
        return vb_error_set(err, VB_EINVAL, "tacho level must be finite and hysteresis >= 0");
    size_t cap = 0;
    double arm = level - hyst;
    for (size_t i = 1; i < n;) {
        while (i < n && !(x[i] < arm)) /* wait to be armed */
            i++;
        while (i < n && x[i] < level) /* armed: wait for the crossing */
            i++;
        if (i >= n) break;
        double frac = (level - x[i - 1]) / (x[i] - x[i - 1]);
        if (push_edge(edges_s, n_edges, &cap, ((double)(i - 1) + frac) / fs_hz)) {
            free(*edges_s);
            *edges_s = NULL, *n_edges = 0;
            return vb_error_set(err, VB_ENOMEM, "out of memory for tacho edges");
        }
    }
    return VB_OK;
}

static int law_alloc(size_t n, vb_speed_law **out, vb_error *err)
{
    vb_speed_law *l = vb_calloc(1, sizeof *l);
    if (l) {
        l->n = n;
        l->t = vb_calloc(n, sizeof *l->t);
        l->theta = vb_calloc(n, sizeof *l->theta);
        l->slope = vb_calloc(n, sizeof *l->slope);
    }
    if (!l || !l->t || !l->theta || !l->slope) {
        vb_speed_law_free(l);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the speed law");
    }
    *out = l;
    return VB_OK;
}

void vb_speed_law_free(vb_speed_law *law)
{
    if (!law) return;
    free(law->t);
    free(law->theta);
    free(law->slope);
    free(law);
}

/* PCHIP end slope (SciPy's _edge_case): three-point, shape preserving. */
static double end_slope(double h0, double h1, double m0, double m1)
{
    double d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if (d * m0 <= 0) return 0;
    if (m0 * m1 < 0 && fabs(d) > 3 * fabs(m0)) return 3 * m0;
    return d;
}

static void pchip_slopes(vb_speed_law *l)
{
    size_t n = l->n;
    if (n == 2) {
        l->slope[0] = l->slope[1] = (l->theta[1] - l->theta[0]) / (l->t[1] - l->t[0]);
        return;
    }
    for (size_t k = 1; k + 1 < n; k++) {
        double h0 = l->t[k] - l->t[k - 1], h1 = l->t[k + 1] - l->t[k];
        double m0 = (l->theta[k] - l->theta[k - 1]) / h0;
        double m1 = (l->theta[k + 1] - l->theta[k]) / h1;
        double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
        l->slope[k] = (w1 + w2) / (w1 / m0 + w2 / m1);
    }
    double h0 = l->t[1] - l->t[0], h1 = l->t[2] - l->t[1];
    l->slope[0] =
        end_slope(h0, h1, (l->theta[1] - l->theta[0]) / h0, (l->theta[2] - l->theta[1]) / h1);
    h0 = l->t[n - 1] - l->t[n - 2], h1 = l->t[n - 2] - l->t[n - 3];
    l->slope[n - 1] = end_slope(h0, h1, (l->theta[n - 1] - l->theta[n - 2]) / h0,
                                (l->theta[n - 2] - l->theta[n - 3]) / h1);
}

int vb_speed_law_from_pulses(size_t n_edges, const double *edges_s, unsigned pulses_per_rev,
                             vb_speed_law **out, vb_error *err)
{
    *out = NULL;
    if (pulses_per_rev < 1) return vb_error_set(err, VB_EINVAL, "pulses per rev must be >= 1");
    if (n_edges < 2)
        return vb_error_set(err, VB_EINVAL,
                            "fewer than two tacho pulses (%zu found): no speed can be measured",
                            n_edges);
    for (size_t k = 0; k < n_edges; k++)
        if (!isfinite(edges_s[k]) || (k > 0 && !(edges_s[k] > edges_s[k - 1])))
            return vb_error_set(err, VB_EINVAL, "tacho pulse %zu at %g s is not after the last",
                                k + 1, edges_s[k]);
    int s = law_alloc(n_edges, out, err);
    if (s) return s;
    for (size_t k = 0; k < n_edges; k++) {
        (*out)->t[k] = edges_s[k];
        (*out)->theta[k] = TWO_PI * (double)k / pulses_per_rev;
    }
    pchip_slopes(*out);
    return VB_OK;
}

int vb_speed_law_from_rpm(size_t n, const double *time_s, const double *rpm, vb_speed_law **out,
                          vb_error *err)
{
    *out = NULL;
    for (size_t k = 0; k < n; k++) {
        if (!isfinite(time_s[k]) || !isfinite(rpm[k]))
            return vb_error_set(err, VB_EINVAL, "speed sample %zu is not finite", k + 1);
        if (k > 0 && !(time_s[k] > time_s[k - 1]))
            return vb_error_set(err, VB_EINVAL,
                                "speed sample %zu: time %g s does not increase (previous %g s)",
                                k + 1, time_s[k], time_s[k - 1]);
    }
    size_t a = 0;
    while (a < n && !(rpm[a] > 0))
        a++;
    size_t b = a;
    while (b < n && rpm[b] > 0)
        b++;
    if (b - a < 2)
        return vb_error_set(err, VB_EINVAL,
                            "the speed is positive at fewer than two consecutive samples");
    int s = law_alloc(b - a, out, err);
    if (s) return s;
    vb_speed_law *l = *out;
    for (size_t k = 0; k < l->n; k++) {
        l->t[k] = time_s[a + k];
        l->slope[k] = TWO_PI * rpm[a + k] / 60;
        l->theta[k] =
            k ? l->theta[k - 1] + 0.5 * (l->slope[k] + l->slope[k - 1]) * (l->t[k] - l->t[k - 1])
              : 0;
    }
    return VB_OK;
}

void vb_speed_law_span(const vb_speed_law *law, double *t0_s, double *t1_s)
{
    *t0_s = law->t[0];
    *t1_s = law->t[law->n - 1];
}

size_t runup_segment_at_time(const vb_speed_law *law, double t)
{
    size_t lo = 0, hi = law->n - 1; /* t[lo] <= t < t[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (law->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

double runup_angle_on(const vb_speed_law *l, size_t k, double t, double *slope)
{
    double h = l->t[k + 1] - l->t[k], s = (t - l->t[k]) / h;
    double s2 = s * s, s3 = s2 * s;
    double a0 = l->theta[k], a1 = l->theta[k + 1], d0 = h * l->slope[k], d1 = h * l->slope[k + 1];
    if (slope)
        *slope =
            ((6 * s2 - 6 * s) * (a0 - a1) + (3 * s2 - 4 * s + 1) * d0 + (3 * s2 - 2 * s) * d1) / h;
    return (2 * s3 - 3 * s2 + 1) * a0 + (s3 - 2 * s2 + s) * d0 + (3 * s2 - 2 * s3) * a1 +
           (s3 - s2) * d1;
}

/* Newton on the monotone cubic from the secant guess, kept inside a
 * shrinking bracket (bisection when a step leaves it); stops when the step is
 * below 1e-14 of the segment (a few ulps of the time), in 3-4 steps. */
double runup_time_on(const vb_speed_law *l, size_t k, double th)
{
    double a = l->t[k], b = l->t[k + 1];
    return runup_time_near(l, k, th,
                           a + (b - a) * (th - l->theta[k]) / (l->theta[k + 1] - l->theta[k]));
}

double runup_time_near(const vb_speed_law *l, size_t k, double th, double t)
{
    double a = l->t[k], b = l->t[k + 1], tol = 1e-14 * (b - a + fabs(b));
    if (!(t > a && t < b)) t = 0.5 * (a + b);
    for (int it = 0; it < 40; it++) {
        double d, f = runup_angle_on(l, k, t, &d) - th;
        if (f == 0) return t;
        if (f > 0)
            b = t;
        else
            a = t;
        double tn = d > 0 ? t - f / d : 0.5 * (a + b);
        if (!(tn > a && tn < b)) tn = 0.5 * (a + b);
        if (fabs(tn - t) <= tol) return tn;
        t = tn;
    }
    return t;
}

static double clamp_time(const vb_speed_law *law, double t)
{
    return fmin(fmax(t, law->t[0]), law->t[law->n - 1]);
}

double vb_speed_law_angle(const vb_speed_law *law, double t_s)
{
    t_s = clamp_time(law, t_s);
    return runup_angle_on(law, runup_segment_at_time(law, t_s), t_s, NULL);
}

double vb_speed_law_rpm(const vb_speed_law *law, double t_s)
{
    double d;
    t_s = clamp_time(law, t_s);
    runup_angle_on(law, runup_segment_at_time(law, t_s), t_s, &d);
    return d * 60 / TWO_PI;
}

void vb_speed_law_range(const vb_speed_law *law, double *rpm_min, double *rpm_max)
{
    double lo = INFINITY, hi = 0;
    for (size_t k = 0; k + 1 < law->n; k++) {
        double m = (law->theta[k + 1] - law->theta[k]) / (law->t[k + 1] - law->t[k]);
        lo = fmin(lo, m), hi = fmax(hi, m);
    }
    for (size_t k = 0; k < law->n; k++)
        hi = fmax(hi, law->slope[k]);
    *rpm_min = lo * 60 / TWO_PI;
    *rpm_max = hi * 60 / TWO_PI;
}
