/*
 * trend.c: vb_trend_query: the history of one quantity at one point of the
 * store, each measurement with its alarm state (trend_rules.c), and the
 * projection of when the danger limit will be reached.
 *
 * Projection (vibra/store/trend.h): ordinary least squares y = a + b x over
 * the latest k = min(VB_TREND_FIT_MAX, measurements after the baseline)
 * measurements, k >= 3, x in days (gsl_fit_linear, which also gives the
 * slope's variance s^2 / Sxx with s^2 = SSE / (k - 2)). The fitted line goes
 * through the centroid (x_m, y_m); it reaches the danger limit D at
 * x* = x_m + (D - y_m) / b. The interval pivots the line about the centroid
 * with the ends of the slope's 90 % interval b -/+ t_{0.95, k-2} sqrt(var b)
 * (Student t quantile: gsl_cdf_tdist_Pinv), so it states the uncertainty of
 * the growth rate under the assumption that growth is linear; it is not a
 * prediction interval of the fault's life. References: Montgomery, Peck &
 * Vining, Introduction to Linear Regression Analysis, 5th ed. (2012), 2.4.1
 * (the slope's t interval); ISO 13381-1:2015 (prognostics: a projection
 * states its assumptions and confidence).
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include "trend_impl.h"
#include "trend_sql_internal.h"
#include "vibra/base/alloc.h"

/* Times past this (9999-12-31T23:59:59) are beyond any horizon that matters
 * and beyond what ISO 8601 stamps of four-digit years can say. */
#define TREND_TIME_MAX 253402300799LL

/* Up to 8 names from sql (one text parameter or none) as "a, b, c". */
static void some_names(vb_store *s, const char *sql, const char *bind, char *buf, size_t n)
{
    sqlite3_stmt *q;
    buf[0] = '\0';
    if (sqlite3_prepare_v2(s->db, sql, -1, &q, NULL) != SQLITE_OK) return;
    if (bind) sqlite3_bind_text(q, 1, bind, -1, SQLITE_STATIC);
    size_t len = 0;
    for (int i = 0; i < 8 && sqlite3_step(q) == SQLITE_ROW && len + 2 < n; i++) {
        const unsigned char *t = sqlite3_column_text(q, 0);
        int w = snprintf(buf + len, n - len, "%s%s", i ? ", " : "", t ? (const char *)t : "");
        len = w < 0 || (size_t)w >= n - len ? n - 1 : len + (size_t)w;
    }
    sqlite3_finalize(q);
}

static int unknown_machine(vb_store *s, const char *machine, vb_error *err)
{
    char names[256];
    some_names(s, "SELECT name FROM machine ORDER BY name", NULL, names, sizeof names);
    return vb_error_set(err, VB_EINVAL, "store '%s': no machine '%s' on its route (machines: %s)",
                        s->path, machine, names[0] ? names : "none");
}

int trend_find_machine(vb_store *s, const char *machine, long long *id, trend_point *p,
                       vb_error *err)
{
    sqlite3_stmt *q;
    int st = trend_prepare(s, "SELECT id, iso_group, foundation FROM machine WHERE name = ?", &q,
                           err);
    if (st) return st;
    sqlite3_bind_text(q, 1, machine, -1, SQLITE_STATIC);
    int rc = sqlite3_step(q);
    if (rc == SQLITE_ROW) {
        *id = sqlite3_column_int64(q, 0);
        p->iso_group = sqlite3_column_int(q, 1);
        const char *f = (const char *)sqlite3_column_text(q, 2);
        p->foundation = f && strcmp(f, "flexible") == 0 ? VB_ISO_FLEXIBLE : VB_ISO_RIGID;
    }
    sqlite3_finalize(q);
    if (rc == SQLITE_ROW) return VB_OK;
    if (rc != SQLITE_DONE) return store_fail(s, "reading machines", err);
    return unknown_machine(s, machine, err);
}

/* The point's id and its machine's ISO settings; VB_EINVAL naming the store's names. */
static int find_point(vb_store *s, const char *machine, const char *point, trend_point *p,
                      vb_error *err)
{
    long long mid = 0;
    int st = trend_find_machine(s, machine, &mid, p, err);
    sqlite3_stmt *q;
    if (st || (st = trend_prepare(s, "SELECT id FROM point WHERE machine_id = ? AND name = ?", &q,
                                  err)))
        return st;
    sqlite3_bind_int64(q, 1, mid);
    sqlite3_bind_text(q, 2, point, -1, SQLITE_STATIC);
    int rc = sqlite3_step(q);
    if (rc == SQLITE_ROW) p->id = sqlite3_column_int64(q, 0);
    sqlite3_finalize(q);
    if (rc == SQLITE_ROW) return VB_OK;
    if (rc != SQLITE_DONE) return store_fail(s, "reading points", err);
    char names[256];
    some_names(s, "SELECT p.name FROM point p JOIN machine m ON m.id = p.machine_id "
                  "WHERE m.name = ? ORDER BY p.id", machine, names, sizeof names);
    return vb_error_set(err, VB_EINVAL, "store '%s': machine '%s' has no point '%s' (points: %s)",
                        s->path, machine, point, names[0] ? names : "none");
}

int trend_check_quantity(const char *quantity, vb_error *err)
{
    if (vb_quantity_unit(quantity)) return VB_OK;
    return vb_error_set(err, VB_EINVAL,
                        "unknown quantity '%s' (velocity_rms, accel_rms, accel_peak, crest, "
                        "kurtosis, order_1x, order_2x, order_3x, gmf, envelope_bpfo, "
                        "envelope_bpfi, envelope_bsf, envelope_ftf, accel_band_10_1000, "
                        "accel_band_1000_5000, accel_band_5000_20000)",
                        quantity);
}

/* Measurements before since_s: the position of the first sample returned. */
static int count_before(vb_store *s, const trend_point *p, const char *quantity, long long since_s,
                        long long *n, vb_error *err)
{
    *n = 0;
    if (since_s == LLONG_MIN) return VB_OK;
    sqlite3_stmt *q;
    int st = trend_prepare(s, TREND_SQL_COUNT_BEFORE, &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, p->id);
    sqlite3_bind_text(q, 2, quantity, -1, SQLITE_STATIC);
    sqlite3_bind_int64(q, 3, since_s);
    if (sqlite3_step(q) == SQLITE_ROW)
        *n = sqlite3_column_int64(q, 0);
    else
        st = store_fail(s, "counting measurements", err);
    sqlite3_finalize(q);
    return st;
}

static int read_samples(vb_store *s, const trend_point *p, const char *quantity,
                        long long since_s, const trend_rules *r, vb_trend *t, vb_error *err)
{
    long long first = 0;
    int st = count_before(s, p, quantity, since_s, &first, err);
    if (st) return st;
    size_t cap = (size_t)(r->total - first);
    t->samples = cap ? vb_calloc(cap, sizeof *t->samples) : NULL;
    if (cap && !t->samples) return vb_error_set(err, VB_ENOMEM, "out of memory");
    sqlite3_stmt *q;
    if ((st = trend_prepare(s, TREND_SQL_SAMPLES, &q, err)))
        return st;
    sqlite3_bind_int64(q, 1, p->id);
    sqlite3_bind_text(q, 2, quantity, -1, SQLITE_STATIC);
    sqlite3_bind_int64(q, 3, since_s);
    int rc;
    while (t->n < cap && (rc = sqlite3_step(q)) == SQLITE_ROW) {
        vb_trend_sample *x = &t->samples[t->n];
        x->measurement_id = sqlite3_column_int64(q, 0);
        x->taken_s = sqlite3_column_int64(q, 1);
        x->value = sqlite3_column_double(q, 2);
        x->state = trend_state(r, first + (long long)t->n, x->value, &x->by);
        t->n++;
    }
    if (t->n < cap) st = store_fail(s, "reading the trend", err);
    sqlite3_finalize(q);
    return st;
}

/* The latest k measurements, oldest first, x in days before the latest. */
static int fit_points(vb_store *s, const trend_point *p, const char *quantity, int k, double *x,
                      double *y, long long *t_last, vb_error *err)
{
    sqlite3_stmt *q;
    int st = trend_prepare(s, TREND_SQL_LATEST, &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, p->id);
    sqlite3_bind_text(q, 2, quantity, -1, SQLITE_STATIC);
    sqlite3_bind_int(q, 3, k);
    int i = 0;
    while (i < k && sqlite3_step(q) == SQLITE_ROW) {
        long long ts = sqlite3_column_int64(q, 0);
        if (i == 0) *t_last = ts;
        x[k - 1 - i] = (double)(ts - *t_last) / 86400.0;
        y[k - 1 - i] = sqlite3_column_double(q, 1);
        i++;
    }
    sqlite3_finalize(q);
    return i == k ? VB_OK : store_fail(s, "reading the trend", err);
}

/* The time x days after t_last, clamped to +-TREND_TIME_MAX. */
static long long at_day(long long t_last, double x)
{
    double t = (double)t_last + x * 86400.0;
    if (t >= (double)TREND_TIME_MAX) return TREND_TIME_MAX;
    return t <= -(double)TREND_TIME_MAX ? -TREND_TIME_MAX : llround(t);
}

static int project(vb_store *s, const trend_point *p, const char *quantity, const trend_rules *r,
                   vb_trend_projection *pr, vb_error *err)
{
    memset(pr, 0, sizeof *pr);
    long long after = r->total - r->baseline_window;
    int k = after < VB_TREND_FIT_MAX ? (int)after : VB_TREND_FIT_MAX;
    double danger;
    if (k < 3 || !trend_danger(r, r->total - 1, &danger)) return VB_OK;
    double x[VB_TREND_FIT_MAX], y[VB_TREND_FIT_MAX], c0, c1, v00, v01, v11, sse;
    long long t_last = 0;
    int st = fit_points(s, p, quantity, k, x, y, &t_last, err);
    if (st) return st;
    gsl_fit_linear(x, 1, y, 1, (size_t)k, &c0, &c1, &v00, &v01, &v11, &sse);
    pr->n_fit = (size_t)k;
    pr->slope_per_day = c1;
    pr->danger = danger;
    if (!(c1 > 0) || !isfinite(c1) || y[k - 1] >= danger) return VB_OK;
    double xm = 0, ym = 0;
    for (int i = 0; i < k; i++) xm += x[i] / k, ym += y[i] / k;
    double half = gsl_cdf_tdist_Pinv(0.95, (double)(k - 2)) * sqrt(v11);
    double hi = c1 + half, lo = c1 - half;
    pr->danger_s = at_day(t_last, xm + (danger - ym) / c1);
    if (pr->danger_s >= TREND_TIME_MAX) return VB_OK; /* beyond any horizon: no projection */
    long long a = at_day(t_last, xm + (danger - ym) / hi);
    if (lo > 0) {
        long long b = at_day(t_last, xm + (danger - ym) / lo);
        pr->danger_early_s = a < b ? a : b;
        pr->danger_late_s = a < b ? b : a;
        if (pr->danger_late_s >= TREND_TIME_MAX) pr->danger_late_s = LLONG_MAX;
    } else {
        pr->danger_early_s = a;
        pr->danger_late_s = LLONG_MAX;
    }
    pr->valid = 1;
    return VB_OK;
}

int vb_trend_query(vb_store *s, const char *machine, const char *point, const char *quantity,
                   long long since_s, vb_trend *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    int st = trend_check_quantity(quantity, err);
    trend_point p = {0, 0, VB_ISO_RIGID};
    trend_rules r;
    if (!st) st = find_point(s, machine, point, &p, err);
    if (!st) st = trend_rules_get(s, &p, quantity, &r, err);
    if (st) return st;
    snprintf(out->machine, sizeof out->machine, "%s", machine);
    snprintf(out->point, sizeof out->point, "%s", point);
    snprintf(out->quantity, sizeof out->quantity, "%s", quantity);
    out->unit = vb_quantity_unit(quantity);
    out->limits = r.limits;
    st = read_samples(s, &p, quantity, since_s, &r, out, err);
    if (!st) st = project(s, &p, quantity, &r, &out->projection, err);
    if (st) vb_trend_free(out);
    return st;
}

void vb_trend_free(vb_trend *t)
{
    if (!t) return;
    free(t->samples);
    t->samples = NULL;
    t->n = 0;
}

int vb_trend_points(vb_store *s, const char *machine, char (**names)[VB_NAME_MAX], size_t *n,
                    vb_error *err)
{
    *names = NULL, *n = 0;
    long long mid = 0;
    trend_point p;
    sqlite3_stmt *q;
    int st = trend_find_machine(s, machine, &mid, &p, err);
    if (st || (st = trend_prepare(s, "SELECT name FROM point WHERE machine_id = ? ORDER BY id", &q,
                                  err)))
        return st;
    sqlite3_bind_int64(q, 1, mid);
    size_t cap = 0;
    int rc;
    while (!st && (rc = sqlite3_step(q)) == SQLITE_ROW) {
        if (*n == cap) {
            cap = cap ? 2 * cap : 8;
            char(*more)[VB_NAME_MAX] = vb_realloc_array(*names, cap, sizeof *more);
            if (!more) {
                st = vb_error_set(err, VB_ENOMEM, "out of memory");
                break;
            }
            *names = more;
        }
        snprintf((*names)[(*n)++], VB_NAME_MAX, "%s", (const char *)sqlite3_column_text(q, 0));
    }
    if (!st && rc != SQLITE_DONE) st = store_fail(s, "reading points", err);
    sqlite3_finalize(q);
    if (st) free(*names), *names = NULL, *n = 0;
    return st;
}
