/*
 * test_store_add.c: the store's write side (vibra/store/store.h):
 * SHA-256 against the FIPS 180-2 appendix B vectors; vb_store_add writes one
 * measurement's rows (values carrying the point and time, findings, the
 * spectrum as float32 LE, the samples as float64 LE, read back bit for bit);
 * the same hash is stored once; every refused add (machine or point not on
 * the route, bad time stamp, a non-finite value, a failure half-way through
 * the rows, a read-only store) leaves the database byte-for-byte unchanged
 * (a dump of every table compared before and after); four processes adding
 * at once lose nothing; a version-1 database is migrated on opening; the
 * check finds a damaged row and the backup is a complete copy.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <sqlite3.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "vibra/vibra.h"

/* ---- SHA-256: FIPS 180-2, appendix B.1, B.2, B.3 ------------------------ */

Test(store_hash, fips_vectors)
{
    char hex[65];
    vb_sha256_hex("abc", 3, hex);
    cr_assert_str_eq(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const char *m448 = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    vb_sha256_hex(m448, strlen(m448), hex);
    cr_assert_str_eq(hex, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    /* a million 'a', through the file reader (64 KiB blocks, a partial last one) */
    char path[] = "/tmp/vibra_sha_XXXXXX";
    int fd = mkstemp(path);
    cr_assert(fd >= 0);
    FILE *f = fdopen(fd, "wb");
    for (int i = 0; i < 1000000; i++)
        fputc('a', f);
    fclose(f);
    vb_error err;
    cr_assert_eq(vb_sha256_file(path, hex, &err), VB_OK, "%s", err.message);
    cr_assert_str_eq(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    unlink(path);
    cr_assert_eq(vb_sha256_file(path, hex, &err), VB_EIO);
    cr_assert(strstr(err.message, path), "%s", err.message);
}

/* ---- a store to add to --------------------------------------------------- */

static const char route_text[] =
    "machines:\n"
    "  - name: pump-3\n"
    "    rpm: 1480\n"
    "    iso_group: 2\n"
    "    foundation: rigid\n"
    "    bearings:\n"
    "      DE: {orders: {bpfo: 3.05, bpfi: 4.95, bsf: 1.99, ftf: 0.38}}\n"
    "    points:\n"
    "      - {name: DE-H, location: drive end, direction: horizontal, bearing: DE, units: m/s2, sensitivity: 1.0}\n"
    "      - {name: NDE-V, direction: vertical, units: m/s2, sensitivity: 0.0102}\n"
    "  - name: fan-1\n"
    "    rpm: 990\n"
    "    iso_group: 1\n"
    "    foundation: flexible\n"
    "    points:\n"
    "      - {name: NDE-V, direction: vertical, units: m/s2, sensitivity: 0.0102}\n";

typedef struct fixture {
    char dir[32], path[64];
    vb_quantity_value values[4];
    vb_finding findings[2];
    double freq[5], amp[5], samples[7];
    vb_measure result;
    vb_store_entry entry;
} fixture;

static void fixture_init(fixture *x, int k)
{
    memset(x, 0, sizeof *x);
    snprintf(x->dir, sizeof x->dir, "/tmp/vibra_add_XXXXXX");
    cr_assert(mkdtemp(x->dir));
    snprintf(x->path, sizeof x->path, "%s/s.db", x->dir);
    vb_error err;
    cr_assert_eq(vb_store_create(x->path, route_text, sizeof route_text - 1, "plant.yaml", &err), VB_OK, "%s",
                 err.message);
    static const char *names[4] = {"velocity_rms", "accel_rms", "crest", "envelope_bpfo"};
    for (int i = 0; i < 4; i++) {
        snprintf(x->values[i].name, sizeof x->values[i].name, "%s", names[i]);
        x->values[i].value = 2.385 * (i + 1) + 0.1 * k;
    }
    snprintf(x->findings[0].fault, sizeof x->findings[0].fault, "unbalance");
    snprintf(x->findings[0].evidence, sizeof x->findings[0].evidence, "1x dominates");
    x->findings[0].freq_hz = 24.67, x->findings[0].amplitude = 3.1;
    x->findings[0].amplitude_unit = "mm/s", x->findings[0].score = 0.8;
    snprintf(x->findings[1].fault, sizeof x->findings[1].fault, "outer race");
    snprintf(x->findings[1].evidence, sizeof x->findings[1].evidence, "BPFO in the envelope");
    x->findings[1].freq_hz = 75.2, x->findings[1].amplitude = 0.42;
    x->findings[1].amplitude_unit = "m/s^2", x->findings[1].score = 0.3;
    for (int i = 0; i < 5; i++)
        x->freq[i] = 1.25 * i, x->amp[i] = 1.0 / (3.0 + i);
    for (int i = 0; i < 7; i++)
        x->samples[i] = sin(0.7 * i + k) * 9.80665;
    x->result.fs_hz = 5120;
    x->result.n_samples = 7;
    x->result.shaft_hz = 24.67;
    x->result.values = x->values;
    x->result.n_values = 4;
    x->result.zone = 'B';
    x->result.findings = x->findings;
    x->result.n_findings = 2;
    x->result.velocity.n_bins = 5;
    x->result.velocity.df_hz = 1.25;
    x->result.velocity.freq_hz = x->freq;
    x->result.velocity.value = x->amp;
    x->entry.machine = "pump-3";
    x->entry.point = "DE-H";
    x->entry.taken = "2026-03-15T10-00-00";
    x->entry.rpm = 1480;
    x->entry.source = "pump-3/DE-H/2026-03-15T10-00-00.csv";
    char label[32];
    snprintf(label, sizeof label, "measurement %d", k);
    vb_sha256_hex(label, strlen(label), x->entry.sha256);
    x->entry.keep_raw = 1;
    x->entry.samples = x->samples;
    x->entry.result = &x->result;
}

static void fixture_done(fixture *x)
{
    char cmd[64];
    snprintf(cmd, sizeof cmd, "rm -rf %s", x->dir);
    cr_assert_eq(system(cmd), 0);
}

static sqlite3 *raw_open(const char *path)
{
    sqlite3 *db;
    cr_assert_eq(sqlite3_open_v2(path, &db, SQLITE_OPEN_READWRITE, NULL), SQLITE_OK);
    return db;
}

static long long int_of(sqlite3 *db, const char *sql)
{
    sqlite3_stmt *q;
    cr_assert_eq(sqlite3_prepare_v2(db, sql, -1, &q, NULL), SQLITE_OK, "%s: %s", sql,
                 sqlite3_errmsg(db));
    cr_assert_eq(sqlite3_step(q), SQLITE_ROW, "%s", sql);
    long long n = sqlite3_column_int64(q, 0);
    sqlite3_finalize(q);
    return n;
}

/* Every row of every table (in primary-key order), hashed: two dumps agree
 * exactly when the contents agree. */
static void dump_hash(const char *path, char hex[65])
{
    sqlite3 *db = raw_open(path);
    sqlite3_stmt *t;
    cr_assert_eq(sqlite3_prepare_v2(db,
                                    "SELECT name FROM sqlite_master WHERE type = 'table' ORDER "
                                    "BY name",
                                    -1, &t, NULL),
                 SQLITE_OK);
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    while (sqlite3_step(t) == SQLITE_ROW) {
        char sql[128];
        snprintf(sql, sizeof sql, "SELECT * FROM \"%s\" ORDER BY 1, 2",
                 (const char *)sqlite3_column_text(t, 0));
        sqlite3_stmt *q;
        cr_assert_eq(sqlite3_prepare_v2(db, sql, -1, &q, NULL), SQLITE_OK, "%s", sql);
        while (sqlite3_step(q) == SQLITE_ROW)
            for (int c = 0; c < sqlite3_column_count(q); c++) {
                const void *b = sqlite3_column_blob(q, c);
                size_t n = (size_t)sqlite3_column_bytes(q, c);
                while (len + n + 2 > cap)
                    buf = realloc(buf, cap *= 2);
                if (n) memcpy(buf + len, b, n);
                len += n;
                buf[len++] = (char)(sqlite3_column_type(q, c) + '0');
            }
        sqlite3_finalize(q);
        buf[len++] = '|';
    }
    sqlite3_finalize(t);
    sqlite3_close(db);
    vb_sha256_hex(buf, len, hex);
    free(buf);
}

Test(store_add, rows)
{
    fixture x;
    fixture_init(&x, 0);
    vb_store *s;
    vb_error err;
    cr_assert_eq(vb_store_open(x.path, 0, &s, &err), VB_OK, "%s", err.message);
    int stored = 0;
    long long id = 0;
    cr_assert_eq(vb_store_add(s, &x.entry, &stored, &id, &err), VB_OK, "%s", err.message);
    cr_assert_eq(stored, 1);
    cr_assert_eq(id, 1);
    vb_store_close(s);
    sqlite3 *db = raw_open(x.path);
    long long taken_s = 0;
    cr_assert_eq(vb_time_parse("2026-03-15T10:00:00", &taken_s, NULL, &err), VB_OK);
    char sql[512];
    snprintf(sql, sizeof sql,
             "SELECT count(*) FROM measurement m JOIN point p ON p.id = m.point_id "
             "WHERE p.name = 'DE-H' AND m.taken = '2026-03-15T10:00:00' AND m.taken_s = %lld "
             "AND m.zone = 'B' AND m.keep = 'raw' AND m.n_samples = 7 AND m.fs_hz = 5120 "
             "AND m.units = 'm/s^2' AND m.rpm = 1480",
             taken_s);
    cr_assert_eq(int_of(db, sql), 1);
    snprintf(sql, sizeof sql,
             "SELECT count(*) FROM value v JOIN measurement m ON m.id = v.measurement_id "
             "WHERE v.point_id = m.point_id AND v.taken_s = %lld",
             taken_s);
    cr_assert_eq(int_of(db, sql), 4);
    sqlite3_stmt *q;
    cr_assert_eq(
        sqlite3_prepare_v2(db, "SELECT value FROM value WHERE quantity = ?1", -1, &q, NULL),
        SQLITE_OK);
    for (int i = 0; i < 4; i++) {
        sqlite3_bind_text(q, 1, x.values[i].name, -1, SQLITE_STATIC);
        cr_assert_eq(sqlite3_step(q), SQLITE_ROW);
        cr_assert_eq(sqlite3_column_double(q, 0), x.values[i].value); /* REAL is exact */
        sqlite3_reset(q);
    }
    sqlite3_finalize(q);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM finding WHERE rank = 1 AND fault = 'unbalance' "
                            "AND unit = 'mm/s'"),
                 1);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM finding"), 2);
    /* the spectrum: float32 LE, each line the float nearest the double given */
    cr_assert_eq(
        sqlite3_prepare_v2(db, "SELECT f0_hz, df_hz, n, amplitude FROM spectrum", -1, &q, NULL),
        SQLITE_OK);
    cr_assert_eq(sqlite3_step(q), SQLITE_ROW);
    cr_assert_eq(sqlite3_column_double(q, 1), 1.25);
    cr_assert_eq(sqlite3_column_int(q, 2), 5);
    cr_assert_eq(sqlite3_column_bytes(q, 3), 20);
    const unsigned char *b = sqlite3_column_blob(q, 3);
    for (int i = 0; i < 5; i++) {
        uint32_t u = (uint32_t)b[4 * i] | (uint32_t)b[4 * i + 1] << 8 |
                     (uint32_t)b[4 * i + 2] << 16 | (uint32_t)b[4 * i + 3] << 24;
        float f;
        memcpy(&f, &u, 4);
        cr_assert_eq(f, (float)x.amp[i], "line %d", i);
    }
    sqlite3_finalize(q);
    /* the samples: float64 LE, bit for bit */
    cr_assert_eq(
        sqlite3_prepare_v2(db, "SELECT samples FROM signal WHERE measurement_id = 1", -1, &q, NULL),
        SQLITE_OK);
    cr_assert_eq(sqlite3_step(q), SQLITE_ROW);
    cr_assert_eq(sqlite3_column_bytes(q, 0), 56);
    b = sqlite3_column_blob(q, 0);
    for (int i = 0; i < 7; i++) {
        uint64_t u = 0;
        for (int k = 7; k >= 0; k--)
            u = u << 8 | b[8 * i + k];
        double d;
        memcpy(&d, &u, 8);
        cr_assert_eq(d, x.samples[i], "sample %d", i);
    }
    sqlite3_finalize(q);
    sqlite3_close(db);
    fixture_done(&x);
}

Test(store_add, duplicate_stored_once)
{
    fixture x;
    fixture_init(&x, 0);
    vb_store *s;
    vb_error err;
    cr_assert_eq(vb_store_open(x.path, 0, &s, &err), VB_OK, "%s", err.message);
    int stored;
    long long id, id2;
    cr_assert_eq(vb_store_add(s, &x.entry, &stored, &id, &err), VB_OK, "%s", err.message);
    long long found = -1;
    cr_assert_eq(vb_store_find_sha256(s, x.entry.sha256, &found, &err), VB_OK, "%s", err.message);
    cr_assert_eq(found, id);
    cr_assert_eq(vb_store_find_sha256(s, "00", &found, &err), VB_OK, "%s", err.message);
    cr_assert_eq(found, 0);
    char before[65], after[65];
    dump_hash(x.path, before);
    /* another name, point and time: the same bytes are the same measurement */
    x.entry.source = "elsewhere.csv";
    x.entry.point = "NDE-V";
    x.entry.taken = "2026-04-01";
    cr_assert_eq(vb_store_add(s, &x.entry, &stored, &id2, &err), VB_OK, "%s", err.message);
    cr_assert_eq(stored, 0);
    cr_assert_eq(id2, id);
    dump_hash(x.path, after);
    cr_assert_str_eq(before, after);
    vb_store_close(s);
    fixture_done(&x);
}

/* Each refusal: status, a word the message must hold, the key; the dump unchanged. */
static void expect_refused(fixture *x, vb_store *s, int want, const char *word, const char *key)
{
    char before[65], after[65];
    dump_hash(x->path, before);
    int stored = 7;
    long long id = 7;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_store_add(s, &x->entry, &stored, &id, &err), want, "%s", err.message);
    cr_assert(strstr(err.message, word), "'%s' lacks '%s'", err.message, word);
    if (key) cr_assert_str_eq(err.key, key);
    cr_assert_eq(stored, 0);
    cr_assert_eq(id, 0);
    dump_hash(x->path, after);
    cr_assert_str_eq(before, after, "database changed by a refused add (%s)", word);
}

Test(store_add, refusals_leave_the_database_unchanged)
{
    fixture x;
    fixture_init(&x, 1);
    vb_store *s;
    vb_error err;
    cr_assert_eq(vb_store_open(x.path, 0, &s, &err), VB_OK, "%s", err.message);
    int stored;
    long long id;
    cr_assert_eq(vb_store_add(s, &x.entry, &stored, &id, &err), VB_OK, "%s", err.message);
    vb_sha256_hex("another", 7, x.entry.sha256);

    x.entry.machine = "pump-9";
    expect_refused(&x, s, VB_EINVAL, "machines: pump-3, fan-1", "machine");
    expect_refused(&x, s, VB_EINVAL, "plant.yaml", "machine");
    x.entry.machine = "fan-1"; /* DE-H is pump-3's, not fan-1's */
    expect_refused(&x, s, VB_EINVAL, "points: NDE-V", "point");
    x.entry.machine = "pump-3";
    x.entry.taken = "2026-02-30T10:00:00";
    expect_refused(&x, s, VB_EINVAL, "ISO 8601", "taken");
    x.entry.taken = "2026-03-16";
    x.values[2].value = NAN;
    expect_refused(&x, s, VB_ERANGE, "crest", NULL);
    x.values[2].value = 1.5;
    /* a failure after the measurement row is written: two values of one name
     * break the value table's primary key at the second; all is rolled back */
    snprintf(x.values[3].name, sizeof x.values[3].name, "%s", x.values[0].name);
    expect_refused(&x, s, VB_EIO, "writing the values", NULL);
    snprintf(x.values[3].name, sizeof x.values[3].name, "envelope_bpfo");
    cr_assert_eq(vb_store_add(s, &x.entry, &stored, &id, &err), VB_OK, "%s", err.message);
    cr_assert_eq(stored, 1);
    cr_assert_eq(id, 2); /* the rolled-back row's id was not kept */
    vb_store_close(s);
    cr_assert_eq(vb_store_open(x.path, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    vb_sha256_hex("a third", 7, x.entry.sha256);
    expect_refused(&x, s, VB_EINVAL, "read-only", NULL);
    vb_store_close(s);
    fixture_done(&x);
}

/* Four processes add 25 measurements each at once: 100 stored, none lost. */
Test(store_add, four_writers)
{
    fixture x;
    fixture_init(&x, 0);
    const int writers = 4, each = 25;
    pid_t pid[4];
    for (int w = 0; w < writers; w++) {
        pid[w] = fork();
        cr_assert(pid[w] >= 0);
        if (pid[w] > 0) continue;
        vb_store *s;
        vb_error err;
        int bad = vb_store_open(x.path, 0, &s, &err) != VB_OK;
        for (int i = 0; !bad && i < each; i++) {
            char label[32], taken[20];
            snprintf(label, sizeof label, "writer %d item %d", w, i);
            vb_sha256_hex(label, strlen(label), x.entry.sha256);
            vb_time_format(1773568800LL + 3600LL * (w * each + i), taken);
            x.entry.taken = taken;
            int stored;
            long long id;
            bad = vb_store_add(s, &x.entry, &stored, &id, &err) != VB_OK || !stored;
            if (bad) fprintf(stderr, "writer %d: %s\n", w, err.message);
        }
        vb_store_close(s);
        _exit(bad);
    }
    for (int w = 0; w < writers; w++) {
        int status;
        cr_assert_eq(waitpid(pid[w], &status, 0), pid[w]);
        cr_assert(WIFEXITED(status) && WEXITSTATUS(status) == 0, "writer %d failed", w);
    }
    sqlite3 *db = raw_open(x.path);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM measurement"), writers * each);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM value"), 4 * writers * each);
    cr_assert_eq(int_of(db, "SELECT count(DISTINCT taken_s) FROM measurement"), writers * each);
    sqlite3_close(db);
    vb_store *s;
    vb_error err;
    cr_assert_eq(vb_store_open(x.path, 0, &s, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_store_check(s, &err), VB_OK, "%s", err.message);
    vb_store_close(s);
    fixture_done(&x);
}

/* ---- migration from schema version 1 ------------------------------------ */

/* Version 1, as src/store/store_schema.c has it (store_schema_v1_sql). */
static const char schema_v1[] =
    "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;\n"
    "CREATE TABLE machine(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,\n"
    "  type TEXT NOT NULL DEFAULT '', rpm REAL, speed_channel TEXT, iso_group INTEGER,\n"
    "  foundation TEXT NOT NULL, gear_z1 INTEGER, gear_z2 INTEGER);\n"
    "CREATE TABLE point(id INTEGER PRIMARY KEY,\n"
    "  machine_id INTEGER NOT NULL REFERENCES machine(id), name TEXT NOT NULL,\n"
    "  location TEXT NOT NULL DEFAULT '', direction TEXT NOT NULL, bearing TEXT,\n"
    "  units TEXT NOT NULL, sensitivity REAL NOT NULL, UNIQUE(machine_id, name));\n"
    "CREATE TABLE alarm_limit(point_id INTEGER NOT NULL REFERENCES point(id),\n"
    "  quantity TEXT NOT NULL, alert REAL NOT NULL, danger REAL NOT NULL,\n"
    "  source TEXT NOT NULL CHECK (source IN ('point', 'machine')),\n"
    "  PRIMARY KEY(point_id, quantity)) WITHOUT ROWID;\n"
    "CREATE TABLE measurement(id INTEGER PRIMARY KEY,\n"
    "  point_id INTEGER NOT NULL REFERENCES point(id), taken TEXT NOT NULL,\n"
    "  taken_s INTEGER NOT NULL, rpm REAL, shaft_hz REAL, fs_hz REAL NOT NULL,\n"
    "  n_samples INTEGER NOT NULL, units TEXT NOT NULL, zone TEXT, source TEXT NOT NULL,\n"
    "  sha256 TEXT NOT NULL UNIQUE, keep TEXT NOT NULL CHECK (keep IN ('raw', 'reference')),\n"
    "  added TEXT NOT NULL);\n"
    "CREATE INDEX measurement_point_time ON measurement(point_id, taken_s);\n"
    "CREATE TABLE signal(measurement_id INTEGER PRIMARY KEY\n"
    "  REFERENCES measurement(id) ON DELETE CASCADE, samples BLOB NOT NULL);\n"
    "CREATE TABLE finding(measurement_id INTEGER NOT NULL\n"
    "  REFERENCES measurement(id) ON DELETE CASCADE, rank INTEGER NOT NULL,\n"
    "  fault TEXT NOT NULL, evidence TEXT NOT NULL, freq_hz REAL, amplitude REAL, unit TEXT,\n"
    "  score REAL, PRIMARY KEY(measurement_id, rank)) WITHOUT ROWID;\n"
    "CREATE TABLE value(measurement_id INTEGER NOT NULL\n"
    "  REFERENCES measurement(id) ON DELETE CASCADE, quantity TEXT NOT NULL,\n"
    "  value REAL NOT NULL, PRIMARY KEY(measurement_id, quantity)) WITHOUT ROWID;\n"
    "PRAGMA user_version = 1;\n";

static const char v1_rows[] =
    "INSERT INTO meta VALUES ('route_file', 'plant.yaml'), ('route_text', 'machines: []'),\n"
    "  ('created', '2026-01-01T00:00:00'), ('vibra_version', '0');\n"
    "INSERT INTO machine(id, name, foundation) VALUES (1, 'pump-3', 'rigid'), (2, 'fan-1', "
    "'flexible');\n"
    "INSERT INTO point VALUES (1, 1, 'DE-H', '', 'horizontal', NULL, 'm/s^2', 1),\n"
    "  (2, 1, 'NDE-V', '', 'vertical', NULL, 'm/s^2', 1), (3, 2, 'A', '', 'axial', NULL, "
    "'m/s^2', 1);\n"
    "INSERT INTO measurement VALUES\n"
    "  (1, 1, '2026-01-05T08:00:00', 1767600000, 1480, 24.67, 5120, 5120, 'm/s^2', 'A', 'a.csv',\n"
    "   'aa', 'reference', '2026-01-05T09:00:00'),\n"
    "  (2, 2, '2026-01-05T08:10:00', 1767600600, 1480, 24.67, 5120, 5120, 'm/s^2', 'B', 'b.csv',\n"
    "   'bb', 'reference', '2026-01-05T09:00:00'),\n"
    "  (3, 3, '2026-02-05T08:00:00', 1770278400, 990, 16.5, 5120, 5120, 'm/s^2', 'C', 'c.csv',\n"
    "   'cc', 'reference', '2026-02-05T09:00:00');\n"
    "INSERT INTO value VALUES (1, 'velocity_rms', 1.25), (1, 'crest', 3.5), (2, 'velocity_rms', "
    "2.5),\n"
    "  (3, 'velocity_rms', 7.75), (3, 'kurtosis', 3.125);\n";

Test(store_add, migrate_from_version_1)
{
    char dir[] = "/tmp/vibra_v1_XXXXXX", path[64];
    cr_assert(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/v1.db", dir);
    sqlite3 *db;
    cr_assert_eq(sqlite3_open(path, &db), SQLITE_OK);
    cr_assert_eq(sqlite3_exec(db, schema_v1, NULL, NULL, NULL), SQLITE_OK, "%s",
                 sqlite3_errmsg(db));
    cr_assert_eq(sqlite3_exec(db, v1_rows, NULL, NULL, NULL), SQLITE_OK, "%s", sqlite3_errmsg(db));
    sqlite3_close(db);
    vb_store *s;
    vb_error err;
    /* read-only: refused, asking to open it for writing once */
    cr_assert_eq(vb_store_open(path, VB_STORE_READ_ONLY, &s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "version 1"), "%s", err.message);
    cr_assert_eq(vb_store_open(path, 0, &s, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_store_schema_version(s), 2);
    cr_assert_eq(vb_store_check(s, &err), VB_OK, "%s", err.message);
    vb_store_close(s);
    db = raw_open(path);
    cr_assert_eq(int_of(db, "PRAGMA user_version"), 2);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM value"), 5);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM value v JOIN measurement m ON m.id = "
                            "v.measurement_id WHERE v.point_id = m.point_id AND v.taken_s = "
                            "m.taken_s"),
                 5);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM value WHERE point_id = 3 AND taken_s = "
                            "1770278400 AND quantity = 'kurtosis' AND value = 3.125"),
                 1);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM sqlite_master WHERE type = 'index' AND name = "
                            "'value_trend'"),
                 1);
    cr_assert_eq(int_of(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = "
                            "'spectrum'"),
                 1);
    /* the trend query is answered from the index alone */
    sqlite3_stmt *q;
    cr_assert_eq(sqlite3_prepare_v2(db,
                                    "EXPLAIN QUERY PLAN SELECT taken_s, value FROM value WHERE "
                                    "point_id = 1 AND quantity = 'velocity_rms' ORDER BY taken_s",
                                    -1, &q, NULL),
                 SQLITE_OK);
    int covering = 0;
    while (sqlite3_step(q) == SQLITE_ROW)
        covering |=
            strstr((const char *)sqlite3_column_text(q, 3), "COVERING INDEX value_trend") != NULL;
    sqlite3_finalize(q);
    cr_assert(covering, "trend query not answered from the covering index");
    sqlite3_close(db);
    /* and the migrated store takes new measurements */
    fixture x;
    fixture_init(&x, 3);
    cr_assert_eq(vb_store_open(path, 0, &s, &err), VB_OK, "%s", err.message);
    int stored;
    long long id;
    cr_assert_eq(vb_store_add(s, &x.entry, &stored, &id, &err), VB_OK, "%s", err.message);
    cr_assert_eq(id, 4);
    vb_store_close(s);
    fixture_done(&x);
    char cmd[64];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    cr_assert_eq(system(cmd), 0);
}

/* ---- check and backup ----------------------------------------------------- */

Test(store_check, finds_damage_and_backs_up)
{
    fixture x;
    fixture_init(&x, 2);
    vb_store *s;
    vb_error err;
    cr_assert_eq(vb_store_open(x.path, 0, &s, &err), VB_OK, "%s", err.message);
    int stored;
    long long id;
    cr_assert_eq(vb_store_add(s, &x.entry, &stored, &id, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_store_check(s, &err), VB_OK, "%s", err.message);
    char copy[80], want[65], got[65];
    snprintf(copy, sizeof copy, "%s/copy.db", x.dir);
    cr_assert_eq(vb_store_backup(s, copy, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_store_backup(s, copy, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "already exists"), "%s", err.message);
    vb_store_close(s);
    dump_hash(x.path, want);
    dump_hash(copy, got);
    cr_assert_str_eq(got, want);
    cr_assert_eq(vb_store_open(copy, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_store_check(s, &err), VB_OK, "%s", err.message);
    vb_store_close(s);
    /* a value row moved to another point: the trend columns disagree */
    sqlite3 *db = raw_open(x.path);
    cr_assert_eq(sqlite3_exec(db, "UPDATE value SET point_id = 2 WHERE quantity = 'crest'", NULL,
                              NULL, NULL),
                 SQLITE_OK);
    sqlite3_close(db);
    cr_assert_eq(vb_store_open(x.path, 0, &s, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_store_check(s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "measurement 1"), "%s", err.message);
    vb_store_close(s);
    /* a value without its measurement: the foreign key check */
    db = raw_open(x.path);
    cr_assert_eq(sqlite3_exec(db,
                              "UPDATE value SET point_id = 1; INSERT INTO value VALUES (99, "
                              "1, 'crest', 0, 1)",
                              NULL, NULL, NULL),
                 SQLITE_OK);
    sqlite3_close(db);
    cr_assert_eq(vb_store_open(x.path, 0, &s, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_store_check(s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "'value'"), "%s", err.message);
    vb_store_close(s);
    fixture_done(&x);
}
