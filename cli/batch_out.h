/*
 * batch_out.h: the results table of `vibra batch`: CSV, JSON lines or SQLite,
 * one row per task, each row written atomically (docs/batch.md).
 *
 * Columns: id, command, input, status, exit_code, message, seconds, then one
 * column per study parameter and collected quantity (the union over the
 * manifest's studies, in order of appearance; empty/null where a row has
 * none), then output (the command's stdout for plain tasks).
 * CSV and JSON lines: each row is one write() with O_APPEND followed by
 * fdatasync; SQLite: one transaction per row (WAL, synchronous=FULL) into the
 * table `results`. With resume, the existing file's columns must match; its
 * complete rows mark their tasks done and an incomplete last row (a crash in
 * the middle of a write) is cut off.
 * Ownership: batch_out_open makes an object batch_out_close frees.
 */
#ifndef VIBRA_CLI_BATCH_OUT_H
#define VIBRA_CLI_BATCH_OUT_H

#include <stddef.h>

#include "batch_run.h"

typedef enum batch_format { BATCH_CSV, BATCH_JSONL, BATCH_SQLITE } batch_format;

typedef struct batch_out batch_out;

/* The format a file name implies (.csv, .jsonl/.ndjson, .db/.sqlite/.sqlite3);
 * -1 when it implies none. */
int batch_format_of(const char *path);

/* Open path for m's rows. Without resume an existing path is refused unless
 * force (then it is replaced). With resume done[i] = 1 for every task whose
 * id has a complete row (and *n_done counts them). Returns an exit status:
 * 0, 2 (refused, mismatched columns, a damaged file) or 3 (I/O), with the
 * reason in msg. */
int batch_out_open(batch_out **o, const char *path, batch_format fmt, const vb_batch_manifest *m,
                   int resume, int force, unsigned char *done, size_t *n_done, char *msg,
                   size_t size);

/* Write one row atomically (one write; synced to the disk at most once a
 * second, and at close); 0, or 3 with msg set. Not thread-safe: one writer. */
int batch_out_write(batch_out *o, const batch_row *r, char *msg, size_t size);

/* Sync and close the table and free o; 0, or -1 when the sync or close
 * failed (errno set). NULL is a no-op. */
int batch_out_close(batch_out *o);

#endif
