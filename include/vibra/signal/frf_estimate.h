/*
 * vibra/signal/frf_estimate.h: frequency response functions estimated from measured
 * excitation and response records (impact hammer or shaker): H1, H2 and the
 * ordinary coherence, Welch-averaged.
 *
 * With X, Y the windowed segment DFTs and averages over segments:
 *   Gxx = <|X|^2>, Gyy = <|Y|^2>, Gxy = <conj(X) Y>;
 *   H1 = Gxy / Gxx (best with noise on the output),
 *   H2 = Gyy / conj(Gxy) = Gyy / Gyx (best with noise on the input),
 *   coherence = |Gxy|^2 / (Gxx Gyy), in [0, 1].
 * H is in output unit per input unit; window scaling cancels in the ratios.
 * The caller frees the result with vb_frf_estimate_free.
 */
#ifndef VIBRA_FRF_ESTIMATE_H
#define VIBRA_FRF_ESTIMATE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_frf_estimator { VB_FRF_H1, VB_FRF_H2 } vb_frf_estimator;

typedef struct vb_frf_estimate_opts {
    vb_window window;           /* Hann */
    size_t nfft;                /* >= 8, <= record length; 4096 */
    double overlap;             /* [0, 0.95]; 0.5 */
    vb_frf_estimator estimator; /* H1 */
} vb_frf_estimate_opts;

vb_frf_estimate_opts vb_frf_estimate_opts_default(void);

typedef struct vb_frf_estimate {
    size_t n_bins, n_averages;
    double df_hz;
    double *freq_hz;   /* n_bins */
    double *re, *im;   /* the chosen estimator, n_bins each */
    double *coherence; /* n_bins */
    vb_frf_estimator estimator;
} vb_frf_estimate;

/* x: excitation, y: response, n samples each at fs_hz. VB_EINVAL for bad
 * options, nfft > n or non-finite samples. Validated: a simulated SDOF
 * (digital filter) against its exact frequency response (tests). */
int vb_frf_estimate_compute(size_t n, const double *x, const double *y, double fs_hz,
                            const vb_frf_estimate_opts *opts, vb_frf_estimate *out, vb_error *err);
void vb_frf_estimate_free(vb_frf_estimate *f);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
