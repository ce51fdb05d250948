/*
 * oma_sim.h: the white-noise response of a known 3-DOF model, for the OMA
 * tests (test_oma_fdd.c, test_oma_ssi.c).
 *
 * The model: a grounded chain ground - k1 - m1 - k2 - m2 - k3 - m3 with
 * high-entropy masses and stiffnesses; its undamped modes (vb_modal_solve)
 * are the reference, and the damping matrix is built from them so that the
 * modal damping ratios are exactly zeta_ref:
 *   C = M Phi diag(2 zeta_j w_j) Phi^T M      (Phi mass-normalised),
 * so the poles are s = -zeta_j w_j +- i w_j sqrt(1 - zeta_j^2) and the
 * shapes are Phi's columns (classical damping).
 *
 * The response is exact in discrete time: the state x = [q; v] obeys
 * x' = A x + B u with u constant over each sample (zero-order hold), so
 *   x_{k+1} = Ad x_k + Bd u_k,  [Ad Bd; 0 I] = expm([A B; 0 0] dt)
 * (vb_expm; Van Loan's block form), whose discrete poles are exactly
 * e^{s dt}. u_k is seeded Gaussian white noise (Box-Muller on test_rand) at
 * every DOF; the outputs are the displacements q plus independent Gaussian
 * measurement noise of noise_rel times each channel's RMS. The first
 * burn_s seconds are dropped, so the record is stationary.
 */
#ifndef VIBRA_TESTS_OMA_SIM_H
#define VIBRA_TESTS_OMA_SIM_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/vibra.h"

#define SIM_N 3

typedef struct sim_ref {
    double freq_hz[SIM_N], zeta[SIM_N];
    double shape[SIM_N * SIM_N]; /* column j: mode j at the 3 DOFs */
} sim_ref;

static const double sim_mass[SIM_N] = {2.385, 1.731, 1.127};
static const double sim_stiff[SIM_N] = {9.3e3, 7.15e3, 4.82e3};
static const double sim_zeta[SIM_N] = {0.0123, 0.0171, 0.0238};

static inline double sim_gauss(unsigned long long *st)
{
    double u1 = test_rand(st), u2 = test_rand(st);
    if (u1 < 1e-300) u1 = 1e-300;
    return sqrt(-2 * log(u1)) * cos(6.283185307179586 * u2);
}

/* The model's modes (reference) and the n x n M, K. */
static inline void sim_modes(sim_ref *ref, double *M, double *K, double *Phi, double *w)
{
    vb_model *model = vb_model_create("oma-chain");
    const char *names[SIM_N] = {"m1", "m2", "m3"};
    for (size_t i = 0; i < SIM_N; i++)
        cr_assert_eq(vb_model_add_dof(model, names[i], VB_DOF_TRANSLATION, sim_mass[i], 0, NULL,
                                      NULL),
                     0);
    for (size_t i = 0; i < SIM_N; i++)
        cr_assert_eq(vb_model_add_element(model, VB_ELEMENT_SPRING, NULL,
                                          i == 0 ? VB_GROUND : (long)i - 1, (long)i, sim_stiff[i],
                                          0, 0, NULL),
                     0);
    vb_system sys;
    vb_modes modes;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_model_assemble(model, &sys, &err), 0, "%s", err.message);
    cr_assert_eq(vb_modal_solve(&sys, NULL, &modes, &err), 0, "%s", err.message);
    memcpy(M, sys.M, sizeof(double) * SIM_N * SIM_N);
    memcpy(K, sys.K, sizeof(double) * SIM_N * SIM_N);
    memcpy(Phi, modes.shape, sizeof(double) * SIM_N * SIM_N);
    for (size_t j = 0; j < SIM_N; j++) {
        w[j] = modes.omega_rad_s[j];
        ref->freq_hz[j] = modes.freq_hz[j];
        ref->zeta[j] = sim_zeta[j];
    }
    memcpy(ref->shape, modes.shape, sizeof(double) * SIM_N * SIM_N);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* Solve the SIM_N x SIM_N system M X = B in place (Gauss-Jordan, M is
 * diagonal here but kept general). */
static inline void sim_minv(const double *M, double *Mi)
{
    double a[SIM_N * SIM_N];
    memcpy(a, M, sizeof a);
    for (size_t i = 0; i < SIM_N * SIM_N; i++)
        Mi[i] = (i % (SIM_N + 1)) == 0;
    for (size_t c = 0; c < SIM_N; c++) {
        double p = a[c * SIM_N + c];
        for (size_t j = 0; j < SIM_N; j++) {
            a[j * SIM_N + c] /= p;
            Mi[j * SIM_N + c] /= p;
        }
        for (size_t r = 0; r < SIM_N; r++) {
            if (r == c) continue;
            double f = a[c * SIM_N + r];
            for (size_t j = 0; j < SIM_N; j++) {
                a[j * SIM_N + r] -= f * a[j * SIM_N + c];
                Mi[j * SIM_N + r] -= f * Mi[j * SIM_N + c];
            }
        }
    }
}

/* A record of duration_s at fs_hz (after burn_s dropped); the caller frees it. */
static inline vb_signal *sim_record(double fs_hz, double duration_s, double noise_rel,
                             unsigned long long seed, sim_ref *ref)
{
    enum { N = SIM_N, S = 2 * SIM_N, G = 3 * SIM_N };
    double M[N * N], K[N * N], Phi[N * N], w[N], C[N * N], Mi[N * N];
    sim_modes(ref, M, K, Phi, w);
    /* C = M Phi D Phi^T M */
    double MP[N * N];
    for (size_t i = 0; i < N; i++)
        for (size_t j = 0; j < N; j++) {
            double acc = 0;
            for (size_t k = 0; k < N; k++)
                acc += M[k * N + i] * Phi[j * N + k];
            MP[j * N + i] = acc;
        }
    for (size_t i = 0; i < N; i++)
        for (size_t j = 0; j < N; j++) {
            double acc = 0;
            for (size_t k = 0; k < N; k++)
                acc += MP[k * N + i] * 2 * sim_zeta[k] * w[k] * MP[k * N + j];
            C[j * N + i] = acc;
        }
    sim_minv(M, Mi);
    double dt = 1.0 / fs_hz, Aug[G * G], E[G * G];
    memset(Aug, 0, sizeof Aug);
    for (size_t i = 0; i < N; i++) {
        Aug[(N + i) * G + i] = dt; /* q' = v */
        for (size_t j = 0; j < N; j++) {
            double mk = 0, mc = 0, mb = Mi[j * N + i];
            for (size_t k = 0; k < N; k++) {
                mk += Mi[k * N + i] * K[j * N + k];
                mc += Mi[k * N + i] * C[j * N + k];
            }
            Aug[j * G + N + i] = -mk * dt;
            Aug[(N + j) * G + N + i] = -mc * dt;
            Aug[(S + j) * G + N + i] = mb * dt;
        }
    }
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_expm(G, Aug, E, &err), 0, "%s", err.message);
    size_t burn = (size_t)(30.0 * fs_hz), n = (size_t)(duration_s * fs_hz);
    vb_signal *sig = NULL;
    cr_assert_eq(vb_signal_create(n, N, fs_hz, &sig, &err), 0);
    double x[S] = {0}, xn[S], u[N];
    unsigned long long st = seed;
    for (size_t t = 0; t < burn + n; t++) {
        if (t >= burn)
            for (size_t c = 0; c < N; c++)
                vb_signal_channel(sig, c)[t - burn] = x[c];
        for (size_t c = 0; c < N; c++)
            u[c] = sim_gauss(&st);
        for (size_t r = 0; r < S; r++) {
            double acc = 0;
            for (size_t k = 0; k < S; k++)
                acc += E[k * G + r] * x[k];
            for (size_t k = 0; k < N; k++)
                acc += E[(S + k) * G + r] * u[k];
            xn[r] = acc;
        }
        memcpy(x, xn, sizeof x);
    }
    for (size_t c = 0; c < N; c++) {
        double *y = vb_signal_channel(sig, c), ms = 0;
        for (size_t t = 0; t < n; t++)
            ms += y[t] * y[t];
        double sd = noise_rel * sqrt(ms / (double)n);
        for (size_t t = 0; t < n; t++)
            y[t] += sd * sim_gauss(&st);
    }
    return sig;
}

/* The reference mode nearest in frequency to f. */
static inline size_t sim_nearest(const sim_ref *ref, double f)
{
    size_t best = 0;
    for (size_t j = 1; j < SIM_N; j++)
        if (fabs(ref->freq_hz[j] - f) < fabs(ref->freq_hz[best] - f)) best = j;
    return best;
}

#endif
