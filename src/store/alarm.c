/*
 * alarm.c: vb_alarms_current: the points whose latest measurement of some
 * quantity is in alert or danger under the rules of vibra/store/trend.h,
 * worst first.
 *
 * For each point (of one machine or all) and each quantity stored for it,
 * the rules come from trend_rules.c; the history is then read newest first
 * from the value_trend index and stops at the first measurement below
 * alert, so a point in good condition costs one index row, and an alarm the
 * length of its run. "Since" is the first measurement of that run (the
 * alarm first held then and has held at every measurement after it).
 *
 * Order: ratio = latest value / the lower danger limit in force, largest
 * first; equal ratios by machine, point and quantity name, so the list is
 * the same on every run.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trend_impl.h"
#include "trend_sql_internal.h"
#include "vibra/base/alloc.h"

typedef struct alarm_list {
    vb_alarm *a;
    size_t n, cap;
} alarm_list;

static int push(alarm_list *l, const vb_alarm *x, vb_error *err)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 16;
        vb_alarm *a = vb_realloc_array(l->a, cap, sizeof *a);
        if (!a) return vb_error_set(err, VB_ENOMEM, "out of memory");
        l->a = a, l->cap = cap;
    }
    l->a[l->n++] = *x;
    return VB_OK;
}

/* The latest run at or above alert of one point and quantity; *held = 0 when
 * the latest measurement is OK. */
static int latest_run(vb_store *s, sqlite3_stmt *q, const trend_point *p, const char *quantity,
                      const trend_rules *r, vb_alarm *x, int *held, vb_error *err)
{
    sqlite3_reset(q);
    sqlite3_bind_int64(q, 1, p->id);
    sqlite3_bind_text(q, 2, quantity, -1, SQLITE_TRANSIENT);
    *held = 0;
    long long index = r->total - 1;
    int rc;
    while ((rc = sqlite3_step(q)) == SQLITE_ROW) {
        long long ts = sqlite3_column_int64(q, 0);
        double v = sqlite3_column_double(q, 1);
        unsigned by;
        vb_alarm_state st = trend_state(r, index, v, &by);
        if (st == VB_ALARM_OK) break;
        if (!*held) {
            *held = 1;
            x->state = st, x->by = by, x->value = v, x->taken_s = ts;
            trend_danger(r, index, &x->danger);
            x->ratio = x->danger > 0 ? v / x->danger : 0;
        }
        x->since_s = ts;
        index--;
    }
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) return store_fail(s, "reading the trend", err);
    return VB_OK;
}

/* The next quantity stored for the point after prev (in name order); *found = 0 at the end. */
static int next_quantity(vb_store *s, sqlite3_stmt *q, long long point_id, char *prev,
                         int *found, vb_error *err)
{
    sqlite3_reset(q);
    sqlite3_bind_int64(q, 1, point_id);
    sqlite3_bind_text(q, 2, prev, -1, SQLITE_TRANSIENT);
    int rc = sqlite3_step(q);
    *found = rc == SQLITE_ROW;
    if (*found) {
        const unsigned char *t = sqlite3_column_text(q, 0);
        snprintf(prev, VB_QUANTITY_MAX, "%s", t ? (const char *)t : "");
    }
    return rc == SQLITE_ROW || rc == SQLITE_DONE ? VB_OK : store_fail(s, "reading quantities", err);
}

typedef struct alarm_stmts {
    sqlite3_stmt *points, *quantity, *run;
} alarm_stmts;

static int point_alarms(vb_store *s, alarm_stmts *q, const trend_point *p, const char *machine,
                        const char *point, alarm_list *l, vb_error *err)
{
    char quantity[VB_QUANTITY_MAX] = "";
    int found = 1, st = VB_OK;
    while (!st && !(st = next_quantity(s, q->quantity, p->id, quantity, &found, err)) && found) {
        if (!vb_quantity_unit(quantity)) continue; /* a name this vibra does not know */
        trend_rules r;
        vb_alarm x;
        memset(&x, 0, sizeof x);
        int held = 0;
        if ((st = trend_rules_get(s, p, quantity, &r, err)) ||
            (st = latest_run(s, q->run, p, quantity, &r, &x, &held, err)) || !held)
            continue;
        snprintf(x.machine, sizeof x.machine, "%s", machine);
        snprintf(x.point, sizeof x.point, "%s", point);
        snprintf(x.quantity, sizeof x.quantity, "%s", quantity);
        st = push(l, &x, err);
    }
    return st;
}

static int worst_first(const void *a, const void *b)
{
    const vb_alarm *x = a, *y = b;
    if (x->ratio != y->ratio) return x->ratio < y->ratio ? 1 : -1;
    int c = strcmp(x->machine, y->machine);
    if (!c) c = strcmp(x->point, y->point);
    return c ? c : strcmp(x->quantity, y->quantity);
}

static int all_points(vb_store *s, alarm_stmts *q, long long machine_id, alarm_list *l,
                      vb_error *err)
{
    if (machine_id)
        sqlite3_bind_int64(q->points, 1, machine_id);
    else
        sqlite3_bind_null(q->points, 1);
    int rc, st = VB_OK;
    while (!st && (rc = sqlite3_step(q->points)) == SQLITE_ROW) {
        trend_point p = {sqlite3_column_int64(q->points, 0), sqlite3_column_int(q->points, 1),
                         VB_ISO_RIGID};
        const char *f = (const char *)sqlite3_column_text(q->points, 2);
        if (f && strcmp(f, "flexible") == 0) p.foundation = VB_ISO_FLEXIBLE;
        char machine[VB_NAME_MAX], point[VB_NAME_MAX];
        snprintf(machine, sizeof machine, "%s", (const char *)sqlite3_column_text(q->points, 3));
        snprintf(point, sizeof point, "%s", (const char *)sqlite3_column_text(q->points, 4));
        st = point_alarms(s, q, &p, machine, point, l, err);
    }
    if (!st && rc != SQLITE_DONE) st = store_fail(s, "reading points", err);
    return st;
}

int vb_alarms_current(vb_store *s, const char *machine, vb_alarm **out, size_t *n, vb_error *err)
{
    *out = NULL, *n = 0;
    long long mid = 0;
    trend_point mp;
    int st = machine ? trend_find_machine(s, machine, &mid, &mp, err) : VB_OK;
    alarm_stmts q = {NULL, NULL, NULL};
    if (!st)
        st = trend_prepare(s, "SELECT p.id, m.iso_group, m.foundation, m.name, p.name "
                              "FROM point p JOIN machine m ON m.id = p.machine_id "
                              "WHERE ?1 IS NULL OR m.id = ?1 ORDER BY m.name, p.id",
                           &q.points, err);
    if (!st)
        st = trend_prepare(s, TREND_SQL_NEXT_QUANTITY, &q.quantity, err);
    if (!st)
        st = trend_prepare(s, TREND_SQL_NEWEST, &q.run, err);
    alarm_list l = {NULL, 0, 0};
    if (!st) st = all_points(s, &q, mid, &l, err);
    sqlite3_finalize(q.run);
    sqlite3_finalize(q.quantity);
    sqlite3_finalize(q.points);
    if (st) {
        free(l.a);
        return st;
    }
    if (l.n) qsort(l.a, l.n, sizeof *l.a, worst_first);
    *out = l.a, *n = l.n;
    return VB_OK;
}

void vb_alarms_free(vb_alarm *a)
{
    free(a);
}
