/*
 * spectrum_peaks.c: spectral peaks with interpolated frequency and value
 * (vibra/spectrum.h).
 *
 * For the cosine-sum windows the tone response is known in closed form
 * (sums of shifted sincs; Hann: |W(d)| / W(0) = sinc(d) / (1 - d^2)), so the
 * ratio of the two largest bins fixes the offset d of the tone from the
 * highest bin (solved by bisection) and the amplitude a_k / |W(d)|; an
 * integrated spectrum is multiplied back by (2 pi f)^p for this. Kaiser
 * windows use Gaussian (log-parabolic) interpolation over three bins.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "signal/spectrum_impl.h"
#include "base/util_internal.h"
#include "vibra/signal/spectrum.h"

static int squared(const vb_spectrum *s)
{
    return s->scaling == VB_SCALE_PSD;
}

/* Amplitude-like value of bin k before integration (sqrt of PSD, times
 * (2 pi f)^integrated), so the window's tone shape applies. */
static double amp(const vb_spectrum *s, size_t k)
{
    double a = squared(s) ? sqrt(fmax(s->value[k], 0.0)) : s->value[k];
    return a * pow(VB_TWO_PI * s->freq_hz[k], (double)s->integrated);
}

/* Offset d in [0, 0.5] bins where |W(1 - d)| / |W(d)| = r (monotonic in d),
 * by bisection. */
static double solve_offset(const double *a, size_t m, double r)
{
    double lo = 0, hi = 0.5;
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi);
        double g = vb_window_response(a, m, 1 - mid) / vb_window_response(a, m, mid);
        if (g < r)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static void exact_interp(const vb_spectrum *s, const double *coef, size_t m, size_t k, double *f,
                         double *v)
{
    double a = amp(s, k), al = k > 0 ? amp(s, k - 1) : 0,
           ar = k + 1 < s->n_bins ? amp(s, k + 1) : 0;
    double side = ar >= al ? 1.0 : -1.0, r = (ar >= al ? ar : al) / a;
    double d = solve_offset(coef, m, r);
    *f = ((double)k + side * d) * s->df_hz;
    double A = a / vb_window_response(coef, m, d) / pow(VB_TWO_PI * *f, (double)s->integrated);
    *v = squared(s) ? A * A : A;
}

static void gauss_interp(const vb_spectrum *s, size_t k, double *f, double *v)
{
    *f = (double)k * s->df_hz;
    *v = s->value[k];
    if (k == 0 || k + 1 >= s->n_bins || !(s->value[k - 1] > 0) || !(s->value[k + 1] > 0)) return;
    double l = log(fmax(s->value[k - 1], 1e-300)), c = log(fmax(s->value[k], 1e-300)),
           r = log(fmax(s->value[k + 1], 1e-300));
    double den = l - 2.0 * c + r;
    if (!(den < 0)) return;
    double d = 0.5 * (l - r) / den;
    if (fabs(d) > 0.5) return;
    *f = ((double)k + d) * s->df_hz;
    *v = exp(c - 0.25 * (l - r) * d);
}

static void interp(const vb_spectrum *s, const vb_window *w, size_t k, double *f, double *v)
{
    const double *coef;
    size_t m;
    if (w && vb_window_cosine_coefs(w, &coef, &m) && k > 0 && s->value[k] > 0)
        exact_interp(s, coef, m, k, f, v);
    else
        gauss_interp(s, k, f, v);
}

static int cmp_peak(const void *a, const void *b)
{
    double x = ((const vb_peak *)a)->value, y = ((const vb_peak *)b)->value;
    return (x < y) - (x > y);
}

void vb_spectrum_peaks(const vb_spectrum *s, const vb_window *w, double f_min_hz, double f_max_hz,
                       double min_value, size_t max_peaks, vb_peak *peaks, size_t *n_found)
{
    size_t n = 0;
    for (size_t k = 1; k + 1 < s->n_bins; k++) {
        double f = s->freq_hz[k], v = s->value[k];
        if (f < f_min_hz || f > f_max_hz || v <= min_value) continue;
        if (!(v > s->value[k - 1] && v >= s->value[k + 1])) continue;
        vb_peak p = {0, 0, k};
        interp(s, w, k, &p.freq_hz, &p.value);
        if (n < max_peaks) {
            peaks[n++] = p;
            qsort(peaks, n, sizeof *peaks, cmp_peak);
        } else if (max_peaks && p.value > peaks[n - 1].value) {
            peaks[n - 1] = p;
            qsort(peaks, n, sizeof *peaks, cmp_peak);
        }
    }
    *n_found = n;
}

/* 1 if bin k is a peak: above its lower neighbour, not below its upper one. */
static int is_peak(const vb_spectrum *s, size_t k)
{
    return k > 0 && k + 1 < s->n_bins && s->value[k] > s->value[k - 1] &&
           s->value[k] >= s->value[k + 1];
}

double vb_spectrum_max_near(const vb_spectrum *s, const vb_window *w, double freq_hz, double tol_hz,
                            double *at_hz)
{
    double best = 0, at = NAN;
    for (size_t k = 1; k + 1 < s->n_bins; k++) {
        if (!(fabs(s->freq_hz[k] - freq_hz) <= tol_hz) || !is_peak(s, k)) continue;
        double f, v;
        interp(s, w, k, &f, &v);
        if (fabs(f - freq_hz) <= tol_hz && (isnan(at) || v > best)) best = v, at = f;
    }
    if (at_hz) *at_hz = at;
    return isnan(at) ? 0 : best;
}
