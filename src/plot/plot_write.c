/*
 * plot_write.c: vb_plot_write and vb_plot_svg: output format, page layout,
 * and the PLplot stream around one figure.
 *
 * The format comes from the extension and picks a cairo device (svgcairo,
 * pngcairo, pdfcairo). PLplot writes to a FILE* and closes it when the stream
 * ends, keeping any write error to itself, so it always draws into an
 * open_memstream: vb_plot_svg returns that buffer, vb_plot_write writes it
 * through a vb_outfile, which checks the write and renames into place.
 * Layout: panels in a grid of equal cells below the title; each cell's
 * margins (in character heights) make room for tick labels, axis labels,
 * panel title and colour bar, taken as the maximum along its row or column
 * so frames line up.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <plplot/plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "plot/plot_impl.h"
#include "vibra/write/outfile.h"
#include "vibra/base/alloc.h"

#define DEFAULT_W 800
#define DEFAULT_H 500
/* Character height: this fraction of the page diagonal-ish size, in mm. */
#define CHAR_FRAC 0.028
/* Room for the y axis label beyond its distance from the frame, character heights. */
#define Y_LABEL_ROOM 1.0

/* PLplot reports recoverable errors through its abort handler; the message is
 * kept here until the figure ends (PLplot's state is global anyway). */
static char pl_abort_message[256];

static void on_abort(const char *msg)
{
    snprintf(pl_abort_message, sizeof pl_abort_message, "%s", msg ? msg : "PLplot error");
}

static const char *device_for(const char *path)
{
    static const char *const ext[][2] = {
        {".svg", "svgcairo"}, {".png", "pngcairo"}, {".pdf", "pdfcairo"}};
    const char *dot = path ? strrchr(path, '.') : NULL;
    if (!dot || strchr(dot, '/')) return NULL;
    for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++)
        if (strcasecmp(dot, ext[i][0]) == 0) return ext[i][1];
    return NULL;
}

int vb_plot_format_ok(const char *path)
{
    return device_for(path) != NULL;
}

/* ---- layout ---- */

typedef struct layout {
    size_t rows, cols;
    double *left, *right, *top, *bottom; /* margins in mm: left/right per column,
                                            top/bottom per row */
} layout;

static int shows_x(const vb_figure *fig, size_t p, size_t cols)
{
    return !fig->share_x || p + cols >= fig->n_panels;
}

static int shows_y(const vb_figure *fig, size_t p, size_t cols)
{
    return !fig->share_y || p % cols == 0;
}

static double max_d(double a, double b)
{
    return a > b ? a : b;
}

/* Widest y tick label of panel p, in characters. */
static double y_label_chars(const vb_panel *pn, vb_plot_range yr)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = vb_plot_axis_ticks(&pn->y, yr, 6, t);
    return vb_plot_widest_label(t, n);
}

static double map_label_chars(const vb_colormap *m)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    vb_plot_range z = vb_plot_map_zrange(m);
    vb_plot_linear_ticks(z.lo, z.hi, 6, t, VB_PLOT_MAX_TICKS, &n, NULL);
    return vb_plot_widest_label(t, n);
}

/* Distance of the y axis label from the frame, character heights. */
static double y_label_disp(double chars)
{
    return 1.5 + 0.92 * chars;
}

static void margins(const vb_figure *fig, const vb_plot_range *yr, double ch, layout *L)
{
    for (size_t p = 0; p < fig->n_panels; p++) {
        const vb_panel *pn = &fig->panels[p];
        size_t r = p / L->cols, c = p % L->cols;
        double left = 1.0, bottom = 1.0, top = pn->title ? 2.2 : 1.0, right = 1.4;
        if (shows_y(fig, p, L->cols))
            left = y_label_disp(y_label_chars(pn, yr[p])) + (pn->y.label ? Y_LABEL_ROOM : 0.0);
        if (shows_x(fig, p, L->cols)) bottom = pn->x.label ? 4.2 : 2.6;
        if (pn->map) right += 3.6 + map_label_chars(pn->map) + 1.8;
        L->left[c] = max_d(L->left[c], left * ch);
        L->right[c] = max_d(L->right[c], right * ch);
        L->top[r] = max_d(L->top[r], top * ch);
        L->bottom[r] = max_d(L->bottom[r], bottom * ch);
    }
}

/* Frames get equal widths and heights; margins differ per column and row. */
static void place(const vb_figure *fig, const layout *L, const vb_plot_page *pg, double title_mm,
                  size_t p, vb_plot_frame *f)
{
    size_t r = p / L->cols, c = p % L->cols;
    double margins_w = 0, margins_h = title_mm, x0 = 0, y1 = pg->h_mm - title_mm;
    for (size_t k = 0; k < L->cols; k++)
        margins_w += L->left[k] + L->right[k];
    for (size_t k = 0; k < L->rows; k++)
        margins_h += L->top[k] + L->bottom[k];
    double fw = (pg->w_mm - margins_w) / (double)L->cols;
    double fh = (pg->h_mm - margins_h) / (double)L->rows;
    for (size_t k = 0; k < c; k++)
        x0 += L->left[k] + fw + L->right[k];
    for (size_t k = 0; k < r; k++)
        y1 -= L->top[k] + fh + L->bottom[k];
    f->page = pg;
    f->vx0 = (x0 + L->left[c]) / pg->w_mm;
    f->vx1 = (x0 + L->left[c] + fw) / pg->w_mm;
    f->vy1 = (y1 - L->top[r]) / pg->h_mm;
    f->vy0 = (y1 - L->top[r] - fh) / pg->h_mm;
    f->x_target = (size_t)fmin(10.0, fmax(3.0, fw / (9.0 * pg->ch_mm)));
    f->y_target = (size_t)fmin(9.0, fmax(3.0, fh / (4.5 * pg->ch_mm)));
    f->label_x = shows_x(fig, p, L->cols);
    f->label_y = shows_y(fig, p, L->cols);
}

/* ---- drawing ---- */

static size_t longest_series(const vb_figure *fig)
{
    size_t n = 1;
    for (size_t p = 0; p < fig->n_panels; p++)
        for (size_t k = 0; k < fig->panels[p].n_series; k++)
            if (fig->panels[p].series[k].n > n) n = fig->panels[p].series[k].n;
    return n;
}

static void page_size(vb_plot_page *pg)
{
    double x0, x1, y0, y1;
    plgspa(&x0, &x1, &y0, &y1);
    pg->w_mm = x1 - x0;
    pg->h_mm = y1 - y0;
    pg->ch_mm = CHAR_FRAC * fmin(pg->h_mm, 0.75 * pg->w_mm);
    plschr(pg->ch_mm, 1.0);
}

static int draw_all(const vb_figure *fig, const vb_plot_range *xr, const vb_plot_range *yr,
                    layout *L, double *buf)
{
    vb_plot_page pg;
    page_size(&pg);
    margins(fig, yr, pg.ch_mm, L);
    double title_mm = fig->title ? 3.2 * pg.ch_mm : 0.0;
    for (size_t p = 0; p < fig->n_panels; p++) {
        vb_plot_frame f;
        memset(&f, 0, sizeof f);
        place(fig, L, &pg, title_mm, p, &f);
        f.xr = xr[p];
        f.yr = yr[p];
        /* the column's widest tick labels set where its y labels go, so they align */
        f.y_label_disp = L->left[p % L->cols] / pg.ch_mm - Y_LABEL_ROOM;
        if (f.vx1 - f.vx0 < 0.02 || f.vy1 - f.vy0 < 0.02) return VB_EINVAL;
        int s = vb_plot_draw_panel(&f, &fig->panels[p], buf);
        if (s) return s;
    }
    if (fig->title) vb_plot_title(fig->title);
    return VB_OK;
}

/* Begin a PLplot stream on device dev writing to out (which PLplot closes). */
static void stream_begin(const vb_figure *fig, const char *dev, FILE *out)
{
    PLINT strm;
    plmkstrm(&strm);
    plsabort(on_abort);
    plsdev(dev);
    plsfile(out);
    plspage(0, 0, fig->width_px ? fig->width_px : DEFAULT_W,
            fig->height_px ? fig->height_px : DEFAULT_H, 0, 0);
    plscolbg(255, 255, 255);
    plinit();
    vb_plot_apply_theme();
    pladv(0);
}

static int alloc_layout(const vb_figure *fig, layout *L, vb_plot_range **ranges, double **buf)
{
    L->cols = fig->n_cols ? fig->n_cols : 1;
    L->rows = (fig->n_panels + L->cols - 1) / L->cols;
    double *m = vb_calloc(2 * (L->rows + L->cols), sizeof *m);
    *ranges = vb_malloc(2 * fig->n_panels * sizeof **ranges);
    *buf = vb_malloc(2 * longest_series(fig) * sizeof **buf);
    if (!m || !*ranges || !*buf) {
        free(m);
        free(*ranges);
        free(*buf);
        return VB_ENOMEM;
    }
    L->left = m;
    L->right = m + L->cols;
    L->top = m + 2 * L->cols;
    L->bottom = m + 2 * L->cols + L->rows;
    return VB_OK;
}

/* Draw the checked fig on device dev into out; out is closed in every case. */
static int render(const vb_figure *fig, const char *dev, FILE *out, vb_error *err)
{
    layout L;
    vb_plot_range *ranges;
    double *buf;
    if (alloc_layout(fig, &L, &ranges, &buf)) {
        fclose(out);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    vb_plot_ranges(fig, ranges, ranges + fig->n_panels);
    PLINT old;
    plgstrm(&old);
    pl_abort_message[0] = '\0';
    stream_begin(fig, dev, out);
    int s = draw_all(fig, ranges, ranges + fig->n_panels, &L, buf);
    plend1();
    plsstrm(old);
    free(L.left);
    free(ranges);
    free(buf);
    if (s == VB_EINVAL)
        return vb_error_set(err, s, "figure too small for its %zu panels", fig->n_panels);
    if (s) return vb_error_set(err, s, "out of memory");
    if (pl_abort_message[0]) return vb_error_set(err, VB_EIO, "PLplot: %s", pl_abort_message);
    return VB_OK;
}

/* Render the checked fig on device dev into a malloc'ed buffer (*buf, *n). */
static int render_to_memory(const vb_figure *fig, const char *dev, char **buf, size_t *n,
                            vb_error *err)
{
    *buf = NULL;
    *n = 0;
    FILE *mf = open_memstream(buf, n);
    if (!mf) return vb_error_set(err, VB_ENOMEM, "out of memory");
    int s = render(fig, dev, mf, err);
    if (!s && (!*buf || *n == 0)) s = vb_error_set(err, VB_EIO, "the plot driver wrote nothing");
    if (s) {
        free(*buf);
        *buf = NULL;
        *n = 0;
    }
    return s;
}

int vb_plot_write(const vb_figure *fig, const char *path, vb_error *err)
{
    const char *dev = device_for(path);
    if (!dev) {
        vb_error_set(err, VB_EUNSUPPORTED, "plot file must end in .svg, .png or .pdf");
        vb_error_locate(err, path, 0, 0, NULL);
        return VB_EUNSUPPORTED;
    }
    int s = vb_plot_check(fig, err);
    if (s) return s;
    /* PLplot closes the FILE it was given and keeps write errors to itself: it
     * draws into memory, and the bytes go out through vb_outfile, which checks. */
    char *buf = NULL;
    size_t n = 0;
    vb_outfile o;
    if (!(s = render_to_memory(fig, dev, &buf, &n, err)) && !(s = vb_outfile_open(&o, path, err))) {
        fwrite(buf, 1, n, o.f);
        s = vb_outfile_commit(&o, err);
    }
    free(buf);
    if (s && err && !err->file[0]) vb_error_locate(err, path, 0, 0, NULL);
    return s;
}

int vb_plot_svg(const vb_figure *fig, char **svg, size_t *len, vb_error *err)
{
    *svg = NULL;
    *len = 0;
    int s = vb_plot_check(fig, err);
    if (s) return s;
    return render_to_memory(fig, "svgcairo", svg, len, err);
}
