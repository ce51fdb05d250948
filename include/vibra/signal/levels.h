/*
 * vibra/signal/levels.h: overall levels of a signal: statistics, band RMS from a
 * spectrum, ISO 10816-3 / 20816-3 zones (fractional-octave band levels are
 * vibra/signal/octave.h).
 *
 * All functions take plain arrays or a vb_spectrum; results are plain structs
 * in caller memory.
 */
#ifndef VIBRA_LEVELS_H
#define VIBRA_LEVELS_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* ---- statistics -------------------------------------------------------- */

/* Streaming moments (Welford / Terriberry updates, stable for long records). */
typedef struct vb_stats {
    size_t n;
    double mean, m2, m3, m4; /* central moment sums */
    double sum_sq;           /* sum x^2 */
    double min, max;
} vb_stats;

void vb_stats_init(vb_stats *s);
void vb_stats_push(vb_stats *s, size_t n, const double *x);

typedef struct vb_stats_result {
    size_t n;
    double mean;         /* U */
    double rms;          /* sqrt(mean x^2), DC included: U */
    double std;          /* population standard deviation (DC removed): U */
    double peak;         /* max |x|: U */
    double peak_to_peak; /* max - min: U */
    double crest;        /* peak / rms (sine: sqrt 2) */
    double kurtosis;     /* m4 / m2^2, not excess (normal: 3, sine: 1.5) */
    double skewness;     /* m3 / m2^1.5 */
} vb_stats_result;

/* VB_EINVAL when no samples or rms is 0 (crest, kurtosis undefined). */
int vb_stats_result_get(const vb_stats *s, vb_stats_result *out, vb_error *err);

/* ---- band RMS and ISO zones -------------------------------------------- */

/* RMS over [f_lo_hz, f_hi_hz] of a PSD (U^2/Hz) after integrating times
 * (0, 1 or 2) in frequency: sqrt(sum over bins with centre in the band of
 * PSD_k / (2 pi f_k)^(2 times) df). With an acceleration PSD in m/s^2 and
 * times = 1 this is the ISO 10816 overall velocity in m/s. VB_EINVAL when the
 * spectrum is not a PSD, the band is empty, f_lo <= 0 with times > 0, or
 * f_hi is above Nyquist. Validated: sines (tests). */
int vb_levels_band_rms(const vb_spectrum *psd, double f_lo_hz, double f_hi_hz, int times,
                       double *rms, vb_error *err);

typedef enum vb_iso_group { VB_ISO_GROUP1 = 1, VB_ISO_GROUP2 = 2 } vb_iso_group;
typedef enum vb_iso_foundation { VB_ISO_RIGID, VB_ISO_FLEXIBLE } vb_iso_foundation;

typedef struct vb_iso_zone {
    char zone;                        /* 'A', 'B', 'C' or 'D' */
    double ab_mm_s, bc_mm_s, cd_mm_s; /* zone boundaries used, velocity RMS mm/s */
    const char *meaning;              /* one line: what the zone means */
} vb_iso_zone;

/* Zone of a velocity RMS (mm/s, >= 0) for ISO 10816-3:2009 Annex A
 * (unchanged in ISO 20816-3:2022) machine group 1 (large, 300 kW - 50 MW) or
 * 2 (medium, 15 - 300 kW) on a rigid or flexible foundation. Boundaries:
 * group 1 rigid 2.3 / 4.5 / 7.1, flexible 3.5 / 7.1 / 11.0; group 2 rigid
 * 1.4 / 2.8 / 4.5, flexible 2.3 / 4.5 / 7.1 mm/s. A value on a boundary
 * belongs to the higher zone. VB_EINVAL for a bad group or value. */
int vb_iso10816_zone(double v_rms_mm_s, vb_iso_group group, vb_iso_foundation foundation,
                     vb_iso_zone *out, vb_error *err);

/* "rigid", "flexible"; parse gives VB_EINVAL naming the choices for any other text. */
const char *vb_iso_foundation_name(vb_iso_foundation f);
int vb_iso_foundation_parse(const char *s, vb_iso_foundation *f, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
