/*
 * damping_id.c: damping from a measured free decay or resonance
 * (vibra/signal/damping_id.h): logarithmic decrement, half-power bandwidth, and a
 * linear-prediction fit of one damped sinusoid.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "vibra/signal/damping_id.h"
#include "vibra/base/alloc.h"

vb_logdec_opts vb_logdec_opts_default(void)
{
    vb_logdec_opts o = {0.01, 0};
    return o;
}

static double zeta_of_delta(double d)
{
    return d / sqrt(4 * VB_PI * VB_PI + d * d);
}

/* Positive local maxima, refined by a parabola through three samples. */
static size_t find_peaks(size_t n, const double *x, double fs, double *t, double *a, size_t max)
{
    size_t m = 0;
    for (size_t i = 1; i + 1 < n && m < max; i++) {
        if (!(x[i] > 0 && x[i] > x[i - 1] && x[i] >= x[i + 1])) continue;
        double den = x[i - 1] - 2 * x[i] + x[i + 1],
               d = den < 0 ? 0.5 * (x[i - 1] - x[i + 1]) / den : 0;
        t[m] = ((double)i + d) / fs;
        a[m++] = x[i] - 0.25 * (x[i - 1] - x[i + 1]) * d;
    }
    return m;
}

/* Peaks from o->skip on, down to min_ratio times the first one used. */
static size_t usable(size_t m, double *t, double *a, const vb_logdec_opts *o)
{
    size_t k = 0;
    for (size_t i = o->skip; i < m; i++) {
        if (a[i] < o->min_ratio * a[o->skip]) break;
        t[k] = t[i];
        a[k++] = a[i];
    }
    return k;
}

int vb_damping_logdec(size_t n, const double *x, double fs_hz, const vb_logdec_opts *opts,
                      vb_logdec *out, vb_error *err)
{
    vb_logdec_opts o = opts ? *opts : vb_logdec_opts_default();
    memset(out, 0, sizeof *out);
    if (!(fs_hz > 0) || !(o.min_ratio > 0 && o.min_ratio < 1))
        return vb_error_set(err, VB_EINVAL, "fs must be > 0 and min_ratio in (0, 1)");
    double *t = vb_malloc((n / 2 + 1) * sizeof *t), *a = vb_malloc((n / 2 + 1) * sizeof *a);
    if (!t || !a) {
        free(t);
        free(a);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    size_t m = usable(find_peaks(n, x, fs_hz, t, a, n / 2 + 1), t, a, &o);
    int s = VB_OK;
    if (m < 3) {
        s = vb_error_set(err, VB_EINVAL, "only %zu decaying peaks: not a free decay", m);
    } else {
        double si = 0, sy = 0, sii = 0, siy = 0, st = 0, sti = 0, dsum = 0, dsq = 0;
        for (size_t i = 0; i < m; i++) {
            double y = log(a[i]), di = (double)i;
            si += di, sy += y, sii += di * di, siy += di * y, st += t[i], sti += t[i] * di;
            if (i > 0) {
                double d = log(a[i - 1] / a[i]);
                dsum += d, dsq += d * d;
            }
        }
        double M = (double)m, den = M * sii - si * si;
        out->delta = -(M * siy - si * sy) / den;
        double period = (M * sti - si * st) / den;
        out->n_peaks = m;
        out->zeta = zeta_of_delta(out->delta);
        out->delta_n_cycle = log(a[0] / a[m - 1]) / (M - 1);
        out->zeta_n_cycle = zeta_of_delta(out->delta_n_cycle);
        double mean = dsum / (M - 1);
        out->delta_spread = sqrt(fmax(0, dsq / (M - 1) - mean * mean));
        out->damped_freq_hz = 1 / period;
        out->freq_hz = out->damped_freq_hz / sqrt(1 - out->zeta * out->zeta);
    }
    free(t);
    free(a);
    return s;
}

/* Frequency where mag crosses level between bins i and j (linear). */
static double crossing(const double *f, const double *mag, size_t i, size_t j, double level)
{
    double u = (level - mag[i]) / (mag[j] - mag[i]);
    return f[i] + u * (f[j] - f[i]);
}

int vb_damping_halfpower(size_t n, const double *f, const double *mag, double f_min_hz,
                         double f_max_hz, vb_halfpower *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    size_t kp = n;
    for (size_t k = 0; k < n; k++) {
        if ((f_min_hz > 0 && f[k] < f_min_hz) || (f_max_hz > 0 && f[k] > f_max_hz)) continue;
        if (!isfinite(mag[k]) || !isfinite(f[k]))
            return vb_error_set(err, VB_EINVAL, "value %zu is not finite", k + 1);
        if (kp == n || mag[k] > mag[kp]) kp = k;
    }
    if (kp == n) return vb_error_set(err, VB_EINVAL, "no data in the frequency range");
    double level = mag[kp] / sqrt(2.0);
    size_t lo = kp, hi = kp;
    while (lo > 0 && mag[lo] > level)
        lo--;
    while (hi + 1 < n && mag[hi] > level)
        hi++;
    if (mag[lo] > level || mag[hi] > level || lo == kp || hi == kp)
        return vb_error_set(err, VB_EINVAL,
                            "the peak at %g Hz has no half-power point on one side: widen "
                            "the frequency range",
                            f[kp]);
    out->f1_hz = crossing(f, mag, lo, lo + 1, level);
    out->f2_hz = crossing(f, mag, hi - 1, hi, level);
    out->peak_value = mag[kp];
    out->peak_freq_hz = f[kp];
    double f1 = out->f1_hz, f2 = out->f2_hz, q = (f2 * f2 - f1 * f1) / (f2 * f2 + f1 * f1);
    out->zeta = sqrt(0.5 * (1 - 1 / sqrt(1 + q * q)));
    double fr = sqrt(0.5 * (f1 * f1 + f2 * f2)); /* the peak: u1 + u2 = 2 (1 - 2 zeta^2) */
    out->peak_freq_hz = fr;
    out->freq_hz = fr / sqrt(1 - 2 * out->zeta * out->zeta);
    out->zeta_simple = (f2 - f1) / (2 * fr);
    return VB_OK;
}

/* Solve the 3x3 normal equations A p = r by Cramer's rule. */
static int solve3(double A[3][3], const double r[3], double p[3])
{
    double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                 A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                 A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    if (!(fabs(det) > 0)) return VB_ESINGULAR;
    for (int c = 0; c < 3; c++) {
        double B[3][3];
        memcpy(B, A, sizeof B);
        for (int i = 0; i < 3; i++)
            B[i][c] = r[i];
        p[c] = (B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) -
                B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
                B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0])) /
               det;
    }
    return VB_OK;
}

int vb_damping_fit(size_t n, const double *x, double fs_hz, vb_decay_fit *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    if (n < 8 || !(fs_hz > 0)) return vb_error_set(err, VB_EINVAL, "need >= 8 samples and fs > 0");
    double A[3][3] = {{0}}, r[3] = {0}, p[3];
    for (size_t k = 2; k < n; k++) {
        double v[3] = {x[k - 1], x[k - 2], 1};
        for (int i = 0; i < 3; i++) {
            r[i] += v[i] * x[k];
            for (int j = 0; j < 3; j++)
                A[i][j] += v[i] * v[j];
        }
    }
    if (solve3(A, r, p)) return vb_error_set(err, VB_ESINGULAR, "decay fit: singular equations");
    double complex disc = csqrt(p[0] * p[0] + 4 * p[1]), z = (p[0] + disc) / 2;
    if (!(cimag(z) != 0) || !(cabs(z) < 1))
        return vb_error_set(err, VB_ENOCONV, "the record is not one decaying oscillation");
    double complex sl = clog(z) * fs_hz;
    out->sigma_1_s = -creal(sl);
    double wd = fabs(cimag(sl)), wn = cabs(sl);
    out->zeta = out->sigma_1_s / wn;
    out->freq_hz = wn / VB_TWO_PI;
    out->damped_freq_hz = wd / VB_TWO_PI;
    double ss = 0;
    for (size_t k = 2; k < n; k++) {
        double e = x[k] - p[0] * x[k - 1] - p[1] * x[k - 2] - p[2];
        ss += e * e;
    }
    out->rms_residual = sqrt(ss / (double)(n - 2));
    return VB_OK;
}
