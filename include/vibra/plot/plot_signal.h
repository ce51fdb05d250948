/*
 * vibra/plot_signal.h: figures and report sections of the signal analyses:
 * a spectrum on log axes with its largest peaks marked, a spectrogram as a
 * colour map in dB, the diagnosis (velocity spectrum with the shaft and gear
 * lines over the envelope spectrum with the bearing lines), and the report
 * sections "Signal" and "Diagnosis".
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
#include "vibra/report/report.h"
#include "vibra/signal/spectrum.h"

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

/* What the "Signal" section states about a record. */
typedef struct vb_report_signal_info {
    const char *file, *channel, *unit;
    double fs_hz;
    vb_stats_result stats;
    int has_zone;
    double velocity_rms_mm_s; /* the overall velocity the zone rates */
    vb_iso_zone zone;
    int group;
    const char *foundation;
} vb_report_signal_info;

/* Sections "Signal" (record facts, overall levels, ISO zone) and, when d is
 * not NULL, "Diagnosis" (running speed, findings with their evidence, the
 * line tables and the diagnosis figure). */
int vb_report_signal(vb_report *rep, const vb_report_signal_info *info, const vb_diagnosis *d,
                     vb_error *err);

#ifdef __cplusplus
}
#endif
#endif
