/*
 * vibra/response/frf_sparse.h: frequency response of a large sparse model.
 *
 * For a vb_sparse_system (every DOF kept, massless ones included) the dynamic
 * stiffness Z(ω) = K(1 + iη) + iωC − ω²M (η: the model's hysteretic loss
 * factor) is a complex symmetric sparse matrix. For each frequency and each
 * input u_i the direct method solves Z(ω) X_i = u_i by a complex sparse LU
 * (UMFPACK's long-index complex interface: one symbolic analysis of the
 * pattern of K + M + C for the whole run, one numeric factorisation per
 * frequency) and reads the outputs H_oi = a0 + g(ω) w_oᵀ X_i off X_i, so the
 * n×n receptance matrix is never formed. The quantities are those of
 * vibra/response/frf.h:
 *
 *   receptance        u = e_in, w = e_out, g = 1
 *   mobility          g = iω;  accelerance g = −ω²
 *   transmissibility  u = M r, w = e_out, H = r_out + ω² w ᵀZ⁻¹u   (input ignored)
 *   relative-transmissibility   H = ω² e_outᵀ Z⁻¹ M r              (input ignored)
 *   force-transmissibility      H = 1 + ω² rᵀM Z⁻¹ e_in           (output ignored)
 *
 * Massless DOFs (empty rows of M) stay in the equations, so a singular M is
 * handled exactly, without condensation. A direct solve at ω = 0 on a model
 * with a rigid-body mode is singular (VB_ESINGULAR saying so; Z(0) counts as
 * singular when UMFPACK's reciprocal pivot ratio is below 1e-12, since
 * rounding leaves a tiny pivot), as is an undamped model exactly at a
 * resonance.
 *
 * Frequencies are independent: with threads > 1 they are shared among OpenMP
 * threads (one numeric factorisation per thread at a time, the symbolic one
 * shared); each frequency is computed by the same operations whatever the
 * thread count, so the results do not depend on it. Memory: the pattern of
 * K + M + C (complex values) and one LU factor per thread; the LU storage of
 * one frequency is reused by the next (SuiteSparse's allocation functions
 * are hooked, once per process, to keep large freed blocks while a run is
 * under way; nothing is kept after it). While a run uses more than one
 * thread, OpenBLAS runs single-threaded (its thread count is restored after).
 *
 * Modal damping ratios (sys->zeta_modal) are not a sparse C: the direct
 * method refuses a system that has them (VB_EUNSUPPORTED).
 *
 * The caller owns every array it passes; nothing is kept after the call.
 *
 * Validated (tests/response/test_frf_sparse.c) against the dense FRF of
 * vibra/response/frf.h on the example models (relative 1e-10), reciprocity
 * H_ij = H_ji, the closed form of a two-mass chain with a massless spring
 * node, and thread-count independence (bit for bit).
 */
#ifndef VIBRA_FRF_SPARSE_H
#define VIBRA_FRF_SPARSE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/base/progress.h"
#include "vibra/model/system.h"
#include "vibra/response/frf.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_frf_sparse_opts {
    vb_frf_quantity quantity; /* default receptance */
    int threads;              /* OpenMP threads over frequencies; 0 (default): as many as
                                 OpenMP offers, 1: serial */
    vb_progress progress;     /* reports frequencies done of the total; default none */
} vb_frf_sparse_opts;

vb_frf_sparse_opts vb_frf_sparse_opts_default(void);

/* H at n_freq frequencies (Hz, >= 0, finite) for every pair of the n_in
 * inputs and n_out outputs (model DOF indices, as sys->dof names them):
 * pair p = o + n_out·i is at re[p·n_freq + k], im[p·n_freq + k] (n_freq ×
 * n_in·n_out entries each). The base transmissibilities take n_in = 1 and
 * ignore input[0]; force-transmissibility takes n_out = 1 and ignores
 * output[0], and needs translational inputs.
 * Errors: VB_EINVAL for a bad DOF (out of range, or removed by a rigid gear
 * mesh), a bad frequency or count; VB_EUNSUPPORTED for modal damping ratios;
 * VB_ESINGULAR when Z(ω) is singular (naming the frequency; at 0 Hz a
 * rigid-body mode); VB_ENOMEM; VB_ELAPACK for another UMFPACK failure. */
int vb_frf_sparse_eval(const vb_sparse_system *sys, size_t n_in, const long *input, size_t n_out,
                       const long *output, const vb_frf_sparse_opts *opts, size_t n_freq,
                       const double *freq_hz, double *re, double *im, vb_error *err);

/* The same H by modal superposition over the given modes (vb_modes_sparse_solve
 * of vibra/modal/modes_sparse.h, M-normalised), for large models where only
 * the lowest modes are wanted:
 *   H ≈ a0 + g(ω) [Σ_r (wᵀφ_r)(φ_rᵀu) / (λ_r(1+iη) − ω² + iω c_r) + R/(1+iη)],
 * c_r = φ_rᵀCφ_r (the diagonal of ΦᵀCΦ: exact for classical damping), or
 * 2ζ_r ω_r from sys->zeta_modal (one ratio for all modes, or one per mode);
 * with residual = 1 the residual flexibility of the truncated modes,
 * R = wᵀK⁻¹u − Σ_r (wᵀφ_r)(φ_rᵀu)/λ_r (one sparse Cholesky solve of K per
 * input), corrects their static part, which dominates below the truncated
 * modes. Errors as vb_frf_sparse_eval, and VB_EUNSUPPORTED for the residual
 * of a model whose K is singular (rigid-body modes), VB_EINVAL when modes
 * does not match sys. opts->threads is not used. */
typedef struct vb_modes_sparse vb_modes_sparse;
int vb_frf_sparse_modal_eval(const vb_sparse_system *sys, const vb_modes_sparse *modes,
                             int residual, size_t n_in, const long *input, size_t n_out,
                             const long *output, const vb_frf_sparse_opts *opts, size_t n_freq,
                             const double *freq_hz, double *re, double *im, vb_error *err);

/* The unit of |H| for one pair, as vb_frf.unit gives it ("m/N", "(m/s)/N",
 * "rad/(N*m)", "1", ...), into unit (size bytes). */
void vb_frf_sparse_unit(const vb_sparse_system *sys, vb_frf_quantity q, long input, long output,
                        char *unit, size_t size);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
