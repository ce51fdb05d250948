/*
 * plot_response.c: Bode, Nyquist and time-history figures (see vibra/plot_response.h).
 *
 * Each figure is a vb_plot_owned: the figure and copies of everything it
 * draws in one allocation list, freed by vb_figure_free, so it outlives the
 * results it was made from (a report can keep it).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "base/util_internal.h"
#include "vibra/plot/plot_response.h"
#include "vibra/base/alloc.h"

#define MAX_PEAK_MARKERS 16
#define TEXT_MAX         96

static const double phase_at[] = {-180, -90, 0, 90, 180};
static const char *const phase_labels[] = {"-180", "-90", "0", "90", "180"};

/* −180 .. 180 degrees with ticks every 90. */
static vb_axis phase_axis(void)
{
    vb_axis a = {.label = "phase (deg)",
                 .min = -180,
                 .max = 180,
                 .n_ticks = 5,
                 .tick_at = phase_at,
                 .tick_labels = phase_labels};
    return a;
}

static char *owned_text(vb_plot_owned *o, const char *s)
{
    char *p = s ? vb_plot_owned_alloc(o, strlen(s) + 1, 1) : NULL;
    if (p) memcpy(p, s, strlen(s) + 1);
    return p;
}

/* Magnitude (|H| > 0 only, and f > 0 on a log axis) and phase series. */
static int bode_series(vb_plot_owned *o, const vb_frf *frf, int log_x, vb_series *s)
{
    size_t n = frf->n, nm = 0, np = 0;
    double *f = vb_plot_owned_alloc(o, n, sizeof(double));
    double *mag = vb_plot_owned_alloc(o, n, sizeof(double));
    double *fp = vb_plot_owned_alloc(o, n, sizeof(double));
    double *ph = vb_plot_owned_alloc(o, n, sizeof(double));
    if (!f || !mag || !fp || !ph) return VB_ENOMEM;
    for (size_t k = 0; k < n; k++) {
        double fk = frf->freq_hz[k], m = hypot(frf->re[k], frf->im[k]);
        if (log_x && !(fk > 0)) continue;
        if (m > 0 && isfinite(m)) f[nm] = fk, mag[nm++] = m;
        fp[np] = fk, ph[np++] = atan2(frf->im[k], frf->re[k]) * 180.0 / VB_PI;
    }
    if (nm == 0) return VB_EINVAL;
    s[0] = (vb_series){.n = nm, .x = f, .y = mag, .color = -1};
    s[1] = (vb_series){.n = np, .x = fp, .y = ph, .color = -1};
    return VB_OK;
}

/* A marker at each peak, labelled with its frequency. */
static int peak_markers(vb_plot_owned *o, const vb_frf *frf, vb_marker **mk, size_t *nm)
{
    size_t n = frf->n_peaks < MAX_PEAK_MARKERS ? frf->n_peaks : MAX_PEAK_MARKERS;
    *mk = vb_plot_owned_alloc(o, n, sizeof(vb_marker));
    char *text = vb_plot_owned_alloc(o, n, 32);
    if (!*mk || !text) return VB_ENOMEM;
    for (size_t k = 0; k < n; k++) {
        snprintf(text + 32 * k, 32, "%.4g Hz", frf->peaks[k].freq_hz);
        (*mk)[k] = (vb_marker){frf->peaks[k].freq_hz, text + 32 * k};
    }
    *nm = n;
    return VB_OK;
}

static int bode(vb_plot_owned *o, const vb_frf *frf)
{
    int log_x =
        frf->n > 1 && frf->freq_hz[0] > 0 && frf->freq_hz[frf->n - 1] >= 10 * frf->freq_hz[0];
    vb_series *s = vb_plot_owned_alloc(o, 2, sizeof *s);
    vb_panel *p = vb_plot_owned_alloc(o, 2, sizeof *p);
    char *ylabel = vb_plot_owned_alloc(o, 1, TEXT_MAX);
    vb_marker *mk = NULL;
    size_t nm = 0;
    if (!s || !p || !ylabel || peak_markers(o, frf, &mk, &nm)) return VB_ENOMEM;
    int st = bode_series(o, frf, log_x, s);
    if (st) return st;
    snprintf(ylabel, TEXT_MAX, "|H| (%s)", frf->unit);
    vb_axis fx = {.label = "frequency (Hz)", .scale = log_x ? VB_AXIS_LOG : VB_AXIS_LINEAR};
    p[0] = (vb_panel){.x = fx,
                      .y = {.label = ylabel, .scale = VB_AXIS_LOG},
                      .n_series = 1,
                      .series = &s[0],
                      .n_markers = nm,
                      .markers = mk};
    p[1] = (vb_panel){
        .x = fx, .y = phase_axis(), .n_series = 1, .series = &s[1], .n_markers = nm, .markers = mk};
    o->fig.n_panels = 2, o->fig.panels = p, o->fig.share_x = 1, o->fig.height_px = 700;
    return VB_OK;
}

static double *owned_copy(vb_plot_owned *o, const double *x, size_t n)
{
    double *y = vb_plot_owned_alloc(o, n, sizeof(double));
    if (y) memcpy(y, x, n * sizeof(double));
    return y;
}

static int nyquist(vb_plot_owned *o, const vb_frf *frf)
{
    vb_series *s = vb_plot_owned_alloc(o, 1, sizeof *s);
    vb_panel *p = vb_plot_owned_alloc(o, 1, sizeof *p);
    char *lab = vb_plot_owned_alloc(o, 2, TEXT_MAX);
    double *re = owned_copy(o, frf->re, frf->n), *im = owned_copy(o, frf->im, frf->n);
    if (!s || !p || !lab || !re || !im) return VB_ENOMEM;
    snprintf(lab, TEXT_MAX, "Re H (%s)", frf->unit);
    snprintf(lab + TEXT_MAX, TEXT_MAX, "Im H (%s)", frf->unit);
    *s = (vb_series){.n = frf->n, .x = re, .y = im, .color = -1};
    *p =
        (vb_panel){.x = {.label = lab}, .y = {.label = lab + TEXT_MAX}, .n_series = 1, .series = s};
    o->fig.n_panels = 1, o->fig.panels = p, o->fig.width_px = 600, o->fig.height_px = 600;
    return VB_OK;
}

/* Common ending: free on failure with a message, else hand the figure over. */
static int finish(vb_plot_owned *o, int st, vb_figure **fig, vb_error *err)
{
    if (st == VB_OK) {
        *fig = &o->fig;
        return VB_OK;
    }
    vb_figure_free(&o->fig);
    if (st == VB_ENOMEM) return vb_error_set(err, st, "out of memory for the figure");
    return vb_error_set(err, st, "nothing to draw (|H| is zero everywhere or too few samples)");
}

int vb_plot_frf_figure(const vb_frf *frf, const char *title, int nyq, vb_figure **fig,
                       vb_error *err)
{
    *fig = NULL;
    if (!frf || frf->n == 0) return vb_error_set(err, VB_EINVAL, "empty FRF");
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    o->fig.title = owned_text(o, title);
    int st = title && !o->fig.title ? VB_ENOMEM : nyq ? nyquist(o, frf) : bode(o, frf);
    return finish(o, st, fig, err);
}

static int history(vb_plot_owned *o, const vb_model *model, size_t ns, const double *t,
                   const double *const *data)
{
    static const char *const ylabels[] = {"displacement (m, rad)", "velocity (m/s, rad/s)",
                                          "acceleration (m/s², rad/s²)"};
    size_t nd = model->n_dofs < VB_PLOT_PALETTE_SIZE ? model->n_dofs : VB_PLOT_PALETTE_SIZE;
    vb_series *s = vb_plot_owned_alloc(o, 3 * nd, sizeof *s);
    vb_panel *p = vb_plot_owned_alloc(o, 3, sizeof *p);
    char *names = vb_plot_owned_alloc(o, nd, TEXT_MAX);
    double *tt = owned_copy(o, t, ns);
    double *cp[3];
    for (int q = 0; q < 3; q++)
        cp[q] = owned_copy(o, data[q], nd * ns);
    if (!s || !p || !names || !tt || !cp[0] || !cp[1] || !cp[2]) return VB_ENOMEM;
    for (size_t d = 0; d < nd; d++)
        snprintf(names + d * TEXT_MAX, TEXT_MAX, "%s", model->dofs[d].name);
    for (int q = 0; q < 3; q++) {
        for (size_t d = 0; d < nd; d++)
            s[q * nd + d] = (vb_series){.label = names + d * TEXT_MAX,
                                        .n = ns,
                                        .x = tt,
                                        .y = cp[q] + d * ns,
                                        .color = (int)d};
        p[q] = (vb_panel){.x = {.label = "time (s)"},
                          .y = {.label = ylabels[q]},
                          .n_series = nd,
                          .series = s + q * nd};
    }
    o->fig.n_panels = 3, o->fig.panels = p, o->fig.share_x = 1, o->fig.height_px = 960;
    return VB_OK;
}

int vb_plot_history_figure(const vb_model *model, size_t ns, const double *t_s, const double *x,
                           const double *v, const double *a, const char *title, vb_figure **fig,
                           vb_error *err)
{
    *fig = NULL;
    if (ns < 2) return vb_error_set(err, VB_EINVAL, "a time history needs two samples to plot");
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    o->fig.title = owned_text(o, title);
    const double *data[3] = {x, v, a};
    int st = title && !o->fig.title ? VB_ENOMEM : history(o, model, ns, t_s, data);
    return finish(o, st, fig, err);
}

/* Draw an owned figure into path and free it. */
static int write_and_free(vb_figure *fig, int st, const char *path, vb_error *err)
{
    if (st) return st;
    st = vb_plot_write(fig, path, err);
    vb_figure_free(fig);
    return st;
}

int vb_plot_frf_write(const vb_frf *frf, const char *title, int nyq, const char *path,
                      vb_error *err)
{
    vb_figure *fig = NULL;
    return write_and_free(fig, vb_plot_frf_figure(frf, title, nyq, &fig, err), path, err);
}

int vb_plot_history_write(const vb_model *model, size_t ns, const double *t_s, const double *x,
                          const double *v, const double *a, const char *title, const char *path,
                          vb_error *err)
{
    vb_figure *fig = NULL;
    int st = vb_plot_history_figure(model, ns, t_s, x, v, a, title, &fig, err);
    return write_and_free(fig, st, path, err);
}
