/*
 * vibra/plot/plot_trend.h: the trend figure of `vibra trend --plot` and the
 * fleet report (needs PLplot to draw; the figure itself is plain data).
 *
 * One panel per trend (point), stacked and sharing the time axis (days since
 * the first measurement drawn, whose date is in the axis label): the history
 * as a black line with a dot per measurement; behind it, for velocity_rms on
 * a machine with an ISO group, the ISO 10816-3 zones as bands (A bluish
 * green, B sky blue, C orange, D vermillion: the Okabe-Ito colours nearest
 * the usual green / yellow / orange / red); user absolute limits as solid
 * orange (alert) and vermillion (danger) lines; the baseline median as a
 * grey dashed line with its alert and danger levels dashed; and, when the
 * trend has a projection, its fitted line from the first fitted measurement
 * to the danger limit (reddish purple, dashed). The figure holds copies of
 * everything it draws; the caller frees it with vb_figure_free.
 */
#ifndef VIBRA_PLOT_TREND_H
#define VIBRA_PLOT_TREND_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/plot/plot.h"
#include "vibra/store/trend.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* n trends (one panel each). VB_EINVAL when no trend has a measurement,
 * VB_ENOMEM. */
int vb_plot_trend_figure(const vb_trend *t, size_t n, vb_figure **fig, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
