/*
 * vibra/plot/plot_signal.h: figures of the signal analyses: a spectrum on
 * log axes with its largest peaks marked, a spectrogram as a colour map in
 * dB, the diagnosis (velocity spectrum with the shaft and gear lines over the
 * envelope spectrum with the bearing lines). The report sections "Signal" and
 * "Diagnosis" are vibra/report/report_signal.h.
 *
 * Figures are made by the library: the caller frees them with vb_figure_free.
 * Lines of zero value (below an integration cut, DC) are left out of the log
 * axes. Needs PLplot only to draw (VIBRA_HAVE_PLOT), like vibra/plot.h.
 */
#ifndef VIBRA_PLOT_SIGNAL_H
#define VIBRA_PLOT_SIGNAL_H

#include "vibra/signal/diagnose.h"
#include "vibra/signal/levels.h"
#include "vibra/plot/plot.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* s with at most 5 of peaks marked; ylabel names quantity and unit. */
int vb_plot_spectrum_figure(const vb_spectrum *s, const char *title, const char *ylabel,
                            const vb_peak *peaks, size_t n_peaks, vb_figure **fig, vb_error *err);

/* Colour map of 10 log10 (PSD) or 20 log10 (amplitudes), floored at -400 dB. */
int vb_plot_spectrogram_figure(const vb_spectrogram *g, const char *title, const char *zlabel,
                               vb_figure **fig, vb_error *err);

/* Velocity spectrum up to 1.15 x the highest line, with the lines that are
 * present marked; below it the envelope spectrum when d has one. */
int vb_plot_diagnosis_figure(const vb_diagnosis *d, const char *title, vb_figure **fig,
                             vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
