/*
 * plot_signal.c: figures of spectra, spectrograms and diagnoses
 * (vibra/plot_signal.h). Each figure and its arrays live in one
 * vb_plot_owned, freed by vb_figure_free.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "vibra/plot/plot_signal.h"
#include "vibra/base/alloc.h"

#define MAX_MARKS 16
#define TEXT_MAX  160

static vb_plot_owned *new_owned(vb_error *err)
{
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) vb_error_set(err, VB_ENOMEM, "out of memory");
    return o;
}

static int nomem(vb_plot_owned *o, vb_error *err)
{
    vb_figure_free(&o->fig);
    return vb_error_set(err, VB_ENOMEM, "out of memory");
}

static char *owned_text(vb_plot_owned *o, const char *s)
{
    char *t = vb_plot_owned_alloc(o, TEXT_MAX, 1);
    if (t) snprintf(t, TEXT_MAX, "%s", s ? s : "");
    return t;
}

/* A log-y spectrum panel of the lines with value > 0 and 0 < f <= fmax. */
static int spectrum_panel(vb_plot_owned *o, vb_panel *p, const vb_spectrum *s, const char *ylabel,
                          double fmax, vb_error *err)
{
    vb_series *ser = vb_plot_owned_alloc(o, 1, sizeof *ser);
    double *x = vb_plot_owned_alloc(o, s->n_bins, sizeof *x),
           *y = vb_plot_owned_alloc(o, s->n_bins, sizeof *y);
    if (!ser || !x || !y) return VB_ENOMEM;
    size_t m = 0;
    for (size_t k = 1; k < s->n_bins; k++)
        if (s->value[k] > 0 && isfinite(s->value[k]) && s->freq_hz[k] <= fmax) {
            x[m] = s->freq_hz[k];
            y[m++] = s->value[k];
        }
    if (m < 2) return vb_error_set(err, VB_EINVAL, "the spectrum has no positive values to draw");
    *ser = (vb_series){.n = m, .x = x, .y = y, .color = -1};
    memset(p, 0, sizeof *p);
    p->x.label = "frequency (Hz)";
    if (!(p->y.label = owned_text(o, ylabel))) return VB_ENOMEM;
    p->y.scale = VB_AXIS_LOG;
    p->n_series = 1;
    p->series = ser;
    return VB_OK;
}

static int finish(vb_plot_owned *o, int s, vb_figure **fig, vb_error *err)
{
    if (s == VB_ENOMEM) return nomem(o, err);
    if (s) {
        vb_figure_free(&o->fig);
        return s;
    }
    *fig = &o->fig;
    return VB_OK;
}

int vb_plot_spectrum_figure(const vb_spectrum *s, const char *title, const char *ylabel,
                            const vb_peak *peaks, size_t n_peaks, vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    vb_plot_owned *o = new_owned(err);
    if (!o) return VB_ENOMEM;
    vb_panel *p = vb_plot_owned_alloc(o, 1, sizeof *p);
    size_t nm = n_peaks < 5 ? n_peaks : 5;
    vb_marker *mk = vb_plot_owned_alloc(o, nm, sizeof *mk);
    char *lab = vb_plot_owned_alloc(o, nm, 32);
    int st = p && mk && lab ? spectrum_panel(o, p, s, ylabel, s->fs_hz, err) : VB_ENOMEM;
    for (size_t i = 0; !st && i < nm; i++) {
        snprintf(lab + 32 * i, 32, "%.4g Hz", peaks[i].freq_hz);
        mk[i] = (vb_marker){peaks[i].freq_hz, lab + 32 * i};
    }
    if (!st) {
        p->n_markers = nm;
        p->markers = mk;
        o->fig = (vb_figure){.title = owned_text(o, title), .n_panels = 1, .panels = p};
        if (!o->fig.title) st = VB_ENOMEM;
    }
    return finish(o, st, fig, err);
}

int vb_plot_spectrogram_figure(const vb_spectrogram *g, const char *title, const char *zlabel,
                               vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    if (g->n_frames < 2 || g->n_bins < 2)
        return vb_error_set(err, VB_EINVAL, "a spectrogram figure needs at least 2 frames");
    vb_plot_owned *o = new_owned(err);
    if (!o) return VB_ENOMEM;
    vb_panel *p = vb_plot_owned_alloc(o, 1, sizeof *p);
    vb_colormap *map = vb_plot_owned_alloc(o, 1, sizeof *map);
    double *z = vb_plot_owned_alloc(o, g->n_frames * g->n_bins, sizeof *z);
    if (!p || !map || !z) return nomem(o, err);
    double k10 = g->scaling == VB_SCALE_PSD ? 10 : 20;
    for (size_t f = 0; f < g->n_frames; f++)
        for (size_t k = 0; k < g->n_bins; k++) {
            double v = g->value[f * g->n_bins + k], db = v > 0 ? k10 * log10(v) : -400;
            z[f + g->n_frames * k] = db < -400 ? -400 : db;
        }
    *map = (vb_colormap){g->n_frames,           g->n_bins, g->time_s, g->freq_hz, z,
                         owned_text(o, zlabel), 0,         0};
    p->x.label = "time (s)";
    p->y.label = "frequency (Hz)";
    p->map = map;
    o->fig = (vb_figure){.title = owned_text(o, title), .n_panels = 1, .panels = p};
    return finish(o, map->label && o->fig.title ? VB_OK : VB_ENOMEM, fig, err);
}

static double max_expected(const vb_line *l, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        m = fmax(m, l[i].expected_hz);
    return m;
}

/* Markers at the lines that are present (snr >= 4) and at 1x. */
static vb_marker *line_marks(vb_plot_owned *o, const vb_line *l, size_t n, size_t *nm)
{
    vb_marker *mk = vb_plot_owned_alloc(o, MAX_MARKS, sizeof *mk);
    char *text = vb_plot_owned_alloc(o, MAX_MARKS, VB_LABEL_MAX);
    *nm = 0;
    if (!mk || !text) return NULL;
    for (size_t i = 0; i < n && *nm < MAX_MARKS; i++)
        if (l[i].snr >= 4 || strcmp(l[i].label, "1x") == 0) {
            char *t = text + VB_LABEL_MAX * *nm;
            snprintf(t, VB_LABEL_MAX, "%s", l[i].label);
            mk[(*nm)++] = (vb_marker){l[i].found ? l[i].freq_hz : l[i].expected_hz, t};
        }
    return mk;
}

int vb_plot_diagnosis_figure(const vb_diagnosis *d, const char *title, vb_figure **fig,
                             vb_error *err)
{
    *fig = NULL;
    vb_plot_owned *o = new_owned(err);
    if (!o) return VB_ENOMEM;
    int two = d->envelope.spectrum.n_bins > 0;
    vb_panel *p = vb_plot_owned_alloc(o, 2, sizeof *p);
    if (!p) return nomem(o, err);
    int st = spectrum_panel(o, &p[0], &d->velocity, "velocity (mm/s rms)",
                            1.15 * max_expected(d->lines, d->n_lines), err);
    if (!st) {
        p[0].title = "spectrum";
        p[0].markers = line_marks(o, d->lines, d->n_lines, &p[0].n_markers);
        if (!p[0].markers) st = VB_ENOMEM;
    }
    if (!st && two) {
        st = spectrum_panel(o, &p[1], &d->envelope.spectrum, "envelope (m/s^2 rms)",
                            1.15 * max_expected(d->env_lines, d->n_env_lines), err);
        if (!st) {
            p[1].title = "envelope spectrum";
            p[1].markers = line_marks(o, d->env_lines, d->n_env_lines, &p[1].n_markers);
            if (!p[1].markers) st = VB_ENOMEM;
        }
    }
    if (!st)
        o->fig = (vb_figure){.title = owned_text(o, title),
                             .n_panels = two ? 2u : 1u,
                             .panels = p,
                             .width_px = 900,
                             .height_px = two ? 800 : 500};
    if (!st && !o->fig.title) st = VB_ENOMEM;
    return finish(o, st, fig, err);
}
