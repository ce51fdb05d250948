/*
 * test_trend.c: trends, alarms and projections (vibra/store/trend.h) on a
 * store filled with designed histories by SQL INSERTs that follow the schema
 * (src/store/store_schema.c):
 *
 *   fan-1/lin      envelope_bpfo: five baseline values of 1, then a line of
 *                  0.0385 m/s^2 a day crossing the point's alert (2.0) and,
 *                  projected, its danger limit (4.0) on dates worked out
 *                  from the line; the projection's date is the line's exact
 *                  crossing and its interval is checked against the
 *                  regression in closed form (Student t quantiles from the
 *                  NIST table, tests/data/README.md);
 *   fan-1/step     order_1x: a step against the baseline median (factors 2.5
 *                  and 5 of the route's defaults);
 *   fan-1/run      accel_rms: a run at alert broken by one OK measurement;
 *   fan-1/iso2, blower-2/iso1
 *                  velocity_rms across the ISO 10816-3 boundaries of group 2
 *                  rigid (1.4/2.8/4.5) and group 1 flexible (3.5/7.1/11.0);
 *   ties and the order of vb_alarms_current.
 * The trend queries are checked with EXPLAIN QUERY PLAN to be searches of
 * the covering index value_trend.
 */
#define _POSIX_C_SOURCE 200809L
#include <limits.h>
#include <math.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "store/trend_sql_internal.h"
#include "vibra/vibra.h"

#define DAY  86400LL
#define RATE 0.0385 /* m/s^2 a day, fan-1/lin */

static long long stamp(const char *t)
{
    long long s = 0;
    vb_error err;
    cr_assert_eq(vb_time_parse(t, &s, NULL, &err), VB_OK, "%s: %s", t, err.message);
    return s;
}

/* The route as its file would say it; the store keeps the text. */
static const char route_text[] =
    "machines:\n"
    "  - name: fan-1\n"
    "    rpm: 1480\n"
    "    iso_group: 2\n"
    "    foundation: rigid\n"
    "    bearings:\n"
    "      DE: {orders: {bpfo: 3.05, bpfi: 4.95, bsf: 1.99, ftf: 0.38}}\n"
    "    points:\n"
    "      - {name: lin, bearing: DE, direction: horizontal, units: m/s2, sensitivity: 1.0,\n"
    "         limits: {envelope_bpfo: {alert: 2.0, danger: 4.0}}}\n"
    "      - {name: step, direction: vertical, units: m/s2, sensitivity: 1.0}\n"
    "      - {name: run, direction: axial, units: m/s2, sensitivity: 1.0,\n"
    "         limits: {accel_rms: {alert: 3.0, danger: 6.0}}}\n"
    "      - {name: iso2, direction: horizontal, units: m/s2, sensitivity: 1.0}\n"
    "      - {name: tie, direction: horizontal, units: m/s2, sensitivity: 1.0,\n"
    "         limits: {accel_rms: {alert: 3.0, danger: 6.0}}}\n"
    "  - name: blower-2\n"
    "    rpm: 2960\n"
    "    iso_group: 1\n"
    "    foundation: flexible\n"
    "    points:\n"
    "      - {name: iso1, direction: horizontal, units: m/s2, sensitivity: 1.0}\n"
    "      - {name: ok, direction: vertical, units: m/s2, sensitivity: 1.0}\n";

/* A store at path from route text. */
static void create(const char *at, const char *text)
{
    vb_error err;
    cr_assert_eq(vb_store_create(at, text, strlen(text), "route.yaml", &err), VB_OK, "%s",
                 err.message);
}

static char dir[] = "/tmp/vibra_trend_XXXXXX";
static char path[64];
static sqlite3 *db;
static long long t0;

static long long point_id(const char *machine, const char *point)
{
    sqlite3_stmt *q;
    cr_assert_eq(sqlite3_prepare_v2(db,
                                    "SELECT p.id FROM point p JOIN machine m ON "
                                    "m.id = p.machine_id WHERE m.name = ? AND p.name = ?",
                                    -1, &q, NULL),
                 SQLITE_OK);
    sqlite3_bind_text(q, 1, machine, -1, SQLITE_STATIC);
    sqlite3_bind_text(q, 2, point, -1, SQLITE_STATIC);
    cr_assert_eq(sqlite3_step(q), SQLITE_ROW, "%s/%s", machine, point);
    long long id = sqlite3_column_int64(q, 0);
    sqlite3_finalize(q);
    return id;
}

/* One measurement of a point at taken_s with one quantity's value. */
static void add(const char *machine, const char *point, long long taken_s, const char *quantity,
                double value)
{
    static int serial;
    long long pid = point_id(machine, point);
    char taken[20], sha[65];
    vb_time_format(taken_s, taken);
    snprintf(sha, sizeof sha, "%064d", ++serial);
    sqlite3_stmt *q;
    cr_assert_eq(sqlite3_prepare_v2(db,
                                    "INSERT INTO measurement(point_id, taken, taken_s, fs_hz, "
                                    "n_samples, units, source, sha256, keep, added) VALUES "
                                    "(?, ?, ?, 25600, 25600, 'm/s^2', 'test', ?, 'reference', "
                                    "'2026-01-01T00:00:00')",
                                    -1, &q, NULL),
                 SQLITE_OK, "%s", sqlite3_errmsg(db));
    sqlite3_bind_int64(q, 1, pid);
    sqlite3_bind_text(q, 2, taken, -1, SQLITE_STATIC);
    sqlite3_bind_int64(q, 3, taken_s);
    sqlite3_bind_text(q, 4, sha, -1, SQLITE_STATIC);
    cr_assert_eq(sqlite3_step(q), SQLITE_DONE, "%s", sqlite3_errmsg(db));
    sqlite3_finalize(q);
    long long mid = sqlite3_last_insert_rowid(db);
    cr_assert_eq(sqlite3_prepare_v2(db,
                                    "INSERT INTO value(measurement_id, point_id, quantity, "
                                    "taken_s, value) VALUES (?, ?, ?, ?, ?)",
                                    -1, &q, NULL),
                 SQLITE_OK);
    sqlite3_bind_int64(q, 1, mid);
    sqlite3_bind_int64(q, 2, pid);
    sqlite3_bind_text(q, 3, quantity, -1, SQLITE_STATIC);
    sqlite3_bind_int64(q, 4, taken_s);
    sqlite3_bind_double(q, 5, value);
    cr_assert_eq(sqlite3_step(q), SQLITE_DONE, "%s", sqlite3_errmsg(db));
    sqlite3_finalize(q);
}

/* fan-1/lin: weekly, 5 baseline values of 1, then 1 + RATE x days since the fifth. */
static double lin_value(int i)
{
    return i < 5 ? 1.0 : 1.0 + RATE * 7.0 * (i - 4);
}

static const double step_values[] = {0.82, 0.91, 0.77, 0.88, 0.85, 0.86, 0.84, 0.9, 2.3, 4.4, 4.3};
static const double run_values[] = {1.5, 1.5, 1.5, 1.5, 1.5, 3.2, 3.3, 2.9, 3.1, 3.6};
static const double iso2_values[] = {2.79, 2.8, 4.5};
static const double iso1_values[] = {3.49, 3.5, 7.09, 7.1, 11.0};

static void fill(void)
{
    cr_assert(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/s.db", dir);
    create(path, route_text);
    cr_assert_eq(sqlite3_open(path, &db), SQLITE_OK);
    cr_assert_eq(sqlite3_exec(db, "BEGIN", NULL, NULL, NULL), SQLITE_OK);
    t0 = stamp("2026-01-05T08:00:00");
    for (int i = 0; i < 16; i++) {
        add("fan-1", "lin", t0 + i * 7 * DAY, "envelope_bpfo", lin_value(i));
        add("fan-1", "lin", t0 + i * 7 * DAY + 60, "velocity_rms", 1.0);
    }
    for (size_t i = 0; i < sizeof step_values / sizeof *step_values; i++)
        add("fan-1", "step", t0 + (long long)i * 14 * DAY, "order_1x", step_values[i]);
    for (size_t i = 0; i < sizeof run_values / sizeof *run_values; i++) {
        add("fan-1", "run", t0 + (long long)i * 10 * DAY, "accel_rms", run_values[i]);
        add("fan-1", "tie", t0 + (long long)i * 10 * DAY, "accel_rms", i < 5 ? 1.5 : run_values[9]);
    }
    for (size_t i = 0; i < 3; i++)
        add("fan-1", "iso2", t0 + (long long)i * DAY, "velocity_rms", iso2_values[i]);
    for (size_t i = 0; i < 5; i++)
        add("blower-2", "iso1", t0 + (long long)i * DAY, "velocity_rms", iso1_values[i]);
    for (int i = 0; i < 6; i++)
        add("blower-2", "ok", t0 + i * DAY, "velocity_rms", 1.0);
    cr_assert_eq(sqlite3_exec(db, "COMMIT", NULL, NULL, NULL), SQLITE_OK);
}

static void drop(void)
{
    sqlite3_close(db);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    cr_assert_eq(system(cmd), 0);
}

static vb_store *open_ro(void)
{
    vb_store *s;
    vb_error err;
    cr_assert_eq(vb_store_open(path, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    return s;
}

static void query(vb_store *s, const char *m, const char *p, const char *q, long long since,
                  vb_trend *t)
{
    vb_error err;
    cr_assert_eq(vb_trend_query(s, m, p, q, since, t, &err), VB_OK, "%s", err.message);
}

TestSuite(trend, .init = fill, .fini = drop);

/* The line reaches the alert limit 2.0 RATE-days after the fifth measurement:
 * the first weekly measurement at or past it is the first in alert. */
Test(trend, linear_rise_states)
{
    vb_store *s = open_ro();
    vb_trend t;
    query(s, "fan-1", "lin", "envelope_bpfo", LLONG_MIN, &t);
    cr_assert_eq(t.n, 16);
    cr_assert_str_eq(t.unit, "m/s^2");
    cr_assert(t.limits.has_absolute && t.limits.has_baseline && !t.limits.has_iso);
    cr_assert_str_eq(t.limits.absolute_source, "point");
    check_close(t.limits.baseline, 1.0, 0, 1e-15);
    int first_alert = 4 + (int)ceil((2.0 - 1.0) / RATE / 7.0);
    int first_both = 4 + (int)ceil((2.5 - 1.0) / RATE / 7.0);
    for (size_t i = 0; i < t.n; i++) {
        cr_assert_eq(t.samples[i].taken_s, t0 + (long long)i * 7 * DAY);
        check_close(t.samples[i].value, lin_value((int)i), 1e-15, 0);
        vb_alarm_state want = (int)i >= first_alert ? VB_ALARM_ALERT : VB_ALARM_OK;
        cr_assert_eq(t.samples[i].state, want, "sample %zu", i);
        unsigned by = (int)i >= first_both    ? VB_ALARM_BY_ABSOLUTE | VB_ALARM_BY_BASELINE
                      : (int)i >= first_alert ? VB_ALARM_BY_ABSOLUTE
                                              : 0;
        cr_assert_eq(t.samples[i].by, by, "sample %zu", i);
    }
    vb_trend_free(&t);
    /* --since: the states are those of the whole history */
    query(s, "fan-1", "lin", "envelope_bpfo", t0 + 7 * 7 * DAY, &t);
    cr_assert_eq(t.n, 9);
    cr_assert_eq(t.samples[0].taken_s, t0 + 7 * 7 * DAY);
    cr_assert_eq(t.samples[1].state, VB_ALARM_ALERT);
    vb_trend_free(&t);
    vb_store_close(s);
}

/* The projection of exactly linear data is the line's own crossing of danger. */
Test(trend, projection_exact_line)
{
    vb_store *s = open_ro();
    vb_trend t;
    query(s, "fan-1", "lin", "envelope_bpfo", LLONG_MIN, &t);
    const vb_trend_projection *p = &t.projection;
    cr_assert(p->valid);
    cr_assert_eq(p->n_fit, VB_TREND_FIT_MAX);
    check_close(p->slope_per_day, RATE, 1e-12, 0);
    check_close(p->danger, 4.0, 0, 0);
    double cross = (double)(t0 + 4 * 7 * DAY) + (4.0 - 1.0) / RATE * DAY;
    check_close((double)p->danger_s, cross, 0, 1.0);
    check_close((double)p->danger_early_s, cross, 0, 1.0);
    check_close((double)p->danger_late_s, cross, 0, 1.0);
    vb_trend_free(&t);
    vb_store_close(s);
}

/* The regression in closed form: b = Sxy/Sxx, s^2 = SSE/(k-2), se = s/sqrt(Sxx),
 * the crossing pivoted about the centroid with b +- t se. */
static void closed_form(int k, const double *x, const double *y, double tq, double danger,
                        double *cross, double *early, double *late)
{
    double xm = 0, ym = 0, sxx = 0, sxy = 0, sse = 0;
    for (int i = 0; i < k; i++)
        xm += x[i] / k, ym += y[i] / k;
    for (int i = 0; i < k; i++)
        sxx += (x[i] - xm) * (x[i] - xm), sxy += (x[i] - xm) * (y[i] - ym);
    double b = sxy / sxx;
    for (int i = 0; i < k; i++)
        sse += pow(y[i] - ym - b * (x[i] - xm), 2);
    double se = sqrt(sse / (k - 2) / sxx);
    *cross = xm + (danger - ym) / b;
    *early = xm + (danger - ym) / (b + tq * se);
    *late = b - tq * se > 0 ? xm + (danger - ym) / (b - tq * se) : INFINITY;
}

/* Noisy rises with 3, 4 and 8 points in the fit: the interval against the
 * closed form, containing the estimate, and narrower with more points. */
Test(trend, projection_interval)
{
    /* t_{0.95, nu}, nu = 1, 2, 6: NIST/SEMATECH e-Handbook 1.3.6.7.2 */
    const int ks[3] = {3, 4, 8};
    const double tq[3] = {6.314, 2.920, 1.943};
    double width_prev = INFINITY;
    for (int c = 0; c < 3; c++) {
        int k = ks[c];
        const char *pname = "tie"; /* one fresh accel_band_10_1000 history per case */
        sqlite3_exec(db, "DELETE FROM value WHERE quantity = 'accel_band_10_1000'", NULL, NULL,
                     NULL);
        double x[8], y[8];
        long long last = t0 + (5 + k - 1) * 5 * DAY;
        for (int i = 0; i < 5 + k; i++) {
            double v = i < 5 ? 0.7 : 0.7 + 0.0213 * 5 * (i - 4) + 0.013 * sin(2.385 * i);
            add("fan-1", pname, t0 + i * 5 * DAY, "accel_band_10_1000", v);
            if (i >= 5) x[i - 5] = (double)(t0 + i * 5 * DAY - last) / DAY, y[i - 5] = v;
        }
        vb_store *s = open_ro();
        vb_trend t;
        query(s, "fan-1", pname, "accel_band_10_1000", LLONG_MIN, &t);
        const vb_trend_projection *p = &t.projection;
        cr_assert(p->valid, "k = %d", k);
        cr_assert_eq(p->n_fit, (size_t)k);
        check_close(p->danger, 5 * 0.7, 1e-15, 0); /* baseline danger: 5 x median */
        double cross, early, late;
        closed_form(k, x, y, tq[c], p->danger, &cross, &early, &late);
        check_close((double)p->danger_s, (double)last + cross * DAY, 0, 1.0);
        check_close((double)p->danger_early_s, (double)last + early * DAY, 0, 2e-3 * DAY);
        if (isfinite(late) && (double)last + late * DAY < 2.5e11)
            check_close((double)p->danger_late_s, (double)last + late * DAY, 0,
                        2e-3 * (late - early) * DAY + 2e-3 * DAY);
        else
            cr_assert_eq(p->danger_late_s, LLONG_MAX);
        cr_assert(p->danger_early_s <= p->danger_s && p->danger_s <= p->danger_late_s);
        double width = (double)p->danger_late_s - (double)p->danger_early_s;
        cr_assert_lt(width, width_prev, "k = %d: width %g, before %g", k, width, width_prev);
        width_prev = width;
        vb_trend_free(&t);
        vb_store_close(s);
    }
}

Test(trend, step_against_baseline)
{
    vb_store *s = open_ro();
    vb_trend t;
    query(s, "fan-1", "step", "order_1x", LLONG_MIN, &t);
    cr_assert(!t.limits.has_absolute && t.limits.has_baseline);
    cr_assert_eq(t.limits.baseline_count, 5);
    check_close(t.limits.baseline, 0.85, 1e-15, 0); /* median of .82 .91 .77 .88 .85 */
    check_close(t.limits.baseline_alert, 2.5 * 0.85, 1e-15, 0);
    check_close(t.limits.baseline_danger, 5 * 0.85, 1e-15, 0);
    const vb_alarm_state want[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 2};
    cr_assert_eq(t.n, 11);
    for (size_t i = 0; i < t.n; i++) {
        cr_assert_eq(t.samples[i].state, want[i], "sample %zu", i);
        cr_assert_eq(t.samples[i].by, want[i] ? (unsigned)VB_ALARM_BY_BASELINE : 0u);
    }
    /* already in danger: no projection */
    cr_assert(!t.projection.valid);
    vb_trend_free(&t);
    vb_store_close(s);
}

Test(trend, iso_zones)
{
    vb_store *s = open_ro();
    vb_trend t;
    query(s, "blower-2", "iso1", "velocity_rms", LLONG_MIN, &t);
    cr_assert(t.limits.has_iso && t.limits.has_absolute);
    cr_assert_str_eq(t.limits.absolute_source, "iso");
    check_close(t.limits.iso_ab, 3.5, 0, 0); /* group 1 flexible, ISO 10816-3 Table A.1 */
    check_close(t.limits.alert, 7.1, 0, 0);
    check_close(t.limits.danger, 11.0, 0, 0);
    const vb_alarm_state want1[] = {0, 0, 0, 1, 2}; /* a boundary value is in the higher zone */
    for (size_t i = 0; i < t.n; i++)
        cr_assert_eq(t.samples[i].state, want1[i], "sample %zu", i);
    vb_trend_free(&t);
    query(s, "fan-1", "iso2", "velocity_rms", LLONG_MIN, &t);
    check_close(t.limits.iso_ab, 1.4, 0, 0); /* group 2 rigid */
    check_close(t.limits.alert, 2.8, 0, 0);
    check_close(t.limits.danger, 4.5, 0, 0);
    cr_assert(!t.limits.has_baseline); /* three measurements, fewer than the count of 5 */
    const vb_alarm_state want2[] = {0, 1, 2};
    for (size_t i = 0; i < t.n; i++)
        cr_assert_eq(t.samples[i].state, want2[i], "sample %zu", i);
    vb_trend_free(&t);
    vb_store_close(s);
}

Test(trend, broken_run)
{
    vb_store *s = open_ro();
    vb_trend t;
    query(s, "fan-1", "run", "accel_rms", LLONG_MIN, &t);
    const vb_alarm_state want[] = {0, 0, 0, 0, 0, 1, 1, 0, 1, 1};
    for (size_t i = 0; i < t.n; i++)
        cr_assert_eq(t.samples[i].state, want[i], "sample %zu", i);
    vb_trend_free(&t);
    vb_alarm *a;
    size_t n;
    vb_error err;
    cr_assert_eq(vb_alarms_current(s, "fan-1", &a, &n, &err), VB_OK, "%s", err.message);
    int found = 0;
    for (size_t i = 0; i < n; i++)
        if (strcmp(a[i].point, "run") == 0) {
            found = 1;
            cr_assert_eq(a[i].since_s, t0 + 8 * 10 * DAY); /* after the OK one, not the first */
            cr_assert_eq(a[i].taken_s, t0 + 9 * 10 * DAY);
            cr_assert_eq(a[i].state, VB_ALARM_ALERT);
        }
    cr_assert(found);
    vb_alarms_free(a);
    vb_store_close(s);
}

/* Worst first by value / danger; equal ratios by machine, point, quantity. */
Test(trend, alarms_order)
{
    vb_store *s = open_ro();
    vb_alarm *a;
    size_t n;
    vb_error err;
    cr_assert_eq(vb_alarms_current(s, NULL, &a, &n, &err), VB_OK, "%s", err.message);
    const char *want[][3] = {{"fan-1", "step", "order_1x"},        /* 4.3 / 4.25 */
                             {"blower-2", "iso1", "velocity_rms"}, /* 11 / 11 */
                             {"fan-1", "iso2", "velocity_rms"},    /* 4.5 / 4.5 */
                             {"fan-1", "lin", "envelope_bpfo"},    /* 3.9645 / 4 */
                             {"fan-1", "run", "accel_rms"},        /* 3.6 / 6 */
                             {"fan-1", "tie", "accel_rms"}};       /* 3.6 / 6 */
    cr_assert_eq(n, 6);
    for (size_t i = 0; i < n; i++) {
        cr_assert_str_eq(a[i].machine, want[i][0], "alarm %zu", i);
        cr_assert_str_eq(a[i].point, want[i][1], "alarm %zu", i);
        cr_assert_str_eq(a[i].quantity, want[i][2], "alarm %zu", i);
        if (i) cr_assert_geq(a[i - 1].ratio, a[i].ratio);
        check_close(a[i].ratio, a[i].value / a[i].danger, 1e-15, 0);
    }
    check_close(a[0].ratio, 4.3 / 4.25, 1e-15, 0);
    cr_assert_eq(a[0].state, VB_ALARM_DANGER);
    cr_assert_eq(a[0].since_s, t0 + 8 * 14 * DAY); /* the step: alert, then danger */
    cr_assert_eq(a[1].since_s, t0 + 3 * DAY);
    cr_assert_eq(a[2].since_s, t0 + 1 * DAY);
    int first_alert = 4 + (int)ceil((2.0 - 1.0) / RATE / 7.0);
    cr_assert_eq(a[3].since_s, t0 + first_alert * 7 * DAY);
    cr_assert_eq(a[3].by, VB_ALARM_BY_ABSOLUTE | VB_ALARM_BY_BASELINE);
    check_close(a[3].danger, 4.0, 0, 0);
    vb_alarms_free(a);
    cr_assert_eq(vb_alarms_current(s, "blower-2", &a, &n, &err), VB_OK, "%s", err.message);
    cr_assert_eq(n, 1);
    cr_assert_str_eq(a[0].point, "iso1");
    vb_alarms_free(a);
    vb_store_close(s);
}

Test(trend, unknown_names)
{
    vb_store *s = open_ro();
    vb_trend t;
    vb_error err;
    cr_assert_eq(vb_trend_query(s, "pump-9", "lin", "velocity_rms", LLONG_MIN, &t, &err),
                 VB_EINVAL);
    cr_assert(strstr(err.message, "pump-9") && strstr(err.message, "fan-1"), "%s", err.message);
    cr_assert_eq(vb_trend_query(s, "fan-1", "NDE-H", "velocity_rms", LLONG_MIN, &t, &err),
                 VB_EINVAL);
    cr_assert(strstr(err.message, "NDE-H") && strstr(err.message, "lin"), "%s", err.message);
    cr_assert_eq(vb_trend_query(s, "fan-1", "lin", "velocity", LLONG_MIN, &t, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "velocity_rms"), "%s", err.message);
    vb_alarm *a;
    size_t n;
    cr_assert_eq(vb_alarms_current(s, "pump-9", &a, &n, &err), VB_EINVAL);
    /* a known quantity with no rows: an empty trend */
    query(s, "fan-1", "lin", "gmf", LLONG_MIN, &t);
    cr_assert_eq(t.n, 0);
    cr_assert(!t.projection.valid);
    vb_trend_free(&t);
    vb_store_close(s);
}

/* Every trend query is a search of the covering index, never a table scan. */
Test(trend, covering_index)
{
    const char *sql[] = {TREND_SQL_COUNT,        TREND_SQL_COUNT_BEFORE, TREND_SQL_BASELINE,
                         TREND_SQL_SAMPLES,      TREND_SQL_LATEST,       TREND_SQL_NEWEST,
                         TREND_SQL_NEXT_QUANTITY};
    for (size_t i = 0; i < sizeof sql / sizeof *sql; i++) {
        char eq[512];
        snprintf(eq, sizeof eq, "EXPLAIN QUERY PLAN %s", sql[i]);
        sqlite3_stmt *q;
        cr_assert_eq(sqlite3_prepare_v2(db, eq, -1, &q, NULL), SQLITE_OK, "%s", sqlite3_errmsg(db));
        char plan[1024] = "";
        while (sqlite3_step(q) == SQLITE_ROW) {
            strncat(plan, (const char *)sqlite3_column_text(q, 3), sizeof plan - strlen(plan) - 2);
            strcat(plan, ";");
        }
        sqlite3_finalize(q);
        cr_assert(strstr(plan, "SEARCH value USING COVERING INDEX value_trend"), "%s: %s", sql[i],
                  plan);
        cr_assert(!strstr(plan, "SCAN") && !strstr(plan, "TEMP B-TREE"), "%s: %s", sql[i], plan);
    }
}

/* The route's baseline block: 4 measurements (an even count: the mean of the
 * middle two), alert at 1.6 x, danger at 3.2 x. */
Test(trend, route_baseline_settings)
{
    char other[80];
    snprintf(other, sizeof other, "%s/b.db", dir);
    static const char text[] = "baseline: {count: 4, alert: 1.6, danger: 3.2}\n"
                               "machines:\n"
                               "  - name: fan-1\n"
                               "    points:\n"
                               "      - {name: step, direction: vertical, units: m/s2}\n";
    create(other, text);
    sqlite3_close(db);
    cr_assert_eq(sqlite3_open(other, &db), SQLITE_OK);
    const double v[] = {0.82, 0.91, 0.77, 0.88, 1.5, 2.9};
    for (int i = 0; i < 6; i++)
        add("fan-1", "step", t0 + i * DAY, "order_1x", v[i]);
    vb_store *s;
    vb_error err;
    cr_assert_eq(vb_store_open(other, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    vb_trend t;
    query(s, "fan-1", "step", "order_1x", LLONG_MIN, &t);
    cr_assert_eq(t.limits.baseline_count, 4);
    double med = 0.5 * (0.82 + 0.88); /* sorted .77 .82 .88 .91 */
    check_close(t.limits.baseline, med, 1e-15, 0);
    check_close(t.limits.baseline_alert, 1.6 * med, 1e-15, 0);
    check_close(t.limits.baseline_danger, 3.2 * med, 1e-15, 0);
    cr_assert_eq(t.samples[4].state, VB_ALARM_ALERT);  /* 1.5 >= 1.36 */
    cr_assert_eq(t.samples[5].state, VB_ALARM_DANGER); /* 2.9 >= 2.72 */
    vb_trend_free(&t);
    vb_store_close(s);
}

/* Every allocation of a query made to fail in turn: VB_ENOMEM, nothing leaked
 * (ASan), and the query succeeds once none fails. */
Test(trend, fault_injection)
{
    vb_store *s = open_ro();
    for (long k = 1;; k++) {
        vb_trend t;
        vb_error err;
        vb_alloc_fail_at(k, 0);
        int st = vb_trend_query(s, "fan-1", "lin", "envelope_bpfo", LLONG_MIN, &t, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(st, VB_OK, "%s", err.message);
            cr_assert_eq(t.n, 16);
            vb_trend_free(&t);
            break;
        }
        cr_assert_eq(st, VB_ENOMEM, "allocation %ld: status %d (%s)", k, st, err.message);
        cr_assert(k < 1000);
    }
    for (long k = 1;; k++) {
        vb_alarm *a;
        size_t n;
        vb_error err;
        vb_alloc_fail_at(k, 0);
        int st = vb_alarms_current(s, NULL, &a, &n, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(st, VB_OK, "%s", err.message);
            cr_assert_eq(n, 6);
            vb_alarms_free(a);
            break;
        }
        cr_assert_eq(st, VB_ENOMEM, "allocation %ld: status %d (%s)", k, st, err.message);
        cr_assert(k < 1000);
    }
    vb_store_close(s);
}
