/*
 * measure.c: the analysis of one route measurement into the quantities the
 * store keeps (vibra/store/measure.h).
 *
 * Nothing here is computed anew: the overall velocity is `vibra levels`'s
 * (a Welch PSD of nfft 8192, or the largest power of two the record holds,
 * integrated once over the ISO 10816-3 band with vb_levels_band_rms), the
 * statistics are vb_stats's, the shaft-order, gear-mesh and envelope lines and
 * the findings are vb_diagnose's, the zone is vb_iso10816_zone's. This file
 * converts the input to SI by the unit rule of measure.h, picks the
 * parameters from the route, and files the results under their names.
 *
 * Velocity points (m/s, mm/s): velocity_rms from the velocity PSD directly
 * (not integrated), crest and kurtosis of the velocity; the acceleration
 * quantities (accel_rms, accel_peak, the bands), the lines, the findings and
 * the velocity spectrum are absent: vb_diagnose takes an acceleration, and a
 * velocity is not differentiated here.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/route_quantity_internal.h"
#include "vibra/base/alloc.h"
#include "vibra/signal/levels.h"
#include "vibra/store/measure.h"

#define G_STANDARD  9.80665 /* m/s^2 per g (ISO 80000-3) */
#define LEVELS_NFFT 8192    /* as cli/cmd_levels.c */
#define MIN_SAMPLES 16      /* the shortest PSD segment `vibra levels` fits */
#define LOW_RPM     600     /* ISO 10816-3: 2-1000 Hz below this speed */

/* Physical units a signal may carry: kind (1 acceleration, 2 velocity), to SI. */
static const struct {
    const char *unit;
    int kind;
    double to_si;
} physical[] = {
    {"m/s^2", 1, 1.0}, {"m/s2", 1, 1.0}, {"g", 1, G_STANDARD}, {"m/s", 2, 1.0}, {"mm/s", 2, 1e-3},
};

/* Electrical units (or none): divided by the sensitivity, in V per physical unit. */
static const struct {
    const char *unit;
    double to_volt;
} electrical[] = {{"V", 1.0}, {"mV", 1e-3}, {"", 1.0}};

static int unit_kind(const char *unit, double *to_si)
{
    for (size_t i = 0; i < sizeof physical / sizeof physical[0]; i++)
        if (strcmp(unit, physical[i].unit) == 0) {
            *to_si = physical[i].to_si;
            return physical[i].kind;
        }
    return 0;
}

/* The factor taking the file's samples to SI (m/s^2 or m/s) and the kind. */
static int input_scale(const char *unit, const vb_route_point *p, double *scale, int *kind,
                       vb_error *err)
{
    double point_si = 1;
    *kind = unit_kind(p->units, &point_si);
    if (!*kind)
        return vb_error_set(err, VB_EINVAL, "point '%s': units '%s' are not a sensor unit", p->name,
                            p->units);
    double file_si = 1;
    int fk = unit_kind(unit, &file_si);
    if (fk == *kind) {
        *scale = file_si;
        return VB_OK;
    }
    for (size_t i = 0; !fk && i < sizeof electrical / sizeof electrical[0]; i++)
        if (strcmp(unit, electrical[i].unit) == 0) {
            *scale = electrical[i].to_volt / p->sensitivity * point_si;
            return VB_OK;
        }
    return vb_error_set(err, VB_EINVAL,
                        "the signal is in '%s' but point '%s' measures '%s' (%s): give the "
                        "signal in %s, or in V with the sensitivity",
                        unit, p->name, p->units, *kind == 1 ? "an acceleration" : "a velocity",
                        *kind == 1 ? "m/s^2 or g" : "m/s or mm/s");
}

static void put(vb_measure *mr, const char *name, double v)
{
    vb_quantity_value *q = &mr->values[mr->n_values++];
    snprintf(q->name, sizeof q->name, "%s", name);
    q->value = v;
}

/* Statistics: accel_rms, accel_peak (acceleration points), crest, kurtosis. */
static void statistics(vb_measure *mr, size_t n, const double *x, int accel)
{
    vb_stats st;
    vb_stats_init(&st);
    vb_stats_push(&st, n, x);
    vb_stats_result r;
    int ok = vb_stats_result_get(&st, &r, NULL) == VB_OK;
    if (accel) {
        put(mr, "accel_rms", ok ? r.rms : 0);
        put(mr, "accel_peak", ok ? r.peak : fmax(fabs(st.min), fabs(st.max)));
    }
    if (!ok) return; /* a record of zeros: no crest, no kurtosis */
    put(mr, "crest", r.crest);
    put(mr, "kurtosis", r.kurtosis);
}

/* The PSD of `vibra levels`: nfft 8192, or the largest power of two <= n. */
static int levels_psd(size_t n, const double *x, double fs, vb_spectrum *psd, vb_error *err)
{
    vb_spectrum_opts so = vb_spectrum_opts_default();
    so.nfft = LEVELS_NFFT;
    if (n < so.nfft) {
        so.nfft = MIN_SAMPLES;
        while (2 * so.nfft <= n)
            so.nfft *= 2;
    }
    return vb_spectrum_compute(n, x, fs, &so, psd, err);
}

/* velocity_rms over the ISO band (top cut to Nyquist; absent when nothing is
 * left, or no PSD line falls in the band of a very short record). */
static void velocity_rms(vb_measure *mr, const vb_spectrum *psd, double rpm, int accel)
{
    double lo = rpm > 0 && rpm < LOW_RPM ? 2 : 10, hi = fmin(1000, mr->fs_hz / 2), v = 0;
    if (hi > lo && vb_levels_band_rms(psd, lo, hi, accel ? 1 : 0, &v, NULL) == VB_OK)
        put(mr, "velocity_rms", v * 1000);
}

static const struct {
    const char *name;
    double lo_hz, hi_hz;
} bands[] = {
    {"accel_band_10_1000", 10, 1000},
    {"accel_band_1000_5000", 1000, 5000},
    {"accel_band_5000_20000", 5000, 20000},
};

/* The acceleration bands that lie wholly below the Nyquist frequency. */
static void accel_bands(vb_measure *mr, const vb_spectrum *psd)
{
    for (size_t i = 0; i < sizeof bands / sizeof bands[0]; i++) {
        double v = 0;
        if (bands[i].hi_hz <= mr->fs_hz / 2 &&
            vb_levels_band_rms(psd, bands[i].lo_hz, bands[i].hi_hz, 0, &v, NULL) == VB_OK)
            put(mr, bands[i].name, v);
    }
}

static const vb_line *line(const vb_line *l, size_t n, const char *label)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(l[i].label, label) == 0) return &l[i];
    return NULL;
}

static void put_line(vb_measure *mr, const char *name, const vb_line *l)
{
    if (l) put(mr, name, l->found ? l->amplitude : 0);
}

/* vb_diagnose's lines, findings and velocity spectrum (the latter two moved
 * into mr). A record vb_diagnose cannot use (too short, no speed given and
 * none found) leaves them absent; only VB_ENOMEM is an error. */
static int lines(vb_measure *mr, size_t n, const double *a, const vb_route_machine *m,
                 const vb_route_point *p, double shaft_hz, vb_error *err)
{
    vb_diagnose_opts o = vb_diagnose_opts_default();
    o.shaft_hz = shaft_hz;
    o.gear_teeth[0] = m->gear_teeth[0];
    o.gear_teeth[1] = m->gear_teeth[1];
    const vb_route_bearing *b = p->bearing ? vb_route_find_bearing(m, p->bearing) : NULL;
    if (b) {
        o.has_bearing = 1;
        o.bearing = b->orders;
    }
    vb_diagnosis d;
    vb_error tmp;
    vb_error_clear(&tmp);
    int s = vb_diagnose(n, a, mr->fs_hz, &o, &d, &tmp);
    if (s == VB_ENOMEM) return vb_error_set(err, VB_ENOMEM, "out of memory");
    if (s) return VB_OK;
    mr->shaft_hz = d.shaft_hz;
    mr->shaft_estimated = d.shaft_estimated;
    put_line(mr, "order_1x", line(d.lines, d.n_lines, "1x"));
    put_line(mr, "order_2x", line(d.lines, d.n_lines, "2x"));
    put_line(mr, "order_3x", line(d.lines, d.n_lines, "3x"));
    if (m->gear_teeth[0] > 0) put_line(mr, "gmf", line(d.lines, d.n_lines, "GMF"));
    static const char *const env[][2] = {{"envelope_bpfo", "BPFO"},
                                         {"envelope_bpfi", "BPFI"},
                                         {"envelope_bsf", "BSF"},
                                         {"envelope_ftf", "FTF"}};
    for (size_t i = 0; b && i < 4; i++)
        put_line(mr, env[i][0], line(d.env_lines, d.n_env_lines, env[i][1]));
    mr->findings = d.findings;
    mr->n_findings = d.n_findings;
    mr->velocity = d.velocity;
    d.findings = NULL;
    memset(&d.velocity, 0, sizeof d.velocity);
    vb_diagnosis_free(&d);
    return VB_OK;
}

/* The values in the order of the quantity list (measure.h). */
static void sort_values(vb_measure *mr)
{
    size_t nq = 0, k = 0;
    const vb_quantity_def *q = vb_route_quantities(&nq);
    vb_quantity_value tmp;
    for (size_t i = 0; i < nq; i++)
        for (size_t j = k; j < mr->n_values; j++)
            if (strcmp(mr->values[j].name, q[i].name) == 0) {
                tmp = mr->values[k];
                mr->values[k++] = mr->values[j];
                mr->values[j] = tmp;
                break;
            }
}

static int zone(vb_measure *mr, const vb_route_machine *m, vb_error *err)
{
    const vb_quantity_value *v = vb_measure_find(mr, "velocity_rms");
    if (!m->iso_group || !v) return VB_OK;
    vb_iso_zone z;
    int s = vb_iso10816_zone(v->value, (vb_iso_group)m->iso_group, m->foundation, &z, err);
    if (!s) mr->zone = z.zone;
    return s;
}

static int check_args(const vb_signal *sig, size_t channel, const vb_route_machine *m,
                      const vb_route_point *p, double rpm, vb_error *err)
{
    if (!sig || !m || !p) return vb_error_set(err, VB_EINVAL, "no signal, machine or point");
    if (channel >= sig->n_channels)
        return vb_error_set(err, VB_EINVAL, "channel %zu: the signal has %zu", channel + 1,
                            sig->n_channels);
    if (!(sig->fs_hz > 0) || !isfinite(sig->fs_hz))
        return vb_error_set(err, VB_EINVAL, "sample rate must be > 0");
    if (sig->n_samples < MIN_SAMPLES)
        return vb_error_set(err, VB_EINVAL, "%zu samples: a measurement needs at least %d",
                            sig->n_samples, MIN_SAMPLES);
    if (!(rpm >= 0) || !isfinite(rpm))
        return vb_error_set(err, VB_EINVAL, "rpm must be >= 0 and finite, not %g", rpm);
    if (!(p->sensitivity > 0) || !isfinite(p->sensitivity))
        return vb_error_set(err, VB_EINVAL, "point '%s': sensitivity must be > 0", p->name);
    const double *x = vb_signal_channel(sig, channel);
    for (size_t i = 0; i < sig->n_samples; i++)
        if (!isfinite(x[i])) return vb_error_set(err, VB_EINVAL, "sample %zu is not finite", i + 1);
    return VB_OK;
}

/* The analysis proper on the SI samples x. */
static int analyze(vb_measure *out, size_t n, const double *x, int accel, const vb_route_machine *m,
                   const vb_route_point *p, double rpm, vb_error *err)
{
    statistics(out, n, x, accel);
    vb_spectrum psd;
    int s = levels_psd(n, x, out->fs_hz, &psd, err);
    if (s) return s;
    velocity_rms(out, &psd, rpm, accel);
    if (accel) accel_bands(out, &psd);
    vb_spectrum_free(&psd);
    if (accel) s = lines(out, n, x, m, p, rpm / 60, err);
    if (!s) s = zone(out, m, err);
    return s;
}

int vb_measure_analyze(const vb_signal *sig, size_t channel, const vb_route_machine *m,
                       const vb_route_point *p, double rpm, vb_measure *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    int s = check_args(sig, channel, m, p, rpm, err), kind = 0;
    double scale = 1;
    if (!s) s = input_scale(sig->unit, p, &scale, &kind, err);
    if (s) return s;
    if (rpm == 0) rpm = m->rpm;
    size_t n = sig->n_samples, nq = 0;
    vb_route_quantities(&nq);
    out->fs_hz = sig->fs_hz;
    out->n_samples = n;
    out->shaft_hz = rpm / 60;
    double *x = vb_malloc(n * sizeof *x);
    out->values = vb_calloc(nq, sizeof *out->values);
    if (!x || !out->values) {
        free(x);
        vb_measure_free(out);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    const double *raw = vb_signal_channel(sig, channel);
    for (size_t i = 0; i < n; i++)
        x[i] = raw[i] * scale;
    s = analyze(out, n, x, kind == 1, m, p, rpm, err);
    free(x);
    if (s) {
        vb_measure_free(out);
        return s;
    }
    sort_values(out);
    return VB_OK;
}

void vb_measure_free(vb_measure *mr)
{
    if (!mr) return;
    free(mr->values);
    free(mr->findings);
    vb_spectrum_free(&mr->velocity);
    memset(mr, 0, sizeof *mr);
}

const vb_quantity_value *vb_measure_find(const vb_measure *mr, const char *name)
{
    for (size_t i = 0; mr && name && i < mr->n_values; i++)
        if (strcmp(mr->values[i].name, name) == 0) return &mr->values[i];
    return NULL;
}

const char *vb_quantity_unit(const char *name)
{
    return vb_route_quantity_unit(name);
}
