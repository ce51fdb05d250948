/*
 * test_gm.c: ground-motion measures against closed forms for sine records
 * and a pure baseline drift; the eqsig record's stated PGV and PGD.
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "refdata.h"
#include "vibra/spectra/gm.h"
#include "vibra/io/record_read.h"

#define PI 3.14159265358979323846

static double husid_t(double frac, double W, double tend)
{
    double lo = 0, hi = tend, target = frac * tend / 2;
    for (int i = 0; i < 100; i++) {
        double mid = 0.5 * (lo + hi);
        if (mid / 2 - sin(2 * W * mid) / (4 * W) < target)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* a = A sin Ωt over k whole cycles, no baseline correction:
 * v = A/Ω (1 - cos Ωt): PGV = 2A/Ω; d = A/Ω (t - sin(Ωt)/Ω): PGD = A/Ω · t_end;
 * Ia = π/(2g) A² t_end/2; CAV = 2A t_end/π. The integrals are exact for
 * the piecewise-linear record, which differs from the sine by O(dt²):
 * rtol 1e-4 at 400 samples per cycle. */
Test(gm, sine_closed_forms)
{
    double A = 2.385, f = 1.3, dt = 1 / (400 * f);
    size_t cycles = 12, n = cycles * 400 + 1;
    double *a = malloc(n * sizeof *a), W = 2 * PI * f, tend = cycles / f;
    for (size_t i = 0; i < n; i++)
        a[i] = A * sin(W * i * dt);
    vb_gm_opts o = vb_gm_opts_default();
    o.baseline_order = 0;
    vb_gm g;
    cr_assert_eq(vb_gm_solve(n, dt, a, &o, &g, NULL), VB_OK);
    check_close(g.pga_m_s2, A, 1e-12, 0);
    check_close(g.pgv_m_s, 2 * A / W, 1e-4, 0);
    check_close(g.pgd_m, A / W * tend, 1e-4, 0);
    check_close(g.arias_m_s, PI / (2 * VB_G_STANDARD) * A * A * tend / 2, 1e-4, 0);
    check_close(g.cav_m_s, 2 * A * tend / PI, 1e-4, 0);
    /* Husid curve ∝ t/2 - sin(2Ωt)/(4Ω): its 5 % and 95 % times by bisection. */
    check_close(g.d5_95_s, husid_t(0.95, W, tend) - husid_t(0.05, W, tend), 1e-4, 0);
    /* Tp: the 5 %-damped PSA of a steady sine peaks near its period
     * (resonance at T(1 - 2ζ²)^-1/2, grid spacing 2.7 %): rtol 4 %. */
    check_close(g.predominant_period_s, 1 / f, 4e-2, 0);
    free(a);
}

/* A record that is only a baseline error a = c0 + c1 t: its velocity
 * c0 t + c1 t²/2 is a quadratic without constant, removed exactly. */
Test(gm, quadratic_baseline_removed)
{
    size_t n = 2001;
    double dt = 0.01, *a = malloc(n * sizeof *a), *v = malloc(n * sizeof *v),
           *d = malloc(n * sizeof *d);
    for (size_t i = 0; i < n; i++)
        a[i] = 0.0371 - 0.0113 * i * dt;
    cr_assert_eq(vb_gm_integrate(n, dt, a, 2, v, d, NULL), VB_OK);
    for (size_t i = 0; i < n; i += 50) {
        check_close(v[i], 0, 0, 1e-13);
        check_close(d[i], 0, 0, 1e-12);
    }
    cr_assert_eq(vb_gm_integrate(n, dt, a, 0, v, d, NULL), VB_OK);
    double t = (n - 1) * dt;
    check_close(v[n - 1], 0.0371 * t - 0.0113 * t * t / 2, 1e-12, 0);
    check_close(d[n - 1], 0.0371 * t * t / 2 - 0.0113 * t * t * t / 6, 1e-12, 0);
    cr_assert_eq(vb_gm_integrate(n, dt, a, 4, v, d, NULL), VB_EINVAL);
    free(a);
    free(v);
    free(d);
}

/* eqsig's test_motion_avd.csv carries the velocity and displacement of its
 * record (program not stated): PGV 0.2600 m/s, PGD 0.0728 m. Without a
 * baseline correction our integration must reproduce them to 1 %. */
Test(gm, eqsig_pgv_pgd)
{
    REFDATA_OR_SKIP(path, "eqsig/test_motion_avd.csv");
    vb_record r;
    cr_assert_eq(vb_record_read(path, NULL, &r, NULL), VB_OK);
    vb_gm_opts o = vb_gm_opts_default();
    o.baseline_order = 0;
    vb_gm g;
    cr_assert_eq(vb_gm_solve(r.n, r.dt_s, r.accel_m_s2, &o, &g, NULL), VB_OK);
    check_close(g.pgv_m_s, 0.2600, 1e-2, 0);
    check_close(g.pgd_m, 0.0728, 1e-2, 0);
    vb_record_free(&r);
}

/* Issue 9: the eqsig test record (4684 samples at 0.01 s, m/s²) by the sample-sum
 * rule of PEER, Boore and eqsig. eqsig (eqsig/im.py: Ia = π/(2·9.81)·cumtrapz(a², dt),
 * CAV = cumtrapz(|a|, dt), D5-95 from cumsum(a²)) gives Ia 0.633981 m/s with its
 * g = 9.81, i.e. 0.634197 m/s with g = 9.80665 (the value in refdata SOURCES.md),
 * CAV 8.538724 m/s and D5-95 = 25.66 − 4.67 = 20.99 s (first and last samples
 * strictly inside 5 % and 95 %, so each end is quantised to one dt). The trapezoid
 * differs from the rectangle rule dt·Σ only by half of the end samples (1e-12 here):
 * rtol 1e-6 for Ia and CAV, atol 2 dt for D5-95. The exact integral of the linear
 * interpolant is 0.7 % lower: Σ dt (Δa)²/6. */
Test(gm, issue9_eqsig_record_arias_cav_d595_by_sample_sums)
{
    REFDATA_OR_SKIP(path, "eqsig/test_motion_dt0p01.txt");
    vb_record_opts ro = vb_record_opts_default();
    ro.units = VB_UNITS_M_S2;
    vb_record r;
    cr_assert_eq(vb_record_read(path, &ro, &r, NULL), VB_OK);
    cr_assert_eq(r.n, 4684);
    vb_gm_opts o = vb_gm_opts_default();
    vb_gm g;
    cr_assert_eq(vb_gm_solve(r.n, r.dt_s, r.accel_m_s2, &o, &g, NULL), VB_OK);
    cr_log_info("samples: Ia %.7g m/s (eqsig 0.634197), CAV %.7g, D5-95 %.5g s", g.arias_m_s,
                g.cav_m_s, g.d5_95_s);
    check_close(g.arias_m_s, 0.633981 * 9.81 / VB_G_STANDARD, 1e-6, 0);
    check_close(g.cav_m_s, 8.538724, 1e-6, 0);
    check_close(g.d5_95_s, 20.99, 0, 2 * r.dt_s);
    cr_assert_eq(g.integration, VB_GM_SAMPLES);
    /* the other rule on request: the linear interpolant, lower by Σ dt (Δa)²/6 */
    double bias = 0;
    for (size_t i = 1; i < r.n; i++) {
        double da = r.accel_m_s2[i] - r.accel_m_s2[i - 1];
        bias += r.dt_s * da * da / 6;
    }
    vb_gm gl;
    o.integration = VB_GM_LINEAR;
    cr_assert_eq(vb_gm_solve(r.n, r.dt_s, r.accel_m_s2, &o, &gl, NULL), VB_OK);
    cr_log_info("linear: Ia %.7g m/s, %.3g %% below", gl.arias_m_s,
                100 * (1 - gl.arias_m_s / g.arias_m_s));
    check_close(gl.arias_m_s,
                g.arias_m_s - PI / (2 * VB_G_STANDARD) *
                                  (bias + 0.5 * r.dt_s *
                                              (r.accel_m_s2[0] * r.accel_m_s2[0] +
                                               r.accel_m_s2[r.n - 1] * r.accel_m_s2[r.n - 1])),
                1e-12, 0);
    o.integration = (vb_gm_integration)7;
    cr_assert_eq(vb_gm_solve(r.n, r.dt_s, r.accel_m_s2, &o, &gl, NULL), VB_EINVAL);
    vb_record_free(&r);
}
