/*
 * report_fleet_fig.c: the figures of the fleet report (report_fleet_impl.h):
 * a trend panel per quantity (the values against days since the point's
 * first measurement, with the alert and danger levels in force as dashed
 * lines, and the ISO 10816-3 zone boundaries for velocity_rms on a machine
 * with a group) and the latest velocity spectrum over the baseline spectrum.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_fleet_impl.h"
#include "vibra/base/alloc.h"

#define DAY_S 86400.0
#define MAX_LEVELS 5

/* One panel's arrays: days, values and the two-point level lines. */
typedef struct trend_panel {
    double *x, *y;
    double lx[2], ly[MAX_LEVELS][2];
    char ylabel[96], title[96], labels[MAX_LEVELS][48];
    vb_series series[1 + MAX_LEVELS];
} trend_panel;

/* Colours (palette of vibra/plot/plot.h): the value blue; ISO A/B bluish
 * green, alert orange, danger vermillion; the baseline's alert reddish
 * purple and danger black, so that the two sets stay apart. */
enum { C_VALUE = 0, C_DANGER = 1, C_AB = 2, C_ALERT = 3, C_BASE_ALERT = 4, C_BASE_DANGER = 6 };

static size_t add_level(trend_panel *p, size_t k, double level, const char *label, int color)
{
    if (k >= MAX_LEVELS || !(level > 0)) return k;
    p->ly[k][0] = p->ly[k][1] = level;
    snprintf(p->labels[k], sizeof p->labels[k], "%s %.3g", label, level);
    p->series[1 + k] = (vb_series){p->labels[k], 2, p->lx, p->ly[k], VB_SERIES_LINE, color, 1,
                                   1.0, 0};
    return k + 1;
}

/* The levels drawn for a trend: the absolute and the baseline alert/danger,
 * and for velocity_rms with an ISO group the A/B boundary as well. */
static size_t levels(trend_panel *p, const vb_trend *t)
{
    const vb_trend_limits *l = &t->limits;
    size_t k = 0;
    if (l->has_absolute) {
        int iso = strcmp(l->absolute_source, "iso") == 0;
        if (iso) k = add_level(p, k, l->iso_ab, "ISO A/B", C_AB);
        k = add_level(p, k, l->alert, iso ? "ISO B/C (alert)" : "alert", C_ALERT);
        k = add_level(p, k, l->danger, iso ? "ISO C/D (danger)" : "danger", C_DANGER);
    }
    if (l->has_baseline) {
        k = add_level(p, k, l->baseline_alert, "baseline alert", C_BASE_ALERT);
        k = add_level(p, k, l->baseline_danger, "baseline danger", C_BASE_DANGER);
    }
    return k;
}

static int fill_panel(trend_panel *p, const vb_trend *t, long long t0, vb_panel *panel,
                      vb_error *err)
{
    p->x = vb_calloc(t->n, sizeof *p->x);
    p->y = vb_calloc(t->n, sizeof *p->y);
    if (!p->x || !p->y) return vb_error_set(err, VB_ENOMEM, "out of memory");
    double xmax = 1;
    for (size_t i = 0; i < t->n; i++) {
        p->x[i] = (double)(t->samples[i].taken_s - t0) / DAY_S;
        p->y[i] = t->samples[i].value;
        if (p->x[i] > xmax) xmax = p->x[i];
    }
    p->lx[0] = 0, p->lx[1] = xmax;
    p->series[0] = (vb_series){t->quantity, t->n, p->x, p->y, VB_SERIES_LINE_POINTS, C_VALUE, 0, 0,
                                 0};
    size_t nl = levels(p, t);
    snprintf(p->ylabel, sizeof p->ylabel, "%s (%s)", t->quantity, t->unit ? t->unit : "");
    snprintf(p->title, sizeof p->title, "%s %s: %s", t->machine, t->point, t->quantity);
    memset(panel, 0, sizeof *panel);
    panel->title = p->title;
    panel->x.min = 0, panel->x.max = xmax;
    panel->y.label = p->ylabel;
    panel->n_series = 1 + nl;
    panel->series = p->series;
    panel->legend = nl ? VB_LEGEND_SHOW : VB_LEGEND_NONE;
    return VB_OK;
}

int fleet_trend_figure(vb_report *rep, const vb_trend *trends, size_t n, const char *caption,
                       vb_error *err)
{
    if (n == 0) return VB_OK;
    trend_panel *p = vb_calloc(n, sizeof *p);
    vb_panel *panels = vb_calloc(n, sizeof *panels);
    int st = p && panels ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    long long t0 = n && trends[0].n ? trends[0].samples[0].taken_s : 0;
    for (size_t i = 1; i < n; i++)
        if (trends[i].n && trends[i].samples[0].taken_s < t0) t0 = trends[i].samples[0].taken_s;
    for (size_t i = 0; !st && i < n; i++)
        st = fill_panel(&p[i], &trends[i], t0, &panels[i], err);
    char xlabel[64], day[20];
    vb_time_format(t0, day);
    day[10] = '\0';
    snprintf(xlabel, sizeof xlabel, "days since %s", day);
    /* one figure per quantity: PLplot shrinks the text of stacked panels */
    for (size_t i = 0; !st && i < n; i++) {
        panels[i].x.label = xlabel;
        vb_figure fig = {NULL, 1, &panels[i], 1, 0, 0, 1000, 380};
        st = vb_report_figure(rep, &fig, i + 1 == n ? caption : NULL, err);
    }
    for (size_t i = 0; p && i < n; i++)
        free(p[i].x), free(p[i].y);
    free(p);
    free(panels);
    return st;
}

/* Lines of a spectrum up to fmax as x (Hz) and y (mm/s). */
static size_t spectrum_xy(const vb_store_spectrum *sp, double fmax, double *x, double *y)
{
    size_t k = 0;
    for (size_t i = 0; i < sp->n; i++) {
        double f = sp->f0_hz + (double)i * sp->df_hz;
        if (f > fmax) break;
        x[k] = f, y[k] = sp->amplitude[i];
        k++;
    }
    return k;
}

int fleet_spectrum_figure(vb_report *rep, const vb_store_spectrum *latest,
                          const vb_store_spectrum *baseline, const char *latest_label,
                          const char *caption, vb_error *err)
{
    const double fmax = 1000.0; /* the ISO 10816-3 velocity band */
    size_t n = latest->n + baseline->n;
    double *buf = vb_calloc(2 * n, sizeof *buf);
    if (!buf) return vb_error_set(err, VB_ENOMEM, "out of memory");
    double *lx = buf, *ly = buf + latest->n, *bx = buf + 2 * latest->n,
           *by = bx + baseline->n;
    size_t nl = spectrum_xy(latest, fmax, lx, ly), nb = spectrum_xy(baseline, fmax, bx, by);
    char blabel[64];
    snprintf(blabel, sizeof blabel, "baseline (median of %zu)", baseline->n_used);
    vb_series s[2] = {{blabel, nb, bx, by, VB_SERIES_LINE, 6, 0, 1.0, 0},
                      {latest_label, nl, lx, ly, VB_SERIES_LINE, 1, 0, 1.2, 0}};
    vb_panel panel;
    memset(&panel, 0, sizeof panel);
    panel.x.label = "frequency (Hz)";
    panel.y.label = "velocity (mm/s rms)";
    panel.n_series = 2;
    panel.series = s;
    panel.legend = VB_LEGEND_SHOW;
    vb_figure fig = {NULL, 1, &panel, 1, 0, 0, 1000, 420};
    int st = nl && nb ? vb_report_figure(rep, &fig, caption, err) : VB_OK;
    free(buf);
    return st;
}
