/*
 * batch_out.c: the results table of `vibra batch` (batch_out.h).
 *
 * A row is formatted whole into memory first, so that a crash can only cut
 * the last row of a CSV or JSON-lines file short, never interleave or half
 * write an earlier one; resume finds the end of the last complete row (CSV:
 * an RFC 4180 record end outside quotes with every field present; JSON lines:
 * a newline) and truncates what follows. SQLite rows use bound parameters
 * only; column names are checked identifiers ([A-Za-z_][A-Za-z0-9_]*), so
 * the CREATE TABLE text never holds user text.
 */
#define _GNU_SOURCE
#include "batch_out.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <sqlite3.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "vibra/base/alloc.h"

static const char *const base_cols[] = {"id",        "command", "input",  "status",
                                        "exit_code", "message", "seconds"};
#define N_BASE 7

struct batch_out {
    batch_format fmt;
    int fd;
    sqlite3 *db;
    sqlite3_stmt *insert;
    const vb_batch_manifest *m;
    char **extra; /* extra column names (point into the manifest) */
    size_t n_extra;
    size_t **col; /* per study: column of each parameter then quantity */
    char *buf;    /* the row being formatted */
    size_t len, cap;
    int oom;
    double synced_s; /* CLOCK_MONOTONIC time of the last fdatasync */
};

static double monotonic_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* fdatasync, where the descriptor can be synced (a pipe or terminal cannot). */
static int sync_fd(int fd)
{
    return fdatasync(fd) == 0 || errno == EINVAL || errno == EROFS ? 0 : -1;
}

int batch_format_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (!dot) return -1;
    if (strcmp(dot, ".csv") == 0) return BATCH_CSV;
    if (strcmp(dot, ".jsonl") == 0 || strcmp(dot, ".ndjson") == 0) return BATCH_JSONL;
    if (strcmp(dot, ".db") == 0 || strcmp(dot, ".sqlite") == 0 || strcmp(dot, ".sqlite3") == 0)
        return BATCH_SQLITE;
    return -1;
}

/* ---- the row buffer ---- */

static void put(batch_out *o, const char *s, size_t n)
{
    if (o->len + n + 1 > o->cap) {
        size_t nc = 2 * (o->len + n) + 256;
        char *nb = vb_realloc(o->buf, nc);
        if (!nb) {
            o->oom = 1;
            return;
        }
        o->buf = nb;
        o->cap = nc;
    }
    memcpy(o->buf + o->len, s, n);
    o->len += n;
}
static void puts_(batch_out *o, const char *s)
{
    put(o, s, strlen(s));
}
static void putf(batch_out *o, const char *fmt, ...)
{
    char b[64];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(b, sizeof b, fmt, ap);
    va_end(ap);
    puts_(o, b);
}

static void csv_field(batch_out *o, const char *s, size_t n)
{
    if (o->len && o->buf[o->len - 1] != '\n') put(o, ",", 1);
    int q = 0;
    for (size_t i = 0; i < n && !q; i++)
        q = s[i] == ',' || s[i] == '"' || s[i] == '\n' || s[i] == '\r';
    if (!q) {
        put(o, s, n);
        return;
    }
    put(o, "\"", 1);
    for (size_t i = 0, j = 0; i <= n; i++)
        if (i == n || s[i] == '"') {
            put(o, s + j, i - j + (i < n));
            if (i < n) put(o, "\"", 1);
            j = i + 1;
        }
    put(o, "\"", 1);
}

static void json_string(batch_out *o, const char *s, size_t n)
{
    put(o, "\"", 1);
    size_t j = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c >= 0x20 && c != '"' && c != '\\') continue;
        put(o, s + j, i - j);
        if (c == '"')
            puts_(o, "\\\"");
        else if (c == '\\')
            puts_(o, "\\\\");
        else if (c == '\n')
            puts_(o, "\\n");
        else if (c == '\t')
            puts_(o, "\\t");
        else if (c == '\r')
            puts_(o, "\\r");
        else
            putf(o, "\\u%04x", c);
        j = i + 1;
    }
    put(o, s + j, n - j);
    put(o, "\"", 1);
}

/* The value of extra column k for row r, or NULL. */
static const double *extra_value(const batch_out *o, const batch_row *r, size_t k)
{
    const vb_batch_task *t = &o->m->tasks[r->task];
    if (t->study < 0 || !r->values) return NULL;
    for (size_t j = 0; j < r->n_values; j++)
        if (o->col[t->study][j] == k) return r->has[j] ? &r->values[j] : NULL;
    return NULL;
}

static void format_row(batch_out *o, const batch_row *r)
{
    const vb_batch_task *t = &o->m->tasks[r->task];
    const char *texts[] = {t->id, t->command, t->input, batch_status_names[r->status]};
    char num[2][40];
    snprintf(num[0], sizeof num[0], "%d", r->exit_code);
    snprintf(num[1], sizeof num[1], "%.6f", r->seconds);
    o->len = 0;
    o->oom = 0;
    if (o->fmt == BATCH_CSV) {
        for (int i = 0; i < 4; i++)
            csv_field(o, texts[i], strlen(texts[i]));
        csv_field(o, num[0], strlen(num[0]));
        csv_field(o, r->message, strlen(r->message));
        csv_field(o, num[1], strlen(num[1]));
        for (size_t k = 0; k < o->n_extra; k++) {
            const double *v = extra_value(o, r, k);
            char b[40] = "";
            if (v && isfinite(*v)) snprintf(b, sizeof b, "%.17g", *v);
            csv_field(o, b, strlen(b));
        }
        csv_field(o, r->output, r->output_len);
        put(o, "\n", 1);
        return;
    }
    put(o, "{", 1);
    for (int i = 0; i < 4; i++) {
        if (i) puts_(o, ", ");
        json_string(o, base_cols[i], strlen(base_cols[i]));
        puts_(o, ": ");
        json_string(o, texts[i], strlen(texts[i]));
    }
    putf(o, ", \"exit_code\": %s, \"message\": ", num[0]);
    json_string(o, r->message, strlen(r->message));
    putf(o, ", \"seconds\": %s", num[1]);
    for (size_t k = 0; k < o->n_extra; k++) {
        const double *v = extra_value(o, r, k);
        puts_(o, ", ");
        json_string(o, o->extra[k], strlen(o->extra[k]));
        if (v && isfinite(*v))
            putf(o, ": %.17g", *v);
        else
            puts_(o, ": null");
    }
    puts_(o, ", \"output\": ");
    json_string(o, r->output, r->output_len);
    puts_(o, "}\n");
}

/* The whole buffer written (write() again after a short write or EINTR). */
static int write_fully(int fd, const char *b, size_t n)
{
    while (n) {
        ssize_t k = write(fd, b, n);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) return -1;
        b += k;
        n -= (size_t)k;
    }
    return 0;
}

/* The whole buffer written, then synced. */
static int write_all(int fd, const char *b, size_t n)
{
    return write_fully(fd, b, n) != 0 ? -1 : sync_fd(fd);
}

/* A row: one write (in the file as soon as it returns, so a killed batch
 * keeps it), and a sync to the disk at most every ROW_SYNC_S seconds and at
 * close: a sync per row would cost more than a short task, and a power cut
 * then loses at most the last second of rows, which --resume runs again. */
#define ROW_SYNC_S 1.0
static int write_row(batch_out *o)
{
    if (write_fully(o->fd, o->buf, o->len) != 0) return -1;
    double now = monotonic_s();
    if (now - o->synced_s < ROW_SYNC_S) return 0;
    o->synced_s = now;
    return sync_fd(o->fd);
}

/* ---- columns ---- */

static int add_col(batch_out *o, const char *name, size_t *at, char *msg, size_t size)
{
    for (size_t b = 0; b < N_BASE; b++)
        if (strcmp(name, base_cols[b]) == 0 || strcmp(name, "output") == 0) {
            snprintf(msg, size, "study column '%s' has the name of a standard column", name);
            return 2;
        }
    for (size_t k = 0; k < o->n_extra; k++)
        if (strcmp(o->extra[k], name) == 0) {
            *at = k;
            return 0;
        }
    o->extra[o->n_extra] = (char *)name;
    *at = o->n_extra++;
    return 0;
}

static int make_columns(batch_out *o, char *msg, size_t size)
{
    const vb_batch_manifest *m = o->m;
    size_t total = 0;
    for (size_t s = 0; s < m->n_studies; s++)
        total += m->studies[s].n_params + m->studies[s].n_collect;
    o->extra = vb_calloc(total + 1, sizeof *o->extra);
    o->col = vb_calloc(m->n_studies + 1, sizeof *o->col);
    if (!o->extra || !o->col) return snprintf(msg, size, "out of memory"), 3;
    for (size_t s = 0; s < m->n_studies; s++) {
        const vb_batch_study *st = &m->studies[s];
        size_t n = st->n_params + st->n_collect;
        if (!(o->col[s] = vb_calloc(n + 1, sizeof **o->col)))
            return snprintf(msg, size, "out of memory"), 3;
        for (size_t j = 0; j < n; j++) {
            const char *name =
                j < st->n_params ? st->params[j].name : st->collect[j - st->n_params].name;
            for (size_t i = 0; i < j; i++) {
                const char *o2 =
                    i < st->n_params ? st->params[i].name : st->collect[i - st->n_params].name;
                if (strcmp(o2, name) == 0) {
                    snprintf(msg, size, "study '%s': '%s' names two columns", st->id, name);
                    return 2;
                }
            }
            int e = add_col(o, name, &o->col[s][j], msg, size);
            if (e) return e;
        }
    }
    return 0;
}

/* The expected header row (CSV) into o->buf. */
static void header_row(batch_out *o)
{
    o->len = 0;
    for (size_t b = 0; b < N_BASE; b++)
        csv_field(o, base_cols[b], strlen(base_cols[b]));
    for (size_t k = 0; k < o->n_extra; k++)
        csv_field(o, o->extra[k], strlen(o->extra[k]));
    csv_field(o, "output", 6);
    put(o, "\n", 1);
}

/* ---- resume: ids of the complete rows ---- */

static const vb_batch_task *id_base;
static int cmp_ix(const void *a, const void *b)
{
    return strcmp(id_base[*(const size_t *)a].id, id_base[*(const size_t *)b].id);
}

typedef struct id_index {
    size_t *ix;
    const vb_batch_manifest *m;
} id_index;

static void mark_done(const id_index *x, const char *id, unsigned char *done, size_t *n_done)
{
    size_t lo = 0, hi = x->m->n_tasks;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        int c = strcmp(x->m->tasks[x->ix[mid]].id, id);
        if (c == 0) {
            if (!done[x->ix[mid]]) (*n_done)++;
            done[x->ix[mid]] = 1;
            return;
        }
        if (c < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
}

/* CSV: one record at text[*pos]; its first field (decoded) into id; fields
 * counted. Returns 1 for a complete record, 0 at a cut-off one. */
static int csv_record(const char *t, size_t len, size_t *pos, char *id, size_t idsize, size_t *nf)
{
    size_t i = *pos, k = 0;
    *nf = 1;
    int q = 0;
    for (; i < len; i++) {
        char c = t[i];
        if (q) {
            if (c == '"' && i + 1 < len && t[i + 1] == '"') {
                if (*nf == 1 && k + 1 < idsize) id[k++] = '"';
                i++;
            } else if (c == '"')
                q = 0;
            else if (*nf == 1 && k + 1 < idsize)
                id[k++] = c;
        } else if (c == '"')
            q = 1;
        else if (c == ',')
            (*nf)++;
        else if (c == '\n') {
            if (k && id[k - 1] == '\r') k--;
            id[k] = '\0';
            *pos = i + 1;
            return 1;
        } else if (*nf == 1 && k + 1 < idsize)
            id[k++] = c;
    }
    return 0;
}

/* JSON lines: the id of a line beginning {"id": "...", and the list of keys
 * (joined by ',') into keys when keys is not NULL. 0 when the line is not one
 * of ours. */
static int jsonl_line(const char *l, size_t n, char *id, size_t idsize, char *keys, size_t ksize)
{
    size_t i = 0, nk = 0, kl = 0;
    if (n < 2 || l[0] != '{') return 0;
    i = 1;
    for (;;) {
        while (i < n && l[i] == ' ')
            i++;
        if (i >= n || l[i] != '"') return 0;
        size_t ks = ++i;
        while (i < n && l[i] != '"')
            i += l[i] == '\\' ? 2 : 1;
        if (i >= n) return 0;
        if (keys) {
            size_t w = i - ks;
            if (kl + w + 2 >= ksize) return 0;
            if (nk) keys[kl++] = ',';
            memcpy(keys + kl, l + ks, w);
            kl += w;
            keys[kl] = '\0';
        }
        int is_id = nk == 0 && i - ks == 2 && strncmp(l + ks, "id", 2) == 0;
        if (nk == 0 && !is_id) return 0;
        nk++;
        i++;
        while (i < n && (l[i] == ' ' || l[i] == ':'))
            i++;
        if (i < n && l[i] == '"') { /* a string value */
            size_t k = 0;
            for (i++; i < n && l[i] != '"'; i++) {
                if (l[i] == '\\') i++;
                if (is_id && k + 1 < idsize && i < n) id[k++] = l[i];
            }
            if (is_id) id[k] = '\0';
            i++;
        } else
            while (i < n && l[i] != ',' && l[i] != '}')
                i++;
        while (i < n && l[i] == ' ')
            i++;
        if (i < n && l[i] == '}') return 1;
        if (i >= n || l[i] != ',') return 0;
        i++;
    }
}

static char *read_file_all(int fd, size_t *len)
{
    struct stat st;
    if (fstat(fd, &st) != 0) return NULL;
    size_t n = (size_t)st.st_size, got = 0;
    char *b = vb_malloc(n + 1);
    if (!b) return NULL;
    while (got < n) {
        ssize_t k = pread(fd, b + got, n - got, (off_t)got);
        if (k <= 0) {
            free(b);
            return NULL;
        }
        got += (size_t)k;
    }
    b[n] = '\0';
    *len = n;
    return b;
}

/* Scan an existing CSV or JSON-lines file; cut an incomplete last row. */
static int scan_text(batch_out *o, const char *path, const id_index *x, unsigned char *done,
                     size_t *n_done, char *msg, size_t size)
{
    size_t len = 0, pos = 0, good = 0;
    char *t = read_file_all(o->fd, &len);
    if (!t) return snprintf(msg, size, "cannot read '%s': %s", path, strerror(errno)), 3;
    char id[1024], want[8192];
    int st = 0;
    header_row(o);
    if (o->fmt == BATCH_CSV) {
        size_t hl = o->len, nf = 0, nh = N_BASE + o->n_extra + 1;
        if (len == 0) {
            if (write_all(o->fd, o->buf, hl))
                st = 3, snprintf(msg, size, "writing '%s' failed: %s", path, strerror(errno));
        } else if (len < hl || memcmp(t, o->buf, hl) != 0) {
            st = 2;
            snprintf(msg, size, "'%s' line 1: its columns are not this manifest's (want %.*s)",
                     path, (int)hl - 1, o->buf);
        } else {
            pos = good = hl;
            long line = 2;
            while (!st && pos < len && csv_record(t, len, &pos, id, sizeof id, &nf)) {
                if (nf != nh) {
                    st = 2;
                    snprintf(msg, size, "'%s' row at line %ld: %zu fields, want %zu", path, line,
                             nf, nh);
                }
                for (size_t i = good; i < pos; i++)
                    line += t[i] == '\n';
                mark_done(x, id, done, n_done);
                good = pos;
            }
        }
    } else {
        int first = 1;
        long line = 1;
        while (!st && pos < len) {
            const char *e = memchr(t + pos, '\n', len - pos);
            if (!e) break;
            size_t n = (size_t)(e - (t + pos));
            char keys[8192];
            if (!jsonl_line(t + pos, n, id, sizeof id, first ? keys : NULL, sizeof keys)) {
                st = 2;
                snprintf(msg, size, "'%s' line %ld: not a row of vibra batch", path, line);
                break;
            }
            if (first) {
                size_t w = 0;
                for (size_t b = 0; b < N_BASE + o->n_extra + 1; b++)
                    w += (size_t)snprintf(want + w, sizeof want - w, "%s%s", b ? "," : "",
                                          b < N_BASE                ? base_cols[b]
                                          : b < N_BASE + o->n_extra ? o->extra[b - N_BASE]
                                                                    : "output");
                if (strcmp(keys, want) != 0) {
                    st = 2;
                    snprintf(msg, size,
                             "'%s' line 1: its columns (%.200s) are not this manifest's (%.200s)",
                             path, keys, want);
                    break;
                }
                first = 0;
            }
            mark_done(x, id, done, n_done);
            pos = good = (size_t)(e - t) + 1;
            line++;
        }
    }
    if (!st && len > 0 && good < len && good > 0 && ftruncate(o->fd, (off_t)good) != 0)
        st = 3, snprintf(msg, size, "cannot cut the incomplete last row of '%s': %s", path,
                         strerror(errno));
    if (!st && len > 0 && good == 0 && o->fmt == BATCH_JSONL && ftruncate(o->fd, 0) != 0)
        st = 3,
        snprintf(msg, size, "cannot cut the incomplete row of '%s': %s", path, strerror(errno));
    free(t);
    return st;
}

/* ---- SQLite ---- */

static int db_fail(batch_out *o, const char *path, char *msg, size_t size)
{
    snprintf(msg, size, "'%s': %s", path, o->db ? sqlite3_errmsg(o->db) : "cannot open");
    return 3;
}

static int db_open(batch_out *o, const char *path, int resume, const id_index *x,
                   unsigned char *done, size_t *n_done, char *msg, size_t size)
{
    if (sqlite3_open_v2(path, &o->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, NULL) !=
        SQLITE_OK)
        return db_fail(o, path, msg, size);
    sqlite3_busy_timeout(o->db, 10000);
    /* WAL with synchronous=NORMAL: a committed row survives the batch being
     * killed; a power cut may roll back the last commits (synced at each
     * checkpoint), as the text formats' once-a-second sync allows. */
    if (sqlite3_exec(o->db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;", NULL, NULL,
                     NULL) != SQLITE_OK)
        return db_fail(o, path, msg, size);
    /* columns: the expected list, and the existing table's */
    header_row(o);
    o->buf[o->len - 1] = '\0';
    sqlite3_stmt *q = NULL;
    if (sqlite3_prepare_v2(o->db, "SELECT name FROM pragma_table_info('results')", -1, &q, NULL) !=
        SQLITE_OK)
        return db_fail(o, path, msg, size);
    char have[8192] = "";
    size_t hl = 0, nc = 0;
    while (sqlite3_step(q) == SQLITE_ROW) {
        const char *c = (const char *)sqlite3_column_text(q, 0);
        hl += (size_t)snprintf(have + hl, sizeof have - hl < 2 ? 0 : sizeof have - hl, "%s%s",
                               nc++ ? "," : "", c ? c : "");
        if (hl >= sizeof have) hl = sizeof have - 1;
    }
    sqlite3_finalize(q);
    if (nc && !resume)
        return snprintf(msg, size,
                        "'%s' already holds results (give --resume to go on, or --force)", path),
               2;
    if (nc && strcmp(have, o->buf) != 0)
        return snprintf(msg, size,
                        "'%s': table results has columns (%.200s), not this manifest's (%.200s)",
                        path, have, o->buf),
               2;
    if (!nc) {
        char sql[8192];
        size_t w = (size_t)snprintf(
            sql, sizeof sql,
            "CREATE TABLE results (id TEXT PRIMARY KEY, command TEXT, input TEXT, status TEXT, "
            "exit_code INTEGER, message TEXT, seconds REAL");
        for (size_t k = 0; k < o->n_extra && w < sizeof sql; k++)
            w += (size_t)snprintf(sql + w, sizeof sql - w, ", \"%s\" REAL", o->extra[k]);
        if (w + 20 >= sizeof sql) return snprintf(msg, size, "too many study columns"), 2;
        snprintf(sql + w, sizeof sql - w, ", output TEXT)");
        if (sqlite3_exec(o->db, sql, NULL, NULL, NULL) != SQLITE_OK)
            return db_fail(o, path, msg, size);
    } else {
        if (sqlite3_prepare_v2(o->db, "SELECT id FROM results", -1, &q, NULL) != SQLITE_OK)
            return db_fail(o, path, msg, size);
        while (sqlite3_step(q) == SQLITE_ROW) {
            const char *id = (const char *)sqlite3_column_text(q, 0);
            if (id) mark_done(x, id, done, n_done);
        }
        sqlite3_finalize(q);
    }
    char ins[4096];
    size_t w = (size_t)snprintf(ins, sizeof ins, "INSERT INTO results VALUES (?");
    for (size_t k = 1; k < N_BASE + o->n_extra + 1 && w < sizeof ins; k++)
        w += (size_t)snprintf(ins + w, sizeof ins - w, ",?");
    if (w + 2 >= sizeof ins) return snprintf(msg, size, "too many study columns"), 2;
    snprintf(ins + w, sizeof ins - w, ")");
    if (sqlite3_prepare_v2(o->db, ins, -1, &o->insert, NULL) != SQLITE_OK)
        return db_fail(o, path, msg, size);
    return 0;
}

static int db_write(batch_out *o, const batch_row *r, char *msg, size_t size)
{
    const vb_batch_task *t = &o->m->tasks[r->task];
    sqlite3_stmt *s = o->insert;
    sqlite3_reset(s);
    sqlite3_clear_bindings(s);
    sqlite3_bind_text(s, 1, t->id, -1, SQLITE_STATIC);
    sqlite3_bind_text(s, 2, t->command, -1, SQLITE_STATIC);
    sqlite3_bind_text(s, 3, t->input, -1, SQLITE_STATIC);
    sqlite3_bind_text(s, 4, batch_status_names[r->status], -1, SQLITE_STATIC);
    sqlite3_bind_int(s, 5, r->exit_code);
    sqlite3_bind_text(s, 6, r->message, -1, SQLITE_STATIC);
    sqlite3_bind_double(s, 7, r->seconds);
    for (size_t k = 0; k < o->n_extra; k++) {
        const double *v = extra_value(o, r, k);
        if (v && isfinite(*v))
            sqlite3_bind_double(s, (int)(N_BASE + 1 + k), *v);
        else
            sqlite3_bind_null(s, (int)(N_BASE + 1 + k));
    }
    sqlite3_bind_text(s, (int)(N_BASE + 1 + o->n_extra), r->output, (int)r->output_len,
                      SQLITE_STATIC);
    int ok = sqlite3_exec(o->db, "BEGIN IMMEDIATE", NULL, NULL, NULL) == SQLITE_OK &&
             sqlite3_step(s) == SQLITE_DONE;
    if (ok) ok = sqlite3_exec(o->db, "COMMIT", NULL, NULL, NULL) == SQLITE_OK;
    if (!ok) {
        snprintf(msg, size, "writing the row of '%s' failed: %s", t->id, sqlite3_errmsg(o->db));
        sqlite3_exec(o->db, "ROLLBACK", NULL, NULL, NULL);
        return 3;
    }
    return 0;
}

/* ---- open, write, close ---- */

int batch_out_open(batch_out **out, const char *path, batch_format fmt, const vb_batch_manifest *m,
                   int resume, int force, unsigned char *done, size_t *n_done, char *msg,
                   size_t size)
{
    *n_done = 0;
    batch_out *o = *out = vb_calloc(1, sizeof *o);
    if (!o) return snprintf(msg, size, "out of memory"), 3;
    o->fmt = fmt;
    o->fd = -1;
    o->m = m;
    int st = make_columns(o, msg, size);
    if (st) return st;
    struct stat sb;
    int exists = strcmp(path, "-") != 0 && stat(path, &sb) == 0;
    if (exists && !resume && !force)
        return snprintf(msg, size,
                        "'%s' exists (give --resume to go on with it, or --force to replace it)",
                        path),
               2;
    if (exists && force && !resume && unlink(path) != 0)
        return snprintf(msg, size, "cannot replace '%s': %s", path, strerror(errno)), 3;
    if (exists && force && !resume && fmt == BATCH_SQLITE) {
        char side[4096];
        snprintf(side, sizeof side, "%s-wal", path);
        unlink(side);
        snprintf(side, sizeof side, "%s-shm", path);
        unlink(side);
    }
    id_index x = {vb_malloc((m->n_tasks + 1) * sizeof(size_t)), m};
    if (!x.ix) return snprintf(msg, size, "out of memory"), 3;
    for (size_t i = 0; i < m->n_tasks; i++)
        x.ix[i] = i;
    id_base = m->tasks; /* one thread opens the output */
    qsort(x.ix, m->n_tasks, sizeof *x.ix, cmp_ix);
    if (strcmp(path, "-") == 0) { /* standard output: a fresh table, no resume */
        if ((o->fd = dup(STDOUT_FILENO)) < 0)
            st = 3, snprintf(msg, size, "standard output: %s", strerror(errno));
        else if (fmt == BATCH_CSV) {
            header_row(o);
            if (write_all(o->fd, o->buf, o->len))
                st = 3, snprintf(msg, size, "writing standard output failed: %s", strerror(errno));
        }
    } else if (fmt == BATCH_SQLITE)
        st = db_open(o, path, resume, &x, done, n_done, msg, size);
    else if ((o->fd = open(path, O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644)) < 0)
        st = 3, snprintf(msg, size, "cannot open '%s': %s", path, strerror(errno));
    else
        st = scan_text(o, path, &x, done, n_done, msg, size);
    free(x.ix);
    if (!st && o->oom) st = 3, snprintf(msg, size, "out of memory");
    return st;
}

int batch_out_write(batch_out *o, const batch_row *r, char *msg, size_t size)
{
    if (o->fmt == BATCH_SQLITE) return db_write(o, r, msg, size);
    format_row(o, r);
    if (o->oom) return snprintf(msg, size, "out of memory formatting a row"), 3;
    if (write_row(o) != 0)
        return snprintf(msg, size, "writing a row failed: %s", strerror(errno)), 3;
    return 0;
}

int batch_out_close(batch_out *o)
{
    if (!o) return 0;
    int st = 0;
    if (o->insert) sqlite3_finalize(o->insert);
    if (o->db && sqlite3_close(o->db) != SQLITE_OK) st = -1;
    if (o->fd >= 0 && (sync_fd(o->fd) != 0 || close(o->fd) != 0)) st = -1;
    for (size_t s = 0; o->col && s < o->m->n_studies; s++)
        free(o->col[s]);
    free(o->col);
    free(o->extra);
    free(o->buf);
    free(o);
    return st;
}
