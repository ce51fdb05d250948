/*
 * test_diagnose.c: bearing defect frequencies and the findings on synthetic
 * machines and on the CWRU and MFPT fault records (the envelope spectrum:
 * test_envelope.c).
 *
 * References (tests/data/README.md): CWRU Bearing Data Center multipliers for
 * the SKF 6205 (BPFI 5.4152, BPFO 3.5848, FTF 0.39828, BSF 2.3568); MFPT
 * values stored in its .mat files (BPFI 118.875, BPFO 81.125, BSF 63.91 Hz at
 * 25 Hz); the envelope of (1 + m cos w_m t) cos w_c t is 1 + m cos w_m t.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "refdata.h"
#include "vibra/signal/diagnose.h"
#include "vibra/io/signal_io.h"

#define PI 3.14159265358979323846
#define G0 9.80665

Test(bearing, cwru_6205_multipliers)
{
    vb_bearing_geometry g = {9, 0.3126, 1.537, 0};
    vb_bearing_orders b;
    cr_assert_eq(vb_bearing_orders_from_geometry(&g, &b, NULL), VB_OK);
    /* the site gives 5 significant digits */
    check_close(b.bpfi, 5.4152, 2e-5, 0);
    check_close(b.bpfo, 3.5848, 2e-5, 0);
    check_close(b.ftf, 0.39828, 1e-4, 0); /* site rounds d/D differently */
    check_close(b.bsf, 2.3568, 1e-4, 0);
    vb_bearing_geometry m = {8, 0.235, 1.245, 0}; /* MFPT rig */
    cr_assert_eq(vb_bearing_orders_from_geometry(&m, &b, NULL), VB_OK);
    check_close(25 * b.bpfi, 118.875, 1e-4, 0);
    check_close(25 * b.bpfo, 81.125, 1e-4, 0);
    check_close(25 * b.bsf, 63.86, 1e-4, 0); /* geometry value; file says 63.91 */
    /* contact angle: r scales by cos(phi); BPFO + BPFI = n */
    vb_bearing_geometry a = {16, 0.331, 2.815, 15.17};
    cr_assert_eq(vb_bearing_orders_from_geometry(&a, &b, NULL), VB_OK);
    check_close(b.bpfo + b.bpfi, 16, 1e-14, 0);
    check_close(b.bpfo, 8 * (1 - 0.331 / 2.815 * cos(15.17 * PI / 180)), 1e-14, 0);
    vb_bearing_geometry bad = {9, 2, 1, 0};
    cr_assert_eq(vb_bearing_orders_from_geometry(&bad, &b, NULL), VB_EINVAL);
}

static const vb_finding *top(const vb_diagnosis *d)
{
    cr_assert(d->n_findings > 0, "no findings");
    return &d->findings[0];
}

/* A machine with 1x of 4 mm/s rms at 24.7 Hz and a little 2x and noise. */
Test(diagnose, synthetic_unbalance_and_speed_estimate)
{
    const double fs = 5120, fr = 24.7, v1 = 4e-3 * sqrt(2); /* m/s peak */
    const size_t n = 5120 * 16;
    double *x = malloc(n * sizeof *x);
    unsigned long long st = 11;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs, w = 2 * PI * fr;
        x[i] =
            v1 * w * cos(w * t) + 0.1 * v1 * 2 * w * cos(2 * w * t) + 0.05 * (test_rand(&st) - 0.5);
    }
    vb_diagnose_opts o = vb_diagnose_opts_default();
    vb_diagnosis d;
    vb_error err;
    cr_assert_eq(vb_diagnose(n, x, fs, &o, &d, &err), VB_OK, "%s", err.message);
    cr_assert(d.shaft_estimated);
    check_close(d.shaft_hz, fr, 2e-3, 0);
    cr_assert_str_eq(top(&d)->fault, "unbalance");
    check_close(top(&d)->amplitude, 4.0, 5e-3, 0); /* mm/s rms, interpolated */
    check_close(d.velocity_rms_mm_s, 4.0 * sqrt(1.01), 5e-3, 0);
    vb_diagnosis_free(&d);
    free(x);
}

/* Outer-race impacts at 3.5848 x 29.93 Hz ringing at 3.2 kHz, under a 1x. */
Test(diagnose, synthetic_outer_race_by_envelope)
{
    const double fs = 12000, fr = 29.93, bpfo = 3.5848 * fr;
    const size_t n = 120000;
    double *x = calloc(n, sizeof *x);
    unsigned long long st = 99;
    for (double t0 = 0.001; t0 < (double)n / fs; t0 += 1 / bpfo)
        for (size_t i = (size_t)(t0 * fs); i < n && (double)i < (t0 + 0.01) * fs; i++) {
            double t = (double)i / fs - t0;
            x[i] += 2 * exp(-800 * t) * sin(2 * PI * 3200 * t);
        }
    for (size_t i = 0; i < n; i++)
        x[i] += 0.5 * sin(2 * PI * fr * (double)i / fs) + 0.3 * (test_rand(&st) - 0.5);
    vb_diagnose_opts o = vb_diagnose_opts_default();
    o.shaft_hz = fr;
    o.has_bearing = 1;
    o.bearing = (vb_bearing_orders){3.5848, 5.4152, 2.3568, 0.39828};
    vb_diagnosis d;
    vb_error err;
    cr_assert_eq(vb_diagnose(n, x, fs, &o, &d, &err), VB_OK, "%s", err.message);
    cr_assert_str_eq(top(&d)->fault, "outer race", "got %s: %s", top(&d)->fault, top(&d)->evidence);
    check_close(top(&d)->freq_hz, bpfo, 0.005, 0);
    for (size_t i = 0; i < d.n_findings; i++)
        cr_assert(strcmp(d.findings[i].fault, "inner race") != 0);
    vb_diagnosis_free(&d);
    free(x);
}

Test(diagnose, synthetic_gear_mesh_with_sidebands)
{
    const double fs = 20000, fr = 25;
    const int z1 = 37;
    const size_t n = 20000 * 4;
    double *x = malloc(n * sizeof *x);
    unsigned long long st = 3;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs, g = 2 * PI * z1 * fr * t;
        x[i] = (1 + 0.3 * cos(2 * PI * fr * t)) * sin(g) + 0.2 * (test_rand(&st) - 0.5);
    }
    vb_diagnose_opts o = vb_diagnose_opts_default();
    o.shaft_hz = fr;
    o.gear_teeth[0] = z1;
    o.gear_teeth[1] = 53;
    vb_diagnosis d;
    cr_assert_eq(vb_diagnose(n, x, fs, &o, &d, NULL), VB_OK);
    cr_assert_str_eq(top(&d)->fault, "gear mesh");
    check_close(top(&d)->freq_hz, z1 * fr, 1e-4, 0);
    check_close(top(&d)->amplitude, 1 / sqrt(2), 5e-3, 0);
    cr_assert(strstr(top(&d)->evidence, "sidebands present"));
    vb_diagnosis_free(&d);
    free(x);
}

/* ---- real records ------------------------------------------------------ */

static vb_signal *load(const char *rel, const char *var, double fs)
{
    const char *p = refdata_file(rel);
    if (!p) return NULL;
    vb_signal_read_opts ro = vb_signal_read_opts_default();
    ro.channel = var;
    ro.fs_hz = fs;
    ro.calibration = G0; /* files are in g */
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_read(p, &ro, &sig, &err), VB_OK, "%s", err.message);
    return sig;
}

static void check_bearing_case(const char *rel, const char *var, double fs, double shaft_hz,
                               vb_bearing_orders b, const char *fault, double f_want, double rtol)
{
    vb_signal *sig = load(rel, var, fs);
    if (!sig) cr_skip_test("refdata %s absent", rel);
    vb_diagnose_opts o = vb_diagnose_opts_default();
    o.shaft_hz = shaft_hz;
    o.has_bearing = 1;
    o.bearing = b;
    vb_diagnosis d;
    vb_error err;
    cr_assert_eq(vb_diagnose(sig->n_samples, sig->data, sig->fs_hz, &o, &d, &err), VB_OK, "%s",
                 err.message);
    cr_assert_str_eq(top(&d)->fault, fault, "got %s: %s (band %g-%g)", top(&d)->fault,
                     top(&d)->evidence, d.envelope.f_lo_hz, d.envelope.f_hi_hz);
    check_close(top(&d)->freq_hz, f_want, rtol, 0);
    vb_diagnosis_free(&d);
    vb_signal_free(sig);
}

static const vb_bearing_orders cwru = {3.5848, 5.4152, 2.3568, 0.39828};

/* CWRU SOURCES.md: BPFO 107.31 Hz at 1796 rpm; envelope peak found 107.6 Hz.
 * rtol 0.5 %: resolution 0.18 Hz and slip. */
Test(diagnose, cwru_outer_race_107Hz)
{
    check_bearing_case("cwru/12k_DE_OR007at6_0.mat", "X130_DE_time", 12000, 1796 / 60.0, cwru,
                       "outer race", 107.31, 5e-3);
}

Test(diagnose, cwru_inner_race_162Hz)
{
    check_bearing_case("cwru/12k_DE_IR007_0.mat", "X105_DE_time", 12000, 1797 / 60.0, cwru,
                       "inner race", 162.19, 5e-3);
}

/* MFPT: 25 Hz shaft, 8 rollers d 0.235, D 1.245; the published envelope
 * peaks sit ~1 % below nominal: rtol 2 %. */
static const vb_bearing_orders mfpt = {81.125 / 25, 118.875 / 25, 63.91 / 25, 10.14 / 25};

Test(diagnose, mfpt_outer_race_81Hz)
{
    check_bearing_case("mfpt/OuterRaceFault_vload_1.mat", "bearing.gs", 0, 25, mfpt, "outer race",
                       81.125, 0.02);
}

Test(diagnose, mfpt_inner_race_119Hz)
{
    check_bearing_case("mfpt/InnerRaceFault_vload_1.mat", "bearing.gs", 0, 25, mfpt, "inner race",
                       118.875, 0.02);
}

/* The CWRU normal baseline (48 kHz, see SOURCES.md) must not be called a
 * bearing or shaft fault. */
Test(diagnose, cwru_normal_baseline_has_no_fault)
{
    vb_signal *sig = load("cwru/Normal_Normal_0.mat", "X097_DE_time", 48000);
    if (!sig) cr_skip_test("refdata cwru/ absent");
    vb_diagnose_opts o = vb_diagnose_opts_default();
    o.shaft_hz = 1796 / 60.0;
    o.has_bearing = 1;
    o.bearing = cwru;
    vb_diagnosis d;
    cr_assert_eq(vb_diagnose(sig->n_samples, sig->data, sig->fs_hz, &o, &d, NULL), VB_OK);
    for (size_t i = 0; i < d.n_findings; i++)
        cr_assert(0, "finding on a healthy record: %s: %s", d.findings[i].fault,
                  d.findings[i].evidence);
    vb_diagnosis_free(&d);
    vb_signal_free(sig);
}

/* The other CWRU inner-race records of SOURCES.md: 0.021 in at 12 kHz and
 * 0.007 in at 48 kHz (BPFI 162.19 and 162.09 Hz). */
Test(diagnose, cwru_inner_race_021_and_48k)
{
    check_bearing_case("cwru/12k_DE_IR021_0.mat", "X209_DE_time", 12000, 1797 / 60.0, cwru,
                       "inner race", 162.19, 5e-3);
    check_bearing_case("cwru/48k_DE_IR007_0.mat", "X109_DE_time", 48000, 1796 / 60.0, cwru,
                       "inner race", 162.09, 5e-3);
}

/* Issue 9: shaft 24.68 Hz, Z1 = 23, Z2 = 48: GMF 567.64 Hz and the second shaft at
 * 11.826 Hz, so the ±2 % window of GMF+1x(Z2) (579.47 ± 11.59 Hz) ends 0.24 Hz above
 * the GMF, inside its Hann main lobe (±2 lines of 1.22 Hz). x = (1 + m1 cos 2π fr t +
 * m2 cos 2π f2 t) sin 2π GMF t + noise: sidebands of m/2 each. */
static double *gear_signal(size_t n, double fs, double m1, double m2)
{
    const double fr = 24.68, f2 = fr * 23 / 48, gmf = 23 * fr;
    double *x = malloc(n * sizeof *x);
    unsigned long long st = 11;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        x[i] = (1 + m1 * cos(2 * PI * fr * t) + m2 * cos(2 * PI * f2 * t)) * sin(2 * PI * gmf * t) +
               0.05 * (test_rand(&st) - 0.5);
    }
    return x;
}

static void gear_diagnose(double m1, double m2, vb_diagnosis *d)
{
    const double fs = 20000;
    const size_t n = 20000 * 4;
    double *x = gear_signal(n, fs, m1, m2);
    vb_diagnose_opts o = vb_diagnose_opts_default();
    o.shaft_hz = 24.68;
    o.gear_teeth[0] = 23;
    o.gear_teeth[1] = 48;
    cr_assert_eq(vb_diagnose(n, x, fs, &o, d, NULL), VB_OK);
    free(x);
}

static int is_sideband(const vb_line *l)
{
    return strncmp(l->label, "GMF-", 4) == 0 || strncmp(l->label, "GMF+", 4) == 0;
}

Test(diagnose, issue9_no_sideband_reported_without_sidebands)
{
    vb_diagnosis d;
    gear_diagnose(0, 0, &d);
    double df = d.velocity.df_hz;
    for (size_t i = 0; i < d.n_lines; i++) {
        const vb_line *l = &d.lines[i];
        if (!is_sideband(l)) continue;
        double tol = fmax(2 * df, 0.02 * l->expected_hz);
        cr_log_info("%s: expected %.5g Hz, found %.5g Hz, %.4g x floor (claimed by '%s')", l->label,
                    l->expected_hz, l->freq_hz, l->snr, l->claimed_by);
        cr_expect(isnan(l->freq_hz) || fabs(l->freq_hz - l->expected_hz) <= tol,
                  "%s: found %.5g Hz, outside %.5g +- %.3g Hz", l->label, l->freq_hz,
                  l->expected_hz, tol);
        cr_expect(l->snr < 4, "%s: %.4g x floor on a signal without sidebands", l->label, l->snr);
    }
    for (size_t i = 4; i < d.n_lines; i++) /* the gear lines: no peak under two labels */
        for (size_t j = 4; j < i; j++)
            cr_expect(!d.lines[i].found || !d.lines[j].found ||
                          fabs(d.lines[i].freq_hz - d.lines[j].freq_hz) >= df,
                      "%s and %s both report %.5g Hz", d.lines[j].label, d.lines[i].label,
                      d.lines[i].freq_hz);
    const vb_line *g = NULL;
    for (size_t i = 0; i < d.n_lines; i++)
        if (strcmp(d.lines[i].label, "GMF") == 0) g = &d.lines[i];
    cr_assert(g && g->snr > 100);
    cr_assert_str_eq(top(&d)->fault, "gear mesh");
    cr_expect(strstr(top(&d)->evidence, "no +-1x sidebands"), "%s", top(&d)->evidence);
    vb_diagnosis_free(&d);
}

Test(diagnose, issue9_sidebands_found_at_their_frequencies)
{
    vb_diagnosis d;
    gear_diagnose(0.3, 0.25, &d);
    const double fr = 24.68, f2 = fr * 23 / 48, gmf = 23 * fr;
    const double want[] = {gmf - fr, gmf + fr, gmf - f2, gmf + f2},
                 amp[] = {0.15, 0.15, 0.125, 0.125};
    const char *labels[] = {"GMF-1x", "GMF+1x", "GMF-1x(Z2)", "GMF+1x(Z2)"};
    for (int k = 0; k < 4; k++) {
        const vb_line *l = NULL;
        for (size_t i = 0; i < d.n_lines; i++)
            if (strcmp(d.lines[i].label, labels[k]) == 0) l = &d.lines[i];
        cr_assert(l, "no %s line", labels[k]);
        /* frequency to a tenth of a line, rms amplitude (m/2)/√2 to 2 % (Hann interpolation) */
        check_close(l->freq_hz, want[k], 0, 0.1 * d.velocity.df_hz);
        check_close(l->amplitude, amp[k] / sqrt(2), 2e-2, 0);
        cr_assert(l->snr > 4, "%s: %.4g x floor", labels[k], l->snr);
    }
    cr_assert(strstr(top(&d)->evidence, "sidebands of both shafts present"), "%s",
              top(&d)->evidence);
    vb_diagnosis_free(&d);
}
