/*
 * sdof.c: closed-form quantities of the SDOF oscillator (see vibra/sdof.h).
 *
 * Each group of quantities has its own short function; the formulas are the
 * ones listed in the header. Friction and hysteretic damping enter the forced
 * response as equivalent viscous dampers (energy per cycle matched). ζ within 4 ε of 1 counts as
 * critical damping, so c = 2√(km) entered by hand is classified as a person expects.
 */
#include "base/enum_internal.h"
#include "vibra/response/sdof.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "base/util_internal.h"

vb_sdof_params vb_sdof_params_default(void)
{
    vb_sdof_params p;
    memset(&p, 0, sizeof p);
    p.m_kg = 1.0;
    p.k_n_m = 1.0;
    p.g_m_s2 = VB_STANDARD_GRAVITY;
    return p;
}

static const vb_enum_entry damping_class_names[] = {{"undamped", VB_UNDAMPED},
                                                     {"underdamped", VB_UNDERDAMPED},
                                                     {"critically damped", VB_CRITICALLY_DAMPED},
                                                     {"overdamped", VB_OVERDAMPED}};

const char *vb_damping_class_name(vb_damping_class c)
{
    return vb_enum_name(damping_class_names, VB_ENUM_COUNT(damping_class_names), (int)c,
                        "unknown");
}

static int check_params(const vb_sdof_params *p, vb_error *err)
{
    if (!(isfinite(p->m_kg) && p->m_kg > 0))
        return vb_error_set(err, VB_EINVAL, "m must be finite and > 0 (kg)");
    if (!(isfinite(p->k_n_m) && p->k_n_m > 0))
        return vb_error_set(err, VB_EINVAL, "k must be finite and > 0 (N/m)");
    if (p->zeta_given && !(isfinite(p->zeta) && p->zeta >= 0))
        return vb_error_set(err, VB_EINVAL, "zeta must be finite and >= 0");
    if (!p->zeta_given && !(isfinite(p->c_ns_m) && p->c_ns_m >= 0))
        return vb_error_set(err, VB_EINVAL, "c must be finite and >= 0 (N·s/m)");
    if (p->ic_given && !(isfinite(p->x0_m) && isfinite(p->v0_m_s)))
        return vb_error_set(err, VB_EINVAL, "x0 and v0 must be finite");
    if (p->force_given && !(isfinite(p->F0_n) && isfinite(p->freq_hz) && p->freq_hz >= 0))
        return vb_error_set(err, VB_EINVAL, "F0 must be finite and freq_hz finite and >= 0");
    if (!(isfinite(p->me_kg_m) && isfinite(p->Y_m) && isfinite(p->g_m_s2)))
        return vb_error_set(err, VB_EINVAL, "me, Y and g must be finite");
    if (!(isfinite(p->friction_n) && p->friction_n >= 0))
        return vb_error_set(err, VB_EINVAL, "the friction force must be finite and >= 0 (N)");
    if (!(isfinite(p->loss_factor) && p->loss_factor >= 0))
        return vb_error_set(err, VB_EINVAL, "the loss factor must be finite and >= 0");
    return VB_OK;
}

static vb_damping_class classify(double zeta)
{
    if (zeta == 0) return VB_UNDAMPED;
    if (fabs(zeta - 1.0) <= 4 * DBL_EPSILON) return VB_CRITICALLY_DAMPED;
    return zeta < 1 ? VB_UNDERDAMPED : VB_OVERDAMPED;
}

static void natural(const vb_sdof_params *p, vb_sdof_result *r)
{
    r->m_kg = p->m_kg;
    r->k_n_m = p->k_n_m;
    r->friction_n = p->friction_n;
    r->loss_factor = p->loss_factor;
    r->omega_n_rad_s = sqrt(p->k_n_m / p->m_kg);
    r->f_n_hz = r->omega_n_rad_s / VB_TWO_PI;
    r->period_s = 1.0 / r->f_n_hz;
    r->c_critical_ns_m = 2.0 * sqrt(p->k_n_m * p->m_kg);
    r->zeta = p->zeta_given ? p->zeta : p->c_ns_m / r->c_critical_ns_m;
    r->c_ns_m = p->zeta_given ? p->zeta * r->c_critical_ns_m : p->c_ns_m;
    r->damping_class = classify(r->zeta);
    r->static_deflection_m = p->m_kg * p->g_m_s2 / p->k_n_m;
}

static void damped(vb_sdof_result *r)
{
    double z = r->zeta, wn = r->omega_n_rad_s;
    int oscillates = r->damping_class == VB_UNDAMPED || r->damping_class == VB_UNDERDAMPED;
    r->omega_d_rad_s = oscillates ? wn * sqrt(1.0 - z * z) : NAN;
    r->f_d_hz = r->omega_d_rad_s / VB_TWO_PI;
    r->period_d_s = 1.0 / r->f_d_hz;
    r->log_decrement = oscillates ? VB_TWO_PI * z / sqrt(1.0 - z * z) : NAN;
    r->q_factor = z > 0 ? 1.0 / (2.0 * z) : INFINITY;
    r->half_power_bandwidth_rad_s = 2.0 * z * wn; /* velocity response: exact */
    r->half_power_bandwidth_hz = r->half_power_bandwidth_rad_s / VB_TWO_PI;
    double a = 1.0 - 2.0 * z * z, b = z < 1 ? 2.0 * z * sqrt(1.0 - z * z) : NAN;
    r->half_power_bandwidth_x_rad_s = a - b > 0 ? wn * (sqrt(a + b) - sqrt(a - b)) : NAN;
    r->half_power_bandwidth_x_hz = r->half_power_bandwidth_x_rad_s / VB_TWO_PI;
    double s = 1.0 - 2.0 * z * z; /* at ζ = 1/√2 the peak reaches ω = 0: none */
    r->omega_res_displacement_rad_s = s > 4 * DBL_EPSILON ? wn * sqrt(s) : NAN;
    r->omega_res_velocity_rad_s = wn;
    r->omega_res_acceleration_rad_s = s > 4 * DBL_EPSILON ? wn / sqrt(s) : NAN;
}

/* x = C1 e^{s1 t} + C2 e^{s2 t} (ζ > 1) or (C1 + C2 t) e^{s t} (ζ = 1). */
static void free_nonoscillatory(const vb_sdof_params *p, vb_sdof_result *r)
{
    double wn = r->omega_n_rad_s, z = r->zeta, x0 = p->x0_m, v0 = p->v0_m_s;
    r->free_c1_m = x0;
    if (r->damping_class == VB_CRITICALLY_DAMPED) {
        r->free_s1_1_s = -wn;
        r->free_c2_m_s = v0 + wn * x0;
        return;
    }
    double q = wn * sqrt(z * z - 1.0), s1 = -z * wn + q, s2 = -z * wn - q;
    r->free_s1_1_s = s1, r->free_s2_1_s = s2;
    r->free_c1_m = (v0 - s2 * x0) / (s1 - s2);
    r->free_c2_m = (s1 * x0 - v0) / (s1 - s2);
}

static void free_response(const vb_sdof_params *p, vb_sdof_result *r)
{
    r->free_amplitude_m = r->free_phase_rad = NAN;
    r->free_c1_m = r->free_c2_m = r->free_c2_m_s = r->free_s1_1_s = r->free_s2_1_s = NAN;
    r->has_free = p->ic_given;
    if (!r->has_free) return;
    if (isnan(r->omega_d_rad_s)) {
        free_nonoscillatory(p, r);
        return;
    }
    double wd = r->omega_d_rad_s, b = p->v0_m_s + r->zeta * r->omega_n_rad_s * p->x0_m;
    r->free_amplitude_m = hypot(p->x0_m, b / wd);
    r->free_phase_rad = atan2(p->x0_m * wd, b);
}

void vb_sdof_free_eval(const vb_sdof_result *r, double t, double *x, double *v)
{
    *x = *v = NAN;
    if (!r->has_free) return;
    if (!isnan(r->free_amplitude_m)) {
        double a = r->zeta * r->omega_n_rad_s, wd = r->omega_d_rad_s, ph = r->free_phase_rad;
        double e = r->free_amplitude_m * exp(-a * t);
        *x = e * sin(wd * t + ph);
        *v = e * (wd * cos(wd * t + ph) - a * sin(wd * t + ph));
    } else if (r->damping_class == VB_CRITICALLY_DAMPED) {
        double s = r->free_s1_1_s, e = exp(s * t);
        *x = (r->free_c1_m + r->free_c2_m_s * t) * e;
        *v = r->free_c2_m_s * e + s * *x;
    } else {
        double e1 = r->free_c1_m * exp(r->free_s1_1_s * t),
               e2 = r->free_c2_m * exp(r->free_s2_1_s * t);
        *x = e1 + e2;
        *v = r->free_s1_1_s * e1 + r->free_s2_1_s * e2;
    }
}

/* Steady amplitude under F0 with the damping force d X (d = cΩ + ηk, N/m) and
 * Coulomb friction F_f by equivalent linearisation:
 * F0² = X²(k − mΩ²)² + (d X + 4F_f/π)². NaN when F0 <= 4F_f/π (the mass sticks),
 * +inf when nothing limits it (undamped resonance). */
static double steady_amplitude(double F0, double kd, double d, double Ff)
{
    double f = 4.0 * Ff / VB_PI, A = kd * kd + d * d, B = d * f, C = f * f - F0 * F0;
    if (!(C < 0)) return NAN;
    if (A == 0) return INFINITY;
    return (-B + sqrt(B * B - A * C)) / A;
}

/* 1 at undamped resonance: no damping of any kind and r² = 1 to rounding. */
static int undamped_resonance(const vb_sdof_params *p, const vb_sdof_result *r, double rr)
{
    return r->c_ns_m == 0 && p->loss_factor == 0 && fabs(1.0 - rr * rr) <= 8 * DBL_EPSILON;
}

/* The response to F0 sin Ωt: X, lag, magnification, transmissibility, energy and the
 * equivalent dampings (with friction and hysteresis by equivalent viscous damping). */
static void force_response(const vb_sdof_params *p, vb_sdof_result *r, double rr)
{
    double W = rr * r->omega_n_rad_s, k = p->k_n_m, kd = k * (1.0 - rr * rr);
    double d = r->c_ns_m * W + p->loss_factor * k, F0 = fabs(p->F0_n);
    int res = undamped_resonance(p, r, rr);
    double X = F0 == 0 ? 0 : steady_amplitude(F0, res ? 0 : kd, d, p->friction_n);
    int moving = X > 0 && !isnan(X);
    double df = p->friction_n > 0 && moving ? 4.0 * p->friction_n / (VB_PI * X) : 0; /* c_eq,f Ω */
    r->c_eq_friction_ns_m = p->friction_n > 0 && moving && W > 0 ? df / W : NAN;
    r->c_eq_hysteretic_ns_m = p->loss_factor > 0 ? p->loss_factor * k / W : NAN;
    r->steady_amplitude_m = X;
    r->magnification_factor = F0 > 0 ? X * k / F0 : res ? INFINITY : 1.0 / hypot(kd, d) * k;
    r->phase_lag_rad = res || isnan(X) ? NAN : atan2(d + df, kd); /* undefined, or stuck */
    r->force_transmissibility = r->magnification_factor * hypot(1.0, (d + df) / k);
    r->transmitted_force_n = F0 * r->force_transmissibility;
    r->energy_per_cycle_j = VB_PI * (d + df) * X * X;
    if (X == 0 || isinf(X)) r->energy_per_cycle_j = X == 0 ? 0 : INFINITY;
}

static void forced(const vb_sdof_params *p, vb_sdof_result *r)
{
    r->has_forced = p->force_given;
    if (!r->has_forced) return;
    double rr = VB_TWO_PI * p->freq_hz / r->omega_n_rad_s;
    double tz = 2.0 * r->zeta * rr + p->loss_factor; /* viscous and hysteretic */
    double D = hypot(1.0 - rr * rr, tz), T = hypot(1.0, tz) / D;
    r->freq_ratio = rr;
    force_response(p, r, rr);
    /* unbalance and base excitation: the linear system (friction left out) */
    r->unbalance_ratio = rr * rr / D;
    r->unbalance_amplitude_m = p->me_kg_m != 0 ? fabs(p->me_kg_m) / p->m_kg * rr * rr / D : NAN;
    r->base_transmissibility = T;
    r->base_relative_ratio = rr * rr / D;
    r->base_amplitude_m = p->Y_m != 0 ? fabs(p->Y_m) * T : NAN;
}

int vb_sdof_solve(const vb_sdof_params *p, vb_sdof_result *res, vb_error *err)
{
    memset(res, 0, sizeof *res);
    int s = check_params(p, err);
    if (s) return s;
    natural(p, res);
    damped(res);
    free_response(p, res);
    forced(p, res);
    return VB_OK;
}
