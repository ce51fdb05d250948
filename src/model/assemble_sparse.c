/*
 * assemble_sparse.c: vb_model -> vb_sparse_system (symmetric CSC M, C, K).
 *
 * The same stamps as the dense assembly (assemble.c) written as triplets
 * (row, col, value) of the upper triangle instead of into n×n arrays, then
 * summed into CSC by vb_csc_from_triplets: a two-node element of value v adds
 * v at (a, a) and (b, b) and −v at (min(a,b), max(a,b)); a flexible gear mesh
 * k_m [r_a², s r_a r_b; s r_a r_b, r_b²]; a stiffness block its upper
 * triangle; the model's whole matrices (vb_model_matrices) their stored
 * entries. M is the diagonal of the DOF masses, or the given whole M when the
 * model has one (the DOF masses are then its diagonal, so they are not added
 * twice). Rayleigh damping adds α·M and β·K to C's triplets. Nothing is
 * condensed: a massless DOF keeps its row, with an empty row in M. Memory
 * O(number of triplets), never n². Rigid gear meshes are constraints that
 * would need a transformation of the whole system: VB_EUNSUPPORTED here.
 * Validated in tests/model/test_assemble_sparse.c entry by entry against
 * vb_model_assemble on the example models.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/alloc.h"
#include "vibra/model/system.h"

/* A growable triplet list. */
typedef struct trip {
    size_t n, cap;
    int64_t *r, *c;
    double *v;
} trip;

static int trip_reserve(trip *t, size_t extra)
{
    if (t->n + extra <= t->cap) return VB_OK;
    size_t cap = t->cap ? t->cap : 64;
    while (cap < t->n + extra)
        cap *= 2;
    int64_t *r = vb_realloc_array(t->r, cap, sizeof *r);
    if (!r) return VB_ENOMEM;
    t->r = r;
    int64_t *c = vb_realloc_array(t->c, cap, sizeof *c);
    if (!c) return VB_ENOMEM;
    t->c = c;
    double *v = vb_realloc_array(t->v, cap, sizeof *v);
    if (!v) return VB_ENOMEM;
    t->v = v;
    t->cap = cap;
    return VB_OK;
}

/* Append (i, j, v) in the upper triangle; space must be reserved. */
static void put(trip *t, long i, long j, double v)
{
    t->r[t->n] = i < j ? i : j;
    t->c[t->n] = i < j ? j : i;
    t->v[t->n++] = v;
}

static void trip_free(trip *t)
{
    free(t->r);
    free(t->c);
    free(t->v);
}

static int stamp_pair(trip *t, long a, long b, double v)
{
    if (trip_reserve(t, 3)) return VB_ENOMEM;
    if (a != VB_GROUND) put(t, a, a, v);
    if (b != VB_GROUND) put(t, b, b, v);
    if (a != VB_GROUND && b != VB_GROUND) put(t, a, b, -v);
    return VB_OK;
}

static int stamp_mesh(trip *t, const vb_gear *g)
{
    double s = g->internal ? -1.0 : 1.0, k = g->mesh_stiffness;
    if (trip_reserve(t, 3)) return VB_ENOMEM;
    put(t, g->a, g->a, k * g->radius_a * g->radius_a);
    put(t, g->b, g->b, k * g->radius_b * g->radius_b);
    put(t, g->a, g->b, s * k * g->radius_a * g->radius_b);
    return VB_OK;
}

static int stamp_block(trip *t, const vb_stiffness_block *b)
{
    if (trip_reserve(t, b->n * (b->n + 1) / 2)) return VB_ENOMEM;
    for (size_t j = 0; j < b->n; j++)
        for (size_t i = 0; i < b->n; i++) {
            long di = b->dofs[i], dj = b->dofs[j];
            if (di <= dj) put(t, di, dj, b->K[j * b->n + i]);
        }
    return VB_OK;
}

/* Append scale · (stored upper entries of a symmetric CSC). */
static int stamp_csc(trip *t, const vb_csc *a, double scale)
{
    if (!a) return VB_OK;
    if (trip_reserve(t, a->nnz)) return VB_ENOMEM;
    for (size_t j = 0; j < a->n_cols; j++)
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++)
            put(t, (long)a->rowind[p], (long)j, scale * a->values[p]);
    return VB_OK;
}

/* Triplets of the elements, meshes, blocks and whole matrices into K and C. */
static int stamp_all(const vb_model *model, trip *K, trip *C, int *has_damping)
{
    for (size_t i = 0; i < model->n_elements; i++) {
        const vb_element *e = &model->elements[i];
        int dash = e->kind == VB_ELEMENT_DAMPER;
        if (stamp_pair(dash ? C : K, e->a, e->b, e->value)) return VB_ENOMEM;
        if (dash && e->value > 0) *has_damping = 1;
    }
    for (size_t i = 0; i < model->n_gears; i++)
        if (stamp_mesh(K, &model->gears[i])) return VB_ENOMEM;
    for (size_t i = 0; i < model->n_blocks; i++)
        if (stamp_block(K, &model->blocks[i])) return VB_ENOMEM;
    const vb_model_matrices *mx = model->matrices;
    if (mx) {
        if (stamp_csc(K, mx->K, 1.0) || stamp_csc(C, mx->C, 1.0)) return VB_ENOMEM;
        if (mx->C) *has_damping = 1;
    }
    return VB_OK;
}

static int stamp_mass(const vb_model *model, trip *M)
{
    if (model->matrices && model->matrices->M) return stamp_csc(M, model->matrices->M, 1.0);
    if (trip_reserve(M, model->n_dofs)) return VB_ENOMEM;
    for (size_t d = 0; d < model->n_dofs; d++)
        if (model->dofs[d].mass != 0.0) put(M, (long)d, (long)d, model->dofs[d].mass);
    return VB_OK;
}

static int check_matrices(const vb_model *model, vb_error *err)
{
    const vb_model_matrices *mx = model->matrices;
    if (!mx) return VB_OK;
    const vb_csc *m[3] = {mx->K, mx->M, mx->C};
    const char *name[3] = {"K", "M", "C"};
    for (int k = 0; k < 3; k++) {
        if (!m[k]) continue;
        if (m[k]->n_rows != model->n_dofs || m[k]->n_cols != model->n_dofs || !m[k]->symmetric) {
            vb_error_set(err, VB_EMODEL, "matrix %s is %zu x %zu (%s) but the model has %zu DOFs",
                         name[k], m[k]->n_rows, m[k]->n_cols,
                         m[k]->symmetric ? "symmetric" : "general", model->n_dofs);
            vb_error_locate(err, model->source, mx->line, 0, "matrices");
            return VB_EMODEL;
        }
    }
    return VB_OK;
}

static int check_gears(const vb_model *model, vb_error *err)
{
    for (size_t i = 0; i < model->n_gears; i++) {
        if (model->gears[i].mesh_stiffness > 0) continue;
        vb_error_set(err, VB_EUNSUPPORTED,
                     "rigid gear mesh %zu: rigid meshes are not supported in sparse form "
                     "(give it a mesh stiffness, or use the dense path)",
                     i + 1);
        vb_error_locate(err, model->source, model->gears[i].line, 0, "gears");
        return VB_EUNSUPPORTED;
    }
    return VB_OK;
}

/* DOF bookkeeping: every DOF kept, in model order; massless = empty row of M. */
static int fill_dofs(const vb_model *model, vb_sparse_system *sys)
{
    size_t n = model->n_dofs;
    sys->n = sys->n_full = n;
    sys->dof = vb_calloc(n, sizeof *sys->dof);
    sys->kind = vb_calloc(n, sizeof *sys->kind);
    sys->r = vb_calloc(n, sizeof *sys->r);
    unsigned char *has_mass = vb_calloc(n, 1);
    if (!sys->dof || !sys->kind || !sys->r || !has_mass) {
        free(has_mass);
        return VB_ENOMEM;
    }
    const vb_csc *M = sys->M;
    for (size_t j = 0; j < n; j++)
        for (int64_t p = M->colptr[j]; p < M->colptr[j + 1]; p++)
            if (M->values[p] != 0.0) has_mass[j] = has_mass[M->rowind[p]] = 1;
    for (size_t i = 0; i < n; i++) {
        sys->dof[i] = i;
        sys->kind[i] = model->dofs[i].kind;
        sys->r[i] = sys->kind[i] == VB_DOF_TRANSLATION ? 1.0 : 0.0;
        if (!has_mass[i]) sys->n_massless++;
    }
    free(has_mass);
    return VB_OK;
}

static int to_csc(size_t n, trip *t, vb_csc **out, vb_error *err)
{
    return vb_csc_from_triplets(n, n, 1, t->n, t->r, t->c, t->v, out, err);
}

static int build(vb_model *model, vb_sparse_system *sys, trip *K, trip *C, trip *M, vb_error *err)
{
    size_t n = model->n_dofs;
    int st = stamp_all(model, K, C, &sys->has_damping);
    if (!st) st = stamp_mass(model, M);
    const vb_damping *dm = &model->damping;
    if (!st && dm->kind == VB_DAMPING_RAYLEIGH && (dm->alpha != 0.0 || dm->beta != 0.0)) {
        size_t nk = K->n;
        st = trip_reserve(C, M->n + nk);
        for (size_t k = 0; !st && k < M->n; k++)
            put(C, (long)M->r[k], (long)M->c[k], dm->alpha * M->v[k]);
        for (size_t k = 0; !st && k < nk; k++)
            put(C, (long)K->r[k], (long)K->c[k], dm->beta * K->v[k]);
        if (dm->alpha > 0 || dm->beta > 0) sys->has_damping = 1;
    }
    if (st) return vb_error_set(err, VB_ENOMEM, "out of memory assembling %zu DOFs", n);
    if ((st = to_csc(n, K, &sys->K, err)) || (st = to_csc(n, M, &sys->M, err))) return st;
    if (sys->has_damping && (st = to_csc(n, C, &sys->C, err))) return st;
    if (fill_dofs(model, sys)) return vb_error_set(err, VB_ENOMEM, "out of memory");
    if (sys->n_massless == n) {
        vb_error_set(err, VB_EMODEL, "no DOF has a mass or inertia");
        vb_error_locate(err, model->source, 0, 0, NULL);
        return VB_EMODEL;
    }
    if (dm->kind == VB_DAMPING_MODAL) {
        sys->n_zeta_modal = dm->n_zeta;
        sys->zeta_modal = dm->zeta;
    }
    sys->loss_factor = dm->loss_factor;
    return VB_OK;
}

int vb_model_assemble_sparse(vb_model *model, vb_sparse_system *sys, vb_error *err)
{
    if (!sys) return vb_error_set(err, VB_EINVAL, "sys is NULL");
    memset(sys, 0, sizeof *sys);
    int st = vb_model_validate(model, err);
    if (!st) st = check_matrices(model, err);
    if (!st) st = check_gears(model, err);
    if (st) return st;
    trip K = {0}, C = {0}, M = {0};
    st = build(model, sys, &K, &C, &M, err);
    trip_free(&K);
    trip_free(&C);
    trip_free(&M);
    if (st) vb_sparse_system_free(sys);
    return st;
}

void vb_sparse_system_free(vb_sparse_system *sys)
{
    if (!sys) return;
    vb_csc_free(sys->M);
    vb_csc_free(sys->K);
    vb_csc_free(sys->C);
    free(sys->dof);
    free(sys->kind);
    free(sys->r);
    memset(sys, 0, sizeof *sys);
}
