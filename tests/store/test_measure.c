/*
 * test_measure.c: the analysis of one route measurement (vibra/store/measure.h)
 * against closed forms: a sine of amplitude A at 1x gives velocity_rms =
 * A/(2 pi f)/sqrt 2, order_1x the same, crest sqrt 2, kurtosis 1.5, band RMS
 * A/sqrt 2 (Parseval); a synthetic outer-race defect (impulses at BPFO
 * exciting a resonance) gives an envelope BPFO line well above the other
 * bearing lines; a velocity point; the unit rule and the sensitivity; bands
 * above Nyquist absent; the low-speed band; the ISO zone; agreement with
 * `vibra levels` to 1e-12; every allocation made to fail in turn.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/vibra.h"

#define PI 3.14159265358979323846

static const char *route_text = "machines:\n"
                                "  - name: pump\n"
                                "    rpm: 1476.5625\n"
                                "    iso_group: 2\n"
                                "    bearings:\n"
                                "      DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}\n"
                                "    points:\n"
                                "      - {name: A, bearing: DE, units: m/s2}\n"
                                "      - {name: G, units: g, sensitivity: 0.102}\n"
                                "      - {name: V, units: mm/s, sensitivity: 0.1}\n"
                                "      - {name: S, units: m/s2, sensitivity: 0.0102}\n"
                                "  - name: slow\n"
                                "    rpm: 450\n"
                                "    points: [{name: A, units: m/s2}]\n"
                                "  - name: gears\n"
                                "    gear: {teeth: [23, 61]}\n"
                                "    points: [{name: A, units: m/s2}]\n";

static vb_route *route(void)
{
    vb_route *r = NULL;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_route_parse(route_text, strlen(route_text), "r.yaml", &r, &err), VB_OK, "%s",
                 err.message);
    return r;
}

/* A one-channel signal of n samples at fs in unit. */
static vb_signal *signal_new(size_t n, double fs, const char *unit)
{
    vb_signal *s = NULL;
    cr_assert_eq(vb_signal_create(n, 1, fs, &s, NULL), VB_OK);
    snprintf(s->unit, sizeof s->unit, "%s", unit);
    return s;
}

static void add_sine(vb_signal *s, double amp, double f, double phase)
{
    for (size_t i = 0; i < s->n_samples; i++)
        s->data[i] += amp * sin(2 * PI * f * (double)i / s->fs_hz + phase);
}

static double value(const vb_measure *mr, const char *name)
{
    const vb_quantity_value *q = vb_measure_find(mr, name);
    cr_assert_not_null(q, "quantity %s absent", name);
    return q->value;
}

static void analyze(const vb_signal *s, const vb_route_machine *m, const char *point, double rpm,
                    vb_measure *mr)
{
    vb_error err;
    vb_error_clear(&err);
    const vb_route_point *p = vb_route_find_point(m, point);
    cr_assert_not_null(p);
    cr_assert_eq(vb_measure_analyze(s, 0, m, p, rpm, mr, &err), VB_OK, "%s", err.message);
}

/* fs 12800, n 65536: df = 0.1953125 Hz, and 1x = 1476.5625 rpm = 24.609375 Hz
 * = 126 whole cycles, so the record's RMS and kurtosis are a sine's exactly. */
#define FS 12800.0
#define N  65536
#define F1 24.609375

Test(measure, sine_at_1x)
{
    vb_route *r = route();
    const vb_route_machine *m = &r->machines[0];
    double A = 3.17;
    vb_signal *s = signal_new(N, FS, "m/s^2");
    add_sine(s, A, F1, 0.3);
    vb_measure mr;
    analyze(s, m, "A", 0, &mr);
    double v = A / (2 * PI * F1) / sqrt(2) * 1000;
    /* The Hann PSD spreads the line over ~4 bins of 1.5625 Hz, each weighted by
     * 1/(2 pi f_k)^2 in the integration: a second-order error (df/f)^2 ~ 0.4 %. */
    check_close(value(&mr, "velocity_rms"), v, 1e-2, 0);
    check_close(value(&mr, "order_1x"), v, 1e-2, 0);
    cr_assert_lt(value(&mr, "order_2x"), 1e-3 * v);
    cr_assert_lt(value(&mr, "order_3x"), 1e-3 * v);
    check_close(value(&mr, "accel_rms"), A / sqrt(2), 1e-12, 0);
    check_close(value(&mr, "accel_peak"), A, 1e-4, 0); /* the largest sample, < A */
    cr_assert_leq(value(&mr, "accel_peak"), A);
    check_close(value(&mr, "crest"), sqrt(2), 1e-4, 0);
    check_close(value(&mr, "kurtosis"), 1.5, 1e-9, 0);
    check_close(value(&mr, "accel_band_10_1000"), A / sqrt(2), 1e-3, 0);
    check_close(value(&mr, "accel_band_1000_5000"), 0, 0, 1e-6 * A);
    cr_assert_null(vb_measure_find(&mr, "accel_band_5000_20000")); /* above Nyquist 6400 */
    cr_assert_null(vb_measure_find(&mr, "gmf"));                   /* no gear */
    cr_assert_not_null(vb_measure_find(&mr, "envelope_bpfo"));     /* a bearing */
    check_close(mr.shaft_hz, F1, 1e-15, 0);
    cr_assert_eq(mr.shaft_estimated, 0);
    cr_assert_eq(mr.n_samples, N);
    check_close(mr.fs_hz, FS, 0, 0);
    /* 1x dominates: unbalance among the findings */
    int unbalance = 0;
    for (size_t i = 0; i < mr.n_findings; i++)
        unbalance |= strcmp(mr.findings[i].fault, "unbalance") == 0;
    cr_assert(unbalance);
    cr_assert_gt(mr.velocity.n_bins, 0);
    /* the values follow the quantity list, and each has its unit */
    const char *order[] = {"velocity_rms", "accel_rms", "accel_peak", "crest",
                           "kurtosis",     "order_1x",  "order_2x",   "order_3x"};
    for (size_t i = 0; i < 8; i++)
        cr_assert_str_eq(mr.values[i].name, order[i]);
    for (size_t i = 0; i < mr.n_values; i++) {
        cr_assert_not_null(vb_quantity_unit(mr.values[i].name), "%s", mr.values[i].name);
        cr_assert(isfinite(mr.values[i].value));
    }
    vb_measure_free(&mr);
    vb_signal_free(s);
    vb_route_free(r);
}

/* ISO zone: group 2 rigid boundaries 1.4 / 2.8 / 4.5 mm/s; a sine of velocity
 * RMS 3.6 mm/s lies in C, 1.0 in A. The speed given per measurement wins. */
Test(measure, zone_and_rpm)
{
    vb_route *r = route();
    const vb_route_machine *m = &r->machines[0];
    double f = 49.21875; /* 252 whole cycles */
    const double want[] = {3.6, 1.0, 2.0, 5.5};
    const char zones[] = {'C', 'A', 'B', 'D'};
    for (int k = 0; k < 4; k++) {
        vb_signal *s = signal_new(N, FS, "m/s^2");
        add_sine(s, want[k] / 1000 * sqrt(2) * 2 * PI * f, f, 0);
        vb_measure mr;
        analyze(s, m, "A", 60 * f, &mr);
        check_close(value(&mr, "velocity_rms"), want[k], 1e-2, 0);
        cr_assert_eq(mr.zone, zones[k], "%g mm/s: zone %c", want[k], mr.zone);
        check_close(mr.shaft_hz, f, 1e-15, 0);
        check_close(value(&mr, "order_1x"), want[k], 1e-2, 0);
        vb_measure_free(&mr);
        vb_signal_free(s);
    }
    /* a machine without iso_group has no zone */
    vb_signal *s = signal_new(N, FS, "m/s^2");
    add_sine(s, 1, F1, 0);
    vb_measure mr;
    analyze(s, &r->machines[2], "A", 0, &mr);
    cr_assert_eq(mr.zone, 0);
    /* no speed on the machine or the measurement: estimated from the spectrum */
    cr_assert_eq(mr.shaft_estimated, 1);
    check_close(mr.shaft_hz, F1, 1e-2, 0);
    cr_assert_not_null(vb_measure_find(&mr, "gmf"));
    vb_measure_free(&mr);
    vb_signal_free(s);
    vb_route_free(r);
}

/* Below 600 rpm the band is 2-1000 Hz: a 7.5 Hz line counts in full. fs 2048:
 * df 0.25 Hz, so the 1/f^2 weighting over the Hann lobe errs by ~(df/f)^2 = 0.1 %. */
Test(measure, low_speed_band)
{
    vb_route *r = route();
    double f = 7.5, A = 0.283;
    vb_signal *s = signal_new(N, 2048, "m/s^2");
    add_sine(s, A, f, 0);
    vb_measure mr;
    analyze(s, &r->machines[1], "A", 0, &mr);
    double v = A / (2 * PI * f) / sqrt(2) * 1000;
    check_close(value(&mr, "velocity_rms"), v, 3e-3, 0);
    vb_measure_free(&mr);
    /* the same record on a 1476 rpm machine: 10-1000 Hz leaves the line out */
    analyze(s, &r->machines[0], "A", 0, &mr);
    cr_assert_lt(value(&mr, "velocity_rms"), 0.05 * v);
    vb_measure_free(&mr);
    vb_signal_free(s);
    vb_route_free(r);
}

/* A slow record: fs 1500 Hz cuts the velocity band at 750 Hz (a line at 500 Hz
 * still counts) and leaves every acceleration band out but none. */
Test(measure, bands_above_nyquist)
{
    vb_route *r = route();
    double fs = 1500, f = 500, A = 12.5;
    vb_signal *s = signal_new(30000, fs, "m/s^2");
    add_sine(s, A, f, 0.1);
    vb_measure mr;
    analyze(s, &r->machines[0], "A", 0, &mr);
    check_close(value(&mr, "velocity_rms"), A / (2 * PI * f) / sqrt(2) * 1000, 1e-3, 0);
    cr_assert_null(vb_measure_find(&mr, "accel_band_10_1000"));
    cr_assert_null(vb_measure_find(&mr, "accel_band_1000_5000"));
    cr_assert_null(vb_measure_find(&mr, "accel_band_5000_20000"));
    vb_measure_free(&mr);
    vb_signal_free(s);
    /* fs 15 Hz: Nyquist below 10 Hz, no velocity RMS at all */
    s = signal_new(4096, 15, "m/s^2");
    add_sine(s, 1, 3, 0);
    analyze(s, &r->machines[0], "A", 0, &mr);
    cr_assert_null(vb_measure_find(&mr, "velocity_rms"));
    cr_assert_eq(mr.zone, 0);
    vb_measure_free(&mr);
    vb_signal_free(s);
    vb_route_free(r);
}

/* Two sines: each band holds its own (Parseval); accel_rms both. */
Test(measure, bands)
{
    vb_route *r = route();
    double A = 2.2, B = 0.61, fb = 2003.125;
    vb_signal *s = signal_new(N, FS, "m/s^2");
    add_sine(s, A, F1, 0);
    add_sine(s, B, fb, 0.7);
    vb_measure mr;
    analyze(s, &r->machines[0], "A", 0, &mr);
    check_close(value(&mr, "accel_band_10_1000"), A / sqrt(2), 1e-3, 0);
    check_close(value(&mr, "accel_band_1000_5000"), B / sqrt(2), 1e-3, 0);
    check_close(value(&mr, "accel_rms"), sqrt(A * A + B * B) / sqrt(2), 1e-9, 0);
    vb_measure_free(&mr);
    vb_signal_free(s);
    vb_route_free(r);
}

/* Outer-race defect: an impulse every 1/BPFO (with 1 % random slip) rings a
 * 3.2 kHz resonance (zeta 0.04), over a 1x line and white noise. */
Test(measure, outer_race)
{
    vb_route *r = route();
    const vb_route_machine *m = &r->machines[0];
    const vb_route_bearing *b = vb_route_find_bearing(m, "DE");
    double fs = 25600, fr = 1476.5625 / 60, bpfo = b->orders.bpfo * fr;
    size_t n = 65536;
    vb_signal *s = signal_new(n, fs, "m/s^2");
    add_sine(s, 0.5, fr, 0);
    unsigned long long seed = 20260315;
    double wn = 2 * PI * 3200, z = 0.04, wd = wn * sqrt(1 - z * z);
    for (double t0 = 0.001; t0 < (double)n / fs;
         t0 += (1 + 0.01 * (test_rand(&seed) - 0.5)) / bpfo) {
        size_t i0 = (size_t)ceil(t0 * fs);
        for (size_t i = i0; i < n && i < i0 + 400; i++) {
            double t = (double)i / fs - t0;
            s->data[i] += 20 * exp(-z * wn * t) * sin(wd * t);
        }
    }
    for (size_t i = 0; i < n; i++)
        s->data[i] += 0.3 * (test_rand(&seed) - 0.5);
    vb_measure mr;
    analyze(s, m, "A", 0, &mr);
    double o = value(&mr, "envelope_bpfo");
    cr_assert_gt(o, 0);
    cr_assert_gt(o, 5 * value(&mr, "envelope_bpfi"), "bpfo %g bpfi %g", o,
                 value(&mr, "envelope_bpfi"));
    cr_assert_gt(o, 5 * value(&mr, "envelope_bsf"));
    cr_assert_gt(o, 5 * value(&mr, "envelope_ftf"));
    cr_assert_gt(value(&mr, "kurtosis"), 4); /* impulsive */
    cr_assert_gt(mr.n_findings, 0);
    cr_assert_str_eq(mr.findings[0].fault, "outer race");
    vb_measure_free(&mr);
    /* the same record on a point without a bearing: no envelope lines */
    analyze(s, m, "S", 0, &mr);
    cr_assert_null(vb_measure_find(&mr, "envelope_bpfo"));
    cr_assert_not_null(vb_measure_find(&mr, "order_1x"));
    vb_measure_free(&mr);
    vb_signal_free(s);
    vb_route_free(r);
}

/* A velocity point: velocity_rms straight from the velocity PSD (no
 * integration), crest and kurtosis of the velocity, no acceleration values. */
Test(measure, velocity_point)
{
    vb_route *r = route();
    double V = 4.4; /* mm/s peak */
    vb_signal *s = signal_new(N, FS, "mm/s");
    add_sine(s, V, F1, 0);
    vb_measure mr;
    analyze(s, &r->machines[0], "V", 0, &mr);
    check_close(value(&mr, "velocity_rms"), V / sqrt(2), 1e-3, 0);
    check_close(value(&mr, "crest"), sqrt(2), 1e-4, 0);
    check_close(value(&mr, "kurtosis"), 1.5, 1e-9, 0);
    cr_assert_null(vb_measure_find(&mr, "accel_rms"));
    cr_assert_null(vb_measure_find(&mr, "order_1x"));
    cr_assert_null(vb_measure_find(&mr, "accel_band_10_1000"));
    cr_assert_eq(mr.n_findings, 0);
    cr_assert_eq(mr.velocity.n_bins, 0);
    cr_assert_eq(mr.zone, 'C'); /* 3.11 mm/s, group 2 rigid */
    vb_measure_free(&mr);
    /* the same in m/s */
    for (size_t i = 0; i < s->n_samples; i++)
        s->data[i] /= 1000;
    snprintf(s->unit, sizeof s->unit, "m/s");
    analyze(s, &r->machines[0], "V", 0, &mr);
    check_close(value(&mr, "velocity_rms"), V / sqrt(2), 1e-3, 0);
    vb_measure_free(&mr);
    /* and in volts with the point's sensitivity 0.1 V per mm/s */
    for (size_t i = 0; i < s->n_samples; i++)
        s->data[i] *= 1000 * 0.1;
    snprintf(s->unit, sizeof s->unit, "V");
    analyze(s, &r->machines[0], "V", 0, &mr);
    check_close(value(&mr, "velocity_rms"), V / sqrt(2), 1e-3, 0);
    vb_measure_free(&mr);
    vb_signal_free(s);
    vb_route_free(r);
}

/* The sensitivity divides V, mV and unitless records; physical units are taken
 * as they are. Every variant gives the physical analysis to rounding. */
Test(measure, sensitivity)
{
    vb_route *r = route();
    const vb_route_machine *m = &r->machines[0];
    vb_signal *s = signal_new(N, FS, "m/s^2");
    add_sine(s, 3.17, F1, 0.2);
    add_sine(s, 0.9, 3 * F1, 1.1);
    vb_measure ref, mr;
    analyze(s, m, "S", 0, &ref);
    const struct {
        const char *unit, *point;
        double factor; /* file value per m/s^2 */
    } cases[] = {
        {"V", "S", 0.0102},      {"mV", "S", 10.2}, {"", "S", 0.0102},
        {"g", "S", 1 / 9.80665}, {"m/s2", "S", 1},  {"V", "G", 0.102 / 9.80665},
        {"g", "G", 1 / 9.80665}, {"m/s^2", "G", 1}, {"mV", "G", 102 / 9.80665},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        vb_signal *t = signal_new(N, FS, cases[c].unit);
        for (size_t i = 0; i < N; i++)
            t->data[i] = s->data[i] * cases[c].factor;
        analyze(t, m, cases[c].point, 0, &mr);
        cr_assert_eq(mr.n_values, ref.n_values - 0, "case %zu", c);
        for (size_t i = 0; i < mr.n_values; i++) {
            cr_assert_str_eq(mr.values[i].name, ref.values[i].name);
            cr_assert(check_close_ok(mr.values[i].value, ref.values[i].value, 1e-10, 1e-14),
                      "case %zu (%s on %s): %s = %.17g, want %.17g", c, cases[c].unit,
                      cases[c].point, mr.values[i].name, mr.values[i].value, ref.values[i].value);
        }
        vb_measure_free(&mr);
        vb_signal_free(t);
    }
    vb_measure_free(&ref);
    vb_signal_free(s);
    vb_route_free(r);
}

/* The unit rule: a physical unit of the other kind, or not a sensor's unit, is
 * VB_EINVAL naming both units; and the other argument errors. */
Test(measure, refused)
{
    vb_route *r = route();
    const vb_route_machine *m = &r->machines[0];
    const struct {
        const char *unit, *point, *words[2];
    } cases[] = {
        {"m/s", "A", {"'m/s'", "'m/s^2'"}}, {"mm/s", "G", {"'mm/s'", "'g'"}},
        {"g", "V", {"'g'", "'mm/s'"}},      {"m/s^2", "V", {"'m/s^2'", "'mm/s'"}},
        {"Pa", "A", {"'Pa'", "'m/s^2'"}},   {"in/s", "V", {"'in/s'", "'mm/s'"}},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        vb_signal *s = signal_new(1024, FS, cases[c].unit);
        add_sine(s, 1, 100, 0);
        vb_measure mr;
        vb_error err;
        vb_error_clear(&err);
        int st = vb_measure_analyze(s, 0, m, vb_route_find_point(m, cases[c].point), 0, &mr, &err);
        cr_assert_eq(st, VB_EINVAL, "case %zu", c);
        cr_assert_eq(mr.n_values, 0);
        for (int w = 0; w < 2; w++)
            cr_assert(strstr(err.message, cases[c].words[w]), "case %zu: '%s' lacks %s", c,
                      err.message, cases[c].words[w]);
        vb_signal_free(s);
    }
    vb_signal *s = signal_new(1024, FS, "m/s^2");
    vb_measure mr;
    const vb_route_point *p = vb_route_find_point(m, "A");
    cr_assert_eq(vb_measure_analyze(s, 1, m, p, 0, &mr, NULL), VB_EINVAL);
    cr_assert_eq(vb_measure_analyze(s, 0, m, p, -3, &mr, NULL), VB_EINVAL);
    cr_assert_eq(vb_measure_analyze(s, 0, m, p, NAN, &mr, NULL), VB_EINVAL);
    cr_assert_eq(vb_measure_analyze(s, 0, m, NULL, 0, &mr, NULL), VB_EINVAL);
    s->data[17] = NAN;
    cr_assert_eq(vb_measure_analyze(s, 0, m, p, 0, &mr, NULL), VB_EINVAL);
    vb_signal_free(s);
    s = signal_new(15, FS, "m/s^2");
    cr_assert_eq(vb_measure_analyze(s, 0, m, p, 0, &mr, NULL), VB_EINVAL);
    vb_signal_free(s);
    /* a record of zeros: levels 0, no crest or kurtosis, no failure */
    s = signal_new(4096, FS, "m/s^2");
    analyze(s, m, "A", 0, &mr);
    check_close(value(&mr, "accel_rms"), 0, 0, 0);
    check_close(value(&mr, "velocity_rms"), 0, 0, 0);
    cr_assert_null(vb_measure_find(&mr, "crest"));
    vb_measure_free(&mr);
    vb_signal_free(s);
    vb_route_free(r);
}

Test(measure, quantity_units)
{
    cr_assert_str_eq(vb_quantity_unit("velocity_rms"), "mm/s");
    cr_assert_str_eq(vb_quantity_unit("order_2x"), "mm/s");
    cr_assert_str_eq(vb_quantity_unit("accel_rms"), "m/s^2");
    cr_assert_str_eq(vb_quantity_unit("envelope_ftf"), "m/s^2");
    cr_assert_str_eq(vb_quantity_unit("accel_band_5000_20000"), "m/s^2");
    cr_assert_str_eq(vb_quantity_unit("kurtosis"), "1");
    cr_assert_null(vb_quantity_unit("velocity"));
    cr_assert_null(vb_quantity_unit(NULL));
    cr_assert_null(vb_measure_find(NULL, "crest"));
}

/* The velocity RMS agrees with `vibra levels --format json` on the same file
 * to 1e-12 relative: one PSD, one integration, the same defaults. */
static double levels_velocity(const char *path, const char *extra)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s/vibra levels '%s' --fs 12800 --format json %s 2>/dev/null",
             VIBRA_BINARY_DIR, path, extra);
    FILE *f = popen(cmd, "r");
    cr_assert_not_null(f);
    char buf[8192];
    size_t got = fread(buf, 1, sizeof buf - 1, f);
    buf[got] = '\0';
    cr_assert_eq(pclose(f), 0, "%s", cmd);
    const char *k = strstr(buf, "\"velocity_rms_mm_s\"");
    cr_assert_not_null(k, "%s", buf);
    k = strchr(k, ':');
    return strtod(k + 1, NULL);
}

Test(measure, agrees_with_levels_cli)
{
    vb_route *r = route();
    const struct {
        const char *column;
        size_t n;
    } cases[] = {{"acc_m_s2", 40000}, {"acc_g", 40000}, {"acc_m_s2", 3000}, {"vel_mm_s", 20000}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        unsigned long long seed = 7 + c;
        char *text = malloc(cases[c].n * 40 + 64), *q = text;
        q += sprintf(q, "%s\n", cases[c].column);
        for (size_t i = 0; i < cases[c].n; i++) {
            double t = (double)i / FS;
            q += sprintf(q, "%.17g\n",
                         2.385 * sin(2 * PI * 24.1 * t) + 0.71 * sin(2 * PI * 317.3 * t + 1) +
                             0.2 * (test_rand(&seed) - 0.5));
        }
        char *path = write_temp(text, ".csv");
        free(text);
        vb_signal_read_opts ro = vb_signal_read_opts_default();
        ro.fs_hz = FS;
        vb_signal *s = NULL;
        vb_error err;
        vb_error_clear(&err);
        cr_assert_eq(vb_signal_read(path, &ro, &s, &err), VB_OK, "%s", err.message);
        const char *point = strcmp(s->unit, "mm/s") == 0 ? "V" : "G";
        vb_measure mr;
        analyze(s, &r->machines[0], point, 0, &mr);
        double want = levels_velocity(path, "");
        check_close(value(&mr, "velocity_rms"), want, 1e-12, 0);
        vb_measure_free(&mr);
        vb_signal_free(s);
        remove(path);
        free(path);
    }
    vb_route_free(r);
}

Test(measure, alloc_failures)
{
    vb_route *r = route();
    vb_signal *s = signal_new(8192, FS, "m/s^2");
    add_sine(s, 1, F1, 0);
    vb_measure mr;
    vb_alloc_fail_at(0, 0);
    analyze(s, &r->machines[0], "A", 0, &mr);
    long total = vb_alloc_count();
    vb_measure_free(&mr);
    for (long k = 1; k <= total; k++) {
        vb_error err;
        vb_error_clear(&err);
        vb_alloc_fail_at(k, 0);
        int st = vb_measure_analyze(s, 0, &r->machines[0], &r->machines[0].points[0], 0, &mr, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (failed) cr_assert_eq(st, VB_ENOMEM, "allocation %ld: %d %s", k, st, err.message);
        vb_measure_free(&mr);
    }
    vb_signal_free(s);
    vb_route_free(r);
}
