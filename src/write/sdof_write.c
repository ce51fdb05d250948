/*
 * sdof_write.c: the SDOF calculator's output. One table of (key, value, unit,
 * description) rows drives both formats, so the table and the JSON cannot
 * disagree.
 */
#include <math.h>
#include <stddef.h>

#include "base/util_internal.h"
#include "vibra/write/json.h"
#include "vibra/write/response_write.h"

typedef struct row {
    const char *key;   /* JSON key, with the unit */
    size_t offset;     /* of the double in vb_sdof_result */
    const char *unit;  /* for the table */
    const char *label; /* for the table */
    int group;         /* when shown: see shown() */
    const char *nan;   /* table text for NaN (NULL: "none") */
} row;

enum { ALWAYS, FREE_OSC, FREE_CRIT, FREE_OVER, FORCED, FRICTION, HYSTERETIC };

#define F(field) offsetof(vb_sdof_result, field)
static const row rows[] = {
    {"m_kg", F(m_kg), "kg", "mass", ALWAYS, NULL},
    {"k_n_m", F(k_n_m), "N/m", "stiffness", ALWAYS, NULL},
    {"c_ns_m", F(c_ns_m), "N*s/m", "damping coefficient", ALWAYS, NULL},
    {"omega_n_rad_s", F(omega_n_rad_s), "rad/s", "natural frequency", ALWAYS, NULL},
    {"f_n_hz", F(f_n_hz), "Hz", "natural frequency", ALWAYS, NULL},
    {"period_s", F(period_s), "s", "natural period", ALWAYS, NULL},
    {"c_critical_ns_m", F(c_critical_ns_m), "N*s/m", "critical damping 2*sqrt(k*m)", ALWAYS, NULL},
    {"zeta", F(zeta), "", "damping ratio", ALWAYS, NULL},
    {"omega_d_rad_s", F(omega_d_rad_s), "rad/s", "damped natural frequency", ALWAYS, NULL},
    {"f_d_hz", F(f_d_hz), "Hz", "damped natural frequency", ALWAYS, NULL},
    {"period_d_s", F(period_d_s), "s", "damped period", ALWAYS, NULL},
    {"log_decrement", F(log_decrement), "", "logarithmic decrement", ALWAYS, NULL},
    {"q_factor", F(q_factor), "", "Q = 1/(2 zeta), velocity resp.", ALWAYS, NULL},
    {"half_power_bandwidth_rad_s", F(half_power_bandwidth_rad_s), "rad/s",
     "half-power bw, velocity", ALWAYS, NULL},
    {"half_power_bandwidth_hz", F(half_power_bandwidth_hz), "Hz", "half-power bw, velocity", ALWAYS,
     NULL},
    {"half_power_bandwidth_x_rad_s", F(half_power_bandwidth_x_rad_s), "rad/s",
     "half-power bw, displacement", ALWAYS, NULL},
    {"half_power_bandwidth_x_hz", F(half_power_bandwidth_x_hz), "Hz", "half-power bw, displacement",
     ALWAYS, NULL},
    {"static_deflection_m", F(static_deflection_m), "m", "static deflection m*g/k", ALWAYS, NULL},
    {"omega_res_displacement_rad_s", F(omega_res_displacement_rad_s), "rad/s",
     "displacement resonance", ALWAYS, NULL},
    {"omega_res_velocity_rad_s", F(omega_res_velocity_rad_s), "rad/s", "velocity resonance", ALWAYS,
     NULL},
    {"omega_res_acceleration_rad_s", F(omega_res_acceleration_rad_s), "rad/s",
     "acceleration resonance", ALWAYS, NULL},
    {"free_amplitude_m", F(free_amplitude_m), "m", "free-response amplitude A", FREE_OSC, NULL},
    {"free_phase_rad", F(free_phase_rad), "rad", "free-response phase phi", FREE_OSC, NULL},
    {"free_c1_m", F(free_c1_m), "m", "free response C1", FREE_CRIT, NULL},
    {"free_c2_m_s", F(free_c2_m_s), "m/s", "free response C2", FREE_CRIT, NULL},
    {"free_s1_1_s", F(free_s1_1_s), "1/s", "free response exponent s", FREE_CRIT, NULL},
    {"free_c1_m", F(free_c1_m), "m", "free response C1", FREE_OVER, NULL},
    {"free_c2_m", F(free_c2_m), "m", "free response C2", FREE_OVER, NULL},
    {"free_s1_1_s", F(free_s1_1_s), "1/s", "free response exponent s1", FREE_OVER, NULL},
    {"free_s2_1_s", F(free_s2_1_s), "1/s", "free response exponent s2", FREE_OVER, NULL},
    {"freq_ratio", F(freq_ratio), "", "frequency ratio r = w/wn", FORCED, NULL},
    {"steady_amplitude_m", F(steady_amplitude_m), "m", "steady-state amplitude", FORCED,
     "none (sticks)"},
    {"phase_lag_rad", F(phase_lag_rad), "rad", "phase lag", FORCED, "undefined"},
    {"magnification_factor", F(magnification_factor), "", "magnification factor", FORCED, NULL},
    {"force_transmissibility", F(force_transmissibility), "", "force transmissibility", FORCED,
     NULL},
    {"transmitted_force_n", F(transmitted_force_n), "N", "force transmitted to ground", FORCED,
     NULL},
    {"energy_per_cycle_j", F(energy_per_cycle_j), "J", "energy dissipated per cycle", FORCED, NULL},
    {"unbalance_ratio", F(unbalance_ratio), "", "unbalance m*X/(me)", FORCED, NULL},
    {"unbalance_amplitude_m", F(unbalance_amplitude_m), "m", "unbalance amplitude", FORCED, NULL},
    {"base_transmissibility", F(base_transmissibility), "", "base excitation X/Y", FORCED, NULL},
    {"base_relative_ratio", F(base_relative_ratio), "", "base excitation relative Z/Y", FORCED,
     NULL},
    {"base_amplitude_m", F(base_amplitude_m), "m", "base excitation amplitude", FORCED, NULL},
    {"friction_n", F(friction_n), "N", "Coulomb friction force", FRICTION, NULL},
    {"c_eq_friction_ns_m", F(c_eq_friction_ns_m), "N*s/m", "c_eq of friction 4F/(pi w X)", FRICTION,
     NULL},
    {"loss_factor", F(loss_factor), "", "hysteretic loss factor eta", HYSTERETIC, NULL},
    {"c_eq_hysteretic_ns_m", F(c_eq_hysteretic_ns_m), "N*s/m", "c_eq of hysteresis eta*k/w",
     HYSTERETIC, NULL},
};
#undef F
#define N_ROWS (sizeof rows / sizeof rows[0])

static double value(const vb_sdof_result *r, const row *w)
{
    return *(const double *)((const char *)r + w->offset);
}

static int shown(const vb_sdof_result *r, const row *w)
{
    int osc = r->has_free && !isnan(r->free_amplitude_m);
    switch (w->group) {
    case FREE_OSC:
        return osc;
    case FREE_CRIT:
        return r->has_free && !osc && r->damping_class == VB_CRITICALLY_DAMPED;
    case FREE_OVER:
        return r->has_free && !osc && r->damping_class == VB_OVERDAMPED;
    case FORCED:
        return r->has_forced;
    case FRICTION:
        return r->has_forced && r->friction_n > 0;
    case HYSTERETIC:
        return r->has_forced && r->loss_factor > 0;
    default:
        return 1;
    }
}

/* The closed form of the free response, in words. */
static const char *free_form(const vb_sdof_result *r)
{
    if (!r->has_free) return NULL;
    if (!isnan(r->free_amplitude_m)) return "x = A exp(-zeta wn t) sin(wd t + phi)";
    if (r->damping_class == VB_CRITICALLY_DAMPED) return "x = (C1 + C2 t) exp(s t)";
    return "x = C1 exp(s1 t) + C2 exp(s2 t)";
}

int vb_sdof_write_table(FILE *out, const vb_sdof_result *r)
{
    fprintf(out, "%-30s %-20s %-6s %s\n", "quantity", "value", "unit", "key");
    fprintf(out, "%-30s %-20s %-6s %s\n", "damping class", vb_damping_class_name(r->damping_class),
            "", "damping_class");
    if (free_form(r)) fprintf(out, "%-30s %s\n", "free response", free_form(r));
    for (size_t i = 0; i < N_ROWS; i++) {
        if (!shown(r, &rows[i])) continue;
        double v = value(r, &rows[i]);
        char buf[32];
        if (isnan(v))
            snprintf(buf, sizeof buf, "%s", rows[i].nan ? rows[i].nan : "none");
        else if (isinf(v))
            snprintf(buf, sizeof buf, "%sinfinite", v < 0 ? "-" : "");
        else
            snprintf(buf, sizeof buf, "%.10g", v);
        fprintf(out, "%-30s %-20s %-6s %s\n", rows[i].label, buf, rows[i].unit, rows[i].key);
    }
    return ferror(out) ? VB_EIO : VB_OK;
}

int vb_sdof_write_json(FILE *out, const vb_sdof_result *r)
{
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "damping_class", vb_damping_class_name(r->damping_class));
    if (free_form(r)) vb_json_string(&j, "free_response", free_form(r));
    for (size_t i = 0; i < N_ROWS; i++)
        if (shown(r, &rows[i])) {
            /* closed forms: NaN is "none", ±Inf "infinite" (the table says which) */
            double v = value(r, &rows[i]);
            if (isfinite(v))
                vb_json_number(&j, rows[i].key, v);
            else
                vb_json_null(&j, rows[i].key);
        }
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}
