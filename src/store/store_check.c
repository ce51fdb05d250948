/*
 * store_check.c: the health of a store (vb_store_check) and its online copy
 * (vb_store_backup).
 *
 * The check runs SQLite's PRAGMA integrity_check (b-trees, indexes, page
 * accounting) and PRAGMA foreign_key_check, then what SQLite cannot know:
 * the schema version, the meta keys, and that every value row's copied
 * point_id and taken_s (the trend index's columns) agree with its
 * measurement. The first problem found is the message.
 *
 * The backup uses SQLite's online backup API (sqlite3_backup_*), which copies
 * a consistent snapshot page by page while other connections go on reading
 * and writing (WAL). It is written to a temporary file next to dest, closed,
 * then linked to dest (link(2) refuses an existing name), so dest is either
 * absent or a complete copy.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "store_impl.h"
#include "vibra/base/alloc.h"

/* The first row's first column of sql as text into buf ("" for no row);
 * VB_EINVAL naming the store when the query itself fails (a damaged file). */
static int first_text(vb_store *s, const char *sql, char *buf, size_t n, int *has_row,
                      vb_error *err)
{
    sqlite3_stmt *q = NULL;
    buf[0] = '\0';
    *has_row = 0;
    if (sqlite3_prepare_v2(s->db, sql, -1, &q, NULL) != SQLITE_OK)
        return vb_error_set(err, VB_EINVAL, "store '%s' is damaged: %s", s->path,
                            sqlite3_errmsg(s->db));
    int rc = sqlite3_step(q);
    if (rc == SQLITE_ROW) {
        *has_row = 1;
        const unsigned char *t = sqlite3_column_text(q, 0);
        snprintf(buf, n, "%s", t ? (const char *)t : "");
    }
    int st = VB_OK;
    if (rc != SQLITE_ROW && rc != SQLITE_DONE)
        st = vb_error_set(err, VB_EINVAL, "store '%s' is damaged: %s", s->path,
                          sqlite3_errmsg(s->db));
    sqlite3_finalize(q);
    return st;
}

int vb_store_check(vb_store *s, vb_error *err)
{
    static const char *const meta_keys[] = {"route_file", "route_text", "created", "vibra_version"};
    char buf[512];
    int row = 0;
    int st = first_text(s, "PRAGMA integrity_check", buf, sizeof buf, &row, err);
    if (st) return st;
    if (!row || strcmp(buf, "ok") != 0)
        return vb_error_set(err, VB_EINVAL, "store '%s' failed the integrity check: %s", s->path,
                            row ? buf : "no answer");
    if ((st = first_text(s, "PRAGMA foreign_key_check", buf, sizeof buf, &row, err))) return st;
    if (row)
        return vb_error_set(err, VB_EINVAL,
                            "store '%s': a row of table '%s' refers to a row that does not exist",
                            s->path, buf);
    if ((st = first_text(s, "PRAGMA user_version", buf, sizeof buf, &row, err))) return st;
    if (strtol(buf, NULL, 10) != VB_STORE_SCHEMA_VERSION)
        return vb_error_set(err, VB_EINVAL, "store '%s' has schema version %s, want %d", s->path,
                            buf, VB_STORE_SCHEMA_VERSION);
    for (size_t i = 0; i < sizeof meta_keys / sizeof meta_keys[0]; i++) {
        sqlite3_stmt *q = NULL;
        int ok = sqlite3_prepare_v2(s->db, "SELECT 1 FROM meta WHERE key = ?1", -1, &q, NULL) ==
                     SQLITE_OK &&
                 sqlite3_bind_text(q, 1, meta_keys[i], -1, SQLITE_STATIC) == SQLITE_OK &&
                 sqlite3_step(q) == SQLITE_ROW;
        sqlite3_finalize(q);
        if (!ok)
            return vb_error_set(err, VB_EINVAL, "store '%s' lacks meta key '%s'", s->path,
                                meta_keys[i]);
    }
    st = first_text(s,
                    "SELECT v.measurement_id FROM value v JOIN measurement m ON m.id = "
                    "v.measurement_id WHERE v.point_id != m.point_id OR v.taken_s != m.taken_s "
                    "LIMIT 1",
                    buf, sizeof buf, &row, err);
    if (!st && row)
        st = vb_error_set(err, VB_EINVAL,
                          "store '%s': the values of measurement %s disagree with it on the "
                          "point or the time",
                          s->path, buf);
    return st;
}

/* Copy s into the new database at tmp; VB_EIO naming dest on failure. */
static int copy_to(vb_store *s, const char *tmp, const char *dest, vb_error *err)
{
    sqlite3 *d = NULL;
    int rc = sqlite3_open_v2(tmp, &d, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, NULL);
    sqlite3_backup *b = rc == SQLITE_OK ? sqlite3_backup_init(d, "main", s->db, "main") : NULL;
    if (b) {
        /* 256 pages a step; a busy or locked source is waited for, briefly */
        while ((rc = sqlite3_backup_step(b, 256)) == SQLITE_OK || rc == SQLITE_BUSY ||
               rc == SQLITE_LOCKED)
            if (rc != SQLITE_OK) sqlite3_sleep(20);
        int fin = sqlite3_backup_finish(b); /* SQLITE_OK when no step failed */
        rc = rc == SQLITE_DONE ? fin : rc;
    } else if (rc == SQLITE_OK) {
        rc = SQLITE_ERROR; /* sqlite3_backup_init failed: the message is on d */
    }
    int st = VB_OK;
    if (rc != SQLITE_OK)
        st = vb_error_set(err, VB_EIO, "backup of store '%s' to '%s' failed: %s", s->path, dest,
                          d ? sqlite3_errmsg(d) : sqlite3_errstr(rc));
    if (sqlite3_close(d) != SQLITE_OK && !st)
        st = vb_error_set(err, VB_EIO, "backup to '%s': cannot close the copy", dest);
    return st;
}

int vb_store_backup(vb_store *s, const char *dest, vb_error *err)
{
    struct stat sb;
    if (stat(dest, &sb) == 0)
        return vb_error_set(err, VB_EINVAL, "backup target '%s' already exists (give a new file)",
                            dest);
    size_t n = strlen(dest) + 32;
    char *tmp = vb_malloc(n);
    if (!tmp) return vb_error_set(err, VB_ENOMEM, "out of memory");
    snprintf(tmp, n, "%s.new-%ld", dest, (long)getpid());
    unlink(tmp);
    int st = copy_to(s, tmp, dest, err);
    if (!st && link(tmp, dest) != 0) {
        int e = errno;
        st = vb_error_set(err, e == EEXIST ? VB_EINVAL : VB_EIO, "backup to '%s': %s", dest,
                          e == EEXIST ? "already exists" : strerror(e));
    }
    unlink(tmp);
    free(tmp);
    if (st) vb_error_locate(err, dest, 0, 0, NULL);
    return st;
}
