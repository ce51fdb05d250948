/*
 * plot_stab.c: the stabilisation-diagram figure (vibra/plot/plot_stab.h), a
 * vb_plot_owned holding copies of its data.
 *
 * One scatter series per status that has poles in the frequency range, then
 * the backdrop line, then the selected poles as vertical markers. The
 * backdrop b(f) maps onto the order axis as
 *     y = y_top (log10 max(b, b_lo) - log10 b_lo) / (log10 b_hi - log10 b_lo)
 * with b_hi the largest value, b_lo the smallest positive one but at least
 * b_hi 1e-8, and y_top the highest model order (1 when there is no order).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/plot/plot_stab.h"

#define MARK_LABEL_MAX 32
#define LEGEND_MAX     96
#define DECADES_MAX    8.0

/* Palette indices (vibra/plot/plot.h, Okabe-Ito). */
enum { BLUE, VERMILLION, GREEN, ORANGE, PURPLE, SKY, BLACK, GREY };

typedef struct status_style {
    vb_stab_status status;
    int color;
    const char *label;
} status_style;

static const status_style STYLES[] = {
    {VB_STAB_NEW, GREY, "o new"},
    {VB_STAB_FREQ, SKY, "f frequency"},
    {VB_STAB_DAMP, ORANGE, "d frequency, damping"},
    {VB_STAB_VEC, PURPLE, "v frequency, vector"},
    {VB_STAB_STABLE, GREEN, "+ stable"},
};
#define N_STYLES (sizeof STYLES / sizeof STYLES[0])

static int check_args(const vb_stab_diagram *d, size_t n_freq, const double *freq_hz,
                      const double *backdrop, const size_t *sel, size_t n_sel, vb_error *err)
{
    size_t np = d ? d->n_poles : 0;
    if (np == 0 && n_freq == 0)
        return vb_error_set(err, VB_EINVAL, "stabilisation diagram: no pole and no backdrop");
    if (n_freq && (!freq_hz || !backdrop))
        return vb_error_set(err, VB_EINVAL, "stabilisation diagram: backdrop arrays missing");
    for (size_t k = 0; k < n_freq; k++) {
        if (!isfinite(freq_hz[k]) || !isfinite(backdrop[k]))
            return vb_error_set(err, VB_EINVAL,
                                "stabilisation diagram: backdrop line %zu is not finite", k + 1);
        if (k && !(freq_hz[k] > freq_hz[k - 1]))
            return vb_error_set(err, VB_EINVAL,
                                "stabilisation diagram: backdrop frequencies not increasing at "
                                "line %zu",
                                k + 1);
    }
    for (size_t p = 0; p < np; p++)
        if (!isfinite(d->pole[p].freq_hz))
            return vb_error_set(err, VB_EINVAL, "stabilisation diagram: pole %zu is not finite",
                                p + 1);
    if (n_sel && !sel) return vb_error_set(err, VB_EINVAL, "stabilisation diagram: no selection");
    for (size_t i = 0; i < n_sel; i++)
        if (sel[i] >= np)
            return vb_error_set(err, VB_EINVAL,
                                "stabilisation diagram: selected pole %zu is not in the diagram "
                                "(%zu poles)",
                                sel[i], np);
    return VB_OK;
}

/* The frequency range drawn: the backdrop's, else the poles'. */
static void x_range(const vb_stab_diagram *d, size_t n_freq, const double *freq_hz, double *x0,
                    double *x1)
{
    if (n_freq) {
        *x0 = freq_hz[0], *x1 = freq_hz[n_freq - 1];
    } else {
        *x0 = INFINITY, *x1 = -INFINITY;
        for (size_t p = 0; p < d->n_poles; p++)
            *x0 = fmin(*x0, d->pole[p].freq_hz), *x1 = fmax(*x1, d->pole[p].freq_hz);
    }
    if (!(*x1 > *x0)) {
        double h = *x0 != 0 ? 0.05 * fabs(*x0) : 1;
        *x0 -= h, *x1 += h;
    }
}

static int inside(double f, double x0, double x1)
{
    return f >= x0 && f <= x1;
}

/* Scatter series for each status with poles inside [x0, x1]; count. */
static size_t pole_series(const vb_stab_diagram *d, double x0, double x1, double *xy, vb_series *s)
{
    size_t ns = 0, np = d ? d->n_poles : 0;
    for (size_t k = 0; k < N_STYLES; k++) {
        double *x = xy, *y;
        size_t m = 0;
        for (size_t p = 0; p < np; p++)
            if (d->pole[p].status == STYLES[k].status && inside(d->pole[p].freq_hz, x0, x1))
                x[m++] = d->pole[p].freq_hz;
        if (!m) continue;
        y = x + m, m = 0;
        for (size_t p = 0; p < np; p++)
            if (d->pole[p].status == STYLES[k].status && inside(d->pole[p].freq_hz, x0, x1))
                y[m++] = (double)d->pole[p].order;
        xy += 2 * m;
        s[ns++] = (vb_series){.label = STYLES[k].label,
                              .n = m,
                              .x = x,
                              .y = y,
                              .style = VB_SERIES_SCATTER,
                              .color = STYLES[k].color};
    }
    return ns;
}

/* The backdrop mapped onto [0, y_top]; the legend text names its decades. */
static void backdrop_series(size_t n, const double *f, const double *b, double y_top, double *xy,
                            char *legend, vb_series *s)
{
    double hi = 0, lo = INFINITY;
    for (size_t k = 0; k < n; k++)
        hi = fmax(hi, b[k]);
    for (size_t k = 0; k < n; k++)
        if (b[k] > 0) lo = fmin(lo, b[k]);
    if (!(hi > 0)) hi = 1, lo = 0.1; /* nothing positive: a flat line at the bottom */
    lo = fmax(lo, hi * pow(10, -DECADES_MAX));
    double l0 = log10(lo), span = log10(hi) - l0;
    if (!(span > 0)) span = 1;
    double *x = xy, *y = xy + n;
    for (size_t k = 0; k < n; k++) {
        x[k] = f[k];
        y[k] = y_top * (log10(fmax(b[k], lo)) - l0) / span;
    }
    snprintf(legend, LEGEND_MAX, "mode indicator (log, %.2g to %.2g)", lo, hi);
    *s = (vb_series){.label = legend, .n = n, .x = x, .y = y, .color = BLUE, .line_width = 1.0};
}

static size_t max_order(const vb_stab_diagram *d)
{
    size_t top = 0;
    for (size_t i = 0; d && i < d->n_orders; i++)
        if (d->order[i] > top) top = d->order[i];
    return top;
}

static int build(vb_plot_owned *o, const vb_stab_diagram *d, size_t n_freq, const double *freq_hz,
                 const double *backdrop, const size_t *sel, size_t n_sel, const char *title)
{
    size_t np = d ? d->n_poles : 0;
    vb_series *s = vb_plot_owned_alloc(o, N_STYLES + 1, sizeof *s);
    vb_panel *pn = vb_plot_owned_alloc(o, 1, sizeof *pn);
    double *xy = vb_plot_owned_alloc(o, 2 * (np + n_freq) + 1, sizeof(double));
    vb_marker *mk = vb_plot_owned_alloc(o, n_sel + 1, sizeof *mk);
    char *text = vb_plot_owned_alloc(o, n_sel * MARK_LABEL_MAX + LEGEND_MAX, 1);
    const char *t = title ? title : "stabilisation diagram";
    char *tcopy = vb_plot_owned_alloc(o, strlen(t) + 1, 1);
    if (!s || !pn || !xy || !mk || !text || !tcopy) return VB_ENOMEM;
    memcpy(tcopy, t, strlen(t) + 1);
    double x0, x1;
    x_range(d, n_freq, freq_hz, &x0, &x1);
    size_t ns = pole_series(d, x0, x1, xy, s), top = max_order(d);
    double y_top = top ? (double)top : 1.0;
    if (n_freq)
        backdrop_series(n_freq, freq_hz, backdrop, y_top, xy + 2 * np,
                        text + n_sel * MARK_LABEL_MAX, &s[ns++]);
    size_t nm = 0;
    for (size_t i = 0; i < n_sel; i++) {
        double f = d->pole[sel[i]].freq_hz;
        if (!inside(f, x0, x1)) continue;
        char *label = text + i * MARK_LABEL_MAX;
        snprintf(label, MARK_LABEL_MAX, "%.4g Hz", f);
        mk[nm++] = (vb_marker){.x = f, .label = label};
    }
    pn[0] = (vb_panel){.x = {.label = "frequency (Hz)", .min = x0, .max = x1},
                       .y = {.label = "model order", .min = 0, .max = y_top * 1.08},
                       .n_series = ns,
                       .series = s,
                       .n_markers = nm,
                       .markers = mk,
                       .legend = VB_LEGEND_SHOW};
    o->fig.title = tcopy;
    o->fig.n_panels = 1;
    o->fig.panels = pn;
    o->fig.width_px = 900, o->fig.height_px = 560;
    return VB_OK;
}

int vb_plot_stab_figure(const vb_stab_diagram *d, size_t n_freq, const double *freq_hz,
                        const double *backdrop, const size_t *sel, size_t n_sel, const char *title,
                        vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    int st = check_args(d, n_freq, freq_hz, backdrop, sel, n_sel, err);
    if (st) return st;
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    if (build(o, d, n_freq, freq_hz, backdrop, sel, n_sel, title) != VB_OK) {
        vb_figure_free(&o->fig);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    }
    *fig = &o->fig;
    return VB_OK;
}
