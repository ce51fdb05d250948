/*
 * trend_write.c: trends as CSV (a '#' preamble with the limits and the
 * projection, then plain rows) and JSON; current alarms as a table and JSON.
 * Layouts: vibra/write/trend_write.h. Times are ISO 8601 (vb_time_format).
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "write/finite_impl.h"
#include "vibra/write/json.h"
#include "vibra/write/trend_write.h"

#define ASSUMPTION                                                                                 \
    "estimate under linear growth: least-squares line through the latest measurements after "      \
    "the baseline; interval from the slope's 90 % confidence interval (Student t) only"

const char *vb_alarm_state_name(vb_alarm_state s)
{
    return s == VB_ALARM_DANGER ? "danger" : s == VB_ALARM_ALERT ? "alert" : "ok";
}

const char *vb_alarm_by_name(unsigned by)
{
    static const char *const names[4] = {"", "absolute", "baseline", "absolute+baseline"};
    return names[by & 3u];
}

/* "velocity_rms_mm_s": the quantity with its unit, '/' and '^' dropped to '_'. */
static void column_name(const vb_trend *t, char *buf, size_t n)
{
    const char *u = t->unit && strcmp(t->unit, "1") != 0 ? t->unit : "";
    size_t j = (size_t)snprintf(buf, n, "%s%s", t->quantity, *u ? "_" : "");
    for (; *u && j + 1 < n; u++)
        if (*u != '^') buf[j++] = *u == '/' ? '_' : *u;
    buf[j < n ? j : n - 1] = '\0';
}

static int limits_finite(const vb_trend_limits *L)
{
    double x[9] = {L->alert,          L->danger,          L->baseline,
                   L->baseline_alert, L->baseline_danger, L->iso_ab,
                   L->iso_bc,         L->iso_cd,          0};
    return vb_write_finite(8, x);
}

static int trends_finite(const vb_trend *t, size_t n)
{
    for (size_t k = 0; k < n; k++) {
        const vb_trend_projection *p = &t[k].projection;
        if (!limits_finite(&t[k].limits) || !isfinite(p->slope_per_day) || !isfinite(p->danger))
            return 0;
        for (size_t i = 0; i < t[k].n; i++)
            if (!isfinite(t[k].samples[i].value)) return 0;
    }
    return 1;
}

static void stamp(long long s, char out[20])
{
    vb_time_format(s, out);
}

static void csv_preamble(FILE *out, const vb_trend *t)
{
    const vb_trend_limits *L = &t->limits;
    const char *u = t->unit ? t->unit : "";
    fprintf(out, "# %s/%s %s (%s): %zu measurements\n", t->machine, t->point, t->quantity, u, t->n);
    if (L->has_absolute)
        fprintf(out, "#   absolute (%s): alert %.6g, danger %.6g\n", L->absolute_source, L->alert,
                L->danger);
    if (L->has_iso)
        fprintf(out, "#   ISO 10816-3 zone boundaries A/B %.6g, B/C %.6g, C/D %.6g mm/s\n",
                L->iso_ab, L->iso_bc, L->iso_cd);
    if (L->has_baseline)
        fprintf(out, "#   baseline: median of the first %zu = %.6g; alert %.6g, danger %.6g\n",
                L->baseline_count, L->baseline, L->baseline_alert, L->baseline_danger);
    const vb_trend_projection *p = &t->projection;
    if (!p->valid) {
        fprintf(out, "#   projection: none (needs a rising trend of at least 3 measurements "
                     "after the baseline, below danger)\n");
        return;
    }
    char at[20], early[20], late[20];
    stamp(p->danger_s, at);
    stamp(p->danger_early_s, early);
    if (p->danger_late_s == LLONG_MAX)
        snprintf(late, sizeof late, "no upper bound");
    else
        stamp(p->danger_late_s, late);
    fprintf(out,
            "#   projection: danger %.6g reached about %s (90 %%: %s to %s); slope %.6g "
            "%s/day over %zu measurements; %s\n",
            p->danger, at, early, late, p->slope_per_day, u, p->n_fit, ASSUMPTION);
}

int vb_trend_write_csv(FILE *out, const vb_trend *t, size_t n)
{
    if (!trends_finite(t, n)) return VB_ERANGE;
    for (size_t k = 0; k < n; k++)
        csv_preamble(out, &t[k]);
    char col[VB_QUANTITY_MAX + 16];
    if (n)
        column_name(&t[0], col, sizeof col);
    else
        snprintf(col, sizeof col, "value");
    fprintf(out, "machine,point,taken,%s,state,by\n", col);
    for (size_t k = 0; k < n; k++)
        for (size_t i = 0; i < t[k].n; i++) {
            const vb_trend_sample *x = &t[k].samples[i];
            char taken[20];
            stamp(x->taken_s, taken);
            fprintf(out, "%s,%s,%s,%.17g,%s,%s\n", t[k].machine, t[k].point, taken, x->value,
                    vb_alarm_state_name(x->state), vb_alarm_by_name(x->by));
        }
    return ferror(out) ? VB_EIO : VB_OK;
}

static void json_limits(vb_json *js, const vb_trend_limits *L)
{
    vb_json_object_begin(js, "limits");
    if (L->has_absolute) {
        vb_json_object_begin(js, "absolute");
        vb_json_number(js, "alert", L->alert);
        vb_json_number(js, "danger", L->danger);
        vb_json_string(js, "source", L->absolute_source);
        vb_json_object_end(js);
    } else
        vb_json_null(js, "absolute");
    if (L->has_baseline) {
        vb_json_object_begin(js, "baseline");
        vb_json_integer(js, "count", (long long)L->baseline_count);
        vb_json_number(js, "median", L->baseline);
        vb_json_number(js, "alert", L->baseline_alert);
        vb_json_number(js, "danger", L->baseline_danger);
        vb_json_object_end(js);
    } else
        vb_json_null(js, "baseline");
    if (L->has_iso) {
        vb_json_object_begin(js, "iso");
        vb_json_number(js, "ab", L->iso_ab);
        vb_json_number(js, "bc", L->iso_bc);
        vb_json_number(js, "cd", L->iso_cd);
        vb_json_object_end(js);
    } else
        vb_json_null(js, "iso");
    vb_json_object_end(js);
}

static void json_time(vb_json *js, const char *key, long long s)
{
    char t[20];
    stamp(s, t);
    vb_json_string(js, key, t);
}

static void json_projection(vb_json *js, const vb_trend_projection *p)
{
    vb_json_object_begin(js, "projection");
    vb_json_bool(js, "valid", p->valid);
    vb_json_string(js, "assumption", ASSUMPTION);
    vb_json_integer(js, "n_fit", (long long)p->n_fit);
    if (p->n_fit) {
        vb_json_number(js, "slope_per_day", p->slope_per_day);
        vb_json_number(js, "danger", p->danger);
    } else {
        vb_json_null(js, "slope_per_day");
        vb_json_null(js, "danger");
    }
    if (p->valid) {
        json_time(js, "danger_at", p->danger_s);
        json_time(js, "danger_early", p->danger_early_s);
        if (p->danger_late_s == LLONG_MAX)
            vb_json_null(js, "danger_late");
        else
            json_time(js, "danger_late", p->danger_late_s);
    } else {
        vb_json_null(js, "danger_at");
        vb_json_null(js, "danger_early");
        vb_json_null(js, "danger_late");
    }
    vb_json_object_end(js);
}

static void json_point(vb_json *js, const vb_trend *t)
{
    vb_json_object_begin(js, NULL);
    vb_json_string(js, "point", t->point);
    json_limits(js, &t->limits);
    json_projection(js, &t->projection);
    vb_json_array_begin(js, "samples");
    for (size_t i = 0; i < t->n; i++) {
        const vb_trend_sample *x = &t->samples[i];
        vb_json_object_begin(js, NULL);
        vb_json_integer(js, "measurement_id", x->measurement_id);
        json_time(js, "taken", x->taken_s);
        vb_json_number(js, "value", x->value);
        vb_json_string(js, "state", vb_alarm_state_name(x->state));
        vb_json_string(js, "by", vb_alarm_by_name(x->by));
        vb_json_object_end(js);
    }
    vb_json_array_end(js);
    vb_json_object_end(js);
}

int vb_trend_write_json(FILE *out, const vb_trend *t, size_t n)
{
    if (!trends_finite(t, n)) return VB_ERANGE;
    vb_json js;
    vb_json_init(&js, out);
    vb_json_object_begin(&js, NULL);
    vb_json_string(&js, "machine", n ? t[0].machine : "");
    vb_json_string(&js, "quantity", n ? t[0].quantity : "");
    vb_json_string(&js, "unit", n && t[0].unit ? t[0].unit : "");
    vb_json_array_begin(&js, "points");
    for (size_t k = 0; k < n; k++)
        json_point(&js, &t[k]);
    vb_json_array_end(&js);
    vb_json_object_end(&js);
    vb_json_finish(&js);
    return vb_json_status(&js);
}

static int alarms_finite(const vb_alarm *a, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(a[i].value) || !isfinite(a[i].danger) || !isfinite(a[i].ratio)) return 0;
    return 1;
}

/* The unit of a quantity as the alarm list prints it. */
static const char *alarm_unit(const char *quantity)
{
    const char *u = vb_quantity_unit(quantity);
    return u ? u : "";
}

int vb_alarms_write_table(FILE *out, const vb_alarm *a, size_t n)
{
    if (!alarms_finite(a, n)) return VB_ERANGE;
    if (!n) {
        fprintf(out, "no point in alert or danger\n");
        return ferror(out) ? VB_EIO : VB_OK;
    }
    /* name columns as wide as their longest entry, so the columns stay aligned */
    int wm = 7, wp = 5, wq = 8;
    for (size_t i = 0; i < n; i++) {
        wm = (int)fmax(wm, (double)strlen(a[i].machine));
        wp = (int)fmax(wp, (double)strlen(a[i].point));
        wq = (int)fmax(wq, (double)strlen(a[i].quantity));
    }
    fprintf(out, "%-*s %-*s %-*s %-7s %10s %10s %6s %-6s %-19s %-19s %s\n", wm, "machine", wp,
            "point", wq, "quantity", "state", "value", "danger", "ratio", "unit", "latest", "since",
            "by");
    for (size_t i = 0; i < n; i++) {
        char latest[20], since[20];
        stamp(a[i].taken_s, latest);
        stamp(a[i].since_s, since);
        fprintf(out, "%-*s %-*s %-*s %-7s %10.4g %10.4g %6.3f %-6s %-19s %-19s %s\n", wm,
                a[i].machine, wp, a[i].point, wq, a[i].quantity, vb_alarm_state_name(a[i].state),
                a[i].value, a[i].danger, a[i].ratio, alarm_unit(a[i].quantity), latest, since,
                vb_alarm_by_name(a[i].by));
    }
    return ferror(out) ? VB_EIO : VB_OK;
}

int vb_alarms_write_json(FILE *out, const vb_alarm *a, size_t n)
{
    if (!alarms_finite(a, n)) return VB_ERANGE;
    vb_json js;
    vb_json_init(&js, out);
    vb_json_object_begin(&js, NULL);
    vb_json_array_begin(&js, "alarms");
    for (size_t i = 0; i < n; i++) {
        vb_json_object_begin(&js, NULL);
        vb_json_string(&js, "machine", a[i].machine);
        vb_json_string(&js, "point", a[i].point);
        vb_json_string(&js, "quantity", a[i].quantity);
        vb_json_string(&js, "unit", alarm_unit(a[i].quantity));
        vb_json_string(&js, "state", vb_alarm_state_name(a[i].state));
        vb_json_string(&js, "by", vb_alarm_by_name(a[i].by));
        vb_json_number(&js, "value", a[i].value);
        vb_json_number(&js, "danger", a[i].danger);
        vb_json_number(&js, "ratio", a[i].ratio);
        json_time(&js, "latest", a[i].taken_s);
        json_time(&js, "since", a[i].since_s);
        vb_json_object_end(&js);
    }
    vb_json_array_end(&js);
    vb_json_object_end(&js);
    vb_json_finish(&js);
    return vb_json_status(&js);
}
