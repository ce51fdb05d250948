/*
 * vibra/signal/levels.h: overall levels of a signal: statistics, band RMS from a
 * spectrum, ISO 10816-3 / 20816-3 zones, fractional-octave band levels with
 * optional A-weighting.
 *
 * All functions take plain arrays or a vb_spectrum; results are plain structs
 * (vb_octave holds arrays the caller frees with vb_octave_free).
 */
#ifndef VIBRA_LEVELS_H
#define VIBRA_LEVELS_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/signal/spectrum.h"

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

/* ---- fractional-octave bands ------------------------------------------- */

/* A-weighting in dB at freq_hz > 0 (IEC 61672-1:2013 eq. (E.6), with the
 * 2.00 dB normalisation so A(1 kHz) = 0). */
double vb_a_weight_db(double freq_hz);

typedef struct vb_octave_opts {
    int fraction;    /* 1 (octave) or 3 (third octave); 3 */
    double f_min_hz; /* lowest band centre considered, > 0; 10 */
    double f_max_hz; /* highest band centre, 0 = the highest whose upper edge is
                        below 0.45 fs (a band above Nyquist is an error); 0 */
    int order;       /* Butterworth order of the band-pass prototype, 1..6; 3 */
    int a_weight;    /* add A(f_m) to each band level; 0 */
    double ref;      /* dB reference (U rms), > 0: 1e-6 (m/s^2, ISO 1683) */
} vb_octave_opts;

vb_octave_opts vb_octave_opts_default(void);

typedef struct vb_octave {
    size_t n_bands;
    double *centre_hz;           /* exact midband, IEC 61260-1: 1000 * 10^(3x/(10 b)) */
    double *nominal_hz;          /* nominal label (31.5, 63, 125, ...) */
    double *lower_hz, *upper_hz; /* band edges f_m * G^(-+1/(2b)), G = 10^(3/10) */
    double *rms;                 /* band RMS, U (unweighted) */
    double *level_db;            /* 20 log10(rms / ref) (+ A(f_m) when a_weight) */
    double total_db;             /* energy sum of level_db */
    double ref;
    int fraction, a_weight;
} vb_octave;

/* Band edges per IEC 61260-1:2014 (base 10) for band index x (f_m = 1000 at
 * x = 0) and fraction b: fills centre, lower, upper. */
void vb_octave_band(int x, int fraction, double *centre_hz, double *lower_hz, double *upper_hz);

/* Filter x through each band's Butterworth band-pass (bilinear transform with
 * pre-warped edges, cascaded second-order sections in transposed direct
 * form II, so bands down to f/fs ~ 1e-4 stay stable) and take the mean square
 * after a settling time of min(n/4, 3 fs / bandwidth) samples. VB_EINVAL for
 * bad options, an empty band set, or f_max above the usable range. */
int vb_octave_compute(size_t n, const double *x, double fs_hz, const vb_octave_opts *opts,
                      vb_octave *out, vb_error *err);
void vb_octave_free(vb_octave *o);

/* The same, block by block in bounded memory: create (n_hint = total samples
 * if known, else 0: then the settling time is always 3 fs / bandwidth), push
 * blocks, take the result (VB_EINVAL when a band has not settled), free. */
typedef struct vb_octave_bank vb_octave_bank;
int vb_octave_bank_create(const vb_octave_opts *opts, double fs_hz, size_t n_hint,
                          vb_octave_bank **out, vb_error *err);
void vb_octave_bank_push(vb_octave_bank *k, size_t n, const double *x);
int vb_octave_bank_result(const vb_octave_bank *k, vb_octave *out, vb_error *err);
void vb_octave_bank_free(vb_octave_bank *k);

#ifdef __cplusplus
}
#endif
#endif
