/*
 * vibra/signal/octave.h: fractional-octave band levels of a signal (IEC
 * 61260-1 bands, Butterworth band-pass filters) with optional A-weighting
 * (IEC 61672-1), in one call or block by block.
 *
 * vb_octave holds arrays the caller frees with vb_octave_free; a
 * vb_octave_bank is opaque and freed with vb_octave_bank_free.
 */
#ifndef VIBRA_OCTAVE_H
#define VIBRA_OCTAVE_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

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
    double overall_rms;          /* broadband RMS of the whole signal, mean removed, U */
    double overall_db;           /* 20 log10(overall_rms / ref): the overall level; NAN when
                                    a_weight (no time-domain A-weighting filter here) */
    double band_sum_db;          /* 10 log10 Σ 10^(level_db/10), the energy sum of the bands: not
                                    the overall level, since adjacent bands overlap in their
                                    filter skirts and count energy near an edge twice (+0.13 dB
                                    for a 1 kHz tone in 1/3 octaves), and content outside the
                                    bands is left out */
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
#pragma GCC visibility pop
#endif
