/*
 * ema_impl.h: the pieces of vb_ema_identify (ema.h), private to src/ident/.
 *
 * ema.c           vb_ema_identify: band, method dispatch, stabilisation,
 *                 selection, LSFD, MPC/MPD; vb_ema_synthesise.
 * ema_peak.c      peak picking and the circle fit (single-mode methods).
 * ema_lsfd.c      shapes, residues and residuals by least squares with the
 *                 poles fixed.
 * ema_lsce.c      LSCE poles per model order.
 * ema_lscf.c      LSCF (poly-reference, PolyMAX style) poles per model order.
 */
#ifndef VIBRA_EMA_IMPL_H
#define VIBRA_EMA_IMPL_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/ident/ema.h"
#include "vibra/ident/frfset.h"

/* The poles one model order gives: n poles s = s_re + i s_im with s_im > 0
 * (conjugates dropped), and for poly-reference methods their participation
 * vectors (n_ref each, pole j at part_re + j * n_ref; NULL otherwise). Poles
 * with s_re >= 0 are kept (the diagram marks them unphysical). Memory from
 * vb_malloc; ema_order_poles_free releases it. */
typedef struct ema_order_poles {
    size_t n;
    double *s_re, *s_im;
    double *part_re, *part_im;
} ema_order_poles;

void ema_order_poles_free(ema_order_poles *p);

/* Parametric estimators: poles for each of the n_orders model orders
 * orders[i], on lines [k_lo, k_hi) of set, into per[i] (zeroed by the caller).
 * The model order is the denominator's polynomial order (each estimator's
 * file states how many poles an order gives). VB_EINVAL: too few lines or
 * too few FRF values for the order (message gives both). VB_ENOMEM. */
int ema_lscf_poles(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_orders,
                   const size_t *orders, ema_order_poles *per, vb_error *err);
int ema_lsce_poles(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_orders,
                   const size_t *orders, ema_order_poles *per, vb_error *err);

/* LSFD with the n_modes poles fixed (s_re, s_im): fills, for res->mode[m],
 * m < n_modes (already allocated with n_out, n_ref), resid_* and shape_*
 * (the dominant singular vector of the n_out x n_ref residue matrix, or the
 * residue column of the reference with the largest residue norm when n_ref
 * is 1), and res->ur_*, lr_* (when residuals), fit_error. */
int ema_lsfd(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_modes,
             const double *s_re, const double *s_im, int residuals, vb_ema_result *res,
             vb_error *err);

/* Peak picking and circle fit: fill res->n_modes, res->mode (freq_hz, zeta,
 * s, residues, shapes) directly. */
int ema_peak_pick(const vb_frfset *set, size_t k_lo, size_t k_hi, const vb_ema_opts *opts,
                  vb_ema_result *res, vb_error *err);
int ema_circle_fit(const vb_frfset *set, size_t k_lo, size_t k_hi, const vb_ema_opts *opts,
                   vb_ema_result *res, vb_error *err);

/* Helpers shared by ema.c, ema_peak.c and ema_lsfd.c. */
/* res->mode[0..n_modes) with shape and residue arrays (zeroed), stab_index
 * (size_t)-1; res->n_out, n_ref set before. VB_ENOMEM (res keeps what was
 * made, for vb_ema_result_free). */
int ema_modes_alloc(vb_ema_result *res, size_t n_modes, vb_error *err);
/* s = -zeta w + i w sqrt(1 - zeta^2), w = 2 pi freq_hz. */
void ema_pole_from_modal(double freq_hz, double zeta, double *s_re, double *s_im);
/* (i w)^p; the power p of the set's kind (unknown: 0, receptance). */
void ema_iw_power(double w, int p, double *re, double *im);
int ema_kind_power(const vb_frfset *set);
/* res->fit_error (allocated here) from vb_ema_synthesise over [k_lo, k_hi). */
int ema_fit_error(const vb_frfset *set, vb_ema_result *res, vb_error *err);
/* mode m's shape from its residues (ema_lsfd's rule above). */
int ema_shape_from_residues(vb_ema_result *res, size_t m, vb_error *err);
/* The dominant left singular vector of the n x nc complex matrix (column
 * major, column c at re + c * n) into u (LAPACK zgesvd). VB_ELAPACK. */
int ema_dominant_vector(size_t n, size_t nc, const double *re, const double *im, double *u_re,
                        double *u_im, vb_error *err);

#endif
