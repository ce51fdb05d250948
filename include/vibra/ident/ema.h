/*
 * vibra/ident/ema.h: experimental modal analysis: natural frequencies,
 * damping ratios and mode shapes identified from a measured FRF set
 * (frfset.h).
 *
 * The modal model fitted (receptance form, p = the set's kind power):
 *   H_or(w) = (i w)^p [ sum_m ( A_orm / (i w - s_m) + conj(A_orm) / (i w - conj s_m) )
 *                       + UR_or - LR_or / w^2 ]
 * with poles s_m = -zeta_m w_m + i w_m sqrt(1 - zeta_m^2), residues
 * A_orm = psi_om L_rm (shape psi over the responses, participation L over
 * the references), upper residual UR (modes above the band) and lower
 * residual LR (modes below it) per FRF.
 *
 * Methods (poles first, then shapes):
 *   VB_EMA_PEAK   peak picking of the sum of |H|^2 (frfset.h's power sum),
 *                 damping by the half-power points of that peak (linear
 *                 interpolation), shapes from the quadrature (imaginary part
 *                 for receptance) at the peak line: single-mode, no residuals.
 *   VB_EMA_CIRCLE circle fit per mode and FRF (Kennedy-Pancu): the mobility
 *                 near the peak is a circle in the Nyquist plane; frequency
 *                 where the angular spacing is largest, damping from the
 *                 angles of points either side, modal constant from the
 *                 diameter (Ewins, Modal Testing, 2000, sec. 4.3).
 *   VB_EMA_LSCE   least-squares complex exponential on the impulse responses
 *                 (inverse FFT of the band's FRFs), all FRFs at once
 *                 (Brown, Allemang et al. 1979).
 *   VB_EMA_LSCF   least-squares complex frequency, poly-reference in the
 *                 PolyMAX style: a right matrix-fraction model in the z-domain,
 *                 normal equations reduced to the denominator, poles and
 *                 participation factors from its companion matrix
 *                 (Guillaume et al. 2003; Peeters et al. 2004).
 * LSCE and LSCF run at model orders order_min..order_max (step order_step),
 * build a stabilisation diagram (stab.h) and select the stable poles by
 * stab.h's rule. With every method the shapes, the residues and the
 * residuals come from one least-squares frequency-domain fit (LSFD) of the
 * model above on the band, with the poles held fixed (for peak and circle
 * only when opts.lsfd is set).
 */
#ifndef VIBRA_EMA_H
#define VIBRA_EMA_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/ident/frfset.h"
#include "vibra/ident/stab.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_ema_method { VB_EMA_PEAK, VB_EMA_CIRCLE, VB_EMA_LSCE, VB_EMA_LSCF } vb_ema_method;

typedef struct vb_ema_opts {
    vb_ema_method method;       /* VB_EMA_LSCF */
    double band_lo_hz, band_hi_hz; /* 0, 0: the whole set */
    size_t order_min, order_max, order_step; /* 2, 40, 2 (LSCE, LSCF) */
    vb_stab_tol tol;            /* vb_stab_tol_default() */
    size_t n_modes_max;         /* peak, circle: at most this many peaks; 0 = all; 0 */
    double peak_prominence;     /* peak, circle: a peak stands this factor above the
                                   smaller of its neighbouring minima; 2 */
    int residuals;              /* fit upper and lower residuals; 1 */
    int lsfd;                   /* peak, circle: refine shapes by LSFD; 0 */
} vb_ema_opts;

vb_ema_opts vb_ema_opts_default(void);

typedef struct vb_ema_mode {
    double freq_hz;      /* undamped natural frequency |s|/2pi */
    double zeta;         /* -Re s / |s| */
    double s_re, s_im;   /* the pole, rad/s, s_im > 0 */
    double *shape_re, *shape_im; /* n_out, normalised by vb_shape_normalise */
    double *resid_re, *resid_im; /* n_out * n_ref residues A_orm at [r * n_out + o] */
    double mpc, mpd_deg; /* mac.h */
    size_t stab_index;   /* index of the selected pole in the diagram; (size_t)-1 none */
} vb_ema_mode;

typedef struct vb_ema_result {
    vb_ema_method method;
    size_t n_out, n_ref;
    size_t k_lo, k_hi;    /* the band's lines in the set */
    size_t n_modes;
    vb_ema_mode *mode;    /* in increasing frequency */
    vb_stab_diagram stab; /* n_orders 0 for peak and circle */
    double *ur_re, *ur_im, *lr_re, *lr_im; /* n_out * n_ref each, or NULL without residuals */
    double *fit_error;    /* n_out * n_ref: ||H_synth - H|| / ||H|| over the band */
} vb_ema_result;

/* Identify. VB_EINVAL: bad options, band with no data (frfset.h), too few lines
 * for the order (message gives both), set failing vb_frfset_check.
 * VB_ENOCONV when no pole is stable (message: orders tried); VB_ENOMEM. */
int vb_ema_identify(const vb_frfset *set, const vb_ema_opts *opts, vb_ema_result *out,
                    vb_error *err);

/* The FRFs of the identified model (modes and residuals) on the set's grid at
 * lines [k_lo, k_hi): re, im each n_ref * n_out * (k_hi - k_lo), same layout
 * as the set. VB_EINVAL when res does not fit set. */
int vb_ema_synthesise(const vb_frfset *set, const vb_ema_result *res, double *re, double *im,
                      vb_error *err);

void vb_ema_result_free(vb_ema_result *res);

/* "peak", "circle", "lsce", "lscf" and back; parse: VB_EINVAL listing them. */
const char *vb_ema_method_name(vb_ema_method m);
int vb_ema_method_parse(const char *s, vb_ema_method *m, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
