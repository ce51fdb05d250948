/*
 * mac.c: MAC, COMAC, MPC/MPD and shape normalisation (mac.h).
 *
 * Complex arithmetic on split real/imaginary arrays; an imaginary part given
 * as NULL reads as zeros.
 */
#include "vibra/ident/mac.h"

#include <math.h>

#define PI 3.14159265358979323846

static double im_at(const double *im, size_t i) { return im ? im[i] : 0.0; }

/* a^H b = sum conj(a_i) b_i. */
static void dot_h(size_t n, const double *ar, const double *ai, const double *br,
                  const double *bi, double *re, double *im)
{
    double sr = 0, si = 0;
    for (size_t i = 0; i < n; i++) {
        double xr = ar[i], xi = im_at(ai, i), yr = br[i], yi = im_at(bi, i);
        sr += xr * yr + xi * yi;
        si += xr * yi - xi * yr;
    }
    *re = sr;
    *im = si;
}

static double norm2(size_t n, const double *re, const double *im)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) s += re[i] * re[i] + im_at(im, i) * im_at(im, i);
    return s;
}

double vb_mac(size_t n, const double *a_re, const double *a_im, const double *b_re,
              const double *b_im)
{
    double aa = norm2(n, a_re, a_im), bb = norm2(n, b_re, b_im);
    if (!(aa > 0) || !(bb > 0)) return 0.0;
    double cr, ci;
    dot_h(n, a_re, a_im, b_re, b_im, &cr, &ci);
    double m = (cr * cr + ci * ci) / (aa * bb);
    return m > 1.0 ? 1.0 : m; /* round-off above 1 for parallel vectors */
}

void vb_mac_matrix(size_t n, size_t na, const double *a_re, const double *a_im, size_t lda,
                   size_t nb, const double *b_re, const double *b_im, size_t ldb, double *mac)
{
    for (size_t i = 0; i < na; i++)
        for (size_t j = 0; j < nb; j++)
            mac[i * nb + j] = vb_mac(n, a_re + i * lda, a_im ? a_im + i * lda : NULL,
                                     b_re + j * ldb, b_im ? b_im + j * ldb : NULL);
}

void vb_comac(size_t n, size_t m, const double *a_re, const double *a_im, size_t lda,
              const double *b_re, const double *b_im, size_t ldb, double *comac)
{
    for (size_t i = 0; i < n; i++) {
        double sr = 0, si = 0, saa = 0, sbb = 0;
        for (size_t j = 0; j < m; j++) {
            const double *ar = a_re + j * lda, *ai = a_im ? a_im + j * lda : NULL;
            const double *br = b_re + j * ldb, *bi = b_im ? b_im + j * ldb : NULL;
            double na = sqrt(norm2(n, ar, ai)), nb = sqrt(norm2(n, br, bi));
            if (!(na > 0) || !(nb > 0)) continue;
            double cr, ci; /* b^H a: rotate b by its phase onto a */
            dot_h(n, br, bi, ar, ai, &cr, &ci);
            double cm = hypot(cr, ci), ur = cm > 0 ? cr / cm : 1, ui = cm > 0 ? ci / cm : 0;
            double xr = ar[i] / na, xi = im_at(ai, i) / na;
            double yr0 = br[i] / nb, yi0 = im_at(bi, i) / nb;
            double yr = yr0 * ur - yi0 * ui, yi = yr0 * ui + yi0 * ur;
            sr += xr * yr + xi * yi; /* x conj(y) */
            si += xi * yr - xr * yi;
            saa += xr * xr + xi * xi;
            sbb += yr * yr + yi * yi;
        }
        comac[i] = saa > 0 && sbb > 0 ? (sr * sr + si * si) / (saa * sbb) : 0.0;
        if (comac[i] > 1.0) comac[i] = 1.0;
    }
}

void vb_mpc_mpd(size_t n, const double *re, const double *im, double *mpc, double *mpd_deg)
{
    double sxx = 0, syy = 0, sxy = 0, wsum = 0;
    for (size_t i = 0; i < n; i++) {
        double x = re[i], y = im_at(im, i);
        sxx += x * x;
        syy += y * y;
        sxy += x * y;
        wsum += hypot(x, y);
    }
    if (!(wsum > 0)) {
        *mpc = 0;
        *mpd_deg = 0;
        return;
    }
    /* eigenvalues of [sxx sxy; sxy syy] */
    double tr = sxx + syy, d = hypot(sxx - syy, 2 * sxy);
    double l1 = 0.5 * (tr + d), l2 = 0.5 * (tr - d);
    double q = (l1 - l2) / (l1 + l2);
    *mpc = q * q;
    /* principal axis angle, then each component's angle to that line */
    double theta = 0.5 * atan2(2 * sxy, sxx - syy), dev = 0;
    for (size_t i = 0; i < n; i++) {
        double x = re[i], y = im_at(im, i), r = hypot(x, y);
        if (!(r > 0)) continue;
        double a = fmod(fabs(atan2(y, x) - theta), PI); /* [0, pi) */
        if (a > PI / 2) a = PI - a;
        dev += r * a;
    }
    *mpd_deg = dev / wsum * 180.0 / PI;
}

void vb_shape_normalise(size_t n, double *re, double *im)
{
    size_t k = 0;
    double best = -1;
    for (size_t i = 0; i < n; i++) {
        double m = re[i] * re[i] + im_at(im, i) * im_at(im, i);
        if (m > best) {
            best = m;
            k = i;
        }
    }
    if (!(best > 0)) return;
    double cr = re[k] / best, ci = -im_at(im, k) / best; /* 1 / c = conj(c) / |c|^2 */
    for (size_t i = 0; i < n; i++) {
        double x = re[i], y = im_at(im, i);
        re[i] = x * cr - y * ci;
        if (im) im[i] = x * ci + y * cr;
    }
    re[k] = 1.0;
    if (im) im[k] = 0.0;
}
