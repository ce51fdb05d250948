/*
 * plot_draw.c: drawing a checked vb_figure with PLplot's cairo drivers.
 *
 * One PLplot stream per figure (plmkstrm ... plend1), writing to a FILE* that
 * PLplot closes when the stream ends. The house theme lives here: page in
 * white, frame and text black, grid light grey, Okabe–Ito series colours,
 * sans-serif text sized from the page height. Axes, ticks, grid, legend and
 * colour bar are drawn by hand (pljoin, plmtex, plfill) from the tick lists
 * of plot_ticks.c, so log decades read 10ⁿ and custom ticks (DOF names) work.
 * Layout is in normalised device coordinates, with margins measured in
 * character heights.
 */
#include <math.h>
#include <plplot/plplot.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

/* cmap0 slots of the theme. */
enum { COL_BG = 0, COL_INK, COL_GRID, COL_GRID_MINOR, COL_MARKER, COL_FRAME, COL_SERIES };

static const unsigned char theme_rgb[COL_SERIES][3] = {
    {255, 255, 255}, {26, 26, 26}, {222, 222, 222}, {240, 240, 240}, {110, 110, 110}, {64, 64, 64}};

/* Okabe & Ito (2008), "Color Universal Design", without yellow (poor on white). */
static const unsigned char palette_rgb[VB_PLOT_PALETTE_SIZE][3] = {
    {0, 114, 178},   {213, 94, 0},   {0, 158, 115}, {230, 159, 0},
    {204, 121, 167}, {86, 180, 233}, {0, 0, 0},     {136, 136, 136}};

/* Viridis (van der Walt & Smith, matplotlib) sampled at 9 points, for colour maps. */
static const double viridis[9][3] = {
    {0.267, 0.005, 0.329}, {0.279, 0.175, 0.483}, {0.230, 0.322, 0.546},
    {0.173, 0.449, 0.558}, {0.128, 0.567, 0.551}, {0.153, 0.680, 0.504},
    {0.363, 0.786, 0.388}, {0.678, 0.864, 0.190}, {0.993, 0.906, 0.144}};

/* Theme sizes. */
#define LINE_WIDTH   1.6 /* series lines, in PLplot width units */
#define TICK_MM      1.4 /* major tick length; minor ticks are half */
#define DOT_MM       0.9 /* scatter and line-point dot radius */
#define LEGEND_SCALE 0.9
#define MARKER_SCALE 0.8
#define TITLE_SCALE  1.2

static int series_color(const vb_series *s, size_t k)
{
    return COL_SERIES + (s->color >= 0 ? s->color : (int)(k % VB_PLOT_PALETTE_SIZE));
}

void vb_plot_text(char *buf, size_t n, const char *s)
{
    size_t j = 0;
    for (const char *p = s ? s : ""; *p && j + 2 < n; p++) {
        if (*p == '#') buf[j++] = '#'; /* PLplot's escape character */
        buf[j++] = *p;
    }
    buf[j] = '\0';
}

double vb_plot_text_width(const char *s)
{
    /* advance widths of cairo's default sans (DejaVu Sans), in PLplot character
     * heights, measured on pngcairo output: digit 0.82, U+2212 1.09 */
    double w = 0;
    for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++) {
        if ((*p & 0xC0) == 0x80) continue;
        if (p[0] == 0xE2 && p[1] == 0x88 && p[2] == 0x92)
            w += 1.09; /* U+2212 minus */
        else if (p[0] == 0xE2 && p[1] == 0x81)
            w += 0.52; /* superscripts */
        else if (p[0] == 0xC2 && (p[1] == 0xB9 || p[1] == 0xB2 || p[1] == 0xB3))
            w += 0.52;
        else if (*p == '.' || *p == ' ' || *p == ',' || *p == '-')
            w += 0.42;
        else
            w += 0.82;
    }
    return w;
}

static void mtex(const char *side, double disp, double pos, double just, const char *s)
{
    char buf[512];
    vb_plot_text(buf, sizeof buf, s);
    plmtex(side, disp, pos, just, buf);
}

static void set_theme(void)
{
    plscmap0n(COL_SERIES + VB_PLOT_PALETTE_SIZE);
    for (int i = 0; i < COL_SERIES; i++)
        plscol0(i, theme_rgb[i][0], theme_rgb[i][1], theme_rgb[i][2]);
    for (int i = 0; i < VB_PLOT_PALETTE_SIZE; i++)
        plscol0(COL_SERIES + i, palette_rgb[i][0], palette_rgb[i][1], palette_rgb[i][2]);
    double in[9], r[9], g[9], b[9];
    for (int i = 0; i < 9; i++) {
        in[i] = i / 8.0;
        r[i] = viridis[i][0];
        g[i] = viridis[i][1];
        b[i] = viridis[i][2];
    }
    plscmap1n(256);
    plscmap1l(1, 9, in, r, g, b, NULL);
}

/* ---- geometry ---- */

/* World units per millimetre of the current viewport, in x and y. */
static void world_per_mm(const vb_plot_frame *f, double *wx, double *wy)
{
    *wx = (f->xr.hi - f->xr.lo) / ((f->vx1 - f->vx0) * f->page->w_mm);
    *wy = (f->yr.hi - f->yr.lo) / ((f->vy1 - f->vy0) * f->page->h_mm);
}

static void use_frame(const vb_plot_frame *f)
{
    plvpor(f->vx0, f->vx1, f->vy0, f->vy1);
    plwind(f->xr.lo, f->xr.hi, f->yr.lo, f->yr.hi);
}

/* Ticks of axis a over r (drawn units) with values in drawn units. */
size_t vb_plot_axis_ticks(const vb_axis *a, vb_plot_range r, size_t target, vb_tick *t)
{
    size_t n = 0;
    if (a->n_ticks) {
        for (size_t i = 0; i < a->n_ticks && n < VB_PLOT_MAX_TICKS; i++) {
            t[n].value = a->scale == VB_AXIS_LOG ? log10(a->tick_at[i]) : a->tick_at[i];
            t[n].labelled = 1;
            snprintf(t[n].label, sizeof t[n].label, "%s", a->tick_labels[i]);
            n++;
        }
    } else if (a->scale == VB_AXIS_LOG) {
        vb_plot_log_ticks(pow(10.0, r.lo), pow(10.0, r.hi), t, VB_PLOT_MAX_TICKS, &n, NULL);
        for (size_t i = 0; i < n; i++)
            t[i].value = log10(t[i].value);
    } else {
        vb_plot_linear_ticks(r.lo, r.hi, target, t, VB_PLOT_MAX_TICKS, &n, NULL);
    }
    size_t m = 0;
    double slack = 1e-9 * (r.hi - r.lo);
    for (size_t i = 0; i < n; i++)
        if (t[i].value >= r.lo - slack && t[i].value <= r.hi + slack) t[m++] = t[i];
    return m;
}

static void draw_grid(const vb_plot_frame *f, const vb_axis *a, const vb_tick *t, size_t n,
                      int vertical)
{
    for (size_t i = 0; i < n; i++) {
        if (!t[i].labelled && a->scale != VB_AXIS_LOG) continue;
        plcol0(t[i].labelled ? COL_GRID : COL_GRID_MINOR);
        plwidth(t[i].labelled ? 0.7 : 0.5);
        if (vertical)
            pljoin(t[i].value, f->yr.lo, t[i].value, f->yr.hi);
        else
            pljoin(f->xr.lo, t[i].value, f->xr.hi, t[i].value);
    }
}

static void draw_tick_marks(const vb_plot_frame *f, const vb_tick *t, size_t n, int vertical)
{
    double wx, wy;
    world_per_mm(f, &wx, &wy);
    plcol0(COL_FRAME);
    plwidth(0.8);
    for (size_t i = 0; i < n; i++) {
        double len = TICK_MM * (t[i].labelled ? 1.0 : 0.5), v = t[i].value;
        if (vertical) {
            pljoin(v, f->yr.lo, v, f->yr.lo + len * wy);
            pljoin(v, f->yr.hi, v, f->yr.hi - len * wy);
        } else {
            pljoin(f->xr.lo, v, f->xr.lo + len * wx, v);
            pljoin(f->xr.hi, v, f->xr.hi - len * wx, v);
        }
    }
}

static void draw_tick_labels(const vb_plot_frame *f, const vb_tick *t, size_t n, int vertical)
{
    plcol0(COL_INK);
    for (size_t i = 0; i < n; i++) {
        if (!t[i].labelled) continue;
        if (vertical)
            mtex("b", 1.4, (t[i].value - f->xr.lo) / (f->xr.hi - f->xr.lo), 0.5, t[i].label);
        else
            mtex("lv", 0.6, (t[i].value - f->yr.lo) / (f->yr.hi - f->yr.lo), 1.0, t[i].label);
    }
}

/* Widest labelled tick of the y axis, in characters (for the left margin). */
double vb_plot_widest_label(const vb_tick *t, size_t n)
{
    double w = 0;
    for (size_t i = 0; i < n; i++) {
        double c = t[i].labelled ? vb_plot_text_width(t[i].label) : 0;
        if (c > w) w = c;
    }
    return w;
}

typedef struct axis_ticks {
    vb_tick x[VB_PLOT_MAX_TICKS], y[VB_PLOT_MAX_TICKS];
    size_t nx, ny;
} axis_ticks;

static void panel_ticks(const vb_plot_frame *f, const vb_panel *pn, axis_ticks *t)
{
    t->nx = vb_plot_axis_ticks(&pn->x, f->xr, f->x_target, t->x);
    t->ny = vb_plot_axis_ticks(&pn->y, f->yr, f->y_target, t->y);
}

/* Frame, tick marks, tick labels, axis labels and title, over the data. */
static void draw_axes(const vb_plot_frame *f, const vb_panel *pn, const axis_ticks *t)
{
    draw_tick_marks(f, t->x, t->nx, 1);
    draw_tick_marks(f, t->y, t->ny, 0);
    plcol0(COL_FRAME);
    plwidth(0.9);
    plbox("bc", 0, 0, "bc", 0, 0);
    plschr(0, 0.92);
    if (f->label_x) draw_tick_labels(f, t->x, t->nx, 1);
    if (f->label_y) draw_tick_labels(f, t->y, t->ny, 0);
    plschr(0, 1.0);
    if (f->label_x && pn->x.label) mtex("b", 3.0, 0.5, 0.5, pn->x.label);
    if (f->label_y && pn->y.label) mtex("l", f->y_label_disp, 0.5, 0.5, pn->y.label);
    if (pn->title) mtex("t", 0.8, 0.5, 0.5, pn->title);
}

/* ---- data ---- */

/* A filled circle of radius r_mm at (x, y) in world units. */
static void dot(const vb_plot_frame *f, double x, double y, double r_mm)
{
    double wx, wy, px[12], py[12];
    world_per_mm(f, &wx, &wy);
    for (int i = 0; i < 12; i++) {
        double a = i * (VB_TWO_PI / 12.0);
        px[i] = x + r_mm * wx * cos(a);
        py[i] = y + r_mm * wy * sin(a);
    }
    plfill(12, px, py);
}

static int inside(const vb_plot_frame *f, double x, double y)
{
    return x >= f->xr.lo && x <= f->xr.hi && y >= f->yr.lo && y <= f->yr.hi;
}

static double baseline(const vb_plot_frame *f, const vb_axis *y)
{
    if (y->scale == VB_AXIS_LINEAR && f->yr.lo <= 0 && f->yr.hi >= 0) return 0.0;
    return f->yr.lo;
}

static double bar_half_width(const vb_series *s, size_t n, const double *x)
{
    if (s->bar_width > 0) return 0.5 * s->bar_width;
    double d = INFINITY;
    for (size_t i = 1; i < n; i++)
        if (fabs(x[i] - x[i - 1]) > 0 && fabs(x[i] - x[i - 1]) < d) d = fabs(x[i] - x[i - 1]);
    return 0.4 * (isfinite(d) ? d : 1.0);
}

static void draw_points(const vb_plot_frame *f, const vb_series *s, size_t n, const double *x,
                        const double *y, const vb_axis *ya)
{
    double y0 = baseline(f, ya), h = bar_half_width(s, n, x);
    plwidth(s->line_width > 0 ? s->line_width : LINE_WIDTH);
    for (size_t i = 0; i < n; i++) {
        if (s->style == VB_SERIES_BAR) {
            double bx[4] = {x[i] - h, x[i] + h, x[i] + h, x[i] - h}, by[4] = {y0, y0, y[i], y[i]};
            plfill(4, bx, by);
            continue;
        }
        if (s->style == VB_SERIES_STEM) pljoin(x[i], y0, x[i], y[i]);
        if (inside(f, x[i], y[i]))
            dot(f, x[i], y[i], s->style == VB_SERIES_SCATTER ? 0.6 * DOT_MM : DOT_MM);
    }
}

static void set_dashes(int dashed)
{
    PLINT mark = 3000, space = 2000;
    if (dashed)
        plstyl(1, &mark, &space);
    else
        plstyl(0, NULL, NULL);
}

/* Series k of pn in drawn units into x, y (each s->n long). */
static void to_drawn(const vb_panel *pn, const vb_series *s, double *x, double *y)
{
    for (size_t i = 0; i < s->n; i++) {
        x[i] = vb_plot_to_axis(&pn->x, vb_plot_series_x(s, i));
        y[i] = vb_plot_to_axis(&pn->y, s->y[i]);
    }
}

static void draw_series(const vb_plot_frame *f, const vb_panel *pn, size_t k, double *buf)
{
    const vb_series *s = &pn->series[k];
    double *x = buf, *y = buf + s->n;
    to_drawn(pn, s, x, y);
    plcol0(series_color(s, k));
    plwidth(s->line_width > 0 ? s->line_width : LINE_WIDTH);
    set_dashes(s->dashed);
    if (s->style == VB_SERIES_LINE || s->style == VB_SERIES_LINE_POINTS) {
        if (s->n > 1)
            plline((PLINT)s->n, x, y);
        else if (inside(f, x[0], y[0]))
            dot(f, x[0], y[0], DOT_MM);
    }
    set_dashes(0);
    if (s->style != VB_SERIES_LINE) draw_points(f, s, s->n, x, y, &pn->y);
}

/* A marker's label, reading upwards just left of the line near the top, on a
 * white tag so curves under it do not cross the text. */
static void marker_label(const vb_plot_frame *f, double x, const char *label)
{
    double wx, wy, ch = MARKER_SCALE * f->page->ch_mm;
    world_per_mm(f, &wx, &wy);
    double top = f->yr.hi - 1.2 * wy, len = vb_plot_text_width(label) * ch;
    double x0 = x - 1.5 * ch * wx, x1 = x - 0.12 * ch * wx, y0 = top - (len + 0.6) * wy;
    double bx[4] = {x0, x1, x1, x0}, by[4] = {y0, y0, top + 0.4 * wy, top + 0.4 * wy};
    plcol0(COL_BG);
    plfill(4, bx, by);
    char buf[256];
    vb_plot_text(buf, sizeof buf, label);
    plschr(0, MARKER_SCALE);
    plcol0(COL_INK);
    plptex(x - 0.8 * ch * wx, top - 0.3 * wy, 0.0, 1.0, 1.0, buf);
    plschr(0, 1.0);
}

static void draw_markers(const vb_plot_frame *f, const vb_panel *pn)
{
    for (size_t k = 0; k < pn->n_markers; k++) {
        double x = vb_plot_to_axis(&pn->x, pn->markers[k].x);
        if (x < f->xr.lo || x > f->xr.hi) continue;
        plcol0(COL_MARKER);
        plwidth(0.9);
        set_dashes(1);
        pljoin(x, f->yr.lo, x, f->yr.hi);
        set_dashes(0);
        if (!pn->markers[k].label) continue;
        marker_label(f, x, pn->markers[k].label);
    }
}

/* ---- legend ---- */

static size_t legend_entries(const vb_panel *pn)
{
    size_t n = 0;
    for (size_t k = 0; k < pn->n_series; k++)
        n += pn->series[k].label && pn->series[k].label[0];
    return n;
}

static int wants_legend(const vb_panel *pn)
{
    size_t n = legend_entries(pn);
    if (pn->legend == VB_LEGEND_NONE || n == 0) return 0;
    return pn->legend == VB_LEGEND_SHOW || n > 1;
}

/* Data points of pn falling in the box [x0,x1]x[y0,y1] (fractions of the frame). */
static size_t crowding(const vb_plot_frame *f, const vb_panel *pn, double x0, double x1, double y0,
                       double y1)
{
    size_t c = 0;
    for (size_t k = 0; k < pn->n_series; k++) {
        const vb_series *s = &pn->series[k];
        size_t step = s->n > 2000 ? s->n / 2000 : 1;
        for (size_t i = 0; i < s->n; i += step) {
            double u = (vb_plot_to_axis(&pn->x, vb_plot_series_x(s, i)) - f->xr.lo) /
                       (f->xr.hi - f->xr.lo);
            double v = (vb_plot_to_axis(&pn->y, s->y[i]) - f->yr.lo) / (f->yr.hi - f->yr.lo);
            c += u >= x0 && u <= x1 && v >= y0 && v <= y1;
        }
    }
    return c;
}

static void legend_entry(const vb_plot_frame *f, const vb_series *s, size_t k, double x, double y,
                         double ch_x, double ch_y)
{
    plcol0(series_color(s, k));
    plwidth(s->line_width > 0 ? s->line_width : LINE_WIDTH);
    double sx = x + 2.4 * ch_x, sy = y;
    if (s->style == VB_SERIES_BAR) {
        double bx[4] = {x, sx, sx, x},
               by[4] = {y - 0.3 * ch_y, y - 0.3 * ch_y, y + 0.3 * ch_y, y + 0.3 * ch_y};
        plfill(4, bx, by);
    } else if (s->style == VB_SERIES_SCATTER) {
        dot(f, 0.5 * (x + sx), y, DOT_MM);
    } else {
        set_dashes(s->dashed);
        pljoin(x, y, sx, sy);
        set_dashes(0);
        if (s->style != VB_SERIES_LINE) dot(f, 0.5 * (x + sx), y, DOT_MM);
    }
    char buf[256];
    vb_plot_text(buf, sizeof buf, s->label);
    plcol0(COL_INK);
    plptex(sx + 0.6 * ch_x, y, 1.0, 0.0, 0.0, buf);
}

/* The frame corner (fractions u, v of the lower-left of a box fw x fh) with
 * the fewest data points under it; top right wins ties. */
static void legend_corner(const vb_plot_frame *f, const vb_panel *pn, double fw, double fh,
                          double *u, double *v)
{
    const double pad = 0.02;
    const double corners[4][2] = {
        {1 - pad - fw, 1 - pad - fh}, {pad, 1 - pad - fh}, {1 - pad - fw, pad}, {pad, pad}};
    size_t best = (size_t)-1;
    for (int c = 0; c < 4; c++) {
        size_t crowd =
            crowding(f, pn, corners[c][0], corners[c][0] + fw, corners[c][1], corners[c][1] + fh);
        if (crowd < best) {
            best = crowd;
            *u = corners[c][0];
            *v = corners[c][1];
        }
    }
}

static void legend_box(double x0, double y0, double x1, double y1)
{
    double bx[4] = {x0, x1, x1, x0}, by[4] = {y0, y0, y1, y1};
    plcol0(COL_BG);
    plfill(4, bx, by);
    plcol0(COL_GRID);
    plwidth(0.7);
    plline(4, bx, by);
    pljoin(x0, y0, x0, y1);
}

static void draw_legend(const vb_plot_frame *f, const vb_panel *pn)
{
    if (!wants_legend(pn)) return;
    double wx, wy, ch = f->page->ch_mm * LEGEND_SCALE, chars = 0, u = 0, v = 0;
    world_per_mm(f, &wx, &wy);
    for (size_t k = 0; k < pn->n_series; k++)
        chars = fmax(chars, vb_plot_text_width(pn->series[k].label));
    double w_mm = (4.8 + chars) * ch, h_mm = (1.7 * (double)legend_entries(pn) + 0.6) * ch;
    legend_corner(f, pn, w_mm / ((f->vx1 - f->vx0) * f->page->w_mm),
                  h_mm / ((f->vy1 - f->vy0) * f->page->h_mm), &u, &v);
    double x0 = f->xr.lo + u * (f->xr.hi - f->xr.lo), y0 = f->yr.lo + v * (f->yr.hi - f->yr.lo);
    double y1 = y0 + h_mm * wy;
    legend_box(x0, y0, x0 + w_mm * wx, y1);
    plschr(0, LEGEND_SCALE);
    size_t row = 0;
    for (size_t k = 0; k < pn->n_series; k++) {
        const vb_series *s = &pn->series[k];
        if (!s->label || !s->label[0]) continue;
        double y = y1 - (1.7 * (double)row++ + 1.15) * ch * wy;
        legend_entry(f, s, k, x0 + 0.8 * ch * wx, y, ch * wx, ch * wy);
    }
    plschr(0, 1.0);
}

/* ---- colour map ---- */

/* plimagefr without a transform takes the values as the corners of the cells:
 * an nx x ny map would come out as (nx-1) x (ny-1) cells, each coloured by its
 * lower-left corner. So the values go in as an (nx+1) x (ny+1) corner grid, the
 * last row and column repeated, over the cells' outer edges: cell (i, j) is
 * then centred at (x[i], y[j]) and coloured by z[i + nx*j], as plot.h states. */
static int draw_map(const vb_panel *pn)
{
    const vb_colormap *m = pn->map;
    size_t cx = m->nx + 1, cy = m->ny + 1;
    double *data = vb_malloc(cx * cy * sizeof *data);
    double **rows = vb_malloc(cx * sizeof *rows);
    if (!data || !rows) {
        free(data);
        free(rows);
        return VB_ENOMEM;
    }
    vb_plot_range z = vb_plot_map_zrange(m);
    for (size_t i = 0; i < cx; i++) { /* clamped: PLplot leaves values outside blank */
        rows[i] = data + i * cy;
        size_t si = i < m->nx ? i : m->nx - 1;
        for (size_t j = 0; j < cy; j++) {
            size_t sj = j < m->ny ? j : m->ny - 1;
            rows[i][j] = fmin(z.hi, fmax(z.lo, m->z[si + m->nx * sj]));
        }
    }
    double hx = 0.5 * (m->x[m->nx - 1] - m->x[0]) / (double)(m->nx - 1);
    double hy = 0.5 * (m->y[m->ny - 1] - m->y[0]) / (double)(m->ny - 1);
    plimagefr((const double *const *)rows, (PLINT)cx, (PLINT)cy, m->x[0] - hx,
              m->x[m->nx - 1] + hx, m->y[0] - hy, m->y[m->ny - 1] + hy, z.lo, z.hi, z.lo, z.hi,
              NULL, NULL);
    free(rows);
    free(data);
    return VB_OK;
}

static void draw_colorbar(const vb_plot_frame *f, const vb_panel *pn)
{
    const vb_colormap *m = pn->map;
    vb_plot_range z = vb_plot_map_zrange(m);
    double gap = 1.2 * f->page->ch_mm / f->page->w_mm, w = 1.6 * f->page->ch_mm / f->page->w_mm;
    vb_plot_frame bar = *f;
    bar.vx0 = f->vx1 + gap;
    bar.vx1 = bar.vx0 + w;
    bar.xr.lo = 0;
    bar.xr.hi = 1;
    bar.yr = z;
    use_frame(&bar);
    double ramp[2][64], *rows[2] = {ramp[0], ramp[1]};
    for (int i = 0; i < 64; i++)
        ramp[0][i] = ramp[1][i] = z.lo + (z.hi - z.lo) * i / 63.0;
    plimagefr((const double *const *)rows, 2, 64, 0, 1, z.lo, z.hi, z.lo, z.hi, z.lo, z.hi, NULL,
              NULL);
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    vb_plot_linear_ticks(z.lo, z.hi, f->y_target, t, VB_PLOT_MAX_TICKS, &n, NULL);
    plcol0(COL_FRAME);
    plwidth(0.8);
    plbox("bc", 0, 0, "bc", 0, 0);
    plcol0(COL_INK);
    double widest = 0;
    for (size_t i = 0; i < n; i++) {
        if (!t[i].labelled || t[i].value < z.lo || t[i].value > z.hi) continue;
        mtex("rv", 0.6, (t[i].value - z.lo) / (z.hi - z.lo), 0.0, t[i].label);
        double c = vb_plot_text_width(t[i].label);
        if (c > widest) widest = c;
    }
    if (m->label) mtex("r", 1.7 + widest, 0.5, 0.5, m->label);
    use_frame(f);
}

/* ---- panel ---- */

int vb_plot_draw_panel(const vb_plot_frame *f, const vb_panel *pn, double *buf)
{
    axis_ticks t;
    use_frame(f);
    panel_ticks(f, pn, &t);
    if (pn->map) {
        if (draw_map(pn)) return VB_ENOMEM;
    } else {
        draw_grid(f, &pn->x, t.x, t.nx, 1);
        draw_grid(f, &pn->y, t.y, t.ny, 0);
    }
    for (size_t k = 0; k < pn->n_series; k++)
        draw_series(f, pn, k, buf);
    draw_markers(f, pn);
    draw_axes(f, pn, &t);
    draw_legend(f, pn);
    if (pn->map) draw_colorbar(f, pn);
    return VB_OK;
}

void vb_plot_apply_theme(void)
{
    set_theme();
}

void vb_plot_title(const char *title)
{
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    plcol0(COL_INK);
    plschr(0, TITLE_SCALE);
    mtex("t", -1.75, 0.5, 0.5, title);
    plschr(0, 1.0);
}
