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
#include <stdio.h>
#include <stdlib.h>

#include <cblas.h>
#include <lapacke.h>
#include <string.h>

#include "check.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/frfset.h"
#include "vibra/io/model_io.h"
#include "vibra/model/model.h"
#include "vibra/model/system.h"
#include "vibra/response/frf.h"

#define SYN_PI        3.14159265358979323846
#define SYN_MAX_MODES 8
#define SYN_MAX_DOF   16

typedef struct syn_model {
    size_t n_modes, n_out, n_ref;
    double f_hz[SYN_MAX_MODES], zeta[SYN_MAX_MODES];
    double complex psi[SYN_MAX_MODES][SYN_MAX_DOF]; /* shape over the responses */
    double complex L[SYN_MAX_MODES][SYN_MAX_DOF];   /* participation over the references */
} syn_model;

__attribute__((unused)) static double complex syn_pole(const syn_model *m, size_t j)
{
    double w = 2 * SYN_PI * m->f_hz[j], z = m->zeta[j];
    return CMPLX(-z * w, w * sqrt(1 - z * z));
}

/* The set on lines f0 + k df, k < nf. */
__attribute__((unused)) static vb_frfset *syn_set(const syn_model *m, size_t nf, double f0,
                                                  double df)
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
__attribute__((unused)) static void syn_noise(vb_frfset *set, double snr_db,
                                              unsigned long long seed)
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

/* Three well separated real normal modes, four responses, one reference. */
__attribute__((unused)) static syn_model syn_model_single(void)
{
    syn_model m = {.n_modes = 3,
                   .n_out = 4,
                   .n_ref = 1,
                   .f_hz = {23.7, 41.3, 58.9},
                   .zeta = {0.012, 0.021, 0.0083}};
    const double psi[3][4] = {
        {0.31, 0.62, 0.87, 1.0}, {0.93, 0.71, -0.38, -0.88}, {0.77, -0.92, -0.21, 0.64}};
    for (size_t j = 0; j < 3; j++) {
        for (size_t o = 0; o < 4; o++)
            m.psi[j][o] = psi[j][o] * 1e-3 * (double)(j + 1);
        m.L[j][0] = CMPLX(0, -1.0 / (2 * 2 * SYN_PI * m.f_hz[j])); /* unit modal mass */
    }
    return m;
}

/* Four modes, two references: 31.2 and 31.42 Hz 0.7 % apart with different
 * participation, one complex mode (psi with a 35 degree phase spread), one at
 * 97 % of the band's top. */
__attribute__((unused)) static syn_model syn_model_poly(void)
{
    syn_model m = {.n_modes = 4,
                   .n_out = 5,
                   .n_ref = 2,
                   .f_hz = {18.3, 31.2, 31.42, 77.6},
                   .zeta = {0.015, 0.009, 0.011, 0.006}};
    const double psi[4][5] = {{0.2, 0.5, 0.8, 1.0, 0.9},
                              {1.0, 0.4, -0.6, -0.9, 0.3},
                              {0.3, -1.0, 0.2, 0.7, -0.5},
                              {0.6, -0.4, 1.0, -0.8, 0.35}};
    const double L[4][2] = {{1.0, 0.45}, {1.0, -0.8}, {0.3, 1.0}, {0.7, 0.9}};
    for (size_t j = 0; j < 4; j++) {
        for (size_t o = 0; o < 5; o++) {
            double ph = j == 2 ? (double)o * 35.0 / 4 * SYN_PI / 180 : 0;
            m.psi[j][o] = psi[j][o] * cexp(I * ph);
        }
        for (size_t r = 0; r < 2; r++)
            m.L[j][r] = CMPLX(0, -L[j][r] / (4 * SYN_PI * m.f_hz[j]));
    }
    return m;
}

/* The poles of a vibra model: eigenvalues of [0 I; -M^-1 K  -M^-1 C]. */
__attribute__((unused)) static size_t syn_model_poles(const vb_system *sys, double complex *s)
{
    size_t n = sys->n, n2 = 2 * n;
    double *A = calloc(n2 * n2, sizeof(double)), *Mi = calloc(n * n, sizeof(double));
    double wr[32], wi[32];
    lapack_int ipiv[16];
    for (size_t i = 0; i < n; i++)
        Mi[i * n + i] = 1;
    double *Mc = malloc(n * n * sizeof(double));
    memcpy(Mc, sys->M, n * n * sizeof(double));
    cr_assert_eq(LAPACKE_dgesv(LAPACK_COL_MAJOR, (int)n, (int)n, Mc, (int)n, ipiv, Mi, (int)n), 0);
    for (size_t i = 0; i < n; i++)
        A[(n + i) * n2 + i] = 1;
    double *MK = malloc(n * n * sizeof(double)), *MC = malloc(n * n * sizeof(double));
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, (int)n, (int)n, -1, Mi, (int)n,
                sys->K, (int)n, 0, MK, (int)n);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, (int)n, (int)n, -1, Mi, (int)n,
                sys->C, (int)n, 0, MC, (int)n);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            A[j * n2 + n + i] = MK[j * n + i], A[(n + j) * n2 + n + i] = MC[j * n + i];
    cr_assert_eq(
        LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', (int)n2, A, (int)n2, wr, wi, NULL, 1, NULL, 1),
        0);
    size_t m = 0;
    for (size_t i = 0; i < n2; i++)
        if (wi[i] > 0) s[m++] = CMPLX(wr[i], wi[i]);
    free(A), free(Mi), free(Mc), free(MK), free(MC);
    return m;
}

/* A vibra model (three masses, non-proportional dampers), its receptances
 * from mass a to every mass on 600 lines from 1 Hz to 1.4 x its highest
 * natural frequency (vibra/response/frf.h, direct), and its poles s (3). */
__attribute__((unused)) static vb_frfset *syn_vibra_set(vb_model **model, vb_system *sys,
                                                        double complex *s)
{
    const char *yaml = "name: three masses, non-proportional dampers\n"
                       "masses:\n"
                       "  - {dof: a, m: 2.3}\n"
                       "  - {dof: b, m: 1.7}\n"
                       "  - {dof: c, m: 0.9}\n"
                       "springs:\n"
                       "  - {between: [ground, a], k: 4.1e4}\n"
                       "  - {between: [a, b], k: 2.7e4}\n"
                       "  - {between: [b, c], k: 1.9e4}\n"
                       "dampers:\n"
                       "  - {between: [ground, a], c: 6.5}\n"
                       "  - {between: [b, c], c: 2.1}\n";
    cr_assert_eq(vb_model_parse_yaml(yaml, strlen(yaml), "t.yaml", model, NULL), VB_OK);
    cr_assert_eq(vb_model_assemble(*model, sys, NULL), VB_OK);
    size_t nm = syn_model_poles(sys, s);
    cr_assert_eq(nm, 3);
    double ftop = 0;
    for (size_t j = 0; j < nm; j++)
        ftop = fmax(ftop, cabs(s[j]) / (2 * SYN_PI));
    size_t nf = 600;
    vb_frfset *set = NULL;
    cr_assert_eq(vb_frfset_create(nf, 3, 1, &set, NULL), VB_OK);
    set->kind = VB_FRF_KIND_RECEPTANCE;
    for (size_t k = 0; k < nf; k++)
        set->freq_hz[k] = 1.0 + (double)k * (1.4 * ftop / (double)nf);
    vb_frf_opts fo = vb_frf_opts_default();
    for (size_t o = 0; o < 3; o++)
        cr_assert_eq(vb_frf_eval(sys, 0, (long)o, &fo, nf, set->freq_hz,
                                 set->re + vb_frfset_index(set, o, 0),
                                 set->im + vb_frfset_index(set, o, 0), NULL),
                     VB_OK);
    return set;
}

/* ---- sweeps of a parametric estimator (ema_impl.h) ---- */

#define SYN_NORD_MAX 64

typedef int (*syn_estimator)(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_orders,
                             const size_t *orders, ema_order_poles *per, vb_error *err);

typedef struct sweep {
    size_t n;
    size_t orders[SYN_NORD_MAX];
    ema_order_poles per[SYN_NORD_MAX];
} sweep;

/* est on lines [lo, hi) at orders pmin, pmin + step, .., pmax, asserting success. */
__attribute__((unused)) static void syn_sweep(syn_estimator est, const vb_frfset *set, size_t lo,
                                              size_t hi, size_t pmin, size_t pmax, size_t step,
                                              sweep *sw)
{
    memset(sw, 0, sizeof *sw);
    for (size_t p = pmin; p <= pmax; p += step)
        sw->orders[sw->n++] = p;
    vb_error err;
    vb_error_clear(&err);
    int st = est(set, lo, hi, sw->n, sw->orders, sw->per, &err);
    cr_assert_eq(st, VB_OK, "%s", err.message);
}

__attribute__((unused)) static void sweep_free(sweep *sw)
{
    for (size_t i = 0; i < sw->n; i++)
        ema_order_poles_free(&sw->per[i]);
}

/* The refusals every estimator owes on 40 lines: order top needing `lines`
 * lines (the message names the order and both counts), order 0, an empty
 * band, an all-zero set. */
__attribute__((unused)) static void syn_bad_sizes(syn_estimator est, size_t top, const char *lines)
{
    syn_model m = syn_model_single();
    vb_frfset *set = syn_set(&m, 40, 5.0, 2.0);
    size_t orders[2] = {10, top}, zero = 0;
    ema_order_poles per[2] = {{0}};
    vb_error err;
    vb_error_clear(&err);
    char what[32];
    snprintf(what, sizeof what, "order %zu", top);
    cr_assert_eq(est(set, 0, 40, 2, orders, per, &err), VB_EINVAL);
    cr_assert(strstr(err.message, what) && strstr(err.message, lines) &&
                  strstr(err.message, "has 40"),
              "%s", err.message);
    cr_assert_eq(est(set, 0, 40, 1, &zero, per, &err), VB_EINVAL);
    cr_assert_eq(est(set, 5, 5, 1, orders, per, &err), VB_EINVAL);
    memset(set->re, 0, 40 * 4 * sizeof(double));
    memset(set->im, 0, 40 * 4 * sizeof(double));
    cr_assert_eq(est(set, 0, 40, 1, orders, per, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "zero"), "%s", err.message);
    vb_frfset_free(set);
}

/* Every allocation of est at orders 4, 6, 8 on a small two-reference set made
 * to fail in turn: VB_ENOMEM each time, nothing leaked, then VB_OK. */
__attribute__((unused)) static void syn_fault_injection(syn_estimator est, const vb_frfset *set)
{
    size_t orders[3] = {4, 6, 8};
    for (long n = 1;; n++) {
        ema_order_poles per[3] = {{0}};
        vb_alloc_fail_at(n, 0);
        int st = est(set, 0, set->n_freq, 3, orders, per, NULL);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        for (int i = 0; i < 3; i++)
            ema_order_poles_free(&per[i]);
        if (!failed) {
            cr_assert_eq(st, VB_OK);
            break;
        }
        cr_assert_eq(st, VB_ENOMEM, "allocation %ld: status %d", n, st);
    }
}

#endif
