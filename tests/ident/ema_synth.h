/*
 * ema_synth.h: synthetic FRF sets for the parametric EMA tests
 * (test_ema_lscf.c, test_ema_lsce.c), in closed form from a modal model:
 *     H_or(w) = sum_m ( A_orm / (i w - s_m) + conj(A_orm) / (i w - conj s_m) ),
 *     A_orm = psi_om L_rm,  s_m = -zeta_m w_m + i w_m sqrt(1 - zeta_m^2),
 * receptance, on a uniform grid; and seeded complex Gaussian noise at a
 * stated signal-to-noise ratio per FRF. Header-only (static functions), so
 * each test file is one translation unit as the build expects.
 */
#ifndef VIBRA_TESTS_EMA_SYNTH_H
#define VIBRA_TESTS_EMA_SYNTH_H

#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/ident/frfset.h"

#define SYN_PI 3.14159265358979323846
#define SYN_MAX_MODES 8
#define SYN_MAX_DOF 16

typedef struct syn_model {
    size_t n_modes, n_out, n_ref;
    double f_hz[SYN_MAX_MODES], zeta[SYN_MAX_MODES];
    double complex psi[SYN_MAX_MODES][SYN_MAX_DOF]; /* shape over the responses */
    double complex L[SYN_MAX_MODES][SYN_MAX_DOF];   /* participation over the references */
} syn_model;

static double complex syn_pole(const syn_model *m, size_t j)
{
    double w = 2 * SYN_PI * m->f_hz[j], z = m->zeta[j];
    return CMPLX(-z * w, w * sqrt(1 - z * z));
}

/* The set on lines f0 + k df, k < nf. */
static vb_frfset *syn_set(const syn_model *m, size_t nf, double f0, double df)
{
    vb_frfset *set = NULL;
    cr_assert_eq(vb_frfset_create(nf, m->n_out, m->n_ref, &set, NULL), VB_OK);
    set->kind = VB_FRF_KIND_RECEPTANCE;
    for (size_t k = 0; k < nf; k++)
        set->freq_hz[k] = f0 + (double)k * df;
    for (size_t r = 0; r < m->n_ref; r++)
        for (size_t o = 0; o < m->n_out; o++) {
            size_t at = vb_frfset_index(set, o, r);
            for (size_t k = 0; k < nf; k++) {
                double complex iw = I * 2 * SYN_PI * set->freq_hz[k], h = 0;
                for (size_t j = 0; j < m->n_modes; j++) {
                    double complex A = m->psi[j][o] * m->L[j][r], s = syn_pole(m, j);
                    h += A / (iw - s) + conj(A) / (iw - conj(s));
                }
                set->re[at + k] = creal(h), set->im[at + k] = cimag(h);
            }
        }
    for (size_t o = 0; o < m->n_out; o++)
        snprintf(set->out[o].point, VB_DOF_NAME_MAX, "%zu", o + 1), set->out[o].dir = 3;
    for (size_t r = 0; r < m->n_ref; r++)
        snprintf(set->ref[r].point, VB_DOF_NAME_MAX, "%zu", r + 1), set->ref[r].dir = 3;
    return set;
}

static double syn_gauss(unsigned long long *state)
{
    double u = test_rand(state), v = test_rand(state);
    if (u < 1e-300) u = 1e-300;
    return sqrt(-2 * log(u)) * cos(2 * SYN_PI * v);
}

/* Complex Gaussian noise on every FRF: per line, variance (rms |H| over the
 * FRF)^2 10^(-snr_db/10), split equally between real and imaginary parts. */
static void syn_noise(vb_frfset *set, double snr_db, unsigned long long seed)
{
    unsigned long long st = seed;
    for (size_t c = 0; c < set->n_out * set->n_ref; c++) {
        double *re = set->re + c * set->n_freq, *im = set->im + c * set->n_freq, p = 0;
        for (size_t k = 0; k < set->n_freq; k++)
            p += re[k] * re[k] + im[k] * im[k];
        double sd = sqrt(p / (double)set->n_freq * pow(10, -snr_db / 10) / 2);
        for (size_t k = 0; k < set->n_freq; k++)
            re[k] += sd * syn_gauss(&st), im[k] += sd * syn_gauss(&st);
    }
}

#endif
