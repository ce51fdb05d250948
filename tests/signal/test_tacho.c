/*
 * test_tacho.c: tacho edge times and the speed law (vibra/signal/runup.h)
 * against closed forms: exact edges of linear crossings, the angle of a
 * linear run-up (quadratic in time) from its pulses and from its rpm, and
 * one test per error the module returns.
 *
 * References (tests/data/README.md, "Run-up and order tracking"): a line
 * through two samples crosses a level at the linearly interpolated time;
 * theta(t) = 2 pi (f0 t + a t^2 / 2) for a speed f0 + a t (Hz).
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/signal/runup.h"

#define PI 3.14159265358979323846

/* Triangle wave -1 .. 1, period T, rising from -1 at t = t0 + k T. */
static double triangle(double t, double T, double t0)
{
    double u = fmod(t - t0 + 10 * T, T) / T;
    return u < 0.5 ? -1 + 4 * u : 3 - 4 * u;
}

Test(tacho, linear_crossings_are_exact)
{
    const double fs = 1000, T = 0.0137, t0 = 0.00231, L = 0.3;
    const size_t n = 2000;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = triangle((double)i / fs, T, t0);
    vb_tacho_opts o = vb_tacho_opts_default();
    o.level = L;
    double *e = NULL;
    size_t ne = 0;
    cr_assert_eq(vb_tacho_edges(n, x, fs, &o, &e, &ne, NULL), VB_OK);
    /* rising ramp reaches L at t0 + k T + (L + 1) / 4 T */
    size_t want = 0;
    for (int k = 0; t0 + k * T + (L + 1) / 4 * T < (double)(n - 1) / fs; k++)
        want++;
    cr_assert_eq(ne, want, "%zu edges, want %zu", ne, want);
    for (size_t k = 0; k < ne; k++)
        check_close(e[k], t0 + (double)k * T + (L + 1) / 4 * T, 0, 1e-12);
    free(e);
    free(x);
}

/* Chatter around the level (a 5 % ripple on a slow ramp) gives one edge per
 * rise with the 10 % default hysteresis; default level is mid-range. */
Test(tacho, hysteresis_and_default_level)
{
    const double fs = 5000;
    const size_t n = 10000;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs, u = fmod(t, 0.25) / 0.25; /* 4 rises, 0 .. 5 V */
        x[i] = 5 * u + 0.25 * sin(2 * PI * 900 * t);
    }
    double *e = NULL;
    size_t ne = 0;
    cr_assert_eq(vb_tacho_edges(n, x, fs, NULL, &e, &ne, NULL), VB_OK);
    cr_assert_eq(ne, 8, "%zu edges", ne); /* one per rise (2 s of 0.25 s rises), no chatter */
    for (size_t k = 0; k < ne; k++)       /* each edge in its rise, near 2.5 V = mid-range */
        check_close(fmod(e[k], 0.25), 0.125, 0, 0.02);
    free(e);
    free(x);
}

static double runup_angle(double t, double f0, double a)
{
    return 2 * PI * (f0 * t + 0.5 * a * t * t);
}

/* Pulse k of N per rev of theta = 2 pi (f0 t + a t^2/2): f0 t + a t^2 / 2 = k / N. */
static double pulse_time(double k, unsigned N, double f0, double a)
{
    double c = k / N;
    return 2 * c / (f0 + sqrt(f0 * f0 + 2 * a * c));
}

Test(tacho, speed_law_from_pulses_of_a_linear_runup)
{
    const double f0 = 10, a = 50.0 / 60;
    const unsigned N = 1;
    const size_t np = 2000;
    double *e = malloc(np * sizeof *e);
    for (size_t k = 0; k < np; k++)
        e[k] = pulse_time((double)k, N, f0, a);
    vb_speed_law *law = NULL;
    cr_assert_eq(vb_speed_law_from_pulses(np, e, N, &law, NULL), VB_OK);
    double t0, t1, emax = 0, rmax = 0;
    vb_speed_law_span(law, &t0, &t1);
    check_close(t0, 0, 0, 0);
    check_close(t1, e[np - 1], 0, 0);
    for (double t = 0.5; t < t1 - 0.5; t += 0.01237) {
        emax = fmax(emax, fabs(vb_speed_law_angle(law, t) - runup_angle(t, f0, a)));
        rmax = fmax(rmax, fabs(vb_speed_law_rpm(law, t) / 60 / (f0 + a * t) - 1));
    }
    /* PCHIP's harmonic-mean slopes: O((df/f)^2) per pulse interval (measured 2e-5 rad) */
    cr_assert(emax < 2e-4, "angle error %g rad", emax);
    cr_assert(rmax < 2e-3, "speed error %g", rmax);
    double lo, hi;
    vb_speed_law_range(law, &lo, &hi);
    check_close(lo, 60 * f0, 0.01, 0);
    vb_speed_law_free(law);
    free(e);
}

/* From rpm samples linear in time the angle is exact (a quadratic). */
Test(tacho, speed_law_from_rpm_is_exact_for_a_linear_speed)
{
    const double f0 = 7.3, a = 1.385;
    const size_t n = 41;
    double t[41], rpm[41];
    for (size_t k = 0; k < n; k++) {
        t[k] = 0.25 * (double)k;
        rpm[k] = 60 * (f0 + a * t[k]);
    }
    vb_speed_law *law = NULL;
    cr_assert_eq(vb_speed_law_from_rpm(n, t, rpm, &law, NULL), VB_OK);
    for (double s = 0; s <= 10; s += 0.0917) {
        check_close(vb_speed_law_angle(law, s), runup_angle(s, f0, a), 1e-13, 1e-12);
        check_close(vb_speed_law_rpm(law, s), 60 * (f0 + a * s), 1e-13, 0);
    }
    vb_speed_law_free(law);
}

/* A coast-down to standstill: only the span with rpm > 0 is used. */
Test(tacho, rpm_law_stops_at_standstill)
{
    double t[6] = {0, 1, 2, 3, 4, 5}, rpm[6] = {300, 200, 100, 0, 0, 50};
    vb_speed_law *law = NULL;
    cr_assert_eq(vb_speed_law_from_rpm(6, t, rpm, &law, NULL), VB_OK);
    double t0, t1;
    vb_speed_law_span(law, &t0, &t1);
    check_close(t1, 2, 0, 0);
    vb_speed_law_free(law);
}

Test(tacho, errors)
{
    vb_error err;
    vb_speed_law *law = NULL;
    double one[1] = {0.5};
    cr_assert_eq(vb_speed_law_from_pulses(1, one, 1, &law, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "fewer than two tacho pulses"), "%s", err.message);
    double back[3] = {0.1, 0.3, 0.2};
    cr_assert_eq(vb_speed_law_from_pulses(3, back, 1, &law, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "pulse 3"), "%s", err.message);
    double rpm[3] = {100, 200, 300};
    cr_assert_eq(vb_speed_law_from_rpm(3, back, rpm, &law, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "speed sample 3"), "%s", err.message);
    double t2[3] = {0, 1, 2}, stop[3] = {0, 10, 0};
    cr_assert_eq(vb_speed_law_from_rpm(3, t2, stop, &law, &err), VB_EINVAL);
    cr_assert_null(law);
    double flat[4] = {1, 1, 1, 1}, *e = NULL;
    size_t ne;
    cr_assert_eq(vb_tacho_edges(4, flat, 100, NULL, &e, &ne, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "constant"), "%s", err.message);
    double bad[3] = {0, NAN, 1};
    cr_assert_eq(vb_tacho_edges(3, bad, 100, NULL, &e, &ne, &err), VB_EINVAL);
    cr_assert_eq(vb_tacho_edges(3, one, 0, NULL, &e, &ne, &err), VB_EINVAL);
}
