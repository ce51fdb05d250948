/*
 * test_rspec.c: response spectra against Chopra's published El Centro
 * values, the SDOF steady state, a finely stepped Newmark integration, the
 * closed-form ramp response and band-limited resampling; every kernel copy
 * (instruction set) against the scalar recurrence and each other, bit for
 * bit; quantities asked for alone.
 */
#define _POSIX_C_SOURCE 200809L /* setenv */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "refdata.h"
#include "response/sdof_step_internal.h"
#include "vibra/io/record_read.h"
#include "vibra/spectra/rspec.h"

#define PI 3.14159265358979323846

/* Chopra, Dynamics of Structures, §6.4 (Figs. 6.4.1-6.4.2), El Centro NS with
 * g = 386.4 in/s²; peak deformation D in inches. The record is OpenSees'
 * elCentro.at2 (identical to Chopra's Appendix 6 table). rtol 0.5 %: the
 * book's values are printed to 3 digits. */
Test(rspec, chopra_el_centro_peak_deformations)
{
    REFDATA_OR_SKIP(path, "opensees/elCentro.at2");
    vb_record r;
    cr_assert_eq(vb_record_read(path, NULL, &r, NULL), VB_OK);
    const struct {
        double t, z, d_in;
    } want[] = {{0.5, 0.02, 2.67},
                {1.0, 0.02, 5.97},
                {2.0, 0.02, 7.47},
                {2.0, 0.0, 9.91},
                {2.0, 0.05, 5.37}};
    for (size_t i = 0; i < 5; i++) {
        vb_rspec_opts o = vb_rspec_opts_default();
        o.n_damping = 1;
        o.damping = &want[i].z;
        o.n_periods = 1;
        o.period_s = &want[i].t;
        vb_rspec rs;
        cr_assert_eq(vb_rspec_solve(r.n, r.dt_s, r.accel_m_s2, &o, &rs, NULL), VB_OK);
        double d_in = rs.sd_m[0] / VB_G_STANDARD * 386.4;
        check_close(d_in, want[i].d_in, 5e-3, 0);
        vb_rspec_free(&rs);
    }
    vb_record_free(&r);
}

/* A sine ground motion whose amplitude rises smoothly over 40 cycles has no
 * free-vibration transient to speak of, so the peaks are the steady state:
 * SD = A/ω² / sqrt((1-r²)² + (2ζr)²), SV = Ω SD,
 * SA = A sqrt(1 + (2ζr)²) / sqrt((1-r²)² + (2ζr)²). rtol 2e-3 covers the
 * remaining transient and peak sampling at 200 samples per cycle. */
Test(rspec, harmonic_steady_state)
{
    double A = 2.385, f = 1.7, dt = 1.0 / (200 * f), zeta = 0.05;
    size_t n = (size_t)(160 / (f * dt));
    double *a = malloc(n * sizeof *a);
    for (size_t i = 0; i < n; i++) {
        double t = i * dt, ramp = t * f < 40 ? 0.5 - 0.5 * cos(PI * t * f / 40) : 1.0;
        a[i] = A * ramp * sin(2 * PI * f * t);
    }
    double periods[] = {0.25, 0.45, 1.0, 2.3};
    vb_rspec_opts o = vb_rspec_opts_default();
    o.damping = &zeta;
    o.period_s = periods;
    o.n_periods = 4;
    vb_rspec rs;
    cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &rs, NULL), VB_OK);
    for (size_t p = 0; p < 4; p++) {
        double w = 2 * PI / periods[p], W = 2 * PI * f, r = W / w;
        double den = sqrt(pow(1 - r * r, 2) + pow(2 * zeta * r, 2));
        check_close(rs.sd_m[p], A / (w * w) / den, 2e-3, 0);
        check_close(rs.sv_m_s[p], W * A / (w * w) / den, 2e-3, 0);
        check_close(rs.sa_m_s2[p], A * sqrt(1 + pow(2 * zeta * r, 2)) / den, 2e-3, 0);
        check_close(rs.psa_m_s2[p], w * w * rs.sd_m[p], 1e-15, 0);
    }
    vb_rspec_free(&rs);
    free(a);
}

/* Newmark average acceleration with 100 substeps per record step on the
 * linearly interpolated record; the peak is taken at the record's samples,
 * as the spectrum takes it. Newmark's period error (ωh)²/12 ~ 1e-6 per cycle
 * accumulates over ~75 cycles to ~5e-5 in the peak: rtol 2e-4. */
static double newmark_sd(size_t n, double dt, const double *ag, double T, double z)
{
    int sub = 100;
    double h = dt / sub, w = 2 * PI / T, u = 0, v = 0, acc = -ag[0], peak = 0;
    double keff = w * w + 2 * z * w * 2 / h + 4 / (h * h);
    for (size_t i = 0; i + 1 < n; i++)
        for (int s = 1; s <= sub; s++) {
            double p = -(ag[i] + (ag[i + 1] - ag[i]) * s / sub);
            double rhs = p + (4 / (h * h) * u + 4 / h * v + acc) + 2 * z * w * (2 / h * u + v);
            double un = rhs / keff, vn = 2 / h * (un - u) - v;
            acc = 4 / (h * h) * (un - u) - 4 / h * v - acc;
            u = un, v = vn;
            if (s == sub) peak = fmax(peak, fabs(u)); /* at the record's samples */
        }
    return peak;
}

Test(rspec, agrees_with_fine_newmark)
{
    unsigned long long seed = 2385;
    size_t n = 1500;
    double dt = 0.01, *a = malloc(n * sizeof *a);
    for (size_t i = 0; i < n; i++)
        a[i] = (test_rand(&seed) - 0.5) * 3.0 * sin(PI * i / n);
    double periods[] = {0.2, 0.7, 1.9}, z[] = {0.0, 0.05};
    vb_rspec_opts o = vb_rspec_opts_default();
    o.damping = z;
    o.n_damping = 2;
    o.period_s = periods;
    o.n_periods = 3;
    vb_rspec rs;
    cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &rs, NULL), VB_OK);
    for (size_t d = 0; d < 2; d++)
        for (size_t p = 0; p < 3; p++)
            check_close(rs.sd_m[d * 3 + p], newmark_sd(n, dt, a, periods[p], z[d]), 2e-4, 0);
    vb_rspec_free(&rs);
    free(a);
}

/* u'' + 2ζωu' + ω²u = t from rest: u = t/ω² - 2ζ/ω³ + e^{-ζωt}(A cos ωd t + B sin ωd t),
 * A = 2ζ/ω³, B = (ζωA - 1/ω²)/ωd. The recurrence is exact for linear loads:
 * agreement to rounding (rtol 1e-11 after 400 steps). */
Test(rspec, recurrence_exact_for_ramp)
{
    double w = 7.3, z = 0.031, dt = 0.0137, wd = w * sqrt(1 - z * z);
    vb_pl_coeffs c;
    vb_sdof_pl_coeffs(w, z, dt, &c);
    double u = 0, v = 0;
    for (int i = 0; i < 400; i++) {
        double f0 = i * dt, f1 = (i + 1) * dt;
        double un = c.a11 * u + c.a12 * v + c.b11 * f0 + c.b12 * f1;
        v = c.a21 * u + c.a22 * v + c.b21 * f0 + c.b22 * f1;
        u = un;
    }
    double t = 400 * dt, A = 2 * z / (w * w * w), B = (z * w * A - 1 / (w * w)) / wd;
    double e = exp(-z * w * t);
    double ue = t / (w * w) - 2 * z / (w * w * w) + e * (A * cos(wd * t) + B * sin(wd * t));
    double ve = 1 / (w * w) + e * (-z * w * (A * cos(wd * t) + B * sin(wd * t)) +
                                   wd * (-A * sin(wd * t) + B * cos(wd * t)));
    check_close(u, ue, 1e-11, 0);
    check_close(v, ve, 1e-11, 0);
}

/* ζ = 0: the absolute acceleration is -ω²u, so SA = PSA exactly. */
Test(rspec, undamped_sa_equals_psa)
{
    REFDATA_OR_SKIP(path, "opensees/elCentro.at2");
    vb_record r;
    cr_assert_eq(vb_record_read(path, NULL, &r, NULL), VB_OK);
    double z = 0;
    vb_rspec_opts o = vb_rspec_opts_default();
    o.damping = &z;
    vb_rspec rs;
    cr_assert_eq(vb_rspec_solve(r.n, r.dt_s, r.accel_m_s2, &o, &rs, NULL), VB_OK);
    cr_assert_eq(rs.n_periods, 200);
    check_close(rs.period_s[0], 0.01, 1e-15, 0);
    check_close(rs.period_s[199], 10.0, 1e-15, 0);
    for (size_t p = 0; p < rs.n_periods; p++)
        check_close(rs.sa_m_s2[p], rs.psa_m_s2[p], 1e-12, 0);
    vb_rspec_free(&rs);
    vb_record_free(&r);
}

/* A band-limited record (sines below 10 Hz under a Hann envelope) sampled at
 * dt = 0.02 s: with interpolation its short-period spectrum matches the
 * same motion sampled at 0.001 s (rtol 3e-3: peak sampling at T/100 and the
 * interpolation's end effects), and without it misses by more than 2 %. */
static double motion(double t, double dur)
{
    double env = 0.5 - 0.5 * cos(2 * PI * t / dur);
    return env * (1.1 * sin(2 * PI * 9.3 * t) + 0.7 * sin(2 * PI * 4.1 * t + 0.3) +
                  0.4 * sin(2 * PI * 1.3 * t + 1.1));
}

static void spectrum_of(double dt, double dur, double ratio, const double *periods, size_t np,
                        vb_rspec *rs)
{
    size_t n = (size_t)(dur / dt) + 1;
    double *a = malloc(n * sizeof *a), z = 0.05;
    for (size_t i = 0; i < n; i++)
        a[i] = motion(i * dt, dur);
    vb_rspec_opts o = vb_rspec_opts_default();
    o.damping = &z;
    o.period_s = periods;
    o.n_periods = np;
    o.max_dt_ratio = ratio;
    cr_assert_eq(vb_rspec_solve(n, dt, a, &o, rs, NULL), VB_OK);
    free(a);
}

Test(rspec, resampling_recovers_short_periods)
{
    double periods[] = {0.03, 0.05, 0.08, 0.107};
    vb_rspec fine, coarse, raw;
    spectrum_of(0.001, 12.0, 0.01, periods, 4, &fine);
    spectrum_of(0.02, 12.0, 0.01, periods, 4, &coarse);
    spectrum_of(0.02, 12.0, 1e6, periods, 4, &raw);
    double worst_raw = 0;
    for (size_t p = 0; p < 4; p++) {
        cr_assert(coarse.resample[p] > 1);
        check_close(coarse.sa_m_s2[p], fine.sa_m_s2[p], 3e-3, 0);
        check_close(coarse.sd_m[p], fine.sd_m[p], 3e-3, 0);
        worst_raw = fmax(worst_raw, fabs(raw.sa_m_s2[p] / fine.sa_m_s2[p] - 1));
    }
    cr_assert(worst_raw > 0.02, "unresampled error only %g", worst_raw);
    vb_rspec_free(&fine);
    vb_rspec_free(&coarse);
    vb_rspec_free(&raw);
}

Test(rspec, upsampling_keeps_samples)
{
    unsigned long long seed = 77;
    size_t n = 301, f = 4;
    double x[301], *y = malloc((f * (n - 1) + 1) * sizeof *y);
    for (size_t i = 0; i < n; i++)
        x[i] = test_rand(&seed) - 0.5;
    cr_assert_eq(vb_resample_up(n, x, f, y), VB_OK);
    for (size_t i = 0; i < n; i++)
        check_close(y[i * f], x[i], 0, 1e-13);
    free(y);
}

Test(rspec, bad_arguments)
{
    double a[3] = {0, 1, 0}, z = 1.0, T = -1;
    vb_rspec rs;
    vb_error err;
    vb_rspec_opts o = vb_rspec_opts_default();
    o.damping = &z;
    cr_assert_eq(vb_rspec_solve(3, 0.01, a, &o, &rs, &err), VB_EINVAL);
    o = vb_rspec_opts_default();
    o.period_s = &T;
    o.n_periods = 1;
    cr_assert_eq(vb_rspec_solve(3, 0.01, a, &o, &rs, &err), VB_EINVAL);
    cr_assert_eq(vb_rspec_solve(1, 0.01, a, NULL, &rs, &err), VB_EINVAL);
    T = 1e-5; /* dt/T = 1000: an interpolation by 16384 */
    cr_assert_eq(vb_rspec_solve(3, 0.01, a, &o, &rs, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "too short"), "%s", err.message);
}

/* A short triangular pulse at t0 (one sample of area a·dt): the oscillator
 * then vibrates as -(a dt/ωd) e^{-ζω(t-t0)} sin ωd (t-t0), whose largest
 * |u| is the first extremum, at tan(ωd τ) = ωd/(ζω); |u'| is largest right
 * after the pulse. Peak times to one sample (the grid, dt = T/200). */
Test(rspec, peak_times_after_a_pulse)
{
    size_t n = 4000, i0 = 1000;
    double dt = 0.005, T = 1.0, z = 0.05, *a = calloc(n, sizeof *a);
    a[i0] = 7.3;
    vb_rspec_opts o = vb_rspec_opts_default();
    o.damping = &z;
    o.period_s = &T;
    o.n_periods = 1;
    vb_rspec rs;
    cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &rs, NULL), VB_OK);
    double w = 2 * PI / T, wd = w * sqrt(1 - z * z), tau = atan(wd / (z * w)) / wd;
    check_close(rs.t_sd_s[0], i0 * dt + tau, 0, 1.01 * dt);
    check_close(rs.t_sv_s[0], i0 * dt, 0, 1.01 * dt);
    check_close(rs.sd_m[0], 7.3 * dt / wd * exp(-z * w * tau) * sin(wd * tau), 2e-3, 0);
    vb_rspec_free(&rs);
    free(a);
}

/* One thread and two give the same spectrum (the tasks are independent). */
Test(rspec, threads_do_not_change_results)
{
    unsigned long long seed = 99;
    size_t n = 3000;
    double *a = malloc(n * sizeof *a), z[] = {0.02, 0.1};
    for (size_t i = 0; i < n; i++)
        a[i] = test_rand(&seed) - 0.5;
    vb_rspec r1, r2;
    vb_rspec_opts o = vb_rspec_opts_default();
    o.damping = z;
    o.n_damping = 2;
    o.threads = 1;
    cr_assert_eq(vb_rspec_solve(n, 0.01, a, &o, &r1, NULL), VB_OK);
    o.threads = 2;
    cr_assert_eq(vb_rspec_solve(n, 0.01, a, &o, &r2, NULL), VB_OK);
    for (size_t j = 0; j < 2 * r1.n_periods; j++) {
        cr_assert_eq(r1.sd_m[j], r2.sd_m[j]);
        cr_assert_eq(r1.t_sa_s[j], r2.t_sa_s[j]);
    }
    vb_rspec_free(&r1);
    vb_rspec_free(&r2);
    free(a);
}

/* The straightforward scalar recurrence, one oscillator at a time, with the
 * running maxima and the step of each (strictly greater: the first sample of
 * the maximum), as the kernel did before it kept only maxima per step and
 * recovered the times by replaying a segment. */
static void scalar_peaks(size_t n, double dt, const double *a, double T, double z, double pk[6])
{
    double w = 2 * PI / T, w2 = w * w, c2 = 2 * z * w, u = 0, v = 0;
    vb_pl_coeffs c;
    vb_sdof_pl_coeffs(w, z, dt, &c);
    memset(pk, 0, 6 * sizeof *pk);
    for (size_t i = 0; i + 1 < n; i++) {
        double f0 = -a[i], f1 = -a[i + 1];
        double un = c.a11 * u + c.a12 * v + c.b11 * f0 + c.b12 * f1;
        double vn = c.a21 * u + c.a22 * v + c.b21 * f0 + c.b22 * f1;
        u = un, v = vn;
        double x[3] = {fabs(un), fabs(vn), fabs(w2 * un + c2 * vn)};
        for (int q = 0; q < 3; q++)
            if (x[q] > pk[q]) pk[q] = x[q], pk[3 + q] = (double)(i + 1) * dt;
    }
}

/* Random records (lengths around the kernel's segment of 64 steps and far
 * beyond, a zero record, lone pulses at segment edges), random periods
 * (more than one block of oscillators) and dampings: the kernel's SD, SV, SA
 * agree with the scalar recurrence to rtol 1e-12 (they are the same
 * operations in the same order, so in practice bit for bit) and the peak
 * times are identical. */
Test(rspec, kernel_matches_scalar_recurrence)
{
    unsigned long long seed = 4242;
    size_t lens[] = {2, 3, 63, 64, 65, 66, 129, 1000, 5001};
    for (size_t r = 0; r < 14; r++) {
        size_t n = r < 9 ? lens[r] : 2 + (size_t)(test_rand(&seed) * 4000);
        double dt = 0.001 + 0.02 * test_rand(&seed), *a = calloc(n, sizeof *a);
        if (r == 10) a[n / 2] = 1.0;              /* a lone pulse */
        if (r == 11) a[(n / 64) * 64 - 1] = -2.0; /* at the end of a segment */
        for (size_t i = 0; r != 9 && r != 10 && r != 11 && i < n; i++)
            a[i] = (test_rand(&seed) - 0.5) * (1 + 3 * test_rand(&seed));
        double T[37], z[3];
        for (size_t p = 0; p < 37; p++)
            T[p] = dt * (0.5 + 400 * test_rand(&seed));
        for (size_t d = 0; d < 3; d++)
            z[d] = d == 0 ? 0.0 : 0.4 * test_rand(&seed);
        vb_rspec_opts o = vb_rspec_opts_default();
        o.period_s = T;
        o.n_periods = 37;
        o.damping = z;
        o.n_damping = 3;
        o.max_dt_ratio = 1e9; /* no interpolation: the same record for both */
        vb_rspec rs;
        cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &rs, NULL), VB_OK);
        for (size_t d = 0; d < 3; d++)
            for (size_t p = 0; p < 37; p++) {
                double pk[6];
                size_t j = d * 37 + p;
                scalar_peaks(n, dt, a, T[p], z[d], pk);
                check_close(rs.sd_m[j], pk[0], 1e-12, 0);
                check_close(rs.sv_m_s[j], pk[1], 1e-12, 0);
                check_close(rs.sa_m_s2[j], pk[2], 1e-12, 0);
                cr_assert_eq(rs.t_sd_s[j], pk[3], "n %zu T %g z %g", n, T[p], z[d]);
                cr_assert_eq(rs.t_sv_s[j], pk[4], "n %zu T %g z %g", n, T[p], z[d]);
                cr_assert_eq(rs.t_sa_s[j], pk[5], "n %zu T %g z %g", n, T[p], z[d]);
            }
        vb_rspec_free(&rs);
        free(a);
    }
}

/* With interpolation the kernel runs on the upsampled record at dt/f: the
 * same agreement with the scalar recurrence on vb_resample_up's output
 * (the kernel subsamples one interpolation at the largest factor, which
 * differs from a direct one by rounding; factor 1 is the record itself). */
Test(rspec, kernel_matches_scalar_recurrence_interpolated)
{
    unsigned long long seed = 515;
    size_t n = 700;
    double dt = 0.01, *a = malloc(n * sizeof *a), T[] = {0.013, 0.031, 0.06, 0.5, 2.0}, z = 0.03;
    for (size_t i = 0; i < n; i++)
        a[i] = test_rand(&seed) - 0.5;
    vb_rspec_opts o = vb_rspec_opts_default();
    o.period_s = T;
    o.n_periods = 5;
    o.damping = &z;
    vb_rspec rs;
    cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &rs, NULL), VB_OK);
    for (size_t p = 0; p < 5; p++) {
        size_t f = rs.resample[p], m = f * (n - 1) + 1;
        double *up = malloc(m * sizeof *up), pk[6];
        if (f > 1)
            cr_assert_eq(vb_resample_up(n, a, f, up), VB_OK);
        else
            memcpy(up, a, n * sizeof *up);
        scalar_peaks(m, dt / (double)f, up, T[p], z, pk);
        check_close(rs.sd_m[p], pk[0], 1e-12, 0);
        check_close(rs.sv_m_s[p], pk[1], 1e-12, 0);
        check_close(rs.sa_m_s2[p], pk[2], 1e-12, 0);
        check_close(rs.t_sd_s[p], pk[3], 1e-14, 0);
        check_close(rs.t_sv_s[p], pk[4], 1e-14, 0);
        check_close(rs.t_sa_s[p], pk[5], 1e-14, 0);
        free(up);
    }
    cr_assert(rs.resample[0] > 4, "want a real interpolation, got factor %u", rs.resample[0]);
    vb_rspec_free(&rs);
    free(a);
}

/* A random record of n samples and 37 periods (more than one task of
 * oscillators) for the copy-by-copy tests. */
static double *random_case(unsigned long long *seed, size_t n, double *dt, double T[37],
                           double z[3])
{
    double *a = malloc(n * sizeof *a);
    *dt = 0.001 + 0.02 * test_rand(seed);
    for (size_t i = 0; i < n; i++)
        a[i] = (test_rand(seed) - 0.5) * (1 + 3 * test_rand(seed));
    for (size_t p = 0; p < 37; p++)
        T[p] = *dt * (0.5 + 400 * test_rand(seed));
    for (size_t d = 0; d < 3; d++)
        z[d] = d == 0 ? 0.0 : 0.4 * test_rand(seed);
    return a;
}

static vb_rspec_opts case_opts(const double *T, const double *z, vb_rspec_isa isa, unsigned q)
{
    vb_rspec_opts o = vb_rspec_opts_default();
    o.period_s = T;
    o.n_periods = 37;
    o.damping = z;
    o.n_damping = 3;
    o.max_dt_ratio = 1e9;
    o.isa = isa;
    o.quantities = q;
    return o;
}

static void assert_same(const double *x, const double *y, size_t m, const char *what,
                        const char *isa)
{
    cr_assert((x == NULL) == (y == NULL), "%s: %s present in one run only", isa, what);
    for (size_t j = 0; x && j < m; j++)
        cr_assert(memcmp(&x[j], &y[j], sizeof *x) == 0, "%s: %s[%zu] = %.17g, want %.17g", isa,
                  what, j, x[j], y[j]);
}

static void assert_same_spectra(const vb_rspec *r, const vb_rspec *ref, const char *isa)
{
    size_t m = ref->n_damping * ref->n_periods;
    assert_same(r->sd_m, ref->sd_m, m, "sd_m", isa);
    assert_same(r->sv_m_s, ref->sv_m_s, m, "sv_m_s", isa);
    assert_same(r->sa_m_s2, ref->sa_m_s2, m, "sa_m_s2", isa);
    assert_same(r->psv_m_s, ref->psv_m_s, m, "psv_m_s", isa);
    assert_same(r->psa_m_s2, ref->psa_m_s2, m, "psa_m_s2", isa);
    assert_same(r->t_sd_s, ref->t_sd_s, m, "t_sd_s", isa);
    assert_same(r->t_sv_s, ref->t_sv_s, m, "t_sv_s", isa);
    assert_same(r->t_sa_s, ref->t_sa_s, m, "t_sa_s", isa);
}

/* Issue 9: every kernel copy this CPU runs (generic, baseline SSE2, AVX2,
 * AVX-512) gives SD, SV, SA, PSA and the peak times of the scalar
 * recurrence exactly (==, not a tolerance: same operations, same order,
 * none fused) and so the same bits as each other; lengths around the
 * segment of 64 steps. */
Test(rspec, issue9_every_isa_copy_bit_identical)
{
    unsigned long long seed = 9001;
    size_t lens[] = {2, 65, 130, 2385};
    for (size_t r = 0; r < 4; r++) {
        double dt, T[37], z[3], *a = random_case(&seed, lens[r], &dt, T, z);
        vb_rspec ref;
        vb_rspec_opts o = case_opts(T, z, VB_RSPEC_ISA_GENERIC, VB_RSPEC_ALL);
        cr_assert_eq(vb_rspec_solve(lens[r], dt, a, &o, &ref, NULL), VB_OK);
        cr_assert_eq(ref.isa, VB_RSPEC_ISA_GENERIC);
        for (size_t d = 0; d < 3; d++)
            for (size_t p = 0; p < 37; p++) {
                double pk[6];
                size_t j = d * 37 + p;
                scalar_peaks(lens[r], dt, a, T[p], z[d], pk);
                cr_assert(ref.sd_m[j] == pk[0] && ref.sv_m_s[j] == pk[1] && ref.sa_m_s2[j] == pk[2],
                          "n %zu T %g z %g: maxima differ from the scalar recurrence", lens[r],
                          T[p], z[d]);
                cr_assert(ref.t_sd_s[j] == pk[3] && ref.t_sv_s[j] == pk[4] &&
                              ref.t_sa_s[j] == pk[5],
                          "n %zu T %g z %g: peak times differ", lens[r], T[p], z[d]);
                double w = 2 * PI / T[p];
                cr_assert_eq(ref.psa_m_s2[j], w * w * pk[0]);
            }
        int ran = 0;
        for (int i = VB_RSPEC_ISA_GENERIC; i <= VB_RSPEC_ISA_AVX512; i++) {
            vb_rspec_isa isa = (vb_rspec_isa)i;
            if (!vb_rspec_isa_supported(isa)) continue;
            vb_rspec rs;
            o = case_opts(T, z, isa, VB_RSPEC_ALL);
            cr_assert_eq(vb_rspec_solve(lens[r], dt, a, &o, &rs, NULL), VB_OK);
            cr_assert_eq(rs.isa, isa);
            assert_same_spectra(&rs, &ref, vb_rspec_isa_name(isa));
            vb_rspec_free(&rs);
            ran++;
        }
        cr_assert(ran >= 1);
        vb_rspec_free(&ref);
        free(a);
    }
}

/* Quantities asked for alone or in part: the arrays asked for are there,
 * with the bits of the full run, the others are NULL; on every copy. */
Test(rspec, issue9_quantities_only_what_is_asked)
{
    unsigned long long seed = 2385;
    size_t n = 777;
    double dt, T[37], z[3], *a = random_case(&seed, n, &dt, T, z);
    vb_rspec full;
    vb_rspec_opts o = case_opts(T, z, VB_RSPEC_ISA_AUTO, VB_RSPEC_ALL);
    cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &full, NULL), VB_OK);
    const unsigned qs[] = {VB_RSPEC_PSA,
                           VB_RSPEC_SD,
                           VB_RSPEC_SV | VB_RSPEC_T_SV,
                           VB_RSPEC_SA,
                           VB_RSPEC_T_SA,
                           VB_RSPEC_SD | VB_RSPEC_SA | VB_RSPEC_T_SD,
                           VB_RSPEC_PSV | VB_RSPEC_SV,
                           VB_RSPEC_SD | VB_RSPEC_SV | VB_RSPEC_SA};
    double **fa[] = {&full.sd_m,     &full.sv_m_s, &full.sa_m_s2, &full.psv_m_s,
                     &full.psa_m_s2, &full.t_sd_s, &full.t_sv_s,  &full.t_sa_s};
    for (int i = VB_RSPEC_ISA_GENERIC; i <= VB_RSPEC_ISA_AVX512; i++) {
        vb_rspec_isa isa = (vb_rspec_isa)i;
        if (!vb_rspec_isa_supported(isa)) continue;
        for (size_t k = 0; k < sizeof qs / sizeof qs[0]; k++) {
            vb_rspec rs, want = full;
            o = case_opts(T, z, isa, qs[k]);
            cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &rs, NULL), VB_OK);
            cr_assert_eq(rs.quantities, qs[k]);
            double **wa[] = {&want.sd_m,     &want.sv_m_s, &want.sa_m_s2, &want.psv_m_s,
                             &want.psa_m_s2, &want.t_sd_s, &want.t_sv_s,  &want.t_sa_s};
            for (size_t b = 0; b < 8; b++)
                *wa[b] = (qs[k] & (1u << b)) ? *fa[b] : NULL;
            assert_same_spectra(&rs, &want, vb_rspec_isa_name(isa));
            vb_rspec_free(&rs);
        }
    }
    vb_rspec r;
    o.quantities = 0;
    cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &r, NULL), VB_EINVAL);
    o.quantities = VB_RSPEC_ALL + 1;
    cr_assert_eq(vb_rspec_solve(n, dt, a, &o, &r, NULL), VB_EINVAL);
    vb_rspec_free(&full);
    free(a);
}

/* A copy the CPU (or the build: non-x86 has only the generic one) cannot
 * run is refused with VB_EINVAL naming it, never run; a value outside the
 * enum likewise. The generic copy runs everywhere; the fastest is runnable. */
Test(rspec, issue9_isa_refused_when_not_runnable)
{
    double a[5] = {0, 1, -2, 1, 0}, T = 0.3;
    vb_rspec_opts o = vb_rspec_opts_default();
    o.period_s = &T;
    o.n_periods = 1;
    cr_assert(vb_rspec_isa_supported(VB_RSPEC_ISA_GENERIC));
    cr_assert(vb_rspec_isa_supported(vb_rspec_isa_best()));
    cr_assert(!vb_rspec_isa_supported(VB_RSPEC_ISA_AUTO));
    for (int i = VB_RSPEC_ISA_GENERIC; i <= VB_RSPEC_ISA_AVX512; i++) {
        vb_rspec rs;
        vb_error err;
        o.isa = (vb_rspec_isa)i;
        int s = vb_rspec_solve(5, 0.01, a, &o, &rs, &err);
        if (vb_rspec_isa_supported(o.isa)) {
            cr_assert_eq(s, VB_OK);
            vb_rspec_free(&rs);
        } else {
            cr_assert_eq(s, VB_EINVAL);
            cr_assert(strstr(err.message, vb_rspec_isa_name(o.isa)), "%s", err.message);
        }
    }
    vb_rspec rs;
    o.isa = (vb_rspec_isa)77;
    cr_assert_eq(vb_rspec_solve(5, 0.01, a, &o, &rs, NULL), VB_EINVAL);
    cr_assert_str_eq(vb_rspec_isa_name((vb_rspec_isa)77), "?");
}

/* VIBRA_ISA picks the copy AUTO runs; a name that is no copy, or one the
 * CPU cannot run, falls back to the fastest with VB_EINVAL from
 * vb_rspec_isa_auto (and vb_rspec_solve still succeeds on that copy). */
Test(rspec, issue9_vibra_isa_environment)
{
    double a[5] = {0, 1, -2, 1, 0}, T = 0.3;
    vb_rspec_opts o = vb_rspec_opts_default();
    o.period_s = &T;
    o.n_periods = 1;
    vb_rspec_isa isa;
    vb_error err;
    vb_rspec rs;
    unsetenv("VIBRA_ISA");
    cr_assert_eq(vb_rspec_isa_auto(&isa, &err), VB_OK);
    cr_assert_eq(isa, vb_rspec_isa_best());
    setenv("VIBRA_ISA", "generic", 1);
    cr_assert_eq(vb_rspec_isa_auto(&isa, &err), VB_OK);
    cr_assert_eq(isa, VB_RSPEC_ISA_GENERIC);
    cr_assert_eq(vb_rspec_solve(5, 0.01, a, &o, &rs, NULL), VB_OK);
    cr_assert_eq(rs.isa, VB_RSPEC_ISA_GENERIC);
    vb_rspec_free(&rs);
    o.isa = vb_rspec_isa_best(); /* an explicit choice wins over the environment */
    cr_assert_eq(vb_rspec_solve(5, 0.01, a, &o, &rs, NULL), VB_OK);
    cr_assert_eq(rs.isa, vb_rspec_isa_best());
    vb_rspec_free(&rs);
    o.isa = VB_RSPEC_ISA_AUTO;
    const char *bad[] = {"sse9", "AVX2 ", "baseline,avx2", "avx512", "avx2", "baseline"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        setenv("VIBRA_ISA", bad[i], 1);
        int s = vb_rspec_isa_auto(&isa, &err);
        int runnable = 0;
        for (int k = VB_RSPEC_ISA_GENERIC; k <= VB_RSPEC_ISA_AVX512; k++)
            runnable |= strcmp(bad[i], vb_rspec_isa_name((vb_rspec_isa)k)) == 0 &&
                        vb_rspec_isa_supported((vb_rspec_isa)k);
        if (runnable) {
            cr_assert_eq(s, VB_OK);
            cr_assert_str_eq(vb_rspec_isa_name(isa), bad[i]);
        } else {
            cr_assert_eq(s, VB_EINVAL, "VIBRA_ISA=%s", bad[i]);
            cr_assert(strstr(err.message, "VIBRA_ISA"), "%s", err.message);
            cr_assert_eq(isa, vb_rspec_isa_best());
        }
        cr_assert_eq(vb_rspec_solve(5, 0.01, a, &o, &rs, NULL), VB_OK);
        cr_assert_eq(rs.isa, isa);
        vb_rspec_free(&rs);
    }
    unsetenv("VIBRA_ISA");
}
