/*
 * report_oma.c: the "Operational modal analysis" report section
 * (vibra/report/report_oma.h): record and settings as facts, the OMA figure,
 * the mode table and the auto-MAC matrix.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vibra/base/alloc.h"
#include "vibra/plot/plot_oma.h"
#include "vibra/report/report_oma.h"

#define CELL 64
#define RAD_TO_DEG 57.29577951308232

static int facts(vb_report *rep, const vb_signal *sig, const vb_oma_opts *o,
                 const vb_oma_result *r, vb_error *err)
{
    char v[7][CELL];
    double hi = o->band_hi_hz > 0 ? o->band_hi_hz : 0.5 * sig->fs_hz;
    snprintf(v[0], CELL, "%s", vb_oma_method_name(r->method));
    snprintf(v[1], CELL, "%zu", sig->n_channels);
    snprintf(v[2], CELL, "%.6g Hz", sig->fs_hz);
    snprintf(v[3], CELL, "%.6g s", (double)sig->n_samples / sig->fs_hz);
    snprintf(v[4], CELL, "%.6g to %.6g Hz", o->band_lo_hz, hi);
    if (r->method == VB_OMA_SSI_COV)
        snprintf(v[5], CELL, "orders %zu to %zu step %zu", o->order_min, o->order_max,
                 o->order_step);
    else
        snprintf(v[5], CELL, "nfft %zu (df %.4g Hz), Hann, overlap %.0f %%", o->nfft,
                 sig->fs_hz / (double)o->nfft, 100 * o->overlap);
    snprintf(v[6], CELL, "%zu", r->n_modes);
    const char *keys[7] = {"method", "channels", "sample rate", "duration",
                           "band",   "settings", "modes identified"};
    const char *vals[7] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
    return vb_report_facts(rep, 7, keys, vals, err);
}

/* The mode table: mode, f, zeta, MPC, MPD, then |shape| and phase per channel. */
static int mode_table(vb_report *rep, const vb_signal *sig, const vb_oma_result *r, vb_error *err)
{
    size_t l = r->n_channels, nc = 5 + l, n = r->n_modes;
    char *text = vb_malloc((n * nc + nc) * CELL);
    const char **cells = vb_malloc(n * nc * sizeof *cells);
    const char **header = vb_malloc(nc * sizeof *header);
    int *numeric = vb_malloc(nc * sizeof *numeric);
    if (!text || !cells || !header || !numeric) {
        free(text), free(cells), free(header), free(numeric);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the report");
    }
    static const char *const fixed[5] = {"mode", "frequency (Hz)", "damping ratio", "MPC",
                                         "MPD (deg)"};
    for (size_t c = 0; c < nc; c++) {
        numeric[c] = 1;
        if (c < 5) {
            header[c] = fixed[c];
            continue;
        }
        char *b = text + (n * nc + c) * CELL;
        snprintf(b, CELL, "%s (|u|, phase)", sig->names[c - 5]);
        header[c] = b;
    }
    for (size_t j = 0; j < n; j++) {
        const vb_oma_mode *m = &r->mode[j];
        for (size_t c = 0; c < nc; c++) {
            char *b = text + (j * nc + c) * CELL;
            if (c == 0) snprintf(b, CELL, "%zu", j + 1);
            if (c == 1) snprintf(b, CELL, "%.6g", m->freq_hz);
            if (c == 2) snprintf(b, CELL, isfinite(m->zeta) ? "%.4f" : "none", m->zeta);
            if (c == 3) snprintf(b, CELL, "%.4f", m->mpc);
            if (c == 4) snprintf(b, CELL, "%.2f", m->mpd_deg);
            if (c >= 5) {
                double re = m->shape_re[c - 5], im = m->shape_im[c - 5], a = hypot(re, im);
                snprintf(b, CELL, "%.4f, %.1f deg", a, a > 0 ? atan2(im, re) * RAD_TO_DEG : 0.0);
            }
            cells[j * nc + c] = b;
        }
    }
    vb_report_table t = {"Identified modes (shapes scaled to a largest component of 1 at 0 deg)",
                         nc, n, header, cells, numeric};
    int s = vb_report_table_add(rep, &t, err);
    free(text), free(cells), free(header), free(numeric);
    return s;
}

static int mac_table(vb_report *rep, const vb_oma_result *r, vb_error *err)
{
    size_t n = r->n_modes, nc = n + 1;
    if (!n) return VB_OK;
    double *mac = vb_malloc(n * n * sizeof *mac);
    char *text = vb_malloc((n * nc + nc) * CELL);
    const char **cells = vb_malloc(n * nc * sizeof *cells), **header = vb_malloc(nc * sizeof *header);
    int *numeric = vb_malloc(nc * sizeof *numeric);
    int s = VB_OK;
    if (!mac || !text || !cells || !header || !numeric) {
        s = vb_error_set(err, VB_ENOMEM, "out of memory for the report");
        goto done;
    }
    vb_oma_auto_mac(r, mac);
    for (size_t c = 0; c < nc; c++) {
        char *b = text + (n * nc + c) * CELL;
        if (c == 0)
            snprintf(b, CELL, "mode");
        else
            snprintf(b, CELL, "%zu (%.4g Hz)", c, r->mode[c - 1].freq_hz);
        header[c] = b;
        numeric[c] = 1;
    }
    for (size_t j = 0; j < n; j++)
        for (size_t c = 0; c < nc; c++) {
            char *b = text + (j * nc + c) * CELL;
            if (c == 0)
                snprintf(b, CELL, "%zu", j + 1);
            else
                snprintf(b, CELL, "%.3f", mac[j * n + c - 1]);
            cells[j * nc + c] = b;
        }
    vb_report_table t = {"Auto-MAC of the identified shapes (off-diagonal values near 1: modes "
                         "the channels cannot tell apart)",
                         nc, n, header, cells, numeric};
    s = vb_report_table_add(rep, &t, err);
done:
    free(mac), free(text), free(cells), free(header), free(numeric);
    return s;
}

int vb_report_oma(vb_report *rep, const vb_signal *sig, const vb_oma_opts *opts,
                  const vb_oma_result *res, vb_error *err)
{
    int s = vb_report_section(rep, "Operational modal analysis", err);
    if (!s) s = facts(rep, sig, opts, res, err);
    vb_figure *fig = NULL;
    if (!s) s = vb_plot_oma_figure(res, &fig, err);
    if (!s)
        s = vb_report_figure(rep, fig,
                             res->method == VB_OMA_SSI_COV
                                 ? "Stabilisation diagram: poles per model order by status; the "
                                   "selected modes marked."
                                 : "Singular values of the cross-spectral density matrix; the "
                                   "identified modes marked at their frequencies.",
                             err);
    vb_figure_free(fig);
    if (!s) s = mode_table(rep, sig, res, err);
    if (!s) s = mac_table(rep, res, err);
    return s;
}
