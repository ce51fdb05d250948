/*
 * plot_label_internal.h: axis-label text of the plot area (plot_ticks.c),
 * shared with the report area's tables (library-internal, not installed;
 * see base/util_internal.h).
 */
#ifndef VIBRA_PLOT_LABEL_INTERNAL_H
#define VIBRA_PLOT_LABEL_INTERNAL_H

#include <stddef.h>

/* "10⁻²" for exponent -2, into buf of size n. */
void vb_plot_power_label(int exponent, char *buf, size_t n);
/* v with the given decimals, or m×10ⁿ outside [1e-3, 1e5). */
void vb_plot_number_label(double v, int decimals, char *buf, size_t n);

#endif
