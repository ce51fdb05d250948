/*
 * plot_response.c: Bode, Nyquist and time-history figures (see vibra/plot_response.h).
 *
 * The figures are built on the stack over arrays made here and freed after
 * vb_plot_write returns.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "util_impl.h"
#include "vibra/plot.h"
#include "vibra/plot_response.h"

#define MAX_PEAK_MARKERS 16

typedef struct bode_data {
    double *f, *mag, *fp, *ph;
    size_t n_mag, n_ph;
} bode_data;

static int bode_arrays(const vb_frf *frf, int log_x, bode_data *d)
{
    size_t n = frf->n;
    d->f = malloc(n * sizeof(double)), d->mag = malloc(n * sizeof(double));
    d->fp = malloc(n * sizeof(double)), d->ph = malloc(n * sizeof(double));
    if (!d->f || !d->mag || !d->fp || !d->ph) return VB_ENOMEM;
    d->n_mag = d->n_ph = 0;
    for (size_t k = 0; k < n; k++) {
        double f = frf->freq_hz[k], m = hypot(frf->re[k], frf->im[k]);
        if (log_x && !(f > 0)) continue;
        if (m > 0 && isfinite(m)) d->f[d->n_mag] = f, d->mag[d->n_mag++] = m;
        d->fp[d->n_ph] = f, d->ph[d->n_ph++] = atan2(frf->im[k], frf->re[k]) * 180.0 / VB_PI;
    }
    return d->n_mag > 0 ? VB_OK : VB_EINVAL;
}

static void bode_free(bode_data *d)
{
    free(d->f), free(d->mag), free(d->fp), free(d->ph);
}

/* −180 .. 180 degrees with ticks every 90. */
static vb_axis phase_axis(void)
{
    static const double at[] = {-180, -90, 0, 90, 180};
    static const char *const labels[] = {"-180", "-90", "0", "90", "180"};
    vb_axis a = {.label = "phase (deg)",
                 .min = -180,
                 .max = 180,
                 .n_ticks = 5,
                 .tick_at = at,
                 .tick_labels = labels};
    return a;
}

static int write_bode(const vb_frf *frf, const char *title, const char *path, vb_error *err)
{
    int log_x =
        frf->n > 1 && frf->freq_hz[0] > 0 && frf->freq_hz[frf->n - 1] >= 10 * frf->freq_hz[0];
    bode_data d = {0};
    int s = bode_arrays(frf, log_x, &d);
    if (s) {
        bode_free(&d);
        return vb_error_set(err, s, s == VB_ENOMEM ? "out of memory" : "|H| is zero everywhere");
    }
    vb_marker mk[MAX_PEAK_MARKERS];
    char text[MAX_PEAK_MARKERS][48];
    size_t nm = 0;
    for (size_t k = 0; k < frf->n_peaks && nm < MAX_PEAK_MARKERS; k++) {
        snprintf(text[nm], sizeof text[nm], "%.4g Hz", frf->peaks[k].freq_hz);
        mk[nm] = (vb_marker){frf->peaks[k].freq_hz, text[nm]};
        nm++;
    }
    char ylabel[64];
    snprintf(ylabel, sizeof ylabel, "|H| (%s)", frf->unit);
    vb_series sm = {.label = NULL, .n = d.n_mag, .x = d.f, .y = d.mag, .color = -1};
    vb_series sp = {.label = NULL, .n = d.n_ph, .x = d.fp, .y = d.ph, .color = -1};
    vb_axis fx = {.label = "frequency (Hz)", .scale = log_x ? VB_AXIS_LOG : VB_AXIS_LINEAR};
    vb_panel p[2] = {
        {.x = fx,
         .y = {.label = ylabel, .scale = VB_AXIS_LOG},
         .n_series = 1,
         .series = &sm,
         .n_markers = nm,
         .markers = mk},
        {.x = fx, .y = phase_axis(), .n_series = 1, .series = &sp, .n_markers = nm, .markers = mk}};
    vb_figure fig = {.title = title, .n_panels = 2, .panels = p, .share_x = 1, .height_px = 700};
    s = vb_plot_write(&fig, path, err);
    bode_free(&d);
    return s;
}

static int write_nyquist(const vb_frf *frf, const char *title, const char *path, vb_error *err)
{
    char xl[64], yl[64];
    snprintf(xl, sizeof xl, "Re H (%s)", frf->unit);
    snprintf(yl, sizeof yl, "Im H (%s)", frf->unit);
    vb_series s = {.n = frf->n, .x = frf->re, .y = frf->im, .color = -1};
    vb_panel p = {.x = {.label = xl}, .y = {.label = yl}, .n_series = 1, .series = &s};
    vb_figure fig = {
        .title = title, .n_panels = 1, .panels = &p, .width_px = 600, .height_px = 600};
    return vb_plot_write(&fig, path, err);
}

int vb_plot_frf_write(const vb_frf *frf, const char *title, int nyquist, const char *path,
                      vb_error *err)
{
    if (!frf || frf->n == 0) return vb_error_set(err, VB_EINVAL, "empty FRF");
    return nyquist ? write_nyquist(frf, title, path, err) : write_bode(frf, title, path, err);
}

int vb_plot_history_write(const vb_model *model, size_t ns, const double *t, const double *x,
                          const double *v, const double *a, const char *title, const char *path,
                          vb_error *err)
{
    if (ns < 2) return vb_error_set(err, VB_EINVAL, "a time history needs two samples to plot");
    size_t nd = model->n_dofs < VB_PLOT_PALETTE_SIZE ? model->n_dofs : VB_PLOT_PALETTE_SIZE;
    vb_series s[3][VB_PLOT_PALETTE_SIZE];
    const double *data[3] = {x, v, a};
    for (int q = 0; q < 3; q++)
        for (size_t d = 0; d < nd; d++)
            s[q][d] = (vb_series){.label = model->dofs[d].name,
                                  .n = ns,
                                  .x = t,
                                  .y = data[q] + d * ns,
                                  .color = (int)d};
    vb_axis tx = {.label = "time (s)"};
    vb_panel p[3] = {
        {.x = tx, .y = {.label = "displacement (m, rad)"}, .n_series = nd, .series = s[0]},
        {.x = tx, .y = {.label = "velocity (m/s, rad/s)"}, .n_series = nd, .series = s[1]},
        {.x = tx, .y = {.label = "acceleration (m/s², rad/s²)"}, .n_series = nd, .series = s[2]}};
    vb_figure fig = {.title = title, .n_panels = 3, .panels = p, .share_x = 1, .height_px = 960};
    return vb_plot_write(&fig, path, err);
}
