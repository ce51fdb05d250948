/*
 * trend_impl.h: what trend.c and alarm.c share: the limits of one point and
 * quantity and the state of a measurement under them (the rules of
 * vibra/store/trend.h), computed from the store with bound parameters and
 * the value_trend covering index. Not for use outside src/store/.
 */
#ifndef VIBRA_TREND_IMPL_H
#define VIBRA_TREND_IMPL_H

#include "store_impl.h"
#include "vibra/store/trend.h"

/* A point of the store and what its limits depend on. */
typedef struct trend_point {
    long long id;
    int iso_group; /* 0: none */
    vb_iso_foundation foundation;
} trend_point;

/* The rules' settings for a point and quantity, and the point's history size. */
typedef struct trend_rules {
    vb_trend_limits limits;
    int baseline_window; /* the route's baseline count: measurements 0..window-1 form it */
    long long total;     /* measurements of the point with this quantity */
} trend_rules;

/* Prepare sql on the store; VB_EIO (store_fail) on failure. */
int trend_prepare(vb_store *s, const char *sql, sqlite3_stmt **q, vb_error *err);

/* The machine named (its id and ISO settings into p); VB_EINVAL naming the
 * store's machines when there is none. */
int trend_find_machine(vb_store *s, const char *machine, long long *id, trend_point *p,
                       vb_error *err);
/* VB_OK for a quantity name of vibra/store/measure.h, else VB_EINVAL listing them. */
int trend_check_quantity(const char *quantity, vb_error *err);

/* Absolute limits, ISO boundaries, the baseline median and the history size. */
int trend_rules_get(vb_store *s, const trend_point *p, const char *quantity, trend_rules *r,
                    vb_error *err);

/* State of the measurement at position index (0 = the point's first) with
 * value v; *by gets the VB_ALARM_BY_* bits of the rules at that state. */
vb_alarm_state trend_state(const trend_rules *r, long long index, double v, unsigned *by);

/* The lower danger limit in force at position index; 0 when none. */
int trend_danger(const trend_rules *r, long long index, double *danger);

#endif
