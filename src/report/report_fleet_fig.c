/*
 * report_fleet_fig.c: the figures of the fleet report (report_fleet_impl.h):
 * a trend figure per quantity (vibra/plot/plot_trend.h, the figure of
 * `vibra trend --plot`: ISO zone bands, limit and baseline lines, the
 * projection) and the latest velocity spectrum over the baseline spectrum.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_fleet_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/plot/plot_trend.h"

int fleet_trend_figure(vb_report *rep, const vb_trend *trends, size_t n, const char *caption,
                       vb_error *err)
{
    int st = VB_OK;
    /* one figure per quantity: PLplot shrinks the text of stacked panels */
    for (size_t i = 0; !st && i < n; i++) {
        vb_figure *fig = NULL;
        if ((st = vb_plot_trend_figure(&trends[i], 1, &fig, err))) break;
        st = vb_report_figure(rep, fig, i + 1 == n ? caption : NULL, err);
        vb_figure_free(fig);
    }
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
    double *lx = buf, *ly = buf + latest->n, *bx = buf + 2 * latest->n, *by = bx + baseline->n;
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
