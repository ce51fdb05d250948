/*
 * vibra/store/store.h: the condition-monitoring measurement store
 * (docs/store.md): one SQLite database holding a route's machines and points,
 * every measurement's metadata, content hash, results (vibra/store/measure.h)
 * and optionally its raw samples.
 *
 * Schema (version VB_STORE_SCHEMA_VERSION, kept in PRAGMA user_version; the
 * exact SQL is in src/store/store_schema.c and docs/store.md):
 *
 *   meta(key, value)              route_file, route_text (the YAML given at init),
 *                                 created, vibra_version
 *   machine(id, name, type, rpm, speed_channel, iso_group, foundation, gear_z1, gear_z2)
 *   point(id, machine_id, name, location, direction, bearing, units, sensitivity)
 *   alarm_limit(point_id, quantity, alert, danger, source)
 *                                 the route's limits resolved per point
 *                                 (source 'point' or 'machine')
 *   measurement(id, point_id, taken, taken_s, rpm, shaft_hz, fs_hz, n_samples, units,
 *               zone, source, sha256 UNIQUE, keep, added)
 *                                 taken: ISO 8601 'YYYY-MM-DDTHH:MM:SS'; taken_s:
 *                                 seconds since 1970-01-01T00:00:00 (time stamps
 *                                 are taken as UTC; no zone conversion)
 *   signal(measurement_id, samples)      raw samples, SI, float64 little-endian
 *                                        (keep = 'raw' only)
 *   value(measurement_id, point_id, quantity, taken_s, value)
 *                                 one row per quantity; index value_trend on
 *                                 (point_id, quantity, taken_s, value) answers a
 *                                 trend from the index alone
 *   spectrum(measurement_id, f0_hz, df_hz, n, amplitude)
 *                                 velocity spectrum, mm/s RMS per line, float32 LE
 *                                 (for display: 7 significant digits)
 *   finding(measurement_id, rank, fault, evidence, freq_hz, amplitude, unit, score)
 *
 * Version history: 1 had value(measurement_id, quantity, value) without the
 * trend columns and no spectrum table; vb_store_open migrates a version-1
 * database in place, in one transaction. Version 1 predates any release: it is
 * kept so that the migration path is exercised from the first schema on.
 *
 * Safety: WAL journal, a busy timeout (10 s) with retries for concurrent
 * writers, every add one transaction (a killed process leaves each
 * measurement fully stored or absent), parameters always bound (no SQL is
 * built from user text). The library never prints.
 */
#ifndef VIBRA_STORE_STORE_H
#define VIBRA_STORE_STORE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/io/route.h"
#include "vibra/store/measure.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_STORE_SCHEMA_VERSION 2

typedef struct vb_store vb_store;

enum { VB_STORE_READ_ONLY = 1 };

/* A new store at path holding the route given as the text of a route file
 * (route_len bytes; route_name labels errors and is kept as meta.route_file):
 * the text is parsed (vb_route_parse) and kept in meta, so the store is
 * self-contained and its tables always agree with the route it keeps.
 * VB_EINVAL when path exists or the route is bad (file, line, key); VB_EIO
 * when it cannot be written. Nothing is left at path on failure. */
int vb_store_create(const char *path, const char *route_text, size_t route_len,
                    const char *route_name, vb_error *err);

/* Open an existing store. flags: 0 or VB_STORE_READ_ONLY. VB_EINVAL (naming
 * the file) for a file that is not a vibra store, a corrupt database, or a
 * schema newer than VB_STORE_SCHEMA_VERSION; an older schema is migrated when
 * opened for writing (read-only: VB_EINVAL asking to open it for writing
 * once). VB_EIO when it cannot be opened. */
int vb_store_open(const char *path, int flags, vb_store **out, vb_error *err);
void vb_store_close(vb_store *s);

/* PRAGMA user_version of the open database. */
int vb_store_schema_version(const vb_store *s);

/* The route kept in the store (parsed from meta.route_text). */
int vb_store_route(vb_store *s, vb_route **out, vb_error *err);

typedef struct vb_store_entry {
    const char *machine, *point; /* must be on the store's route */
    const char *taken;           /* ISO 8601, see vb_time_parse */
    double rpm;                  /* as analysed; 0 when not known */
    const char *source;          /* the file's path as given */
    char sha256[65];             /* hex digest of the file's bytes */
    int keep_raw;                /* 1: store samples; 0: reference only */
    const double *samples;       /* n_samples SI samples when keep_raw */
    const vb_measure *result;
} vb_store_entry;

/* Store one analysed measurement in one transaction. *stored = 0 (VB_OK)
 * when a measurement with the same sha256 is already there (nothing
 * written; *id is that measurement's). VB_EINVAL for a machine or point not
 * on the route or a bad time stamp; VB_EIO for a write that fails (busy past
 * the timeout, disk full); the database is unchanged on any error. */
int vb_store_add(vb_store *s, const vb_store_entry *e, int *stored, long long *id,
                 vb_error *err);

/* The id of the measurement whose file had this SHA-256 (*id = 0 when none),
 * so that a caller can skip the analysis of a file already stored;
 * vb_store_add tests again inside its transaction. VB_EIO on a failed query. */
int vb_store_find_sha256(vb_store *s, const char *sha256, long long *id, vb_error *err);

/* PRAGMA integrity_check and foreign_key_check, and the schema version: VB_OK
 * when clean; VB_EINVAL with the first problem in the message otherwise. */
int vb_store_check(vb_store *s, vb_error *err);

/* An online copy to dest (the SQLite backup API; dest must not exist). */
int vb_store_backup(vb_store *s, const char *dest, vb_error *err);

/* ---- time stamps -------------------------------------------------------- */
/* ISO 8601 'YYYY-MM-DDTHH:MM:SS' (also with '-' for ':' as in file names,
 * ' ' for 'T', a trailing 'Z', or a date alone = midnight) to seconds since
 * 1970-01-01 (proleptic Gregorian, UTC) and its canonical text. VB_EINVAL for
 * anything else, out-of-range fields and impossible dates (2026-02-30). */
int vb_time_parse(const char *text, long long *seconds, char canon[20], vb_error *err);
void vb_time_format(long long seconds, char out[20]);

/* SHA-256 of a buffer or of a file's bytes, as 64 lower-case hex digits. */
void vb_sha256_hex(const void *data, size_t n, char hex[65]);
int vb_sha256_file(const char *path, char hex[65], vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
