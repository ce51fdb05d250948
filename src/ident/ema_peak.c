/*
 * ema_peak.c: the single-mode methods of ema.h, peak picking and the circle
 * fit (ema_impl.h). Both start from the peaks of the power sum
 * P(f) = sum over FRFs |H(f)|^2 (vb_frfset_power_sum) in the band.
 *
 * Peaks: a line i inside the band with P[i] > P[i-1] and P[i] >= P[i+1],
 * kept when P[i] >= prominence * min(valley left, valley right), the valleys
 * being the minima reached walking down from i on either side. The largest
 * n_modes_max are kept (0: all), then sorted by frequency.
 *
 * Peak picking (Ewins, Modal Testing, 2000, sec. 4.3.2):
 *   - the peak frequency by a parabola through P at i-1, i, i+1;
 *   - the half-power points where P = P_peak / 2 (|H| down 3 dB), linearly
 *     interpolated between lines, zeta = (f_2 - f_1) / (2 f_peak); when only
 *     one side crosses before its valley, zeta = |f_side - f_peak| / f_peak;
 *     a peak with neither is dropped;
 *   - the undamped natural frequency from the peak of |H|^2: receptance
 *     peaks at f_n sqrt(1 - 2 zeta^2), mobility at f_n, accelerance at
 *     f_n / sqrt(1 - 2 zeta^2);
 *   - residues per FRF from the value at the peak line with the pole fixed:
 *     H / (i w)^p = A a + conj(A) b (a, b as in ema_lsfd.c), a 2 x 2 real
 *     system; for a normal mode in receptance this is the quadrature
 *     (imaginary) response.
 * Accuracy: frequency about df^2 / (zeta f) from the parabola, damping
 * within a few per cent when the half-power band spans >= 5 lines and the
 * modes are well separated (their bells do not overlap at half power).
 *
 * Circle fit (Kennedy & Pancu 1947; Ewins 2000, sec. 4.3.3): per mode and
 * FRF, the mobility Y = (i w)^(1-p) H of the lines within two half-power
 * widths of the peak (at least 3 either side, not past the valleys) is
 * fitted by a circle (algebraic least squares, Kasa 1976). A viscous SDOF
 * mobility runs on it as
 *   psi(w) = psi_0 - 2 atan(u),  u = (w^2 - w_r^2) / (2 zeta w_r w),
 * psi the angle about the centre, psi_0 that of the resonance point. So
 * with t_k = tan((psi_0 - psi_k) / 2): w_k^2 = w_r^2 + (2 zeta w_r) w_k t_k,
 * linear in (w_r^2, 2 zeta w_r) for a given psi_0; psi_0 is found by a
 * golden-section search on the residual within 60 degrees of the angle at
 * the largest angular spacing (the classical estimate of the resonance).
 * The mode's f and zeta are the means over the FRFs weighted by the squared
 * diameters; the residues then follow from the modal part of each circle at
 * resonance, D e^{i psi_0} = i w_r (A a + conj(A) b), with that pole.
 *
 * Validated (tests/ident/test_ema_peak.c) on closed-form FRF sets of
 * well-separated modes: tolerances stated in the test.
 */
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559
#define GOLDEN 0.6180339887498948482
#define PI_    3.1415926535897932384626433832795

typedef struct peak {
    size_t i;       /* line index in the set */
    size_t lo, hi;  /* valleys either side (lines) */
    double p;       /* P at the peak line */
    double f, zeta; /* interpolated peak frequency, half-power damping */
} peak;

static int by_power(const void *a, const void *b)
{
    double x = ((const peak *)a)->p, y = ((const peak *)b)->p;
    return x < y ? 1 : x > y ? -1 : 0;
}

static int by_line(const void *a, const void *b)
{
    size_t x = ((const peak *)a)->i, y = ((const peak *)b)->i;
    return x < y ? -1 : x > y;
}

/* Crossing of half power between the peak i and the valley v (step dir). */
static int half_crossing(const double *P, const double *f, size_t i, size_t v, int dir, double h,
                         double *fx)
{
    for (size_t j = i; j != v;) {
        size_t n = dir > 0 ? j + 1 : j - 1;
        if (P[n] <= h) {
            double t = (P[j] - h) / (P[j] - P[n]);
            *fx = f[j] + t * (f[n] - f[j]);
            return 1;
        }
        j = n;
    }
    return 0;
}

static int half_power(const double *P, const double *f, peak *pk)
{
    double h = pk->p / 2, f1 = 0, f2 = 0;
    int l = half_crossing(P, f, pk->i, pk->lo, -1, h, &f1);
    int r = half_crossing(P, f, pk->i, pk->hi, +1, h, &f2);
    if (l && r)
        pk->zeta = (f2 - f1) / (2 * pk->f);
    else if (l || r)
        pk->zeta = fabs((l ? f1 : f2) - pk->f) / pk->f;
    else
        return 0;
    return pk->zeta > 0 && pk->zeta < 1;
}

static void refine(const double *P, const double *f, peak *pk)
{
    size_t i = pk->i;
    double den = P[i - 1] - 2 * P[i] + P[i + 1], d = 0;
    if (den < 0) d = 0.5 * (P[i - 1] - P[i + 1]) / den;
    if (d > 0.5) d = 0.5;
    if (d < -0.5) d = -0.5;
    pk->f = f[i] + d * (f[i + 1] - f[i]);
}

/* The peaks of P on [k_lo, k_hi) into *out (vb_malloc'ed), *n of them. */
static int find_peaks(const vb_frfset *set, const double *P, size_t k_lo, size_t k_hi,
                      const vb_ema_opts *o, peak **out, size_t *n, vb_error *err)
{
    size_t cap = (k_hi - k_lo) / 2 + 1, cnt = 0;
    peak *pk = vb_calloc(cap, sizeof *pk);
    if (!pk) return vb_error_set(err, VB_ENOMEM, "out of memory");
    const double *f = set->freq_hz;
    for (size_t i = k_lo + 1; i + 1 < k_hi; i++) {
        if (!(P[i] > P[i - 1] && P[i] >= P[i + 1])) continue;
        size_t lo = i, hi = i;
        while (lo > k_lo && P[lo - 1] <= P[lo])
            lo--;
        while (hi + 1 < k_hi && P[hi + 1] <= P[hi])
            hi++;
        double valley = P[lo] < P[hi] ? P[lo] : P[hi];
        if (!(P[i] >= o->peak_prominence * valley) || !(P[i] > 0)) continue;
        peak c = {i, lo, hi, P[i], 0, 0};
        refine(P, f, &c);
        if (half_power(P, f, &c)) pk[cnt++] = c;
    }
    qsort(pk, cnt, sizeof *pk, by_power);
    if (o->n_modes_max && cnt > o->n_modes_max) cnt = o->n_modes_max;
    qsort(pk, cnt, sizeof *pk, by_line);
    *out = pk;
    *n = cnt;
    if (cnt == 0) {
        free(pk);
        *out = NULL;
        return vb_error_set(err, VB_ENOCONV,
                            "no resonance peak in %g..%g Hz (a peak must stand %g times above "
                            "its lower neighbouring valley in the sum of |H|^2 and show a "
                            "half-power point)",
                            f[k_lo], f[k_hi - 1], o->peak_prominence);
    }
    return VB_OK;
}

/* The residue A with H_rec = A a + conj(A) b at w for the pole s. */
static void residue_at(double w, double s_re, double s_im, double hr, double hi, double *ar,
                       double *ai)
{
    double d1r = -s_re, d1i = w - s_im, d2r = -s_re, d2i = w + s_im;
    double n1 = d1r * d1r + d1i * d1i, n2 = d2r * d2r + d2i * d2i;
    double a_r = d1r / n1, a_i = -d1i / n1, b_r = d2r / n2, b_i = -d2i / n2;
    double ur = a_r + b_r, ui = a_i + b_i, vr = -(a_i - b_i), vi = a_r - b_r;
    double det = ur * vi - vr * ui;
    *ar = det != 0 ? (hr * vi - vr * hi) / det : 0;
    *ai = det != 0 ? (ur * hi - hr * ui) / det : 0;
}

/* H at line k of FRF j divided by (i w)^q. */
static void frf_over(const vb_frfset *set, size_t j, size_t k, int q, double *re, double *im)
{
    double w = TWO_PI * set->freq_hz[k], pr, pi;
    double hr = set->re[j * set->n_freq + k], hi = set->im[j * set->n_freq + k];
    ema_iw_power(w, q < 0 ? -q : q, &pr, &pi);
    if (q < 0) { /* multiply */
        *re = hr * pr - hi * pi;
        *im = hr * pi + hi * pr;
        return;
    }
    double n = pr * pr + pi * pi;
    *re = n > 0 ? (hr * pr + hi * pi) / n : 0;
    *im = n > 0 ? (hi * pr - hr * pi) / n : 0;
}

static int peaks_to_modes(const vb_frfset *set, const peak *pk, size_t n, vb_ema_result *res,
                          vb_error *err)
{
    int rc = ema_modes_alloc(res, n, err), p = ema_kind_power(set);
    size_t nf = set->n_out * set->n_ref;
    for (size_t m = 0; !rc && m < n; m++) {
        double z = pk[m].zeta, c = sqrt(1 - 2 * z * z > 0 ? 1 - 2 * z * z : 1);
        double fn = p == 0 ? pk[m].f / c : p == 2 ? pk[m].f * c : pk[m].f;
        vb_ema_mode *md = &res->mode[m];
        ema_pole_from_modal(fn, z, &md->s_re, &md->s_im);
        double w = TWO_PI * set->freq_hz[pk[m].i];
        for (size_t j = 0; j < nf; j++) {
            double hr, hi;
            frf_over(set, j, pk[m].i, p, &hr, &hi);
            residue_at(w, md->s_re, md->s_im, hr, hi, &md->resid_re[j], &md->resid_im[j]);
        }
        rc = ema_shape_from_residues(res, m, err);
    }
    return rc;
}

static int power_peaks(const vb_frfset *set, size_t k_lo, size_t k_hi, const vb_ema_opts *o,
                       peak **pk, size_t *n, vb_error *err)
{
    double *P = vb_malloc(set->n_freq * sizeof *P);
    if (!P) return vb_error_set(err, VB_ENOMEM, "out of memory");
    vb_frfset_power_sum(set, P);
    int rc = find_peaks(set, P, k_lo, k_hi, o, pk, n, err);
    free(P);
    return rc;
}

int ema_peak_pick(const vb_frfset *set, size_t k_lo, size_t k_hi, const vb_ema_opts *opts,
                  vb_ema_result *res, vb_error *err)
{
    peak *pk = NULL;
    size_t n = 0;
    int rc = power_peaks(set, k_lo, k_hi, opts, &pk, &n, err);
    if (!rc) rc = peaks_to_modes(set, pk, n, res, err);
    free(pk);
    return rc;
}

/* ---- circle fit ---- */

typedef struct circle {
    double xc, yc, r;
    double wr, zeta, psi0, d2; /* results; d2 = diameter^2 (weight) */
} circle;

/* Kasa fit: x^2 + y^2 + D x + E y + F = 0 in least squares. 0 if degenerate. */
static int kasa(size_t n, const double *x, const double *y, circle *c)
{
    double S[3][4] = {{0}};
    for (size_t k = 0; k < n; k++) {
        double row[3] = {x[k], y[k], 1}, rhs = -(x[k] * x[k] + y[k] * y[k]);
        for (int a = 0; a < 3; a++) {
            for (int b = 0; b < 3; b++)
                S[a][b] += row[a] * row[b];
            S[a][3] += row[a] * rhs;
        }
    }
    for (int col = 0; col < 3; col++) { /* Gauss-Jordan with partial pivoting */
        int piv = col;
        for (int a = col + 1; a < 3; a++)
            if (fabs(S[a][col]) > fabs(S[piv][col])) piv = a;
        if (!(fabs(S[piv][col]) > 0)) return 0;
        for (int b = 0; b < 4; b++) {
            double t = S[col][b];
            S[col][b] = S[piv][b];
            S[piv][b] = t;
        }
        for (int a = 0; a < 3; a++) {
            if (a == col) continue;
            double q = S[a][col] / S[col][col];
            for (int b = col; b < 4; b++)
                S[a][b] -= q * S[col][b];
        }
    }
    double D = S[0][3] / S[0][0], E = S[1][3] / S[1][1], F = S[2][3] / S[2][2];
    c->xc = -D / 2;
    c->yc = -E / 2;
    double r2 = c->xc * c->xc + c->yc * c->yc - F;
    if (!(r2 > 0)) return 0;
    c->r = sqrt(r2);
    return 1;
}

static double wrap(double a)
{
    while (a > PI_)
        a -= TWO_PI;
    while (a <= -PI_)
        a += TWO_PI;
    return a;
}

/* Least squares w_k^2 = X + Y w_k t_k for a given psi0; the residual norm. */
static double sweep_fit(size_t n, const double *w, const double *psi, double psi0, double *X,
                        double *Y)
{
    double s11 = 0, s12 = 0, s22 = 0, b1 = 0, b2 = 0;
    for (size_t k = 0; k < n; k++) {
        double t = tan(wrap(psi0 - psi[k]) / 2), g = 1 / (1 + fabs(t));
        double a1 = g, a2 = g * w[k] * t, b = g * w[k] * w[k];
        s11 += a1 * a1, s12 += a1 * a2, s22 += a2 * a2, b1 += a1 * b, b2 += a2 * b;
    }
    double det = s11 * s22 - s12 * s12;
    if (!(fabs(det) > 0)) return INFINITY;
    *X = (b1 * s22 - s12 * b2) / det;
    *Y = (s11 * b2 - s12 * b1) / det;
    double r = 0;
    for (size_t k = 0; k < n; k++) {
        double t = tan(wrap(psi0 - psi[k]) / 2), g = 1 / (1 + fabs(t));
        double e = g * (w[k] * w[k] - *X - *Y * w[k] * t);
        r += e * e;
    }
    return r;
}

static int circle_one(size_t n, const double *w, const double *x, const double *y, circle *c)
{
    if (!kasa(n, x, y, c)) return 0;
    double psi[64];
    for (size_t k = 0; k < n; k++)
        psi[k] = atan2(y[k] - c->yc, x[k] - c->xc);
    size_t kb = 0;
    double best = -1;
    for (size_t k = 0; k + 1 < n; k++) {
        double sp = fabs(wrap(psi[k + 1] - psi[k])) / (w[k + 1] - w[k]);
        if (sp > best) best = sp, kb = k;
    }
    double mid = psi[kb] + wrap(psi[kb + 1] - psi[kb]) / 2, a = mid - PI_ / 3, b = mid + PI_ / 3;
    double X, Y, p1 = b - GOLDEN * (b - a), p2 = a + GOLDEN * (b - a);
    double r1 = sweep_fit(n, w, psi, p1, &X, &Y), r2 = sweep_fit(n, w, psi, p2, &X, &Y);
    for (int it = 0; it < 80; it++) {
        if (r1 < r2) {
            b = p2, p2 = p1, r2 = r1, p1 = b - GOLDEN * (b - a);
            r1 = sweep_fit(n, w, psi, p1, &X, &Y);
        } else {
            a = p1, p1 = p2, r1 = r2, p2 = a + GOLDEN * (b - a);
            r2 = sweep_fit(n, w, psi, p2, &X, &Y);
        }
    }
    c->psi0 = (a + b) / 2;
    if (!isfinite(sweep_fit(n, w, psi, c->psi0, &X, &Y)) || !(X > 0)) return 0;
    c->wr = sqrt(X);
    c->zeta = Y / (2 * c->wr);
    c->d2 = 4 * c->r * c->r;
    return c->zeta > 0 && c->zeta < 1 && isfinite(c->zeta);
}

/* Circle of FRF j around peak pk: lines within two half-power widths. */
static int circle_frf(const vb_frfset *set, size_t j, const peak *pk, int p, circle *c)
{
    double df = set->freq_hz[1] - set->freq_hz[0];
    size_t h = (size_t)ceil(2 * pk->zeta * pk->f / df);
    if (h < 3) h = 3;
    if (h > 31) h = 31;
    size_t a = pk->i > pk->lo + h ? pk->i - h : pk->lo, b = pk->i + h < pk->hi ? pk->i + h : pk->hi;
    double w[64], x[64], y[64];
    size_t n = 0;
    for (size_t k = a; k <= b; k++) {
        if (!(set->freq_hz[k] > 0)) continue;
        w[n] = TWO_PI * set->freq_hz[k];
        frf_over(set, j, k, p - 1, &x[n], &y[n]);
        n++;
    }
    return n >= 5 && circle_one(n, w, x, y, c);
}

static int circle_mode(const vb_frfset *set, const peak *pk, vb_ema_mode *md, vb_error *err)
{
    size_t nf = set->n_out * set->n_ref;
    int p = ema_kind_power(set);
    circle *c = vb_calloc(nf, sizeof *c);
    int *ok = vb_calloc(nf, sizeof *ok);
    if (!c || !ok) {
        free(c);
        free(ok);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    double sw = 0, swr = 0, sz = 0;
    for (size_t j = 0; j < nf; j++) {
        if (!(ok[j] = circle_frf(set, j, pk, p, &c[j]))) continue;
        sw += c[j].d2, swr += c[j].d2 * c[j].wr, sz += c[j].d2 * c[j].zeta;
    }
    int rc = VB_OK;
    if (!(sw > 0))
        rc = vb_error_set(err, VB_ENOCONV, "circle fit: no FRF gives a circle at the %g Hz peak",
                          pk->f);
    if (!rc) {
        double wr = swr / sw, z = sz / sw;
        ema_pole_from_modal(wr / TWO_PI, z, &md->s_re, &md->s_im);
        for (size_t j = 0; j < nf; j++) {
            md->resid_re[j] = md->resid_im[j] = 0;
            if (!ok[j]) continue;
            /* modal part at resonance as mobility, back to receptance: / (i wr) */
            double dr = 2 * c[j].r * cos(c[j].psi0), di = 2 * c[j].r * sin(c[j].psi0);
            residue_at(wr, md->s_re, md->s_im, di / wr, -dr / wr, &md->resid_re[j],
                       &md->resid_im[j]);
        }
    }
    free(c);
    free(ok);
    return rc;
}

int ema_circle_fit(const vb_frfset *set, size_t k_lo, size_t k_hi, const vb_ema_opts *opts,
                   vb_ema_result *res, vb_error *err)
{
    peak *pk = NULL;
    size_t n = 0;
    int rc = power_peaks(set, k_lo, k_hi, opts, &pk, &n, err);
    if (!rc) rc = ema_modes_alloc(res, n, err);
    for (size_t m = 0; !rc && m < n; m++) {
        rc = circle_mode(set, &pk[m], &res->mode[m], err);
        if (!rc) rc = ema_shape_from_residues(res, m, err);
    }
    free(pk);
    return rc;
}
