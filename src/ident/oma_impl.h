/*
 * oma_impl.h: the pieces of vb_oma_identify (oma.h), private to src/ident/.
 *
 * oma.c       vb_oma_identify: checks, method dispatch, shape normalisation,
 *             MPC/MPD, ordering by frequency; names; vb_oma_result_free.
 * oma_fdd.c   the Welch cross-spectral density matrix, its singular values
 *             per line, FDD peak picking and the EFDD bell.
 * oma_ssi.c   covariance-driven SSI per model order and its stabilisation
 *             diagram.
 *
 * Both back ends fill out->mode[0 .. out->n_modes) with freq_hz, zeta (NaN
 * when it does not exist), the raw complex shape and stab_index; oma.c then
 * normalises the shapes and computes MPC and MPD. Lines of the band are
 * [k_lo, k_hi] of the one-sided grid k fs / nfft.
 */
#ifndef VIBRA_OMA_IMPL_H
#define VIBRA_OMA_IMPL_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/ident/oma.h"
#include "vibra/signal/signal.h"

/* The upper band edge in use: band_hi_hz, or the Nyquist frequency when 0. */
double oma_band_hi(const vb_signal *sig, const vb_oma_opts *o);

/* Allocate out->mode (n modes, shapes of n_ch zeroed). VB_ENOMEM. */
int oma_modes_alloc(vb_oma_result *out, size_t n, size_t n_ch, vb_error *err);

int oma_fdd_run(const vb_signal *sig, const vb_oma_opts *o, vb_oma_result *out, vb_error *err);
/* The singular-value spectra alone (out->n_freq, n_sv, freq_hz, sv): the
 * backdrop of the SSI stabilisation diagram. */
int oma_fdd_spectra(const vb_signal *sig, const vb_oma_opts *o, vb_oma_result *out, vb_error *err);
int oma_ssi_run(const vb_signal *sig, const vb_oma_opts *o, vb_oma_result *out, vb_error *err);

/* The SSI-cov block rows for these options (the automatic rule of
 * oma_ssi.c when o->block_rows is 0). */
size_t oma_ssi_block_rows(const vb_signal *sig, const vb_oma_opts *o);

#endif
