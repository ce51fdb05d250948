/*
 * plot_trend.c: the trend figure (vibra/plot/plot_trend.h), a vb_plot_owned
 * holding copies of its data.
 *
 * The ISO zones are drawn as bars one x range wide, painted from the top
 * zone down (D to the top of the axis, then C to the C/D boundary, B to B/C,
 * A to A/B), so each band shows between its two boundaries; both axes have
 * fixed ranges so that the bands fill the panel.
 */
#include <limits.h>
#include <stdio.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/plot/plot_trend.h"

#define SERIES_MAX 11 /* 4 bands, 2 absolute, 3 baseline, history, projection */
#define LABEL_MAX  128
#define DAY_S      86400.0

/* Palette indices (vibra/plot/plot.h, Okabe-Ito). */
enum { BLUE, VERMILLION, GREEN, ORANGE, PURPLE, SKY, BLACK, GREY };

typedef struct panel_data {
    double *xy; /* room for the panel's points, x and y */
    size_t used;
    vb_series *s;
    size_t ns;
} panel_data;

static double *take(panel_data *d, size_t n)
{
    double *p = d->xy + d->used;
    d->used += n;
    return p;
}

static void band(panel_data *d, double x0, double x1, double top, const char *label, int color)
{
    double *x = take(d, 1), *y = take(d, 1);
    x[0] = 0.5 * (x0 + x1), y[0] = top;
    d->s[d->ns++] = (vb_series){.label = label, .n = 1, .x = x, .y = y, .style = VB_SERIES_BAR,
                                .color = color, .bar_width = x1 - x0};
}

static void segment(panel_data *d, double x0, double y0, double x1, double y1, const char *label,
                    int color, int dashed)
{
    double *x = take(d, 2), *y = take(d, 2);
    x[0] = x0, x[1] = x1, y[0] = y0, y[1] = y1;
    d->s[d->ns++] = (vb_series){.label = label, .n = 2, .x = x, .y = y, .color = color,
                                .dashed = dashed, .line_width = 1.2};
}

static double day_of(long long t, long long t0)
{
    return (double)(t - t0) / DAY_S;
}

/* The top of the y axis: above every value and limit drawn. */
static double y_top(const vb_trend *t)
{
    const vb_trend_limits *L = &t->limits;
    double top = 0;
    for (size_t i = 0; i < t->n; i++)
        if (t->samples[i].value > top) top = t->samples[i].value;
    double lim[4] = {L->has_absolute ? L->danger : 0, L->has_baseline ? L->baseline_danger : 0,
                     L->has_iso ? L->iso_cd : 0, t->projection.valid ? t->projection.danger : 0};
    for (int i = 0; i < 4; i++)
        if (lim[i] > top) top = lim[i];
    return top > 0 ? 1.15 * top : 1.0;
}

static void limits(panel_data *d, const vb_trend *t, double x0, double x1, double top)
{
    const vb_trend_limits *L = &t->limits;
    if (L->has_iso) {
        band(d, x0, x1, top, "zone D", VERMILLION);
        band(d, x0, x1, L->iso_cd, "zone C", ORANGE);
        band(d, x0, x1, L->iso_bc, "zone B", SKY);
        band(d, x0, x1, L->iso_ab, "zone A", GREEN);
    }
    if (L->has_absolute && strcmp(L->absolute_source, "iso") != 0) {
        segment(d, x0, L->alert, x1, L->alert, "alert", ORANGE, 0);
        segment(d, x0, L->danger, x1, L->danger, "danger", VERMILLION, 0);
    }
    if (L->has_baseline) {
        segment(d, x0, L->baseline, x1, L->baseline, "baseline", GREY, 1);
        segment(d, x0, L->baseline_alert, x1, L->baseline_alert, "baseline alert", ORANGE, 1);
        segment(d, x0, L->baseline_danger, x1, L->baseline_danger, "baseline danger", VERMILLION,
                1);
    }
}

static void history(panel_data *d, const vb_trend *t, long long t0)
{
    if (!t->n) return;
    double *x = take(d, t->n), *y = take(d, t->n);
    for (size_t i = 0; i < t->n; i++) x[i] = day_of(t->samples[i].taken_s, t0), y[i] = t->samples[i].value;
    d->s[d->ns++] = (vb_series){.label = t->quantity, .n = t->n, .x = x, .y = y,
                                .style = VB_SERIES_LINE_POINTS, .color = BLACK};
}

/* The fitted line from the first fitted measurement to the danger crossing,
 * cut at the right edge x1. */
static void projection(panel_data *d, const vb_trend *t, long long t0, double x1)
{
    const vb_trend_projection *p = &t->projection;
    if (!p->valid || t->n < p->n_fit || p->n_fit < 1) return;
    double xs = day_of(t->samples[t->n - p->n_fit].taken_s, t0), xd = day_of(p->danger_s, t0);
    double xe = xd < x1 ? xd : x1;
    segment(d, xs, p->danger - p->slope_per_day * (xd - xs), xe,
            p->danger - p->slope_per_day * (xd - xe), "projection", PURPLE, 1);
}

/* The time span drawn: every measurement and the projected crossings, these
 * at most half the history (and 30 days) past the latest measurement. */
static void span(const vb_trend *t, size_t n, long long *t0, long long *t1)
{
    *t0 = LLONG_MAX, *t1 = LLONG_MIN;
    for (size_t k = 0; k < n; k++) {
        if (!t[k].n) continue;
        if (t[k].samples[0].taken_s < *t0) *t0 = t[k].samples[0].taken_s;
        if (t[k].samples[t[k].n - 1].taken_s > *t1) *t1 = t[k].samples[t[k].n - 1].taken_s;
    }
    long long ahead = (*t1 - *t0) / 2 > 30 * 86400LL ? (*t1 - *t0) / 2 : 30 * 86400LL;
    long long end = *t1;
    for (size_t k = 0; k < n; k++)
        if (t[k].n && t[k].projection.valid && t[k].projection.danger_s > end)
            end = t[k].projection.danger_s;
    *t1 = end - *t1 > ahead ? *t1 + ahead : end;
}

/* The panels: one per trend with measurements (with of the n). */
static int build(vb_plot_owned *o, const vb_trend *t, size_t n, size_t with)
{
    long long t0, t1;
    span(t, n, &t0, &t1);
    size_t npts = 0;
    for (size_t k = 0; k < n; k++) npts += 2 * t[k].n + 4 * SERIES_MAX;
    vb_panel *pn = vb_plot_owned_alloc(o, with, sizeof *pn);
    vb_series *s = vb_plot_owned_alloc(o, n * SERIES_MAX, sizeof *s);
    double *xy = vb_plot_owned_alloc(o, npts, sizeof(double));
    char *text = vb_plot_owned_alloc(o, (n + 1) * 2 * LABEL_MAX, 1);
    if (!pn || !s || !xy || !text) return VB_ENOMEM;
    double x0 = 0, x1 = day_of(t1, t0);
    if (!(x1 > x0)) x1 = x0 + 1;
    char date[20];
    vb_time_format(t0, date);
    char *xlabel = text + 2 * n * LABEL_MAX;
    snprintf(xlabel, LABEL_MAX, "days since %.10s", date);
    panel_data d = {xy, 0, s, 0};
    size_t np = 0;
    for (size_t k = 0; k < n; k++) {
        if (!t[k].n) continue;
        char *title = text + 2 * k * LABEL_MAX, *ylabel = title + LABEL_MAX;
        snprintf(title, LABEL_MAX, "%s / %s", t[k].machine, t[k].point);
        snprintf(ylabel, LABEL_MAX, "%s (%s)", t[k].quantity, t[k].unit ? t[k].unit : "");
        double top = y_top(&t[k]);
        d.s = s + k * SERIES_MAX, d.ns = 0;
        limits(&d, &t[k], x0, x1, top);
        history(&d, &t[k], t0);
        projection(&d, &t[k], t0, x1);
        vb_legend_mode legend = np == 0 ? VB_LEGEND_AUTO : VB_LEGEND_NONE;
        pn[np++] = (vb_panel){.title = title,
                           .x = {.label = xlabel, .min = x0, .max = x1},
                           .y = {.label = ylabel, .min = 0, .max = top},
                           .n_series = d.ns,
                           .series = d.s,
                              .legend = legend};
    }
    o->fig.n_panels = with, o->fig.panels = pn, o->fig.n_cols = 1, o->fig.share_x = 1;
    o->fig.width_px = 900, o->fig.height_px = (int)(120 + 280 * (with < 8 ? with : 8));
    return VB_OK;
}

int vb_plot_trend_figure(const vb_trend *t, size_t n, vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    size_t with = 0;
    for (size_t k = 0; k < n; k++) with += t[k].n > 0;
    if (!with) return vb_error_set(err, VB_EINVAL, "no measurement to draw in the trend");
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    int st = build(o, t, n, with);
    if (st) {
        vb_figure_free(&o->fig);
        return vb_error_set(err, st, "out of memory for the figure");
    }
    *fig = &o->fig;
    return VB_OK;
}
