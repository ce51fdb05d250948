/*
 * oma_ssi.c: covariance-driven stochastic subspace identification
 * (vibra/ident/oma.h, VB_OMA_SSI_COV; Peeters & De Roeck, "Reference-based
 * stochastic subspace identification for output-only modal analysis",
 * MSSP 13(6), 1999; Brincker & Ventura 2015, section 9.5).
 *
 * The record y(t) (l channels, N samples, each channel's mean removed) gives
 * the output correlations
 *   R_k = 1/(N - k) sum_{t=0}^{N-k-1} y(t + k) y(t)^T,   k = 1 .. 2i - 1,
 * and the block Toeplitz matrix of i block rows, block (p, q) = R_{i+p-q},
 * T = O_i Gamma_i, factored by one SVD T = U S V^T (LAPACK dgesvd). For each
 * model order n (the state dimension: n/2 modes at most):
 *   O_n = U_n S_n^{1/2}        (the first n singular triplets),
 *   C   = the first block row of O_n,
 *   A   = O_up^+ O_down        (O_up: O_n without its last block row,
 *                               O_down: without its first; least squares, dgels),
 * the eigenvalues mu of A (dgeev) give the continuous poles
 * s = ln(mu) fs, frequency |s| / 2 pi, damping ratio -Re s / |s|, and the
 * eigenvectors phi the shapes C phi. One pole of each conjugate pair is
 * kept (Im mu > 0), and only those in the band. The poles of all orders
 * and their shapes go into a stabilisation diagram (vb_stab_build, with the
 * shapes as vectors) and vb_stab_select picks the modes (its rule is in
 * vibra/ident/stab.h).
 *
 * Automatic block rows (opts.block_rows 0):
 *   i = max(ceil(order_max / l) + 1, 30):
 * ceil(order_max / l) + 1 so that the Toeplitz matrix can hold rank
 * order_max and O_up has at least order_max rows; 30 as a floor, measured on
 * the 3-DOF white-noise records of tests/ident/test_oma_ssi.c (10 seeds,
 * 3600 s at 100 Hz): 30 block rows selected exactly the 3 physical modes
 * every time, frequencies within 0.22 % and damping within 7 %, while 100
 * block rows (lags of five periods of the lowest mode, long after its
 * correlation has decayed into estimation noise) gave noise poles stable
 * enough to be
 * selected in half the records. The record must hold at least 20 i samples.
 */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "ident/oma_impl.h"
#include "vibra/base/alloc.h"

#define SSI_ROWS_FLOOR 30

size_t oma_ssi_block_rows(const vb_signal *sig, const vb_oma_opts *o)
{
    if (o->block_rows) return o->block_rows;
    size_t l = sig->n_channels, i = (o->order_max + l - 1) / l + 1;
    return i > SSI_ROWS_FLOOR ? i : SSI_ROWS_FLOOR;
}

/* The block Toeplitz matrix (il x il, column-major) of the mean-removed record. */
static int toeplitz(const vb_signal *sig, size_t i, double *T, vb_error *err)
{
    size_t l = sig->n_channels, N = sig->n_samples, nk = 2 * i;
    double *y = vb_malloc(l * N * sizeof *y), *R = vb_calloc(nk * l * l, sizeof *R);
    if (!y || !R) {
        free(y);
        free(R);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t c = 0; c < l; c++) {
        const double *x = vb_signal_channel(sig, c);
        double mean = 0;
        for (size_t t = 0; t < N; t++)
            mean += x[t];
        mean /= (double)N;
        for (size_t t = 0; t < N; t++)
            y[c * N + t] = x[t] - mean;
    }
    for (size_t k = 1; k < nk; k++)
        for (size_t b = 0; b < l; b++)
            for (size_t a = 0; a < l; a++) {
                const double *ya = y + a * N + k, *yb = y + b * N;
                double acc = 0;
                for (size_t t = 0; t + k < N; t++)
                    acc += ya[t] * yb[t];
                R[k * l * l + a + b * l] = acc / (double)(N - k);
            }
    size_t n = i * l;
    for (size_t p = 0; p < i; p++)
        for (size_t q = 0; q < i; q++) {
            const double *Rk = R + (i + p - q) * l * l;
            for (size_t b = 0; b < l; b++)
                for (size_t a = 0; a < l; a++)
                    T[(q * l + b) * n + p * l + a] = Rk[a + b * l];
        }
    free(y);
    free(R);
    return VB_OK;
}

/* Growing pole lists over all orders. */
typedef struct pole_list {
    size_t n, cap, l;
    double *f, *z, *vre, *vim;
} pole_list;

static int push_pole(pole_list *p, double f, double z, const double complex *v)
{
    if (p->n == p->cap) {
        size_t cap = p->cap ? 2 * p->cap : 64;
        double *f2 = vb_realloc_array(p->f, cap, sizeof *f2);
        if (!f2) return VB_ENOMEM;
        p->f = f2;
        double *z2 = vb_realloc_array(p->z, cap, sizeof *z2);
        if (!z2) return VB_ENOMEM;
        p->z = z2;
        double *r2 = vb_realloc_array(p->vre, cap * p->l, sizeof *r2);
        if (!r2) return VB_ENOMEM;
        p->vre = r2;
        double *i2 = vb_realloc_array(p->vim, cap * p->l, sizeof *i2);
        if (!i2) return VB_ENOMEM;
        p->vim = i2;
        p->cap = cap;
    }
    p->f[p->n] = f;
    p->z[p->n] = z;
    for (size_t c = 0; c < p->l; c++) {
        p->vre[p->n * p->l + c] = creal(v[c]);
        p->vim[p->n * p->l + c] = cimag(v[c]);
    }
    p->n++;
    return VB_OK;
}

typedef struct ssi_ws {
    size_t l, i, m; /* channels, block rows, il */
    double fs, lo, hi;
    const double *U, *S;
    double *O, *Oup, *Od, *A, *wr, *wi, *VR;
    double complex *v, *shape;
} ssi_ws;

/* The poles of model order n into pl; *count gets how many. */
static int one_order(ssi_ws *w, size_t n, pole_list *pl, size_t *count, vb_error *err)
{
    size_t l = w->l, m = w->m, mu = m - l;
    for (size_t j = 0; j < n; j++) {
        double sq = sqrt(w->S[j]);
        for (size_t r = 0; r < m; r++)
            w->O[j * m + r] = w->U[j * m + r] * sq;
    }
    for (size_t j = 0; j < n; j++)
        for (size_t r = 0; r < mu; r++) {
            w->Oup[j * mu + r] = w->O[j * m + r];
            w->Od[j * mu + r] = w->O[j * m + r + l];
        }
    lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)mu, (lapack_int)n,
                                    (lapack_int)n, w->Oup, (lapack_int)mu, w->Od, (lapack_int)mu);
    if (info != 0)
        return vb_error_set(err, info < 0 ? VB_EINVAL : VB_ESINGULAR,
                            "SSI order %zu: the observability matrix is rank deficient (LAPACK "
                            "dgels info %d)",
                            n, (int)info);
    for (size_t j = 0; j < n; j++)
        for (size_t r = 0; r < n; r++)
            w->A[j * n + r] = w->Od[j * mu + r];
    info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', (lapack_int)n, w->A, (lapack_int)n, w->wr,
                         w->wi, NULL, 1, w->VR, (lapack_int)n);
    if (info != 0)
        return vb_error_set(err, VB_ENOCONV,
                            "SSI order %zu: the eigenvalues of A did not converge (LAPACK dgeev "
                            "info %d)",
                            n, (int)info);
    *count = 0;
    for (size_t j = 0; j + 1 < n; j++) {
        if (!(w->wi[j] > 0)) continue; /* real poles and the second of each pair */
        double complex s = clog(w->wr[j] + I * w->wi[j]) * w->fs;
        double f = cabs(s) / VB_TWO_PI, z = -creal(s) / cabs(s);
        if (!isfinite(f) || !isfinite(z) || f < w->lo || f > w->hi) continue;
        for (size_t c = 0; c < l; c++) {
            double complex acc = 0;
            for (size_t r = 0; r < n; r++)
                acc += w->O[r * m + c] * (w->VR[j * n + r] + I * w->VR[(j + 1) * n + r]);
            w->shape[c] = acc;
        }
        if (push_pole(pl, f, z, w->shape)) return vb_error_set(err, VB_ENOMEM, "out of memory");
        (*count)++;
    }
    return VB_OK;
}

static int alloc_ws(ssi_ws *w, size_t nmax)
{
    size_t m = w->m, mu = m - w->l;
    w->O = vb_malloc(m * nmax * sizeof(double));
    w->Oup = vb_malloc(mu * nmax * sizeof(double));
    w->Od = vb_malloc(mu * nmax * sizeof(double));
    w->A = vb_malloc(nmax * nmax * sizeof(double));
    w->VR = vb_malloc(nmax * nmax * sizeof(double));
    w->wr = vb_malloc(nmax * sizeof(double));
    w->wi = vb_malloc(nmax * sizeof(double));
    w->shape = vb_malloc(w->l * sizeof(double complex));
    return w->O && w->Oup && w->Od && w->A && w->VR && w->wr && w->wi && w->shape;
}

static void free_ws(ssi_ws *w)
{
    free(w->O);
    free(w->Oup);
    free(w->Od);
    free(w->A);
    free(w->VR);
    free(w->wr);
    free(w->wi);
    free(w->shape);
}

/* Modes from the selected poles of the diagram. */
static int take_selected(const vb_oma_opts *o, vb_oma_result *out, vb_error *err)
{
    size_t n_sel = 0, *sel = NULL;
    int s = vb_stab_select(&out->stab, &o->tol, &n_sel, &sel, err);
    if (!s && !n_sel)
        s = vb_error_set(err, VB_ENOCONV,
                         "SSI-cov: no pole is stable in %zu orders (orders %zu to %zu): no mode "
                         "identified",
                         o->tol.min_orders, o->order_min, o->order_max);
    if (!s) s = oma_modes_alloc(out, n_sel, out->n_channels, err);
    for (size_t j = 0; !s && j < n_sel; j++) {
        const vb_stab_diagram *d = &out->stab;
        size_t p = sel[j], l = d->vec_len;
        out->mode[j].freq_hz = d->pole[p].freq_hz;
        out->mode[j].zeta = d->pole[p].zeta;
        out->mode[j].stab_index = p;
        memcpy(out->mode[j].shape_re, d->vec_re + p * l, l * sizeof(double));
        memcpy(out->mode[j].shape_im, d->vec_im + p * l, l * sizeof(double));
    }
    free(sel);
    return s;
}

int oma_ssi_run(const vb_signal *sig, const vb_oma_opts *o, vb_oma_result *out, vb_error *err)
{
    ssi_ws w;
    memset(&w, 0, sizeof w);
    w.l = sig->n_channels;
    w.i = oma_ssi_block_rows(sig, o);
    w.m = w.i * w.l;
    w.fs = sig->fs_hz;
    w.lo = o->band_lo_hz;
    w.hi = oma_band_hi(sig, o);
    size_t nmax = o->order_max;
    if (nmax > w.m - w.l)
        return vb_error_set(err, VB_EINVAL,
                            "order_max %zu exceeds what %zu block rows of %zu channels hold (%zu)",
                            nmax, w.i, w.l, w.m - w.l);
    if (sig->n_samples < 20 * w.i)
        return vb_error_set(err, VB_EINVAL,
                            "SSI-cov needs at least %zu samples for %zu block rows, the record "
                            "has %zu",
                            20 * w.i, w.i, sig->n_samples);
    size_t n_orders = (o->order_max - o->order_min) / o->order_step + 1;
    double *T = vb_malloc(w.m * w.m * sizeof *T), *U = vb_malloc(w.m * w.m * sizeof *U);
    double *S = vb_malloc(w.m * sizeof *S), *sup = vb_malloc(w.m * sizeof *sup);
    size_t *orders = vb_malloc(n_orders * sizeof *orders);
    size_t *nper = vb_calloc(n_orders, sizeof *nper);
    pole_list pl = {0, 0, w.l, NULL, NULL, NULL, NULL};
    int s = VB_OK;
    if (!T || !U || !S || !sup || !orders || !nper || !alloc_ws(&w, nmax)) {
        s = vb_error_set(err, VB_ENOMEM, "out of memory");
        goto done;
    }
    if ((s = toeplitz(sig, w.i, T, err))) goto done;
    lapack_int info = LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'S', 'N', (lapack_int)w.m, (lapack_int)w.m,
                                     T, (lapack_int)w.m, S, U, (lapack_int)w.m, NULL, 1, sup);
    if (info != 0) {
        s = vb_error_set(err, VB_ENOCONV, "SSI: the SVD of the Toeplitz matrix did not converge "
                                          "(LAPACK dgesvd info %d)",
                         (int)info);
        goto done;
    }
    w.U = U;
    w.S = S;
    for (size_t k = 0; k < n_orders; k++) {
        orders[k] = o->order_min + k * o->order_step;
        if ((s = one_order(&w, orders[k], &pl, &nper[k], err))) goto done;
    }
    s = vb_stab_build(n_orders, orders, nper, pl.f, pl.z, w.l, pl.vre, pl.vim, &o->tol, &out->stab,
                      err);
    if (!s) s = take_selected(o, out, err);
done:
    free_ws(&w);
    free(T);
    free(U);
    free(S);
    free(sup);
    free(orders);
    free(nper);
    free(pl.f);
    free(pl.z);
    free(pl.vre);
    free(pl.vim);
    return s;
}
