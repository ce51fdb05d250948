/*
 * test_damping_id.c: damping from a free decay (log decrement, decay fit) and
 * from a resonance (half-power), and H1/H2 FRF estimates of a simulated SDOF.
 *
 * References: successive peaks of A e^(-zeta wn t) sin(wd t) are one damped
 * period apart with ratio e^(2 pi zeta / sqrt(1 - zeta^2)) (closed form, e.g.
 * Rao, Mechanical Vibrations, 6th ed., sec. 2.6.4); the receptance of a
 * viscous SDOF 1 / (k - m w^2 + i c w) (closed form); the FRF of a digital
 * filter, sum b_j z^-j / sum a_j z^-j at z = e^(i w / fs) (closed form).
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/signal/damping_id.h"
#include "vibra/signal/frf_estimate.h"

#define PI 3.14159265358979323846

static double *decay(size_t n, double fs, double fn, double zeta, double offset)
{
    double *x = malloc(n * sizeof *x), wn = 2 * PI * fn, wd = wn * sqrt(1 - zeta * zeta);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        x[i] = 2.385 * exp(-zeta * wn * t) * sin(wd * t + 0.4) + offset;
    }
    return x;
}

Test(damping, logdec_recovers_zeta_within_1_percent)
{
    const double zetas[] = {0.01, 0.05, 0.2}, fs = 2000, fn = 10;
    for (int i = 0; i < 3; i++) {
        size_t n = 20000;
        double *x = decay(n, fs, fn, zetas[i], 0);
        vb_logdec r;
        vb_error err;
        cr_assert_eq(vb_damping_logdec(n, x, fs, NULL, &r, &err), VB_OK, "%s", err.message);
        check_close(r.zeta, zetas[i], 1e-2, 0);
        check_close(r.zeta_n_cycle, zetas[i], 1e-2, 0);
        check_close(r.freq_hz, fn, 1e-3, 0);
        cr_assert(r.n_peaks >= 3);
        cr_assert(r.delta_spread < 0.01 * r.delta + 1e-9);
        free(x);
    }
    double flat[100] = {0};
    vb_logdec r;
    cr_assert_eq(vb_damping_logdec(100, flat, fs, NULL, &r, NULL), VB_EINVAL);
}

Test(damping, decay_fit_is_exact_without_noise)
{
    const double zetas[] = {0.01, 0.05, 0.2};
    for (int i = 0; i < 3; i++) {
        double *x = decay(4000, 1000, 7.3, zetas[i], 0.3);
        vb_decay_fit f;
        cr_assert_eq(vb_damping_fit(4000, x, 1000, &f, NULL), VB_OK);
        check_close(f.zeta, zetas[i], 1e-6, 0);
        check_close(f.freq_hz, 7.3, 1e-8, 0);
        free(x);
    }
}

static void receptance(double fn, double zeta, size_t n, double *f, double *mag)
{
    const double m = 1.7, wn = 2 * PI * fn, k = m * wn * wn, c = 2 * zeta * m * wn;
    for (size_t i = 0; i < n; i++) {
        f[i] = 3.0 * fn * (double)i / (double)n;
        double w = 2 * PI * f[i];
        mag[i] = cabs(1.0 / (k - m * w * w + I * c * w));
    }
}

Test(damping, halfpower_of_analytic_sdof)
{
    const double zetas[] = {0.01, 0.05, 0.2};
    const size_t n = 60000;
    double *f = malloc(n * sizeof *f), *mag = malloc(n * sizeof *mag);
    for (int i = 0; i < 3; i++) {
        receptance(25, zetas[i], n, f, mag);
        vb_halfpower h;
        cr_assert_eq(vb_damping_halfpower(n, f, mag, 0, 0, &h, NULL), VB_OK);
        /* grid 0.00125 Hz: crossings to ~1e-6 relative */
        check_close(h.zeta, zetas[i], 1e-3, 0);
        check_close(h.freq_hz, 25, 1e-4, 0);
    }
    vb_halfpower h;
    cr_assert_eq(vb_damping_halfpower(n / 4, f, mag, 0, 0, &h, NULL), VB_EINVAL); /* one-sided */
    free(f);
    free(mag);
}

/* SDOF 1/(m s^2 + c s + k) mapped by the bilinear transform; white-noise
 * force in, filtered response out. */
Test(frf_estimate, h1_h2_of_a_simulated_sdof)
{
    const double fs = 1000, fn = 50, zeta = 0.05, m = 2.0, wn = 2 * PI * fn;
    const double k = m * wn * wn, c = 2 * zeta * m * wn, K = 2 * fs;
    double a0 = m * K * K + c * K + k, b[3] = {1 / a0, 2 / a0, 1 / a0},
           a[3] = {1, (2 * k - 2 * m * K * K) / a0, (m * K * K - c * K + k) / a0};
    const size_t n = 400000;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    unsigned long long st = 77;
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    for (size_t i = 0; i < n; i++) {
        x[i] = test_rand(&st) - 0.5;
        y[i] = b[0] * x[i] + b[1] * x1 + b[2] * x2 - a[1] * y1 - a[2] * y2;
        x2 = x1, x1 = x[i], y2 = y1, y1 = y[i];
    }
    vb_frf_estimate_opts o = vb_frf_estimate_opts_default();
    o.nfft = 16384;
    for (int e = 0; e < 2; e++) {
        o.estimator = e ? VB_FRF_H2 : VB_FRF_H1;
        vb_frf_estimate h;
        cr_assert_eq(vb_frf_estimate_compute(n, x, y, fs, &o, &h, NULL), VB_OK);
        for (size_t j = 0; j < h.n_bins; j++) {
            double f = h.freq_hz[j];
            if (f < 10 || f > 150) continue;
            double complex z1 = cexp(-I * 2 * PI * f / fs);
            double complex H =
                (b[0] + b[1] * z1 + b[2] * z1 * z1) / (a[0] + a[1] * z1 + a[2] * z1 * z1);
            /* Hann leakage bias at the peak (82 lines in the half-power band) < 0.5 %
             * (0.55 % with 41 lines: it falls with nfft) */
            check_close(cabs(h.re[j] + I * h.im[j]), cabs(H), 5e-3, 0);
            check_close(carg((h.re[j] + I * h.im[j]) / H), 0, 0, 5e-3);
            cr_assert(h.coherence[j] > 0.99);
        }
        /* the estimate is ready for half-power damping */
        double *mag = malloc(h.n_bins * sizeof *mag);
        for (size_t j = 0; j < h.n_bins; j++)
            mag[j] = hypot(h.re[j], h.im[j]);
        vb_halfpower hp;
        cr_assert_eq(vb_damping_halfpower(h.n_bins, h.freq_hz, mag, 20, 100, &hp, NULL), VB_OK);
        /* the bilinear transform warps the analogue half-power points
         * f = fn sqrt(1 - 2 zeta^2 +- 2 zeta sqrt(1 - zeta^2)) to
         * fs/pi atan(pi f / fs); expected zeta from the warped pair */
        double fa[2], q;
        for (int s = 0; s < 2; s++) {
            double u = 1 - 2 * zeta * zeta + (s ? 1 : -1) * 2 * zeta * sqrt(1 - zeta * zeta);
            fa[s] = fs / PI * atan(PI * fn * sqrt(u) / fs);
        }
        q = (fa[1] * fa[1] - fa[0] * fa[0]) / (fa[1] * fa[1] + fa[0] * fa[0]);
        check_close(hp.zeta, sqrt(0.5 * (1 - 1 / sqrt(1 + q * q))), 0.01, 0);
        free(mag);
        vb_frf_estimate_free(&h);
    }
    free(x);
    free(y);
}
