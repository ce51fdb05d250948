/*
 * vibra/report/report_fleet.h: the fleet report of a measurement store
 * (docs/report.md, "Fleet report"): one page for the plant (every machine)
 * or for one machine, built from a store opened read-only.
 *
 * Sections:
 *   Points      every point: latest measurement, overall velocity and its
 *               ISO 10816-3 zone (cell coloured A green, B light green,
 *               C amber, D red), the worst alarm state over its quantities
 *               (vibra/store/trend.h rules; ok green, alert amber, danger
 *               red) and since when it has held;
 *   Alarms      the points in alert or danger, worst first (vb_alarms_current),
 *               with the rule that raised each and, where the trend allows,
 *               the projected date of the danger level with its 90 % interval
 *               (an estimate under linear growth, said so on the page);
 *   per machine its facts and, per point, the trend of velocity_rms with
 *               its alert and danger levels (ISO boundaries when the machine
 *               has a group), the trend of every quantity in alarm, the
 *               latest velocity spectrum beside the baseline spectrum (the
 *               median of the first measurements, vibra/store/query.h), and
 *               the findings with the date each first appeared and the start
 *               of its latest unbroken run.
 *
 * The sections belong to the report the caller owns (vibra/report/report.h).
 * Needs PLplot (figures); built only with VIBRA_HAVE_PLOT.
 */
#ifndef VIBRA_REPORT_FLEET_H
#define VIBRA_REPORT_FLEET_H

#include "vibra/base/error.h"
#include "vibra/report/report.h"
#include "vibra/store/store.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* All the sections above for machine (NULL: every machine of the store).
 * VB_EINVAL for a machine that is not in the store; store errors as the
 * store's functions return them. */
int vb_report_fleet(vb_report *rep, vb_store *store, const char *machine, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
