/*
 * srs.c: shock response spectra by ramp-invariant recursive filters
 * (vibra/srs.h).
 *
 * One second-order recursion per natural frequency; frequencies are spread
 * over OpenMP threads. The filter input is the signal followed by zeros for
 * one natural period (plus two samples), so residual peaks are seen.
 */
#include "base/enum_internal.h"
#include "vibra/spectra/srs.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "response/sdof_step_internal.h"
#include "base/util_internal.h"

vb_srs_opts vb_srs_opts_default(void)
{
    vb_srs_opts o = {.zeta = 0.05, .quantity = VB_SRS_ABS_ACCEL, .pulse_end_s = -1};
    return o;
}

typedef struct srs_filter {
    double b0, b1, b2, a1,
        a2;      /* y_i = b0 x_i + b1 x_{i-1} + b2 x_{i-2} - a1 y_{i-1} - a2 y_{i-2} */
    double gain; /* output scale (ω for pseudo-velocity) */
} srs_filter;

static void smallwood_accel(double w, double z, double T, srs_filter *f)
{
    double wd = w * sqrt(1 - z * z), E = exp(-z * w * T), K = wd * T;
    double C = E * cos(K), S = E * sin(K), Sp = S / K;
    f->b0 = 1 - Sp;
    f->b1 = 2 * (Sp - C);
    f->b2 = E * E - Sp;
    f->a1 = -2 * C;
    f->a2 = E * E;
    f->gain = 1;
}

/* The exact piecewise-linear step as a transfer function from the base
 * acceleration to z: numerator b12 z² + (b11 - a22 b12 + a12 b22) z
 * + (a12 b21 - a22 b11), denominator z² - (a11 + a22) z + det A; the load is
 * -x, hence the signs. */
static void ramp_invariant_disp(double w, double z, double T, srs_filter *f)
{
    vb_pl_coeffs c;
    vb_sdof_pl_coeffs(w, z, T, &c);
    f->b0 = -c.b12;
    f->b1 = -(c.b11 - c.a22 * c.b12 + c.a12 * c.b22);
    f->b2 = -(c.a12 * c.b21 - c.a22 * c.b11);
    f->a1 = -(c.a11 + c.a22);
    f->a2 = c.a11 * c.a22 - c.a12 * c.a21;
    f->gain = 1;
}

/* Run one filter; peaks into out[0..3] = primary +, primary -, residual +, residual -. */
static void run(const srs_filter *f, size_t n, const double *x, size_t n_primary, size_t tail,
                double out[4])
{
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    out[0] = out[1] = out[2] = out[3] = 0;
    for (size_t i = 0; i < n + tail; i++) {
        double xi = i < n ? x[i] : 0.0;
        double y = f->b0 * xi + f->b1 * x1 + f->b2 * x2 - f->a1 * y1 - f->a2 * y2;
        x2 = x1, x1 = xi, y2 = y1, y1 = y;
        double g = f->gain * y;
        double *p = i < n_primary ? out : out + 2;
        if (g > p[0]) p[0] = g;
        if (-g > p[1]) p[1] = -g;
    }
}

static int check(size_t n, double fs, size_t nf, const double *freq, const vb_srs_opts *o,
                 vb_error *err)
{
    if (n < 2 || !(fs > 0) || !isfinite(fs))
        return vb_error_set(err, VB_EINVAL, "signal: need n >= 2 samples and fs > 0");
    if (!(o->zeta >= 0 && o->zeta < 1))
        return vb_error_set(err, VB_EINVAL, "damping: ratio %g is not in [0, 1)", o->zeta);
    if (nf < 1) return vb_error_set(err, VB_EINVAL, "frequencies: none given");
    for (size_t i = 0; i < nf; i++)
        if (!(freq[i] > 0 && freq[i] < fs / 2))
            return vb_error_set(err, VB_EINVAL,
                                "frequencies: %g Hz is not between 0 and fs/2 = %g Hz", freq[i],
                                fs / 2);
    return VB_OK;
}

static int alloc(vb_srs *s, size_t nf, vb_error *err)
{
    s->n = nf;
    s->freq_hz = vb_util_zeros(nf);
    s->primary_pos = vb_util_zeros(nf);
    s->primary_neg = vb_util_zeros(nf);
    s->residual_pos = vb_util_zeros(nf);
    s->residual_neg = vb_util_zeros(nf);
    if (!s->freq_hz || !s->primary_pos || !s->primary_neg || !s->residual_pos || !s->residual_neg) {
        vb_srs_free(s);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the spectrum");
    }
    return VB_OK;
}

int vb_srs_solve(size_t n, double fs, const double *x, size_t nf, const double *freq,
                 const vb_srs_opts *opts, vb_srs *s, vb_error *err)
{
    vb_srs_opts o = opts ? *opts : vb_srs_opts_default();
    memset(s, 0, sizeof *s);
    int st = check(n, fs, nf, freq, &o, err);
    if (st || (st = alloc(s, nf, err))) return st;
    s->quantity = o.quantity;
    s->zeta = o.zeta;
    double T = 1 / fs;
    size_t n_primary = n;
    if (o.pulse_end_s >= 0 && o.pulse_end_s < (double)(n - 1) * T)
        n_primary = (size_t)floor(o.pulse_end_s * fs + 1e-9) + 1;
    memcpy(s->freq_hz, freq, nf * sizeof *freq);
    for (size_t k = 0; k < nf; k++)
        s->n_undersampled += freq[k] > fs / 10;
    /* One thread for small work (~0.5 ms): a team costs more than it saves. */
    int parallel = (double)n * (double)nf >= 4.0e6;
    (void)parallel;
    VB_OMP("omp parallel for schedule(dynamic, 4) if(parallel)")
    for (size_t k = 0; k < nf; k++) {
        double w = VB_TWO_PI * freq[k], pk[4];
        srs_filter f;
        if (o.quantity == VB_SRS_ABS_ACCEL)
            smallwood_accel(w, o.zeta, T, &f);
        else
            ramp_invariant_disp(w, o.zeta, T, &f);
        if (o.quantity == VB_SRS_PSEUDO_VEL) f.gain = w;
        size_t tail = (size_t)ceil(fs / freq[k]) + 2;
        run(&f, n, x, n_primary, tail, pk);
        s->primary_pos[k] = pk[0];
        s->primary_neg[k] = pk[1];
        s->residual_pos[k] = pk[2];
        s->residual_neg[k] = pk[3];
    }
    return VB_OK;
}

void vb_srs_free(vb_srs *s)
{
    if (!s) return;
    free(s->freq_hz);
    free(s->primary_pos);
    free(s->primary_neg);
    free(s->residual_pos);
    free(s->residual_neg);
    memset(s, 0, sizeof *s);
}

double vb_srs_value(const vb_srs *s, vb_srs_peak peak, size_t i)
{
    double pp = s->primary_pos[i], pn = s->primary_neg[i];
    double rp = s->residual_pos[i], rn = s->residual_neg[i];
    switch (peak) {
    case VB_SRS_PRIMARY:
        return fmax(pp, pn);
    case VB_SRS_RESIDUAL:
        return fmax(rp, rn);
    case VB_SRS_POSITIVE:
        return fmax(pp, rp);
    case VB_SRS_NEGATIVE:
        return fmax(pn, rn);
    default:
        return fmax(fmax(pp, pn), fmax(rp, rn));
    }
}

int vb_srs_freqs_octave(double f0, double f1, double per_octave, double **freq, size_t *n,
                        vb_error *err)
{
    *freq = NULL;
    *n = 0;
    if (!(f0 > 0) || !(f1 >= f0) || !isfinite(f1) || !(per_octave > 0))
        return vb_error_set(err, VB_EINVAL,
                            "frequencies: need 0 < first <= last and a positive per-octave count");
    double octaves = log2(f1 / f0);
    if (octaves * per_octave > 1e6)
        return vb_error_set(err, VB_EINVAL, "frequencies: more than a million");
    size_t m = (size_t)floor(octaves * per_octave * (1 + 1e-9) + 1e-9) + 1;
    if (!(*freq = vb_util_zeros(m))) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t k = 0; k < m; k++)
        (*freq)[k] = f0 * exp2((double)k / per_octave);
    *n = m;
    return VB_OK;
}

static const vb_enum_entry peak_names[] = {
    {"maximax", VB_SRS_MAXIMAX},   {"primary", VB_SRS_PRIMARY},   {"residual", VB_SRS_RESIDUAL},
    {"positive", VB_SRS_POSITIVE}, {"negative", VB_SRS_NEGATIVE},
};
static const vb_enum_entry quantity_names[] = {
    {"absolute-acceleration", VB_SRS_ABS_ACCEL},
    {"pseudo-velocity", VB_SRS_PSEUDO_VEL},
    {"relative-displacement", VB_SRS_REL_DISP},
};

const char *vb_srs_peak_name(vb_srs_peak p)
{
    return vb_enum_name(peak_names, VB_ENUM_COUNT(peak_names), (int)p, "unknown");
}

const char *vb_srs_quantity_name(vb_srs_quantity q)
{
    return vb_enum_name(quantity_names, VB_ENUM_COUNT(quantity_names), (int)q, "unknown");
}

int vb_srs_peak_parse(const char *s, vb_srs_peak *p, vb_error *err)
{
    int v;
    int st = vb_enum_parse(peak_names, VB_ENUM_COUNT(peak_names), s, "peak", &v, err);
    if (st == VB_OK) *p = (vb_srs_peak)v;
    return st;
}

int vb_srs_quantity_parse(const char *s, vb_srs_quantity *q, vb_error *err)
{
    int v;
    int st = vb_enum_parse(quantity_names, VB_ENUM_COUNT(quantity_names), s, "quantity", &v, err);
    if (st == VB_OK) *q = (vb_srs_quantity)v;
    return st;
}
