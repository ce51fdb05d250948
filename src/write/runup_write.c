/*
 * runup_write.c: order tracks and critical speeds as CSV and JSON (layouts in
 * vibra/write/runup_write.h).
 */
#include <math.h>
#include <stdio.h>

#include "vibra/write/json.h"
#include "vibra/write/runup_write.h"
#include "write/finite_impl.h"

static const char PHASE_WORDS[] =
    "lag behind the tacho pulse, deg: x = A cos(n theta - phi) gives +phi; unwrapped along "
    "each track";

static int finite(const vb_order_result *r, const vb_runup_context *c)
{
    size_t nb = r->n_blocks, no = r->n_orders;
    if (!vb_write_finite(nb, r->rpm) || !vb_write_finite(nb, r->time_s) ||
        !vb_write_finite(nb * no, r->amplitude) || !vb_write_finite(nb * no, r->phase_deg))
        return 0;
    for (size_t i = 0; i < c->n_critical; i++) {
        const vb_runup_critical *k = &c->critical[i];
        double v[7] = {k->rpm,      k->amplitude,     k->phase_deg,       k->rpm_low,
                       k->rpm_high, k->amplification, k->phase_change_deg};
        if (!vb_write_finite(7, v)) return 0;
    }
    return 1;
}

int vb_runup_write_csv(FILE *out, const vb_order_result *r, const vb_runup_context *c)
{
    if (!finite(r, c)) return VB_ERANGE;
    fprintf(out, "# vibra runup of '%s' channel '%s' (%s), fs %.17g Hz\n", c->file, c->channel,
            c->unit, c->fs_hz);
    fprintf(out, "# speed: %s\n", c->speed_source);
    fprintf(out,
            "# computed order tracking: %zu samples/rev (windowed-sinc resampling, cutoff 0.75 "
            "of the angle-domain Nyquist), blocks of %zu revs, Hann\n",
            r->samples_per_rev, r->block_revs);
    fprintf(out, "# amplitude: peak, %s; phase: %s; rpm: mean speed of the block\n", c->unit,
            PHASE_WORDS);
    for (size_t i = 0; i < c->n_critical; i++) {
        const vb_runup_critical *k = &c->critical[i];
        fprintf(out,
                "# critical speed (order %g): %.6g rpm, amplitude %.6g %s, phase %.4g deg, "
                "half-power %.6g-%.6g rpm, AF %.4g, phase change %.4g deg\n",
                r->orders[c->critical_order], k->rpm, k->amplitude, c->unit, k->phase_deg,
                k->rpm_low, k->rpm_high, k->amplification, k->phase_change_deg);
    }
    fprintf(out, "rpm");
    for (size_t o = 0; o < r->n_orders; o++)
        fprintf(out, ",order_%g_amplitude,order_%g_phase_deg", r->orders[o], r->orders[o]);
    fprintf(out, ",time_s\n");
    for (size_t b = 0; b < r->n_blocks; b++) {
        fprintf(out, "%.17g", r->rpm[b]);
        for (size_t o = 0; o < r->n_orders; o++)
            fprintf(out, ",%.17g,%.17g", r->amplitude[o * r->n_blocks + b],
                    r->phase_deg[o * r->n_blocks + b]);
        fprintf(out, ",%.17g\n", r->time_s[b]);
    }
    return ferror(out) ? VB_EIO : VB_OK;
}

static void array(vb_json *j, const char *key, size_t n, const double *v)
{
    vb_json_array_begin(j, key);
    for (size_t i = 0; i < n; i++)
        vb_json_number(j, NULL, v[i]);
    vb_json_array_end(j);
}

static void critical(vb_json *j, const vb_order_result *r, const vb_runup_context *c)
{
    vb_json_array_begin(j, "critical_speeds");
    for (size_t i = 0; i < c->n_critical; i++) {
        const vb_runup_critical *k = &c->critical[i];
        vb_json_object_begin(j, NULL);
        vb_json_number(j, "order", r->orders[c->critical_order]);
        vb_json_number(j, "rpm", k->rpm);
        vb_json_number(j, "amplitude", k->amplitude);
        vb_json_number(j, "phase_deg", k->phase_deg);
        vb_json_number(j, "rpm_low", k->rpm_low);
        vb_json_number(j, "rpm_high", k->rpm_high);
        vb_json_number(j, "amplification_factor", k->amplification);
        vb_json_number(j, "phase_change_deg", k->phase_change_deg);
        vb_json_object_end(j);
    }
    vb_json_array_end(j);
}

int vb_runup_write_json(FILE *out, const vb_order_result *r, const vb_runup_context *c)
{
    if (!finite(r, c)) return VB_ERANGE;
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "file", c->file);
    vb_json_string(&j, "channel", c->channel);
    vb_json_string(&j, "unit", c->unit);
    vb_json_number(&j, "fs_hz", c->fs_hz);
    vb_json_string(&j, "speed_source", c->speed_source);
    vb_json_integer(&j, "samples_per_rev", (long long)r->samples_per_rev);
    vb_json_integer(&j, "block_revs", (long long)r->block_revs);
    vb_json_string(&j, "window", "hann");
    vb_json_string(&j, "amplitude_scaling", "peak");
    vb_json_string(&j, "phase_convention", PHASE_WORDS);
    array(&j, "rpm", r->n_blocks, r->rpm);
    array(&j, "time_s", r->n_blocks, r->time_s);
    vb_json_array_begin(&j, "tracks");
    for (size_t o = 0; o < r->n_orders; o++) {
        vb_json_object_begin(&j, NULL);
        vb_json_number(&j, "order", r->orders[o]);
        array(&j, "amplitude", r->n_blocks, r->amplitude + o * r->n_blocks);
        array(&j, "phase_deg", r->n_blocks, r->phase_deg + o * r->n_blocks);
        vb_json_object_end(&j);
    }
    vb_json_array_end(&j);
    critical(&j, r, c);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}
