/*
 * envelope.c: the Hilbert envelope spectrum of a band, with the band chosen
 * by the user or by the largest spectral kurtosis (vibra/diagnose.h).
 *
 * Band-pass and Hilbert transform are one step: the record's FFT is kept in
 * the band on positive frequencies only, doubled, and transformed back, which
 * gives the analytic signal of the band; its modulus is the envelope. One
 * FFT pair over the (zero-padded) record; the padding is discarded.
 */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/fftw_lock_internal.h"
#include "base/util_internal.h"
#include "vibra/signal/envelope.h"
#include "vibra/base/alloc.h"

vb_envelope_opts vb_envelope_opts_default(void)
{
    vb_envelope_opts o = {0.0, 0.0, 1000.0, 500.0, 0};
    return o;
}

static size_t pow2_at_least(size_t n)
{
    size_t p = 1;
    while (p < n)
        p <<= 1;
    return p;
}

/* Spectral kurtosis per bin of a Hann STFT with window nw, hop nw/4. */
static int stft_kurtosis(size_t n, const double *x, size_t nw, double *sk)
{
    size_t nb = nw / 2 + 1, hop = nw / 4, frames = 0;
    double *in = fftw_alloc_real(nw), *w = vb_malloc(nw * sizeof *w);
    fftw_complex *out = fftw_alloc_complex(nb);
    double *m2 = vb_calloc(nb, sizeof *m2), *m4 = vb_calloc(nb, sizeof *m4);
    int ok = in && w && out && m2 && m4;
    fftw_plan p = ok ? vb_fftw_plan_r2c_1d((int)nw, in, out, FFTW_ESTIMATE) : NULL;
    if (p) {
        vb_window hann = {VB_WINDOW_HANN, 0};
        vb_window_fill(&hann, nw, w);
        for (size_t s = 0; s + nw <= n; s += hop, frames++) {
            for (size_t i = 0; i < nw; i++)
                in[i] = x[s + i] * w[i];
            fftw_execute(p);
            for (size_t k = 0; k < nb; k++) {
                double a2 = out[k][0] * out[k][0] + out[k][1] * out[k][1];
                m2[k] += a2;
                m4[k] += a2 * a2;
            }
        }
        for (size_t k = 0; k < nb; k++)
            sk[k] = m2[k] > 0 ? (double)frames * m4[k] / (m2[k] * m2[k]) - 2.0 : 0.0;
        vb_fftw_destroy_plan(p);
    }
    fftw_free(in);
    fftw_free(out);
    free(w);
    free(m2);
    free(m4);
    return p ? VB_OK : VB_ENOMEM;
}

/* Band of largest spectral kurtosis over window lengths 16..256. */
static int choose_band(size_t n, const double *x, double fs, const vb_envelope_opts *o,
                       vb_envelope *e, vb_error *err)
{
    double best = -INFINITY, sk[129];
    for (size_t nw = 16; nw <= 256 && nw <= n / 8; nw *= 2) {
        double half = 2.0 * fs / (double)nw;
        if (2 * half < o->min_bandwidth_hz) break;
        if (stft_kurtosis(n, x, nw, sk)) return vb_error_set(err, VB_ENOMEM, "out of memory");
        for (size_t k = 1; k < nw / 2; k++) {
            double fc = (double)k * fs / (double)nw;
            if (fc - half < o->min_freq_hz || fc + half > 0.49 * fs || !(sk[k] > best)) continue;
            best = sk[k];
            e->f_lo_hz = fc - half;
            e->f_hi_hz = fc + half;
        }
    }
    if (!isfinite(best))
        return vb_error_set(err, VB_EINVAL,
                            "no envelope band of >= %g Hz between %g Hz and 0.49 fs: give one",
                            o->min_bandwidth_hz, o->min_freq_hz);
    e->by_kurtosis = 1;
    e->kurtosis = best;
    return VB_OK;
}

/* Envelope |analytic signal of the band| of x into env[0..n). */
static int hilbert_envelope(size_t n, const double *x, double fs, double lo, double hi, double *env)
{
    size_t N = pow2_at_least(n), nb = N / 2 + 1;
    double *in = fftw_alloc_real(N);
    fftw_complex *X = fftw_alloc_complex(nb), *z = fftw_alloc_complex(N);
    fftw_plan pf = NULL, pb = NULL;
    if (in && X && z) {
        pf = vb_fftw_plan_r2c_1d((int)N, in, X, FFTW_ESTIMATE);
        pb = vb_fftw_plan_dft_1d((int)N, z, z, FFTW_BACKWARD, FFTW_ESTIMATE);
    }
    int ok = pf && pb;
    if (ok) {
        memcpy(in, x, n * sizeof(double));
        memset(in + n, 0, (N - n) * sizeof(double));
        fftw_execute(pf);
        memset(z, 0, N * sizeof(fftw_complex));
        for (size_t k = 1; k < nb; k++) {
            double f = (double)k * fs / (double)N;
            if (f < lo || f > hi) continue;
            z[k][0] = 2.0 * X[k][0] / (double)N;
            z[k][1] = 2.0 * X[k][1] / (double)N;
        }
        fftw_execute(pb);
        for (size_t i = 0; i < n; i++)
            env[i] = hypot(z[i][0], z[i][1]);
    }
    if (pf) vb_fftw_destroy_plan(pf);
    if (pb) vb_fftw_destroy_plan(pb);
    fftw_free(in);
    fftw_free(X);
    fftw_free(z);
    return ok ? VB_OK : VB_ENOMEM;
}

static int check_band(double lo, double hi, double fs, size_t n, vb_error *err)
{
    if (!(lo >= 0) || !(hi > lo))
        return vb_error_set(err, VB_EINVAL, "envelope band %g-%g Hz is empty", lo, hi);
    if (hi > 0.5 * fs)
        return vb_error_set(err, VB_EINVAL, "envelope band edge %g Hz is above Nyquist (%g Hz)", hi,
                            0.5 * fs);
    if (hi - lo < 2.0 * fs / (double)n)
        return vb_error_set(err, VB_EINVAL, "envelope band narrower than two spectral lines");
    return VB_OK;
}

int vb_envelope_compute(size_t n, const double *x, double fs_hz, const vb_envelope_opts *opts,
                        vb_envelope *out, vb_error *err)
{
    vb_envelope_opts o = opts ? *opts : vb_envelope_opts_default();
    memset(out, 0, sizeof *out);
    if (n < 64) return vb_error_set(err, VB_EINVAL, "record too short for an envelope (%zu)", n);
    int s = VB_OK;
    if (o.f_lo_hz == 0 && o.f_hi_hz == 0)
        s = choose_band(n, x, fs_hz, &o, out, err);
    else {
        out->f_lo_hz = o.f_lo_hz;
        out->f_hi_hz = o.f_hi_hz;
    }
    if (!s) s = check_band(out->f_lo_hz, out->f_hi_hz, fs_hz, n, err);
    if (s) return s;
    double *env = vb_malloc(n * sizeof *env);
    if (!env || hilbert_envelope(n, x, fs_hz, out->f_lo_hz, out->f_hi_hz, env)) {
        free(env);
        return vb_error_set(err, VB_ENOMEM, "out of memory (envelope of %zu samples)", n);
    }
    vb_spectrum_opts so = vb_spectrum_opts_default();
    so.scaling = VB_SCALE_RMS;
    so.nfft = o.nfft;
    if (so.nfft == 0)
        for (so.nfft = 8; so.nfft * 4 <= n;)
            so.nfft *= 2;
    s = vb_spectrum_compute(n, env, fs_hz, &so, &out->spectrum, err);
    free(env);
    return s;
}

void vb_envelope_free(vb_envelope *e)
{
    if (!e) return;
    vb_spectrum_free(&e->spectrum);
    memset(e, 0, sizeof *e);
}
