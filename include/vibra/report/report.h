/*
 * vibra/report/report.h: a self-contained HTML report of an analysis.
 *
 * A vb_report is a document built section by section: vb_report_section
 * opens a numbered section (listed in the contents at the top), and the
 * content calls that follow add to it: paragraphs, key–value facts, tables
 * and figures. Figures are drawn with vb_plot_svg and inlined as SVG, so the
 * one HTML file holds everything: no scripts, no fonts or images fetched,
 * readable offline. vb_report_write writes it through vb_outfile.
 *
 * Ready-made sections: vb_report_model (DOFs, elements, total mass, damping)
 * and vb_report_modes (modes table and mode-shape figure). A later analysis
 * adds its own with the same calls, e.g. an FRF section:
 *
 *     vb_report_section(rep, "Frequency response", &err);
 *     vb_report_paragraph(rep, "Receptance at floor3 for a unit force at floor3.", &err);
 *     vb_report_figure(rep, &bode_fig, "Receptance magnitude and phase.", &err);
 *
 * Text arguments are plain UTF-8 and are escaped. Tables take strings, so the
 * caller decides the rounding; put the unit in each column header,
 * "f (Hz)". The caller owns the report and frees it with vb_report_free.
 * Needs PLplot (the figures); built only with VIBRA_HAVE_PLOT.
 */
#ifndef VIBRA_REPORT_H
#define VIBRA_REPORT_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/modal/modal.h"
#include "vibra/model/system.h"
#include "vibra/plot/plot.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_report vb_report;

/* A new empty report; title heads the page (may be NULL: "vibra report"),
 * subtitle (may be NULL) goes under it, e.g. the model file. */
int vb_report_create(const char *title, const char *subtitle, vb_report **rep, vb_error *err);
void vb_report_free(vb_report *rep);

/* Open section number k+1 with this heading; later content goes into it. */
int vb_report_section(vb_report *rep, const char *heading, vb_error *err);

/* A paragraph of plain text. */
int vb_report_paragraph(vb_report *rep, const char *text, vb_error *err);

/* A two-column list of n facts, keys[i]: values[i] ("total mass", "5.00e5 kg"). */
int vb_report_facts(vb_report *rep, size_t n, const char *const *keys, const char *const *values,
                    vb_error *err);

typedef struct vb_report_table {
    const char *caption; /* above the table, may be NULL */
    size_t n_cols, n_rows;
    const char *const *header; /* n_cols column headings with units */
    const char *const *cells;  /* n_rows x n_cols, row by row; NULL cell: empty */
    const int *numeric;        /* n_cols flags: 1 right-aligns the column; NULL: all text */
} vb_report_table;

int vb_report_table_add(vb_report *rep, const vb_report_table *t, vb_error *err);

/* States a table cell can show as its background colour (the cell's text
 * should say the state too, for print and for colour-blind readers). */
typedef enum vb_report_state {
    VB_REPORT_STATE_NONE = 0, /* no colour */
    VB_REPORT_STATE_GOOD,     /* green: ISO zone A, no alarm */
    VB_REPORT_STATE_FAIR,     /* light green: ISO zone B */
    VB_REPORT_STATE_ALERT,    /* amber: ISO zone C, alert */
    VB_REPORT_STATE_DANGER    /* red: ISO zone D, danger */
} vb_report_state;

/* A table as vb_report_table_add with each cell coloured by
 * states[r * n_cols + c] (NULL: none coloured). */
int vb_report_table_states(vb_report *rep, const vb_report_table *t,
                           const vb_report_state *states, vb_error *err);

/* The figure, inlined as SVG, with an optional caption ("Figure n: ..."). The
 * same checks as vb_plot_write apply (VB_EINVAL for bad data). */
int vb_report_figure(vb_report *rep, const vb_figure *fig, const char *caption, vb_error *err);

/* Write the whole page to path ("-" for stdout) through vb_outfile. */
int vb_report_write(const vb_report *rep, const char *path, vb_error *err);

/* Section "Model": name, source, DOFs (with and without mass), elements by
 * kind, total translational mass, damping model; then the DOF and element
 * tables with units. sys is the assembled model. */
int vb_report_model(vb_report *rep, const vb_model *model, const vb_system *sys, vb_error *err);

/* Section "Modes": table of frequency, period, damping (when damped),
 * participation and effective mass with the cumulative share; then the
 * mode-shape figure (vb_plot_modes_figure with default options). */
int vb_report_modes(vb_report *rep, const vb_model *model, const vb_modes *modes, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
