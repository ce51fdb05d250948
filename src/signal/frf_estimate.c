/*
 * frf_estimate.c: H1/H2 and coherence from two records (vibra/frf_estimate.h).
 *
 * One FFTW r2c plan, executed on the windowed (mean-removed) input and output
 * segment in turn; auto and cross spectra are summed per bin.
 */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/fftw_lock_internal.h"
#include "vibra/signal/frf_estimate.h"
#include "vibra/base/alloc.h"

vb_frf_estimate_opts vb_frf_estimate_opts_default(void)
{
    vb_frf_estimate_opts o;
    o.window.kind = VB_WINDOW_HANN;
    o.window.beta = 0;
    o.nfft = 4096;
    o.overlap = 0.5;
    o.estimator = VB_FRF_H1;
    return o;
}

typedef struct sums {
    double *gxx, *gyy, *cre, *cim; /* Gxy = cre + i cim */
} sums;

static int check(size_t n, const double *x, const double *y, double fs,
                 const vb_frf_estimate_opts *o, vb_error *err)
{
    if (!(fs > 0) || !isfinite(fs)) return vb_error_set(err, VB_EINVAL, "fs must be > 0");
    if (o->nfft < 8 || o->nfft > n)
        return vb_error_set(err, VB_EINVAL, "nfft %zu must be in [8, record length %zu]", o->nfft,
                            n);
    if (!(o->overlap >= 0 && o->overlap <= 0.95))
        return vb_error_set(err, VB_EINVAL, "overlap must be in [0, 0.95]");
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]) || !isfinite(y[i]))
            return vb_error_set(err, VB_EINVAL, "sample %zu is not finite", i + 1);
    return VB_OK;
}

/* Window segment s of length N (mean removed) into in. */
static void load(double *in, const double *s, const double *w, size_t N)
{
    double mean = 0;
    for (size_t i = 0; i < N; i++)
        mean += s[i];
    mean /= (double)N;
    for (size_t i = 0; i < N; i++)
        in[i] = (s[i] - mean) * w[i];
}

static size_t accumulate(size_t n, const double *x, const double *y, const vb_frf_estimate_opts *o,
                         double *w, double *in, fftw_complex *X, fftw_complex *Y, fftw_plan px,
                         fftw_plan py, sums *g)
{
    size_t N = o->nfft, nb = N / 2 + 1, ov = (size_t)floor(o->overlap * (double)N + 0.5);
    size_t hop = ov >= N ? 1 : N - ov, count = 0;
    for (size_t s = 0; s + N <= n; s += hop, count++) {
        load(in, x + s, w, N);
        fftw_execute(px);
        load(in, y + s, w, N);
        fftw_execute(py);
        for (size_t k = 0; k < nb; k++) {
            g->gxx[k] += X[k][0] * X[k][0] + X[k][1] * X[k][1];
            g->gyy[k] += Y[k][0] * Y[k][0] + Y[k][1] * Y[k][1];
            g->cre[k] += X[k][0] * Y[k][0] + X[k][1] * Y[k][1];
            g->cim[k] += X[k][0] * Y[k][1] - X[k][1] * Y[k][0];
        }
    }
    return count;
}

static void finish(const sums *g, vb_frf_estimate *f)
{
    for (size_t k = 0; k < f->n_bins; k++) {
        double gxx = g->gxx[k], gyy = g->gyy[k], re = g->cre[k], im = g->cim[k];
        double c2 = re * re + im * im;
        f->coherence[k] = gxx > 0 && gyy > 0 ? c2 / (gxx * gyy) : 0;
        if (f->estimator == VB_FRF_H1) {
            f->re[k] = gxx > 0 ? re / gxx : 0;
            f->im[k] = gxx > 0 ? im / gxx : 0;
        } else { /* Gyy / conj(Gxy) = Gyy Gxy / |Gxy|^2 */
            f->re[k] = c2 > 0 ? gyy * re / c2 : 0;
            f->im[k] = c2 > 0 ? gyy * im / c2 : 0;
        }
    }
}

int vb_frf_estimate_compute(size_t n, const double *x, const double *y, double fs_hz,
                            const vb_frf_estimate_opts *opts, vb_frf_estimate *out, vb_error *err)
{
    vb_frf_estimate_opts o = opts ? *opts : vb_frf_estimate_opts_default();
    memset(out, 0, sizeof *out);
    int s = check(n, x, y, fs_hz, &o, err);
    if (s) return s;
    size_t N = o.nfft, nb = N / 2 + 1;
    double *w = vb_malloc(N * sizeof *w), *in = fftw_alloc_real(N),
           *buf = vb_calloc(4 * nb, sizeof *buf);
    fftw_complex *X = fftw_alloc_complex(nb), *Y = fftw_alloc_complex(nb);
    out->freq_hz = vb_malloc(nb * sizeof(double));
    out->re = vb_malloc(nb * sizeof(double));
    out->im = vb_malloc(nb * sizeof(double));
    out->coherence = vb_malloc(nb * sizeof(double));
    fftw_plan px = NULL, py = NULL;
    if (w && in && buf && X && Y && out->freq_hz && out->re && out->im && out->coherence) {
        px = vb_fftw_plan_r2c_1d((int)N, in, X, FFTW_ESTIMATE);
        py = vb_fftw_plan_r2c_1d((int)N, in, Y, FFTW_ESTIMATE);
    }
    if (px && py) {
        vb_window_fill(&o.window, N, w);
        sums g = {buf, buf + nb, buf + 2 * nb, buf + 3 * nb};
        out->n_bins = nb;
        out->df_hz = fs_hz / (double)N;
        out->estimator = o.estimator;
        for (size_t k = 0; k < nb; k++)
            out->freq_hz[k] = (double)k * out->df_hz;
        out->n_averages = accumulate(n, x, y, &o, w, in, X, Y, px, py, &g);
        finish(&g, out);
    } else {
        vb_frf_estimate_free(out);
        s = vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    if (px) vb_fftw_destroy_plan(px);
    if (py) vb_fftw_destroy_plan(py);
    free(w);
    free(buf);
    fftw_free(in);
    fftw_free(X);
    fftw_free(Y);
    return s;
}

void vb_frf_estimate_free(vb_frf_estimate *f)
{
    if (!f) return;
    free(f->freq_hz);
    free(f->re);
    free(f->im);
    free(f->coherence);
    memset(f, 0, sizeof *f);
}
