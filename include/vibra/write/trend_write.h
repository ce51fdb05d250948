/*
 * vibra/write/trend_write.h: trends and alarms (vibra/store/trend.h) as CSV,
 * JSON and a table (docs/trend.md, docs/alarms.md).
 *
 * Trend CSV (a report that reads back as plain CSV): first comment lines
 * starting with '#' (per point: its limits, baseline and the projection
 * with its assumption), then one header row
 *   machine,point,taken,<quantity>_<unit>,state,by
 * (unit with '/' and '^' dropped to '_': velocity_rms_mm_s,
 * envelope_bpfo_m_s2; none for the dimensionless crest and kurtosis), one
 * row per measurement of every point given, 17 significant digits; state is
 * ok, alert or danger, by is absolute, baseline, absolute+baseline or empty.
 * Any CSV reader that skips '#' lines reads the rows back.
 *
 * Trend JSON: {"machine", "quantity", "unit", "points": [{"point",
 * "limits": {"absolute": {"alert", "danger", "source"} | null,
 * "baseline": {"count", "median", "alert", "danger"} | null,
 * "iso": {"ab", "bc", "cd"} | null}, "projection": {"valid", "assumption",
 * "n_fit", "slope_per_day", "danger", "danger_at", "danger_early",
 * "danger_late"} (times ISO 8601; danger_late null when the slope's
 * interval reaches 0: no upper bound), "samples": [{"measurement_id",
 * "taken", "value", "state", "by"}]}]}.
 *
 * Alarms table (for people) and JSON {"alarms": [{"machine", "point",
 * "quantity", "unit", "state", "by", "value", "danger", "ratio", "latest",
 * "since"}]}, worst first as given.
 *
 * Writers write to a stream the caller owns; they return VB_EIO if the
 * stream reports an error and VB_ERANGE, having written nothing, when a
 * number to print is not finite.
 */
#ifndef VIBRA_TREND_WRITE_H
#define VIBRA_TREND_WRITE_H

#include <stdio.h>

#include "vibra/store/trend.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* n trends of one machine and quantity (one per point). */
int vb_trend_write_csv(FILE *out, const vb_trend *t, size_t n);
int vb_trend_write_json(FILE *out, const vb_trend *t, size_t n);

int vb_alarms_write_table(FILE *out, const vb_alarm *a, size_t n);
int vb_alarms_write_json(FILE *out, const vb_alarm *a, size_t n);

/* "ok", "alert", "danger"; and "absolute", "baseline", "absolute+baseline", "" for by bits. */
const char *vb_alarm_state_name(vb_alarm_state s);
const char *vb_alarm_by_name(unsigned by);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
