/*
 * store_add.c: storing one analysed measurement (vb_store_add).
 *
 * Everything a measurement brings (its measurement row, one value row per
 * quantity with the point and time copied for the trend index, its findings,
 * its velocity spectrum and, with keep_raw, its samples) is written in one
 * transaction: BEGIN IMMEDIATE takes the write lock before anything is read,
 * so the duplicate test (sha256) and the insert cannot race another writer,
 * and a process killed at any point leaves the measurement fully stored or
 * absent (SQLite's WAL journal). Any error rolls the transaction back, so the
 * database is unchanged.
 *
 * Concurrent writers: the connection's busy timeout (STORE_BUSY_MS) makes
 * SQLite wait for the lock; when BEGIN IMMEDIATE or COMMIT still reports
 * SQLITE_BUSY, the step is retried (store_exec_retry, store_impl.h). Every value from the caller is bound as a parameter; no SQL is
 * built from user text.
 *
 * Blobs are little-endian whatever the host: spectrum amplitudes as IEEE
 * float32 (mm/s RMS per line), raw samples as IEEE float64 (SI units).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "store_impl.h"
#include "vibra/base/alloc.h"

static int prepare(vb_store *s, const char *sql, sqlite3_stmt **q, vb_error *err)
{
    if (sqlite3_prepare_v2(s->db, sql, -1, q, NULL) == SQLITE_OK) return VB_OK;
    *q = NULL;
    return store_fail(s, "preparing a statement", err);
}

/* Step an INSERT to its end; VB_EIO with the connection's message otherwise. */
static int step_done(vb_store *s, sqlite3_stmt *q, const char *doing, vb_error *err)
{
    int rc = sqlite3_step(q);
    sqlite3_reset(q);
    sqlite3_clear_bindings(q);
    return rc == SQLITE_DONE ? VB_OK : store_fail(s, doing, err);
}

static void bind_opt_text(sqlite3_stmt *q, int i, const char *t)
{
    if (t)
        sqlite3_bind_text(q, i, t, -1, SQLITE_TRANSIENT);
    else
        sqlite3_bind_null(q, i);
}

static void bind_pos(sqlite3_stmt *q, int i, double x)
{
    if (x > 0 && isfinite(x))
        sqlite3_bind_double(q, i, x);
    else
        sqlite3_bind_null(q, i);
}

/* The route's file name as the store keeps it (into buf). */
static void route_file(vb_store *s, char *buf, size_t n)
{
    sqlite3_stmt *q = NULL;
    snprintf(buf, n, "%s", "the route");
    if (sqlite3_prepare_v2(s->db, "SELECT value FROM meta WHERE key = 'route_file'", -1, &q,
                           NULL) == SQLITE_OK &&
        sqlite3_step(q) == SQLITE_ROW && sqlite3_column_text(q, 0) && sqlite3_column_text(q, 0)[0])
        snprintf(buf, n, "route '%s'", (const char *)sqlite3_column_text(q, 0));
    sqlite3_finalize(q);
}

/* The names of sql's first column, ", "-separated, into buf (cut to n). */
static void name_list(vb_store *s, const char *sql, const char *bound, char *buf, size_t n)
{
    sqlite3_stmt *q = NULL;
    size_t used = 0;
    buf[0] = '\0';
    if (sqlite3_prepare_v2(s->db, sql, -1, &q, NULL) != SQLITE_OK) return;
    if (bound) sqlite3_bind_text(q, 1, bound, -1, SQLITE_TRANSIENT);
    while (sqlite3_step(q) == SQLITE_ROW && used + 1 < n) {
        const char *t = (const char *)sqlite3_column_text(q, 0);
        int w = snprintf(buf + used, n - used, "%s%s", used ? ", " : "", t ? t : "");
        if (w < 0) break;
        used += (size_t)w < n - used ? (size_t)w : n - used - 1;
    }
    sqlite3_finalize(q);
}

/* The point's id and units; VB_EINVAL naming the machine or point and the
 * route when either is absent. */
static int find_point(vb_store *s, const vb_store_entry *e, long long *point_id, char *units,
                      size_t n_units, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s,
                     "SELECT p.id, p.units FROM point p JOIN machine m ON m.id = p.machine_id "
                     "WHERE m.name = ?1 AND p.name = ?2",
                     &q, err);
    if (st) return st;
    sqlite3_bind_text(q, 1, e->machine, -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(q, 2, e->point, -1, SQLITE_TRANSIENT);
    int rc = sqlite3_step(q);
    if (rc == SQLITE_ROW) {
        *point_id = sqlite3_column_int64(q, 0);
        snprintf(units, n_units, "%s", (const char *)sqlite3_column_text(q, 1));
    }
    sqlite3_finalize(q);
    if (rc == SQLITE_ROW) return VB_OK;
    if (rc != SQLITE_DONE) return store_fail(s, "looking up the point", err);
    char route[VB_ERROR_FILE_MAX + 16], names[256];
    route_file(s, route, sizeof route);
    name_list(s, "SELECT name FROM machine WHERE name = ?1", e->machine, names, sizeof names);
    if (!names[0]) {
        name_list(s, "SELECT name FROM machine ORDER BY id", NULL, names, sizeof names);
        vb_error_set(err, VB_EINVAL, "machine '%s' is not on %s of store '%s' (machines: %s)",
                     e->machine, route, s->path, names[0] ? names : "none");
        vb_error_locate(err, NULL, 0, 0, "machine");
        return VB_EINVAL;
    }
    name_list(s,
              "SELECT p.name FROM point p JOIN machine m ON m.id = p.machine_id "
              "WHERE m.name = ?1 ORDER BY p.id",
              e->machine, names, sizeof names);
    vb_error_set(err, VB_EINVAL, "point '%s' is not on machine '%s' of %s (points: %s)", e->point,
                 e->machine, route, names[0] ? names : "none");
    vb_error_locate(err, NULL, 0, 0, "point");
    return VB_EINVAL;
}

/* The id of a measurement with this hash, or 0. */
static int find_sha(vb_store *s, const char *sha, long long *id, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s, "SELECT id FROM measurement WHERE sha256 = ?1", &q, err);
    if (st) return st;
    sqlite3_bind_text(q, 1, sha, -1, SQLITE_TRANSIENT);
    int rc = sqlite3_step(q);
    *id = rc == SQLITE_ROW ? sqlite3_column_int64(q, 0) : 0;
    sqlite3_finalize(q);
    return rc == SQLITE_ROW || rc == SQLITE_DONE ? VB_OK
                                                 : store_fail(s, "looking up the hash", err);
}

static int insert_measurement(vb_store *s, const vb_store_entry *e, long long point_id,
                              const char *units, const char *taken, long long taken_s,
                              long long *id, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s,
                     "INSERT INTO measurement(point_id, taken, taken_s, rpm, shaft_hz, fs_hz, "
                     "n_samples, units, zone, source, sha256, keep, added) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)",
                     &q, err);
    if (st) return st;
    const vb_measure *r = e->result;
    char zone[2] = {r->zone, '\0'}, added[20];
    vb_time_format((long long)time(NULL), added);
    sqlite3_bind_int64(q, 1, point_id);
    sqlite3_bind_text(q, 2, taken, -1, SQLITE_TRANSIENT);
    sqlite3_bind_int64(q, 3, taken_s);
    bind_pos(q, 4, e->rpm);
    bind_pos(q, 5, r->shaft_hz);
    sqlite3_bind_double(q, 6, r->fs_hz);
    sqlite3_bind_int64(q, 7, (sqlite3_int64)r->n_samples);
    sqlite3_bind_text(q, 8, units, -1, SQLITE_TRANSIENT);
    bind_opt_text(q, 9, r->zone ? zone : NULL);
    sqlite3_bind_text(q, 10, e->source ? e->source : "", -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(q, 11, e->sha256, -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(q, 12, e->keep_raw ? "raw" : "reference", -1, SQLITE_STATIC);
    sqlite3_bind_text(q, 13, added, -1, SQLITE_TRANSIENT);
    st = step_done(s, q, "writing the measurement", err);
    sqlite3_finalize(q);
    if (!st) *id = sqlite3_last_insert_rowid(s->db);
    return st;
}

static int insert_values(vb_store *s, long long id, long long point_id, long long taken_s,
                         const vb_measure *r, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s,
                     "INSERT INTO value(measurement_id, point_id, quantity, taken_s, value) "
                     "VALUES (?1, ?2, ?3, ?4, ?5)",
                     &q, err);
    for (size_t i = 0; !st && i < r->n_values; i++) {
        sqlite3_bind_int64(q, 1, id);
        sqlite3_bind_int64(q, 2, point_id);
        sqlite3_bind_text(q, 3, r->values[i].name, -1, SQLITE_TRANSIENT);
        sqlite3_bind_int64(q, 4, taken_s);
        sqlite3_bind_double(q, 5, r->values[i].value);
        st = step_done(s, q, "writing the values", err);
    }
    sqlite3_finalize(q);
    return st;
}

static int insert_findings(vb_store *s, long long id, const vb_measure *r, vb_error *err)
{
    if (!r->n_findings) return VB_OK;
    sqlite3_stmt *q = NULL;
    int st = prepare(s,
                     "INSERT INTO finding(measurement_id, rank, fault, evidence, freq_hz, "
                     "amplitude, unit, score) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
                     &q, err);
    for (size_t i = 0; !st && i < r->n_findings; i++) {
        const vb_finding *f = &r->findings[i];
        sqlite3_bind_int64(q, 1, id);
        sqlite3_bind_int64(q, 2, (sqlite3_int64)(i + 1));
        sqlite3_bind_text(q, 3, f->fault, -1, SQLITE_TRANSIENT);
        sqlite3_bind_text(q, 4, f->evidence, -1, SQLITE_TRANSIENT);
        if (isfinite(f->freq_hz)) sqlite3_bind_double(q, 5, f->freq_hz);
        if (isfinite(f->amplitude)) sqlite3_bind_double(q, 6, f->amplitude);
        bind_opt_text(q, 7, f->amplitude_unit);
        if (isfinite(f->score)) sqlite3_bind_double(q, 8, f->score);
        st = step_done(s, q, "writing the findings", err);
    }
    sqlite3_finalize(q);
    return st;
}

/* n values as little-endian IEEE float32 (width 4) or float64 (width 8). */
static unsigned char *pack_le(size_t n, const double *x, int width)
{
    unsigned char *b = vb_malloc(n * (size_t)width + 1);
    if (!b) return NULL;
    for (size_t i = 0; i < n; i++) {
        uint64_t u;
        if (width == 4) {
            float f = (float)x[i];
            uint32_t u32;
            memcpy(&u32, &f, 4);
            u = u32;
        } else {
            memcpy(&u, &x[i], 8);
        }
        for (int k = 0; k < width; k++)
            b[i * (size_t)width + (size_t)k] = (unsigned char)(u >> (8 * k));
    }
    return b;
}

/* A blob row: (id, blob) for the signal, (id, f0, df, n, blob) for the spectrum. */
static int insert_blob(vb_store *s, const char *sql, long long id, const vb_spectrum *sp, size_t n,
                       const double *x, int width, const char *doing, vb_error *err)
{
    if (n * (size_t)width > (size_t)INT32_MAX)
        return vb_error_set(err, VB_EINVAL,
                            "store '%s': %s: %zu values are too many for one "
                            "row",
                            s->path, doing, n);
    unsigned char *b = pack_le(n, x, width);
    if (!b) return vb_error_set(err, VB_ENOMEM, "out of memory");
    sqlite3_stmt *q = NULL;
    int st = prepare(s, sql, &q, err);
    if (!st) {
        sqlite3_bind_int64(q, 1, id);
        int k = 2;
        if (sp) {
            sqlite3_bind_double(q, k++, sp->freq_hz ? sp->freq_hz[0] : 0.0);
            sqlite3_bind_double(q, k++, sp->df_hz);
            sqlite3_bind_int64(q, k++, (sqlite3_int64)n);
        }
        sqlite3_bind_blob(q, k, b, (int)(n * (size_t)width), SQLITE_STATIC);
        st = step_done(s, q, doing, err);
    }
    sqlite3_finalize(q);
    free(b);
    return st;
}

/* The arguments the database cannot check: a time stamp, a hash, finite values. */
static int check_entry(const vb_store *s, const vb_store_entry *e, long long *taken_s,
                       char taken[20], vb_error *err)
{
    if (s->read_only)
        return vb_error_set(err, VB_EINVAL, "store '%s' was opened read-only", s->path);
    if (!e->machine || !e->point || !e->result)
        return vb_error_set(err, VB_EINVAL, "a measurement needs a machine, a point and a result");
    if (vb_time_parse(e->taken, taken_s, taken, err)) {
        vb_error_locate(err, NULL, 0, 0, "taken");
        return VB_EINVAL;
    }
    size_t nh = strspn(e->sha256, "0123456789abcdef");
    if (nh != 64 || e->sha256[64] != '\0')
        return vb_error_set(err, VB_EINVAL, "sha256 must be 64 lower-case hex digits");
    if (e->keep_raw && !e->samples && e->result->n_samples)
        return vb_error_set(err, VB_EINVAL, "keep_raw needs the samples");
    const vb_measure *r = e->result;
    for (size_t i = 0; i < r->n_values; i++)
        if (!isfinite(r->values[i].value))
            return vb_error_set(err, VB_ERANGE, "quantity '%s' is not finite: not stored",
                                r->values[i].name);
    for (size_t i = 0; i < r->velocity.n_bins; i++)
        if (!isfinite(r->velocity.value[i]))
            return vb_error_set(err, VB_ERANGE, "the velocity spectrum holds a non-finite line");
    if (!(r->fs_hz > 0) || !isfinite(r->fs_hz))
        return vb_error_set(err, VB_EINVAL, "the result's sample rate must be positive");
    return VB_OK;
}

/* Everything after the lock: look-ups, duplicate test, the rows. */
static int add_locked(vb_store *s, const vb_store_entry *e, const char *taken, long long taken_s,
                      int *stored, long long *id, vb_error *err)
{
    long long point_id = 0, mid = 0;
    char units[32];
    int st = find_point(s, e, &point_id, units, sizeof units, err);
    if (!st) st = find_sha(s, e->sha256, &mid, err);
    if (st || mid) {
        *id = mid;
        return st;
    }
    const vb_measure *r = e->result;
    st = insert_measurement(s, e, point_id, units, taken, taken_s, &mid, err);
    if (!st) st = insert_values(s, mid, point_id, taken_s, r, err);
    if (!st) st = insert_findings(s, mid, r, err);
    if (!st && r->velocity.n_bins)
        st = insert_blob(s,
                         "INSERT INTO spectrum(measurement_id, f0_hz, df_hz, n, amplitude) "
                         "VALUES (?1, ?2, ?3, ?4, ?5)",
                         mid, &r->velocity, r->velocity.n_bins, r->velocity.value, 4,
                         "writing the spectrum", err);
    if (!st && e->keep_raw)
        st = insert_blob(s, "INSERT INTO signal(measurement_id, samples) VALUES (?1, ?2)", mid,
                         NULL, r->n_samples, e->samples, 8, "writing the samples", err);
    if (!st) {
        *id = mid;
        *stored = 1;
    }
    return st;
}

int vb_store_find_sha256(vb_store *s, const char *sha256, long long *id, vb_error *err)
{
    *id = 0;
    return find_sha(s, sha256, id, err);
}

int vb_store_add(vb_store *s, const vb_store_entry *e, int *stored, long long *id, vb_error *err)
{
    *stored = 0;
    *id = 0;
    long long taken_s = 0;
    char taken[20];
    int st = check_entry(s, e, &taken_s, taken, err);
    if (st) return st;
    if ((st = store_exec_retry(s, "BEGIN IMMEDIATE", "starting the transaction", err))) return st;
    st = add_locked(s, e, taken, taken_s, stored, id, err);
    if (!st) st = store_exec_retry(s, "COMMIT", "committing the measurement", err);
    if (st) {
        /* a damaged file is bad input (exit 2), not an I/O failure */
        int code = sqlite3_errcode(s->db) & 0xff;
        if (st == VB_EIO && (code == SQLITE_CORRUPT || code == SQLITE_NOTADB))
            st = vb_error_set(err, VB_EINVAL,
                              "store '%s' is damaged (%s): run 'vibra store "
                              "check'",
                              s->path, sqlite3_errmsg(s->db));
        sqlite3_exec(s->db, "ROLLBACK", NULL, NULL, NULL);
        *stored = 0;
        *id = 0;
    }
    return st;
}
