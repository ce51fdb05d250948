/*
 * vibra/write/signal_write.h: output of the signal analyses (spectrum, spectrogram,
 * levels, diagnosis, damping, FRF estimates) as CSV, JSON or a table.
 *
 * CSV files start with '#' comment lines stating the scaling (vibra's own
 * CSV reader and pandas' comment='#' skip them), then a header row whose
 * column names carry the quantity and unit: freq_hz, amplitude_peak_m_s2,
 * amplitude_rms_mm_s, psd_m2_s4_per_hz, asd_m_s2_per_sqrt_hz. JSON numbers
 * have 17 significant digits. Writers write to a stream the caller owns and
 * return VB_EIO on a stream error, and VB_ERANGE, having written nothing,
 * when a value to print is not finite.
 */
#ifndef VIBRA_SIGNAL_WRITE_H
#define VIBRA_SIGNAL_WRITE_H

#include <stdio.h>

#include "vibra/signal/damping_id.h"
#include "vibra/signal/diagnose.h"
#include "vibra/signal/frf_estimate.h"
#include "vibra/signal/levels.h"
#include "vibra/signal/octave.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Unit after integrating `times` times in time: "m/s^2" -> "m/s" -> "m";
 * "mm/s" -> "mm"; otherwise unit + "*s" or "*s^2". */
char *vb_unit_integrated(const char *unit, int times, char *buf, size_t n);

/* What a spectrum came from, for the scaling statement. */
typedef struct vb_spectrum_context {
    const char *file, *channel, *unit; /* unit of the values' base quantity */
    const vb_window *window;
    double overlap;
    vb_average average;
    size_t n_peaks; /* peaks listed (JSON) */
    const vb_peak *peaks;
} vb_spectrum_context;

int vb_spectrum_write_csv(FILE *out, const vb_spectrum *s, const vb_spectrum_context *c);
int vb_spectrum_write_json(FILE *out, const vb_spectrum *s, const vb_spectrum_context *c);
/* Long format: time_s,freq_hz,<column>; one row per frame and line. */
int vb_spectrogram_write_csv(FILE *out, const vb_spectrogram *g, const vb_spectrum_context *c);

typedef struct vb_levels_report {
    const char *file, *channel, *unit;
    double fs_hz;
    vb_stats_result stats;
    int has_velocity;      /* acceleration or velocity input: band velocity computed */
    int velocity_measured; /* 1: from the PSD of a velocity input, 0: of an acceleration */
    double velocity_rms_mm_s, band_lo_hz, band_hi_hz;
    int has_zone;
    vb_iso_zone zone;
    int group;
    const char *foundation;
    const vb_octave *octave; /* NULL: none */
    const char *level_unit;  /* unit of the octave band RMS */
} vb_levels_report;

int vb_levels_write_table(FILE *out, const vb_levels_report *r);
int vb_levels_write_json(FILE *out, const vb_levels_report *r);

typedef struct vb_diagnosis_context {
    const char *file, *channel;
    int has_bearing;
    vb_bearing_orders bearing;
} vb_diagnosis_context;

int vb_diagnosis_write_table(FILE *out, const vb_diagnosis *d, const vb_diagnosis_context *c);
int vb_diagnosis_write_json(FILE *out, const vb_diagnosis *d, const vb_diagnosis_context *c);

/* method: "logdec", "halfpower" or "fit"; exactly one of the results non-NULL. */
int vb_damping_write(FILE *out, int json, const char *file, const vb_logdec *ld,
                     const vb_halfpower *hp, const vb_decay_fit *fit);

/* freq_hz,h1_re,h1_im,h1_mag,h1_phase_deg,coherence (h2_... for H2). */
int vb_frf_estimate_write_csv(FILE *out, const vb_frf_estimate *f, const char *unit_ratio);
int vb_frf_estimate_write_json(FILE *out, const vb_frf_estimate *f, const char *unit_ratio);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
