/*
 * assemble.c: vb_model -> vb_system (dense column-major M, C, K).
 *
 * Steps: validate; stamp each element into full-size K and C (a two-node
 * element of value v adds [v -v; -v v], to ground adds v on the diagonal);
 * condense massless DOFs statically (Guyan) with T = [I; -K_mm^-1 K_mr];
 * then add the damping model (Rayleigh on the condensed M, K, or modal ratios
 * from the undamped modes). Reference: R. J. Guyan, "Reduction of stiffness
 * and mass matrices", AIAA J. 3(2), 1965.
 */
#include <cblas.h>
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

#include "modal_impl.h"
#include "util_impl.h"
#include "vibra/model.h"

void vb_system_free(vb_system *sys)
{
    if (!sys) return;
    free(sys->dof);
    free(sys->kind);
    free(sys->M);
    free(sys->C);
    free(sys->K);
    free(sys->T);
    free(sys->r);
    memset(sys, 0, sizeof *sys);
}

double vb_system_total_mass(const vb_system *sys)
{
    double total = 0;
    for (size_t i = 0; i < sys->n; i++) total += sys->r[i] * VB_AT(sys->M, sys->n, i, i) * sys->r[i];
    return total;
}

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

/* Retained-DOF bookkeeping: sys->dof, sys->kind, sys->r and the massless list. */
static int split_dofs(const vb_model *model, vb_system *sys, size_t *massless, size_t *n_massless)
{
    size_t nr = 0, nm = 0;
    for (size_t d = 0; d < model->n_dofs; d++) {
        if (model->dofs[d].mass > 0) sys->dof[nr++] = d;
        else massless[nm++] = d;
    }
    sys->n = nr;
    *n_massless = nm;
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

/* Build T (nf×nr): identity on retained rows, -K_mm^-1 K_mr on massless rows. */
static int guyan_transform(const vb_model *model, vb_system *sys, const double *Kf,
                           const size_t *massless, size_t nm, vb_error *err)
{
    size_t nf = sys->n_full, nr = sys->n;
    for (size_t j = 0; j < nr; j++) VB_AT(sys->T, nf, sys->dof[j], j) = 1.0;
    if (nm == 0) return VB_OK;
    double *Kmm = vb_util_zeros(nm * nm), *X = vb_util_zeros(nm * nr);
    int status = VB_OK;
    if (!Kmm || !X) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory condensing massless DOFs");
        goto done;
    }
    for (size_t j = 0; j < nm; j++)
        for (size_t i = 0; i < nm; i++) VB_AT(Kmm, nm, i, j) = VB_AT(Kf, nf, massless[i], massless[j]);
    for (size_t j = 0; j < nr; j++)
        for (size_t i = 0; i < nm; i++) VB_AT(X, nm, i, j) = VB_AT(Kf, nf, massless[i], sys->dof[j]);
    lapack_int info = LAPACKE_dposv(LAPACK_COL_MAJOR, 'L', (lapack_int)nm, (lapack_int)nr, Kmm,
                                    (lapack_int)nm, X, (lapack_int)nm);
    if (info != 0) {
        const char *name = info > 0 ? model->dofs[massless[info - 1]].name : "?";
        status = vb_error_set(err, VB_ESINGULAR,
                              "massless DOFs cannot be condensed: the stiffness at massless "
                              "DOF '%s' is singular (no spring path to a mass or ground; "
                              "LAPACK dposv info %d)",
                              name, (int)info);
        vb_error_locate(err, model->source, 0, 0, NULL);
        goto done;
    }
    for (size_t j = 0; j < nr; j++)
        for (size_t i = 0; i < nm; i++) VB_AT(sys->T, nf, massless[i], j) = -VB_AT(X, nm, i, j);
done:
    free(Kmm);
    free(X);
    return status;
}

/* Stamp elements into full K and C; sets has_damping for any damper > 0. */
static void stamp_elements(const vb_model *model, double *Kf, double *Cf, int *has_damping)
{
    size_t nf = model->n_dofs;
    for (size_t i = 0; i < model->n_elements; i++) {
        const vb_element *e = &model->elements[i];
        if (e->kind == VB_ELEMENT_SPRING) stamp(Kf, nf, e->a, e->b, e->value);
        else {
            stamp(Cf, nf, e->a, e->b, e->value);
            if (e->value > 0) *has_damping = 1;
        }
    }
}

static int alloc_system(vb_system *sys, size_t nf)
{
    sys->n_full = nf;
    sys->dof = calloc(nf, sizeof *sys->dof);
    sys->kind = calloc(nf, sizeof *sys->kind);
    sys->r = vb_util_zeros(nf);
    sys->M = vb_util_zeros(nf * nf);
    sys->C = vb_util_zeros(nf * nf);
    sys->K = vb_util_zeros(nf * nf);
    sys->T = vb_util_zeros(nf * nf);
    return sys->dof && sys->kind && sys->r && sys->M && sys->C && sys->K && sys->T ? VB_OK
                                                                                 : VB_ENOMEM;
}

/* Condensed M, K, C of sys from full Kf, Cf and the transformation T. */
static void condense(const vb_model *model, vb_system *sys, const double *Kf, const double *Cf,
                     double *work)
{
    size_t nf = sys->n_full, nr = sys->n;
    congruence(Kf, sys->T, nf, nr, work, sys->K);
    congruence(Cf, sys->T, nf, nr, work, sys->C);
    memset(sys->M, 0, nr * nr * sizeof(double));
    for (size_t i = 0; i < nr; i++) VB_AT(sys->M, nr, i, i) = model->dofs[sys->dof[i]].mass;
}

static int add_damping_model(const vb_model *model, vb_system *sys, vb_error *err)
{
    const vb_damping *dm = &model->damping;
    size_t n = sys->n;
    if (dm->kind == VB_DAMPING_RAYLEIGH) {
        for (size_t k = 0; k < n * n; k++) sys->C[k] += dm->alpha * sys->M[k] + dm->beta * sys->K[k];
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
        int status = vb_modal_damping_matrix(sys, dm->zeta, dm->n_zeta, err);
        if (status) return status;
        sys->has_damping = 1;
        sys->damping_model_modal = 1;
    }
    return VB_OK;
}

int vb_model_assemble(vb_model *model, vb_system *sys, vb_error *err)
{
    if (!sys) return vb_error_set(err, VB_EINVAL, "sys is NULL");
    memset(sys, 0, sizeof *sys);
    int status = vb_model_validate(model, err);
    if (status) return status;
    size_t nf = model->n_dofs, nm = 0;
    double *Kf = vb_util_zeros(nf * nf), *Cf = vb_util_zeros(nf * nf), *work = NULL;
    size_t *massless = calloc(nf, sizeof *massless);
    if (!Kf || !Cf || !massless || alloc_system(sys, nf)) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory assembling %zu DOFs", nf);
        goto done;
    }
    if (split_dofs(model, sys, massless, &nm)) {
        status = vb_error_set(err, VB_EMODEL, "no DOF has a mass or inertia");
        vb_error_locate(err, model->source, 0, 0, NULL);
        goto done;
    }
    stamp_elements(model, Kf, Cf, &sys->has_damping);
    if ((status = guyan_transform(model, sys, Kf, massless, nm, err))) goto done;
    if (nm == 0) {
        /* No condensation: T is the identity, copy instead of multiplying. */
        memcpy(sys->K, Kf, nf * nf * sizeof(double));
        memcpy(sys->C, Cf, nf * nf * sizeof(double));
        memset(sys->M, 0, nf * nf * sizeof(double));
        for (size_t i = 0; i < nf; i++) VB_AT(sys->M, nf, i, i) = model->dofs[sys->dof[i]].mass;
    } else {
        if (!(work = vb_util_zeros(nf * sys->n))) {
            status = vb_error_set(err, VB_ENOMEM, "out of memory");
            goto done;
        }
        condense(model, sys, Kf, Cf, work);
    }
    status = add_damping_model(model, sys, err);
done:
    free(Kf);
    free(Cf);
    free(work);
    free(massless);
    if (status) vb_system_free(sys);
    return status;
}
