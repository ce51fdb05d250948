/*
 * hbm_branch.c: a whole harmonic-balance branch: continuation from Ω_start to
 * Ω_end (hbm_continuation.c), the Floquet multipliers of every point
 * (hbm_hill.c), amplitudes, and the bifurcations (hbm_bifurcation.c).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nonlinear/hbm_branch_impl.h"
#include "vibra/base/alloc.h"

const char *vb_hbm_bif_name(vb_hbm_bif_type type)
{
    static const char *const names[] = {
        [VB_HBM_BIF_FOLD] = "fold",
        [VB_HBM_BIF_PERIOD_DOUBLING] = "period-doubling",
        [VB_HBM_BIF_SYMMETRY_BREAKING] = "symmetry-breaking",
        [VB_HBM_BIF_NEIMARK_SACKER] = "neimark-sacker",
    };
    return (size_t)type < sizeof names / sizeof names[0] ? names[type] : "unknown";
}

void vb_hbm_first_harmonic(const vb_hbm *h, const double *X, double *a1)
{
    size_t n = h->n, ka = 2 * h->nu - 1, kb = 2 * h->nu;
    for (size_t i = 0; i < n; i++)
        a1[i] = hypot(X[ka * n + i], X[kb * n + i]);
}

void vb_hbm_branch_free(vb_hbm_branch *b)
{
    if (!b) return;
    free(b->omega_rad_s);
    free(b->coeffs);
    free(b->a1);
    free(b->xmax);
    free(b->stable);
    free(b->mult_re);
    free(b->mult_im);
    free(b->mono_diff);
    for (size_t k = 0; k < b->n_bif; k++) {
        free(b->bif[k].a1);
        free(b->bif[k].coeffs);
        free(b->bif[k].xmax);
    }
    free(b->bif);
    memset(b, 0, sizeof *b);
}

static int grow(hbm_track *tr, size_t S)
{
    if (tr->b->n_points < tr->cap) return VB_OK;
    size_t cap = tr->cap ? 2 * tr->cap : 64, m = S + 1;
    vb_hbm_branch *b = tr->b;
    double *p;
    if (!(p = vb_realloc_array(b->omega_rad_s, cap, sizeof *p))) return VB_ENOMEM;
    b->omega_rad_s = p;
    if (!(p = vb_realloc_array(b->coeffs, cap * S, sizeof *p))) return VB_ENOMEM;
    b->coeffs = p;
    if (!(p = vb_realloc_array(tr->y, cap * m, sizeof *p))) return VB_ENOMEM;
    tr->y = p;
    if (!(p = vb_realloc_array(tr->t, cap * m, sizeof *p))) return VB_ENOMEM;
    tr->t = p;
    tr->cap = cap;
    return VB_OK;
}

static int push(vb_hbm *h, hbm_track *tr)
{
    size_t S = h->S, m = S + 1;
    if (grow(tr, S)) return VB_ENOMEM;
    vb_hbm_branch *b = tr->b;
    size_t p = b->n_points++;
    const double *X = vb_hbm_cont_point(h, &b->omega_rad_s[p], NULL, NULL);
    memcpy(b->coeffs + p * S, X, S * sizeof(double));
    memcpy(tr->y + p * m, h->y, m * sizeof(double));
    memcpy(tr->t + p * m, h->t, m * sizeof(double));
    b->newton_iterations += h->iters;
    return VB_OK;
}

static int amplitudes(vb_hbm *h, vb_hbm_branch *b)
{
    size_t n = h->n, np = b->n_points, S = h->S;
    b->a1 = vb_calloc(np * n, sizeof(double));
    b->xmax = vb_calloc(np * n, sizeof(double));
    b->stable = vb_calloc(np, sizeof(int));
    if (!b->a1 || !b->xmax || !b->stable) return VB_ENOMEM;
    for (size_t p = 0; p < np; p++) {
        const double *X = b->coeffs + p * S;
        vb_hbm_first_harmonic(h, X, b->a1 + p * n);
        for (size_t i = 0; i < n; i++)
            b->xmax[p * n + i] = vb_hbm_max_abs(h, X, i);
        b->stable[p] = -1;
    }
    return VB_OK;
}

static int stability(vb_hbm *h, vb_hbm_branch *b, vb_error *err)
{
    size_t n2 = 2 * h->n, np = b->n_points, S = h->S;
    vb_hbm_floquet f = h->o.floquet;
    if (f == VB_HBM_FLOQUET_NONE) return VB_OK;
    b->mult_re = vb_calloc(np * n2, sizeof(double));
    b->mult_im = vb_calloc(np * n2, sizeof(double));
    double *mr = vb_calloc(n2, sizeof(double)), *mi = vb_calloc(n2, sizeof(double));
    if (f == VB_HBM_FLOQUET_BOTH) b->mono_diff = vb_calloc(np, sizeof(double));
    int st = VB_OK;
    if (!b->mult_re || !b->mult_im || !mr || !mi || (f == VB_HBM_FLOQUET_BOTH && !b->mono_diff))
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t p = 0; p < np && !st; p++) {
        const double *X = b->coeffs + p * S;
        double *re = b->mult_re + p * n2, *im = b->mult_im + p * n2;
        st = vb_hbm_multipliers(h, f == VB_HBM_FLOQUET_BOTH ? VB_HBM_FLOQUET_HILL : f, X,
                                b->omega_rad_s[p], re, im, err);
        if (st) break;
        b->stable[p] = vb_floquet_classify(re, im, n2, h->o.floquet_tol, 0).stable;
        if (f == VB_HBM_FLOQUET_BOTH) {
            st = vb_hbm_multipliers(h, VB_HBM_FLOQUET_MONODROMY, X, b->omega_rad_s[p], mr, mi, err);
            if (!st) b->mono_diff[p] = fabs(hypot(re[0], im[0]) - hypot(mr[0], mi[0]));
        }
    }
    free(mr);
    free(mi);
    return st;
}

/* The largest Hill–monodromy difference at points with no bifurcation in
 * the intervals on either side. */
static void mono_summary(vb_hbm_branch *b)
{
    if (!b->mono_diff) return;
    b->max_mono_diff = 0;
    for (size_t p = 0; p < b->n_points; p++) {
        int near = 0;
        for (size_t k = 0; k < b->n_bif && !near; k++)
            near = b->bif[k].after + 1 >= p && b->bif[k].after <= p + 1;
        if (!near && b->mono_diff[p] > b->max_mono_diff) b->max_mono_diff = b->mono_diff[p];
    }
}

int vb_hbm_branch_solve(vb_hbm *h, double omega_start, double omega_end, vb_hbm_branch *out,
                        vb_error *err)
{
    return vb_hbm_branch_solve_from(h, NULL, omega_start, omega_end, out, err);
}

int vb_hbm_branch_solve_from(vb_hbm *h, const double *X0, double omega_start, double omega_end,
                             vb_hbm_branch *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    out->n = h->n;
    out->harmonics = h->H;
    out->subharmonic = h->nu;
    out->samples = h->Nt;
    out->floquet = h->o.floquet;
    hbm_track tr = {out, NULL, NULL, 0};
    int st = vb_hbm_cont_set_from(h, X0, omega_start, omega_end, err);
    if (!st && push(h, &tr)) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    while (!st && !vb_hbm_cont_done(h)) {
        if (out->n_points >= h->o.max_points) {
            st = vb_error_set(err, VB_EMAXSTEPS,
                              "harmonic balance: %zu branch points without reaching omega = %g "
                              "rad/s (last %g)",
                              out->n_points, omega_end, out->omega_rad_s[out->n_points - 1]);
            break;
        }
        st = vb_hbm_cont_iterate(h, err);
        if (!st && push(h, &tr)) st = vb_error_set(err, VB_ENOMEM, "out of memory");
        if (!st && h->o.progress.fn) h->o.progress.fn(h->o.progress.user, (double)out->n_points, 0);
    }
    if (!st && amplitudes(h, out)) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (!st) st = stability(h, out, err);
    if (!st && h->o.locate) st = vb_hbm_find_bifurcations(h, &tr, err);
    if (!st) mono_summary(out);
    free(tr.y);
    free(tr.t);
    if (st) vb_hbm_branch_free(out);
    return st;
}
