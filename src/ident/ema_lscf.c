/*
 * ema_lscf.c: poles and participation vectors of an FRF set by the
 * poly-reference least-squares complex-frequency method in the PolyMAX style
 * (Guillaume, Verboven, Vanlanduit, Van der Auweraer & Peeters, "A
 * poly-reference implementation of the least-squares complex frequency-domain
 * estimator", IMAC 21, 2003; Peeters, Van der Auweraer, Guillaume & Leuridan,
 * "The PolyMAX frequency-domain method: a new standard for modal parameter
 * estimation?", Shock and Vibration 11, 2004, 395-409).
 *
 * Model. On the band's lines f_k (k < N_f), with the sampling time
 *     dt = 1 / (2 * 1.25 f_hi),  f_hi the band's highest line,
 * and z_k = exp(-i w_k dt) (so w_k dt runs up to 0.8 pi), every response o
 * (N_o of them) is a right matrix-fraction description over the N_i
 * references:
 *     H_o(w) (1 x N_i) = B_o(z) A(z)^-1,  B_o = sum_{j<=q} z^j beta_oj,
 *                                         A   = sum_{j<=p} z^j alpha_j,
 * beta_oj real 1 x N_i, alpha_j real N_i x N_i, alpha_p = I (the constraint
 * that fixes the scale; real coefficients make the poles come in conjugate
 * pairs). The numerator order q is the highest order of the sweep for every
 * denominator order p (see "sweep" below). The linearised equation error
 *     E_o(w_k) = B_o(z_k) - H_o(w_k) A(z_k)
 * is minimised in least squares with unity weighting (every line and FRF
 * counts the same; the FRFs are scaled together by 1 / max |H|, which
 * changes no pole).
 *
 * Normal equations. With the unknowns ordered (j, r) (coefficient j of
 * reference r), the real normal matrices are
 *     R(j,l)           =  Re sum_k e^{i th_k (j-l)}                 (q+1)^2
 *     S_o(j,(l,r))     = -Re sum_k e^{i th_k (j-l)} H_or(k)
 *     T_o((j,r),(l,c)) =  Re sum_k e^{i th_k (j-l)} conj(H_or) H_oc
 * with th_k = w_k dt. Each depends on j - l only (Toeplitz blocks), so all
 * of them come from 2q+1 sums per FRF: cosine and sine transforms of the
 * FRFs, computed as two real matrix products (dgemm of the cos/sin table
 * with the real and the imaginary parts of all FRFs at once), and the sum
 * over o of T_o from the transforms of G_k = sum_o H_o^H H_o. The numerator
 * coefficients are eliminated:
 *     M = sum_o (T_o - S_o^T R^-1 S_o),
 * with R^-1 applied through its eigen-decomposition R = V L V^T
 * (vb_eig_sym_solve); eigenvalues below 1e-9 max L are dropped, so
 * W_o = L^-1/2 V^T S_o and M = sum_o T_o - sum_o W_o^T W_o (dsyrk). R is
 * rank-deficient here by construction: the band covers 80 % of the unit
 * circle (with its mirror image), so about 20 % of the numerator basis is
 * next to zero on the band (eigenvalues falling geometrically to rounding).
 * Dropping those directions costs the fit nothing measurable; keeping the
 * ones near rounding would amplify it (eps / L_min into M).
 *
 * Sweep. M is built ONCE, for the highest order p_max; its leading block of
 * (p+1) N_i rows and columns is exactly the reduced normal matrix of
 * denominator order p with the numerator of order q = p_max (the
 * coefficients alpha_j, j > p, are zero; the numerator is eliminated over
 * its full basis). So every lower order costs one small solve and one
 * eigenvalue problem, no pass over the data: this is what makes the
 * stabilisation sweep cheap. For order p:
 *     M_ll alpha_lo = -M_lp,  alpha_lo = [alpha_0; ...; alpha_{p-1}]
 * (M_ll the leading p N_i block, M_lp the next N_i columns), by Cholesky
 * (dposv), or, when M_ll is numerically singular (noise-free data fitted
 * above its order, over-specified poly-reference orders whose matrix
 * fractions are not unique), by the pseudo-inverse from its
 * eigen-decomposition.
 * The z-domain model is not exact for a continuous-time modal model: at the
 * minimal order (2 N_modes / N_i) the poles are biased (measured: 3e-5 to
 * 6e-5 relative, tests/data/README.md), from about twice that order on they
 * are right to 5e-8 (H(w) A(z(w)) has its poles cancelled and the high
 * numerator order represents it). The Nyquist frequency of the model is put
 * 25 % above the band's top (the usual PolyMAX choice puts it at the top,
 * dt = 1 / (2 f_hi)) because the real-coefficient model forces
 * H(-w) = conj H(w), which at z = -1 joins two different values of H: a mode
 * near the band's top was then biased by 3e-4 in its pole, 5 % in its
 * damping, at every order up to 30; with the margin it converges like the
 * others.
 *
 * Poles. The block companion matrix of A^T,
 *     C = [0 I 0 ..; 0 0 I ..; ..; -alpha_0^T -alpha_1^T .. -alpha_{p-1}^T],
 * has eigenvalues z_m (dgeev, eigenvalues only), the roots of det A(z), and
 * eigenvectors [l; z l; ..; z^{p-1} l] with l^T A(z_m) = 0: their last
 * block row is the participation vector (l^T, the left null vector of A,
 * is the row of the residue B v l^T over the references). It is computed
 * directly as that null vector, the smallest right singular vector of the
 * N_i x N_i matrix A(z_m)^T (zgesvd), which costs far less than the m
 * eigenvectors of the companion. The poles are
 *     s_m = -ln(z_m) / dt,
 * kept when Im s > 0 (one of each conjugate pair; real z, i.e. real or
 * Nyquist poles, are dropped) and the undamped frequency |s| / 2 pi lies in
 * the band [f_lo, f_hi] (the model reaches 1.25 f_hi; what lies outside the
 * band is not identified by it). Model order p gives p N_i eigenvalues, so
 * at most p N_i / 2 poles (exactly that when no eigenvalue is real and all
 * fall in the band). Poles with Re s >= 0 are kept (the diagram marks them
 * unphysical). Participation vectors are scaled to unit
 * length with their largest component real and positive. Poles come in
 * increasing |s|.
 *
 * Cost: two dgemm of (q+1) x N_f by N_f x N_o N_i (the transforms), then per
 * output a (q+1)-row product and a dsyrk of rank q+1 on the ((p_max+1) N_i)^2
 * matrix, then per order an O((p N_i)^3) solve and eigenproblem. Measured
 * (bench/bench_ema.sh, 100 FRFs x 4000 lines, orders 2..80, one thread):
 * 0.12 s with one reference, 22x faster than the same algorithm in NumPy
 * and 7x faster than the BLAS calls alone of forming the normal equations
 * from the data matrices; 1.2 s with three references (13x, 3x), where the
 * per-order eigenproblems of size up to 240 dominate.
 *
 * Validated (tests/ident/test_ema_lscf.c): noise-free FRF sets of modal sums
 * (single and poly-reference, real and complex modes, two modes 0.7 %
 * apart, a mode at 97 % of the band's top) and a vibra model's FRFs give
 * every pole within 1e-4 at the minimal order, 5e-8 at twice it, 2e-6 at
 * every higher order to 40, participation vectors to MAC 1 - 1e-8; the
 * sweep equals an independent full least-squares solve of each order
 * (dgels on the unreduced equations) to 1e-10 for the stable poles (1e-8
 * for the unstable noise poles); with 40 dB noise every mode has a pole
 * within 0.1 % in frequency and 5 % in damping at every order from twice
 * the minimal one, and vb_stab_select picks exactly the physical modes.
 */
#include <cblas.h>
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/eig_sym_internal.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"

#define PI 3.14159265358979323846
/* Relative size under which an eigenvalue of R counts as zero (see "Normal
 * equations"), and one of M_ll, per row, in the pseudo-inverse fallback. */
#define GRAM_RTOL 1e-9
#define RANK_RTOL 1e-13
/* The model's Nyquist frequency over the band's top line (see "Model"). */
#define NYQUIST_MARGIN 1.25
/* cos/sin table: angle recurrence restarted from libm every this many steps. */
#define RESEED 16

typedef struct lscf_ws {
    size_t nf, no, ni, q, pmax, n; /* n = (pmax + 1) ni, M's size */
    double dt;
    double w_lo, w_hi;         /* the band, rad/s: poles with |s| outside are dropped */
    double *cs, *sn;           /* nf x (q+1): cos, sin of th_k m */
    double *a, *b;             /* (q+1) x (no ni): cos transform of Re H, sin transform of Im H */
    double *gr, *gi;           /* nf x ni^2: G_k */
    double *ta, *tb;           /* (pmax+1) x ni^2: transforms of G */
    double *R, *lam, *V, *eye; /* (q+1)^2, q+1, (q+1)^2, (q+1)^2 */
    double *S, *W;             /* (q+1) x n each */
    double *M;                 /* n x n */
    size_t rank;               /* kept eigenvalues of R */
} lscf_ws;

static void ws_free(lscf_ws *w)
{
    double *p[] = {w->cs, w->sn,  w->a, w->b,   w->gr, w->gi, w->ta, w->tb,
                   w->R,  w->lam, w->V, w->eye, w->S,  w->W,  w->M};
    for (size_t i = 0; i < sizeof p / sizeof p[0]; i++)
        free(p[i]);
}

static int ws_alloc(lscf_ws *w)
{
    size_t q1 = w->q + 1, nc = w->no * w->ni, ni2 = w->ni * w->ni;
    w->cs = vb_malloc(w->nf * q1 * sizeof(double));
    w->sn = vb_malloc(w->nf * q1 * sizeof(double));
    w->a = vb_malloc(q1 * nc * sizeof(double));
    w->b = vb_malloc(q1 * nc * sizeof(double));
    w->gr = vb_calloc(w->nf * ni2, sizeof(double));
    w->gi = vb_calloc(w->nf * ni2, sizeof(double));
    w->ta = vb_malloc((w->pmax + 1) * ni2 * sizeof(double));
    w->tb = vb_malloc((w->pmax + 1) * ni2 * sizeof(double));
    w->R = vb_malloc(q1 * q1 * sizeof(double));
    w->lam = vb_malloc(q1 * sizeof(double));
    w->V = vb_malloc(q1 * q1 * sizeof(double));
    w->eye = vb_calloc(q1 * q1, sizeof(double));
    w->S = vb_malloc(q1 * w->n * sizeof(double));
    w->W = vb_malloc(q1 * w->n * sizeof(double));
    w->M = vb_malloc(w->n * w->n * sizeof(double));
    return w->cs && w->sn && w->a && w->b && w->gr && w->gi && w->ta && w->tb && w->R && w->lam &&
                   w->V && w->eye && w->S && w->W && w->M
               ? VB_OK
               : VB_ENOMEM;
}

/* cos and sin of th_k m, m <= q: complex powers, restarted every RESEED steps. */
static void trig_table(lscf_ws *w, const double *f_hz)
{
    size_t nf = w->nf;
    for (size_t k = 0; k < nf; k++) {
        double th = 2 * PI * f_hz[k] * w->dt;
        double complex step = cexp(I * th), z = 1;
        for (size_t m = 0; m <= w->q; m++) {
            if (m % RESEED == 0) z = cexp(I * th * (double)m);
            w->cs[m * nf + k] = creal(z), w->sn[m * nf + k] = cimag(z);
            z *= step;
        }
    }
}

/* The transforms of the FRFs (a, b) and of G (ta, tb), scaled by h and h^2. */
static void transforms(lscf_ws *w, const vb_frfset *set, size_t k_lo, double h)
{
    size_t nf = w->nf, q1 = w->q + 1, nc = w->no * w->ni, ni = w->ni, no = w->no;
    const double *hr = set->re + k_lo, *hi = set->im + k_lo;
    int ld = (int)set->n_freq;
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)q1, (int)nc, (int)nf, h, w->cs,
                (int)nf, hr, ld, 0, w->a, (int)q1);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)q1, (int)nc, (int)nf, h, w->sn,
                (int)nf, hi, ld, 0, w->b, (int)q1);
    for (size_t r = 0; r < ni; r++)
        for (size_t c = 0; c < ni; c++) {
            double *gr = w->gr + (r * ni + c) * nf, *gi = w->gi + (r * ni + c) * nf;
            for (size_t o = 0; o < no; o++) {
                const double *ar = hr + (r * no + o) * set->n_freq,
                             *ai = hi + (r * no + o) * set->n_freq;
                const double *cr = hr + (c * no + o) * set->n_freq,
                             *ci = hi + (c * no + o) * set->n_freq;
                for (size_t k = 0; k < nf; k++) {
                    gr[k] += ar[k] * cr[k] + ai[k] * ci[k];
                    gi[k] += ar[k] * ci[k] - ai[k] * cr[k];
                }
            }
        }
    size_t p1 = w->pmax + 1, ni2 = ni * ni;
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)p1, (int)ni2, (int)nf, h * h, w->cs,
                (int)nf, w->gr, (int)nf, 0, w->ta, (int)p1);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)p1, (int)ni2, (int)nf, h * h, w->sn,
                (int)nf, w->gi, (int)nf, 0, w->tb, (int)p1);
}

/* R and its eigen-decomposition; w->rank the eigenvalues kept (the largest). */
static int numerator_gram(lscf_ws *w, vb_error *err)
{
    size_t q1 = w->q + 1, nf = w->nf;
    for (size_t m = 0; m < q1; m++) {
        double c = 0;
        for (size_t k = 0; k < nf; k++)
            c += w->cs[m * nf + k];
        for (size_t j = 0; j + m < q1; j++)
            w->R[j * q1 + j + m] = w->R[(j + m) * q1 + j] = c;
    }
    for (size_t j = 0; j < q1; j++)
        w->eye[j * q1 + j] = 1;
    int st = vb_eig_sym_solve(q1, w->eye, w->R, w->lam, w->V, err);
    if (st) return st;
    double tol = GRAM_RTOL * w->lam[q1 - 1];
    size_t drop = 0;
    while (drop < q1 && w->lam[drop] <= tol)
        drop++;
    w->rank = q1 - drop;
    /* V <- V L^-1/2 over the kept columns, moved to the front */
    for (size_t j = 0; j < w->rank; j++) {
        double s = 1 / sqrt(w->lam[drop + j]);
        for (size_t i = 0; i < q1; i++)
            w->V[j * q1 + i] = w->V[(drop + j) * q1 + i] * s;
    }
    return VB_OK;
}

/* Re of the transform of FRF c at lag m (negative too). */
static double lag_h(const lscf_ws *w, size_t c, long m)
{
    size_t q1 = w->q + 1, am = (size_t)labs(m);
    double a = w->a[c * q1 + am], b = w->b[c * q1 + am];
    return m >= 0 ? a - b : a + b;
}

static double lag_g(const lscf_ws *w, size_t rc, long m)
{
    size_t p1 = w->pmax + 1, am = (size_t)labs(m);
    double a = w->ta[rc * p1 + am], b = w->tb[rc * p1 + am];
    return m >= 0 ? a - b : a + b;
}

/* M = sum_o T_o - sum_o W_o^T W_o, full (both triangles). */
static void reduced_matrix(lscf_ws *w)
{
    size_t n = w->n, ni = w->ni, q1 = w->q + 1, p1 = w->pmax + 1;
    for (size_t l = 0; l < p1; l++)
        for (size_t c = 0; c < ni; c++)
            for (size_t j = 0; j < p1; j++)
                for (size_t r = 0; r < ni; r++)
                    w->M[(l * ni + c) * n + j * ni + r] = lag_g(w, r * ni + c, (long)j - (long)l);
    for (size_t o = 0; o < w->no; o++) {
        for (size_t l = 0; l < p1; l++)
            for (size_t r = 0; r < ni; r++) {
                double *col = w->S + (l * ni + r) * q1;
                for (size_t j = 0; j < q1; j++)
                    col[j] = -lag_h(w, r * w->no + o, (long)j - (long)l);
            }
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)w->rank, (int)n, (int)q1, 1, w->V,
                    (int)q1, w->S, (int)q1, 0, w->W, (int)w->rank);
        cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, (int)n, (int)w->rank, -1, w->W,
                    (int)w->rank, 1, w->M, (int)n);
    }
    for (size_t j = 0; j < n; j++)
        for (size_t i = j + 1; i < n; i++)
            w->M[j * n + i] = w->M[i * n + j];
}

/* x (m x nr) = A^+ b for a symmetric A (m x m, destroyed), b (m x nr, column-major);
 * Cholesky, or the eigen pseudo-inverse when A is not numerically positive definite. */
static int sym_solve(size_t m, size_t nr, double *A, double *b, double *work, vb_error *err)
{
    double *A0 = work, *eye = A0 + m * m, *lam = eye + m * m, *V = lam + m, *x = V + m * m;
    memcpy(A0, A, m * m * sizeof(double));
    if (LAPACKE_dposv(LAPACK_COL_MAJOR, 'U', (int)m, (int)nr, A, (int)m, b, (int)m) == 0)
        return VB_OK;
    memset(eye, 0, m * m * sizeof(double));
    for (size_t i = 0; i < m; i++)
        eye[i * m + i] = 1;
    int st = vb_eig_sym_solve(m, eye, A0, lam, V, err);
    if (st) return st;
    double tol = (double)m * RANK_RTOL * fmax(fabs(lam[0]), fabs(lam[m - 1]));
    memset(x, 0, m * nr * sizeof(double));
    for (size_t j = 0; j < m; j++) {
        if (!(lam[j] > tol)) continue;
        for (size_t c = 0; c < nr; c++) {
            double d = cblas_ddot((int)m, V + j * m, 1, b + c * m, 1) / lam[j];
            cblas_daxpy((int)m, d, V + j * m, 1, x + c * m, 1);
        }
    }
    memcpy(b, x, m * nr * sizeof(double));
    return VB_OK;
}

typedef struct order_ws {
    double *A, *x, *C, *wr, *wi, *work;
    double complex *Az, *vt; /* ni x ni: A(z)^T, its right singular vectors */
    double *sv, *superb;     /* ni each */
    size_t *idx;
} order_ws;

static void order_ws_free(order_ws *o)
{
    free(o->A), free(o->x), free(o->C), free(o->wr), free(o->wi), free(o->Az), free(o->vt);
    free(o->sv), free(o->superb);
    free(o->work), free(o->idx);
}

static int order_ws_alloc(order_ws *o, size_t m, size_t ni)
{
    o->A = vb_malloc(m * m * sizeof(double));
    o->x = vb_malloc(m * ni * sizeof(double));
    o->C = vb_malloc(m * m * sizeof(double));
    o->wr = vb_malloc(m * sizeof(double));
    o->wi = vb_malloc(m * sizeof(double));
    o->Az = vb_malloc(ni * ni * sizeof(double complex));
    o->vt = vb_malloc(ni * ni * sizeof(double complex));
    o->sv = vb_malloc(ni * sizeof(double));
    o->superb = vb_malloc(ni * sizeof(double));
    o->work = vb_malloc((3 * m * m + m + m * ni) * sizeof(double));
    o->idx = vb_malloc(m * sizeof(size_t));
    return o->A && o->x && o->C && o->wr && o->wi && o->Az && o->vt && o->sv && o->superb &&
                   o->work && o->idx
               ? VB_OK
               : VB_ENOMEM;
}

static double complex pole_of(double zr, double zi, double dt)
{
    return -clog(CMPLX(zr, zi)) / dt;
}

/* The participation vector l of root z, l^T A(z) = 0: the right singular
 * vector of A(z)^T = sum_j z^j alpha_j^T for its smallest singular value
 * (zgesvd; the same vector, up to scale, as the companion's eigenvector's
 * last block row, without computing the m eigenvectors). Unit length, the
 * largest component real and positive. */
static int participation(const lscf_ws *w, size_t m, const order_ws *o, double complex z,
                         double *l_re, double *l_im)
{
    size_t ni = w->ni, p = m / ni;
    if (ni == 1) {
        l_re[0] = 1, l_im[0] = 0;
        return VB_OK;
    }
    double complex *Az = o->Az, zj = 1;
    memset(Az, 0, ni * ni * sizeof *Az);
    for (size_t j = 0; j <= p; j++, zj *= z)
        for (size_t c = 0; c < ni; c++)
            for (size_t r = 0; r < ni; r++) /* Az(c, r) = A(z)(r, c) */
                Az[r * ni + c] += zj * (j < p ? o->x[c * m + j * ni + r] : (double)(r == c));
    if (LAPACKE_zgesvd(LAPACK_COL_MAJOR, 'N', 'A', (int)ni, (int)ni, (lapack_complex_double *)Az,
                       (int)ni, o->sv, NULL, 1, (lapack_complex_double *)o->vt, (int)ni,
                       o->superb) != 0)
        return VB_ELAPACK;
    double complex big = 0;
    for (size_t r = 0; r < ni; r++) {
        double complex v = conj(o->vt[r * ni + ni - 1]);
        if (cabs(v) > cabs(big)) big = v;
    }
    double complex scale = big != 0 ? conj(big) / cabs(big) : 1;
    for (size_t r = 0; r < ni; r++) {
        double complex v = conj(o->vt[r * ni + ni - 1]) * scale;
        l_re[r] = creal(v), l_im[r] = cimag(v);
    }
    return VB_OK;
}

/* The kept poles of the companion's eigenvalues, in increasing |s|, into out. */
static int collect(const lscf_ws *w, size_t m, const order_ws *o, ema_order_poles *out,
                   vb_error *err)
{
    size_t ni = w->ni, n = 0;
    for (size_t e = 0; e < m; e++) {
        double complex s = pole_of(o->wr[e], o->wi[e], w->dt);
        if (o->wi[e] < 0 && isfinite(creal(s)) && isfinite(cimag(s)) && cimag(s) > 0 &&
            cabs(s) >= w->w_lo && cabs(s) <= w->w_hi)
            o->idx[n++] = e;
    }
    for (size_t i = 1; i < n; i++) /* insertion sort by |s| */
        for (size_t j = i; j > 0; j--) {
            size_t a = o->idx[j - 1], b = o->idx[j];
            if (cabs(pole_of(o->wr[a], o->wi[a], w->dt)) <=
                cabs(pole_of(o->wr[b], o->wi[b], w->dt)))
                break;
            o->idx[j - 1] = b, o->idx[j] = a;
        }
    out->n = n;
    if (!n) return VB_OK;
    out->s_re = vb_malloc(n * sizeof(double));
    out->s_im = vb_malloc(n * sizeof(double));
    out->part_re = vb_malloc(n * ni * sizeof(double));
    out->part_im = vb_malloc(n * ni * sizeof(double));
    if (!out->s_re || !out->s_im || !out->part_re || !out->part_im) return VB_ENOMEM;
    for (size_t i = 0; i < n; i++) {
        size_t e = o->idx[i];
        double complex s = pole_of(o->wr[e], o->wi[e], w->dt);
        out->s_re[i] = creal(s), out->s_im[i] = cimag(s);
        int st = participation(w, m, o, CMPLX(o->wr[e], o->wi[e]), out->part_re + i * ni,
                               out->part_im + i * ni);
        if (st)
            return vb_error_set(err, VB_ELAPACK, "LSCF order %zu: the participation SVD failed",
                                m / ni);
    }
    return VB_OK;
}

/* The poles of denominator order p from the leading block of M. */
static int solve_order(const lscf_ws *w, size_t p, order_ws *o, ema_order_poles *out, vb_error *err)
{
    size_t ni = w->ni, m = p * ni, n = w->n;
    for (size_t j = 0; j < m; j++)
        memcpy(o->A + j * m, w->M + j * n, m * sizeof(double));
    for (size_t c = 0; c < ni; c++)
        for (size_t i = 0; i < m; i++)
            o->x[c * m + i] = -w->M[(m + c) * n + i];
    int st = sym_solve(m, ni, o->A, o->x, o->work, err);
    if (st) return st;
    memset(o->C, 0, m * m * sizeof(double));
    for (size_t i = 0; i + ni < m; i++)
        o->C[(i + ni) * m + i] = 1;
    for (size_t j = 0; j < p; j++) /* last block row: -alpha_j^T */
        for (size_t c = 0; c < ni; c++)
            for (size_t r = 0; r < ni; r++)
                o->C[(j * ni + c) * m + (m - ni) + r] = -o->x[r * m + j * ni + c];
    if (LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', (int)m, o->C, (int)m, o->wr, o->wi, NULL, 1, NULL,
                      1) != 0)
        return vb_error_set(err, VB_ELAPACK,
                            "LSCF order %zu: the companion eigenproblem did not converge", p);
    return collect(w, m, o, out, err);
}

static int check_sizes(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_orders,
                       const size_t *orders, size_t *pmax, vb_error *err)
{
    if (!set || !orders || !n_orders || k_hi > set->n_freq || k_lo >= k_hi)
        return vb_error_set(err, VB_EINVAL, "LSCF: no band or no model order");
    *pmax = 0;
    for (size_t i = 0; i < n_orders; i++) {
        if (orders[i] < 1) return vb_error_set(err, VB_EINVAL, "LSCF: model order 0");
        if (orders[i] > *pmax) *pmax = orders[i];
    }
    size_t nf = k_hi - k_lo, ni = set->n_ref, no = set->n_out;
    if (nf < *pmax + 2)
        return vb_error_set(err, VB_EINVAL,
                            "LSCF model order %zu needs at least %zu lines in the band; it has %zu",
                            *pmax, *pmax + 2, nf);
    if (2 * nf * no < no * (*pmax + 1) + *pmax * ni)
        return vb_error_set(err, VB_EINVAL,
                            "LSCF model order %zu needs at least %zu FRF values; the band has %zu",
                            *pmax, (no * (*pmax + 1) + *pmax * ni + 1) / 2, nf * no);
    if (!(set->freq_hz[k_hi - 1] > 0))
        return vb_error_set(err, VB_EINVAL, "LSCF: the band's highest line is at 0 Hz");
    return VB_OK;
}

static double max_abs(const vb_frfset *set, size_t k_lo, size_t k_hi)
{
    double big = 0;
    for (size_t c = 0; c < set->n_out * set->n_ref; c++)
        for (size_t k = k_lo; k < k_hi; k++)
            big = fmax(big, hypot(set->re[c * set->n_freq + k], set->im[c * set->n_freq + k]));
    return big;
}

int ema_lscf_poles(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_orders,
                   const size_t *orders, ema_order_poles *per, vb_error *err)
{
    size_t pmax = 0;
    int st = check_sizes(set, k_lo, k_hi, n_orders, orders, &pmax, err);
    if (st) return st;
    double big = max_abs(set, k_lo, k_hi);
    if (!(big > 0)) return vb_error_set(err, VB_EINVAL, "LSCF: every FRF is zero in the band");
    lscf_ws w = {.nf = k_hi - k_lo, .no = set->n_out, .ni = set->n_ref, .q = pmax, .pmax = pmax};
    w.n = (pmax + 1) * w.ni;
    w.dt = 1 / (2 * NYQUIST_MARGIN * set->freq_hz[k_hi - 1]);
    w.w_lo = 2 * PI * set->freq_hz[k_lo], w.w_hi = 2 * PI * set->freq_hz[k_hi - 1];
    order_ws o = {0};
    if ((st = ws_alloc(&w)) != VB_OK || (st = order_ws_alloc(&o, pmax * w.ni, w.ni)) != VB_OK) {
        st = vb_error_set(err, VB_ENOMEM, "LSCF: out of memory");
        goto done;
    }
    trig_table(&w, set->freq_hz + k_lo);
    transforms(&w, set, k_lo, 1 / big);
    if ((st = numerator_gram(&w, err)) != VB_OK) goto done;
    reduced_matrix(&w);
    for (size_t i = 0; i < n_orders; i++) {
        st = solve_order(&w, orders[i], &o, &per[i], err);
        if (st == VB_ENOMEM) vb_error_set(err, st, "LSCF: out of memory");
        if (st) goto done;
    }
done:
    order_ws_free(&o);
    ws_free(&w);
    return st;
}

void ema_order_poles_free(ema_order_poles *p)
{
    if (!p) return;
    free(p->s_re), free(p->s_im), free(p->part_re), free(p->part_im);
    memset(p, 0, sizeof *p);
}
