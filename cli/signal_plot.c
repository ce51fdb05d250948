/*
 * signal_plot.c: figures of the signal subcommands (signal_plot.h).
 */
#include "signal_plot.h"

#include "cli.h"

#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_signal.h"

/* Draw a figure a builder returned (status s), then free it. */
static int emit(const cli_plot_opts *o, int s, vb_figure *fig, const vb_error *err)
{
    if (s) return cli_report(err);
    s = cli_plot_figure(o, fig);
    vb_figure_free(fig);
    return s;
}

int cli_plot_spectrum(const cli_plot_opts *o, const vb_spectrum *s, const char *title,
                      const char *ylabel, const vb_peak *peaks, size_t n_peaks)
{
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int st = vb_plot_spectrum_figure(s, title, ylabel, peaks, n_peaks, &fig, &err);
    return emit(o, st, fig, &err);
}

int cli_plot_spectrogram(const cli_plot_opts *o, const vb_spectrogram *g, const char *title,
                         const char *zlabel)
{
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int st = vb_plot_spectrogram_figure(g, title, zlabel, &fig, &err);
    return emit(o, st, fig, &err);
}

int cli_plot_diagnosis(const cli_plot_opts *o, const vb_diagnosis *d, const char *title)
{
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int st = vb_plot_diagnosis_figure(d, title, &fig, &err);
    return emit(o, st, fig, &err);
}

#else

static int no_plot(void)
{
    return cli_fail(2, "--plot and --plot-data need vibra built with PLplot");
}

int cli_plot_spectrum(const cli_plot_opts *o, const vb_spectrum *s, const char *title,
                      const char *ylabel, const vb_peak *peaks, size_t n_peaks)
{
    (void)o, (void)s, (void)title, (void)ylabel, (void)peaks, (void)n_peaks;
    return no_plot();
}

int cli_plot_spectrogram(const cli_plot_opts *o, const vb_spectrogram *g, const char *title,
                         const char *zlabel)
{
    (void)o, (void)g, (void)title, (void)zlabel;
    return no_plot();
}

int cli_plot_diagnosis(const cli_plot_opts *o, const vb_diagnosis *d, const char *title)
{
    (void)o, (void)d, (void)title;
    return no_plot();
}

#endif
