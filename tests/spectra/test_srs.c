/*
 * test_srs.c: shock response spectra against the closed-form undamped
 * half-sine and rectangular-pulse spectra, and the Smallwood filter against
 * the exact piecewise-linear oscillator state.
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "response/sdof_step_internal.h"
#include "vibra/spectra/srs.h"

#define PI 3.14159265358979323846

static const double tau = 0.011, fs = 1e5; /* pulse 11 ms, 1100 samples */

static double *half_sine(size_t *n)
{
    *n = (size_t)llround(tau * fs) + 1;
    double *x = malloc(*n * sizeof *x);
    for (size_t i = 0; i < *n; i++)
        x[i] = sin(PI * (double)i / fs / tau);
    return x;
}

/* Undamped half sine, abs. acceleration y'' + ω²y = ω² sin Ωt: during the
 * pulse y = (sin Ωt - β sin ωt)/(1 - β²), β = Ω/ω; after it a free
 * vibration of amplitude sqrt(y(τ)² + (y'(τ)/ω)²). Maximax = the larger of
 * max |y| on [0, τ] (on a 20000-point grid) and that amplitude. */
static double half_sine_maximax(double fn)
{
    double w = 2 * PI * fn, W = PI / tau, b = W / w, m = 0;
    for (int k = 0; k <= 20000; k++) {
        double t = tau * k / 20000;
        m = fmax(m, fabs((sin(W * t) - b * sin(w * t)) / (1 - b * b)));
    }
    double y = (sin(W * tau) - b * sin(w * tau)) / (1 - b * b);
    double yp = (W * cos(W * tau) - b * w * cos(w * tau)) / (1 - b * b);
    return fmax(m, sqrt(y * y + yp * yp / (w * w)));
}

static void srs_at(const double *x, size_t n, size_t nf, const double *f, vb_srs *s)
{
    vb_srs_opts o = vb_srs_opts_default();
    o.zeta = 0;
    cr_assert_eq(vb_srs_solve(n, fs, x, nf, f, &o, s, NULL), VB_OK);
}

/* rtol 1e-3: the pulse is sampled at 1100 points and peaks at >= 270 samples
 * per natural period. */
Test(srs, half_sine_closed_form)
{
    size_t n;
    double *x = half_sine(&n);
    double fnt[] = {0.1, 0.3, 0.62, 1.37, 2.0, 3.1}, f[6];
    for (int i = 0; i < 6; i++)
        f[i] = fnt[i] / tau;
    vb_srs s;
    srs_at(x, n, 6, f, &s);
    for (int i = 0; i < 6; i++)
        check_close(vb_srs_value(&s, VB_SRS_MAXIMAX, i), half_sine_maximax(f[i]), 1e-3, 0);
    vb_srs_free(&s);
    free(x);
}

/* π/2 at fn·τ = 0.5 (residual), √3 at fn·τ = 1 (primary). */
Test(srs, half_sine_exact_points)
{
    size_t n;
    double *x = half_sine(&n), f[2] = {0.5 / tau, 1.0 / tau};
    vb_srs s;
    srs_at(x, n, 2, f, &s);
    check_close(vb_srs_value(&s, VB_SRS_RESIDUAL, 0), PI / 2, 1e-4, 0);
    check_close(vb_srs_value(&s, VB_SRS_MAXIMAX, 0), PI / 2, 1e-4, 0);
    check_close(vb_srs_value(&s, VB_SRS_PRIMARY, 1), sqrt(3.0), 1e-4, 0);
    vb_srs_free(&s);
    free(x);
}

/* The maximax peak of the half-sine spectrum: 1.7685 near fn·τ = 0.81
 * (Harris' Shock and Vibration Handbook, ch. 8, Fig. 8.11); rtol 0.5 %. */
Test(srs, half_sine_maximax_peak)
{
    size_t n;
    double *x = half_sine(&n), f[61];
    for (int i = 0; i < 61; i++)
        f[i] = (0.75 + 0.002 * i) / tau;
    vb_srs s;
    srs_at(x, n, 61, f, &s);
    double best = 0, at = 0;
    for (int i = 0; i < 61; i++)
        if (vb_srs_value(&s, VB_SRS_MAXIMAX, i) > best)
            best = vb_srs_value(&s, VB_SRS_MAXIMAX, i), at = f[i] * tau;
    check_close(best, 1.7685, 5e-3, 0);
    check_close(at, 0.81, 0, 0.015);
    vb_srs_free(&s);
    free(x);
}

/* Rectangular pulse of height 1 and length τ, undamped: primary
 * 1 - cos ωτ (fn·τ < 0.5) or 2, residual 2|sin(π fn τ)|. τ·fs samples of 1:
 * read as linear between samples (the filter starts from x = 0 one sample
 * before), that is a trapezoid with one-sample ramps whose mid-height
 * length is τ. rtol 1e-3 covers the ramps' smoothing, O((ω/fs)²). */
Test(srs, rectangular_pulse)
{
    size_t n = (size_t)llround(tau * fs);
    double *x = malloc(n * sizeof *x), fnt[] = {0.1, 0.3, 0.45, 0.7, 1.3, 2.6}, f[6];
    for (size_t i = 0; i < n; i++)
        x[i] = 1.0;
    for (int i = 0; i < 6; i++)
        f[i] = fnt[i] / tau;
    vb_srs s;
    srs_at(x, n, 6, f, &s);
    for (int i = 0; i < 6; i++) {
        double prim = fnt[i] < 0.5 ? 1 - cos(2 * PI * fnt[i]) : 2.0;
        double res = 2 * fabs(sin(PI * fnt[i]));
        check_close(vb_srs_value(&s, VB_SRS_PRIMARY, i), prim, 1e-3, 0);
        check_close(vb_srs_value(&s, VB_SRS_RESIDUAL, i), res, 1e-3, 0);
        check_close(vb_srs_value(&s, VB_SRS_MAXIMAX, i), fmax(prim, res), 1e-3, 0);
    }
    vb_srs_free(&s);
    free(x);
}

/* Smallwood's absolute-acceleration filter and the ramp-invariant
 * displacement filter against the exact piecewise-linear state u, v:
 * abs. acceleration -(2ζωv + ω²u), for a random signal starting at 0. */
Test(srs, filters_match_exact_state)
{
    unsigned long long seed = 41;
    size_t n = 4000;
    double fsl = 2000, *x = malloc(n * sizeof *x), f = 37.3, z = 0.043;
    x[0] = 0;
    for (size_t i = 1; i < n; i++)
        x[i] = test_rand(&seed) - 0.5;
    vb_pl_coeffs c;
    double w = 2 * PI * f, u = 0, v = 0, pa = 0, na = 0, pd = 0, nd = 0;
    vb_sdof_pl_coeffs(w, z, 1 / fsl, &c);
    for (size_t i = 0; i + 1 < n; i++) {
        double un = c.a11 * u + c.a12 * v - c.b11 * x[i] - c.b12 * x[i + 1];
        v = c.a21 * u + c.a22 * v - c.b21 * x[i] - c.b22 * x[i + 1];
        u = un;
        double a = -(2 * z * w * v + w * w * u);
        pa = fmax(pa, a), na = fmax(na, -a), pd = fmax(pd, u), nd = fmax(nd, -u);
    }
    vb_srs_opts o = vb_srs_opts_default();
    o.zeta = z;
    vb_srs s;
    cr_assert_eq(vb_srs_solve(n, fsl, x, 1, &f, &o, &s, NULL), VB_OK);
    check_close(s.primary_pos[0], pa, 1e-9, 0);
    check_close(s.primary_neg[0], na, 1e-9, 0);
    vb_srs_free(&s);
    o.quantity = VB_SRS_REL_DISP;
    cr_assert_eq(vb_srs_solve(n, fsl, x, 1, &f, &o, &s, NULL), VB_OK);
    check_close(s.primary_pos[0], pd, 1e-9, 0);
    check_close(s.primary_neg[0], nd, 1e-9, 0);
    vb_srs_free(&s);
    o.quantity = VB_SRS_PSEUDO_VEL;
    cr_assert_eq(vb_srs_solve(n, fsl, x, 1, &f, &o, &s, NULL), VB_OK);
    check_close(s.primary_pos[0], w * pd, 1e-9, 0);
    vb_srs_free(&s);
    free(x);
}

Test(srs, octave_frequencies_and_errors)
{
    double *f;
    size_t n;
    cr_assert_eq(vb_srs_freqs_octave(10, 10000, 12, &f, &n, NULL), VB_OK);
    cr_assert_eq(n, 120 /* log2(1000)·12 = 119.6 */);
    check_close(f[12], 20, 1e-14, 0);
    free(f);
    cr_assert_eq(vb_srs_freqs_octave(10, 80, 3, &f, &n, NULL), VB_OK);
    cr_assert_eq(n, 10);
    check_close(f[9], 80, 1e-14, 0);
    free(f);
    double x[3] = {0, 1, 0}, bad = 600;
    vb_srs s;
    vb_error err;
    cr_assert_eq(vb_srs_solve(3, 1000, x, 1, &bad, NULL, &s, &err), VB_EINVAL);
    vb_srs_peak p;
    cr_assert_eq(vb_srs_peak_parse("residual", &p, NULL), VB_OK);
    cr_assert_eq(p, VB_SRS_RESIDUAL);
    cr_assert_eq(vb_srs_peak_parse("maximum", &p, NULL), VB_EINVAL);
}
