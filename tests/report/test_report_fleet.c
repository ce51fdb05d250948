/*
 * test_report_fleet.c: the fleet report (vibra/report/report_fleet.h) of a
 * store filled row by row with SQL, whose alarm states follow from the rules
 * of vibra/store/trend.h by hand:
 *
 *   pump-3 DE-H, 8 weekly measurements (route baseline: median of 5, alert
 *   2.5x, danger 5x; ISO group 2 rigid: B/C 2.8, C/D 4.5 mm/s):
 *     velocity_rms  1.0 x5, 1.1, 3.0, 5.3   -> 3.0: alert (ISO B/C), 5.3: danger
 *                                              (ISO C/D and 5x baseline);
 *                                              first held at week 6 (the 3.0)
 *     envelope_bpfo 0.1 x5, 0.2, 0.3, 0.35  -> alert from week 6 (3x), ratio 0.7
 *     outer race found from week 5 on, unbalance at week 0 only
 *   pump-3 NDE-V, velocity_rms 0.5 (zone A) every week: ok
 *   fan-1 (no ISO group) with no measurement.
 *
 * Checked in the page: the zone and alarm colours of each point, the alarm
 * rows worst first with their first-held dates and rules, the findings with
 * their first appearance, the figures (3 trends and 2 spectra), a machine
 * page, and a machine that is not in the store.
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

#define WEEK (7 * 86400LL)
#define T0   1767604800LL /* 2026-01-05T09:20:00 */
#define NW   8

static const double vel[NW] = {1.0, 1.0, 1.0, 1.0, 1.0, 1.1, 3.0, 5.3};
static const double env[NW] = {0.1, 0.1, 0.1, 0.1, 0.1, 0.2, 0.3, 0.35};
static const char zone[NW] = {'A', 'A', 'A', 'A', 'A', 'A', 'C', 'D'};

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
    "    foundation: rigid\n"
    "    points:\n"
    "      - {name: DE-A, direction: axial, units: m/s2, sensitivity: 1.0}\n";

static void exec(sqlite3 *db, const char *sql)
{
    char *msg = NULL;
    cr_assert_eq(sqlite3_exec(db, sql, NULL, NULL, &msg), SQLITE_OK, "%s: %s", sql, msg);
}

static void value(sqlite3 *db, int id, int point, long long t, const char *q, double v)
{
    char sql[300];
    snprintf(sql, sizeof sql, "INSERT INTO value VALUES (%d, %d, '%s', %lld, %.17g)", id, point, q,
             t, v);
    exec(db, sql);
}

static void spectrum(sqlite3 *db, int id, double scale)
{
    enum { N = 400 };
    static unsigned char blob[4 * N];
    for (int i = 0; i < N; i++) { /* lines at 25 Hz (1x) and 50 Hz on a floor */
        double f = 2.5 * i;
        float a = (float)(0.02 + (f == 25 ? scale : f == 50 ? 0.3 * scale : 0));
        uint32_t u;
        memcpy(&u, &a, 4);
        for (int b = 0; b < 4; b++)
            blob[4 * i + b] = (unsigned char)(u >> (8 * b));
    }
    sqlite3_stmt *q;
    cr_assert_eq(
        sqlite3_prepare_v2(db, "INSERT INTO spectrum VALUES (?, 0, 2.5, ?, ?)", -1, &q, NULL),
        SQLITE_OK);
    sqlite3_bind_int(q, 1, id);
    sqlite3_bind_int(q, 2, N);
    sqlite3_bind_blob(q, 3, blob, sizeof blob, SQLITE_STATIC);
    cr_assert_eq(sqlite3_step(q), SQLITE_DONE);
    sqlite3_finalize(q);
}

static void measurement(sqlite3 *db, int id, int point, int k, char z)
{
    char taken[20], sql[600];
    long long t = T0 + k * WEEK + (point - 1) * 300;
    vb_time_format(t, taken);
    snprintf(sql, sizeof sql,
             "INSERT INTO measurement(id, point_id, taken, taken_s, rpm, shaft_hz, fs_hz, "
             "n_samples, units, zone, source, sha256, keep, added) VALUES (%d, %d, '%s', %lld, "
             "1480, 24.667, 12800, 12800, 'm/s^2', '%c', 'f%d.csv', 'h%d', 'reference', "
             "'2026-12-17T00:00:00')",
             id, point, taken, t, z, id, id);
    exec(db, sql);
}

static char dir[64], path[96], html[96];

static void fill(void)
{
    snprintf(dir, sizeof dir, "/tmp/vibra_fleet_XXXXXX");
    cr_assert(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/plant.db", dir);
    snprintf(html, sizeof html, "%s/plant.html", dir);
    vb_error err;
    cr_assert_eq(vb_store_create(path, route_text, sizeof route_text - 1, "route.yaml", &err), VB_OK, "%s",
                 err.message);
    sqlite3 *db;
    cr_assert_eq(sqlite3_open(path, &db), SQLITE_OK);
    exec(db, "BEGIN");
    for (int k = 0; k < NW; k++) {
        int a = 100 + k, b = 200 + k;
        long long ta = T0 + k * WEEK, tb = ta + 300;
        measurement(db, a, 1, k, zone[k]);
        value(db, a, 1, ta, "velocity_rms", vel[k]);
        value(db, a, 1, ta, "envelope_bpfo", env[k]);
        value(db, a, 1, ta, "kurtosis", 3.0 + k);
        spectrum(db, a, vel[k]);
        measurement(db, b, 2, k, 'A');
        value(db, b, 2, tb, "velocity_rms", 0.5);
        spectrum(db, b, 0.45);
        char sql[300];
        if (k >= 5) {
            snprintf(sql, sizeof sql,
                     "INSERT INTO finding VALUES (%d, 1, 'outer race', 'BPFO line %d', 88.4, "
                     "%.3g, 'm/s^2 rms (envelope)', 4)",
                     a, k, env[k]);
            exec(db, sql);
        }
    }
    exec(db, "INSERT INTO finding VALUES (100, 2, 'unbalance', '1x dominates', 24.7, 0.9, "
             "'mm/s rms', 2)");
    exec(db, "COMMIT");
    sqlite3_close(db);
}

static char *slurp(const char *p)
{
    FILE *f = fopen(p, "rb");
    cr_assert(f, "%s", p);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *s = malloc((size_t)n + 1);
    cr_assert_eq(fread(s, 1, (size_t)n, f), (size_t)n);
    s[n] = '\0';
    fclose(f);
    return s;
}

static char *page(const char *machine)
{
    vb_store *s;
    vb_error err;
    cr_assert_eq(vb_store_open(path, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    vb_report *rep;
    cr_assert_eq(vb_report_create("Fleet report", path, &rep, &err), VB_OK);
    cr_assert_eq(vb_report_fleet(rep, s, machine, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_report_write(rep, html, &err), VB_OK, "%s", err.message);
    vb_report_free(rep);
    vb_store_close(s);
    return slurp(html);
}

static size_t count(const char *s, const char *what)
{
    size_t n = 0;
    for (const char *p = strstr(s, what); p; p = strstr(p + 1, what))
        n++;
    return n;
}

/* VIBRA_KEEP_TEST_FILES=1 keeps the store and the page for a look. */
static void cleanup(void)
{
    if (getenv("VIBRA_KEEP_TEST_FILES")) return;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    cr_assert_eq(system(cmd), 0);
}

Test(report_fleet, plant)
{
    fill();
    char *h = page(NULL);
    /* points: DE-H zone D and danger since week 6; NDE-V zone A, ok */
    cr_assert(strstr(h, "<td class=\"st-danger\">D</td>"), "no zone D cell");
    cr_assert(strstr(h, "<td class=\"st-good\">A</td>"), "no zone A cell");
    cr_assert(strstr(h, "<td class=\"st-danger\">danger: velocity_rms (+1 more)</td>"
                        "<td>2026-02-16T09:20:00</td>"),
              "DE-H alarm cell");
    cr_assert(strstr(h, "<td class=\"st-good\">ok</td>"), "NDE-V ok cell");
    cr_assert(strstr(h, "<td>fan-1</td><td>DE-A</td><td class=\"num\">0</td>"
                        "<td>none yet</td>"),
              "fan-1 without measurements");
    /* alarms, worst first: velocity (5.3/4.5) before envelope (0.35/0.5) */
    const char *v = strstr(h, "<td>velocity_rms (mm/s)</td><td class=\"st-danger\">danger</td>");
    const char *e = strstr(h, "<td>envelope_bpfo (m/s^2)</td><td class=\"st-alert\">alert</td>");
    cr_assert(v && e && v < e, "alarm rows");
    cr_assert(strstr(v, "<td class=\"num\">1.178</td><td>absolute and baseline</td>"
                        "<td>2026-02-16T09:20:00</td><td>reached</td>"),
              "velocity alarm row");
    cr_assert(strstr(e, "<td class=\"num\">0.700</td><td>baseline</td>"
                        "<td>2026-02-16T09:20:00</td>"),
              "envelope alarm row");
    cr_assert_null(strstr(h, "kurtosis ("), "kurtosis is not alarmed");
    /* findings: outer race first found week 5, in the latest; unbalance week 0 only */
    cr_assert(strstr(h, "<td>outer race</td><td>2026-02-09T09:20:00</td><td>yes</td>"
                        "<td>2026-02-09T09:20:00</td><td class=\"num\">3</td>"),
              "outer race row");
    cr_assert(strstr(h, "<td>unbalance</td><td>2026-01-05T09:20:00</td><td>no</td><td></td>"),
              "unbalance row");
    /* figures: DE-H trends of velocity and envelope and spectra, NDE-V trend and spectra */
    cr_assert_eq(count(h, "<svg"), 5);
    cr_assert(strstr(h, "Machine pump-3") && strstr(h, "Machine fan-1"));
    free(h);
    /* one machine */
    h = page("fan-1");
    cr_assert_null(strstr(h, "Machine pump-3"));
    cr_assert(strstr(h, "No point is in alert or danger."));
    free(h);
    vb_store *s;
    vb_error err;
    vb_report *rep;
    cr_assert_eq(vb_store_open(path, VB_STORE_READ_ONLY, &s, &err), VB_OK);
    cr_assert_eq(vb_report_create(NULL, NULL, &rep, &err), VB_OK);
    cr_assert_eq(vb_report_fleet(rep, s, "pump-4", &err), VB_EINVAL);
    cr_assert(strstr(err.message, "pump-4"), "%s", err.message);
    vb_report_free(rep);
    vb_store_close(s);
    cleanup();
}
