/*
 * report_fleet_impl.h: the figures of the fleet report (report_fleet_fig.c),
 * shared with its sections (report_fleet.c). Not for use outside src/report/.
 */
#ifndef VIBRA_REPORT_FLEET_IMPL_H
#define VIBRA_REPORT_FLEET_IMPL_H

#include <stddef.h>

#include "vibra/report/report.h"
#include "vibra/store/query.h"
#include "vibra/store/trend.h"

/* A trend figure per quantity (vb_plot_trend_figure), the caption under the
 * last; nothing for n = 0. */
int fleet_trend_figure(vb_report *rep, const vb_trend *trends, size_t n, const char *caption,
                       vb_error *err);

/* The latest spectrum over the baseline spectrum, up to 1000 Hz. */
int fleet_spectrum_figure(vb_report *rep, const vb_store_spectrum *latest,
                          const vb_store_spectrum *baseline, const char *latest_label,
                          const char *caption, vb_error *err);

#endif
