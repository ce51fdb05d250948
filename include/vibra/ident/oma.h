/*
 * vibra/ident/oma.h: operational modal analysis: modes identified from
 * response-only records (ambient or operating excitation assumed broadband
 * and stationary, white in the band).
 *
 * Methods:
 *   VB_OMA_FDD     frequency-domain decomposition (Brincker, Zhang & Andersen
 *                  2001): the cross-spectral density matrix G(f) of the
 *                  channels (Welch, nfft, window, overlap), its singular
 *                  values s_1(f) >= s_2(f) ...; modes at the peaks of s_1,
 *                  shapes the first singular vector there; damping by the
 *                  half-power width of s_1 around the peak (rough: say so).
 *   VB_OMA_EFDD    enhanced FDD (Brincker, Ventura & Andersen 2001): the SDOF
 *                  bell around each peak (lines whose first singular vector
 *                  has MAC >= bell_mac with the peak's), back to the time domain
 *                  by an inverse FFT, damping from the logarithmic decrement of
 *                  that autocorrelation's extrema and frequency from its
 *                  zero crossings.
 *   VB_OMA_SSI_COV covariance-driven stochastic subspace identification
 *                  (Peeters & De Roeck 1999): output correlations R_k, the
 *                  block Toeplitz matrix of i block rows, its SVD truncated
 *                  to each model order, A and C from the observability
 *                  matrix, poles from the eigenvalues of A, shapes C phi;
 *                  a stabilisation diagram (stab.h) over the orders and its
 *                  selection rule.
 * Records are the channels of a vb_signal (all of them, one unit).
 */
#ifndef VIBRA_OMA_H
#define VIBRA_OMA_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/ident/stab.h"
#include "vibra/signal/signal.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_oma_method { VB_OMA_FDD, VB_OMA_EFDD, VB_OMA_SSI_COV } vb_oma_method;

typedef struct vb_oma_opts {
    vb_oma_method method;          /* VB_OMA_EFDD */
    size_t nfft;                   /* FDD, EFDD: segment length, 2048 */
    double overlap;                /* 0.5 (Hann window) */
    double band_lo_hz, band_hi_hz; /* 0, 0: 0 to Nyquist */
    size_t n_modes_max;            /* FDD, EFDD: at most this many peaks; 0 = all */
    double peak_prominence;        /* FDD, EFDD: s_1 peak over its base (the higher of the lowest
                                      points between it and the nearest higher s_1 on each side,
                                      on s_1 smoothed [1 2 1]/4; oma_fdd.c); 2 */
    double bell_mac;               /* EFDD: 0.8 */
    size_t block_rows;             /* SSI-cov: i; 0 = automatic (stated in oma.c) */
    size_t order_min, order_max, order_step; /* SSI-cov: 2, 40, 2 */
    vb_stab_tol tol;               /* SSI-cov: vb_stab_tol_default() */
} vb_oma_opts;

vb_oma_opts vb_oma_opts_default(void);

typedef struct vb_oma_mode {
    double freq_hz, zeta;
    double *shape_re, *shape_im; /* n_channels, vb_shape_normalise'd */
    double mpc, mpd_deg;
    size_t stab_index;           /* SSI-cov: index in the diagram; (size_t)-1 otherwise */
} vb_oma_mode;

typedef struct vb_oma_result {
    vb_oma_method method;
    size_t n_channels, n_modes;
    vb_oma_mode *mode;      /* increasing frequency */
    size_t n_freq, n_sv;    /* the singular value spectra (SSI-cov too, as its diagram's
                               backdrop, with nfft halved until the record holds it) */
    double *freq_hz;        /* n_freq */
    double *sv;             /* n_sv * n_freq, s_j at sv + j * n_freq */
    vb_stab_diagram stab;   /* SSI-cov; n_orders 0 otherwise */
} vb_oma_result;

/* VB_EINVAL: bad options, fewer than 2 channels, a band with no line, nfft
 * longer than the record; VB_ENOCONV: no peak / no stable pole; VB_ENOMEM. */
int vb_oma_identify(const vb_signal *sig, const vb_oma_opts *opts, vb_oma_result *out,
                    vb_error *err);
void vb_oma_result_free(vb_oma_result *res);

/* The auto-MAC of the identified shapes: mac[i * n_modes + j] = MAC(mode i,
 * mode j) into the caller's n_modes x n_modes array. */
void vb_oma_auto_mac(const vb_oma_result *res, double *mac);

const char *vb_oma_method_name(vb_oma_method m);
int vb_oma_method_parse(const char *s, vb_oma_method *m, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
