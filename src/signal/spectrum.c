/*
 * spectrum.c: Welch-averaged spectra, spectrograms, integration and peaks
 * (scaling rules in vibra/spectrum.h).
 *
 * One FFTW r2c plan is made at create time (FFTW_ESTIMATE, or FFTW_MEASURE on
 * request) and executed per
 * segment; segments are transformed straight from the caller's array when a
 * whole one is available and through an internal buffer otherwise, so push
 * accepts blocks of any size without copying the record.
 */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/enum_internal.h"
#include "base/fftw_lock_internal.h"
#include "base/util_internal.h"
#include "vibra/signal/spectrum.h"
#include "vibra/base/alloc.h"

struct vb_spectrum_plan {
    vb_spectrum_opts o;
    double fs_hz;
    size_t nfft, hop, n_bins, fill, count;
    double *win, *seg, *in, *acc, s1, s2;
    fftw_complex *out;
    fftw_plan plan;
};

vb_spectrum_opts vb_spectrum_opts_default(void)
{
    vb_spectrum_opts o;
    o.window.kind = VB_WINDOW_HANN;
    o.window.beta = 0;
    o.nfft = 4096;
    o.overlap = 0.5;
    o.average = VB_AVG_LINEAR;
    o.exp_count = 8;
    o.scaling = VB_SCALE_PSD;
    o.detrend = 1;
    o.measure = 0;
    return o;
}

/* The one table of spectral scalings, indexed by vb_scaling (the formulas of
 * vibra/signal/spectrum.h). */
static const vb_scaling_info scalings[] = {
    [VB_SCALE_PEAK] = {VB_SCALE_PEAK, "peak", 0, 1, 1, 1, "amplitude_peak_%s",
                       "amplitude, peak (%s)", "peak amplitude (a sine of amplitude A reads A)"},
    [VB_SCALE_RMS] = {VB_SCALE_RMS, "rms", 0, 1, 0, 1, "amplitude_rms_%s", "amplitude, rms (%s)",
                      "RMS amplitude (a sine of amplitude A reads A/sqrt(2))"},
    [VB_SCALE_PSD] = {VB_SCALE_PSD, "psd", 1, 0, 0, 2, "psd_%s_per_hz", "PSD ((%s)^2/Hz)",
                      "power spectral density, unit^2/Hz (sum * df = mean square)"},
    [VB_SCALE_ASD] = {VB_SCALE_ASD, "asd", 1, 1, 0, 1, "asd_%s_per_sqrt_hz", "ASD (%s/sqrt(Hz))",
                      "amplitude spectral density, unit/sqrt(Hz)"},
};

static const vb_enum_entry scaling_names[] = {
    {"peak", VB_SCALE_PEAK}, {"rms", VB_SCALE_RMS}, {"psd", VB_SCALE_PSD}, {"asd", VB_SCALE_ASD}};
static const vb_enum_entry average_names[] = {
    {"linear", VB_AVG_LINEAR}, {"peak-hold", VB_AVG_PEAK_HOLD}, {"exponential", VB_AVG_EXPONENTIAL}};

const vb_scaling_info *vb_scaling_describe(vb_scaling s)
{
    return (unsigned)s < sizeof scalings / sizeof scalings[0] ? &scalings[s] : NULL;
}

const char *vb_scaling_name(vb_scaling s)
{
    return vb_enum_name(scaling_names, VB_ENUM_COUNT(scaling_names), (int)s, "unknown");
}

const char *vb_average_name(vb_average a)
{
    return vb_enum_name(average_names, VB_ENUM_COUNT(average_names), (int)a, "unknown");
}

int vb_scaling_parse(const char *s, vb_scaling *scaling, vb_error *err)
{
    int v;
    int st = vb_enum_parse(scaling_names, VB_ENUM_COUNT(scaling_names), s, "scaling", &v, err);
    if (st == VB_OK) *scaling = (vb_scaling)v;
    return st;
}

int vb_average_parse(const char *s, vb_average *average, vb_error *err)
{
    int v;
    int st = vb_enum_parse(average_names, VB_ENUM_COUNT(average_names), s, "averaging", &v, err);
    if (st == VB_OK) *average = (vb_average)v;
    return st;
}

static int check_opts(const vb_spectrum_opts *o, double fs_hz, vb_error *err)
{
    if (!(fs_hz > 0) || !isfinite(fs_hz))
        return vb_error_set(err, VB_EINVAL, "sample rate must be > 0 and finite, not %g", fs_hz);
    if (o->nfft < 8 || o->nfft > ((size_t)1 << 28))
        return vb_error_set(err, VB_EINVAL, "nfft must be in [8, 2^28], not %zu", o->nfft);
    if (!(o->overlap >= 0 && o->overlap <= 0.95))
        return vb_error_set(err, VB_EINVAL, "overlap must be in [0, 0.95], not %g", o->overlap);
    if (!vb_scaling_describe(o->scaling))
        return vb_error_set(err, VB_EINVAL, "unknown spectral scaling %d", (int)o->scaling);
    if (o->average == VB_AVG_EXPONENTIAL && !(o->exp_count >= 1))
        return vb_error_set(err, VB_EINVAL, "exponential averaging count must be >= 1");
    return VB_OK;
}

void vb_spectrum_plan_free(vb_spectrum_plan *p)
{
    if (!p) return;
    if (p->plan) vb_fftw_destroy_plan(p->plan);
    fftw_free(p->in);
    fftw_free(p->out);
    free(p->win);
    free(p->seg);
    free(p->acc);
    free(p);
}

int vb_spectrum_plan_create(const vb_spectrum_opts *opts, double fs_hz, vb_spectrum_plan **out,
                            vb_error *err)
{
    vb_spectrum_opts o = opts ? *opts : vb_spectrum_opts_default();
    *out = NULL;
    int s = check_opts(&o, fs_hz, err);
    if (s) return s;
    vb_spectrum_plan *p = vb_calloc(1, sizeof *p);
    if (!p) return vb_error_set(err, VB_ENOMEM, "out of memory");
    p->o = o;
    p->fs_hz = fs_hz;
    p->nfft = o.nfft;
    p->n_bins = o.nfft / 2 + 1;
    size_t ov = (size_t)floor(o.overlap * (double)o.nfft + 0.5);
    p->hop = ov >= o.nfft ? 1 : o.nfft - ov;
    p->win = vb_malloc(p->nfft * sizeof(double));
    p->seg = vb_malloc(p->nfft * sizeof(double));
    p->acc = vb_calloc(p->n_bins, sizeof(double));
    p->in = fftw_alloc_real(p->nfft);
    p->out = fftw_alloc_complex(p->n_bins);
    if (!p->win || !p->seg || !p->acc || !p->in || !p->out) goto nomem;
    p->plan =
        vb_fftw_plan_r2c_1d((int)p->nfft, p->in, p->out, o.measure ? FFTW_MEASURE : FFTW_ESTIMATE);
    if (!p->plan) goto nomem;
    vb_window_fill(&o.window, p->nfft, p->win);
    for (size_t i = 0; i < p->nfft; i++) {
        p->s1 += p->win[i];
        p->s2 += p->win[i] * p->win[i];
    }
    *out = p;
    return VB_OK;
nomem:
    vb_spectrum_plan_free(p);
    return vb_error_set(err, VB_ENOMEM, "out of memory (nfft %zu)", o.nfft);
}

/* Window (and de-mean) one segment into p->in and transform it. */
static void transform(vb_spectrum_plan *p, const double *x)
{
    double mean = 0;
    if (p->o.detrend) {
        for (size_t i = 0; i < p->nfft; i++)
            mean += x[i];
        mean /= (double)p->nfft;
    }
    for (size_t i = 0; i < p->nfft; i++)
        p->in[i] = (x[i] - mean) * p->win[i];
    fftw_execute(p->plan);
}

static double power(fftw_complex *X, size_t k)
{
    return X[k][0] * X[k][0] + X[k][1] * X[k][1];
}

/* Transform one segment and fold its power into the average. */
static void segment(vb_spectrum_plan *p, const double *x)
{
    transform(p, x);
    double a = 1.0 / p->o.exp_count;
    p->count++;
    switch (p->o.average) {
    case VB_AVG_LINEAR:
        for (size_t k = 0; k < p->n_bins; k++)
            p->acc[k] += power(p->out, k);
        break;
    case VB_AVG_PEAK_HOLD:
        for (size_t k = 0; k < p->n_bins; k++)
            p->acc[k] = fmax(p->acc[k], power(p->out, k));
        break;
    case VB_AVG_EXPONENTIAL:
        if (p->count == 1) a = 1.0;
        for (size_t k = 0; k < p->n_bins; k++)
            p->acc[k] += a * (power(p->out, k) - p->acc[k]);
        break;
    }
}

void vb_spectrum_plan_push(vb_spectrum_plan *p, size_t n, const double *x)
{
    while (n > 0) {
        if (p->fill == 0 && n >= p->nfft) {
            segment(p, x);
            x += p->hop;
            n -= p->hop;
            continue;
        }
        size_t take = p->nfft - p->fill < n ? p->nfft - p->fill : n;
        memcpy(p->seg + p->fill, x, take * sizeof(double));
        p->fill += take;
        x += take;
        n -= take;
        if (p->fill == p->nfft) {
            segment(p, p->seg);
            memmove(p->seg, p->seg + p->hop, (p->nfft - p->hop) * sizeof(double));
            p->fill = p->nfft - p->hop;
        }
    }
}

size_t vb_spectrum_plan_count(const vb_spectrum_plan *p)
{
    return p->count;
}

/* Power (one-sided, c_k |X_k|^2) at bin k into the stated scaling. */
static double scale_bin(const vb_spectrum_plan *p, double pw, size_t k)
{
    double c = (k == 0 || (2 * k == p->nfft)) ? 1.0 : 2.0;
    double P = c * pw;
    const vb_scaling_info *d = &scalings[p->o.scaling];
    if (!d->density) return sqrt(d->peak ? c * P : P) / p->s1;
    double q = P / (p->fs_hz * p->s2);
    return d->root ? sqrt(q) : q;
}

static int alloc_spectrum(vb_spectrum *s, size_t n_bins, vb_error *err)
{
    memset(s, 0, sizeof *s);
    s->freq_hz = vb_malloc(n_bins * sizeof(double));
    s->value = vb_malloc(n_bins * sizeof(double));
    if (!s->freq_hz || !s->value) {
        vb_spectrum_free(s);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    s->n_bins = n_bins;
    return VB_OK;
}

static void describe(const vb_spectrum_plan *p, vb_spectrum *s)
{
    s->nfft = p->nfft;
    s->fs_hz = p->fs_hz;
    s->df_hz = p->fs_hz / (double)p->nfft;
    s->scaling = p->o.scaling;
    s->n_averages = p->count;
    s->coherent_gain = p->s1 / (double)p->nfft;
    s->enbw_bins = (double)p->nfft * p->s2 / (p->s1 * p->s1);
    s->enbw_hz = s->enbw_bins * s->df_hz;
    for (size_t k = 0; k < s->n_bins; k++)
        s->freq_hz[k] = (double)k * s->df_hz;
}

/* Samples of about 1e154 and above square to more than DBL_MAX in the FFT
 * magnitudes: VB_ERANGE naming the first bin that overflowed. */
static int overflow(vb_error *err, size_t k, double df_hz)
{
    return vb_error_set(err, VB_ERANGE,
                        "the spectrum overflows at %.6g Hz (bin %zu): the squared FFT magnitudes "
                        "exceed the double range; scale the samples down (--calibration)",
                        (double)k * df_hz, k);
}

int vb_spectrum_plan_result(const vb_spectrum_plan *p, vb_spectrum *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    if (p->count == 0)
        return vb_error_set(err, VB_EINVAL,
                            "nfft %zu is larger than the record: not one whole segment", p->nfft);
    int s = alloc_spectrum(out, p->n_bins, err);
    if (s) return s;
    describe(p, out);
    double norm = p->o.average == VB_AVG_LINEAR ? 1.0 / (double)p->count : 1.0;
    for (size_t k = 0; k < p->n_bins; k++)
        out->value[k] = scale_bin(p, p->acc[k] * norm, k);
    for (size_t k = 0; k < p->n_bins; k++)
        if (!isfinite(out->value[k])) {
            vb_spectrum_free(out);
            return overflow(err, k, p->fs_hz / (double)p->nfft);
        }
    return VB_OK;
}

/* A plan for a whole record x[0..n): nfft <= n and every sample finite. */
static int record_plan(size_t n, const double *x, double fs_hz, const vb_spectrum_opts *opts,
                       vb_spectrum_plan **p, vb_error *err)
{
    vb_spectrum_opts o = opts ? *opts : vb_spectrum_opts_default();
    *p = NULL;
    if (o.nfft > n)
        return vb_error_set(err, VB_EINVAL, "nfft %zu is larger than the record (%zu samples)",
                            o.nfft, n);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i])) return vb_error_set(err, VB_EINVAL, "sample %zu is not finite", i + 1);
    return vb_spectrum_plan_create(&o, fs_hz, p, err);
}

int vb_spectrum_compute(size_t n, const double *x, double fs_hz, const vb_spectrum_opts *opts,
                        vb_spectrum *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    vb_spectrum_plan *p = NULL;
    int s = record_plan(n, x, fs_hz, opts, &p, err);
    if (s) return s;
    vb_spectrum_plan_push(p, n, x);
    s = vb_spectrum_plan_result(p, out, err);
    vb_spectrum_plan_free(p);
    return s;
}

void vb_spectrum_free(vb_spectrum *s)
{
    if (!s) return;
    free(s->freq_hz);
    free(s->value);
    memset(s, 0, sizeof *s);
}

int vb_spectrum_integrate(vb_spectrum *s, int times, double f_low_cut_hz, vb_error *err)
{
    if (times != 1 && times != 2)
        return vb_error_set(err, VB_EINVAL, "integrate once or twice, not %d times", times);
    if (!(f_low_cut_hz > 0) || !isfinite(f_low_cut_hz))
        return vb_error_set(err, VB_EINVAL, "low-frequency cut must be > 0 Hz");
    int psd = s->scaling == VB_SCALE_PSD;
    for (size_t k = 0; k < s->n_bins; k++) {
        double f = s->freq_hz[k];
        if (f < f_low_cut_hz || f <= 0) {
            s->value[k] = 0;
            continue;
        }
        double w = pow(VB_TWO_PI * f, (double)times);
        s->value[k] /= psd ? w * w : w;
    }
    s->integrated += times;
    s->f_low_cut_hz = f_low_cut_hz;
    return VB_OK;
}

/* ---- spectrogram ------------------------------------------------------ */

int vb_spectrogram_compute(size_t n, const double *x, double fs_hz, const vb_spectrum_opts *opts,
                           vb_spectrogram *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    vb_spectrum_plan *p = NULL;
    int s = record_plan(n, x, fs_hz, opts, &p, err);
    if (s) return s;
    size_t frames = (n - p->nfft) / p->hop + 1, nb = p->n_bins;
    out->value = vb_malloc(frames * nb * sizeof(double));
    out->time_s = vb_malloc(frames * sizeof(double));
    out->freq_hz = vb_malloc(nb * sizeof(double));
    if (!out->value || !out->time_s || !out->freq_hz) {
        vb_spectrum_plan_free(p);
        vb_spectrogram_free(out);
        return vb_error_set(err, VB_ENOMEM, "out of memory (%zu frames)", frames);
    }
    out->n_frames = frames;
    out->n_bins = nb;
    out->df_hz = fs_hz / (double)p->nfft;
    out->dt_s = (double)p->hop / fs_hz;
    out->scaling = p->o.scaling;
    for (size_t k = 0; k < nb; k++)
        out->freq_hz[k] = (double)k * out->df_hz;
    for (size_t j = 0; j < frames; j++) {
        transform(p, x + j * p->hop);
        out->time_s[j] = ((double)(j * p->hop) + 0.5 * (double)p->nfft) / fs_hz;
        for (size_t k = 0; k < nb; k++)
            if (!isfinite(out->value[j * nb + k] = scale_bin(p, power(p->out, k), k))) {
                double df = out->df_hz;
                vb_spectrum_plan_free(p);
                vb_spectrogram_free(out);
                return overflow(err, k, df);
            }
    }
    vb_spectrum_plan_free(p);
    return VB_OK;
}

void vb_spectrogram_free(vb_spectrogram *s)
{
    if (!s) return;
    free(s->value);
    free(s->time_s);
    free(s->freq_hz);
    memset(s, 0, sizeof *s);
}
