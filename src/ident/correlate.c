/*
 * correlate.c: test-analysis correlation (vibra/ident/correlate.h): the MAC
 * matrix, pairing by highest MAC, frequency differences and COMAC over the
 * unshared pairs.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/alloc.h"
#include "vibra/ident/correlate.h"
#include "vibra/ident/mac.h"

static int check(size_t n, size_t nt, const double *ft, const double *ar, const double *ai,
                 size_t nm, const double *fm, const double *b, vb_error *err)
{
    if (!n || !nt || !nm)
        return vb_error_set(err, VB_EINVAL,
                            "correlation needs DOFs, test modes and model modes (%zu, %zu, %zu)",
                            n, nt, nm);
    for (size_t i = 0; i < nt; i++)
        if (!(ft[i] > 0) || !isfinite(ft[i]))
            return vb_error_set(err, VB_EINVAL, "test mode %zu: frequency %g must be > 0", i + 1,
                                ft[i]);
    for (size_t j = 0; j < nm; j++)
        if (!(fm[j] > 0) || !isfinite(fm[j]))
            return vb_error_set(err, VB_EINVAL, "model mode %zu: frequency %g must be > 0", j + 1,
                                fm[j]);
    for (size_t k = 0; k < n * nt; k++)
        if (!isfinite(ar[k]) || (ai && !isfinite(ai[k])))
            return vb_error_set(err, VB_EINVAL, "test shape value %zu is not finite", k + 1);
    for (size_t k = 0; k < n * nm; k++)
        if (!isfinite(b[k]))
            return vb_error_set(err, VB_EINVAL, "model shape value %zu is not finite", k + 1);
    return VB_OK;
}

static void pair_up(vb_correlation *c, const double *ft, const double *fm)
{
    size_t nm = c->n_model;
    for (size_t i = 0; i < c->n_test; i++) {
        size_t best = 0;
        for (size_t j = 1; j < nm; j++) {
            double m = c->mac[i * nm + j], mb = c->mac[i * nm + best];
            if (m > mb || (m == mb && fabs(fm[j] - ft[i]) < fabs(fm[best] - ft[i]))) best = j;
        }
        c->pair[i] = best;
        c->pair_mac[i] = c->mac[i * nm + best];
        c->freq_diff_pct[i] = 100.0 * (ft[i] - fm[best]) / fm[best];
    }
    for (size_t i = 0; i < c->n_test; i++)
        for (size_t k = 0; k < c->n_test; k++)
            if (k != i && c->pair[k] == c->pair[i] &&
                (c->pair_mac[k] > c->pair_mac[i] || (c->pair_mac[k] == c->pair_mac[i] && k < i)))
                c->shared[i] = 1;
}

static int comac(vb_correlation *c, const double *ar, const double *ai, const double *b)
{
    size_t n = c->n_dofs, m = 0;
    for (size_t i = 0; i < c->n_test; i++)
        m += !c->shared[i];
    double *pr = vb_malloc(n * m * sizeof *pr), *pi = vb_malloc(n * m * sizeof *pi);
    double *pb = vb_malloc(n * m * sizeof *pb);
    if (!pr || !pi || !pb) {
        free(pr), free(pi), free(pb);
        return VB_ENOMEM;
    }
    size_t q = 0;
    for (size_t i = 0; i < c->n_test; i++) {
        if (c->shared[i]) continue;
        for (size_t k = 0; k < n; k++) {
            pr[q * n + k] = ar[i * n + k];
            pi[q * n + k] = ai ? ai[i * n + k] : 0;
            pb[q * n + k] = b[c->pair[i] * n + k];
        }
        q++;
    }
    vb_comac(n, m, pr, pi, n, pb, NULL, n, c->comac);
    c->n_comac_pairs = m;
    free(pr), free(pi), free(pb);
    return VB_OK;
}

int vb_correlate(size_t n, size_t nt, const double *ft, const double *ar, const double *ai,
                 size_t nm, const double *fm, const double *b, vb_correlation *c, vb_error *err)
{
    memset(c, 0, sizeof *c);
    int s = check(n, nt, ft, ar, ai, nm, fm, b, err);
    if (s) return s;
    c->n_dofs = n, c->n_test = nt, c->n_model = nm;
    c->mac = vb_malloc(nt * nm * sizeof *c->mac);
    c->pair = vb_calloc(nt, sizeof *c->pair);
    c->pair_mac = vb_calloc(nt, sizeof *c->pair_mac);
    c->freq_diff_pct = vb_calloc(nt, sizeof *c->freq_diff_pct);
    c->shared = vb_calloc(nt, sizeof *c->shared);
    c->comac = vb_calloc(n, sizeof *c->comac);
    if (!c->mac || !c->pair || !c->pair_mac || !c->freq_diff_pct || !c->shared || !c->comac) {
        vb_correlation_free(c);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    vb_mac_matrix(n, nt, ar, ai, n, nm, b, NULL, n, c->mac);
    pair_up(c, ft, fm);
    if (comac(c, ar, ai, b)) {
        vb_correlation_free(c);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return VB_OK;
}

void vb_correlation_free(vb_correlation *c)
{
    if (!c) return;
    free(c->mac), free(c->pair), free(c->pair_mac), free(c->freq_diff_pct), free(c->shared);
    free(c->comac);
    memset(c, 0, sizeof *c);
}
