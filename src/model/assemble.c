/*
 * assemble.c: vb_model -> vb_system (dense column-major M, C, K).
 *
 * Steps: validate; stamp each element into full-size K and C (a two-node
 * element of value v adds [v -v; -v v], to ground adds v on the diagonal);
 * condense massless DOFs statically (Guyan) with T = [I; R], R = -K_mm^-1 K_mr;
 * then add the damping model (Rayleigh on the condensed M, K, or modal ratios
 * from the undamped modes). Reference: R. J. Guyan, "Reduction of stiffness
 * and mass matrices", AIAA J. 3(2), 1965.
 */
#include <cblas.h>
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "model/damping_impl.h"
#include "vibra/model/system.h"
#include "vibra/base/alloc.h"

/* Add element value v between full DOFs a and b (or ground) into matrix A (nf×nf). */
static void stamp(double *A, size_t nf, long a, long b, double v)
{
    if (a != VB_GROUND) VB_AT(A, nf, a, a) += v;
    if (b != VB_GROUND) VB_AT(A, nf, b, b) += v;
    if (a != VB_GROUND && b != VB_GROUND) {
        VB_AT(A, nf, a, b) -= v;
        VB_AT(A, nf, b, a) -= v;
    }
}

/* Retained-DOF bookkeeping: sys->dof, sys->kind, sys->r and sys->massless. */
static int split_dofs(const vb_model *model, vb_system *sys)
{
    size_t nr = 0, nm = 0;
    for (size_t d = 0; d < model->n_dofs; d++) {
        if (model->dofs[d].mass > 0)
            sys->dof[nr++] = d;
        else
            sys->massless[nm++] = d;
    }
    sys->n = nr;
    sys->n_massless = nm;
    for (size_t i = 0; i < nr; i++) {
        sys->kind[i] = model->dofs[sys->dof[i]].kind;
        sys->r[i] = sys->kind[i] == VB_DOF_TRANSLATION ? 1.0 : 0.0;
    }
    return nr > 0 ? VB_OK : VB_EMODEL;
}

/* out (nr×nr) = Tᵀ A T for full A (nf×nf) and T (nf×nr). work is nf×nr. */
static void congruence(const double *A, const double *T, size_t nf, size_t nr, double *work,
                       double *out)
{
    int f = (int)nf, r = (int)nr;
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, f, r, f, 1.0, A, f, T, f, 0.0, work, f);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, r, r, f, 1.0, T, f, work, f, 0.0, out, r);
}

/* R (nm×nr) = -K_mm^-1 K_mr by LU with partial pivoting (dgesv): K_mm is
 * positive definite when every massless node has a spring path to a mass or
 * ground and all springs are positive, but negative-stiffness springs may
 * make it indefinite. Singular K_mm is an error. */
static int guyan_recovery(const vb_model *model, vb_system *sys, const double *Kf, vb_error *err)
{
    size_t nf = sys->n_full, nr = sys->n, nm = sys->n_massless;
    const size_t *ms = sys->massless;
    double *Kmm = vb_util_zeros(nm * nm), *X = sys->R = vb_util_zeros(nm * nr);
    if (!Kmm || !X) {
        free(Kmm);
        return vb_error_set(err, VB_ENOMEM, "out of memory condensing massless DOFs");
    }
    for (size_t j = 0; j < nm; j++)
        for (size_t i = 0; i < nm; i++)
            VB_AT(Kmm, nm, i, j) = VB_AT(Kf, nf, ms[i], ms[j]);
    for (size_t j = 0; j < nr; j++)
        for (size_t i = 0; i < nm; i++)
            VB_AT(X, nm, i, j) = -VB_AT(Kf, nf, ms[i], sys->dof[j]);
    lapack_int *ipiv = vb_malloc(nm * sizeof *ipiv);
    if (!ipiv) {
        free(Kmm);
        return vb_error_set(err, VB_ENOMEM, "out of memory condensing massless DOFs");
    }
    lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)nm, (lapack_int)nr, Kmm,
                                    (lapack_int)nm, ipiv, X, (lapack_int)nm);
    free(Kmm);
    free(ipiv);
    if (info < 0) return vb_error_set(err, VB_EINVAL, "dgesv: argument %d is illegal", (int)-info);
    if (info == 0) return VB_OK;
    const char *name = model->dofs[ms[info - 1]].name;
    vb_error_set(err, VB_ESINGULAR,
                 "massless DOFs cannot be condensed: the stiffness at massless DOF '%s' is "
                 "singular (no spring path to a mass or ground; LAPACK dgesv info %d)",
                 name, (int)info);
    vb_error_locate(err, model->source, 0, 0, NULL);
    return VB_ESINGULAR;
}

/* Stamp elements into full K and C; sets has_damping for any damper > 0. */
static void stamp_elements(const vb_model *model, double *Kf, double *Cf, int *has_damping)
{
    size_t nf = model->n_dofs;
    for (size_t i = 0; i < model->n_elements; i++) {
        const vb_element *e = &model->elements[i];
        if (e->kind == VB_ELEMENT_SPRING)
            stamp(Kf, nf, e->a, e->b, e->value);
        else {
            stamp(Cf, nf, e->a, e->b, e->value);
            if (e->value > 0) *has_damping = 1;
        }
    }
}

static int alloc_system(vb_system *sys, size_t nf)
{
    sys->n_full = nf;
    sys->dof = vb_calloc(nf, sizeof *sys->dof);
    sys->kind = vb_calloc(nf, sizeof *sys->kind);
    sys->r = vb_util_zeros(nf);
    sys->M = vb_util_zeros(nf * nf);
    sys->C = vb_util_zeros(nf * nf);
    sys->K = vb_util_zeros(nf * nf);
    sys->massless = vb_calloc(nf, sizeof *sys->massless);
    return sys->dof && sys->kind && sys->r && sys->M && sys->C && sys->K && sys->massless
               ? VB_OK
               : VB_ENOMEM;
}

/* Condensed K = Tᵀ K_f T and C = Tᵀ C_f T with T = [I; R] in model order, and
 * the diagonal M of the retained DOFs. */
static int condense(const vb_model *model, vb_system *sys, const double *Kf, const double *Cf,
                    vb_error *err)
{
    size_t nf = sys->n_full, nr = sys->n;
    double *T = vb_util_zeros(nf * nr), *work = vb_util_zeros(nf * nr);
    if (!T || !work) {
        free(T);
        free(work);
        return vb_error_set(err, VB_ENOMEM, "out of memory condensing massless DOFs");
    }
    for (size_t j = 0; j < nr; j++) {
        VB_AT(T, nf, sys->dof[j], j) = 1.0;
        for (size_t i = 0; i < sys->n_massless; i++)
            VB_AT(T, nf, sys->massless[i], j) = VB_AT(sys->R, sys->n_massless, i, j);
    }
    congruence(Kf, T, nf, nr, work, sys->K);
    congruence(Cf, T, nf, nr, work, sys->C);
    memset(sys->M, 0, nr * nr * sizeof(double));
    for (size_t i = 0; i < nr; i++)
        VB_AT(sys->M, nr, i, i) = model->dofs[sys->dof[i]].mass;
    free(T);
    free(work);
    return VB_OK;
}

int vb_model_assemble(vb_model *model, vb_system *sys, vb_error *err)
{
    if (!sys) return vb_error_set(err, VB_EINVAL, "sys is NULL");
    memset(sys, 0, sizeof *sys);
    int status = vb_model_validate(model, err);
    if (status) return status;
    size_t nf = model->n_dofs;
    double *Kf = NULL, *Cf = NULL;
    if (alloc_system(sys, nf)) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory assembling %zu DOFs", nf);
        goto done;
    }
    if (split_dofs(model, sys)) {
        status = vb_error_set(err, VB_EMODEL, "no DOF has a mass or inertia");
        vb_error_locate(err, model->source, 0, 0, NULL);
        goto done;
    }
    if (sys->n_massless == 0) {
        /* Nothing to condense: the retained order is the model order, stamp in place. */
        stamp_elements(model, sys->K, sys->C, &sys->has_damping);
        for (size_t i = 0; i < nf; i++)
            VB_AT(sys->M, nf, i, i) = model->dofs[i].mass;
    } else {
        Kf = vb_util_zeros(nf * nf), Cf = vb_util_zeros(nf * nf);
        if (!Kf || !Cf) {
            status = vb_error_set(err, VB_ENOMEM, "out of memory assembling %zu DOFs", nf);
            goto done;
        }
        stamp_elements(model, Kf, Cf, &sys->has_damping);
        if ((status = guyan_recovery(model, sys, Kf, err)) ||
            (status = condense(model, sys, Kf, Cf, err)))
            goto done;
    }
    status = vb_damping_apply(model, sys, err);
    sys->loss_factor = model->damping.loss_factor;
done:
    free(Kf);
    free(Cf);
    if (status) vb_system_free(sys);
    return status;
}
