/*
 * sdof_write.c: the SDOF calculator's output. One table of (key, value, unit,
 * description) rows drives both formats, so the table and the JSON cannot
 * disagree.
 */
#include <math.h>
#include <stddef.h>

#include "base/util_impl.h"
#include "vibra/write/json.h"
#include "vibra/write/sdof_io.h"

typedef struct row {
    const char *key;   /* JSON key, with the unit */
    size_t offset;     /* of the double in vb_sdof_result */
    const char *unit;  /* for the table */
    const char *label; /* for the table */
    int group;         /* 0 always, 1 free response, 2 forced */
} row;

#define F(field) offsetof(vb_sdof_result, field)
static const row rows[] = {
    {"m_kg", F(m_kg), "kg", "mass", 0},
    {"k_n_m", F(k_n_m), "N/m", "stiffness", 0},
    {"c_ns_m", F(c_ns_m), "N*s/m", "damping coefficient", 0},
    {"omega_n_rad_s", F(omega_n_rad_s), "rad/s", "natural frequency", 0},
    {"f_n_hz", F(f_n_hz), "Hz", "natural frequency", 0},
    {"period_s", F(period_s), "s", "natural period", 0},
    {"c_critical_ns_m", F(c_critical_ns_m), "N*s/m", "critical damping 2*sqrt(k*m)", 0},
    {"zeta", F(zeta), "", "damping ratio", 0},
    {"omega_d_rad_s", F(omega_d_rad_s), "rad/s", "damped natural frequency", 0},
    {"f_d_hz", F(f_d_hz), "Hz", "damped natural frequency", 0},
    {"period_d_s", F(period_d_s), "s", "damped period", 0},
    {"log_decrement", F(log_decrement), "", "logarithmic decrement", 0},
    {"q_factor", F(q_factor), "", "quality factor 1/(2 zeta)", 0},
    {"half_power_bandwidth_rad_s", F(half_power_bandwidth_rad_s), "rad/s", "half-power bandwidth",
     0},
    {"half_power_bandwidth_hz", F(half_power_bandwidth_hz), "Hz", "half-power bandwidth", 0},
    {"static_deflection_m", F(static_deflection_m), "m", "static deflection m*g/k", 0},
    {"omega_res_displacement_rad_s", F(omega_res_displacement_rad_s), "rad/s",
     "displacement resonance", 0},
    {"omega_res_velocity_rad_s", F(omega_res_velocity_rad_s), "rad/s", "velocity resonance", 0},
    {"omega_res_acceleration_rad_s", F(omega_res_acceleration_rad_s), "rad/s",
     "acceleration resonance", 0},
    {"free_amplitude_m", F(free_amplitude_m), "m", "free-response amplitude", 1},
    {"free_phase_rad", F(free_phase_rad), "rad", "free-response phase", 1},
    {"freq_ratio", F(freq_ratio), "", "frequency ratio r = w/wn", 2},
    {"steady_amplitude_m", F(steady_amplitude_m), "m", "steady-state amplitude", 2},
    {"phase_lag_rad", F(phase_lag_rad), "rad", "phase lag", 2},
    {"magnification_factor", F(magnification_factor), "", "magnification factor", 2},
    {"force_transmissibility", F(force_transmissibility), "", "force transmissibility", 2},
    {"transmitted_force_n", F(transmitted_force_n), "N", "force transmitted to ground", 2},
    {"unbalance_ratio", F(unbalance_ratio), "", "unbalance m*X/(me)", 2},
    {"unbalance_amplitude_m", F(unbalance_amplitude_m), "m", "unbalance amplitude", 2},
    {"base_transmissibility", F(base_transmissibility), "", "base excitation X/Y", 2},
    {"base_relative_ratio", F(base_relative_ratio), "", "base excitation relative Z/Y", 2},
    {"base_amplitude_m", F(base_amplitude_m), "m", "base excitation amplitude", 2},
};
#undef F
#define N_ROWS (sizeof rows / sizeof rows[0])

static double value(const vb_sdof_result *r, const row *w)
{
    return *(const double *)((const char *)r + w->offset);
}

static int shown(const vb_sdof_result *r, const row *w)
{
    return w->group == 0 || (w->group == 1 && r->has_free) || (w->group == 2 && r->has_forced);
}

int vb_sdof_write_table(FILE *out, const vb_sdof_result *r)
{
    fprintf(out, "%-30s %-20s %-6s %s\n", "quantity", "value", "unit", "key");
    fprintf(out, "%-30s %-20s %-6s %s\n", "damping class", vb_damping_class_name(r->damping_class),
            "", "damping_class");
    for (size_t i = 0; i < N_ROWS; i++) {
        if (!shown(r, &rows[i])) continue;
        double v = value(r, &rows[i]);
        char buf[32];
        if (isnan(v))
            snprintf(buf, sizeof buf, "none");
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
