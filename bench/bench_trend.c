/*
 * bench_trend.c: trend queries over a million stored value rows (issue 16,
 * item 8: "trend queries over a million stored rows answer in under 50 ms
 * with the indexes the store creates").
 *
 *   bench_trend [M] [DIR]   a store of 50 points x 4 quantities x M
 *                           measurements (default M = 5000: 1 000 000 value
 *                           rows), inserted in one transaction, in DIR
 *                           (default /tmp)
 *
 * Prints wall-clock seconds (best of 5) of vb_trend_query for one point and
 * quantity (M samples, limits, baseline and projection), the same with
 * --since the last tenth, and vb_alarms_current over all 200 series; then
 * drops the value_trend index and times the trend queries again for
 * comparison (the alarm list without the index is skipped: each of its 200
 * series is then a table scan, 84 s measured once on the machine of
 * docs/trend.md). The store is removed after. Also the CPU line (bench_cpu.h).
 */
#define _POSIX_C_SOURCE 200809L
#include <limits.h>
#include <math.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench_cpu.h"
#include "vibra/vibra.h"

#define NPOINT 50
#define DAY    86400LL

static const char *const quantity[4] = {"velocity_rms", "accel_rms", "envelope_bpfo", "order_1x"};

static double wall(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The route: one pump with a bearing and NPOINT points P00, P01, ... */
static const char *route_text(void)
{
    static char t[128 * NPOINT + 512];
    size_t n = (size_t)snprintf(t, sizeof t,
                                "machines:\n  - name: pump-1\n    rpm: 1480\n    iso_group: 2\n"
                                "    bearings:\n      DE: {orders: {bpfo: 3.05, bpfi: 4.95, "
                                "bsf: 1.99, ftf: 0.38}}\n    points:\n");
    for (int i = 0; i < NPOINT; i++)
        n += (size_t)snprintf(t + n, sizeof t - n,
                              "      - {name: P%02d, direction: horizontal, bearing: DE, "
                              "units: m/s2, sensitivity: 1}\n",
                              i);
    return t;
}

static int must(int rc, sqlite3 *db, const char *what)
{
    if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW) {
        fprintf(stderr, "bench_trend: %s: %s\n", what, sqlite3_errmsg(db));
        exit(1);
    }
    return rc;
}

/* M measurements a point, every 2 hours (M = 5000: 14 months). */
static void fill(const char *path, long m)
{
    sqlite3 *db;
    must(sqlite3_open(path, &db), db, "open");
    must(sqlite3_exec(db, "PRAGMA journal_mode=WAL; BEGIN", NULL, NULL, NULL), db, "begin");
    sqlite3_stmt *qm, *qv;
    must(sqlite3_prepare_v2(db,
                            "INSERT INTO measurement(point_id, taken, taken_s, fs_hz, "
                            "n_samples, units, source, sha256, keep, added) VALUES (?, ?, ?, "
                            "25600, 25600, 'm/s^2', 'bench', ?, 'reference', "
                            "'2026-01-01T00:00:00')",
                            -1, &qm, NULL),
         db, "prepare");
    must(sqlite3_prepare_v2(db, "INSERT INTO value VALUES (?, ?, ?, ?, ?)", -1, &qv, NULL), db,
         "prepare");
    long long t0 = 1767600000LL;
    unsigned long long serial = 0;
    for (long k = 0; k < m; k++)
        for (int p = 1; p <= NPOINT; p++) {
            long long t = t0 + k * 7200 + p;
            char taken[20], sha[65];
            vb_time_format(t, taken);
            snprintf(sha, sizeof sha, "%064llu", ++serial);
            sqlite3_bind_int(qm, 1, p);
            sqlite3_bind_text(qm, 2, taken, -1, SQLITE_STATIC);
            sqlite3_bind_int64(qm, 3, t);
            sqlite3_bind_text(qm, 4, sha, -1, SQLITE_STATIC);
            must(sqlite3_step(qm), db, "measurement");
            sqlite3_reset(qm);
            long long id = sqlite3_last_insert_rowid(db);
            /* a slow rise on every 7th point, noise elsewhere */
            double grow = p % 7 == 0 ? 1.0 + 3.0 * (double)k / (double)m : 1.0;
            for (int q = 0; q < 4; q++) {
                sqlite3_bind_int64(qv, 1, id);
                sqlite3_bind_int(qv, 2, p);
                sqlite3_bind_text(qv, 3, quantity[q], -1, SQLITE_STATIC);
                sqlite3_bind_int64(qv, 4, t);
                sqlite3_bind_double(qv, 5, grow * (1.0 + 0.1 * sin(0.37 * (double)k + q + p)));
                must(sqlite3_step(qv), db, "value");
                sqlite3_reset(qv);
            }
        }
    sqlite3_finalize(qm);
    sqlite3_finalize(qv);
    must(sqlite3_exec(db, "COMMIT", NULL, NULL, NULL), db, "commit");
    sqlite3_close(db);
}

/* Best of 5 wall-clock seconds of one trend query and of the alarm list. */
static void time_queries(const char *path, const char *label, long long since, int alarms)
{
    vb_store *s;
    vb_error err;
    if (vb_store_open(path, VB_STORE_READ_ONLY, &s, &err)) {
        fprintf(stderr, "bench_trend: %s\n", err.message);
        exit(1);
    }
    double best[3] = {INFINITY, INFINITY, INFINITY};
    size_t n[3] = {0, 0, 0};
    for (int r = 0; r < 5; r++) {
        for (int c = 0; c < 2; c++) {
            vb_trend t;
            double a = wall();
            if (vb_trend_query(s, "pump-1", "P07", "velocity_rms", c ? since : LLONG_MIN, &t,
                               &err)) {
                fprintf(stderr, "bench_trend: %s\n", err.message);
                exit(1);
            }
            double e = wall() - a;
            if (e < best[c]) best[c] = e;
            n[c] = t.n;
            vb_trend_free(&t);
        }
        if (!alarms) continue;
        vb_alarm *al;
        double a = wall();
        if (vb_alarms_current(s, NULL, &al, &n[2], &err)) {
            fprintf(stderr, "bench_trend: %s\n", err.message);
            exit(1);
        }
        double e = wall() - a;
        if (e < best[2]) best[2] = e;
        vb_alarms_free(al);
    }
    vb_store_close(s);
    printf("%-14s trend_query_s %.6f (%zu samples)  since_s %.6f (%zu)", label, best[0], n[0],
           best[1], n[1]);
    if (alarms)
        printf("  alarms_s %.6f (%zu alarms)\n", best[2], n[2]);
    else
        printf("  alarms_s skipped (one series scan each: ~200 x trend_query_s)\n");
}

int main(int argc, char **argv)
{
    long m = argc > 1 ? strtol(argv[1], NULL, 10) : 5000;
    const char *dir = argc > 2 ? argv[2] : "/tmp";
    if (m < 10) m = 10;
    bench_cpu_print(stdout);
    char path[512];
    snprintf(path, sizeof path, "%s/bench_trend_%ld.db", dir, (long)getpid());
    vb_error err;
    const char *text = route_text();
    if (vb_store_create(path, text, strlen(text), "bench", &err)) {
        fprintf(stderr, "bench_trend: %s\n", err.message);
        return 1;
    }
    double a = wall();
    fill(path, m);
    printf("store          %ld measurements, %ld value rows inserted in %.2f s (one "
           "transaction)\n",
           m * NPOINT, 4 * m * NPOINT, wall() - a);
    long long since = 1767600000LL + (long long)(0.9 * (double)m) * 7200;
    time_queries(path, "with index", since, 1);
    sqlite3 *db;
    sqlite3_open(path, &db);
    must(sqlite3_exec(db, "DROP INDEX value_trend", NULL, NULL, NULL), db, "drop index");
    sqlite3_close(db);
    time_queries(path, "without index", since, 0);
    char wal[600];
    unlink(path);
    snprintf(wal, sizeof wal, "%s-wal", path);
    unlink(wal);
    snprintf(wal, sizeof wal, "%s-shm", path);
    unlink(wal);
    return 0;
}
