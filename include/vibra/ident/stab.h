/*
 * vibra/ident/stab.h: stabilisation diagrams. A parametric identification
 * (LSCE, LSCF, SSI) run at increasing model orders gives a pole list per
 * order; physical poles reappear at about the same frequency and damping
 * (and shape) from order to order, noise poles wander.
 *
 * Each pole of order index i > 0 is compared with the nearest pole in
 * frequency of order index i - 1 (the previous order computed):
 *   freq:  |f - f'| <= freq_rel f
 *   damp:  |zeta - zeta'| <= zeta_rel zeta
 *   vec:   MAC(v, v') >= mac_min            (only when vectors are given)
 * Status: VB_STAB_NEW (no match in frequency), VB_STAB_FREQ (frequency only),
 * VB_STAB_DAMP (frequency and damping), VB_STAB_VEC (frequency and vector),
 * VB_STAB_STABLE (all that apply: frequency, damping and, with vectors,
 * vector). Poles of the first order are VB_STAB_NEW. Poles with zeta <= 0
 * or zeta >= zeta_max are VB_STAB_NEW whatever their neighbours
 * (unphysical) and never selected.
 *
 * Selection (vb_stab_select), the rule: stable poles are grouped by
 * frequency, walking them in increasing frequency and starting a new group
 * whenever the next pole is more than freq_rel above the group's first;
 * a group is a physical mode when it holds stable poles from at least
 * min_orders distinct orders (or n_orders - 1 of them when fewer orders
 * were computed, at least 2); its representative is the group's pole at the
 * highest order (ties: the one nearest the group's median frequency).
 */
#ifndef VIBRA_STAB_H
#define VIBRA_STAB_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_stab_status {
    VB_STAB_NEW = 0,
    VB_STAB_FREQ,
    VB_STAB_DAMP,
    VB_STAB_VEC,
    VB_STAB_STABLE
} vb_stab_status;

typedef struct vb_stab_tol {
    double freq_rel;   /* 0.01 */
    double zeta_rel;   /* 0.05 */
    double mac_min;    /* 0.98 */
    double zeta_max;   /* 0.2: poles above are not physical here */
    size_t min_orders; /* 5: a mode is stable in at least this many orders */
} vb_stab_tol;

vb_stab_tol vb_stab_tol_default(void);

typedef struct vb_stab_pole {
    double freq_hz, zeta; /* undamped natural frequency |s|/2pi and -Re s/|s| */
    size_t order;         /* model order it came from */
    vb_stab_status status;
} vb_stab_pole;

typedef struct vb_stab_diagram {
    size_t n_orders;
    size_t *order;     /* n_orders, increasing */
    size_t *first;     /* n_orders + 1: poles of order index i are pole[first[i] .. first[i+1]) */
    size_t n_poles;
    vb_stab_pole *pole;
    size_t vec_len;    /* 0: no vectors */
    double *vec_re, *vec_im; /* n_poles * vec_len, pole p at p * vec_len; or NULL */
} vb_stab_diagram;

/* Build the diagram from poles per order: n_per_order[i] poles of order
 * orders[i], their frequencies and damping ratios concatenated in order, with
 * optional vectors (vec_len 0 and NULL pointers for none; vec_im may be NULL
 * for real vectors). Copies everything. VB_EINVAL: orders not increasing,
 * a non-finite value, bad tolerances. VB_ENOMEM. */
int vb_stab_build(size_t n_orders, const size_t *orders, const size_t *n_per_order,
                  const double *freq_hz, const double *zeta, size_t vec_len,
                  const double *vec_re, const double *vec_im, const vb_stab_tol *tol,
                  vb_stab_diagram *out, vb_error *err);

/* The selected poles by the rule above: *n_sel indices into d->pole, in
 * increasing frequency, in a vb_malloc'ed array the caller frees (NULL when
 * none). VB_ENOMEM. */
int vb_stab_select(const vb_stab_diagram *d, const vb_stab_tol *tol, size_t *n_sel,
                   size_t **sel, vb_error *err);

void vb_stab_diagram_free(vb_stab_diagram *d);

/* "new", "freq", "damp", "vec", "stable" (the JSON status strings). */
const char *vb_stab_status_name(vb_stab_status s);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
