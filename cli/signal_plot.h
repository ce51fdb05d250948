/*
 * signal_plot.h: --plot / --plot-data of the signal subcommands: build the
 * library figure (vibra/plot_signal.h) and hand it to cli_plot_figure. Each
 * returns 0 or an exit status after printing. Without PLplot, cli_plot_check
 * has already refused the options, so these are never reached.
 */
#ifndef VIBRA_SIGNAL_PLOT_H
#define VIBRA_SIGNAL_PLOT_H

#include "plotopt.h"
#include "vibra/signal/diagnose.h"
#include "vibra/signal/spectrum.h"

int cli_plot_spectrum(const cli_plot_opts *o, const vb_spectrum *s, const char *title,
                      const char *ylabel, const vb_peak *peaks, size_t n_peaks);
int cli_plot_spectrogram(const cli_plot_opts *o, const vb_spectrogram *g, const char *title,
                         const char *zlabel);
int cli_plot_diagnosis(const cli_plot_opts *o, const vb_diagnosis *d, const char *title);

#endif
