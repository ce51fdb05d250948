/*
 * plot_oma.c: the OMA figure (vibra/plot/plot_oma.h): singular-value
 * spectra with the identified modes marked (FDD, EFDD), or the SSI
 * stabilisation diagram (vb_plot_stab_figure) over the first singular value.
 *
 * Singular values that are exactly zero (a rank-deficient spectral matrix:
 * fewer independent sources than channels) cannot be drawn on a log axis;
 * they are raised to 1e-12 times the largest s_1, which is also where the
 * axis is cut, so nothing drawn is invented above that floor.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/plot/plot_oma.h"
#include "vibra/plot/plot_stab.h"

#define SV_MAX    4 /* singular values drawn */
#define LABEL_MAX 48
#define SV_FLOOR  1e-12

static int sv_build(vb_plot_owned *o, const vb_oma_result *r)
{
    size_t nf = r->n_freq, ns = r->n_sv < SV_MAX ? r->n_sv : SV_MAX, nm = r->n_modes;
    vb_series *s = vb_plot_owned_alloc(o, ns, sizeof *s);
    vb_panel *p = vb_plot_owned_alloc(o, 1, sizeof *p);
    vb_marker *m = vb_plot_owned_alloc(o, nm ? nm : 1, sizeof *m);
    char *lab = vb_plot_owned_alloc(o, (ns + nm) ? ns + nm : 1, LABEL_MAX);
    double *y = vb_plot_owned_alloc(o, ns * nf, sizeof *y);
    if (!s || !p || !m || !lab || !y) return VB_ENOMEM;
    double top = 0;
    for (size_t q = 0; q < nf; q++)
        top = fmax(top, r->sv[q]);
    if (!(top > 0) || !isfinite(top)) return VB_EINVAL;
    double floor_v = SV_FLOOR * top;
    for (size_t j = 0; j < ns; j++) {
        for (size_t q = 0; q < nf; q++)
            y[j * nf + q] = fmax(r->sv[j * nf + q], floor_v);
        char *l = lab + j * LABEL_MAX;
        snprintf(l, LABEL_MAX, "s%zu", j + 1);
        s[j] = (vb_series){.label = l, .n = nf, .x = r->freq_hz, .y = y + j * nf, .color = (int)j};
    }
    for (size_t k = 0; k < nm; k++) {
        char *l = lab + (ns + k) * LABEL_MAX;
        snprintf(l, LABEL_MAX, "%.4g Hz", r->mode[k].freq_hz);
        m[k] = (vb_marker){.x = r->mode[k].freq_hz, .label = l};
    }
    *p = (vb_panel){.title = "singular values of the cross-spectral density matrix",
                    .x = {.label = "frequency (Hz)"},
                    .y = {.label = "singular value (unit^2/Hz)", .scale = VB_AXIS_LOG},
                    .n_series = ns,
                    .series = s,
                    .n_markers = nm,
                    .markers = m,
                    .legend = VB_LEGEND_SHOW};
    o->fig.n_panels = 1;
    o->fig.panels = p;
    return VB_OK;
}

/* SSI: the stabilisation diagram (plot_stab.h) over s_1, the selected
 * poles marked. */
static int ssi_figure(const vb_oma_result *r, vb_figure **fig, vb_error *err)
{
    size_t *sel = vb_malloc((r->n_modes ? r->n_modes : 1) * sizeof *sel), n = 0;
    if (!sel) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    for (size_t k = 0; k < r->n_modes; k++)
        if (r->mode[k].stab_index < r->stab.n_poles) sel[n++] = r->mode[k].stab_index;
    char title[96];
    snprintf(title, sizeof title, "ssi-cov: %zu modes", r->n_modes);
    int s = vb_plot_stab_figure(&r->stab, r->sv ? r->n_freq : 0, r->sv ? r->freq_hz : NULL,
                                r->sv, sel, n, title, fig, err);
    free(sel);
    return s;
}

int vb_plot_oma_figure(const vb_oma_result *r, vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    if (r->method == VB_OMA_SSI_COV) return ssi_figure(r, fig, err);
    if (r->n_freq < 2 || !r->sv || !r->freq_hz)
        return vb_error_set(err, VB_EINVAL, "oma plot: the result holds no singular values");
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    char title[96];
    snprintf(title, sizeof title, "%s: %zu modes", vb_oma_method_name(r->method), r->n_modes);
    char *t = vb_plot_owned_alloc(o, strlen(title) + 1, 1);
    if (t) memcpy(t, title, strlen(title) + 1);
    o->fig.title = t;
    int st = t ? sv_build(o, r) : VB_ENOMEM;
    if (st == VB_OK) {
        *fig = &o->fig;
        return VB_OK;
    }
    vb_figure_free(&o->fig);
    return vb_error_set(err, st, st == VB_ENOMEM ? "out of memory for the figure"
                                                 : "oma plot: the singular values are all zero");
}
