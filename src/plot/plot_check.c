/*
 * plot_check.c: validation of a figure and its mapping to drawn units.
 *
 * PLplot prints to stderr and may exit() on bad input, so everything it could
 * trip over is rejected here first: non-finite data, values <= 0 on a log
 * axis, zero on a dB axis, empty series, inverted ranges, a colour map on a
 * non-linear axis. Messages name the panel, series and point (1-based).
 */
#include <math.h>
#include <string.h>

#include "plot/plot_impl.h"

/* Most points in one series: PLplot counts in a 32-bit PLINT. */
#define MAX_POINTS 100000000

/* Fraction of the data span added on each side of a fitted range. */
#define FIT_MARGIN 0.05

static const char *series_name(const vb_series *s)
{
    return s->label && s->label[0] ? s->label : "unnamed";
}

double vb_plot_series_x(const vb_series *s, size_t i)
{
    return s->x ? s->x[i] : (double)i;
}

double vb_plot_to_axis(const vb_axis *a, double v)
{
    if (a->scale == VB_AXIS_LOG) return log10(v);
    if (a->scale == VB_AXIS_DB) return 20.0 * log10(fabs(v) / (a->db_ref > 0 ? a->db_ref : 1.0));
    return v;
}

/* Why v cannot be drawn on axis a, or NULL. */
static const char *bad_value(const vb_axis *a, double v)
{
    if (isnan(v)) return "is NaN";
    if (!isfinite(v)) return "is infinite";
    if (a->scale == VB_AXIS_LOG && v <= 0) return "is <= 0 on a log axis";
    if (a->scale == VB_AXIS_DB && v == 0) return "is 0 on a dB axis";
    return NULL;
}

static int check_axis(const vb_axis *a, const char *name, size_t p, vb_error *err)
{
    if (a->scale != VB_AXIS_LINEAR && a->scale != VB_AXIS_LOG && a->scale != VB_AXIS_DB)
        return vb_error_set(err, VB_EINVAL, "panel %zu: %s axis has an unknown scale", p, name);
    if (a->scale == VB_AXIS_DB && strcmp(name, "x") == 0)
        return vb_error_set(err, VB_EINVAL, "panel %zu: a dB scale is for the y axis only", p);
    if (!isfinite(a->db_ref) || a->db_ref < 0)
        return vb_error_set(err, VB_EINVAL, "panel %zu: %s axis db_ref must be > 0", p, name);
    if (!isfinite(a->min) || !isfinite(a->max) || a->min > a->max)
        return vb_error_set(err, VB_EINVAL,
                            "panel %zu: %s axis range [%g, %g] is not finite "
                            "and ascending",
                            p, name, a->min, a->max);
    if (a->min < a->max && a->scale == VB_AXIS_LOG && a->min <= 0)
        return vb_error_set(err, VB_EINVAL, "panel %zu: log %s axis range must be > 0", p, name);
    if (a->n_ticks > VB_PLOT_MAX_TICKS || (a->n_ticks && (!a->tick_at || !a->tick_labels)))
        return vb_error_set(err, VB_EINVAL,
                            "panel %zu: %s axis custom ticks need at most %d "
                            "positions and labels",
                            p, name, VB_PLOT_MAX_TICKS);
    for (size_t i = 0; i < a->n_ticks; i++)
        if (!isfinite(a->tick_at[i]) || (a->scale == VB_AXIS_LOG && a->tick_at[i] <= 0) ||
            !a->tick_labels[i])
            return vb_error_set(err, VB_EINVAL, "panel %zu: %s axis tick %zu is not drawable", p,
                                name, i + 1);
    return VB_OK;
}

static int check_series(const vb_panel *pn, size_t p, size_t k, vb_error *err)
{
    const vb_series *s = &pn->series[k];
    const char *why;
    if (s->n == 0 || !s->y)
        return vb_error_set(err, VB_EINVAL, "panel %zu series %zu ('%s'): no data", p, k + 1,
                            series_name(s));
    if (s->n > MAX_POINTS)
        return vb_error_set(err, VB_EINVAL,
                            "panel %zu series %zu ('%s'): %zu points, more than "
                            "the %d a plot can take",
                            p, k + 1, series_name(s), s->n, MAX_POINTS);
    if (s->color < -1 || s->color >= VB_PLOT_PALETTE_SIZE ||
        (unsigned)s->style > VB_SERIES_LINE_POINTS || !isfinite(s->line_width) ||
        s->line_width < 0 || !isfinite(s->bar_width) || s->bar_width < 0)
        return vb_error_set(err, VB_EINVAL,
                            "panel %zu series %zu ('%s'): bad style, colour, "
                            "line or bar width",
                            p, k + 1, series_name(s));
    for (size_t i = 0; i < s->n; i++) {
        if ((why = bad_value(&pn->x, vb_plot_series_x(s, i))) ||
            (why = bad_value(&pn->y, s->y[i]))) {
            int is_x = bad_value(&pn->x, vb_plot_series_x(s, i)) != NULL;
            return vb_error_set(err, VB_EINVAL, "panel %zu series %zu ('%s') point %zu: %s %s", p,
                                k + 1, series_name(s), i + 1, is_x ? "x" : "y", why);
        }
    }
    return VB_OK;
}

static int ascending(size_t n, const double *v)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1]))) return 0;
    return 1;
}

static int check_map(const vb_panel *pn, size_t p, vb_error *err)
{
    const vb_colormap *m = pn->map;
    if (pn->x.scale != VB_AXIS_LINEAR || pn->y.scale != VB_AXIS_LINEAR)
        return vb_error_set(err, VB_EINVAL, "panel %zu: a colour map needs linear axes", p);
    if (m->nx < 2 || m->ny < 2 || m->nx > MAX_POINTS / m->ny || !m->x || !m->y || !m->z)
        return vb_error_set(err, VB_EINVAL, "panel %zu: colour map needs 2 x 2 to 1e8 cells", p);
    if (!ascending(m->nx, m->x) || !ascending(m->ny, m->y))
        return vb_error_set(err, VB_EINVAL,
                            "panel %zu: colour map x and y must be finite and "
                            "ascending",
                            p);
    for (size_t i = 0; i < m->nx * m->ny; i++)
        if (!isfinite(m->z[i]))
            return vb_error_set(err, VB_EINVAL, "panel %zu: colour map cell (%zu, %zu): z %s", p,
                                i % m->nx + 1, i / m->nx + 1,
                                isnan(m->z[i]) ? "is NaN" : "is infinite");
    if (!isfinite(m->zmin) || !isfinite(m->zmax) || m->zmin > m->zmax)
        return vb_error_set(err, VB_EINVAL, "panel %zu: colour range must be finite, ascending", p);
    return VB_OK;
}

static int check_panel(const vb_panel *pn, size_t p, vb_error *err)
{
    int s;
    if ((s = check_axis(&pn->x, "x", p, err)) || (s = check_axis(&pn->y, "y", p, err))) return s;
    if ((pn->n_series && !pn->series) || (pn->n_markers && !pn->markers))
        return vb_error_set(err, VB_EINVAL, "panel %zu: series or markers missing", p);
    if (pn->n_series == 0 && !pn->map)
        return vb_error_set(err, VB_EINVAL, "panel %zu: nothing to draw", p);
    for (size_t k = 0; k < pn->n_series; k++)
        if ((s = check_series(pn, p, k, err))) return s;
    for (size_t k = 0; k < pn->n_markers; k++) {
        const char *why = bad_value(&pn->x, pn->markers[k].x);
        if (why) return vb_error_set(err, VB_EINVAL, "panel %zu marker %zu: x %s", p, k + 1, why);
    }
    return pn->map ? check_map(pn, p, err) : VB_OK;
}

int vb_plot_check(const vb_figure *fig, vb_error *err)
{
    if (!fig || fig->n_panels == 0 || !fig->panels)
        return vb_error_set(err, VB_EINVAL, "figure has no panels");
    if (fig->width_px < 0 || fig->height_px < 0 || fig->width_px > 20000 ||
        fig->height_px > 20000 || (fig->width_px && fig->width_px < 100) ||
        (fig->height_px && fig->height_px < 100))
        return vb_error_set(err, VB_EINVAL,
                            "figure size %d x %d must be 100..20000 (0: "
                            "default)",
                            fig->width_px, fig->height_px);
    if (fig->n_cols > fig->n_panels)
        return vb_error_set(err, VB_EINVAL, "figure has %zu columns for %zu panels", fig->n_cols,
                            fig->n_panels);
    for (size_t p = 0; p < fig->n_panels; p++) {
        int s = check_panel(&fig->panels[p], p + 1, err);
        if (s) return s;
        const vb_panel *a = &fig->panels[0], *b = &fig->panels[p];
        if ((fig->share_x && a->x.scale != b->x.scale) ||
            (fig->share_y && a->y.scale != b->y.scale))
            return vb_error_set(err, VB_EINVAL,
                                "panel %zu: a shared axis must have the same "
                                "scale in every panel",
                                p + 1);
    }
    return VB_OK;
}

/* ---- ranges ---- */

static void widen(vb_plot_range *r, double v)
{
    if (v < r->lo) r->lo = v;
    if (v > r->hi) r->hi = v;
}

static int needs_margin_x(const vb_panel *pn)
{
    for (size_t k = 0; k < pn->n_series; k++)
        if (pn->series[k].style != VB_SERIES_LINE) return 1;
    return 0;
}

/* Data extent of panel pn in drawn units. */
static void data_extent(const vb_panel *pn, vb_plot_range *xr, vb_plot_range *yr)
{
    xr->lo = yr->lo = INFINITY;
    xr->hi = yr->hi = -INFINITY;
    for (size_t k = 0; k < pn->n_series; k++) {
        const vb_series *s = &pn->series[k];
        for (size_t i = 0; i < s->n; i++) {
            widen(xr, vb_plot_to_axis(&pn->x, vb_plot_series_x(s, i)));
            widen(yr, vb_plot_to_axis(&pn->y, s->y[i]));
        }
        if ((s->style == VB_SERIES_STEM || s->style == VB_SERIES_BAR) &&
            pn->y.scale == VB_AXIS_LINEAR)
            widen(yr, 0.0);
    }
    if (pn->map) {
        const vb_colormap *m = pn->map;
        double hx = 0.5 * (m->x[m->nx - 1] - m->x[0]) / (double)(m->nx - 1);
        double hy = 0.5 * (m->y[m->ny - 1] - m->y[0]) / (double)(m->ny - 1);
        widen(xr, m->x[0] - hx);
        widen(xr, m->x[m->nx - 1] + hx);
        widen(yr, m->y[0] - hy);
        widen(yr, m->y[m->ny - 1] + hy);
    }
}

/* Grow an empty range, add margins: the axis is fitted when min == max. */
static vb_plot_range fit(const vb_axis *a, vb_plot_range r, int margin)
{
    if (a->min < a->max) {
        r.lo = vb_plot_to_axis(a, a->min);
        r.hi = vb_plot_to_axis(a, a->max);
        if (a->scale == VB_AXIS_DB) {
            r.lo = a->min;
            r.hi = a->max;
        }
        return r;
    }
    if (!(r.hi > r.lo)) {
        double h = a->scale == VB_AXIS_LOG ? 0.5 : (r.lo != 0 ? 0.1 * fabs(r.lo) : 1.0);
        r.lo -= h;
        r.hi += h;
    } else if (margin) {
        /* a range starting or ending at exactly 0 (magnitudes, bars) keeps that end */
        double h = FIT_MARGIN * (r.hi - r.lo);
        int keep_lo = a->scale == VB_AXIS_LINEAR && r.lo == 0.0;
        int keep_hi = a->scale == VB_AXIS_LINEAR && r.hi == 0.0;
        if (!keep_lo) r.lo -= h;
        if (!keep_hi) r.hi += h;
    }
    return r;
}

void vb_plot_ranges(const vb_figure *fig, vb_plot_range *xr, vb_plot_range *yr)
{
    size_t n = fig->n_panels;
    for (size_t p = 0; p < n; p++) {
        const vb_panel *pn = &fig->panels[p];
        data_extent(pn, &xr[p], &yr[p]);
        xr[p] = fit(&pn->x, xr[p], needs_margin_x(pn));
        yr[p] = fit(&pn->y, yr[p], pn->map == NULL);
    }
    for (int axis = 0; axis < 2; axis++) {
        vb_plot_range *r = axis ? yr : xr;
        if (!(axis ? fig->share_y : fig->share_x)) continue;
        vb_plot_range all = r[0];
        for (size_t p = 1; p < n; p++) {
            widen(&all, r[p].lo);
            widen(&all, r[p].hi);
        }
        for (size_t p = 0; p < n; p++)
            r[p] = all;
    }
}

vb_plot_range vb_plot_map_zrange(const vb_colormap *m)
{
    vb_plot_range r = {m->zmin, m->zmax};
    if (m->zmin < m->zmax) return r;
    r.lo = INFINITY;
    r.hi = -INFINITY;
    for (size_t i = 0; i < m->nx * m->ny; i++)
        widen(&r, m->z[i]);
    if (!(r.hi > r.lo)) {
        r.lo -= 1.0;
        r.hi += 1.0;
    }
    return r;
}
