/*
 * test_store_schema.c: the store's schema and time stamps (vibra/store/store.h):
 * ISO 8601 stamps against day counts worked by hand (1970-01-01 is day 0,
 * 2000-03-01 day 11017, leap-year rules of the Gregorian calendar) and a
 * round trip over four centuries; a store created from a route holds its
 * machines, points and resolved limits, opens read-only, refuses an existing
 * file, a non-database and a newer schema.
 */
#define _POSIX_C_SOURCE 200809L
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "vibra/vibra.h"

static long long stamp(const char *t)
{
    long long s = 0;
    char c[20];
    vb_error err;
    cr_assert_eq(vb_time_parse(t, &s, c, &err), VB_OK, "%s: %s", t, err.message);
    return s;
}

Test(store_time, known_days)
{
    cr_assert_eq(stamp("1970-01-01T00:00:00"), 0);
    cr_assert_eq(stamp("1970-01-02"), 86400);
    cr_assert_eq(stamp("2000-03-01"), 11017LL * 86400); /* 30 years + 7 leap days + 59 */
    cr_assert_eq(stamp("2026-03-15T10:00:00"), stamp("2026-03-15T10-00-00"));
    cr_assert_eq(stamp("2026-03-15 10:00:00Z"), stamp("2026-03-15") + 36000);
    cr_assert_eq(stamp("2024-02-29") + 86400, stamp("2024-03-01"));
    cr_assert_eq(stamp("1969-12-31T23:59:59"), -1);
}

Test(store_time, round_trip)
{
    for (long long d = -146097; d <= 146097; d += 37) {
        long long s = d * 86400 + (d % 86400 + 86400) % 86400;
        char t[20], c[20];
        vb_time_format(s, t);
        long long back;
        vb_error err;
        cr_assert_eq(vb_time_parse(t, &back, c, &err), VB_OK, "%s: %s", t, err.message);
        cr_assert_eq(back, s, "%s", t);
        cr_assert_str_eq(c, t);
    }
}

Test(store_time, refused)
{
    const char *bad[] = {"",           "2026-3-15",           "2026-02-29",
                         "2100-02-29", "2026-13-01",          "2026-04-31",
                         "2026-03-15T24:00:00", "2026-03-15T10:60:00", "2026-03-15T10:00",
                         "2026-03-15T10:00-00", "2026-03-15x", "2026-03-15T10:00:00+01"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        long long s;
        vb_error err;
        cr_assert_eq(vb_time_parse(bad[i], &s, NULL, &err), VB_EINVAL, "'%s' accepted", bad[i]);
        cr_assert(strstr(err.message, "ISO 8601"), "%s", err.message);
    }
}

/* A route of one machine with two points. */
static const char route_text[] =
    "machines:\n"
    "  - name: pump-3\n"
    "    rpm: 1480\n"
    "    iso_group: 2\n"
    "    foundation: rigid\n"
    "    bearings:\n"
    "      DE: {orders: {bpfo: 3.05, bpfi: 4.95, bsf: 1.99, ftf: 0.38}}\n"
    "    limits: {velocity_rms: {alert: 2.8, danger: 4.5}, envelope_bpfo: {alert: 1, danger: 2}}\n"
    "    points:\n"
    "      - {name: DE-H, location: drive end, direction: horizontal, bearing: DE, units: m/s2,\n"
    "         sensitivity: 1.0, limits: {velocity_rms: {alert: 3.0, danger: 6.0}}}\n"
    "      - {name: NDE-V, direction: vertical, units: m/s2, sensitivity: 0.0102}\n";

static int count(sqlite3 *db, const char *sql)
{
    sqlite3_stmt *q;
    cr_assert_eq(sqlite3_prepare_v2(db, sql, -1, &q, NULL), SQLITE_OK, "%s", sql);
    cr_assert_eq(sqlite3_step(q), SQLITE_ROW);
    int n = sqlite3_column_int(q, 0);
    sqlite3_finalize(q);
    return n;
}

Test(store_schema, create_open)
{
    char dir[] = "/tmp/vibra_store_XXXXXX", path[64], junk[64];
    cr_assert(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/s.db", dir);
    vb_error err;
    const char *text = route_text;
    cr_assert_eq(vb_store_create(path, text, strlen(text), "route.yaml", &err), VB_OK, "%s",
                 err.message);
    cr_assert_eq(vb_store_create(path, text, strlen(text), "route.yaml", &err), VB_EINVAL);
    cr_assert(strstr(err.message, "already exists"), "%s", err.message);
    vb_store *s;
    cr_assert_eq(vb_store_open(path, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_store_schema_version(s), VB_STORE_SCHEMA_VERSION);
    vb_store_close(s);
    sqlite3 *db;
    cr_assert_eq(sqlite3_open(path, &db), SQLITE_OK);
    cr_assert_eq(count(db, "SELECT count(*) FROM point"), 2);
    /* the point's own velocity limit wins, the machine's bpfo limit is inherited */
    cr_assert_eq(count(db, "SELECT count(*) FROM alarm_limit WHERE quantity = 'velocity_rms' "
                           "AND alert = 3.0 AND source = 'point'"), 1);
    cr_assert_eq(count(db, "SELECT count(*) FROM alarm_limit WHERE source = 'machine'"), 3);
    cr_assert_eq(sqlite3_exec(db, "PRAGMA user_version = 3", NULL, NULL, NULL), SQLITE_OK);
    sqlite3_close(db);
    cr_assert_eq(vb_store_open(path, 0, &s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "newer"), "%s", err.message);
    snprintf(junk, sizeof junk, "%s/junk.db", dir);
    FILE *f = fopen(junk, "w");
    fputs("not a database at all\n", f);
    fclose(f);
    cr_assert_eq(vb_store_open(junk, 0, &s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "not a vibra store"), "%s", err.message);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    cr_assert_eq(system(cmd), 0);
}
