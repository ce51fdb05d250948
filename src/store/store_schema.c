/*
 * store_schema.c: the measurement store's schema, its creation from a route,
 * opening (with the checks and the migration of older schemas) and closing.
 *
 * A new store is built in a temporary file next to the target, in one
 * transaction, closed, then linked to its name (link(2) fails on an existing
 * name, so two `store init` never overwrite each other) and the temporary
 * name removed: the target either does not exist or is complete.
 * The journal is switched to WAL when the store is opened for writing.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "store_impl.h"
#include "vibra/version.h"

#define STORE_TABLES_COMMON                                                                        \
    "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;\n"                \
    "CREATE TABLE machine(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,\n"                    \
    "  type TEXT NOT NULL DEFAULT '', rpm REAL, speed_channel TEXT, iso_group INTEGER,\n"          \
    "  foundation TEXT NOT NULL, gear_z1 INTEGER, gear_z2 INTEGER);\n"                             \
    "CREATE TABLE point(id INTEGER PRIMARY KEY,\n"                                                 \
    "  machine_id INTEGER NOT NULL REFERENCES machine(id), name TEXT NOT NULL,\n"                  \
    "  location TEXT NOT NULL DEFAULT '', direction TEXT NOT NULL, bearing TEXT,\n"                \
    "  units TEXT NOT NULL, sensitivity REAL NOT NULL, UNIQUE(machine_id, name));\n"               \
    "CREATE TABLE alarm_limit(point_id INTEGER NOT NULL REFERENCES point(id),\n"                   \
    "  quantity TEXT NOT NULL, alert REAL NOT NULL, danger REAL NOT NULL,\n"                       \
    "  source TEXT NOT NULL CHECK (source IN ('point', 'machine')),\n"                             \
    "  PRIMARY KEY(point_id, quantity)) WITHOUT ROWID;\n"                                          \
    "CREATE TABLE measurement(id INTEGER PRIMARY KEY,\n"                                           \
    "  point_id INTEGER NOT NULL REFERENCES point(id), taken TEXT NOT NULL,\n"                     \
    "  taken_s INTEGER NOT NULL, rpm REAL, shaft_hz REAL, fs_hz REAL NOT NULL,\n"                  \
    "  n_samples INTEGER NOT NULL, units TEXT NOT NULL, zone TEXT, source TEXT NOT NULL,\n"        \
    "  sha256 TEXT NOT NULL UNIQUE, keep TEXT NOT NULL CHECK (keep IN ('raw', 'reference')),\n"    \
    "  added TEXT NOT NULL);\n"                                                                    \
    "CREATE INDEX measurement_point_time ON measurement(point_id, taken_s);\n"                      \
    "CREATE TABLE signal(measurement_id INTEGER PRIMARY KEY\n"                                     \
    "  REFERENCES measurement(id) ON DELETE CASCADE, samples BLOB NOT NULL);\n"                    \
    "CREATE TABLE finding(measurement_id INTEGER NOT NULL\n"                                       \
    "  REFERENCES measurement(id) ON DELETE CASCADE, rank INTEGER NOT NULL,\n"                     \
    "  fault TEXT NOT NULL, evidence TEXT NOT NULL, freq_hz REAL, amplitude REAL, unit TEXT,\n"    \
    "  score REAL, PRIMARY KEY(measurement_id, rank)) WITHOUT ROWID;\n"

#define STORE_VALUE_V2                                                                             \
    "CREATE TABLE value(measurement_id INTEGER NOT NULL\n"                                         \
    "  REFERENCES measurement(id) ON DELETE CASCADE, point_id INTEGER NOT NULL,\n"                 \
    "  quantity TEXT NOT NULL, taken_s INTEGER NOT NULL, value REAL NOT NULL,\n"                   \
    "  PRIMARY KEY(measurement_id, quantity)) WITHOUT ROWID;\n"                                    \
    "CREATE INDEX value_trend ON value(point_id, quantity, taken_s, value);\n"

#define STORE_SPECTRUM_V2                                                                          \
    "CREATE TABLE spectrum(measurement_id INTEGER PRIMARY KEY\n"                                   \
    "  REFERENCES measurement(id) ON DELETE CASCADE, f0_hz REAL NOT NULL, df_hz REAL NOT NULL,\n"  \
    "  n INTEGER NOT NULL, amplitude BLOB NOT NULL);\n"

const char store_schema_sql[] = STORE_TABLES_COMMON STORE_VALUE_V2 STORE_SPECTRUM_V2
    "PRAGMA user_version = 2;\n";

const char store_schema_v1_sql[] =
    STORE_TABLES_COMMON
    "CREATE TABLE value(measurement_id INTEGER NOT NULL\n"
    "  REFERENCES measurement(id) ON DELETE CASCADE, quantity TEXT NOT NULL,\n"
    "  value REAL NOT NULL, PRIMARY KEY(measurement_id, quantity)) WITHOUT ROWID;\n"
    "PRAGMA user_version = 1;\n";

/* Version 1 -> 2: the value table gains point_id and taken_s (copied from its
 * measurement) and the covering trend index; the spectrum table is added. */
static const char migrate_1_2[] =
    "CREATE TABLE value_v2(measurement_id INTEGER NOT NULL\n"
    "  REFERENCES measurement(id) ON DELETE CASCADE, point_id INTEGER NOT NULL,\n"
    "  quantity TEXT NOT NULL, taken_s INTEGER NOT NULL, value REAL NOT NULL,\n"
    "  PRIMARY KEY(measurement_id, quantity)) WITHOUT ROWID;\n"
    "INSERT INTO value_v2 SELECT v.measurement_id, m.point_id, v.quantity, m.taken_s, v.value\n"
    "  FROM value v JOIN measurement m ON m.id = v.measurement_id;\n"
    "DROP TABLE value;\n"
    "ALTER TABLE value_v2 RENAME TO value;\n"
    "CREATE INDEX value_trend ON value(point_id, quantity, taken_s, value);\n" STORE_SPECTRUM_V2
    "PRAGMA user_version = 2;\n";

int store_fail(const vb_store *s, const char *doing, vb_error *err)
{
    return vb_error_set(err, VB_EIO, "store '%s': %s: %s", s->path, doing,
                        s->db ? sqlite3_errmsg(s->db) : "cannot open");
}

int store_exec(const vb_store *s, const char *sql, const char *doing, vb_error *err)
{
    if (sqlite3_exec(s->db, sql, NULL, NULL, NULL) != SQLITE_OK) return store_fail(s, doing, err);
    return VB_OK;
}

/* A pause of 5-50 ms drawn from a generator seeded by the process, the
 * attempt and the clock. */
static void backoff(int attempt)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    uint64_t x = (uint64_t)getpid() * 0x9E3779B97F4A7C15ull ^ (uint64_t)now.tv_nsec ^
                 ((uint64_t)attempt << 32);
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdull;
    x ^= x >> 33;
    long ms = 5 + (long)(x % 46);
    struct timespec d = {0, ms * 1000000L};
    nanosleep(&d, NULL);
}

static int busy(int rc)
{
    return (rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED;
}

int store_exec_retry(const vb_store *s, const char *sql, const char *doing, vb_error *err)
{
    int rc = SQLITE_OK;
    for (int attempt = 0; attempt < STORE_TRIES; attempt++) {
        rc = sqlite3_exec(s->db, sql, NULL, NULL, NULL);
        if (!busy(rc)) break;
        backoff(attempt);
    }
    if (rc == SQLITE_OK) return VB_OK;
    if (busy(rc))
        return vb_error_set(err, VB_EIO,
                            "store '%s': %s: the database stayed locked by another writer "
                            "(%d tries of %d ms)",
                            s->path, doing, STORE_TRIES, STORE_BUSY_MS);
    return store_fail(s, doing, err);
}

static int bind_text(sqlite3_stmt *q, int i, const char *t)
{
    return t ? sqlite3_bind_text(q, i, t, -1, SQLITE_TRANSIENT) : sqlite3_bind_null(q, i);
}

static int bind_pos(sqlite3_stmt *q, int i, double x)
{
    return x > 0 ? sqlite3_bind_double(q, i, x) : sqlite3_bind_null(q, i);
}

static int insert_meta(vb_store *s, const char *key, const char *value, size_t len, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int ok = sqlite3_prepare_v2(s->db, "INSERT INTO meta(key, value) VALUES (?, ?)", -1, &q,
                                NULL) == SQLITE_OK &&
             sqlite3_bind_text(q, 1, key, -1, SQLITE_STATIC) == SQLITE_OK &&
             sqlite3_bind_text(q, 2, value, (int)len, SQLITE_TRANSIENT) == SQLITE_OK &&
             sqlite3_step(q) == SQLITE_DONE;
    sqlite3_finalize(q);
    return ok ? VB_OK : store_fail(s, "writing meta", err);
}

/* One limit row; a point's own limit replaces its machine's (INSERT OR REPLACE,
 * machine limits inserted first). */
static int insert_limit(vb_store *s, long long point_id, const vb_route_limit *l,
                        const char *source, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int ok = sqlite3_prepare_v2(s->db,
                                "INSERT OR REPLACE INTO alarm_limit(point_id, quantity, alert, "
                                "danger, source) VALUES (?, ?, ?, ?, ?)",
                                -1, &q, NULL) == SQLITE_OK &&
             sqlite3_bind_int64(q, 1, point_id) == SQLITE_OK && bind_text(q, 2, l->quantity) == 0 &&
             sqlite3_bind_double(q, 3, l->alert) == SQLITE_OK &&
             sqlite3_bind_double(q, 4, l->danger) == SQLITE_OK &&
             bind_text(q, 5, source) == SQLITE_OK && sqlite3_step(q) == SQLITE_DONE;
    sqlite3_finalize(q);
    return ok ? VB_OK : store_fail(s, "writing alarm limits", err);
}

static int insert_point(vb_store *s, long long machine_id, const vb_route_machine *m,
                        const vb_route_point *p, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int ok = sqlite3_prepare_v2(s->db,
                                "INSERT INTO point(machine_id, name, location, direction, "
                                "bearing, units, sensitivity) VALUES (?, ?, ?, ?, ?, ?, ?)",
                                -1, &q, NULL) == SQLITE_OK &&
             sqlite3_bind_int64(q, 1, machine_id) == SQLITE_OK && bind_text(q, 2, p->name) == 0 &&
             bind_text(q, 3, p->location ? p->location : "") == 0 &&
             bind_text(q, 4, p->direction ? p->direction : "other") == 0 &&
             bind_text(q, 5, p->bearing) == 0 && bind_text(q, 6, p->units) == 0 &&
             sqlite3_bind_double(q, 7, p->sensitivity) == SQLITE_OK &&
             sqlite3_step(q) == SQLITE_DONE;
    sqlite3_finalize(q);
    if (!ok) return store_fail(s, "writing points", err);
    long long id = sqlite3_last_insert_rowid(s->db);
    int st = VB_OK;
    for (size_t i = 0; !st && i < m->n_limits; i++)
        st = insert_limit(s, id, &m->limits[i], "machine", err);
    for (size_t i = 0; !st && i < p->n_limits; i++)
        st = insert_limit(s, id, &p->limits[i], "point", err);
    return st;
}

static int insert_machine(vb_store *s, const vb_route_machine *m, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int ok = sqlite3_prepare_v2(s->db,
                                "INSERT INTO machine(name, type, rpm, speed_channel, iso_group, "
                                "foundation, gear_z1, gear_z2) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                                -1, &q, NULL) == SQLITE_OK &&
             bind_text(q, 1, m->name) == 0 && bind_text(q, 2, m->type ? m->type : "") == 0 &&
             bind_pos(q, 3, m->rpm) == 0 && bind_text(q, 4, m->speed_channel) == 0 &&
             (m->iso_group ? sqlite3_bind_int(q, 5, m->iso_group) : sqlite3_bind_null(q, 5)) == 0 &&
             bind_text(q, 6, vb_iso_foundation_name(m->foundation)) == 0 &&
             bind_pos(q, 7, m->gear_teeth[0]) == 0 && bind_pos(q, 8, m->gear_teeth[1]) == 0 &&
             sqlite3_step(q) == SQLITE_DONE;
    sqlite3_finalize(q);
    if (!ok) return store_fail(s, "writing machines", err);
    long long id = sqlite3_last_insert_rowid(s->db);
    int st = VB_OK;
    for (size_t i = 0; !st && i < m->n_points; i++) st = insert_point(s, id, m, &m->points[i], err);
    return st;
}

static int fill_new(vb_store *s, const vb_route *route, const char *text, size_t len,
                    vb_error *err)
{
    char now[20];
    vb_time_format((long long)time(NULL), now);
    int st = store_exec(s, "BEGIN", "creating", err);
    if (!st) st = store_exec(s, store_schema_sql, "creating the schema", err);
    if (!st) st = insert_meta(s, "route_file", route->file ? route->file : "", (size_t)-1, err);
    if (!st) st = insert_meta(s, "route_text", text, len, err);
    if (!st) st = insert_meta(s, "created", now, (size_t)-1, err);
    if (!st) st = insert_meta(s, "vibra_version", VB_VERSION_STRING, (size_t)-1, err);
    for (size_t i = 0; !st && i < route->n_machines; i++)
        st = insert_machine(s, &route->machines[i], err);
    if (!st) st = store_exec(s, "COMMIT", "creating", err);
    return st;
}

/* The new store's file: built under a temporary name, then linked to path. */
static int create_file(const char *path, const vb_route *route, const char *route_text,
                       size_t route_len, vb_error *err)
{
    struct stat sb;
    if (stat(path, &sb) == 0)
        return vb_error_set(err, VB_EINVAL, "store '%s' already exists (a new store needs a new "
                                            "file)", path);
    size_t n = strlen(path) + 32;
    char *tmp = malloc(n);
    if (!tmp) return vb_error_set(err, VB_ENOMEM, "out of memory");
    snprintf(tmp, n, "%s.new-%ld", path, (long)getpid());
    unlink(tmp);
    vb_store s = {NULL, 0, VB_STORE_SCHEMA_VERSION, (char *)path};
    int st = VB_OK;
    if (sqlite3_open_v2(tmp, &s.db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, NULL) != SQLITE_OK)
        st = store_fail(&s, "cannot create", err);
    if (!st) st = fill_new(&s, route, route_text, route_len, err);
    if (sqlite3_close(s.db) != SQLITE_OK && !st) st = vb_error_set(err, VB_EIO, "store '%s': "
                                                                   "cannot close", path);
    if (!st && link(tmp, path) != 0)
        st = vb_error_set(err, errno == EEXIST ? VB_EINVAL : VB_EIO, "store '%s': %s", path,
                          errno == EEXIST ? "already exists" : strerror(errno));
    unlink(tmp);
    free(tmp);
    return st;
}

int vb_store_create(const char *path, const char *route_text, size_t route_len,
                    const char *route_name, vb_error *err)
{
    vb_route *route = NULL;
    int st = vb_route_parse(route_text, route_len, route_name, &route, err);
    if (!st) st = create_file(path, route, route_text, route_len, err);
    vb_route_free(route);
    return st;
}

/* SQLite's file header: the first 16 bytes of every database. */
static int looks_like_sqlite(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    char h[16];
    size_t got = fread(h, 1, sizeof h, f);
    fclose(f);
    return got == sizeof h && memcmp(h, "SQLite format 3", 16) == 0;
}

static int read_version(vb_store *s, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int ok = 0;
    for (int attempt = 0; attempt < STORE_TRIES && !ok; attempt++) {
        int rc = sqlite3_prepare_v2(s->db, "PRAGMA user_version", -1, &q, NULL);
        if (rc == SQLITE_OK) rc = sqlite3_step(q);
        ok = rc == SQLITE_ROW;
        if (ok) s->version = sqlite3_column_int(q, 0);
        sqlite3_finalize(q);
        q = NULL;
        if (!ok && !busy(rc)) break;
        if (!ok) backoff(attempt);
    }
    if (!ok)
        return vb_error_set(err, VB_EINVAL, "'%s' is not a readable SQLite database (%s)",
                            s->path, sqlite3_errmsg(s->db));
    q = NULL;
    int rc = sqlite3_prepare_v2(s->db, "SELECT value FROM meta WHERE key = 'route_text'", -1, &q,
                                NULL);
    if (rc == SQLITE_OK) rc = sqlite3_step(q);
    sqlite3_finalize(q);
    ok = rc == SQLITE_ROW;
    if ((rc & 0xff) == SQLITE_CORRUPT || (rc & 0xff) == SQLITE_NOTADB)
        return vb_error_set(err, VB_EINVAL, "store '%s' is damaged (%s): it cannot be read",
                            s->path, sqlite3_errstr(rc));
    if (!ok || s->version < 1)
        return vb_error_set(err, VB_EINVAL, "'%s' is not a vibra store (no route in it; make one "
                                            "with 'vibra store init')", s->path);
    if (s->version > VB_STORE_SCHEMA_VERSION)
        return vb_error_set(err, VB_EINVAL,
                            "store '%s' has schema version %d, newer than this vibra's %d "
                            "(use a newer vibra)",
                            s->path, s->version, VB_STORE_SCHEMA_VERSION);
    return VB_OK;
}

static int migrate(vb_store *s, vb_error *err)
{
    if (s->version == VB_STORE_SCHEMA_VERSION) return VB_OK;
    if (s->read_only)
        return vb_error_set(err, VB_EINVAL,
                            "store '%s' has schema version %d: open it once for writing (e.g. "
                            "'vibra store check') to migrate it to version %d",
                            s->path, s->version, VB_STORE_SCHEMA_VERSION);
    int st = store_exec(s, "BEGIN IMMEDIATE", "migrating", err);
    if (!st) st = read_version(s, err); /* another process may have migrated it */
    if (!st && s->version == 1) st = store_exec(s, migrate_1_2, "migrating to version 2", err);
    if (!st) st = store_exec(s, "COMMIT", "migrating", err);
    if (!st) s->version = VB_STORE_SCHEMA_VERSION;
    if (!st) return VB_OK;
    sqlite3_exec(s->db, "ROLLBACK", NULL, NULL, NULL);
    return st;
}

static int open_db(vb_store *s, vb_error *err)
{
    int flags = s->read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
    if (sqlite3_open_v2(s->path, &s->db, flags, NULL) != SQLITE_OK)
        return store_fail(s, "cannot open", err);
    sqlite3_busy_timeout(s->db, STORE_BUSY_MS);
    sqlite3_extended_result_codes(s->db, 1);
    if (!s->read_only) {
        /* WAL: readers never block the writer; synchronous=FULL: a committed
         * measurement survives a power cut as well as a killed process. */
        int st = store_exec_retry(s, "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; "
                                     "PRAGMA foreign_keys=ON;",
                                  "setting the journal", err);
        if (st == VB_EIO && err) { /* a store that cannot be written: bad input (exit 2) */
            char msg[sizeof err->message];
            snprintf(msg, sizeof msg, "%s", err->message);
            return vb_error_set(err, VB_EINVAL, "%s", msg);
        }
        if (st) return st == VB_EIO ? VB_EINVAL : st;
    }
    int st = read_version(s, err);
    if (!st) st = migrate(s, err);
    return st;
}

int vb_store_open(const char *path, int flags, vb_store **out, vb_error *err)
{
    *out = NULL;
    int sq = looks_like_sqlite(path);
    if (sq < 0) return vb_error_set(err, VB_EIO, "cannot open store '%s': %s", path, strerror(errno));
    if (!sq) return vb_error_set(err, VB_EINVAL, "'%s' is not a vibra store (not an SQLite "
                                                 "database)", path);
    vb_store *s = calloc(1, sizeof *s);
    char *p = strdup(path);
    if (!s || !p) {
        free(s), free(p);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    s->path = p;
    s->read_only = (flags & VB_STORE_READ_ONLY) != 0;
    int st = open_db(s, err);
    if (st) {
        vb_error_locate(err, path, 0, 0, NULL);
        vb_store_close(s);
        return st;
    }
    *out = s;
    return VB_OK;
}

void vb_store_close(vb_store *s)
{
    if (!s) return;
    sqlite3_close(s->db);
    free(s->path);
    free(s);
}

int vb_store_schema_version(const vb_store *s)
{
    return s->version;
}
