/*
 * octave.c: fractional-octave band levels (IEC 61260-1 base-10 bands) with
 * Butterworth band-pass filters in second-order sections, and A-weighting
 * (IEC 61672-1) (vibra/levels.h).
 *
 * Design: analogue Butterworth low-pass prototype of order N, low-pass to
 * band-pass transform s -> (s^2 + w0^2) / (B s) with edges pre-warped for the
 * bilinear transform (w = 2 fs tan(pi f / fs)), one section per upper-half-
 * plane band-pass pole, each with zeros at z = +1 and z = -1, and the cascade
 * scaled to unit gain at the (warped) centre. A bank keeps each band's
 * filter state, so a record can be pushed block by block. Sections run in transposed
 * direct form II, which stays accurate for poles close to z = 1 (low bands
 * at high fs).
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "vibra/signal/octave.h"
#include "vibra/base/alloc.h"

#define MAX_ORDER 6

typedef struct biquad {
    double b0, b1, b2, a1, a2;
} biquad;

vb_octave_opts vb_octave_opts_default(void)
{
    vb_octave_opts o = {3, 10.0, 0.0, 3, 0, 1e-6};
    return o;
}

double vb_a_weight_db(double f)
{
    const double f1 = 20.598997, f2 = 107.65265, f3 = 737.86223, f4 = 12194.217;
    double f_2 = f * f;
    double ra = f4 * f4 * f_2 * f_2 /
                ((f_2 + f1 * f1) * sqrt((f_2 + f2 * f2) * (f_2 + f3 * f3)) * (f_2 + f4 * f4));
    return 20.0 * log10(ra) + 2.00;
}

void vb_octave_band(int x, int fraction, double *centre_hz, double *lower_hz, double *upper_hz)
{
    const double G = pow(10.0, 0.3);
    double fm = 1000.0 * pow(G, (double)x / fraction);
    *centre_hz = fm;
    *lower_hz = fm * pow(G, -1.0 / (2.0 * fraction));
    *upper_hz = fm * pow(G, 1.0 / (2.0 * fraction));
}

static double nominal(double fm)
{
    static const double r10[] = {1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8, 10};
    double dec = pow(10.0, floor(log10(fm))), m = fm / dec, best = 1;
    for (size_t i = 0; i < sizeof r10 / sizeof r10[0]; i++)
        if (fabs(log(m / r10[i])) < fabs(log(m / best))) best = r10[i];
    return best * dec;
}

/* |H(e^{j 2 pi f / fs})| of one section. */
static double section_gain(const biquad *q, double f, double fs)
{
    double complex z1 = cexp(-I * VB_TWO_PI * f / fs), z2 = z1 * z1;
    return cabs((q->b0 + q->b1 * z1 + q->b2 * z2) / (1.0 + q->a1 * z1 + q->a2 * z2));
}

static void design(int order, double f1, double f2, double fs, biquad *sec)
{
    double w1 = 2 * fs * tan(VB_PI * f1 / fs), w2 = 2 * fs * tan(VB_PI * f2 / fs);
    double w0sq = w1 * w2, B = w2 - w1;
    int m = 0;
    for (int k = 0; k < order; k++) {
        double complex p = cexp(I * VB_PI * (2.0 * k + order + 1) / (2.0 * order));
        double complex disc = csqrt(p * p * B * B - 4.0 * w0sq);
        double complex roots[2] = {(p * B + disc) / 2.0, (p * B - disc) / 2.0};
        for (int r = 0; r < 2; r++) {
            if (cimag(roots[r]) <= 0 || m >= order) continue;
            double complex z = (1.0 + roots[r] / (2 * fs)) / (1.0 - roots[r] / (2 * fs));
            sec[m++] = (biquad){1.0, 0.0, -1.0, -2.0 * creal(z), creal(z * conj(z))};
        }
    }
    double fc = fs / VB_PI * atan(sqrt(w0sq) / (2 * fs)), g = 1;
    for (int j = 0; j < order; j++)
        g *= section_gain(&sec[j], fc, fs);
    double s = pow(1.0 / g, 1.0 / order);
    for (int j = 0; j < order; j++) {
        sec[j].b0 *= s;
        sec[j].b2 *= s;
    }
}

typedef struct band_state {
    biquad sec[MAX_ORDER];
    double z1[MAX_ORDER], z2[MAX_ORDER];
    double sum; /* sum of squares of the output after settling */
    size_t seen, skip;
} band_state;

struct vb_octave_bank {
    vb_octave_opts o;
    double fs_hz;
    size_t n_all;         /* broadband: samples seen, */
    double shift, s1, s2; /* Σ (x − shift), Σ (x − shift)², shift = the first sample */
    vb_octave bands;      /* edges and labels filled at create; levels at result */
    band_state *st;
};

/* Run n samples through one band's sections, summing squares after skip. */
static void band_push(band_state *b, int order, size_t n, const double *x)
{
    for (size_t i = 0; i < n; i++) {
        double v = x[i];
        for (int j = 0; j < order; j++) {
            const biquad *q = &b->sec[j];
            double y = q->b0 * v + b->z1[j];
            b->z1[j] = q->b1 * v - q->a1 * y + b->z2[j];
            b->z2[j] = q->b2 * v - q->a2 * y;
            v = y;
        }
        if (b->seen++ >= b->skip) b->sum += v * v;
    }
}

static int check(const vb_octave_opts *o, double fs, vb_error *err)
{
    if (o->fraction != 1 && o->fraction != 3)
        return vb_error_set(err, VB_EINVAL, "band fraction must be 1 (octave) or 3 (third)");
    if (o->order < 1 || o->order > MAX_ORDER)
        return vb_error_set(err, VB_EINVAL, "filter order must be 1..%d", MAX_ORDER);
    if (!(o->f_min_hz > 0) || !(o->ref > 0) || !(fs > 0) || !isfinite(fs))
        return vb_error_set(err, VB_EINVAL, "f_min, ref and fs must be > 0");
    return VB_OK;
}

static int alloc_bands(vb_octave *out, size_t nb, vb_error *err)
{
    double **arrs[] = {&out->centre_hz, &out->nominal_hz, &out->lower_hz,
                       &out->upper_hz,  &out->rms,        &out->level_db};
    for (size_t i = 0; i < sizeof arrs / sizeof arrs[0]; i++)
        if (!(*arrs[i] = vb_calloc(nb, sizeof(double)))) {
            vb_octave_free(out);
            return vb_error_set(err, VB_ENOMEM, "out of memory");
        }
    out->n_bands = nb;
    return VB_OK;
}

/* Band indices x0..x1 from f_min, f_max (or 0.45 fs). */
static int band_range(const vb_octave_opts *o, double fs, int *x0, int *x1, vb_error *err)
{
    int b = o->fraction;
    double c, lo, hi, G = pow(10.0, 0.3);
    *x0 = (int)ceil(b * log(o->f_min_hz / 1000.0) / log(G) - 1e-9);
    *x1 = *x0 - 1;
    if (o->f_max_hz > 0) {
        *x1 = (int)floor(b * log(o->f_max_hz / 1000.0) / log(G) + 1e-9);
        vb_octave_band(*x1, b, &c, &lo, &hi);
        if (hi >= 0.5 * fs)
            return vb_error_set(err, VB_EINVAL,
                                "band at %.4g Hz reaches %.4g Hz, above Nyquist (%g Hz)", c, hi,
                                0.5 * fs);
    } else {
        for (vb_octave_band(*x1 + 1, b, &c, &lo, &hi); hi <= 0.45 * fs;
             vb_octave_band(*x1 + 1, b, &c, &lo, &hi))
            (*x1)++;
    }
    if (*x1 < *x0) return vb_error_set(err, VB_EINVAL, "no band between f_min and f_max/Nyquist");
    return VB_OK;
}

void vb_octave_bank_free(vb_octave_bank *k)
{
    if (!k) return;
    vb_octave_free(&k->bands);
    free(k->st);
    free(k);
}

int vb_octave_bank_create(const vb_octave_opts *opts, double fs_hz, size_t n_hint,
                          vb_octave_bank **out, vb_error *err)
{
    vb_octave_opts o = opts ? *opts : vb_octave_opts_default();
    *out = NULL;
    int x0, x1, s = check(&o, fs_hz, err);
    if (!s) s = band_range(&o, fs_hz, &x0, &x1, err);
    if (s) return s;
    vb_octave_bank *k = vb_calloc(1, sizeof *k);
    size_t nb = (size_t)(x1 - x0 + 1);
    if (!k || !(k->st = vb_calloc(nb, sizeof *k->st)) || alloc_bands(&k->bands, nb, err)) {
        vb_octave_bank_free(k);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    k->o = o;
    k->fs_hz = fs_hz;
    vb_octave *B = &k->bands;
    for (size_t j = 0; j < nb; j++) {
        vb_octave_band(x0 + (int)j, o.fraction, &B->centre_hz[j], &B->lower_hz[j], &B->upper_hz[j]);
        B->nominal_hz[j] = nominal(B->centre_hz[j]);
        design(o.order, B->lower_hz[j], B->upper_hz[j], fs_hz, k->st[j].sec);
        double settle = 3.0 * fs_hz / (B->upper_hz[j] - B->lower_hz[j]);
        if (n_hint > 0 && settle > (double)(n_hint / 4)) settle = (double)(n_hint / 4);
        k->st[j].skip = (size_t)settle;
    }
    *out = k;
    return VB_OK;
}

/* The broadband sums for the overall level (shifted by the first sample, so a
 * large mean does not cancel the variance). */
static void broadband_push(vb_octave_bank *k, size_t n, const double *x)
{
    if (n > 0 && k->n_all == 0) k->shift = x[0];
    for (size_t i = 0; i < n; i++) {
        double d = x[i] - k->shift;
        k->s1 += d;
        k->s2 += d * d;
    }
    k->n_all += n;
}

void vb_octave_bank_push(vb_octave_bank *k, size_t n, const double *x)
{
    broadband_push(k, n, x);
    for (size_t j = 0; j < k->bands.n_bands; j++)
        band_push(&k->st[j], k->o.order, n, x);
}

int vb_octave_bank_result(const vb_octave_bank *k, vb_octave *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    size_t nb = k->bands.n_bands;
    for (size_t j = 0; j < nb; j++)
        if (k->st[j].seen <= k->st[j].skip)
            return vb_error_set(err, VB_EINVAL,
                                "record too short for the %.4g Hz band: needs more than %zu "
                                "samples to settle",
                                k->bands.centre_hz[j], k->st[j].skip);
    int s = alloc_bands(out, nb, err);
    if (s) return s;
    out->ref = k->o.ref;
    out->fraction = k->o.fraction;
    out->a_weight = k->o.a_weight;
    double total = 0;
    for (size_t j = 0; j < nb; j++) {
        out->centre_hz[j] = k->bands.centre_hz[j];
        out->nominal_hz[j] = k->bands.nominal_hz[j];
        out->lower_hz[j] = k->bands.lower_hz[j];
        out->upper_hz[j] = k->bands.upper_hz[j];
        out->rms[j] = sqrt(k->st[j].sum / (double)(k->st[j].seen - k->st[j].skip));
        double db = 20.0 * log10(fmax(out->rms[j], 1e-300) / k->o.ref);
        if (k->o.a_weight) db += vb_a_weight_db(out->centre_hz[j]);
        out->level_db[j] = db;
        total += pow(10.0, db / 10.0);
    }
    out->band_sum_db = 10.0 * log10(total);
    double mean = k->s1 / (double)k->n_all, ms = k->s2 / (double)k->n_all - mean * mean;
    out->overall_rms = sqrt(fmax(ms, 0.0));
    out->overall_db = k->o.a_weight ? NAN : 20.0 * log10(fmax(out->overall_rms, 1e-300) / k->o.ref);
    return VB_OK;
}

int vb_octave_compute(size_t n, const double *x, double fs_hz, const vb_octave_opts *opts,
                      vb_octave *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    if (n < 16) return vb_error_set(err, VB_EINVAL, "record too short for band levels (%zu)", n);
    vb_octave_bank *k = NULL;
    int s = vb_octave_bank_create(opts, fs_hz, n, &k, err);
    if (s) return s;
    vb_octave_bank_push(k, n, x);
    s = vb_octave_bank_result(k, out, err);
    vb_octave_bank_free(k);
    return s;
}

void vb_octave_free(vb_octave *o)
{
    if (!o) return;
    free(o->centre_hz);
    free(o->nominal_hz);
    free(o->lower_hz);
    free(o->upper_hz);
    free(o->rms);
    free(o->level_db);
    memset(o, 0, sizeof *o);
}
