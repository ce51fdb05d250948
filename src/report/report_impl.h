/*
 * report_impl.h: helpers shared by the report's section builders
 * (report_modal.c defines them): numbers with 4 significant digits and a
 * unit, and tables of fixed-size string cells.
 */
#ifndef VIBRA_REPORT_IMPL_H
#define VIBRA_REPORT_IMPL_H

#include <stddef.h>

#include "vibra/report/report.h"

#define VB_REPORT_CELL 64

/* v with 4 significant digits (m×10ⁿ outside [10⁻³, 10⁶)) and unit ("" for none). */
void vb_report_quantity(char *buf, size_t n, double v, const char *unit);

/* A table of n_rows x n_cols VB_REPORT_CELL-byte strings. */
typedef struct vb_report_grid {
    size_t n_rows, n_cols;
    char *text;
    const char **cells;
} vb_report_grid;

/* VB_ENOMEM (nothing allocated) or VB_OK; free with vb_report_grid_free. */
int vb_report_grid_init(vb_report_grid *g, size_t rows, size_t cols);
char *vb_report_cell(vb_report_grid *g, size_t r, size_t c);
void vb_report_grid_free(vb_report_grid *g);
/* Add g as a table and free it (also on error). */
int vb_report_grid_add(vb_report *rep, vb_report_grid *g, const char *caption,
                       const char *const *header, const int *numeric, vb_error *err);

#endif
