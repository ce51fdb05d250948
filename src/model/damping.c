/*
 * damping.c: the model's damping, added to the assembled C (damping_impl.h).
 *
 * Rayleigh: C += α M + β K on the condensed matrices. Modal ratios:
 * C += M Φ diag(2 ζ_j ω_j) Φᵀ M over the undamped elastic modes (Φ mass-
 * normalised, from the eigen kernel of base/eig_sym.c), which gives mode j
 * exactly the ratio ζ_j and leaves the modes uncoupled; rigid and unstable
 * modes get none.
 */
#include <cblas.h>
#include <stdlib.h>

#include "base/eig_sym_internal.h"
#include "base/util_internal.h"
#include "model/damping_impl.h"
#include "vibra/base/alloc.h"

/* C += M Φ diag(2 ζ_j ω_j) Φᵀ M, ζ_j = zeta[0] when n_zeta == 1, zeta[j] otherwise. */
static int modal_damping(vb_system *sys, const double *zeta, size_t n_zeta, vb_error *err)
{
    size_t n = sys->n;
    double *omega = vb_malloc(n * sizeof *omega), *phi = vb_malloc(n * n * sizeof *phi);
    double *B = vb_malloc(n * n * sizeof *B);
    int status = VB_OK;
    if (!omega || !phi || !B) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory");
        goto done;
    }
    status = vb_eig_sym_omega(n, sys->M, sys->K, VB_EIG_RIGID_RTOL, omega, phi, err);
    if (status) goto done;
    int N = (int)n;
    /* B = M Φ, then C += B diag(2 ζ ω) Bᵀ, one rank-1 update per elastic mode. */
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, sys->M, N, phi, N, 0.0,
                B, N);
    for (size_t j = 0; j < n; j++) {
        if (omega[j] == 0) continue;
        double d = 2.0 * zeta[n_zeta == 1 ? 0 : j] * omega[j];
        cblas_dger(CblasColMajor, N, N, d, &B[j * n], 1, &B[j * n], 1, sys->C, N);
    }
done:
    free(omega);
    free(phi);
    free(B);
    return status;
}

int vb_damping_apply(const vb_model *model, vb_system *sys, vb_error *err)
{
    const vb_damping *dm = &model->damping;
    size_t n = sys->n;
    if (dm->kind == VB_DAMPING_RAYLEIGH) {
        for (size_t k = 0; k < n * n; k++)
            sys->C[k] += dm->alpha * sys->M[k] + dm->beta * sys->K[k];
        if (dm->alpha > 0 || dm->beta > 0) sys->has_damping = 1;
    } else if (dm->kind == VB_DAMPING_MODAL) {
        if (dm->n_zeta != 1 && dm->n_zeta != n) {
            vb_error_set(err, VB_EMODEL,
                         "modal damping lists %zu ratios but the model has %zu modes "
                         "(give one value, or one per mode)",
                         dm->n_zeta, n);
            vb_error_locate(err, model->source, dm->line, 0, "damping.modal");
            return VB_EMODEL;
        }
        int status = modal_damping(sys, dm->zeta, dm->n_zeta, err);
        if (status) return status;
        sys->has_damping = 1;
        sys->damping_model_modal = 1;
    }
    return VB_OK;
}

