/*
 * plot_runup.c: order tracks, Bode, Nyquist and waterfall figures of a
 * run-up (vibra/plot/plot_runup.h). The figure and its arrays live in one
 * vb_plot_owned, freed by vb_figure_free.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/util_internal.h"
#include "plot/plot_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/plot/plot_runup.h"

typedef char label[96];

#define WATERFALL_NX 200

static int start(const vb_order_result *r, size_t oi, vb_plot_owned **ow, vb_error *err)
{
    if (!r || r->n_blocks == 0) return vb_error_set(err, VB_EINVAL, "run-up figure: no blocks");
    if (oi >= r->n_orders)
        return vb_error_set(err, VB_EINVAL, "run-up figure: order index %zu of %zu", oi,
                            r->n_orders);
    *ow = vb_calloc(1, sizeof **ow);
    return *ow ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
}

static int nomem(vb_plot_owned *ow, vb_error *err)
{
    vb_figure_free(&ow->fig);
    return vb_error_set(err, VB_ENOMEM, "out of memory");
}

static const char *title_of(const vb_runup_plot_info *in, const char *what, char *buf, size_t n)
{
    snprintf(buf, n, "%s: %s", in && in->title ? in->title : "Run-up", what);
    return buf;
}

/* Critical-speed markers (and half-power speeds when halfpower) into mk/lb. */
static size_t markers(const vb_runup_plot_info *in, int halfpower, vb_marker *mk, label *lb)
{
    size_t nm = 0;
    for (size_t i = 0; in && i < in->n_critical; i++) {
        const vb_runup_critical *c = &in->critical[i];
        snprintf(lb[nm], sizeof lb[nm], "%.0f rpm, AF %.3g", c->rpm, c->amplification);
        mk[nm] = (vb_marker){c->rpm, lb[nm]};
        nm++;
        if (!halfpower) continue;
        mk[nm++] = (vb_marker){c->rpm_low, NULL};
        mk[nm++] = (vb_marker){c->rpm_high, NULL};
    }
    return nm;
}

static size_t n_marks(const vb_runup_plot_info *in)
{
    return in ? 3 * in->n_critical + 1 : 1;
}

int vb_plot_runup_tracks_figure(const vb_order_result *r, const vb_runup_plot_info *in,
                                vb_figure **fig, vb_error *err)
{
    vb_plot_owned *ow;
    *fig = NULL;
    int s = start(r, 0, &ow, err);
    if (s) return s;
    size_t no = r->n_orders, nb = r->n_blocks;
    vb_series *se = vb_plot_owned_alloc(ow, no, sizeof *se);
    label *lb = vb_plot_owned_alloc(ow, no + n_marks(in) + 2, sizeof *lb);
    vb_marker *mk = vb_plot_owned_alloc(ow, n_marks(in), sizeof *mk);
    vb_panel *p = vb_plot_owned_alloc(ow, 1, sizeof *p);
    if (!se || !lb || !mk || !p) return nomem(ow, err);
    for (size_t o = 0; o < no; o++) {
        snprintf(lb[o], sizeof lb[o], "order %g", r->orders[o]);
        se[o] = (vb_series){.label = lb[o], .n = nb, .x = r->rpm, .y = r->amplitude + o * nb};
    }
    label *ylab = lb + no + n_marks(in), *tt = ylab + 1;
    snprintf(*ylab, sizeof *ylab, "amplitude, peak (%s)", in && in->unit ? in->unit : "");
    *p = (vb_panel){.x = {.label = "speed (rpm)"},
                    .y = {.label = *ylab},
                    .n_series = no,
                    .series = se,
                    .n_markers = markers(in, 0, mk, lb + no),
                    .markers = mk,
                    .legend = VB_LEGEND_SHOW};
    ow->fig = (vb_figure){
        .title = title_of(in, "order tracks", *tt, sizeof *tt), .n_panels = 1, .panels = p};
    *fig = &ow->fig;
    return VB_OK;
}

int vb_plot_runup_bode_figure(const vb_order_result *r, size_t oi, const vb_runup_plot_info *in,
                              vb_figure **fig, vb_error *err)
{
    vb_plot_owned *ow;
    *fig = NULL;
    int s = start(r, oi, &ow, err);
    if (s) return s;
    size_t nb = r->n_blocks;
    vb_series *se = vb_plot_owned_alloc(ow, 2, sizeof *se);
    label *lb = vb_plot_owned_alloc(ow, n_marks(in) + 2, sizeof *lb);
    vb_marker *mk = vb_plot_owned_alloc(ow, n_marks(in), sizeof *mk);
    vb_panel *p = vb_plot_owned_alloc(ow, 2, sizeof *p);
    if (!se || !lb || !mk || !p) return nomem(ow, err);
    se[0] = (vb_series){.n = nb, .x = r->rpm, .y = r->amplitude + oi * nb};
    se[1] = (vb_series){.n = nb, .x = r->rpm, .y = r->phase_deg + oi * nb};
    int own = in && in->n_critical && in->critical_order == oi;
    size_t nm = own ? markers(in, 1, mk, lb) : 0;
    label *ylab = lb + n_marks(in), *tt = ylab + 1;
    snprintf(*ylab, sizeof *ylab, "amplitude, peak (%s)", in && in->unit ? in->unit : "");
    p[0] = (vb_panel){.x = {.label = "speed (rpm)"},
                      .y = {.label = *ylab},
                      .n_series = 1,
                      .series = se,
                      .n_markers = nm,
                      .markers = mk};
    p[1] = (vb_panel){.x = {.label = "speed (rpm)"},
                      .y = {.label = "phase lag (deg)"},
                      .n_series = 1,
                      .series = se + 1,
                      .n_markers = nm,
                      .markers = mk};
    char what[64];
    snprintf(what, sizeof what, "Bode plot of order %g", r->orders[oi]);
    ow->fig = (vb_figure){.title = title_of(in, what, *tt, sizeof *tt),
                          .n_panels = 2,
                          .panels = p,
                          .share_x = 1,
                          .height_px = 700};
    *fig = &ow->fig;
    return VB_OK;
}

int vb_plot_runup_nyquist_figure(const vb_order_result *r, size_t oi, const vb_runup_plot_info *in,
                                 vb_figure **fig, vb_error *err)
{
    vb_plot_owned *ow;
    *fig = NULL;
    int s = start(r, oi, &ow, err);
    if (s) return s;
    size_t nb = r->n_blocks;
    double *xy = vb_plot_owned_alloc(ow, 2 * nb, sizeof *xy);
    vb_series *se = vb_plot_owned_alloc(ow, 1, sizeof *se);
    label *lb = vb_plot_owned_alloc(ow, 3, sizeof *lb);
    vb_panel *p = vb_plot_owned_alloc(ow, 1, sizeof *p);
    if (!xy || !se || !lb || !p) return nomem(ow, err);
    for (size_t b = 0; b < nb; b++) {
        double a = r->amplitude[oi * nb + b], ph = r->phase_deg[oi * nb + b] * VB_PI / 180;
        xy[b] = a * cos(ph);
        xy[nb + b] = -a * sin(ph);
    }
    *se = (vb_series){.n = nb, .x = xy, .y = xy + nb, .style = VB_SERIES_LINE_POINTS};
    const char *u = in && in->unit ? in->unit : "";
    snprintf(lb[0], sizeof lb[0], "A cos(lag) (%s)", u);
    snprintf(lb[1], sizeof lb[1], "-A sin(lag) (%s)", u);
    char what[80];
    snprintf(what, sizeof what, "Nyquist plot of order %g, R = A exp(-i lag)", r->orders[oi]);
    *p = (vb_panel){.x = {.label = lb[0]}, .y = {.label = lb[1]}, .n_series = 1, .series = se};
    ow->fig = (vb_figure){.title = title_of(in, what, lb[2], sizeof lb[2]),
                          .n_panels = 1,
                          .panels = p,
                          .width_px = 700,
                          .height_px = 700};
    *fig = &ow->fig;
    return VB_OK;
}

/* Nearest frame (by rpm) of each of nx uniform speeds between lo and hi. */
static void nearest_frames(size_t nf, const double *rpm, size_t nx, double lo, double hi,
                           size_t *pick)
{
    for (size_t i = 0; i < nx; i++) {
        double x = lo + (hi - lo) * (double)i / (double)(nx - 1), best = INFINITY;
        for (size_t f = 0; f < nf; f++)
            if (fabs(rpm[f] - x) < best) best = fabs(rpm[f] - x), pick[i] = f;
    }
}

static void map_values(const vb_spectrogram *g, const size_t *pick, size_t nx, size_t ny, double *z)
{
    for (size_t i = 0; i < nx; i++)
        for (size_t k = 0; k < ny; k++) {
            double v = g->value[pick[i] * g->n_bins + k];
            z[i + nx * k] = v > 0 ? fmax(20 * log10(v), -400) : -400;
        }
}

/* The order lines inside the map, clipped to [0, fmax]. */
static size_t order_lines(const vb_order_result *r, double lo, double hi, double fmax, double *xy,
                          vb_series *se, label *lb)
{
    size_t n = 0;
    for (size_t o = 0; r && o < r->n_orders; o++) {
        double n_o = r->orders[o], top = fmin(hi, 60 * fmax / n_o);
        if (!(top > lo)) continue;
        double *x = xy + 4 * n, *y = x + 2;
        x[0] = lo, x[1] = top, y[0] = n_o * lo / 60, y[1] = n_o * top / 60;
        snprintf(lb[n], sizeof lb[n], "%gx", n_o);
        se[n] = (vb_series){.label = lb[n], .n = 2, .x = x, .y = y, .color = 7, .dashed = 1};
        n++;
    }
    return n;
}

int vb_plot_runup_waterfall_figure(const vb_spectrogram *g, const double *frame_rpm,
                                   double f_max_hz, const vb_order_result *r,
                                   const vb_runup_plot_info *in, vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    if (!g || g->n_frames < 2 || g->n_bins < 2)
        return vb_error_set(err, VB_EINVAL, "waterfall: fewer than two spectra");
    double lo = INFINITY, hi = -INFINITY;
    for (size_t f = 0; f < g->n_frames; f++)
        lo = fmin(lo, frame_rpm[f]), hi = fmax(hi, frame_rpm[f]);
    if (!(hi > lo)) return vb_error_set(err, VB_EINVAL, "waterfall: the speed does not change");
    size_t ny = g->n_bins;
    if (f_max_hz > 0 && f_max_hz < g->freq_hz[ny - 1]) ny = (size_t)(f_max_hz / g->df_hz) + 1;
    if (ny < 2) ny = 2;
    vb_plot_owned *ow = vb_calloc(1, sizeof *ow);
    if (!ow) return vb_error_set(err, VB_ENOMEM, "out of memory");
    size_t nx = WATERFALL_NX, no = r ? r->n_orders : 0;
    double *x = vb_plot_owned_alloc(ow, nx + nx * ny + 4 * no, sizeof *x);
    size_t *pick = vb_plot_owned_alloc(ow, nx, sizeof *pick);
    vb_colormap *m = vb_plot_owned_alloc(ow, 1, sizeof *m);
    vb_series *se = vb_plot_owned_alloc(ow, no + 1, sizeof *se);
    label *lb = vb_plot_owned_alloc(ow, no + 3, sizeof *lb);
    vb_panel *p = vb_plot_owned_alloc(ow, 1, sizeof *p);
    if (!x || !pick || !m || !se || !lb || !p) return nomem(ow, err);
    double *z = x + nx, *lines = z + nx * ny;
    for (size_t i = 0; i < nx; i++)
        x[i] = lo + (hi - lo) * (double)i / (double)(nx - 1);
    nearest_frames(g->n_frames, frame_rpm, nx, lo, hi, pick);
    map_values(g, pick, nx, ny, z);
    double fmax = g->freq_hz[ny - 1];
    size_t ns = order_lines(r, lo, hi, fmax, lines, se, lb);
    snprintf(lb[no], sizeof lb[no], "amplitude, peak (dB re 1 %s)",
             in && in->unit ? in->unit : "unit");
    *m = (vb_colormap){.nx = nx, .ny = ny, .x = x, .y = g->freq_hz, .z = z, .label = lb[no]};
    *p = (vb_panel){.x = {.label = "speed (rpm)", .min = lo, .max = hi},
                    .y = {.label = "frequency (Hz)", .min = 0, .max = fmax},
                    .n_series = ns,
                    .series = se,
                    .map = m,
                    .legend = VB_LEGEND_NONE};
    ow->fig = (vb_figure){
        .title = title_of(in, "waterfall, order lines n rpm / 60", lb[no + 1], sizeof lb[no + 1]),
        .n_panels = 1,
        .panels = p};
    *fig = &ow->fig;
    return VB_OK;
}
