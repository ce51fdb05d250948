/*
 * assemble.c: vb_model -> vb_system (dense column-major M, C, K).
 *
 * Steps: validate; stamp each element into full-size K and C (a two-node
 * element of value v adds [v -v; -v v], to ground adds v on the diagonal;
 * flexible gear meshes and stiffness blocks add their matrices); fold the DOFs
 * driven by rigid gear meshes onto their roots (K <- G' K G, masses
 * sum ratio² m); then
 * condense massless DOFs statically (Guyan) with T = [I; R], R = -K_mm^-1 K_mr;
 * then add the damping model (Rayleigh on the condensed M, K, or modal ratios
 * from the undamped modes). A model's whole matrices (K, M, C read from
 * Matrix Market files) are stamped with the elements, M as a full matrix.
 * Before anything n×n is allocated the size is checked against
 * VB_DENSE_MAX_DOFS and the memory available (the estimate goes into the
 * message). Reference: R. J. Guyan, "Reduction of stiffness
 * and mass matrices", AIAA J. 3(2), 1965.
 */
#include <cblas.h>
#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/util_internal.h"
#include "model/damping_impl.h"
#include "model/gear_impl.h"
#include "vibra/model/system.h"
#include "vibra/base/alloc.h"

/* Largest model (DOFs) the dense path assembles: beyond it n×n storage and
 * O(n³) dense solvers are the wrong tools, whatever the memory. */
#define VB_DENSE_MAX_DOFS 20000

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

/* Retained-DOF bookkeeping: sys->dof, sys->kind, sys->r, sys->massless and
 * sys->geared. mass[d] is the mass a DOF carries with the gears folded in. */
static int split_dofs(const vb_model *model, const vb_gear_map *map, const double *mass,
                      vb_system *sys)
{
    size_t nr = 0, nm = 0, ng = 0;
    for (size_t d = 0; d < model->n_dofs; d++) {
        if (map && map->root[d] != (long)d) {
            sys->geared[ng] = d;
            sys->gear_root[ng] = (size_t)map->root[d];
            sys->gear_ratio[ng++] = map->ratio[d];
        } else if (mass[d] > 0) {
            sys->dof[nr++] = d;
        } else {
            sys->massless[nm++] = d;
        }
    }
    sys->n = nr;
    sys->n_massless = nm;
    sys->n_geared = ng;
    for (size_t i = 0; i < nr; i++) {
        sys->kind[i] = model->dofs[sys->dof[i]].kind;
        sys->r[i] = sys->kind[i] == VB_DOF_TRANSLATION ? 1.0 : 0.0;
    }
    return nr > 0 ? VB_OK : VB_EMODEL;
}

/* Masses with the rigid gears folded in: a root carries Σ ratio² J of its train. */
static double *folded_masses(const vb_model *model, const vb_gear_map *map)
{
    double *mass = vb_util_zeros(model->n_dofs);
    if (!mass) return NULL;
    for (size_t d = 0; d < model->n_dofs; d++) {
        size_t at = map ? (size_t)map->root[d] : d;
        double rho = map ? map->ratio[d] : 1.0;
        mass[at] += rho * rho * model->dofs[d].mass;
    }
    return mass;
}

/* A <- G' A G in model space (nf×nf): rows and columns of geared DOFs are
 * folded onto their roots and left zero. work is nf×nf. */
static void fold_gears(const vb_gear_map *map, double *A, double *work)
{
    size_t nf = map->n;
    memcpy(work, A, nf * nf * sizeof *A);
    memset(A, 0, nf * nf * sizeof *A);
    for (size_t j = 0; j < nf; j++)
        for (size_t i = 0; i < nf; i++)
            VB_AT(A, nf, map->root[i], map->root[j]) +=
                map->ratio[i] * map->ratio[j] * VB_AT(work, nf, i, j);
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

/* A flexible mesh: k_m [r_a², s r_a r_b; s r_a r_b, r_b²] (vibra/model/model.h). */
static void stamp_mesh(double *K, size_t nf, const vb_gear *g)
{
    double s = g->internal ? -1.0 : 1.0, k = g->mesh_stiffness;
    VB_AT(K, nf, g->a, g->a) += k * g->radius_a * g->radius_a;
    VB_AT(K, nf, g->b, g->b) += k * g->radius_b * g->radius_b;
    VB_AT(K, nf, g->a, g->b) += s * k * g->radius_a * g->radius_b;
    VB_AT(K, nf, g->b, g->a) += s * k * g->radius_a * g->radius_b;
}

static void stamp_block(double *K, size_t nf, const vb_stiffness_block *b)
{
    for (size_t j = 0; j < b->n; j++)
        for (size_t i = 0; i < b->n; i++)
            VB_AT(K, nf, b->dofs[i], b->dofs[j]) += VB_AT(b->K, b->n, i, j);
}

/* A += S for a symmetric CSC S (upper triangle stored) over the model's DOFs. */
static void stamp_csc(double *A, size_t nf, const vb_csc *S)
{
    for (size_t j = 0; S && j < S->n_cols; j++)
        for (int64_t k = S->colptr[j]; k < S->colptr[j + 1]; k++) {
            size_t i = (size_t)S->rowind[k];
            VB_AT(A, nf, i, j) += S->values[k];
            if (i != j) VB_AT(A, nf, j, i) += S->values[k];
        }
}

/* The model's whole K and C (vibra/model/model.h), if it has them. */
static void stamp_matrices(const vb_model *model, double *Kf, double *Cf, int *has_damping)
{
    const vb_model_matrices *mx = model->matrices;
    if (!mx) return;
    stamp_csc(Kf, model->n_dofs, mx->K);
    stamp_csc(Cf, model->n_dofs, mx->C);
    for (size_t k = 0; mx->C && k < mx->C->nnz; k++)
        if (mx->C->values[k] != 0) *has_damping = 1;
}

/* Stamp elements, flexible meshes and blocks into full K and C; sets
 * has_damping for any damper > 0. */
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
    for (size_t i = 0; i < model->n_gears; i++)
        if (model->gears[i].mesh_stiffness > 0) stamp_mesh(Kf, nf, &model->gears[i]);
    for (size_t i = 0; i < model->n_blocks; i++)
        stamp_block(Kf, nf, &model->blocks[i]);
    stamp_matrices(model, Kf, Cf, has_damping);
}

/* bytes as "240 GB" (powers of 1000, three significant digits). */
static void format_bytes(double bytes, char *buf, size_t n)
{
    static const char *const unit[] = {"B", "kB", "MB", "GB", "TB", "PB"};
    int u = 0;
    while (bytes >= 1000 && u < 5)
        bytes /= 1000, u++;
    snprintf(buf, n, "%.3g %s", bytes, unit[u]);
}

/* The dense path holds n×n matrices: refuse a model above VB_DENSE_MAX_DOFS
 * (VB_ERANGE) or one whose matrices exceed the memory available (VB_ENOMEM),
 * with the estimate, before anything of that size is allocated. copies is
 * the number of n×n arrays assembly holds at once. */
static int check_dense_size(const vb_model *model, int copies, vb_error *err)
{
    double n = (double)model->n_dofs, need = copies * n * n * 8.0, have = (double)vb_memory_available_bytes();
    char b_need[32], b_have[32], why[256];
    format_bytes(need, b_need, sizeof b_need);
    format_bytes(have, b_have, sizeof b_have);
    snprintf(why, sizeof why,
             "the dense model needs %d × n² × 8 B = %s for n = %zu DOFs; the machine has %s "
             "available",
             copies, b_need, model->n_dofs, b_have);
    int status = VB_OK;
    if (model->n_dofs > VB_DENSE_MAX_DOFS)
        status = vb_error_set(err, VB_ERANGE,
                              "%s, and dense solvers take at most %d DOFs; use a command with a "
                              "sparse path (docs/large-models.md): modes --modes N, frf, simulate",
                              why, VB_DENSE_MAX_DOFS);
    else if (have > 0 && need > have)
        status = vb_error_set(err, VB_ENOMEM,
                              "%s; use a command with a sparse path (docs/large-models.md): "
                              "modes --modes N, frf, simulate",
                              why);
    if (status)
        vb_error_locate(err, model->source, model->matrices ? model->matrices->line : 0, 0, NULL);
    return status;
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
    sys->geared = vb_calloc(nf, sizeof *sys->geared);
    sys->gear_root = vb_calloc(nf, sizeof *sys->gear_root);
    sys->gear_ratio = vb_util_zeros(nf);
    return sys->dof && sys->kind && sys->r && sys->M && sys->C && sys->K && sys->massless &&
                   sys->geared && sys->gear_root && sys->gear_ratio
               ? VB_OK
               : VB_ENOMEM;
}

/* Condensed K = Tᵀ K_f T and C = Tᵀ C_f T with T = [I; R] in model order, and
 * M = Tᵀ M_f T for a full M_f (whole matrices; its massless rows are empty,
 * so this is M_f on the retained DOFs), else the diagonal M of the retained
 * DOFs' masses. */
static int condense(const double *mass, vb_system *sys, const double *Kf, const double *Cf,
                    const double *Mf, vb_error *err)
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
    if (Mf)
        congruence(Mf, T, nf, nr, work, sys->M);
    else
        for (size_t i = 0; i < nr; i++)
            VB_AT(sys->M, nr, i, i) = mass[sys->dof[i]];
    free(T);
    free(work);
    return VB_OK;
}

/* Full K and C with the gears folded, the Guyan recovery and the condensed
 * system (the path for models with massless or geared DOFs). */
static int assemble_reduced(const vb_model *model, const vb_gear_map *map, const double *mass,
                            vb_system *sys, vb_error *err)
{
    size_t nf = model->n_dofs;
    double *Kf = vb_util_zeros(nf * nf), *Cf = vb_util_zeros(nf * nf);
    double *work = map ? vb_util_zeros(nf * nf) : NULL;
    double *Mf = model->matrices ? vb_util_zeros(nf * nf) : NULL;
    int status = VB_OK;
    if (!Kf || !Cf || (map && !work) || (model->matrices && !Mf)) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory assembling %zu DOFs", nf);
        goto done;
    }
    stamp_elements(model, Kf, Cf, &sys->has_damping);
    if (Mf) stamp_csc(Mf, nf, model->matrices->M);
    if (map) {
        fold_gears(map, Kf, work);
        fold_gears(map, Cf, work);
        if (Mf) fold_gears(map, Mf, work);
    }
    if (sys->n_massless > 0 && (status = guyan_recovery(model, sys, Kf, err))) goto done;
    status = condense(mass, sys, Kf, Cf, Mf, err);
done:
    free(Kf);
    free(Cf);
    free(Mf);
    free(work);
    return status;
}

int vb_model_assemble(vb_model *model, vb_system *sys, vb_error *err)
{
    if (!sys) return vb_error_set(err, VB_EINVAL, "sys is NULL");
    memset(sys, 0, sizeof *sys);
    int status = vb_model_validate(model, err);
    if (status) return status;
    size_t nf = model->n_dofs;
    vb_gear_map map = {0};
    double *mass = NULL;
    if (model->n_gears && (status = vb_gear_map_build(model, &map, err))) return status;
    const vb_gear_map *gm = map.n_geared ? &map : NULL;
    int reduced = gm != NULL;
    for (size_t d = 0; d < nf && !reduced; d++)
        reduced = !(model->dofs[d].mass > 0);
    /* the system's M, C, K, plus K_f, C_f (and M_f, the gears' work) when reduced */
    int copies = 3 + (reduced ? 2 + (gm != NULL) + (model->matrices != NULL) : 0);
    if ((status = check_dense_size(model, copies, err))) {
        vb_gear_map_free(&map);
        return status;
    }
    if (alloc_system(sys, nf) || !(mass = folded_masses(model, gm))) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory assembling %zu DOFs", nf);
        goto done;
    }
    if (split_dofs(model, gm, mass, sys)) {
        status = vb_error_set(err, VB_EMODEL, "no DOF has a mass or inertia");
        vb_error_locate(err, model->source, 0, 0, NULL);
        goto done;
    }
    if (sys->n_massless == 0 && sys->n_geared == 0) {
        /* Nothing to condense: the retained order is the model order, stamp in place. */
        stamp_elements(model, sys->K, sys->C, &sys->has_damping);
        if (model->matrices)
            stamp_csc(sys->M, nf, model->matrices->M); /* the DOFs' masses are its diagonal */
        else
            for (size_t i = 0; i < nf; i++)
                VB_AT(sys->M, nf, i, i) = model->dofs[i].mass;
    } else if ((status = assemble_reduced(model, gm, mass, sys, err))) {
        goto done;
    }
    status = vb_damping_apply(model, sys, err);
    sys->loss_factor = model->damping.loss_factor;
done:
    free(mass);
    vb_gear_map_free(&map);
    if (status) vb_system_free(sys);
    return status;
}
