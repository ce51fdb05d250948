/*
 * report_runup.c: the "Run-up" section of the HTML report
 * (vibra/report/report_runup.h).
 */
#include <stdio.h>
#include <stdlib.h>

#include "vibra/base/alloc.h"
#include "vibra/plot/plot_runup.h"
#include "vibra/report/report_runup.h"

static int facts(vb_report *rep, const vb_report_runup_info *in, vb_error *err)
{
    const vb_order_result *r = in->tracks;
    double lo = r->rpm[0], hi = r->rpm[0];
    for (size_t b = 0; b < r->n_blocks; b++)
        lo = r->rpm[b] < lo ? r->rpm[b] : lo, hi = r->rpm[b] > hi ? r->rpm[b] : hi;
    char v[6][160];
    snprintf(v[0], sizeof v[0], "%s, channel %s (%s)", in->file, in->channel, in->unit);
    snprintf(v[1], sizeof v[1], "%.6g Hz", in->fs_hz);
    snprintf(v[2], sizeof v[2], "%s", in->speed_source);
    snprintf(v[3], sizeof v[3], "%.5g to %.5g rpm (block means)", lo, hi);
    snprintf(v[4], sizeof v[4], "%zu blocks of %zu revolutions, %zu samples/rev, Hann", r->n_blocks,
             r->block_revs, r->samples_per_rev);
    snprintf(v[5], sizeof v[5], "peak amplitude; phase lag behind the tacho pulse (deg)");
    const char *keys[6] = {"record",      "sample rate",   "speed",
                           "speed range", "order spectra", "scaling"};
    const char *vals[6] = {v[0], v[1], v[2], v[3], v[4], v[5]};
    return vb_report_facts(rep, 6, keys, vals, err);
}

static int critical_table(vb_report *rep, const vb_report_runup_info *in, vb_error *err)
{
    size_t n = in->n_critical;
    if (n == 0)
        return vb_report_paragraph(rep,
                                   "No critical speed: the order track has no peak whose "
                                   "half-power points lie inside the run.",
                                   err);
    static const char *const header[6] = {"speed (rpm)",     "amplitude",
                                          "phase (deg)",     "half-power speeds (rpm)",
                                          "AF = Nc/(N2-N1)", "phase change (deg)"};
    static const int numeric[6] = {1, 1, 1, 1, 1, 1};
    char *text = vb_calloc(n * 6, 96);
    const char **cells = vb_calloc(n * 6, sizeof *cells);
    if (!text || !cells) {
        free(text);
        free(cells);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t i = 0; i < n; i++) {
        const vb_runup_critical *c = &in->critical[i];
        char *t = text + i * 6 * 96;
        snprintf(t, 96, "%.5g", c->rpm);
        snprintf(t + 96, 96, "%.4g %s", c->amplitude, in->unit);
        snprintf(t + 192, 96, "%.1f", c->phase_deg);
        snprintf(t + 288, 96, "%.5g - %.5g", c->rpm_low, c->rpm_high);
        snprintf(t + 384, 96, "%.3g", c->amplification);
        snprintf(t + 480, 96, "%.1f", c->phase_change_deg);
        for (int j = 0; j < 6; j++)
            cells[i * 6 + j] = t + 96 * j;
    }
    char cap[128];
    snprintf(cap, sizeof cap, "Critical speeds on the order-%g track (API 684 half-power)",
             in->tracks->orders[in->critical_order]);
    vb_report_table t = {cap, 6, n, header, cells, numeric};
    int s = vb_report_table_add(rep, &t, err);
    free(text);
    free(cells);
    return s;
}

static int add(vb_report *rep, int status, vb_figure *fig, const char *caption, vb_error *err)
{
    if (!status) status = vb_report_figure(rep, fig, caption, err);
    vb_figure_free(fig);
    return status;
}

int vb_report_runup(vb_report *rep, const vb_report_runup_info *in, vb_error *err)
{
    if (!in || !in->tracks || in->tracks->n_blocks == 0)
        return vb_error_set(err, VB_EINVAL, "run-up report: no order tracks");
    const vb_order_result *r = in->tracks;
    vb_runup_plot_info pi = {NULL, in->unit, in->critical, in->n_critical, in->critical_order};
    vb_figure *fig = NULL;
    int s;
    if ((s = vb_report_section(rep, "Run-up", err)) || (s = facts(rep, in, err)) ||
        (s = critical_table(rep, in, err)))
        return s;
    s = vb_plot_runup_tracks_figure(r, &pi, &fig, err);
    if ((s = add(rep, s, fig, "Order tracks: amplitude of each order against speed", err)))
        return s;
    if (in->waterfall) {
        s = vb_plot_runup_waterfall_figure(in->waterfall, in->frame_rpm, in->waterfall_f_max_hz, r,
                                           &pi, &fig, err);
        if ((s = add(rep, s, fig, "Waterfall: spectra against speed, order lines dashed", err)))
            return s;
    }
    s = vb_plot_runup_bode_figure(r, in->critical_order, &pi, &fig, err);
    if ((s = add(rep, s, fig, "Bode plot: amplitude and phase lag against speed", err))) return s;
    s = vb_plot_runup_nyquist_figure(r, in->critical_order, &pi, &fig, err);
    return add(rep, s, fig, "Nyquist (polar) plot over the run", err);
}
