/*
 * signal_plot.c: --plot figures of the signal subcommands through vibra/plot.h
 * (signal_plot.h). Zero lines (below an integration cut, DC) are left out of
 * log axes.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "signal_plot.h"

#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot.h"

#define MAX_MARKS 16

int cli_plot_check_path(const char *cmd, const char *path)
{
    if (!path || vb_plot_format_ok(path)) return 0;
    return cli_fail(2, "%s: --plot '%s': use a .svg, .png or .pdf file name", cmd, path);
}

/* Lines with value > 0 and 0 < f <= fmax into new arrays; returns the count. */
static size_t positive(const vb_spectrum *s, double fmax, double **x, double **y)
{
    *x = malloc(s->n_bins * sizeof **x);
    *y = malloc(s->n_bins * sizeof **y);
    size_t m = 0;
    for (size_t k = 1; *x && *y && k < s->n_bins; k++)
        if (s->value[k] > 0 && isfinite(s->value[k]) && s->freq_hz[k] <= fmax) {
            (*x)[m] = s->freq_hz[k];
            (*y)[m++] = s->value[k];
        }
    return m;
}

static int draw(const vb_figure *fig, const char *path)
{
    vb_error err;
    vb_error_clear(&err);
    if (vb_plot_write(fig, path, &err)) return cli_report(&err);
    return 0;
}

static int spectrum_panel(vb_panel *p, vb_series *ser, const vb_spectrum *s, const char *ylabel,
                          double fmax, double **x, double **y)
{
    memset(p, 0, sizeof *p);
    memset(ser, 0, sizeof *ser);
    ser->n = positive(s, fmax, x, y);
    if (ser->n < 2) return cli_fail(1, "plot: the spectrum has no positive values to draw");
    ser->x = *x;
    ser->y = *y;
    ser->color = -1;
    p->x.label = "frequency (Hz)";
    p->y.label = ylabel;
    p->y.scale = VB_AXIS_LOG;
    p->n_series = 1;
    p->series = ser;
    return 0;
}

int cli_plot_spectrum(const char *path, const vb_spectrum *s, const char *title, const char *ylabel,
                      const vb_peak *peaks, size_t n_peaks)
{
    vb_panel p;
    vb_series ser;
    double *x = NULL, *y = NULL;
    int st = spectrum_panel(&p, &ser, s, ylabel, s->fs_hz, &x, &y);
    vb_marker mk[MAX_MARKS];
    char lab[MAX_MARKS][32];
    size_t nm = n_peaks < 5 ? n_peaks : 5;
    for (size_t i = 0; i < nm; i++) {
        snprintf(lab[i], sizeof lab[i], "%.4g Hz", peaks[i].freq_hz);
        mk[i] = (vb_marker){peaks[i].freq_hz, lab[i]};
    }
    p.n_markers = nm;
    p.markers = mk;
    vb_figure fig = {title, 1, &p, 1, 0, 0, 0, 0};
    if (!st) st = draw(&fig, path);
    free(x);
    free(y);
    return st;
}

int cli_plot_spectrogram(const char *path, const vb_spectrogram *g, const char *title,
                         const char *zlabel)
{
    if (g->n_frames < 2 || g->n_bins < 2)
        return cli_fail(2, "plot: a spectrogram needs at least 2 frames");
    double *z = malloc(g->n_frames * g->n_bins * sizeof *z), floor_db = -400;
    if (!z) return cli_fail(1, "plot: out of memory");
    int psd = g->scaling == VB_SCALE_PSD;
    for (size_t f = 0; f < g->n_frames; f++)
        for (size_t k = 0; k < g->n_bins; k++) {
            double v = g->value[f * g->n_bins + k];
            double db = v > 0 ? (psd ? 10 : 20) * log10(v) : floor_db;
            z[f + g->n_frames * k] = db < floor_db ? floor_db : db;
        }
    vb_colormap map = {g->n_frames, g->n_bins, g->time_s, g->freq_hz, z, zlabel, 0, 0};
    vb_panel p;
    memset(&p, 0, sizeof p);
    p.x.label = "time (s)";
    p.y.label = "frequency (Hz)";
    p.map = &map;
    vb_figure fig = {title, 1, &p, 1, 0, 0, 0, 0};
    int st = draw(&fig, path);
    free(z);
    return st;
}

static size_t line_marks(const vb_line *l, size_t n, double snr_min, vb_marker *mk)
{
    size_t m = 0;
    for (size_t i = 0; i < n && m < MAX_MARKS; i++)
        if (l[i].snr >= snr_min || strcmp(l[i].label, "1x") == 0)
            mk[m++] = (vb_marker){l[i].freq_hz, l[i].label};
    return m;
}

/* Highest line frequency: the panels end a little above it. */
static double max_expected(const vb_line *l, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        m = fmax(m, l[i].expected_hz);
    return m;
}

int cli_plot_diagnosis(const char *path, const vb_diagnosis *d, const char *title)
{
    vb_panel p[2];
    vb_series ser[2];
    vb_marker mk[2][MAX_MARKS];
    double *x[2] = {NULL, NULL}, *y[2] = {NULL, NULL};
    int two = d->envelope.spectrum.n_bins > 0;
    int st = spectrum_panel(&p[0], &ser[0], &d->velocity, "velocity (mm/s rms)",
                            1.15 * max_expected(d->lines, d->n_lines), &x[0], &y[0]);
    p[0].title = "spectrum";
    p[0].n_markers = line_marks(d->lines, d->n_lines, 4, mk[0]);
    p[0].markers = mk[0];
    if (!st && two) {
        st = spectrum_panel(&p[1], &ser[1], &d->envelope.spectrum, "envelope (m/s^2 rms)",
                            1.15 * max_expected(d->env_lines, d->n_env_lines), &x[1], &y[1]);
        p[1].title = "envelope spectrum";
        p[1].n_markers = line_marks(d->env_lines, d->n_env_lines, 4, mk[1]);
        p[1].markers = mk[1];
    }
    vb_figure fig = {title, two ? 2u : 1u, p, 1, 0, 0, 900, two ? 800 : 500};
    if (!st) st = draw(&fig, path);
    for (int i = 0; i < 2; i++) {
        free(x[i]);
        free(y[i]);
    }
    return st;
}

#else

static int no_plot(void)
{
    return cli_fail(2, "--plot: vibra was built without PLplot");
}

int cli_plot_check_path(const char *cmd, const char *path)
{
    (void)cmd;
    return path ? no_plot() : 0;
}
int cli_plot_spectrum(const char *path, const vb_spectrum *s, const char *title, const char *ylabel,
                      const vb_peak *peaks, size_t n_peaks)
{
    (void)path, (void)s, (void)title, (void)ylabel, (void)peaks, (void)n_peaks;
    return no_plot();
}
int cli_plot_spectrogram(const char *path, const vb_spectrogram *g, const char *title,
                         const char *zlabel)
{
    (void)path, (void)g, (void)title, (void)zlabel;
    return no_plot();
}
/* Highest line frequency: the panels end a little above it. */
static double max_expected(const vb_line *l, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        m = fmax(m, l[i].expected_hz);
    return m;
}

int cli_plot_diagnosis(const char *path, const vb_diagnosis *d, const char *title)
{
    (void)path, (void)d, (void)title;
    return no_plot();
}

#endif
