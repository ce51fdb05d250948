/*
 * vibra/write/response_write.h: the response area's results written out.
 * Writers write to a stream the caller owns and return VB_EIO if the stream
 * reports an error, and VB_ERANGE, having written nothing, when a value to
 * print is not finite.
 *
 * FRFs as CSV or JSON.
 * CSV: comment lines (quantity, DOFs, the unit of abs), then the header row
 * freq_hz,re,im,abs,phase_deg and one row per frequency, 17 significant
 * digits. Peaks CSV: peak,freq_hz,amplitude,phase_deg,f1_hz,f2_hz,q,zeta
 * (the last four empty when a half-power point lies outside the range).
 * JSON: {"quantity", "input", "output", "unit", "method", "freq_hz": [...],
 * "re": [...], "im": [...], "abs": [...], "phase_deg": [...], "peaks": [{...}]}.
 *
 * The SDOF calculator's results as a table or JSON.
 * JSON keys are the snake_case names of vb_sdof_result with their units
 * (omega_n_rad_s, f_n_hz, log_decrement, ...); a quantity that does not
 * exist is null, the table shows "none".
 *
 * Time histories streamed to CSV or JSON.
 * A vb_history_writer is a vb_transient_sink: each sample is expanded from the
 * retained DOFs to every model DOF (x_full = T x) and written at once, so no
 * history is held. CSV: comment lines with the method, then the header
 * t_s,<dof>_disp_m,<dof>_vel_m_s,<dof>_acc_m_s2 for every model DOF
 * (<dof>_disp_rad,<dof>_vel_rad_s,<dof>_acc_rad_s2 for a rotation), optional
 * spring forces <spring>_force_n (_force_n_m for a torsional spring) and
 * ground_reaction_n, 17 significant digits. Every column names its unit the
 * way the readers take it (vb_column_unit), so `vibra spectrum`, `levels` and
 * `rspec --column <dof>_acc_m_s2` read the file without --unit / --units.
 * JSON: {"method", "dt_s", "relative_to_ground", "dofs": [...],
 * "samples": [{"t_s", "x": [...], "v": [...], "a": [...], ["spring_force": [...],]
 * ["ground_reaction": r]}]}.
 * Spring force = k (x_b − x_a) for a spring from a to b (ground: 0), N or N·m;
 * ground_reaction = Σ over elements with one end on ground of k x + c v at the
 * other end: the force the structure puts on the ground, N (translational
 * elements only).
 * The caller owns the writer: init, pass vb_history_sink and the writer to
 * vb_transient_solve, then vb_history_writer_finish and _free.
 */
#ifndef VIBRA_RESPONSE_WRITE_H
#define VIBRA_RESPONSE_WRITE_H

#include <stdio.h>

#include "vibra/model/load.h"
#include "vibra/model/system.h"
#include "vibra/response/frf.h"
#include "vibra/response/sdof.h"
#include "vibra/write/json.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* What the writers name in their headers; input is NULL for base excitation. */
/* peaks_note (NULL: none) says why there are no peaks: a '#' line of the
 * peaks CSV and the JSON field "peaks_note". */
typedef struct vb_frf_labels {
    const char *input, *output, *method;
    const char *peaks_note;
} vb_frf_labels;

int vb_frf_write_csv(FILE *out, const vb_frf *frf, const vb_frf_labels *labels);
int vb_frf_write_peaks_csv(FILE *out, const vb_frf *frf, const vb_frf_labels *labels);
int vb_frf_write_json(FILE *out, const vb_frf *frf, const vb_frf_labels *labels);

int vb_sdof_write_table(FILE *out, const vb_sdof_result *r);
int vb_sdof_write_json(FILE *out, const vb_sdof_result *r);

typedef struct vb_history_opts {
    int json;           /* 0 CSV, 1 JSON */
    int spring_forces;  /* add spring force columns */
    int reaction;       /* add the ground reaction column */
    const char *method; /* for the header, may be NULL */
    double dt_s;        /* for the header */
    int relative;       /* 1 when the loads include ground acceleration */
} vb_history_opts;

typedef struct vb_history_writer {
    FILE *out;
    const vb_model *model;
    const vb_system *sys;
    vb_history_opts opts;
    double *xf, *vf, *af; /* n_full each */
    vb_json j;
    size_t count;
    double diverged_t_s; /* time of the first non-finite sample, when the sink failed */
} vb_history_writer;

int vb_history_writer_init(vb_history_writer *w, FILE *out, const vb_model *model,
                           const vb_system *sys, const vb_history_opts *opts, vb_error *err);
/* The vb_transient_sink; user is the vb_history_writer. VB_EIO on a write error,
 * VB_ENOCONV (nothing written for that sample) when a value is not finite: the
 * response diverged (an unstable model); diverged_t_s says when. */
int vb_history_sink(void *user, double t_s, size_t n, const double *x, const double *v,
                    const double *a);
int vb_history_writer_finish(vb_history_writer *w);
void vb_history_writer_free(vb_history_writer *w);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
