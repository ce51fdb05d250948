/*
 * stab.c: stabilisation diagrams: the status of each pole against the
 * previous model order, and the selection of the physical poles (stab.h
 * states both rules).
 */
#include "vibra/ident/stab.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/mac.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

vb_stab_tol vb_stab_tol_default(void)
{
    vb_stab_tol t = {.freq_rel = 0.01, .zeta_rel = 0.05, .mac_min = 0.98, .zeta_max = 0.2,
                     .min_orders = 5};
    return t;
}

static const char *const STATUS[] = {"new", "freq", "damp", "vec", "stable"};

const char *vb_stab_status_name(vb_stab_status s)
{
    return (unsigned)s < sizeof STATUS / sizeof *STATUS ? STATUS[s] : "?";
}

void vb_stab_diagram_free(vb_stab_diagram *d)
{
    if (!d) return;
    free(d->order);
    free(d->first);
    free(d->pole);
    free(d->vec_re);
    free(d->vec_im);
    memset(d, 0, sizeof *d);
}

static int check_inputs(size_t n_orders, const size_t *orders, size_t n_poles,
                        const double *freq_hz, const double *zeta, const vb_stab_tol *tol,
                        vb_error *err)
{
    if (!(tol->freq_rel > 0) || !(tol->zeta_rel > 0) || !(tol->mac_min >= 0) ||
        !(tol->mac_min <= 1) || !(tol->zeta_max > 0) || !isfinite(tol->freq_rel) ||
        !isfinite(tol->zeta_rel) || !isfinite(tol->zeta_max))
        return vb_error_set(err, VB_EINVAL,
                            "stabilisation tolerances: frequency and damping > 0, MAC in [0, 1], "
                            "zeta_max > 0");
    for (size_t i = 1; i < n_orders; i++)
        if (orders[i] <= orders[i - 1])
            return vb_error_set(err, VB_EINVAL, "model orders must increase (%zu after %zu)",
                                orders[i], orders[i - 1]);
    for (size_t p = 0; p < n_poles; p++)
        if (!isfinite(freq_hz[p]) || !isfinite(zeta[p]))
            return vb_error_set(err, VB_EINVAL, "pole %zu is not finite", p + 1);
    return VB_OK;
}

static int physical(const vb_stab_pole *p, const vb_stab_tol *tol)
{
    return p->freq_hz > 0 && p->zeta > 0 && p->zeta < tol->zeta_max;
}

/* The physical pole of [lo, hi) nearest in frequency to f; hi when none. */
static size_t nearest(const vb_stab_diagram *d, size_t lo, size_t hi, double f,
                      const vb_stab_tol *tol)
{
    size_t best = hi;
    double bd = INFINITY;
    for (size_t q = lo; q < hi; q++) {
        if (!physical(&d->pole[q], tol)) continue;
        double dist = fabs(d->pole[q].freq_hz - f);
        if (dist < bd) {
            bd = dist;
            best = q;
        }
    }
    return best;
}

static vb_stab_status status_of(const vb_stab_diagram *d, size_t p, size_t q,
                                const vb_stab_tol *tol)
{
    const vb_stab_pole *a = &d->pole[p], *b = &d->pole[q];
    if (fabs(a->freq_hz - b->freq_hz) > tol->freq_rel * a->freq_hz) return VB_STAB_NEW;
    int damp = fabs(a->zeta - b->zeta) <= tol->zeta_rel * a->zeta;
    if (!d->vec_len) return damp ? VB_STAB_STABLE : VB_STAB_FREQ;
    size_t n = d->vec_len;
    double mac = vb_mac(n, d->vec_re + p * n, d->vec_im ? d->vec_im + p * n : NULL,
                        d->vec_re + q * n, d->vec_im ? d->vec_im + q * n : NULL);
    int vec = mac >= tol->mac_min;
    if (damp && vec) return VB_STAB_STABLE;
    if (vec) return VB_STAB_VEC;
    return damp ? VB_STAB_DAMP : VB_STAB_FREQ;
}

static void classify(vb_stab_diagram *d, const vb_stab_tol *tol)
{
    for (size_t i = 0; i < d->n_orders; i++)
        for (size_t p = d->first[i]; p < d->first[i + 1]; p++) {
            d->pole[p].status = VB_STAB_NEW;
            if (i == 0 || !physical(&d->pole[p], tol)) continue;
            size_t q = nearest(d, d->first[i - 1], d->first[i], d->pole[p].freq_hz, tol);
            if (q < d->first[i]) d->pole[p].status = status_of(d, p, q, tol);
        }
}

static int copy_vectors(vb_stab_diagram *d, size_t n_poles, size_t vec_len, const double *re,
                        const double *im)
{
    if (!vec_len || !re) return VB_OK;
    d->vec_len = vec_len;
    if (!(d->vec_re = vb_malloc(n_poles * vec_len * sizeof(double) + 1))) return VB_ENOMEM;
    memcpy(d->vec_re, re, n_poles * vec_len * sizeof(double));
    if (!im) return VB_OK;
    if (!(d->vec_im = vb_malloc(n_poles * vec_len * sizeof(double) + 1))) return VB_ENOMEM;
    memcpy(d->vec_im, im, n_poles * vec_len * sizeof(double));
    return VB_OK;
}

int vb_stab_build(size_t n_orders, const size_t *orders, const size_t *n_per_order,
                  const double *freq_hz, const double *zeta, size_t vec_len,
                  const double *vec_re, const double *vec_im, const vb_stab_tol *tol,
                  vb_stab_diagram *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    size_t n_poles = 0;
    for (size_t i = 0; i < n_orders; i++) n_poles += n_per_order[i];
    int rc = check_inputs(n_orders, orders, n_poles, freq_hz, zeta, tol, err);
    if (rc) return rc;
    vb_stab_diagram d = {.n_orders = n_orders, .n_poles = n_poles};
    d.order = vb_malloc((n_orders + 1) * sizeof *d.order);
    d.first = vb_malloc((n_orders + 1) * sizeof *d.first);
    d.pole = vb_malloc((n_poles + 1) * sizeof *d.pole);
    if (!d.order || !d.first || !d.pole || copy_vectors(&d, n_poles, vec_len, vec_re, vec_im)) {
        vb_stab_diagram_free(&d);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    size_t p = 0;
    for (size_t i = 0; i < n_orders; i++) {
        d.order[i] = orders[i];
        d.first[i] = p;
        for (size_t j = 0; j < n_per_order[i]; j++, p++)
            d.pole[p] = (vb_stab_pole){freq_hz[p], zeta[p], orders[i], VB_STAB_NEW};
    }
    d.first[n_orders] = p;
    classify(&d, tol);
    *out = d;
    return VB_OK;
}

/* --- selection ----------------------------------------------------------- */

typedef struct freq_key {
    double f;
    size_t p;
} freq_key;

static int by_freq(const void *a, const void *b)
{
    const freq_key *x = a, *y = b;
    if (x->f != y->f) return (x->f > y->f) - (x->f < y->f);
    return (x->p > y->p) - (x->p < y->p);
}

/* idx sorted by frequency (ties by index, so the order is reproducible). */
static int sort_by_freq(const vb_stab_diagram *d, size_t *idx, size_t n)
{
    freq_key *k = vb_malloc((n + 1) * sizeof *k);
    if (!k) return VB_ENOMEM;
    for (size_t i = 0; i < n; i++) k[i] = (freq_key){d->pole[idx[i]].freq_hz, idx[i]};
    qsort(k, n, sizeof *k, by_freq);
    for (size_t i = 0; i < n; i++) idx[i] = k[i].p;
    free(k);
    return VB_OK;
}

static size_t distinct_orders(const vb_stab_diagram *d, const size_t *idx, size_t n)
{
    size_t count = 0;
    for (size_t a = 0; a < n; a++) {
        size_t b = 0;
        while (b < a && d->pole[idx[b]].order != d->pole[idx[a]].order) b++;
        if (b == a) count++;
    }
    return count;
}

/* The representative of a group idx[0..n) sorted by frequency. */
static size_t representative(const vb_stab_diagram *d, const size_t *idx, size_t n)
{
    double median = 0.5 * (d->pole[idx[(n - 1) / 2]].freq_hz + d->pole[idx[n / 2]].freq_hz);
    size_t best = idx[0];
    for (size_t a = 1; a < n; a++) {
        const vb_stab_pole *p = &d->pole[idx[a]], *b = &d->pole[best];
        if (p->order > b->order ||
            (p->order == b->order && fabs(p->freq_hz - median) < fabs(b->freq_hz - median)))
            best = idx[a];
    }
    return best;
}

int vb_stab_select(const vb_stab_diagram *d, const vb_stab_tol *tol, size_t *n_sel,
                   size_t **sel, vb_error *err)
{
    *n_sel = 0;
    *sel = NULL;
    size_t *idx = vb_malloc((d->n_poles + 1) * sizeof *idx);
    size_t *out = vb_malloc((d->n_poles + 1) * sizeof *out);
    if (!idx || !out) {
        free(idx);
        free(out);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    size_t n = 0, m = 0;
    for (size_t p = 0; p < d->n_poles; p++)
        if (d->pole[p].status == VB_STAB_STABLE) idx[n++] = p;
    if (sort_by_freq(d, idx, n)) {
        free(idx);
        free(out);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    size_t need = tol->min_orders;
    if (d->n_orders <= need) need = d->n_orders > 2 ? d->n_orders - 1 : 2;
    for (size_t a = 0; a < n;) {
        size_t b = a + 1;
        double f0 = d->pole[idx[a]].freq_hz;
        while (b < n && d->pole[idx[b]].freq_hz <= f0 * (1 + tol->freq_rel)) b++;
        if (distinct_orders(d, idx + a, b - a) >= need) out[m++] = representative(d, idx + a, b - a);
        a = b;
    }
    free(idx);
    if (!m) {
        free(out);
        return VB_OK;
    }
    *n_sel = m;
    *sel = out;
    return VB_OK;
}
