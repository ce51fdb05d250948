/*
 * trend_rules.c: the alarm rules of vibra/store/trend.h for one point and
 * quantity: its absolute limits (the alarm_limit row the route resolved for
 * the point, else the ISO 10816-3 B/C and C/D zone boundaries for
 * velocity_rms on a machine with an ISO group), its baseline (the median of
 * its first `count` measurements, with the route's alert and danger factors)
 * and the state of a measurement under both.
 *
 * The baseline is the practice of ISO 13373-1:2002 section 6 and ISO
 * 17359:2018 Annex: alarms relative to a machine's own reference values
 * taken when it was known to be in good condition. A baseline of 0 (a line
 * searched and not found) gives no baseline rule: any factor of 0 is 0 and
 * would put every later value in danger.
 *
 * Every query binds its parameters and reads the value_trend index
 * (point_id, quantity, taken_s, value) alone.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trend_impl.h"
#include "trend_sql_internal.h"
#include "vibra/base/alloc.h"
#include "vibra/signal/levels.h"

int trend_prepare(vb_store *s, const char *sql, sqlite3_stmt **q, vb_error *err)
{
    *q = NULL;
    if (sqlite3_prepare_v2(s->db, sql, -1, q, NULL) != SQLITE_OK)
        return store_fail(s, "reading the trend", err);
    return VB_OK;
}

/* The quantities of vibra/store/measure.h and their units: a weak stand-in
 * for vb_quantity_unit until the store's measure module is merged (its
 * definition then wins at link time and this one is to be removed). */
static const struct {
    const char *name, *unit;
} quantities[] = {
    {"velocity_rms", "mm/s"},         {"accel_rms", "m/s^2"},
    {"accel_peak", "m/s^2"},          {"crest", "1"},
    {"kurtosis", "1"},                {"order_1x", "mm/s"},
    {"order_2x", "mm/s"},             {"order_3x", "mm/s"},
    {"gmf", "m/s^2"},                 {"envelope_bpfo", "m/s^2"},
    {"envelope_bpfi", "m/s^2"},       {"envelope_bsf", "m/s^2"},
    {"envelope_ftf", "m/s^2"},        {"accel_band_10_1000", "m/s^2"},
    {"accel_band_1000_5000", "m/s^2"}, {"accel_band_5000_20000", "m/s^2"},
};

__attribute__((weak)) const char *vb_quantity_unit(const char *quantity)
{
    for (size_t i = 0; i < sizeof quantities / sizeof quantities[0]; i++)
        if (strcmp(quantities[i].name, quantity) == 0) return quantities[i].unit;
    return NULL;
}

/* Level quantities take the baseline rule; the dimensionless crest factor
 * and kurtosis do not (their normal values are not small). */
static int is_level(const char *quantity)
{
    return strcmp(quantity, "crest") != 0 && strcmp(quantity, "kurtosis") != 0;
}

/* The route's baseline settings. The store keeps the route (meta.route_text);
 * until its reader (vb_store_route) is merged the route's defaults serve. */
static vb_route_baseline baseline_settings(void)
{
    vb_route_baseline b = {5, 2.5, 5.0};
    return b;
}

static int absolute_limits(vb_store *s, const trend_point *p, const char *quantity,
                           vb_trend_limits *L, vb_error *err)
{
    sqlite3_stmt *q;
    int st = trend_prepare(s, "SELECT alert, danger, source FROM alarm_limit "
                              "WHERE point_id = ? AND quantity = ?", &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, p->id);
    sqlite3_bind_text(q, 2, quantity, -1, SQLITE_STATIC);
    int rc = sqlite3_step(q);
    if (rc == SQLITE_ROW) {
        L->has_absolute = 1;
        L->alert = sqlite3_column_double(q, 0);
        L->danger = sqlite3_column_double(q, 1);
        const unsigned char *src = sqlite3_column_text(q, 2);
        snprintf(L->absolute_source, sizeof L->absolute_source, "%s", src ? (const char *)src : "");
    } else if (rc != SQLITE_DONE)
        st = store_fail(s, "reading alarm limits", err);
    sqlite3_finalize(q);
    if (st || strcmp(quantity, "velocity_rms") != 0 || p->iso_group == 0) return st;
    vb_iso_zone z;
    st = vb_iso10816_zone(0.0, (vb_iso_group)p->iso_group, p->foundation, &z, err);
    if (st) return st;
    L->has_iso = 1;
    L->iso_ab = z.ab_mm_s, L->iso_bc = z.bc_mm_s, L->iso_cd = z.cd_mm_s;
    if (!L->has_absolute) {
        L->has_absolute = 1;
        L->alert = z.bc_mm_s, L->danger = z.cd_mm_s;
        snprintf(L->absolute_source, sizeof L->absolute_source, "iso");
    }
    return VB_OK;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int count_rows(vb_store *s, const trend_point *p, const char *quantity, long long *n,
                      vb_error *err)
{
    sqlite3_stmt *q;
    int st = trend_prepare(s, TREND_SQL_COUNT, &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, p->id);
    sqlite3_bind_text(q, 2, quantity, -1, SQLITE_STATIC);
    if (sqlite3_step(q) == SQLITE_ROW)
        *n = sqlite3_column_int64(q, 0);
    else
        st = store_fail(s, "counting measurements", err);
    sqlite3_finalize(q);
    return st;
}

/* The median of the point's first `count` values (sorted by time). */
static int baseline_median(vb_store *s, const trend_point *p, const char *quantity, int count,
                           double *median, vb_error *err)
{
    double *v = vb_malloc((size_t)count * sizeof *v);
    if (!v) return vb_error_set(err, VB_ENOMEM, "out of memory");
    sqlite3_stmt *q;
    int st = trend_prepare(s, TREND_SQL_BASELINE, &q, err);
    int n = 0, rc = SQLITE_DONE;
    if (!st) {
        sqlite3_bind_int64(q, 1, p->id);
        sqlite3_bind_text(q, 2, quantity, -1, SQLITE_STATIC);
        sqlite3_bind_int(q, 3, count);
        while (n < count && (rc = sqlite3_step(q)) == SQLITE_ROW) v[n++] = sqlite3_column_double(q, 0);
        if (rc != SQLITE_ROW && rc != SQLITE_DONE) st = store_fail(s, "reading the baseline", err);
        sqlite3_finalize(q);
    }
    if (!st && n == count) {
        qsort(v, (size_t)n, sizeof *v, cmp_double);
        *median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }
    free(v);
    return st;
}

int trend_rules_get(vb_store *s, const trend_point *p, const char *quantity, trend_rules *r,
                    vb_error *err)
{
    memset(r, 0, sizeof *r);
    vb_route_baseline b = baseline_settings();
    r->baseline_window = b.count;
    int st = absolute_limits(s, p, quantity, &r->limits, err);
    if (!st) st = count_rows(s, p, quantity, &r->total, err);
    if (st || !is_level(quantity) || b.count < 1 || r->total < b.count) return st;
    double med = 0;
    if ((st = baseline_median(s, p, quantity, b.count, &med, err))) return st;
    if (med > 0) {
        vb_trend_limits *L = &r->limits;
        L->has_baseline = 1;
        L->baseline_count = (size_t)b.count;
        L->baseline = med;
        L->baseline_alert = b.alert_factor * med;
        L->baseline_danger = b.danger_factor * med;
    }
    return VB_OK;
}

static vb_alarm_state rule_state(double v, double alert, double danger)
{
    return v >= danger ? VB_ALARM_DANGER : v >= alert ? VB_ALARM_ALERT : VB_ALARM_OK;
}

vb_alarm_state trend_state(const trend_rules *r, long long index, double v, unsigned *by)
{
    const vb_trend_limits *L = &r->limits;
    vb_alarm_state a = L->has_absolute ? rule_state(v, L->alert, L->danger) : VB_ALARM_OK;
    vb_alarm_state b = L->has_baseline && index >= r->baseline_window
                           ? rule_state(v, L->baseline_alert, L->baseline_danger)
                           : VB_ALARM_OK;
    vb_alarm_state st = a > b ? a : b;
    *by = 0;
    if (st != VB_ALARM_OK) {
        if (a == st) *by |= VB_ALARM_BY_ABSOLUTE;
        if (b == st) *by |= VB_ALARM_BY_BASELINE;
    }
    return st;
}

int trend_danger(const trend_rules *r, long long index, double *danger)
{
    const vb_trend_limits *L = &r->limits;
    int have = 0;
    if (L->has_absolute) *danger = L->danger, have = 1;
    if (L->has_baseline && index >= r->baseline_window && (!have || L->baseline_danger < *danger))
        *danger = L->baseline_danger, have = 1;
    if (!have) *danger = 0;
    return have;
}
