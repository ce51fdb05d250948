/*
 * report_ema.c: the "Experimental modal analysis" section
 * (vibra/report/report_ema.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/alloc.h"
#include "vibra/ident/mac.h"
#include "vibra/plot/plot_ema.h"
#include "vibra/report/report_ema.h"

#define CELL 48

static const char *kind_name(vb_frf_kind k)
{
    return k == VB_FRF_KIND_RECEPTANCE    ? "receptance"
           : k == VB_FRF_KIND_MOBILITY    ? "mobility"
           : k == VB_FRF_KIND_ACCELERANCE ? "accelerance"
                                          : "unknown (fitted as receptance)";
}

static int facts(vb_report *rep, const vb_frfset *set, const vb_ema_result *r, vb_error *err)
{
    char v[4][CELL * 2];
    snprintf(v[0], sizeof v[0], "%zu responses x %zu references, %zu lines, df %.4g Hz", set->n_out,
             set->n_ref, set->n_freq, set->n_freq > 1 ? set->freq_hz[1] - set->freq_hz[0] : 0);
    snprintf(v[1], sizeof v[1], "%s%s%s", kind_name(set->kind), set->unit[0] ? ", " : "",
             set->unit);
    snprintf(v[2], sizeof v[2], "%s, band %.5g..%.5g Hz", vb_ema_method_name(r->method),
             set->freq_hz[r->k_lo], set->freq_hz[r->k_hi - 1]);
    snprintf(v[3], sizeof v[3], "%zu", r->n_modes);
    const char *keys[4] = {"FRF set", "FRFs", "method", "modes identified"};
    const char *vals[4] = {v[0], v[1], v[2], v[3]};
    return vb_report_facts(rep, 4, keys, vals, err);
}

static int mode_table(vb_report *rep, const vb_ema_result *r, vb_error *err)
{
    enum { NC = 5 };
    size_t n = r->n_modes;
    char *text = vb_calloc(n * NC + 1, CELL);
    const char **cells = vb_calloc(n * NC + 1, sizeof *cells);
    if (!text || !cells) {
        free(text);
        free(cells);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t m = 0; m < n; m++) {
        const vb_ema_mode *md = &r->mode[m];
        char *t = text + m * NC * CELL;
        snprintf(t, CELL, "%zu", m + 1);
        snprintf(t + CELL, CELL, "%.6g", md->freq_hz);
        snprintf(t + 2 * CELL, CELL, "%.4g", 100 * md->zeta);
        snprintf(t + 3 * CELL, CELL, "%.4f", md->mpc);
        snprintf(t + 4 * CELL, CELL, "%.3f", md->mpd_deg);
        for (int c = 0; c < NC; c++)
            cells[m * NC + (size_t)c] = t + (size_t)c * CELL;
    }
    static const char *const header[NC] = {"mode", "frequency (Hz)", "damping (%)", "MPC",
                                           "MPD (deg)"};
    static const int numeric[NC] = {1, 1, 1, 1, 1};
    vb_report_table t = {.caption = "Identified modes",
                         .n_cols = NC,
                         .n_rows = n,
                         .header = header,
                         .cells = cells,
                         .numeric = numeric};
    int st = vb_report_table_add(rep, &t, err);
    free(text);
    free(cells);
    return st;
}

static int mac_table(vb_report *rep, const vb_ema_result *r, vb_error *err)
{
    size_t n = r->n_modes, no = r->n_out, nc = n + 1;
    double *sh = vb_malloc((2 * n * no + 1) * sizeof *sh),
           *mac = vb_malloc((n * n + 1) * sizeof *mac);
    char *text = vb_calloc(n * nc + nc + 1, CELL);
    const char **cells = vb_calloc(n * nc + 1, sizeof *cells), **hdr = vb_calloc(nc, sizeof *hdr);
    int *num = vb_calloc(nc, sizeof *num);
    int st = sh && mac && text && cells && hdr && num
                 ? VB_OK
                 : vb_error_set(err, VB_ENOMEM, "out of memory");
    if (!st) {
        for (size_t m = 0; m < n; m++) {
            memcpy(sh + m * no, r->mode[m].shape_re, no * sizeof(double));
            memcpy(sh + (n + m) * no, r->mode[m].shape_im, no * sizeof(double));
        }
        vb_mac_matrix(no, n, sh, sh + n * no, no, n, sh, sh + n * no, no, mac);
        char *h = text + n * nc * CELL;
        snprintf(h, CELL, "mode");
        hdr[0] = h;
        for (size_t j = 0; j < n; j++) {
            snprintf(h + (j + 1) * CELL, CELL, "%zu (%.4g Hz)", j + 1, r->mode[j].freq_hz);
            hdr[j + 1] = h + (j + 1) * CELL;
        }
        for (size_t c = 0; c < nc; c++)
            num[c] = 1;
        for (size_t i = 0; i < n; i++)
            for (size_t c = 0; c < nc; c++) {
                char *t = text + (i * nc + c) * CELL;
                if (c == 0)
                    snprintf(t, CELL, "%zu", i + 1);
                else
                    snprintf(t, CELL, "%.3f", mac[i * n + c - 1]);
                cells[i * nc + c] = t;
            }
        vb_report_table t = {.caption = "Auto-MAC of the identified shapes",
                             .n_cols = nc,
                             .n_rows = n,
                             .header = hdr,
                             .cells = cells,
                             .numeric = num};
        st = vb_report_table_add(rep, &t, err);
    }
    free(sh);
    free(mac);
    free(text);
    free(cells);
    free(hdr);
    free(num);
    return st;
}

/* The driving point (same DOF as response and reference), else FRF 0; and the worst fit. */
static void chosen_frfs(const vb_frfset *set, const vb_ema_result *r, size_t *dp, size_t *worst)
{
    *dp = 0;
    for (size_t o = 0; o < set->n_out; o++)
        if (set->out[o].dir == set->ref[0].dir && !strcmp(set->out[o].point, set->ref[0].point))
            *dp = o;
    *worst = 0;
    for (size_t j = 1; r->fit_error && j < set->n_out * set->n_ref; j++)
        if (r->fit_error[j] > r->fit_error[*worst]) *worst = j;
}

enum { FIG_MAC, FIG_SHAPES, FIG_FRF, FIG_STAB };

/* Build figure `which` (FRF j for FIG_FRF) and add it with caption. */
static int figure(vb_report *rep, int which, const vb_frfset *set, const vb_ema_result *res,
                  const vb_geometry *geom, size_t j, const char *caption, vb_error *err)
{
    vb_figure *fig = NULL;
    int st = which == FIG_STAB  ? vb_plot_ema_stab_figure(set, res, &fig, err)
             : which == FIG_MAC ? vb_plot_ema_mac_figure(res, &fig, err)
             : which == FIG_SHAPES
                 ? vb_plot_ema_shapes_figure(set, res, geom, NULL, &fig, err)
                 : vb_plot_ema_frf_figure(set, res, j % set->n_out, j / set->n_out, &fig, err);
    if (!st) st = vb_report_figure(rep, fig, caption, err);
    vb_figure_free(fig);
    return st;
}

int vb_report_ema(vb_report *rep, const vb_frfset *set, const vb_ema_result *res,
                  const vb_geometry *geom, const vb_figure *stab_fig, vb_error *err)
{
    int st = vb_report_section(rep, "Experimental modal analysis", err);
    if (!st) st = facts(rep, set, res, err);
    if (!st && stab_fig)
        st = vb_report_figure(rep, stab_fig, "Stabilisation diagram over the model orders", err);
    else if (!st && res->stab.n_orders)
        st = figure(rep, FIG_STAB, set, res, geom, 0, "Stabilisation diagram over the model orders",
                    err);
    if (!st && res->n_modes) st = mode_table(rep, res, err);
    if (!st && res->n_modes >= 2) {
        st = figure(rep, FIG_MAC, set, res, geom, 0, "Auto-MAC matrix", err);
        if (!st) st = mac_table(rep, res, err);
    }
    if (!st && res->n_modes)
        st = figure(rep, FIG_SHAPES, set, res, geom, 0,
                    geom ? "Mode shapes on the test geometry" : "Mode shapes", err);
    size_t dp, worst;
    chosen_frfs(set, res, &dp, &worst);
    if (!st) st = figure(rep, FIG_FRF, set, res, geom, dp, "Measured and synthesised FRF", err);
    if (!st && worst != dp)
        st = figure(rep, FIG_FRF, set, res, geom, worst,
                    "The worst fitted FRF, measured and synthesised", err);
    return st;
}
