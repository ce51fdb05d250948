/*
 * test_trend_write.c: the trend and alarm writers (vibra/write/trend_write.h):
 * column names with their unit, states and rules by name, the projection's
 * unbounded end as null, the '#' preamble before one header row, and a
 * non-finite number refused with nothing written.
 */
#define _POSIX_C_SOURCE 200809L
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/vibra.h"

static vb_trend sample_trend(vb_trend_sample *x, const char *quantity, const char *unit)
{
    vb_trend t;
    memset(&t, 0, sizeof t);
    snprintf(t.machine, sizeof t.machine, "pump-3");
    snprintf(t.point, sizeof t.point, "DE-H");
    snprintf(t.quantity, sizeof t.quantity, "%s", quantity);
    t.unit = unit;
    x[0] = (vb_trend_sample){1, 1767600000LL, 1.25, VB_ALARM_OK, 0};
    x[1] = (vb_trend_sample){2, 1767600000LL + 86400, 2.875, VB_ALARM_ALERT,
                             VB_ALARM_BY_ABSOLUTE | VB_ALARM_BY_BASELINE};
    t.samples = x, t.n = 2;
    t.limits.has_absolute = 1, t.limits.alert = 2.8, t.limits.danger = 4.5;
    snprintf(t.limits.absolute_source, sizeof t.limits.absolute_source, "iso");
    t.projection = (vb_trend_projection){
        1, 3, 0.0385, 4.5, 1767600000LL + 40 * 86400, 1767600000LL + 30 * 86400, LLONG_MAX};
    return t;
}

static char *written(int (*w)(FILE *, const vb_trend *, size_t), const vb_trend *t, int *st)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    *st = w(f, t, 1);
    fclose(f);
    return buf;
}

Test(trend_write, csv)
{
    vb_trend_sample x[2];
    vb_trend t = sample_trend(x, "velocity_rms", "mm/s");
    int st;
    char *out = written(vb_trend_write_csv, &t, &st);
    cr_assert_eq(st, VB_OK);
    cr_assert(strstr(out, "\nmachine,point,taken,velocity_rms_mm_s,state,by\n"), "%s", out);
    cr_assert(strstr(out, "pump-3,DE-H,2026-01-06T08:00:00,2.875,alert,absolute+baseline\n"), "%s",
              out);
    cr_assert(strstr(out, "pump-3,DE-H,2026-01-05T08:00:00,1.25,ok,\n"), "%s", out);
    cr_assert(strstr(out, "no upper bound"), "%s", out);
    cr_assert_eq(out[0], '#');
    free(out);
    t = sample_trend(x, "envelope_bpfo", "m/s^2");
    out = written(vb_trend_write_csv, &t, &st);
    cr_assert(strstr(out, ",envelope_bpfo_m_s2,"), "%s", out);
    free(out);
    t = sample_trend(x, "crest", "1");
    out = written(vb_trend_write_csv, &t, &st);
    cr_assert(strstr(out, ",taken,crest,state,"), "%s", out);
    free(out);
}

Test(trend_write, json)
{
    vb_trend_sample x[2];
    vb_trend t = sample_trend(x, "velocity_rms", "mm/s");
    int st;
    char *out = written(vb_trend_write_json, &t, &st);
    cr_assert_eq(st, VB_OK);
    cr_assert(strstr(out, "\"danger_late\": null"), "%s", out);
    cr_assert(strstr(out, "\"danger_at\": \"2026-02-14T08:00:00\""), "%s", out);
    cr_assert(strstr(out, "\"baseline\": null"), "%s", out);
    cr_assert(strstr(out, "\"by\": \"absolute+baseline\""), "%s", out);
    free(out);
}

Test(trend_write, refuses_nonfinite)
{
    vb_trend_sample x[2];
    vb_trend t = sample_trend(x, "velocity_rms", "mm/s");
    x[1].value = NAN;
    int (*w[2])(FILE *, const vb_trend *, size_t) = {vb_trend_write_csv, vb_trend_write_json};
    for (int i = 0; i < 2; i++) {
        int st;
        char *out = written(w[i], &t, &st);
        cr_assert_eq(st, VB_ERANGE);
        cr_assert_eq(strlen(out), 0, "%s", out);
        free(out);
    }
    vb_alarm a;
    memset(&a, 0, sizeof a);
    a.value = INFINITY, a.danger = 4.5, a.ratio = INFINITY;
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    cr_assert_eq(vb_alarms_write_table(f, &a, 1), VB_ERANGE);
    cr_assert_eq(vb_alarms_write_json(f, &a, 1), VB_ERANGE);
    fclose(f);
    cr_assert_eq(len, 0);
    free(buf);
}

Test(trend_write, alarms)
{
    vb_alarm a[1];
    memset(a, 0, sizeof a);
    snprintf(a[0].machine, sizeof a[0].machine, "pump-3");
    snprintf(a[0].point, sizeof a[0].point, "DE-H");
    snprintf(a[0].quantity, sizeof a[0].quantity, "envelope_bpfo");
    a[0].state = VB_ALARM_DANGER, a[0].by = VB_ALARM_BY_BASELINE;
    a[0].value = 5.25, a[0].danger = 5.0, a[0].ratio = 1.05;
    a[0].taken_s = 1767600000LL, a[0].since_s = 1767600000LL - 86400;
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    cr_assert_eq(vb_alarms_write_json(f, a, 1), VB_OK);
    fclose(f);
    cr_assert(strstr(buf, "\"unit\": \"m/s^2\""), "%s", buf);
    cr_assert(strstr(buf, "\"since\": \"2026-01-04T08:00:00\""), "%s", buf);
    cr_assert(strstr(buf, "\"state\": \"danger\""), "%s", buf);
    free(buf);
    buf = NULL;
    f = open_memstream(&buf, &len);
    cr_assert_eq(vb_alarms_write_table(f, a, 0), VB_OK);
    fclose(f);
    cr_assert(strstr(buf, "no point in alert or danger"), "%s", buf);
    free(buf);
}
