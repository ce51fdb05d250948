/*
 * store_impl.h: the inside of a vb_store, shared by the files of src/store/
 * (schema, add, queries, trends, alarms). Not for use outside src/store/.
 */
#ifndef VIBRA_STORE_IMPL_H
#define VIBRA_STORE_IMPL_H

#include <sqlite3.h>

#include "vibra/store/store.h"

struct vb_store {
    sqlite3 *db;
    int read_only;
    int version; /* PRAGMA user_version after open (and migration) */
    char *path;
};

/* Busy timeout for concurrent writers (ms): another process's transaction
 * holds the write lock for at most one measurement's insert. */
#define STORE_BUSY_MS 10000

/* Set err from the connection's last error: VB_EIO naming the store's file and
 * what was being done. Returns VB_EIO. */
int store_fail(const vb_store *s, const char *doing, vb_error *err);
/* Run SQL without parameters (schema text, pragmas, BEGIN/COMMIT). */
int store_exec(const vb_store *s, const char *sql, const char *doing, vb_error *err);

/* store_exec with a bounded retry on SQLITE_BUSY / SQLITE_LOCKED: SQLite's busy
 * handler waits STORE_BUSY_MS, but some lock states (WAL recovery or reset by
 * another connection) report SQLITE_BUSY at once; the statement is then
 * retried up to STORE_TRIES times after a randomised 5-50 ms back-off (so
 * writers that gave up together do not retry together). VB_EIO naming what
 * was being done when the lock never came. */
#define STORE_TRIES 8
int store_exec_retry(const vb_store *s, const char *sql, const char *doing, vb_error *err);

/* The current schema (version VB_STORE_SCHEMA_VERSION) and version 1's, as SQL. */
extern const char store_schema_sql[];
extern const char store_schema_v1_sql[];

#endif
