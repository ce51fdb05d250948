/*
 * test_store_ims.c: a real run-to-failure record through the store's library
 * path (issue 16): the first file of NASA/IMS test 1 (../shared/refdata/ims/,
 * 20 kHz, 8 channels in g; skipped when absent), bearing 3 x channel, on a
 * route with the rig's Rexnord ZA-2115 geometry (16 rollers, d 0.331 in,
 * D 2.815 in, contact angle 15.17 deg, Qiu et al., J. Sound Vib. 289 (2006)
 * 1066-1090) at 2000 rpm: vb_measure_analyze + vb_store_add, then the stored
 * rows read back with SQL and checked against
 *   - the statistics computed here from the samples (rms with DC, peak,
 *     crest, kurtosis m4/m2^2 about the mean, g = 9.80665 m/s^2);
 *   - vb_diagnose with the same shaft speed and bearing orders (the lines of
 *     `vibra analyze`; its overall velocity within 3 % of the stored one, which
 *     is `vibra levels`' Welch estimate), and the published BPFO 236.4 Hz,
 *     BPFI 296.9 Hz;
 *   - the measure result itself (the store keeps what was analysed).
 * One healthy snapshot cannot show the rise before failure; that needs the
 * later files of the run, which are not in the folder.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "refdata.h"
#include "vibra/vibra.h"

#define G       9.80665
#define CHANNEL 4 /* bearing 3, x (the readme's channel 5) */

static const char route_text[] =
    "machines:\n"
    "  - name: ims-rig\n"
    "    rpm: 2000\n"
    "    bearings:\n"
    "      B3: {geometry: {n: 16, d: 0.331, D: 2.815, angle: 15.17}}\n"
    "    points:\n"
    "      - {name: B3-X, bearing: B3, direction: radial, units: g, sensitivity: 1.0}\n";

static double stored(sqlite3 *db, const char *quantity)
{
    sqlite3_stmt *q;
    cr_assert_eq(sqlite3_prepare_v2(db, "SELECT value FROM value WHERE quantity = ?", -1, &q, NULL),
                 SQLITE_OK);
    sqlite3_bind_text(q, 1, quantity, -1, SQLITE_STATIC);
    cr_assert_eq(sqlite3_step(q), SQLITE_ROW, "no stored %s", quantity);
    double v = sqlite3_column_double(q, 0);
    sqlite3_finalize(q);
    return v;
}

static double line_amplitude(const vb_line *l, size_t n, const char *label)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(l[i].label, label) == 0) return l[i].amplitude;
    cr_assert_fail("no line %s", label);
    return NAN;
}

static double line_expected(const vb_line *l, size_t n, const char *label)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(l[i].label, label) == 0) return l[i].expected_hz;
    cr_assert_fail("no line %s", label);
    return NAN;
}

/* Statistics of x (in g) as SI: rms with DC, peak, crest, kurtosis about the mean. */
static void stats(const double *x, size_t n, double *rms, double *peak, double *kurt)
{
    double s = 0, s2 = 0, pk = 0;
    for (size_t i = 0; i < n; i++)
        s += x[i], s2 += x[i] * x[i], pk = fabs(x[i]) > pk ? fabs(x[i]) : pk;
    double mean = s / (double)n, m2 = 0, m4 = 0;
    for (size_t i = 0; i < n; i++) {
        double d = x[i] - mean;
        m2 += d * d, m4 += d * d * d * d;
    }
    *rms = sqrt(s2 / (double)n) * G;
    *peak = pk * G;
    *kurt = (double)n * m4 / (m2 * m2);
}

Test(store_ims, first_snapshot)
{
    REFDATA_OR_SKIP(path, "ims/IMS_1st_test_2003.10.22.12.06.24.txt");
    vb_error err;
    vb_signal_read_opts ro = vb_signal_read_opts_default();
    ro.fs_hz = 20000;
    ro.format = "csv";
    vb_signal *sig = NULL;
    cr_assert_eq(vb_signal_read(path, &ro, &sig, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sig->n_channels, 8);
    cr_assert_eq(sig->n_samples, 20480);
    vb_route *route = NULL;
    cr_assert_eq(vb_route_parse(route_text, sizeof route_text - 1, "ims.yaml", &route, &err), VB_OK,
                 "%s", err.message);
    const vb_route_machine *m = vb_route_find_machine(route, "ims-rig");
    const vb_route_point *p = vb_route_find_point(m, "B3-X");
    cr_assert(m && p);
    vb_measure mr;
    cr_assert_eq(vb_measure_analyze(sig, CHANNEL, m, p, 0, &mr, &err), VB_OK, "%s", err.message);

    char dir[] = "/tmp/vibra_ims_XXXXXX", db_path[64];
    cr_assert(mkdtemp(dir));
    snprintf(db_path, sizeof db_path, "%s/ims.db", dir);
    cr_assert_eq(vb_store_create(db_path, route_text, sizeof route_text - 1, "ims.yaml", &err), VB_OK,
                 "%s", err.message);
    vb_store *s = NULL;
    cr_assert_eq(vb_store_open(db_path, 0, &s, &err), VB_OK, "%s", err.message);
    vb_store_entry e;
    memset(&e, 0, sizeof e);
    e.machine = "ims-rig", e.point = "B3-X", e.taken = "2003-10-22T12-06-24";
    e.rpm = 2000, e.source = path, e.result = &mr;
    cr_assert_eq(vb_sha256_file(path, e.sha256, &err), VB_OK, "%s", err.message);
    int was_stored = 0;
    long long id = 0;
    cr_assert_eq(vb_store_add(s, &e, &was_stored, &id, &err), VB_OK, "%s", err.message);
    cr_assert_eq(was_stored, 1);
    vb_store_close(s);

    sqlite3 *db;
    cr_assert_eq(sqlite3_open_v2(db_path, &db, SQLITE_OPEN_READONLY, NULL), SQLITE_OK);
    /* what was analysed is what is stored, exactly */
    for (size_t i = 0; i < mr.n_values; i++)
        cr_assert_eq(stored(db, mr.values[i].name), mr.values[i].value, "%s", mr.values[i].name);
    /* statistics from the samples, in g, converted here */
    const double *x = sig->data + CHANNEL * sig->n_samples;
    double rms, peak, kurt;
    stats(x, sig->n_samples, &rms, &peak, &kurt);
    check_close(stored(db, "accel_rms"), rms, 1e-12, 0);
    check_close(stored(db, "accel_peak"), peak, 1e-12, 0);
    check_close(stored(db, "crest"), peak / rms, 1e-12, 0);
    check_close(stored(db, "kurtosis"), kurt, 1e-9, 0);
    /* the lines of vb_diagnose (`vibra analyze`) with the same speed and orders */
    double *a = malloc(sig->n_samples * sizeof *a);
    for (size_t i = 0; i < sig->n_samples; i++)
        a[i] = x[i] * G;
    vb_diagnose_opts o = vb_diagnose_opts_default();
    o.shaft_hz = 2000.0 / 60.0;
    o.has_bearing = 1;
    o.bearing = vb_route_find_bearing(m, "B3")->orders;
    vb_diagnosis d;
    cr_assert_eq(vb_diagnose(sig->n_samples, a, sig->fs_hz, &o, &d, &err), VB_OK, "%s",
                 err.message);
    /* velocity_rms is `vibra levels`' (Welch PSD, integrated), not vb_diagnose's
     * overall: within 3 % of it here; tests/cli/t_fleet_ims.sh compares it with
     * `vibra levels` itself */
    check_close(stored(db, "velocity_rms"), d.velocity_rms_mm_s, 0.03, 0);
    check_close(stored(db, "order_1x"), line_amplitude(d.lines, d.n_lines, "1x"), 1e-9, 0);
    check_close(stored(db, "envelope_bpfo"), line_amplitude(d.env_lines, d.n_env_lines, "BPFO"),
                1e-9, 0);
    check_close(stored(db, "envelope_bpfi"), line_amplitude(d.env_lines, d.n_env_lines, "BPFI"),
                1e-9, 0);
    /* the published defect frequencies of the ZA-2115 at 2000 rpm */
    check_close(line_expected(d.env_lines, d.n_env_lines, "BPFO"), 236.4, 5e-3, 0);
    check_close(line_expected(d.env_lines, d.n_env_lines, "BPFI"), 296.9, 5e-3, 0);
    vb_diagnosis_free(&d);
    free(a);
    sqlite3_close(db);
    vb_measure_free(&mr);
    vb_route_free(route);
    vb_signal_free(sig);
    char cmd[96];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    cr_assert_eq(system(cmd), 0);
}
