/*
 * oma_fdd.c: frequency-domain decomposition and its enhanced variant
 * (vibra/ident/oma.h, VB_OMA_FDD and VB_OMA_EFDD).
 *
 * Cross-spectral density matrix (Welch): segments of nfft samples, hop
 * nfft - round(overlap nfft), mean removed, periodic Hann window w; per
 * segment X_a(k) = sum_n w_n x_a(n) e^{-2 pi i k n / nfft} (FFTW r2c,
 * unnormalised) and
 *   G_ab(f_k) = c_k / (fs S2 P) sum_segments X_a(k) conj(X_b(k)),
 * S2 = sum w_n^2, P segments, c_k = 2 (one-sided) but 1 at DC and Nyquist:
 * a one-sided PSD matrix in unit^2/Hz, Hermitian and positive semidefinite,
 * so its singular values are its eigenvalues (LAPACK zheev), s_1 >= s_2 ...
 * and the first singular vector u_1 is the eigenvector of the largest.
 *
 * FDD peaks: local maxima of s_1 inside the band whose prominence ratio
 * s_1(peak) / base >= peak_prominence, where base is the higher of the two
 * lowest values of s_1 between the peak and the nearest higher line on each
 * side (or the band edge) - the topographic prominence of
 * scipy.signal.peak_prominences, taken as a ratio since s_1 spans decades.
 * With n_modes_max > 0 the highest n_modes_max peaks are kept. Frequency:
 * the peak line refined by a parabola through ln s_1 at the three lines
 * around it. Shape: u_1 at the peak line. FDD damping: half the half-power
 * bandwidth of s_1 (the lines where s_1 falls to s_1(peak) / 2, linearly
 * interpolated) over the peak frequency: rough, biased upward by the
 * window's leakage (Brincker & Ventura 2015, section 10.3); omitted when s_1
 * rises again before falling to half power.
 *
 * EFDD (Brincker, Ventura & Andersen 2001; Brincker & Ventura 2015,
 * section 10.3.2): the SDOF bell is the run of lines around the peak whose
 * u_1 has MAC >= bell_mac with the peak's; s_1 on the bell (zero elsewhere)
 * goes back to the time domain by an inverse real FFT of length nfft, which
 * gives the bell's autocorrelation r(tau). The Hann window multiplied every
 * segment, so the estimate is the true correlation times the window's
 * normalised autocorrelation rw(tau) = sum_n w_n w_{n+tau} / S2; r is
 * divided by rw (lags below nfft / 2 only). An SDOF correlation
 * e^{-zeta w tau}(cos w_d tau + zeta/sqrt(1 - zeta^2) sin w_d tau) has its
 * extrema exactly at w_d tau = k pi with magnitudes e^{-k delta / 2}, delta
 * the logarithmic decrement: a least-squares line through ln|r_k| against k
 * over the extrema k = 0, 1, ... gives delta and zeta = delta / sqrt(4 pi^2
 * + delta^2). The extrema used: from lag 0 while |r_k| >= 0.3 r_0 and at
 * most 20 (10 cycles), at least 4: the first cycles carry the bell's energy,
 * later ones are dominated by the estimate's noise and the ripple that
 * cutting the bell at its edges adds (both grow relative to the decaying
 * envelope). The damped frequency is 1 / (2 x the slope of a line through
 * the zero-crossing times of r, linearly interpolated, against their index)
 * over the same lags, f_n = f_d / sqrt(1 - zeta^2).
 */
#include <complex.h>
#include <fftw3.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/fftw_lock_internal.h"
#include "base/util_internal.h"
#include "ident/oma_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/mac.h"
#include "vibra/signal/window.h"

#define EFDD_FLOOR      0.3 /* extrema used while |r| >= EFDD_FLOOR r(0) */
#define EFDD_MAX_EXTREMA 20 /* at most 10 cycles */
#define EFDD_MIN_EXTREMA 4
#define FDD_DOMINANCE   10.0 /* a peak needs s_1 >= 10 s_2 there */

typedef struct fdd_work {
    size_t n_ch, nfft, k_lo, n_lines;
    double df;
    double *win;          /* nfft */
    double complex *G;    /* n_lines blocks of n_ch x n_ch */
    double complex *U1;   /* n_lines x n_ch: u_1 per line, line q at U1 + q n_ch */
    double *s1;           /* = out->sv (first row) */
} fdd_work;

static void fdd_work_free(fdd_work *w)
{
    free(w->win);
    free(w->G);
    free(w->U1);
}

/* Sum X X^H over the segments into w->G; scale to the one-sided PSD. */
static int welch(const vb_signal *sig, const vb_oma_opts *o, fdd_work *w, vb_error *err)
{
    size_t N = w->nfft, nc = w->n_ch, nl = w->n_lines;
    size_t ov = (size_t)floor(o->overlap * (double)N + 0.5), hop = ov >= N ? 1 : N - ov;
    double *in = fftw_malloc(N * sizeof *in);
    fftw_complex *X = fftw_malloc((N / 2 + 1) * sizeof *X);
    double complex *Xb = vb_calloc(nl * nc, sizeof *Xb);
    fftw_plan p = in && X ? vb_fftw_plan_r2c_1d((int)N, in, X, FFTW_ESTIMATE) : NULL;
    int s = VB_OK;
    if (!in || !X || !Xb || !p) {
        s = vb_error_set(err, VB_ENOMEM, "out of memory");
        goto done;
    }
    size_t count = 0;
    for (size_t st = 0; st + N <= sig->n_samples; st += hop, count++) {
        for (size_t c = 0; c < nc; c++) {
            const double *x = vb_signal_channel(sig, c) + st;
            double mean = 0;
            for (size_t i = 0; i < N; i++)
                mean += x[i];
            mean /= (double)N;
            for (size_t i = 0; i < N; i++)
                in[i] = (x[i] - mean) * w->win[i];
            fftw_execute(p);
            for (size_t q = 0; q < nl; q++)
                Xb[c * nl + q] = X[w->k_lo + q]; /* fftw_complex is double complex after complex.h */
        }
        for (size_t q = 0; q < nl; q++) {
            double complex *G = w->G + q * nc * nc;
            for (size_t b = 0; b < nc; b++) {
                double complex xb = conj(Xb[b * nl + q]);
                for (size_t a = 0; a < nc; a++)
                    G[a + b * nc] += Xb[a * nl + q] * xb;
            }
        }
    }
    double s2 = 0;
    for (size_t i = 0; i < N; i++)
        s2 += w->win[i] * w->win[i];
    for (size_t q = 0; q < nl; q++) {
        size_t k = w->k_lo + q;
        double c = (k == 0 || 2 * k == N ? 1.0 : 2.0) / (sig->fs_hz * s2 * (double)count);
        for (size_t e = 0; e < nc * nc; e++)
            w->G[q * nc * nc + e] *= c;
    }
done:
    vb_fftw_destroy_plan(p);
    fftw_free(in);
    fftw_free(X);
    free(Xb);
    return s;
}

/* Singular values (eigenvalues, descending) and u_1 of every line. */
static int decompose(fdd_work *w, vb_oma_result *out, vb_error *err)
{
    size_t nc = w->n_ch, nl = w->n_lines;
    double complex *a = vb_malloc(nc * nc * sizeof *a);
    double *ev = vb_malloc(nc * sizeof *ev);
    int s = VB_OK;
    if (!a || !ev) {
        s = vb_error_set(err, VB_ENOMEM, "out of memory");
        goto done;
    }
    for (size_t q = 0; q < nl; q++) {
        memcpy(a, w->G + q * nc * nc, nc * nc * sizeof *a);
        lapack_int info = LAPACKE_zheev(LAPACK_COL_MAJOR, 'V', 'U', (lapack_int)nc, a,
                                        (lapack_int)nc, ev);
        if (info != 0) {
            s = vb_error_set(err, VB_ELAPACK,
                             "the eigenproblem of the spectral matrix at %g Hz failed (LAPACK "
                             "zheev info %d)",
                             (double)(w->k_lo + q) * w->df, (int)info);
            goto done;
        }
        for (size_t j = 0; j < nc; j++)
            out->sv[j * nl + q] = ev[nc - 1 - j] > 0 ? ev[nc - 1 - j] : 0.0;
        memcpy(w->U1 + q * nc, a + (nc - 1) * nc, nc * sizeof *a);
    }
done:
    free(a);
    free(ev);
    return s;
}

static double u1_mac(const fdd_work *w, size_t q, size_t r)
{
    double re1[64], im1[64], re2[64], im2[64];
    size_t nc = w->n_ch;
    if (nc > 64) { /* long records of many channels: direct formula */
        double complex num = 0;
        double n1 = 0, n2 = 0;
        for (size_t c = 0; c < nc; c++) {
            double complex x = w->U1[q * nc + c], y = w->U1[r * nc + c];
            num += conj(x) * y;
            n1 += creal(x * conj(x));
            n2 += creal(y * conj(y));
        }
        return n1 > 0 && n2 > 0 ? creal(num * conj(num)) / (n1 * n2) : 0.0;
    }
    for (size_t c = 0; c < nc; c++) {
        re1[c] = creal(w->U1[q * nc + c]);
        im1[c] = cimag(w->U1[q * nc + c]);
        re2[c] = creal(w->U1[r * nc + c]);
        im2[c] = cimag(w->U1[r * nc + c]);
    }
    return vb_mac(nc, re1, im1, re2, im2);
}

/* Prominence ratio of the peak at line q of s (n lines, already smoothed). */
static double prominence(const double *s, size_t n, size_t q)
{
    double lb = s[q], rb = s[q];
    for (size_t i = q; i-- > 0 && s[i] <= s[q];)
        if (s[i] < lb) lb = s[i];
    for (size_t i = q + 1; i < n && s[i] <= s[q]; i++)
        if (s[i] < rb) rb = s[i];
    double base = lb > rb ? lb : rb;
    return base > 0 ? s[q] / base : INFINITY;
}

typedef struct peak {
    size_t q;
    double height;
} peak;

static int by_height(const void *a, const void *b)
{
    double x = ((const peak *)a)->height, y = ((const peak *)b)->height;
    return (x < y) - (x > y);
}

/* The accepted peaks' lines into *pk (vb_malloc'ed), count *np. */
static int pick(const fdd_work *w, const vb_oma_opts *o, peak **pk, size_t *np, vb_error *err)
{
    size_t n = w->n_lines, m = 0;
    double *s = vb_malloc(n * sizeof *s);
    *pk = vb_malloc((n / 2 + 1) * sizeof **pk);
    if (!*pk || !s) {
        free(s);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t q = 0; q < n; q++) /* [1 2 1] / 4, the edges repeated */
        s[q] = 0.25 * (w->s1[q ? q - 1 : q] + 2 * w->s1[q] + w->s1[q + 1 < n ? q + 1 : q]);
    const double *u = w->s1;
    for (size_t c = 1; c + 1 < n; c++) {
        if (!(s[c] > s[c - 1] && s[c] >= s[c + 1]) || prominence(s, n, c) < o->peak_prominence)
            continue;
        size_t q = c; /* the raw s_1's highest line next to the smoothed peak */
        if (u[c - 1] > u[q]) q = c - 1;
        if (u[c + 1] > u[q]) q = c + 1;
        if (q < 1 || q + 1 >= n || u[q] < FDD_DOMINANCE * u[n + q]) continue;
        (*pk)[m++] = (peak){q, u[q]};
    }
    free(s);
    qsort(*pk, m, sizeof **pk, by_height);
    if (o->n_modes_max && m > o->n_modes_max) m = o->n_modes_max;
    *np = m;
    if (!m)
        return vb_error_set(err, VB_ENOCONV,
                            "no peak of the first singular value in %g:%g Hz with prominence "
                            ">= %g",
                            (double)w->k_lo * w->df, (double)(w->k_lo + n - 1) * w->df,
                            o->peak_prominence);
    return VB_OK;
}

/* Peak frequency: the vertex of a least-squares parabola through ln s_1
 * over the contiguous lines around q where s_1 >= s_1(q) / 2 (at least the
 * three lines q - 1 .. q + 1). */
static double refine(const fdd_work *w, size_t q)
{
    const double *s = w->s1;
    size_t a = q, b = q;
    while (a > 0 && s[a - 1] >= 0.5 * s[q] && s[a - 1] <= s[q])
        a--;
    while (b + 1 < w->n_lines && s[b + 1] >= 0.5 * s[q] && s[b + 1] <= s[q])
        b++;
    if (a == q) a = q - 1;
    if (b == q) b = q + 1;
    double m[3][3] = {{0}}, r[3] = {0};
    for (size_t i = a; i <= b; i++) {
        if (!(s[i] > 0)) return (double)(w->k_lo + q) * w->df;
        double x = (double)i - (double)q, y = log(s[i]), p[3] = {1, x, x * x};
        for (size_t j = 0; j < 3; j++) {
            r[j] += p[j] * y;
            for (size_t k = 0; k < 3; k++)
                m[j][k] += p[j] * p[k];
        }
    }
    /* Cramer's rule on the 3 x 3 normal equations */
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    double d1 = m[0][0] * (r[1] * m[2][2] - m[1][2] * r[2]) - r[0] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                m[0][2] * (m[1][0] * r[2] - r[1] * m[2][0]);
    double d2 = m[0][0] * (m[1][1] * r[2] - r[1] * m[2][1]) - m[0][1] * (m[1][0] * r[2] - r[1] * m[2][0]) +
                r[0] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    double x = 0;
    if (det != 0 && d2 / det < 0) x = -0.5 * d1 / d2;
    if (!(x >= (double)a - (double)q && x <= (double)b - (double)q)) x = 0;
    return ((double)(w->k_lo + q) + x) * w->df;
}

/* FDD damping by the half-power band of s_1; NaN when it does not close. */
static double half_power_zeta(const fdd_work *w, size_t q, double f0)
{
    const double *s = w->s1;
    double half = 0.5 * s[q], fl = NAN, fr = NAN;
    for (size_t i = q; i-- > 0;) {
        if (s[i] > s[q]) break;
        if (s[i] <= half) {
            fl = ((double)(w->k_lo + i) + (half - s[i]) / (s[i + 1] - s[i])) * w->df;
            break;
        }
    }
    for (size_t i = q + 1; i < w->n_lines; i++) {
        if (s[i] > s[q]) break;
        if (s[i] <= half) {
            fr = ((double)(w->k_lo + i) - (half - s[i]) / (s[i - 1] - s[i])) * w->df;
            break;
        }
    }
    return isfinite(fl) && isfinite(fr) && f0 > 0 ? (fr - fl) / (2 * f0) : NAN;
}

/* Least-squares slope of y against x (n points). */
static double slope(size_t n, const double *x, const double *y)
{
    double mx = 0, my = 0, sxy = 0, sxx = 0;
    for (size_t i = 0; i < n; i++) {
        mx += x[i];
        my += y[i];
    }
    mx /= (double)n;
    my /= (double)n;
    for (size_t i = 0; i < n; i++) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
    }
    return sxx > 0 ? sxy / sxx : NAN;
}

typedef struct efdd_ws {
    double *r, *rw;     /* nfft, nfft / 2 */
    fftw_complex *spec; /* nfft / 2 + 1 */
    fftw_plan plan;
    double kx[EFDD_MAX_EXTREMA + 1], lx[EFDD_MAX_EXTREMA + 1];
    double kz[EFDD_MAX_EXTREMA + 1], tz[EFDD_MAX_EXTREMA + 1];
} efdd_ws;

/* EFDD damping and frequency of the peak at line q (into *zeta, *f). */
static void efdd_one(const fdd_work *w, const vb_oma_opts *o, efdd_ws *e, size_t q, double *zeta,
                     double *f)
{
    size_t N = w->nfft, lo = q, hi = q, half = N / 2;
    while (lo > 0 && u1_mac(w, lo - 1, q) >= o->bell_mac)
        lo--;
    while (hi + 1 < w->n_lines && u1_mac(w, hi + 1, q) >= o->bell_mac)
        hi++;
    memset(e->spec, 0, (N / 2 + 1) * sizeof *e->spec);
    for (size_t i = lo; i <= hi; i++)
        e->spec[w->k_lo + i] = w->s1[i];
    fftw_execute(e->plan);
    double r0 = e->r[0];
    if (!(r0 > 0)) return;
    for (size_t n = 0; n < half; n++)
        e->r[n] /= e->rw[n] * r0;
    size_t nx = 1, nz = 0;
    e->kx[0] = 0;
    e->lx[0] = 0; /* ln 1 */
    for (size_t n = 1; n + 1 < half && nx <= EFDD_MAX_EXTREMA - 1; n++) {
        double a = e->r[n - 1], b = e->r[n], c = e->r[n + 1];
        if (a * b < 0 && nz <= EFDD_MAX_EXTREMA) {
            e->kz[nz] = (double)nz;
            e->tz[nz++] = (double)(n - 1) + a / (a - b);
        }
        int ext = (b > 0 && b >= a && b > c) || (b < 0 && b <= a && b < c);
        if (!ext) continue;
        double den = a - 2 * b + c, d = den != 0 ? 0.5 * (a - c) / den : 0;
        double v = fabs(b - 0.25 * (a - c) * d);
        if (v < EFDD_FLOOR && nx >= EFDD_MIN_EXTREMA) break;
        if (!(v > 0)) break;
        e->kx[nx] = (double)nx;
        e->lx[nx++] = log(v);
    }
    if (nx < EFDD_MIN_EXTREMA || nz < 2) return;
    double delta = -2 * slope(nx, e->kx, e->lx);
    double hp = slope(nz, e->kz, e->tz); /* samples per half period */
    if (!(delta > 0) || !(hp > 0)) return;
    double z = delta / sqrt(4 * VB_PI * VB_PI + delta * delta);
    *zeta = z;
    *f = 0.5 * (double)(N) * w->df / hp / sqrt(1 - z * z); /* fs = N df */
}

static int efdd_all(const fdd_work *w, const vb_oma_opts *o, const peak *pk, vb_oma_result *out,
                    vb_error *err)
{
    size_t N = w->nfft, half = N / 2;
    efdd_ws e;
    memset(&e, 0, sizeof e);
    e.r = fftw_malloc(N * sizeof *e.r);
    e.spec = fftw_malloc((N / 2 + 1) * sizeof *e.spec);
    e.rw = vb_malloc(half * sizeof *e.rw);
    e.plan = e.r && e.spec ? vb_fftw_plan_c2r_1d((int)N, e.spec, e.r, FFTW_ESTIMATE) : NULL;
    int s = VB_OK;
    if (!e.r || !e.spec || !e.rw || !e.plan) {
        s = vb_error_set(err, VB_ENOMEM, "out of memory");
        goto done;
    }
    double s2 = 0;
    for (size_t i = 0; i < N; i++)
        s2 += w->win[i] * w->win[i];
    for (size_t n = 0; n < half; n++) {
        double acc = 0;
        for (size_t i = 0; i + n < N; i++)
            acc += w->win[i] * w->win[i + n];
        e.rw[n] = acc / s2;
    }
    for (size_t j = 0; j < out->n_modes; j++) {
        double zeta = NAN, f = out->mode[j].freq_hz;
        efdd_one(w, o, &e, pk[j].q, &zeta, &f);
        out->mode[j].zeta = zeta;
        if (isfinite(zeta)) out->mode[j].freq_hz = f;
    }
done:
    vb_fftw_destroy_plan(e.plan);
    fftw_free(e.r);
    fftw_free(e.spec);
    free(e.rw);
    return s;
}

static int setup(const vb_signal *sig, const vb_oma_opts *o, fdd_work *w, vb_oma_result *out,
                 vb_error *err)
{
    w->n_ch = sig->n_channels;
    w->nfft = o->nfft;
    w->df = sig->fs_hz / (double)o->nfft;
    double hi = oma_band_hi(sig, o);
    w->k_lo = (size_t)ceil(o->band_lo_hz / w->df - 1e-9);
    size_t k_hi = (size_t)floor(hi / w->df + 1e-9);
    if (k_hi > o->nfft / 2) k_hi = o->nfft / 2;
    w->n_lines = k_hi - w->k_lo + 1;
    size_t nc = w->n_ch, nl = w->n_lines;
    w->win = vb_malloc(o->nfft * sizeof *w->win);
    w->G = vb_calloc(nl * nc * nc, sizeof *w->G);
    w->U1 = vb_calloc(nl * nc, sizeof *w->U1);
    out->n_freq = nl;
    out->n_sv = nc;
    out->freq_hz = vb_malloc(nl * sizeof *out->freq_hz);
    out->sv = vb_calloc(nl * nc, sizeof *out->sv);
    if (!w->win || !w->G || !w->U1 || !out->freq_hz || !out->sv)
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    vb_window hann = {VB_WINDOW_HANN, 0};
    vb_window_fill(&hann, o->nfft, w->win);
    for (size_t q = 0; q < nl; q++)
        out->freq_hz[q] = (double)(w->k_lo + q) * w->df;
    w->s1 = out->sv;
    return VB_OK;
}

int oma_fdd_spectra(const vb_signal *sig, const vb_oma_opts *o, vb_oma_result *out, vb_error *err)
{
    fdd_work w;
    memset(&w, 0, sizeof w);
    int s = setup(sig, o, &w, out, err);
    if (!s) s = welch(sig, o, &w, err);
    if (!s) s = decompose(&w, out, err);
    fdd_work_free(&w);
    return s;
}

int oma_fdd_run(const vb_signal *sig, const vb_oma_opts *o, vb_oma_result *out, vb_error *err)
{
    fdd_work w;
    memset(&w, 0, sizeof w);
    peak *pk = NULL;
    size_t np = 0;
    int s = setup(sig, o, &w, out, err);
    if (!s) s = welch(sig, o, &w, err);
    if (!s) s = decompose(&w, out, err);
    if (!s) s = pick(&w, o, &pk, &np, err);
    if (!s) s = oma_modes_alloc(out, np, w.n_ch, err);
    for (size_t j = 0; !s && j < np; j++) {
        vb_oma_mode *m = &out->mode[j];
        m->freq_hz = refine(&w, pk[j].q);
        m->zeta = half_power_zeta(&w, pk[j].q, m->freq_hz);
        for (size_t c = 0; c < w.n_ch; c++) {
            m->shape_re[c] = creal(w.U1[pk[j].q * w.n_ch + c]);
            m->shape_im[c] = cimag(w.U1[pk[j].q * w.n_ch + c]);
        }
    }
    if (!s && o->method == VB_OMA_EFDD) s = efdd_all(&w, o, pk, out, err);
    free(pk);
    fdd_work_free(&w);
    return s;
}
