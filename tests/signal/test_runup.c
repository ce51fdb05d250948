/*
 * test_runup.c: computed order tracking and critical speeds
 * (vibra/signal/runup.h) against closed forms.
 *
 * The synthetic run-up: theta(t) = 2 pi (f0 t + a t^2 / 2) (a linear speed
 * ramp f0 + a t), x(t) = A1(r) cos(theta - phi1(r)) + A2 cos(2 theta - phi2)
 * + white noise, r = f_rot / fn, with A1, phi1 the unbalance response of a
 * damped SDOF (Den Hartog, Mechanical Vibrations, sec. 2.7; Rao, Mechanical
 * Vibrations, eq. 3.79-3.80): A1 = e r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2),
 * tan phi1 = 2 zeta r / (1 - r^2); its peak at r = 1 / sqrt(1 - 2 zeta^2).
 * The tacho is a trapezoidal pulse train synthesised from theta (one pulse
 * per rev, edge at theta = 2 pi k). Sources in tests/data/README.md.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/signal/runup.h"

#define PI 3.14159265358979323846

typedef struct run {
    double fs, T, f0, a;        /* Hz, s, Hz, Hz/s */
    double fn, zeta, e;         /* resonance Hz, damping ratio, unbalance amplitude */
    double a2, phi2_deg, noise; /* 2x amplitude and phase, noise standard deviation */
} run;

static double theta_of(const run *r, double t)
{
    return 2 * PI * (r->f0 * t + 0.5 * r->a * t * t);
}

static void sdof(const run *r, double f_rot, double *amp, double *phi)
{
    double q = f_rot / r->fn, d = 1 - q * q, g = 2 * r->zeta * q;
    *amp = r->e * q * q / sqrt(d * d + g * g);
    *phi = atan2(g, d);
}

static double gauss(unsigned long long *s)
{
    double u = test_rand(s), v = test_rand(s);
    return sqrt(-2 * log(u + 1e-300)) * cos(2 * PI * v);
}

/* Trapezoid pulse: high for theta mod 2 pi in (0, pi), ramps 5 % of a rev wide
 * centred on the edges, so the rising edge crosses 0.5 at theta = 2 pi k. */
static double pulse(double th)
{
    double u = fmod(th, 2 * PI) / (2 * PI), w = 0.05;
    if (u > 0.5) u -= 1; /* u in (-0.5, 0.5] */
    if (fabs(u) < w / 2) return 0.5 + u / w;
    if (u > 0.5 - w / 2) return 0.5 - (u - 0.5) / w;
    if (u < -0.5 + w / 2) return 0.5 - (u + 0.5) / w;
    return u > 0 ? 1 : 0;
}

static size_t synth(const run *r, double **x, double **tacho)
{
    size_t n = (size_t)(r->T * r->fs);
    unsigned long long seed = 0x2385ULL;
    *x = malloc(n * sizeof **x);
    *tacho = malloc(n * sizeof **tacho);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / r->fs, th = theta_of(r, t), A, phi;
        sdof(r, r->f0 + r->a * t, &A, &phi);
        (*x)[i] = A * cos(th - phi) + r->a2 * cos(2 * th - r->phi2_deg * PI / 180) +
                  r->noise * gauss(&seed);
        (*tacho)[i] = pulse(th);
    }
    return n;
}

static const run base_run = {4096, 60, 10, 50.0 / 60, 30, 0.05, 1e-4, 3e-5, 40, 5e-7};

static vb_speed_law *law_from_tacho(size_t n, const double *tacho, double fs)
{
    double *e = NULL;
    size_t ne = 0;
    cr_assert_eq(vb_tacho_edges(n, tacho, fs, NULL, &e, &ne, NULL), VB_OK);
    vb_speed_law *law = NULL;
    cr_assert_eq(vb_speed_law_from_pulses(ne, e, 1, &law, NULL), VB_OK);
    free(e);
    return law;
}

/* Every block's 1x and 2x against the closed form at the block's rpm. */
static void check_tracks(const run *r, const vb_order_result *res, double rtol, double ph_deg)
{
    cr_assert(res->n_blocks > 100, "%zu blocks", res->n_blocks);
    double ea = 0, ep = 0;
    for (size_t b = 0; b < res->n_blocks; b++) {
        double A, phi;
        sdof(r, res->rpm[b] / 60, &A, &phi);
        ea = fmax(ea, fabs(res->amplitude[b] / A - 1));
        double dp = fmod(res->phase_deg[b] - phi * 180 / PI + 540, 360) - 180;
        ep = fmax(ep, fabs(dp));
        double a2 = res->amplitude[res->n_blocks + b];
        double d2 = fmod(res->phase_deg[res->n_blocks + b] - r->phi2_deg + 540, 360) - 180;
        ea = fmax(ea, fabs(a2 / r->a2 - 1));
        ep = fmax(ep, fabs(d2));
    }
    cr_assert(ea < rtol, "amplitude error %g, want < %g", ea, rtol);
    cr_assert(ep < ph_deg, "phase error %g deg, want < %g", ep, ph_deg);
}

static double half_power_root(const run *r, double lo, double hi, double thr)
{
    double A_lo, p;
    sdof(r, lo * r->fn, &A_lo, &p);
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (lo + hi), A;
        sdof(r, m * r->fn, &A, &p);
        if ((A > thr) == (A_lo > thr))
            lo = m, A_lo = A;
        else
            hi = m;
    }
    return 0.5 * (lo + hi);
}

static void check_critical(const run *r, const vb_order_result *res)
{
    vb_runup_critical *c = NULL;
    size_t nc = 0;
    cr_assert_eq(vb_runup_critical_speeds(res, 0, NULL, &c, &nc, NULL), VB_OK);
    cr_assert_eq(nc, 1, "%zu critical speeds", nc);
    double rp = 1 / sqrt(1 - 2 * r->zeta * r->zeta), Amax, ph;
    check_close(c[0].rpm, 60 * r->fn * rp, 5e-3, 0);
    sdof(r, rp * r->fn, &Amax, &ph);
    check_close(c[0].amplitude, Amax, 1e-2, 0);
    /* the closed form's own half-power points (bisection) */
    double r1 = half_power_root(r, 0.5, rp, Amax / sqrt(2));
    double r2 = half_power_root(r, rp, 2.0, Amax / sqrt(2));
    double af = rp / (r2 - r1), p1, p2, a1;
    sdof(r, r1 * r->fn, &a1, &p1);
    sdof(r, r2 * r->fn, &a1, &p2);
    check_close(c[0].amplification, af, 2e-2, 0);
    /* AF ~ 1/(2 zeta) only to O(zeta): 10 % here (zeta = 0.05: af = 9.6) */
    check_close(c[0].amplification, 1 / (2 * r->zeta), 0.1, 0);
    check_close(c[0].phase_change_deg, (p2 - p1) * 180 / PI, 0, 2);
    check_close(c[0].phase_change_deg, 90, 0, 6);
    free(c);
}

Test(runup, sdof_runup_from_tacho_amplitude_phase_critical_speed)
{
    run r = base_run;
    double *x, *tacho;
    size_t n = synth(&r, &x, &tacho);
    vb_speed_law *law = law_from_tacho(n, tacho, r.fs);
    double orders[2] = {1, 2};
    vb_order_opts o = vb_order_opts_default();
    o.orders = orders, o.n_orders = 2;
    vb_order_result res;
    cr_assert_eq(vb_order_track(n, x, r.fs, law, &o, &res, NULL), VB_OK);
    check_tracks(&r, &res, 1e-2, 1.0);
    check_critical(&r, &res);
    vb_order_result_free(&res);
    vb_speed_law_free(law);
    free(x);
    free(tacho);
}

/* The same run reversed in time is a coast-down: same tracks, same critical. */
Test(runup, coast_down_reads_like_a_runup)
{
    run r = base_run;
    r.f0 = 60, r.a = -50.0 / 60;
    double *x, *tacho;
    size_t n = synth(&r, &x, &tacho);
    vb_speed_law *law = law_from_tacho(n, tacho, r.fs);
    double orders[2] = {1, 2};
    vb_order_opts o = vb_order_opts_default();
    o.orders = orders, o.n_orders = 2;
    vb_order_result res;
    cr_assert_eq(vb_order_track(n, x, r.fs, law, &o, &res, NULL), VB_OK);
    cr_assert(res.rpm[0] > res.rpm[res.n_blocks - 1]);
    check_tracks(&r, &res, 1e-2, 1.0);
    check_critical(&r, &res);
    vb_order_result_free(&res);
    vb_speed_law_free(law);
    free(x);
    free(tacho);
}

/* Speed from an rpm profile (time_s, rpm) instead of pulses: angle 0 at the
 * profile's first sample, which is t = 0 here, as theta. */
Test(runup, rpm_profile_input)
{
    run r = base_run;
    double *x, *tacho;
    size_t n = synth(&r, &x, &tacho);
    size_t np = 61;
    double t[61], rpm[61];
    for (size_t k = 0; k < np; k++) {
        t[k] = (double)k;
        rpm[k] = 60 * (r.f0 + r.a * t[k]);
    }
    vb_speed_law *law = NULL;
    cr_assert_eq(vb_speed_law_from_rpm(np, t, rpm, &law, NULL), VB_OK);
    double orders[2] = {1, 2};
    vb_order_opts o = vb_order_opts_default();
    o.orders = orders, o.n_orders = 2;
    vb_order_result res;
    cr_assert_eq(vb_order_track(n, x, r.fs, law, &o, &res, NULL), VB_OK);
    check_tracks(&r, &res, 1e-2, 1.0);
    vb_order_result_free(&res);
    vb_speed_law_free(law);
    free(x);
    free(tacho);
}

/* A pure order in angle, no noise, exact pulses: the resampler's error.
 * Orders below S/4 come back within 1e-4 in amplitude (measured <= 6.7e-5
 * up to order 14 of S = 64), at the passband edge S/4 within 2e-4 (measured
 * 1.4e-4), phases within 0.01 deg (measured 1e-3); fed in pieces of 777
 * samples. */
Test(runup, pure_order_comes_back_within_1e_4)
{
    const double fs = 8192, f0 = 12.5, a = 1.7, T = 20, A = 2.385, phi = 0.7;
    const double orders[4] = {1, 3.5, 9, 16};
    for (int m = 0; m < 4; m++) {
        double n_ord = orders[m];
        size_t n = (size_t)(T * fs), np = 0;
        double *x = malloc(n * sizeof *x), *e = malloc(2000 * sizeof *e);
        for (size_t i = 0; i < n; i++) {
            double t = (double)i / fs;
            x[i] = A * cos(n_ord * 2 * PI * (f0 * t + 0.5 * a * t * t) - phi);
        }
        for (double k = 0;; k++) { /* pulse times of theta = 2 pi k */
            double tk = 2 * k / (f0 + sqrt(f0 * f0 + 2 * a * k));
            if (tk > T) break;
            e[np++] = tk;
        }
        vb_speed_law *law = NULL;
        cr_assert_eq(vb_speed_law_from_pulses(np, e, 1, &law, NULL), VB_OK);
        vb_order_opts o = vb_order_opts_default();
        o.orders = &n_ord;
        o.block_revs = 4;
        vb_order_plan *p = NULL;
        cr_assert_eq(vb_order_plan_create(&o, fs, law, &p, NULL), VB_OK);
        for (size_t i = 0; i < n; i += 777)
            cr_assert_eq(vb_order_plan_push(p, n - i < 777 ? n - i : 777, x + i, NULL), VB_OK);
        vb_order_result res;
        cr_assert_eq(vb_order_plan_result(p, &res, NULL), VB_OK);
        cr_assert(res.n_blocks > 50);
        for (size_t b = 0; b < res.n_blocks; b++) {
            check_close(res.amplitude[b], A, n_ord < 16 ? 1e-4 : 2e-4, 0);
            check_close(fmod(res.phase_deg[b] + 720, 360), phi * 180 / PI, 0, 0.01);
        }
        vb_order_result_free(&res);
        vb_order_plan_free(p);
        vb_speed_law_free(law);
        free(x);
        free(e);
    }
}

/* Order spectra: a pure order n reads A at bin n R and ~0 two bins away. */
Test(runup, order_spectrum_scaling)
{
    const double fs = 4096, f = 20, A = 0.731;
    const size_t n = 40960;
    double *x = malloc(n * sizeof *x), e[220];
    for (size_t i = 0; i < n; i++)
        x[i] = A * cos(2 * PI * 3 * f * (double)i / fs);
    for (size_t k = 0; k < 200; k++)
        e[k] = (double)k / f;
    vb_speed_law *law = NULL;
    cr_assert_eq(vb_speed_law_from_pulses(200, e, 1, &law, NULL), VB_OK);
    vb_order_opts o = vb_order_opts_default();
    o.keep_spectra = 1;
    vb_order_result res;
    cr_assert_eq(vb_order_track(n, x, fs, law, &o, &res, NULL), VB_OK);
    cr_assert_eq(res.n_order_bins, 64 * 8 / 2 + 1);
    for (size_t b = 0; b < res.n_blocks; b++) {
        const double *s = res.spectra + b * res.n_order_bins;
        check_close(s[24], A, 1e-4, 0);
        cr_assert(s[26] < 1e-5 * A && s[8] < 1e-5 * A, "leak %g %g", s[26], s[8]);
    }
    vb_order_result_free(&res);
    vb_speed_law_free(law);
    free(x);
}

Test(runup, errors)
{
    double e[3] = {0, 0.1, 0.2}, x[400] = {0};
    vb_speed_law *law = NULL;
    vb_error err;
    cr_assert_eq(vb_speed_law_from_pulses(3, e, 1, &law, NULL), VB_OK); /* 600 rpm */
    vb_order_opts o = vb_order_opts_default();
    double big = 17, odd = 1.3, hz = 15;
    vb_order_plan *p = NULL;
    o.orders = &big;
    cr_assert_eq(vb_order_plan_create(&o, 1000, law, &p, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "order 17 is above the limit 16"), "%s", err.message);
    o.orders = &odd;
    cr_assert_eq(vb_order_plan_create(&o, 1000, law, &p, &err), VB_EINVAL);
    o.orders = &hz; /* 15 x 10 Hz = 150 Hz > fs/4 = 100 Hz */
    cr_assert_eq(vb_order_plan_create(&o, 400, law, &p, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "fs/4"), "%s", err.message);
    o.orders = NULL;
    o.samples_per_rev = 9;
    cr_assert_eq(vb_order_plan_create(&o, 1000, law, &p, &err), VB_EINVAL);
    o.samples_per_rev = 64;
    vb_order_result res;
    cr_assert_eq(vb_order_track(400, x, 1000, law, &o, &res, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "no complete block"), "%s", err.message);
    double nanx[2] = {0, NAN};
    cr_assert_eq(vb_order_plan_create(&o, 1000, law, &p, &err), VB_OK);
    cr_assert_eq(vb_order_plan_push(p, 2, nanx, &err), VB_EINVAL);
    vb_order_plan_free(p);
    vb_speed_law_free(law);
}

/* Fault injection: every allocation made to fail in turn gives VB_ENOMEM (or
 * success when the failed one was not needed), never a crash or a leak
 * (leaks show under the sanitizer build). */
static int whole_chain(size_t n, const double *x, const double *tacho, double fs)
{
    double *e = NULL, orders[2] = {1, 2};
    size_t ne = 0, nc = 0;
    vb_speed_law *law = NULL;
    vb_order_result res;
    memset(&res, 0, sizeof res);
    vb_runup_critical *c = NULL;
    vb_order_opts o = vb_order_opts_default();
    o.orders = orders, o.n_orders = 2, o.keep_spectra = 1;
    int s = vb_tacho_edges(n, tacho, fs, NULL, &e, &ne, NULL);
    if (!s) s = vb_speed_law_from_pulses(ne, e, 1, &law, NULL);
    if (!s) s = vb_order_track(n, x, fs, law, &o, &res, NULL);
    if (!s) s = vb_runup_critical_speeds(&res, 0, NULL, &c, &nc, NULL);
    free(c);
    vb_order_result_free(&res);
    vb_speed_law_free(law);
    free(e);
    return s;
}

Test(runup, every_allocation_failing_in_turn)
{
    run r = base_run;
    r.T = 12, r.f0 = 25, r.a = 0.8;
    double *x, *tacho;
    size_t n = synth(&r, &x, &tacho);
    long k = 1;
    for (; k < 10000; k++) {
        vb_alloc_fail_at(k, 0);
        int s = whole_chain(n, x, tacho, r.fs);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(s, VB_OK);
            break;
        }
        cr_assert(s == VB_ENOMEM || s == VB_OK, "allocation %ld: status %d", k, s);
    }
    cr_assert(k > 5 && k < 10000, "%ld allocations", k);
    free(x);
    free(tacho);
}
