/*
 * ema_lsce.c: poles of an FRF set by the least-squares complex exponential
 * method (Brown, Allemang, Zimmerman & Mergeay, "Parameter estimation
 * techniques for modal analysis", SAE 790221, 1979; Maia & Silva,
 * Theoretical and Experimental Modal Analysis, 1997, sec. 4.7.3).
 *
 * Impulse responses. The band's N_b lines f_lo + k df are taken as a
 * baseband spectrum: each FRF's complex impulse response is
 *     h_c[t] = sum_{k<N_b} H_c(f_lo + k df) exp(i 2 pi k t / N),  N = 2 N_b,
 * an inverse FFT (FFTW, unnormalised; the scale changes no pole) of the band
 * padded with N_b zero lines, with the sampling time dt = 1 / (N df). This
 * is the band-limited IRF: a mode at s gives the decaying exponential
 * exp((s - i w_lo) t), the pole shifted down by the band's start
 * w_lo = 2 pi f_lo, which is brought back below. The padding puts the band
 * in the upper half plane of z (arg z in [0, pi)), so poles just below the
 * band come out at small negative angles instead of wrapping round. The
 * band's edges cut every modal term (the FRF times a rectangle: the IRF is
 * the exponential smeared by the rectangle's kernel), and the conjugate
 * poles lie outside the band: both are left to the extra poles of an
 * over-specified order, so LSCE needs higher orders than LSCF for the same
 * accuracy (tests/data/README.md gives the figures).
 *
 * Linear prediction. For model order n, complex coefficients a_j with
 * a_n = 1 and
 *     sum_{j<=n} a_j h_c[t + j] = 0,  t < N_r,  every FRF c,
 * one least-squares system of the stacked Hankel rows of all FRFs. Only the
 * first half of each IRF is used (t + j < N_b: the causal part, before the
 * acausal tail of the band cut wraps round), with the same rows
 * N_r = N_b - n_max for every order, so the Gram matrix
 *     G(j, l) = sum_c sum_{t<N_r} conj(h_c[t+j]) h_c[t+l],  j, l <= n_max
 * is built once and order n solves its leading block,
 *     G[0:n, 0:n] a = -G[0:n, n]
 * (zposv; zgelsd, minimum norm, when it is numerically singular). G is
 * Hankel-structured: its first row is summed directly and the rest follows
 * from G(j+1, l+1) = G(j, l) + conj(h[N_r+j]) h[N_r+l] - conj(h[j]) h[l].
 *
 * Poles. The roots z of sum_j a_j z^j (the eigenvalues of its companion
 * matrix, zgeev) give
 *     s = ln(z) / dt + i w_lo,
 * kept when Im s > 0, finite and with |s| / 2 pi in the band less 2.5 % of
 * its width at either edge (but not at a lower edge at 0 Hz): the cut at
 * an edge is fitted by computational poles just inside it that stay put from
 * order to order, so the stabilisation diagram would take them for modes
 * (measured: three of them within 2.3 % of the top of a 5-100 Hz band at
 * 40 dB). Choose a band that leaves that room around the modes.
 * Model order n gives n roots, so at most n poles (complex coefficients: no conjugate pairs, the
 * IRF holds only the band's positive frequencies). No participation vectors (part_* NULL).
 *
 * Validated (tests/ident/test_ema_lsce.c): noise-free modal sums (one and
 * two references, close modes) and a vibra model's FRFs give the poles to
 * the tolerances stated there at the stated orders; 40 dB noise gives
 * every mode a pole within 0.1 % in frequency and 5 % in damping; bad sizes
 * and every failed allocation are reported.
 */
#include <complex.h> /* before fftw3.h: fftw_complex is then double complex */
#include <fftw3.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/fftw_lock_internal.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"

#define PI 3.14159265358979323846
/* Poles closer than this fraction of the band's width to one of its edges are
 * dropped (see "Poles"). */
#define EDGE_GUARD 0.025
/* Reciprocal condition under which zgelsd treats singular values as zero. */
#define RCOND 1e-13

typedef struct lsce_ws {
    size_t nb, nfft, nc, nr, nmax, n1; /* n1 = nmax + 1 */
    double complex *h;                 /* nc x nb: the first half of each IRF */
    double complex *G;                 /* n1 x n1 */
    double complex *P, *Q;             /* nc x n1: h[N_r + j], h[j] */
    double complex *A, *x, *C, *w;     /* order work: nmax^2, nmax, nmax^2, nmax */
    double *sv;                        /* nmax */
} lsce_ws;

static void ws_free(lsce_ws *w)
{
    free(w->h), free(w->G), free(w->P), free(w->Q), free(w->A), free(w->x), free(w->C);
    free(w->w), free(w->sv);
}

static int ws_alloc(lsce_ws *w)
{
    size_t n1 = w->n1, m = w->nmax;
    w->h = vb_malloc(w->nc * w->nb * sizeof(double complex));
    w->G = vb_malloc(n1 * n1 * sizeof(double complex));
    w->P = vb_malloc(w->nc * n1 * sizeof(double complex));
    w->Q = vb_malloc(w->nc * n1 * sizeof(double complex));
    w->A = vb_malloc(m * m * sizeof(double complex));
    w->x = vb_malloc(m * sizeof(double complex));
    w->C = vb_malloc(m * m * sizeof(double complex));
    w->w = vb_malloc(m * sizeof(double complex));
    w->sv = vb_malloc(m * sizeof(double));
    return w->h && w->G && w->P && w->Q && w->A && w->x && w->C && w->w && w->sv ? VB_OK
                                                                                 : VB_ENOMEM;
}

/* The IRFs' first halves, scaled by 1 / max |H| (FFTW backward, unnormalised). */
static int impulse_responses(lsce_ws *w, const vb_frfset *set, size_t k_lo)
{
    fftw_complex *buf = fftw_alloc_complex(w->nfft);
    if (!buf) return VB_ENOMEM;
    fftw_plan plan = vb_fftw_plan_dft_1d((int)w->nfft, buf, buf, FFTW_BACKWARD, FFTW_ESTIMATE);
    if (!plan) {
        fftw_free(buf);
        return VB_ENOMEM;
    }
    double big = 0;
    for (size_t c = 0; c < w->nc; c++)
        for (size_t k = 0; k < w->nb; k++)
            big = fmax(big, hypot(set->re[c * set->n_freq + k_lo + k],
                                  set->im[c * set->n_freq + k_lo + k]));
    double scale = 1 / (big * (double)w->nb);
    for (size_t c = 0; c < w->nc; c++) {
        const double *re = set->re + c * set->n_freq + k_lo, *im = set->im + c * set->n_freq + k_lo;
        for (size_t k = 0; k < w->nfft; k++) {
            buf[k] = k < w->nb ? CMPLX(re[k] * scale, im[k] * scale) : 0;
        }
        fftw_execute(plan);
        for (size_t t = 0; t < w->nb; t++)
            w->h[c * w->nb + t] = buf[t];
    }
    vb_fftw_destroy_plan(plan);
    fftw_free(buf);
    return VB_OK;
}

/* G by its first row and the Hankel recurrence (column-major, both triangles). */
static void gram(lsce_ws *w)
{
    size_t n1 = w->n1, nr = w->nr, nc = w->nc, nb = w->nb;
    for (size_t l = 0; l < n1; l++) {
        double complex g = 0;
        for (size_t c = 0; c < nc; c++) {
            const double complex *h = w->h + c * nb;
            for (size_t t = 0; t < nr; t++)
                g += conj(h[t]) * h[t + l];
        }
        w->G[l * n1] = g;
    }
    for (size_t c = 0; c < nc; c++)
        for (size_t j = 0; j + 1 < n1; j++) {
            w->P[j * nc + c] = w->h[c * nb + nr + j];
            w->Q[j * nc + c] = w->h[c * nb + j];
        }
    for (size_t j = 0; j + 1 < n1; j++)
        for (size_t l = j; l + 1 < n1; l++) {
            double complex d = 0;
            for (size_t c = 0; c < nc; c++)
                d += conj(w->P[j * nc + c]) * w->P[l * nc + c] -
                     conj(w->Q[j * nc + c]) * w->Q[l * nc + c];
            w->G[(l + 1) * n1 + j + 1] = w->G[l * n1 + j] + d;
        }
    for (size_t l = 0; l < n1; l++)
        for (size_t j = l + 1; j < n1; j++)
            w->G[l * n1 + j] = conj(w->G[j * n1 + l]);
}

static int solve_order(lsce_ws *w, size_t n, double dt, double w_shift, double w_lo, double w_hi,
                       ema_order_poles *out, vb_error *err)
{
    size_t n1 = w->n1;
    for (size_t l = 0; l < n; l++) {
        memcpy(w->A + l * n, w->G + l * n1, n * sizeof(double complex));
        w->x[l] = -w->G[n * n1 + l];
    }
    lapack_complex_double *A = (lapack_complex_double *)w->A, *x = (lapack_complex_double *)w->x;
    if (LAPACKE_zposv(LAPACK_COL_MAJOR, 'U', (int)n, 1, A, (int)n, x, (int)n) != 0) {
        for (size_t l = 0; l < n; l++) {
            memcpy(w->A + l * n, w->G + l * n1, n * sizeof(double complex));
            w->x[l] = -w->G[n * n1 + l];
        }
        lapack_int rank;
        if (LAPACKE_zgelsd(LAPACK_COL_MAJOR, (int)n, (int)n, 1, A, (int)n, x, (int)n, w->sv, RCOND,
                           &rank) != 0)
            return vb_error_set(err, VB_ELAPACK, "LSCE order %zu: the least-squares solve failed",
                                n);
    }
    memset(w->C, 0, n * n * sizeof(double complex));
    for (size_t i = 0; i + 1 < n; i++)
        w->C[(i + 1) * n + i] = 1;
    for (size_t j = 0; j < n; j++)
        w->C[j * n + n - 1] = -w->x[j];
    if (LAPACKE_zgeev(LAPACK_COL_MAJOR, 'N', 'N', (int)n, (lapack_complex_double *)w->C, (int)n,
                      (lapack_complex_double *)w->w, NULL, 1, NULL, 1) != 0)
        return vb_error_set(err, VB_ELAPACK,
                            "LSCE order %zu: the companion eigenproblem did not converge", n);
    size_t m = 0;
    for (size_t e = 0; e < n; e++) {
        double complex s = clog(w->w[e]) / dt + I * w_shift;
        if (isfinite(creal(s)) && isfinite(cimag(s)) && cimag(s) > 0 && cabs(s) >= w_lo &&
            cabs(s) <= w_hi)
            w->w[m++] = s;
    }
    for (size_t i = 1; i < m; i++) /* by |s| */
        for (size_t j = i; j > 0 && cabs(w->w[j - 1]) > cabs(w->w[j]); j--) {
            double complex t = w->w[j];
            w->w[j] = w->w[j - 1], w->w[j - 1] = t;
        }
    out->n = m;
    if (!m) return VB_OK;
    out->s_re = vb_malloc(m * sizeof(double));
    out->s_im = vb_malloc(m * sizeof(double));
    if (!out->s_re || !out->s_im) return VB_ENOMEM;
    for (size_t i = 0; i < m; i++)
        out->s_re[i] = creal(w->w[i]), out->s_im[i] = cimag(w->w[i]);
    return VB_OK;
}

static int check_sizes(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_orders,
                       const size_t *orders, size_t *nmax, vb_error *err)
{
    if (!set || !orders || !n_orders || k_hi > set->n_freq || k_lo >= k_hi)
        return vb_error_set(err, VB_EINVAL, "LSCE: no band or no model order");
    *nmax = 0;
    for (size_t i = 0; i < n_orders; i++) {
        if (orders[i] < 1) return vb_error_set(err, VB_EINVAL, "LSCE: model order 0");
        if (orders[i] > *nmax) *nmax = orders[i];
    }
    size_t nb = k_hi - k_lo, nc = set->n_out * set->n_ref;
    if (nb < 2 * *nmax + 1)
        return vb_error_set(err, VB_EINVAL,
                            "LSCE model order %zu needs at least %zu lines in the band; it has %zu",
                            *nmax, 2 * *nmax + 1, nb);
    if (nc * (nb - *nmax) < *nmax)
        return vb_error_set(err, VB_EINVAL,
                            "LSCE model order %zu needs at least %zu impulse-response rows; the "
                            "band gives %zu",
                            *nmax, *nmax, nc * (nb - *nmax));
    double df = nb > 1 ? set->freq_hz[k_lo + 1] - set->freq_hz[k_lo] : 0;
    if (!(df > 0)) return vb_error_set(err, VB_EINVAL, "LSCE: the grid's spacing is not positive");
    return VB_OK;
}

int ema_lsce_poles(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_orders,
                   const size_t *orders, ema_order_poles *per, vb_error *err)
{
    size_t nmax = 0;
    int st = check_sizes(set, k_lo, k_hi, n_orders, orders, &nmax, err);
    if (st) return st;
    double big = 0;
    for (size_t c = 0; c < set->n_out * set->n_ref; c++)
        for (size_t k = k_lo; k < k_hi; k++)
            big =
                fmax(big, fabs(set->re[c * set->n_freq + k]) + fabs(set->im[c * set->n_freq + k]));
    if (!(big > 0)) return vb_error_set(err, VB_EINVAL, "LSCE: every FRF is zero in the band");
    lsce_ws w = {.nb = k_hi - k_lo, .nc = set->n_out * set->n_ref, .nmax = nmax, .n1 = nmax + 1};
    w.nfft = 2 * w.nb, w.nr = w.nb - nmax;
    double df = (set->freq_hz[k_hi - 1] - set->freq_hz[k_lo]) / (double)(w.nb - 1);
    double dt = 1 / ((double)w.nfft * df), w_lo = 2 * PI * set->freq_hz[k_lo];
    double guard = EDGE_GUARD * 2 * PI * (set->freq_hz[k_hi - 1] - set->freq_hz[k_lo]);
    double w_hi = 2 * PI * set->freq_hz[k_hi - 1] - guard;
    w_lo += guard * (set->freq_hz[k_lo] > 0); /* no edge effect at 0 Hz */
    if ((st = ws_alloc(&w)) != VB_OK || (st = impulse_responses(&w, set, k_lo)) != VB_OK) {
        st = vb_error_set(err, VB_ENOMEM, "LSCE: out of memory");
        goto done;
    }
    gram(&w);
    for (size_t i = 0; i < n_orders; i++) {
        st = solve_order(&w, orders[i], dt, 2 * PI * set->freq_hz[k_lo], w_lo, w_hi, &per[i], err);
        if (st == VB_ENOMEM) vb_error_set(err, st, "LSCE: out of memory");
        if (st) goto done;
    }
done:
    ws_free(&w);
    return st;
}
