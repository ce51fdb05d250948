/*
 * vibra/io/load_io.h: reading loads and initial conditions from a model file,
 * and two-column tables (time, value) from CSV.
 *
 * The `loads:` and `initial:` sections of a model file (docs/model-format.md):
 *
 *   loads:
 *     - {dof: floor3, harmonic: {amplitude: 1.0e3, freq_hz: 2.0, phase_deg: 0}}
 *     - {dof: floor1, step: {amplitude: 500, t0: 1.0}}
 *     - {dof: floor1, ramp: {rate: 100, t0: 0, t1: 2}}
 *     - {dof: floor2, impulse: {magnitude: 10, t0: 0}}                  # N·s
 *     - {dof: floor1, pulse: {shape: half-sine, amplitude: 1.0e3, duration: 0.05, t0: 0}}
 *     - {dof: floor2, table: {file: force.csv, scale: 1}}               # t_s, force_N
 *     - {dof: rotor, unbalance: {me: 0.002, speed_rpm: 3000, phase_deg: 0}}
 *     - {ground_acceleration: {file: record.csv, scale: 9.81}}          # t_s, accel
 *   initial:
 *     - {dof: floor3, x: 0.01, v: 0.0}
 *
 * t0 defaults to 0, phase_deg to 0, scale to 1. File paths are relative to
 * the model file's folder. Every error names the file, line and key.
 */
#ifndef VIBRA_LOAD_IO_H
#define VIBRA_LOAD_IO_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/model/load.h"
#include "vibra/model/model.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Read the loads and initial conditions of the model file at path into
 * *loads (initialised here; the caller frees it with vb_loads_free, also on
 * failure). model is the model read from the same file (DOF names). Errors:
 * VB_EIO for an unreadable model or table file, VB_EMODEL for an unknown DOF,
 * a bad key or value, VB_EPARSE for a bad table cell (with its line). */
int vb_loads_read_yaml(const char *path, const vb_model *model, vb_loads *loads, vb_error *err);

/* The same from text in memory; source names it and sets the folder that
 * table paths are relative to (NULL: the current folder). */
int vb_loads_parse_yaml(const char *text, size_t len, const char *source, const vb_model *model,
                        vb_loads *loads, vb_error *err);

/* Read a CSV table of two numeric columns (time in s, value). Blank lines and
 * lines starting with '#' are skipped; a first line whose first cell is not a
 * number is a header. Times must strictly increase. On success *t and *v are
 * malloc'ed arrays of *n entries that the caller frees. Errors VB_EIO
 * (unreadable), VB_EPARSE naming the line of a non-number cell or a row that
 * does not have two columns, VB_EMODEL for non-increasing time (with its line). */
int vb_table_read_csv(const char *path, double **t, double **v, size_t *n, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
