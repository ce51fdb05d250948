/*
 * model.c: building and checking lumped models (vb_model).
 *
 * Assembly into M, C, K lives in assemble.c; this file owns the model's
 * memory and the rules a model must obey before it can be assembled.
 */
#include "base/enum_internal.h"
#include "vibra/model/model.h"
#include "vibra/base/alloc.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "model/gear_impl.h"
#include "model/dof_hash_internal.h"

/* DOF names by open addressing with linear probing: slot[h] holds a DOF
 * index + 1 (0: empty); the table is a power of two at most half full, and
 * doubles (rehashing every name) when a DOF would fill it past that. Lookups
 * and inserts cost O(1) on average, so reading n DOFs is O(n), not O(n²). */
struct vb_dof_hash {
    size_t cap; /* power of two */
    size_t *slot;
};

vb_model *vb_model_create(const char *name)
{
    vb_model *m = vb_calloc(1, sizeof *m);
    if (!m) return NULL;
    if (name && !(m->name = vb_util_strdup(name))) {
        free(m);
        return NULL;
    }
    return m;
}

void vb_model_free(vb_model *model)
{
    if (!model) return;
    for (size_t i = 0; i < model->n_dofs; i++)
        free(model->dofs[i].name);
    for (size_t i = 0; i < model->n_elements; i++) {
        free(model->elements[i].label);
        free(model->elements[i].segments);
    }
    for (size_t i = 0; i < model->n_blocks; i++) {
        free(model->blocks[i].label);
        free(model->blocks[i].dofs);
        free(model->blocks[i].K);
    }
    for (size_t i = 0; i < model->n_nonlinear; i++) {
        free(model->nonlinear[i].label);
        free(model->nonlinear[i].coeffs);
    }
    free(model->nonlinear);
    if (model->dof_hash) free(model->dof_hash->slot);
    free(model->dof_hash);
    if (model->matrices) {
        vb_csc_free(model->matrices->K);
        vb_csc_free(model->matrices->M);
        vb_csc_free(model->matrices->C);
        free(model->matrices);
    }
    free(model->blocks);
    free(model->gears);
    free(model->dofs);
    free(model->elements);
    free(model->damping.zeta);
    free(model->name);
    free(model->source);
    free(model);
}

/* FNV-1a, 64 bits. */
static uint64_t name_hash(const char *s)
{
    uint64_t h = 1469598103934665603ULL;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ULL;
    return h;
}

/* Slot of name in h: where it is, or the empty slot where it would go. *probes
 * (may be NULL) gets the number of slots looked at. */
static size_t hash_slot(const vb_model *model, const struct vb_dof_hash *h, const char *name,
                        size_t *probes)
{
    size_t mask = h->cap - 1, k = (size_t)name_hash(name) & mask, n = 1;
    while (h->slot[k] && strcmp(model->dofs[h->slot[k] - 1].name, name) != 0)
        k = (k + 1) & mask, n++;
    if (probes) *probes = n;
    return k;
}

/* Room for need names (rehashing all when the table grows). VB_ENOMEM. */
static int hash_reserve(vb_model *model, size_t need)
{
    struct vb_dof_hash *h = model->dof_hash;
    if (h && 2 * need <= h->cap) return VB_OK;
    size_t cap = 64;
    while (cap < 2 * need)
        cap *= 2;
    size_t *slot = vb_calloc(cap, sizeof *slot);
    if (!slot) return VB_ENOMEM;
    if (!h && !(h = model->dof_hash = vb_calloc(1, sizeof *h))) {
        free(slot);
        return VB_ENOMEM;
    }
    free(h->slot);
    h->slot = slot;
    h->cap = cap;
    for (size_t i = 0; i < model->n_dofs; i++)
        slot[hash_slot(model, h, model->dofs[i].name, NULL)] = i + 1;
    return VB_OK;
}

long vb_model_find_dof(const vb_model *model, const char *name)
{
    const struct vb_dof_hash *h = model->dof_hash;
    if (!h) { /* DOFs not added by vb_model_add_dof (none, or a hand-built model) */
        for (size_t i = 0; i < model->n_dofs; i++)
            if (strcmp(model->dofs[i].name, name) == 0) return (long)i;
        return -1;
    }
    size_t k = hash_slot(model, h, name, NULL);
    return h->slot[k] ? (long)h->slot[k] - 1 : -1;
}

size_t vb_model_dof_probes(const vb_model *model, const char *name)
{
    size_t probes = 0;
    if (model->dof_hash) hash_slot(model, model->dof_hash, name, &probes);
    return probes;
}

int vb_model_add_dof(vb_model *model, const char *name, vb_dof_kind kind, double mass, long line,
                     long *index, vb_error *err)
{
    if (!model || !name || !name[0])
        return vb_error_set(err, VB_EINVAL, "a DOF needs a non-empty name");
    if (strcmp(name, "ground") == 0)
        return vb_error_set(err, VB_EMODEL, "'ground' is reserved and cannot be a DOF");
    if (!isfinite(mass) || mass < 0)
        return vb_error_set(err, VB_EMODEL, "DOF '%s': mass must be finite and >= 0", name);
    long old = vb_model_find_dof(model, name);
    if (old >= 0) {
        if (model->dofs[old].line > 0)
            return vb_error_set(err, VB_EMODEL, "DOF '%s' is defined twice (first on line %ld)",
                                name, model->dofs[old].line);
        return vb_error_set(err, VB_EMODEL, "DOF '%s' is defined twice", name);
    }
    void *p = model->dofs;
    if (vb_util_grow(&p, &model->cap_dofs, model->n_dofs + 1, sizeof *model->dofs))
        return vb_error_set(err, VB_ENOMEM, "out of memory adding DOF '%s'", name);
    model->dofs = p;
    if (hash_reserve(model, model->n_dofs + 1))
        return vb_error_set(err, VB_ENOMEM, "out of memory adding DOF '%s'", name);
    vb_dof *d = &model->dofs[model->n_dofs];
    if (!(d->name = vb_util_strdup(name))) return vb_error_set(err, VB_ENOMEM, "out of memory");
    d->kind = kind;
    d->mass = mass;
    d->line = line;
    if (index) *index = (long)model->n_dofs;
    model->n_dofs++;
    struct vb_dof_hash *h = model->dof_hash;
    h->slot[hash_slot(model, h, name, NULL)] = model->n_dofs;
    return VB_OK;
}

static int valid_end(const vb_model *model, long i)
{
    return i == VB_GROUND || (i >= 0 && (size_t)i < model->n_dofs);
}

int vb_model_add_element(vb_model *model, vb_element_kind kind, const char *label, long a, long b,
                         double value, int torsional, long line, vb_error *err)
{
    if (!model || !valid_end(model, a) || !valid_end(model, b))
        return vb_error_set(err, VB_EINVAL, "element ends must be DOF indices or VB_GROUND");
    if (!isfinite(value))
        return vb_error_set(err, VB_EMODEL, "%s must be a finite number",
                            kind == VB_ELEMENT_SPRING ? "stiffness" : "damping coefficient");
    if (kind == VB_ELEMENT_DAMPER && value < 0)
        return vb_error_set(err, VB_EMODEL, "damping coefficient must be >= 0");
    void *p = model->elements;
    if (vb_util_grow(&p, &model->cap_elements, model->n_elements + 1, sizeof *model->elements))
        return vb_error_set(err, VB_ENOMEM, "out of memory adding an element");
    model->elements = p;
    vb_element *e = &model->elements[model->n_elements];
    memset(e, 0, sizeof *e);
    if (label && !(e->label = vb_util_strdup(label)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    e->kind = kind;
    e->a = a;
    e->b = b;
    e->value = value;
    e->torsional = torsional;
    e->line = line;
    model->n_elements++;
    return VB_OK;
}

int vb_rayleigh_from_zeta(double zeta, double f1_hz, double f2_hz, double *alpha, double *beta,
                          vb_error *err)
{
    if (!(zeta >= 0) || !isfinite(zeta))
        return vb_error_set(err, VB_ERANGE, "damping ratio must be finite and >= 0");
    if (!(f1_hz > 0) || !(f2_hz > 0) || !isfinite(f1_hz) || !isfinite(f2_hz) || f1_hz == f2_hz)
        return vb_error_set(err, VB_ERANGE, "freqs_hz must be two distinct positive frequencies");
    double w1 = VB_TWO_PI * f1_hz, w2 = VB_TWO_PI * f2_hz;
    *alpha = 2 * zeta * w1 * w2 / (w1 + w2);
    *beta = 2 * zeta / (w1 + w2);
    return VB_OK;
}

static const vb_enum_entry dof_kind_names[] = {
    {"unset", VB_DOF_UNSET}, {"translation", VB_DOF_TRANSLATION}, {"rotation", VB_DOF_ROTATION}};

const char *vb_dof_kind_name(vb_dof_kind kind)
{
    return vb_enum_name(dof_kind_names, VB_ENUM_COUNT(dof_kind_names), (int)kind, "unknown");
}

/* Name used in messages for element e: its label, or "spring"/"damper". */
static const char *element_word(const vb_element *e)
{
    return e->kind == VB_ELEMENT_SPRING ? "spring" : "damper";
}

static int element_error(const vb_model *model, const vb_element *e, vb_error *err, int status,
                         const char *what)
{
    const char *na = e->a == VB_GROUND ? "ground" : model->dofs[e->a].name;
    const char *nb = e->b == VB_GROUND ? "ground" : model->dofs[e->b].name;
    vb_error_set(err, status, "%s between '%s' and '%s': %s", element_word(e), na, nb, what);
    vb_error_locate(err, model->source, e->line, 0, NULL);
    return status;
}

/* Spread known DOF kinds across elements to massless nodes; report a joint of a
 * rotational and a translational DOF. Repeats until nothing changes (each pass
 * settles at least one DOF, so at most n_dofs passes). */
static int infer_kinds(vb_model *model, vb_error *err)
{
    for (size_t i = 0; i < model->n_elements; i++) {
        vb_element *e = &model->elements[i];
        if (!e->torsional) continue;
        for (int end = 0; end < 2; end++) {
            long d = end ? e->b : e->a;
            if (d == VB_GROUND) continue;
            if (model->dofs[d].kind == VB_DOF_TRANSLATION)
                return element_error(model, e, err, VB_EMODEL,
                                     "a torsional shaft cannot join a translational DOF");
            model->dofs[d].kind = VB_DOF_ROTATION;
        }
    }
    for (int changed = 1; changed;) {
        changed = 0;
        for (size_t i = 0; i < model->n_elements; i++) {
            vb_element *e = &model->elements[i];
            if (e->a == VB_GROUND || e->b == VB_GROUND) continue;
            vb_dof *da = &model->dofs[e->a], *db = &model->dofs[e->b];
            if (da->kind != VB_DOF_UNSET && db->kind != VB_DOF_UNSET && da->kind != db->kind)
                return element_error(model, e, err, VB_EMODEL,
                                     "joins a rotational DOF to a translational one");
            if (da->kind == VB_DOF_UNSET && db->kind != VB_DOF_UNSET)
                da->kind = db->kind, changed = 1;
            if (db->kind == VB_DOF_UNSET && da->kind != VB_DOF_UNSET)
                db->kind = da->kind, changed = 1;
        }
    }
    for (size_t i = 0; i < model->n_dofs; i++)
        if (model->dofs[i].kind == VB_DOF_UNSET) model->dofs[i].kind = VB_DOF_TRANSLATION;
    return VB_OK;
}

/* How many elements, meshes and blocks name each DOF (first: the first element). */
static void count_uses(const vb_model *model, size_t *count, long *first)
{
    for (size_t i = 0; i < model->n_elements; i++) {
        const vb_element *e = &model->elements[i];
        if (e->a != VB_GROUND && count[e->a]++ == 0) first[e->a] = (long)i;
        if (e->b != VB_GROUND && count[e->b]++ == 0) first[e->b] = (long)i;
    }
    /* A mesh or a block joins its DOFs to others: count it twice so that a
     * massless DOF there is not taken for a typo. */
    for (size_t i = 0; i < model->n_gears; i++) {
        count[model->gears[i].a] += 2;
        count[model->gears[i].b] += 2;
    }
    for (size_t i = 0; i < model->n_blocks; i++)
        for (size_t j = 0; j < model->blocks[i].n; j++)
            count[model->blocks[i].dofs[j]] += 2;
    /* whole matrices: a DOF with stiffness is defined by K, like a block's */
    const vb_csc *K = model->matrices ? model->matrices->K : NULL;
    for (size_t j = 0; K && j < K->n_cols; j++)
        for (int64_t k = K->colptr[j]; k < K->colptr[j + 1]; k++)
            if (K->values[k] != 0) count[j] += 2, count[K->rowind[k]] += 2;
}

/* Whole matrices span every DOF: square, symmetric, n_dofs rows each. */
static int check_matrices(const vb_model *model, vb_error *err)
{
    const vb_model_matrices *mx = model->matrices;
    if (!mx) return VB_OK;
    const vb_csc *a[3] = {mx->K, mx->M, mx->C};
    static const char *const name[3] = {"K", "M", "C"};
    for (int i = 0; i < 3; i++) {
        if (!a[i] && i == 2) continue;
        if (!a[i] || !a[i]->symmetric || a[i]->n_rows != model->n_dofs ||
            a[i]->n_cols != model->n_dofs) {
            vb_error_set(err, VB_EMODEL,
                         "the model's matrix %s must be symmetric and %zu x %zu (one row per "
                         "DOF)",
                         name[i], model->n_dofs, model->n_dofs);
            vb_error_locate(err, model->source, mx->line, 0, "matrices");
            return VB_EMODEL;
        }
    }
    return VB_OK;
}

/* A massless DOF must join at least two elements; one alone is most likely a typo. */
static int check_massless(const vb_model *model, vb_error *err)
{
    size_t *count = vb_calloc(model->n_dofs, sizeof *count);
    long *first = vb_calloc(model->n_dofs, sizeof *first);
    int status = VB_OK;
    if (!count || !first) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory");
        goto done;
    }
    count_uses(model, count, first);
    for (size_t d = 0; d < model->n_dofs && status == VB_OK; d++) {
        if (model->dofs[d].mass > 0) continue;
        if (count[d] == 0) {
            status = vb_error_set(err, VB_EMODEL, "DOF '%s' has no mass and no elements",
                                  model->dofs[d].name);
            vb_error_locate(err, model->source, model->dofs[d].line, 0, NULL);
        } else if (count[d] == 1) {
            const vb_element *e = &model->elements[first[d]];
            status = vb_error_set(err, VB_EMODEL,
                                  "DOF '%s' is named by this %s only and has no mass "
                                  "(a typo?)",
                                  model->dofs[d].name, element_word(e));
            vb_error_locate(err, model->source, e->line, 0, NULL);
        }
    }
done:
    free(count);
    free(first);
    return status;
}

/* Nonlinear elements join DOFs with mass of one kind: a massless node would
 * have to be condensed out, which is exact only for linear elements. */
static int check_nonlinear(const vb_model *model, vb_error *err)
{
    for (size_t i = 0; i < model->n_nonlinear; i++) {
        const vb_nl_element *e = &model->nonlinear[i];
        const char *what = NULL;
        for (int end = 0; end < 2 && !what; end++) {
            long d = end ? e->b : e->a;
            if (d != VB_GROUND && !(model->dofs[d].mass > 0))
                what = "needs a DOF with mass at each end (or ground): a massless node "
                       "cannot be condensed exactly through a nonlinear element";
        }
        if (!what && e->a != VB_GROUND && e->b != VB_GROUND &&
            model->dofs[e->a].kind != model->dofs[e->b].kind)
            what = "joins a rotational DOF to a translational one";
        if (what) {
            vb_error_set(err, VB_EMODEL, "%s element %s%s%s: %s", vb_nl_kind_name(e->kind),
                         e->label ? "'" : "", e->label ? e->label : "", e->label ? "'" : "",
                         what);
            vb_error_locate(err, model->source, e->line, 0, NULL);
            return VB_EMODEL;
        }
    }
    return VB_OK;
}

int vb_model_validate(vb_model *model, vb_error *err)
{
    if (!model) return vb_error_set(err, VB_EINVAL, "model is NULL");
    if (model->n_dofs == 0) {
        vb_error_set(err, VB_EMODEL, "the model is empty: it has no degrees of freedom");
        vb_error_locate(err, model->source, 0, 0, NULL);
        return VB_EMODEL;
    }
    for (size_t i = 0; i < model->n_elements; i++) {
        const vb_element *e = &model->elements[i];
        if (e->a == e->b)
            return element_error(model, e, err, VB_EMODEL,
                                 e->a == VB_GROUND ? "both ends are ground"
                                                   : "both ends are the same DOF");
    }
    int status = check_matrices(model, err);
    if (status || (status = vb_gear_check_kinds(model, err)) || (status = infer_kinds(model, err)))
        return status;
    if (model->n_gears) {
        vb_gear_map map;
        if ((status = vb_gear_map_build(model, &map, err))) return status;
        vb_gear_map_free(&map);
    }
    if ((status = check_nonlinear(model, err))) return status;
    return check_massless(model, err);
}
