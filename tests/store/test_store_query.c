/*
 * test_store_query.c: the fleet report's store queries (vibra/store/query.h)
 * on a store whose measurements, spectra and findings are written row by row
 * with SQL (the schema of src/store/store_schema.c), so that every expected
 * answer is known by construction: counts, first and latest per point, the
 * float32 spectrum read back to the bit, the baseline median against the
 * median of hand-sorted factors (with one spectrum on another grid left out),
 * findings runs broken and resumed, and the error paths.
 */
#define _POSIX_C_SOURCE 200809L
#include <sqlite3.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "vibra/vibra.h"

static const char route_text[] =
    "machines:\n"
    "  - name: pump-3\n"
    "    type: pump\n"
    "    rpm: 1480\n"
    "    iso_group: 2\n"
    "    foundation: rigid\n"
    "    bearings:\n"
    "      DE: {orders: {bpfo: 3.05, bpfi: 4.95, bsf: 1.99, ftf: 0.38}}\n"
    "    points:\n"
    "      - {name: DE-H, location: drive end, direction: horizontal, bearing: DE, units: m/s2, sensitivity: 1.0}\n"
    "      - {name: NDE-V, direction: vertical, units: m/s2, sensitivity: 1.0}\n"
    "  - name: fan-1\n"
    "    rpm: 990\n"
    "    foundation: flexible\n"
    "    points:\n"
    "      - {name: NDE-V, direction: vertical, units: m/s2, sensitivity: 1.0}\n";

/* Spectrum factor of measurement k; the baseline is the median of the first 5
 * (k = 3 is on another grid and left out). */
static const double factor[7] = {2.385, 0.731, 1.618, 4.2, 0.917, 9.25, 7.5};
#define NLINES 6
#define WEEK   (7 * 86400LL)
#define T0     1767604800LL /* 2026-01-05T09:20:00 */

static void exec(sqlite3 *db, const char *sql)
{
    char *msg = NULL;
    cr_assert_eq(sqlite3_exec(db, sql, NULL, NULL, &msg), SQLITE_OK, "%s: %s", sql, msg);
}

static void add_measurement(sqlite3 *db, int k, const char *zone)
{
    char taken[20], sql[600];
    vb_time_format(T0 + k * WEEK, taken);
    snprintf(sql, sizeof sql,
             "INSERT INTO measurement(id, point_id, taken, taken_s, rpm, shaft_hz, fs_hz, "
             "n_samples, units, zone, source, sha256, keep, added) VALUES (%d, 1, '%s', %lld, "
             "1480, %.17g, 12800, 12800, 'm/s^2', %s, 'f%d.csv', 'h%d', 'reference', "
             "'2026-12-17T00:00:00')",
             100 + k, taken, T0 + k * WEEK, 24.5 + 0.01 * k, zone, k, k);
    exec(db, sql);
    unsigned char blob[4 * NLINES];
    for (int i = 0; i < NLINES; i++) {
        float f = (float)(factor[k] * (0.1 + 0.37 * i));
        uint32_t u;
        memcpy(&u, &f, 4);
        for (int b = 0; b < 4; b++)
            blob[4 * i + b] = (unsigned char)(u >> (8 * b));
    }
    sqlite3_stmt *q;
    cr_assert_eq(
        sqlite3_prepare_v2(db, "INSERT INTO spectrum VALUES (?, 0, ?, ?, ?)", -1, &q, NULL),
        SQLITE_OK);
    sqlite3_bind_int(q, 1, 100 + k);
    sqlite3_bind_double(q, 2, k == 3 ? 1.5 : 1.5625);
    sqlite3_bind_int(q, 3, NLINES);
    sqlite3_bind_blob(q, 4, blob, sizeof blob, SQLITE_STATIC);
    cr_assert_eq(sqlite3_step(q), SQLITE_DONE);
    sqlite3_finalize(q);
}

static void add_finding(sqlite3 *db, int k, int rank, const char *fault, double amp)
{
    char sql[300];
    snprintf(sql, sizeof sql,
             "INSERT INTO finding VALUES (%d, %d, '%s', 'seen at week %d', 88.4, %.17g, "
             "'m/s^2 rms (envelope)', 3.5)",
             100 + k, rank, fault, k, amp);
    exec(db, sql);
}

static char dir[64], path[96];

static vb_store *filled_store(void)
{
    snprintf(dir, sizeof dir, "/tmp/vibra_query_XXXXXX");
    cr_assert(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/s.db", dir);
    vb_error err;
    cr_assert_eq(vb_store_create(path, route_text, sizeof route_text - 1, "route.yaml", &err), VB_OK, "%s",
                 err.message);
    sqlite3 *db;
    cr_assert_eq(sqlite3_open(path, &db), SQLITE_OK);
    exec(db, "BEGIN");
    for (int k = 0; k < 7; k++)
        add_measurement(db, k, k == 6 ? "'C'" : k == 0 ? "NULL" : "'A'");
    /* outer race at 1, 2, absent at 3, back from 4 on: its latest run starts at 4 */
    for (int k = 1; k < 7; k++)
        if (k != 3) add_finding(db, k, k >= 5 ? 1 : 2, "outer race", 0.25 * k);
    add_finding(db, 0, 1, "unbalance", 0.8);
    add_finding(db, 6, 2, "misalignment", 0.3);
    exec(db, "COMMIT");
    sqlite3_close(db);
    vb_store *s = NULL;
    cr_assert_eq(vb_store_open(path, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    return s;
}

static void done(vb_store *s)
{
    vb_store_close(s);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    cr_assert_eq(system(cmd), 0);
}

Test(store_query, points)
{
    vb_store *s = filled_store();
    vb_store_point_info *p;
    size_t n;
    vb_error err;
    cr_assert_eq(vb_store_points(s, NULL, &p, &n, &err), VB_OK, "%s", err.message);
    cr_assert_eq(n, 3);
    cr_assert_str_eq(p[0].machine, "pump-3");
    cr_assert_str_eq(p[0].point, "DE-H");
    cr_assert_str_eq(p[0].bearing, "DE");
    cr_assert_str_eq(p[0].foundation, "rigid");
    cr_assert_eq(p[0].iso_group, 2);
    cr_assert_eq(p[0].n_measurements, 7);
    cr_assert_eq(p[0].first_id, 100);
    cr_assert_eq(p[0].latest_id, 106);
    cr_assert_eq(p[0].first_s, T0);
    cr_assert_eq(p[0].latest_s, T0 + 6 * WEEK);
    cr_assert_eq(p[0].latest_zone, 'C');
    check_close(p[0].latest_shaft_hz, 24.56, 1e-15, 0);
    cr_assert_str_eq(p[1].point, "NDE-V");
    cr_assert_eq(p[1].n_measurements, 0);
    cr_assert_eq(p[1].latest_id, 0);
    cr_assert_eq(p[1].latest_zone, 0);
    cr_assert_str_eq(p[2].machine, "fan-1");
    cr_assert_eq(p[2].iso_group, 0);
    vb_store_points_free(p);
    cr_assert_eq(vb_store_points(s, "fan-1", &p, &n, &err), VB_OK, "%s", err.message);
    cr_assert_eq(n, 1);
    cr_assert_str_eq(p[0].foundation, "flexible");
    vb_store_points_free(p);
    /* a name that is not there, and one that would be SQL if pasted into a query */
    cr_assert_eq(vb_store_points(s, "pump-4", &p, &n, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "pump-3, fan-1"), "%s", err.message);
    cr_assert_eq(vb_store_points(s, "x' OR '1'='1", &p, &n, &err), VB_EINVAL);
    cr_assert_null(p);
    done(s);
}

Test(store_query, spectra)
{
    vb_store *s = filled_store();
    vb_store_spectrum sp;
    vb_error err;
    cr_assert_eq(vb_store_spectrum_get(s, 105, &sp, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sp.n, NLINES);
    cr_assert_eq(sp.df_hz, 1.5625);
    for (int i = 0; i < NLINES; i++) /* float32 round trip: exact */
        cr_assert_eq(sp.amplitude[i], (double)(float)(factor[5] * (0.1 + 0.37 * i)), "line %d", i);
    vb_store_spectrum_free(&sp);
    cr_assert_eq(vb_store_spectrum_get(s, 999, &sp, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "no stored spectrum"), "%s", err.message);
    /* first 5: k = 0..4, k = 3 on another grid: median of 2.385, 0.731, 1.618, 0.917 */
    cr_assert_eq(vb_store_baseline_spectrum(s, 1, 5, &sp, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sp.n_used, 4);
    cr_assert_eq(sp.measurement_id, 100);
    for (int i = 0; i < NLINES; i++) {
        double a = (float)(0.917 * (0.1 + 0.37 * i)), b = (float)(1.618 * (0.1 + 0.37 * i));
        check_close(sp.amplitude[i], 0.5 * (a + b), 1e-15, 0);
    }
    vb_store_spectrum_free(&sp);
    cr_assert_eq(vb_store_baseline_spectrum(s, 1, 1, &sp, &err), VB_OK, "%s", err.message);
    cr_assert_eq(sp.n_used, 1);
    check_close(sp.amplitude[2], (float)(2.385 * 0.84), 1e-15, 0);
    vb_store_spectrum_free(&sp);
    cr_assert_eq(vb_store_baseline_spectrum(s, 2, 5, &sp, &err), VB_EINVAL);
    cr_assert_eq(vb_store_baseline_spectrum(s, 1, 0, &sp, &err), VB_EINVAL);
    done(s);
}

Test(store_query, findings)
{
    vb_store *s = filled_store();
    vb_store_finding_info *f;
    size_t n;
    vb_error err;
    cr_assert_eq(vb_store_findings(s, 1, &f, &n, &err), VB_OK, "%s", err.message);
    cr_assert_eq(n, 3);
    /* latest measurement's findings by rank, then the others */
    cr_assert_str_eq(f[0].fault, "outer race");
    cr_assert_eq(f[0].in_latest, 1);
    cr_assert_eq(f[0].first_s, T0 + WEEK);
    cr_assert_eq(f[0].since_s, T0 + 4 * WEEK);
    cr_assert_eq(f[0].latest_s, T0 + 6 * WEEK);
    cr_assert_eq(f[0].n_measurements, 5);
    check_close(f[0].amplitude, 1.5, 1e-15, 0);
    cr_assert_str_eq(f[0].evidence, "seen at week 6");
    cr_assert_str_eq(f[1].fault, "misalignment");
    cr_assert_eq(f[1].since_s, T0 + 6 * WEEK);
    cr_assert_eq(f[1].first_s, T0 + 6 * WEEK);
    cr_assert_str_eq(f[2].fault, "unbalance");
    cr_assert_eq(f[2].in_latest, 0);
    cr_assert_eq(f[2].first_s, T0);
    cr_assert_eq(f[2].n_measurements, 1);
    vb_store_findings_free(f);
    cr_assert_eq(vb_store_findings(s, 2, &f, &n, &err), VB_OK, "%s", err.message);
    cr_assert_eq(n, 0);
    vb_store_findings_free(f);
    done(s);
}

Test(store_query, out_of_memory)
{
    vb_store *s = filled_store();
    vb_error err;
    int hit = 0;
    for (int k = 1; k < 40; k++) {
        vb_store_point_info *p = NULL;
        size_t n;
        vb_store_spectrum sp;
        vb_store_finding_info *f = NULL;
        vb_alloc_fail_at(k, 0);
        int a = vb_store_points(s, NULL, &p, &n, &err);
        int b = vb_store_baseline_spectrum(s, 1, 5, &sp, &err);
        int c = vb_store_findings(s, 1, &f, &n, &err);
        vb_alloc_fail_at(0, 0);
        cr_assert(a == VB_OK || a == VB_ENOMEM);
        cr_assert(b == VB_OK || b == VB_ENOMEM);
        cr_assert(c == VB_OK || c == VB_ENOMEM);
        hit += a || b || c;
        vb_store_points_free(p);
        if (!b) vb_store_spectrum_free(&sp);
        vb_store_findings_free(f);
    }
    cr_assert(hit > 0);
    done(s);
}
