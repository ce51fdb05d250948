/*
 * ema_fixture.h: closed-form FRF sets for the EMA tests (test_ema_lsfd.c,
 * test_ema_peak.c), written independently of src/ident with C99 complex
 * arithmetic:
 *   H_or(w) = (i w)^p [ sum_m ( A_orm / (i w - s_m) + conj(A_orm) / (i w - conj s_m) )
 *                       + UR_or - LR_or / w^2 ],
 *   s_m = -zeta_m w_m + i w_m sqrt(1 - zeta_m^2),  A_orm = psi_om L_rm,
 * plus optional complex Gaussian noise of rms noise_rel times each FRF's rms
 * (seeded, Box-Muller on test_rand).
 */
#ifndef VIBRA_TESTS_EMA_FIXTURE_H
#define VIBRA_TESTS_EMA_FIXTURE_H
#define SYNTH_PI 3.14159265358979323846

#include <complex.h>
#include <stdio.h>
#include <math.h>
#include <string.h>

#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/ema.h"
#include "vibra/ident/frfset.h"

typedef struct synth_model {
    size_t n_modes, n_out, n_ref;
    const double *f_hz, *zeta;         /* n_modes */
    const double *psi_re, *psi_im;     /* n_out per mode, mode m at m * n_out; psi_im may be NULL */
    const double *l_re, *l_im;         /* n_ref per mode; l_im may be NULL */
    double ur_re, ur_im, lr_re, lr_im; /* residuals, times (1 + 0.1 j) for FRF j */
    int kind;                          /* vb_frf_kind, power p */
} synth_model;

static inline double complex synth_residue(const synth_model *m, size_t o, size_t r, size_t k)
{
    double complex psi =
        m->psi_re[k * m->n_out + o] + I * (m->psi_im ? m->psi_im[k * m->n_out + o] : 0);
    double complex l = m->l_re[k * m->n_ref + r] + I * (m->l_im ? m->l_im[k * m->n_ref + r] : 0);
    return psi * l;
}

static inline double complex synth_pole(const synth_model *m, size_t k)
{
    double w = 2 * SYNTH_PI * m->f_hz[k], z = m->zeta[k];
    return -z * w + I * w * sqrt(1 - z * z);
}

static inline double synth_gauss(unsigned long long *st)
{
    double u = test_rand(st), v = test_rand(st);
    if (u < 1e-300) u = 1e-300;
    return sqrt(-2 * log(u)) * cos(2 * SYNTH_PI * v);
}

static inline vb_frfset *synth_set(const synth_model *m, size_t n_freq, double f0, double df,
                                   double noise_rel, unsigned long long seed)
{
    vb_frfset *s = NULL;
    vb_error err;
    cr_assert_eq(vb_frfset_create(n_freq, m->n_out, m->n_ref, &s, &err), VB_OK);
    s->kind = (vb_frf_kind)m->kind;
    for (size_t k = 0; k < n_freq; k++)
        s->freq_hz[k] = f0 + (double)k * df;
    for (size_t o = 0; o < m->n_out; o++) {
        snprintf(s->out[o].point, sizeof s->out[o].point, "%zu", o + 1);
        s->out[o].dir = 3;
    }
    for (size_t r = 0; r < m->n_ref; r++) {
        snprintf(s->ref[r].point, sizeof s->ref[r].point, "%zu", 2 * r + 1);
        s->ref[r].dir = 3;
    }
    unsigned long long st = seed;
    for (size_t r = 0; r < m->n_ref; r++)
        for (size_t o = 0; o < m->n_out; o++) {
            size_t j = r * m->n_out + o, i0 = vb_frfset_index(s, o, r);
            double g = 1 + 0.1 * (double)j, ss = 0;
            for (size_t k = 0; k < n_freq; k++) {
                double w = 2 * SYNTH_PI * s->freq_hz[k];
                double complex iw = I * w, h = 0;
                for (size_t q = 0; q < m->n_modes; q++) {
                    double complex a = synth_residue(m, o, r, q), p = synth_pole(m, q);
                    h += a / (iw - p) + conj(a) / (iw - conj(p));
                }
                h += g * (m->ur_re + I * m->ur_im);
                if (w > 0) h -= g * (m->lr_re + I * m->lr_im) / (w * w);
                for (int q = 0; q < m->kind; q++)
                    h *= iw;
                s->re[i0 + k] = creal(h);
                s->im[i0 + k] = cimag(h);
                ss += creal(h) * creal(h) + cimag(h) * cimag(h);
            }
            double sd = noise_rel * sqrt(ss / (double)n_freq / 2);
            for (size_t k = 0; noise_rel > 0 && k < n_freq; k++) {
                s->re[i0 + k] += sd * synth_gauss(&st);
                s->im[i0 + k] += sd * synth_gauss(&st);
            }
        }
    return s;
}

/* vb_ema_identify with every allocation made to fail in turn: VB_ENOMEM each
 * time one failed, VB_OK once none did. */
static inline void fixture_inject(const vb_frfset *s, const vb_ema_opts *o)
{
    for (long n = 1;; n++) {
        vb_ema_result res;
        vb_error err;
        vb_alloc_fail_at(n, 0);
        int rc = vb_ema_identify(s, o, &res, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(rc, VB_OK, "%s", err.message);
            vb_ema_result_free(&res);
            return;
        }
        cr_assert_eq(rc, VB_ENOMEM, "allocation %ld: status %d (%s)", n, rc, err.message);
    }
}

#endif
