/*
 * sdof.c: closed-form quantities of the SDOF oscillator (see vibra/sdof.h).
 *
 * Each group of quantities has its own short function; the formulas are the
 * ones listed in the header. ζ within 4 ε of 1 counts as critical damping, so
 * c = 2√(km) entered by hand is classified as a person expects.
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
    r->half_power_bandwidth_rad_s = 2.0 * z * wn;
    r->half_power_bandwidth_hz = r->half_power_bandwidth_rad_s / VB_TWO_PI;
    double s = 1.0 - 2.0 * z * z; /* at ζ = 1/√2 the peak reaches ω = 0: none */
    r->omega_res_displacement_rad_s = s > 4 * DBL_EPSILON ? wn * sqrt(s) : NAN;
    r->omega_res_velocity_rad_s = wn;
    r->omega_res_acceleration_rad_s = s > 4 * DBL_EPSILON ? wn / sqrt(s) : NAN;
}

static void free_response(const vb_sdof_params *p, vb_sdof_result *r)
{
    r->free_amplitude_m = r->free_phase_rad = NAN;
    r->has_free = p->ic_given && !isnan(r->omega_d_rad_s);
    if (!r->has_free) return;
    double wd = r->omega_d_rad_s, b = p->v0_m_s + r->zeta * r->omega_n_rad_s * p->x0_m;
    r->free_amplitude_m = hypot(p->x0_m, b / wd);
    r->free_phase_rad = atan2(p->x0_m * wd, b);
}

static void forced(const vb_sdof_params *p, vb_sdof_result *r)
{
    r->has_forced = p->force_given;
    if (!r->has_forced) return;
    double rr = VB_TWO_PI * p->freq_hz / r->omega_n_rad_s, tz = 2.0 * r->zeta * rr;
    double D = hypot(1.0 - rr * rr, tz), T = hypot(1.0, tz) / D;
    r->freq_ratio = rr;
    r->magnification_factor = 1.0 / D;
    r->steady_amplitude_m = fabs(p->F0_n) / p->k_n_m / D;
    r->phase_lag_rad = atan2(tz, 1.0 - rr * rr);
    r->force_transmissibility = T;
    r->transmitted_force_n = fabs(p->F0_n) * T;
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
