/*
 * sdof_step.c: the exact piecewise-linear SDOF step and band-limited upsampling
 * (sdof_step_internal.h).
 */
#include "response/sdof_step_internal.h"

#include <fftw3.h>
#include <math.h>
#include <string.h>

#include "base/fftw_lock_internal.h"
#include "vibra/base/error.h"

void vb_sdof_pl_coeffs(double w, double z, double dt, vb_pl_coeffs *c)
{
    double s1 = sqrt(1.0 - z * z), wd = w * s1;
    double e = exp(-z * w * dt), sn = sin(wd * dt), cs = cos(wd * dt);
    double k = w * w; /* stiffness per unit mass */
    c->a11 = e * (z / s1 * sn + cs);
    c->a12 = e * sn / wd;
    c->a21 = -e * w / s1 * sn;
    c->a22 = e * (cs - z / s1 * sn);
    c->b11 = (2 * z / (w * dt) +
              e * (((1 - 2 * z * z) / (wd * dt) - z / s1) * sn - (1 + 2 * z / (w * dt)) * cs)) /
             k;
    c->b12 =
        (1 - 2 * z / (w * dt) + e * ((2 * z * z - 1) / (wd * dt) * sn + 2 * z / (w * dt) * cs)) / k;
    c->b21 = (-1 / dt + e * ((w / s1 + z / (dt * s1)) * sn + cs / dt)) / k;
    c->b22 = (1 - e * (z / s1 * sn + cs)) / (k * dt);
}

int vb_resample_up(size_t n, const double *x, size_t factor, double *out)
{
    size_t nfft = 2;
    while (nfft < 2 * n)
        nfft *= 2;
    size_t nup = nfft * factor, nout = factor * (n - 1) + 1;
    double *buf = fftw_malloc(sizeof(double) * nup);
    fftw_complex *spec = fftw_malloc(sizeof(fftw_complex) * (nup / 2 + 1));
    if (!buf || !spec) {
        fftw_free(buf);
        fftw_free(spec);
        return VB_ENOMEM;
    }
    fftw_plan fwd = vb_fftw_plan_r2c_1d((int)nfft, buf, spec, FFTW_ESTIMATE);
    fftw_plan inv = vb_fftw_plan_c2r_1d((int)nup, spec, buf, FFTW_ESTIMATE);
    memset(buf, 0, sizeof(double) * nup);
    memcpy(buf, x, sizeof(double) * n);
    fftw_execute(fwd);
    size_t half = nfft / 2;
    spec[half][0] *= 0.5; /* split the Nyquist bin between +fs/2 and -fs/2 */
    spec[half][1] = 0.0;
    memset(spec + half + 1, 0, sizeof(fftw_complex) * (nup / 2 - half));
    fftw_execute(inv);
    double scale = 1.0 / (double)nfft;
    for (size_t i = 0; i < nout; i++)
        out[i] = buf[i] * scale;
    vb_fftw_destroy_plan(fwd);
    vb_fftw_destroy_plan(inv);
    fftw_free(buf);
    fftw_free(spec);
    return VB_OK;
}
