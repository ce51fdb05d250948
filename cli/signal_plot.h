/*
 * signal_plot.h: figures for the signal subcommands (--plot FILE): the
 * spectrum on log axes with its largest peaks marked, the spectrogram as a
 * colour map in dB, and the diagnosis (velocity spectrum with shaft and gear
 * lines; envelope spectrum with bearing lines). Each returns 0 or an exit
 * status after printing; without PLplot they fail with exit 2.
 */
#ifndef VIBRA_SIGNAL_PLOT_H
#define VIBRA_SIGNAL_PLOT_H

#include "vibra/diagnose.h"
#include "vibra/spectrum.h"

int cli_plot_check_path(const char *cmd, const char *path);
int cli_plot_spectrum(const char *path, const vb_spectrum *s, const char *title, const char *ylabel,
                      const vb_peak *peaks, size_t n_peaks);
int cli_plot_spectrogram(const char *path, const vb_spectrogram *g, const char *title,
                         const char *zlabel);
int cli_plot_diagnosis(const char *path, const vb_diagnosis *d, const char *title);

#endif
