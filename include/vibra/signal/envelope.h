/*
 * vibra/signal/envelope.h: the envelope spectrum of one vibration channel:
 * the Hilbert envelope of a band chosen by the user or by spectral kurtosis,
 * and its averaged spectrum, as bearing diagnosis (vibra/signal/diagnose.h)
 * reads it. The caller frees results with vb_envelope_free.
 */
#ifndef VIBRA_ENVELOPE_H
#define VIBRA_ENVELOPE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_envelope_opts {
    double f_lo_hz, f_hi_hz; /* band-pass edges; both 0 = choose by spectral kurtosis */
    double min_bandwidth_hz; /* SK choice: narrowest band allowed (keeps the fault
                                sidebands), > 0; 1000 */
    double min_freq_hz;      /* SK choice: lowest band edge (above the shaft
                                harmonics); 500 */
    size_t nfft;             /* envelope spectrum segment length; 0 = the largest
                                power of 2 <= n/2 (finest resolution, >= 2 averages) */
} vb_envelope_opts;

vb_envelope_opts vb_envelope_opts_default(void);

typedef struct vb_envelope {
    double f_lo_hz, f_hi_hz; /* band used */
    int by_kurtosis;         /* 1 if chosen by spectral kurtosis */
    double kurtosis;         /* spectral kurtosis of the chosen band (SK, Gaussian 0) */
    vb_spectrum spectrum;    /* envelope spectrum, Hann, RMS scaling, envelope mean
                                removed: unit of the signal, rms */
} vb_envelope;

/* Band-pass x in [f_lo, f_hi] by zeroing FFT bins of the whole record
 * (zero-padded to a power of 2), take the analytic signal's modulus (Hilbert
 * envelope), and Welch-average its spectrum. Spectral-kurtosis choice: STFT
 * kurtosis SK(f) = <|X|^4>/<|X|^2>^2 - 2 for Hann windows of 16..256 samples;
 * the (window, frequency) of largest SK gives the band f +- 2 fs / Nw
 * (Antoni, MSSP 20 (2006) 282-307, simplified to one STFT per level).
 * Validated: envelope of an AM carrier; CWRU and MFPT fault records (tests).
 * VB_EINVAL for a band above Nyquist or narrower than two bins. */
int vb_envelope_compute(size_t n, const double *x, double fs_hz, const vb_envelope_opts *opts,
                        vb_envelope *out, vb_error *err);
void vb_envelope_free(vb_envelope *e);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
