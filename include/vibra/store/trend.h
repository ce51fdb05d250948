/*
 * vibra/store/trend.h: trends of a stored quantity per point and the alarms
 * evaluated on them (docs/trend.md, docs/alarms.md).
 *
 * Alarms, per measurement of a point and quantity:
 *   absolute: the point's limit for the quantity (alarm_limit: the route's
 *             point or machine limit); for velocity_rms without one, the ISO
 *             10816-3 zone boundaries of the machine's group and foundation:
 *             alert at the B/C boundary, danger at the C/D boundary;
 *   baseline: the median of the point's first `count` measurements (route
 *             baseline, default 5); from the next measurement on, alert at
 *             alert_factor x baseline and danger at danger_factor x baseline.
 *             Evaluated for level quantities (velocity_rms, accel_rms,
 *             accel_peak, order_*, gmf, envelope_*, accel_band_*), not for the
 *             dimensionless crest and kurtosis.
 * A value at or above a limit is in that state; the state of a measurement is
 * the worse of the two. An alarm "first held" at the first measurement of the
 * latest unbroken run of measurements at or above alert.
 *
 * Projection: a least-squares line through the latest measurements (at most
 * VB_TREND_FIT_MAX, at least 3, all after the baseline) in value against
 * time; when its slope is positive and the latest value is below danger, the
 * time the line reaches the danger limit, with an interval from the slope's
 * 90 % confidence interval (Student t, n - 2 degrees of freedom). An
 * estimate under a linear-growth assumption, stated as such in every output.
 */
#ifndef VIBRA_STORE_TREND_H
#define VIBRA_STORE_TREND_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/store/store.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_TREND_FIT_MAX 8
#define VB_NAME_MAX 64

typedef enum vb_alarm_state { VB_ALARM_OK = 0, VB_ALARM_ALERT = 1, VB_ALARM_DANGER = 2 } vb_alarm_state;

/* Which rule raised a state (bit set). */
enum { VB_ALARM_BY_ABSOLUTE = 1, VB_ALARM_BY_BASELINE = 2 };

typedef struct vb_trend_sample {
    long long measurement_id;
    long long taken_s;
    double value;
    vb_alarm_state state;
    unsigned by; /* VB_ALARM_BY_* bits of the rules at state (0 when OK) */
} vb_trend_sample;

typedef struct vb_trend_limits {
    int has_absolute;
    double alert, danger;        /* absolute limits */
    char absolute_source[16];    /* "point", "machine" or "iso" */
    int has_baseline;            /* enough measurements for a baseline */
    size_t baseline_count;       /* measurements in the median */
    double baseline;             /* their median */
    double baseline_alert, baseline_danger; /* factor x baseline */
    int has_iso;                 /* velocity_rms on a machine with an ISO group */
    double iso_ab, iso_bc, iso_cd; /* zone boundaries, mm/s (for plots) */
} vb_trend_limits;

typedef struct vb_trend_projection {
    int valid;            /* 0: no projection (slope <= 0, too few points, already danger) */
    size_t n_fit;         /* measurements in the fit */
    double slope_per_day; /* quantity unit per day */
    double danger;        /* the limit projected to: the lower danger limit in force */
    long long danger_s;   /* time the line reaches it */
    long long danger_early_s, danger_late_s; /* from the slope's 90 % interval; late_s is
                                                 LLONG_MAX when the interval's low slope is
                                                 <= 0 (no upper bound) */
} vb_trend_projection;

typedef struct vb_trend {
    char machine[VB_NAME_MAX], point[VB_NAME_MAX], quantity[VB_QUANTITY_MAX];
    const char *unit; /* vb_quantity_unit */
    vb_trend_sample *samples; /* oldest first */
    size_t n;
    vb_trend_limits limits;
    vb_trend_projection projection;
} vb_trend;

/* The history of quantity at a point since since_s (LLONG_MIN: all; the
 * baseline always uses the point's first measurements, whatever since_s).
 * VB_EINVAL for a machine, point or quantity name that is not in the store. */
int vb_trend_query(vb_store *s, const char *machine, const char *point, const char *quantity,
                   long long since_s, vb_trend *out, vb_error *err);
void vb_trend_free(vb_trend *t);

/* The names of a machine's points, in route order (*n of them, into a
 * malloc'ed array the caller frees with free()). VB_EINVAL for a machine
 * that is not in the store. */
int vb_trend_points(vb_store *s, const char *machine, char (**names)[VB_NAME_MAX], size_t *n,
                    vb_error *err);

typedef struct vb_alarm {
    char machine[VB_NAME_MAX], point[VB_NAME_MAX], quantity[VB_QUANTITY_MAX];
    vb_alarm_state state; /* ALERT or DANGER */
    unsigned by;          /* VB_ALARM_BY_* */
    double value;         /* latest value */
    double danger;        /* the lower danger limit in force */
    double ratio;         /* value / danger: the sort key, worst first */
    long long taken_s;    /* latest measurement */
    long long since_s;    /* when the alarm first held */
} vb_alarm;

/* Points whose latest measurement is in alert or danger for some quantity
 * (machine: only that machine; NULL: all), worst first by ratio. */
int vb_alarms_current(vb_store *s, const char *machine, vb_alarm **out, size_t *n,
                      vb_error *err);
void vb_alarms_free(vb_alarm *a);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
