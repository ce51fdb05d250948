/*
 * test_sdof.c: vb_sdof_solve against independent evaluations.
 *
 * Steady-state quantities are checked against complex arithmetic on the
 * dynamic stiffness k − mΩ² + icΩ (not the real formulas the code uses);
 * resonance frequencies against a golden-section search for the peak of
 * |X|, |V| and |A|; the free-response amplitude and phase against x(0) and
 * x'(0) of A e^{−ζωt} sin(ωd t + φ); the log decrement against the ratio of
 * displacements one damped period apart.
 */
#include <complex.h>
#include <math.h>

#include "check.h"
#include "base/util_internal.h"
#include "vibra/response/sdof.h"

static vb_sdof_result solve(double m, double k, double zeta)
{
    vb_sdof_params p = vb_sdof_params_default();
    p.m_kg = m;
    p.k_n_m = k;
    p.zeta_given = 1;
    p.zeta = zeta;
    vb_sdof_result r;
    cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
    return r;
}

/* |H(ω)|·ω^power for H = 1/(k − mω² + icω). */
static double mag(double m, double k, double c, double w, int power)
{
    double complex H = 1.0 / (k - m * w * w + I * c * w);
    return cabs(H) * pow(w, power);
}

/* Maximiser of mag() on [a, b] by golden section (unimodal there). */
static double peak(double m, double k, double c, int power, double a, double b)
{
    const double g = (sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 200; it++) {
        double x1 = b - g * (b - a), x2 = a + g * (b - a);
        if (mag(m, k, c, x1, power) > mag(m, k, c, x2, power))
            b = x2;
        else
            a = x1;
    }
    return (a + b) / 2;
}

Test(sdof, issue_example_free_response)
{
    /* m = 5, k = 20, v0 = 0.02: x = 0.01 sin 2t. */
    vb_sdof_params p = vb_sdof_params_default();
    p.m_kg = 5, p.k_n_m = 20, p.ic_given = 1, p.x0_m = 0, p.v0_m_s = 0.02;
    vb_sdof_result r;
    cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
    check_close(r.omega_n_rad_s, 2.0, 1e-15, 0);
    check_close(r.f_n_hz, 1.0 / VB_PI, 1e-15, 0);
    check_close(r.period_s, VB_PI, 1e-15, 0);
    check_close(r.c_critical_ns_m, 20.0, 1e-15, 0);
    check_close(r.free_amplitude_m, 0.01, 1e-15, 0);
    check_close(r.free_phase_rad, 0.0, 0, 1e-15);
    cr_assert_eq(r.damping_class, VB_UNDAMPED);
    cr_assert(isinf(r.q_factor));
    check_close(r.static_deflection_m, 5 * 9.80665 / 20, 1e-15, 0);
}

Test(sdof, free_amplitude_phase_reproduce_initial_conditions)
{
    double m = 2.385, k = 713.2, zeta = 0.137, x0 = -0.0123, v0 = 0.451;
    vb_sdof_params p = vb_sdof_params_default();
    p.m_kg = m, p.k_n_m = k, p.zeta_given = 1, p.zeta = zeta;
    p.ic_given = 1, p.x0_m = x0, p.v0_m_s = v0;
    vb_sdof_result r;
    cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
    double A = r.free_amplitude_m, ph = r.free_phase_rad, wd = r.omega_d_rad_s;
    double s = zeta * r.omega_n_rad_s;
    check_close(A * sin(ph), x0, 1e-14, 0);
    check_close(A * (wd * cos(ph) - s * sin(ph)), v0, 1e-14, 0);
    /* log decrement: ln x(t)/x(t + Td) of the envelope-carrying response */
    check_close(r.log_decrement, s * 2 * VB_PI / wd, 1e-14, 0);
    check_close(r.period_d_s, 2 * VB_PI / wd, 1e-15, 0);
    check_close(r.q_factor, 1 / (2 * zeta), 1e-15, 0);
    check_close(r.half_power_bandwidth_rad_s, 2 * zeta * r.omega_n_rad_s, 1e-15, 0);
}

Test(sdof, resonances_match_numerical_peaks)
{
    double m = 3.1, k = 4.7e4;
    double zetas[] = {0.01, 0.1, 0.3, 0.6};
    for (int i = 0; i < 4; i++) {
        vb_sdof_result r = solve(m, k, zetas[i]);
        double wn = r.omega_n_rad_s, c = r.c_ns_m;
        check_close(r.omega_res_displacement_rad_s, peak(m, k, c, 0, 1e-3 * wn, 1.5 * wn), 1e-7, 0);
        check_close(r.omega_res_velocity_rad_s, peak(m, k, c, 1, 1e-3 * wn, 3 * wn), 1e-7, 0);
        check_close(r.omega_res_acceleration_rad_s, peak(m, k, c, 2, 0.5 * wn, 20 * wn), 1e-7, 0);
        cr_assert_eq(r.damping_class, VB_UNDERDAMPED);
    }
}

Test(sdof, no_displacement_or_acceleration_resonance_above_one_over_sqrt2)
{
    double zetas[] = {1 / sqrt(2.0), 0.8, 1.0, 2.0};
    for (int i = 0; i < 4; i++) {
        vb_sdof_result r = solve(5, 10, zetas[i]);
        cr_assert(isnan(r.omega_res_displacement_rad_s));
        cr_assert(isnan(r.omega_res_acceleration_rad_s));
        check_close(r.omega_res_velocity_rad_s, sqrt(2.0), 1e-15, 0);
        /* |X| decreases from ω = 0: no interior maximum */
        double c = r.c_ns_m;
        cr_assert(mag(5, 10, c, 1e-3, 0) > mag(5, 10, c, 0.5, 0));
    }
    vb_sdof_result c1 = solve(5, 10, 1.0), c2 = solve(5, 10, 2.0), c0 = solve(5, 10, 0.8);
    cr_assert_eq(c1.damping_class, VB_CRITICALLY_DAMPED);
    cr_assert_eq(c2.damping_class, VB_OVERDAMPED);
    cr_assert_eq(c0.damping_class, VB_UNDERDAMPED);
    cr_assert(isnan(c2.omega_d_rad_s) && isnan(c2.log_decrement) && isnan(c1.omega_d_rad_s));
}

Test(sdof, critical_damping_from_c)
{
    vb_sdof_params p = vb_sdof_params_default();
    p.m_kg = 5, p.k_n_m = 10, p.c_ns_m = 2 * sqrt(50.0);
    vb_sdof_result r;
    cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
    cr_assert_eq(r.damping_class, VB_CRITICALLY_DAMPED);
}

Test(sdof, forced_quantities_match_complex_arithmetic)
{
    double m = 1.7, k = 2.9e3, zeta = 0.043, F0 = 12.5, f = 5.3, me = 3.2e-3, Y = 1.1e-3;
    vb_sdof_params p = vb_sdof_params_default();
    p.m_kg = m, p.k_n_m = k, p.zeta_given = 1, p.zeta = zeta;
    p.force_given = 1, p.F0_n = F0, p.freq_hz = f, p.me_kg_m = me, p.Y_m = Y;
    vb_sdof_result r;
    cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
    double w = 2 * VB_PI * f, c = r.c_ns_m;
    double complex Z = k - m * w * w + I * c * w, X = F0 / Z;
    check_close(r.steady_amplitude_m, cabs(X), 1e-13, 0);
    check_close(r.phase_lag_rad, -carg(X), 1e-13, 0);
    check_close(r.magnification_factor, cabs(X) * k / F0, 1e-13, 0);
    check_close(r.force_transmissibility, cabs((k + I * c * w) * X) / F0, 1e-13, 0);
    check_close(r.unbalance_amplitude_m, cabs(me * w * w / Z), 1e-13, 0);
    check_close(r.base_amplitude_m, cabs((k + I * c * w) * Y / Z), 1e-13, 0);
    check_close(r.base_relative_ratio, cabs(m * w * w / Z), 1e-13, 0);
    check_close(r.base_transmissibility, cabs((k + I * c * w) / Z), 1e-13, 0);
    check_close(r.transmitted_force_n, cabs((k + I * c * w) * X), 1e-13, 0);
    check_close(r.unbalance_ratio, cabs(m * w * w / Z), 1e-13, 0); /* m X/(me) */
    check_close(r.freq_ratio, w / sqrt(k / m), 1e-15, 0);
    check_close(r.half_power_bandwidth_hz, 2 * zeta * sqrt(k / m) / (2 * VB_PI), 1e-15, 0);
    check_close(r.f_d_hz, sqrt(k / m) * sqrt(1 - zeta * zeta) / (2 * VB_PI), 1e-15, 0);
}

Test(sdof, transmissibility_is_one_at_sqrt2)
{
    double zetas[] = {0, 0.01, 0.2, 0.7, 1.5};
    for (int i = 0; i < 5; i++) {
        vb_sdof_params p = vb_sdof_params_default();
        p.m_kg = 2, p.k_n_m = 800, p.zeta_given = 1, p.zeta = zetas[i];
        p.force_given = 1, p.F0_n = 1, p.freq_hz = sqrt(2.0) * 20 / (2 * VB_PI);
        vb_sdof_result r;
        cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
        check_close(r.force_transmissibility, 1.0, 1e-14, 0);
    }
}

Test(sdof, undamped_resonance_is_infinite)
{
    vb_sdof_params p = vb_sdof_params_default();
    p.m_kg = 1, p.k_n_m = 4 * VB_PI * VB_PI, p.force_given = 1, p.F0_n = 1, p.freq_hz = 1;
    vb_sdof_result r;
    cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
    cr_assert(r.steady_amplitude_m > 1e12 / p.k_n_m, "X = %g", r.steady_amplitude_m);
    p.freq_hz = 0.99;
    cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
    check_close(r.phase_lag_rad, 0, 0, 0);
    p.freq_hz = 1.01;
    cr_assert_eq(vb_sdof_solve(&p, &r, NULL), VB_OK);
    check_close(r.phase_lag_rad, VB_PI, 1e-15, 0);
}

Test(sdof, bad_parameters)
{
    vb_error e;
    vb_sdof_result r;
    vb_sdof_params p = vb_sdof_params_default();
    p.m_kg = 0;
    cr_assert_eq(vb_sdof_solve(&p, &r, &e), VB_EINVAL);
    cr_assert(strstr(e.message, "m must") != NULL);
    p = vb_sdof_params_default();
    p.k_n_m = -1;
    cr_assert_eq(vb_sdof_solve(&p, &r, &e), VB_EINVAL);
    p = vb_sdof_params_default();
    p.zeta_given = 1, p.zeta = -0.1;
    cr_assert_eq(vb_sdof_solve(&p, &r, &e), VB_EINVAL);
    p = vb_sdof_params_default();
    p.force_given = 1, p.F0_n = 1, p.freq_hz = -2;
    cr_assert_eq(vb_sdof_solve(&p, &r, &e), VB_EINVAL);
    p = vb_sdof_params_default();
    p.m_kg = NAN;
    cr_assert_eq(vb_sdof_solve(&p, &r, &e), VB_EINVAL);
}
