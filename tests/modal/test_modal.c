/*
 * test_modal.c: undamped and damped modes against closed forms and properties.
 *
 * Sources of every reference value: tests/data/README.md, "Modal analysis".
 */
#include <cblas.h>
#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "base/util_internal.h"
#include "vibra/vibra.h"

/* A chain ground - k[0] - dof0 - k[1] - dof1 ... with masses m[i]; if free_end
 * is 0 the last DOF is also tied to ground by k[n]. */
static vb_model *chain(size_t n, const double *m, const double *k, int tie_end)
{
    vb_model *model = vb_model_create("chain");
    char name[32];
    for (size_t i = 0; i < n; i++) {
        snprintf(name, sizeof name, "x%zu", i + 1);
        cr_assert_eq(vb_model_add_dof(model, name, VB_DOF_TRANSLATION, m[i], 0, NULL, NULL), 0);
    }
    for (size_t i = 0; i < n; i++)
        cr_assert_eq(vb_model_add_element(model, VB_ELEMENT_SPRING, NULL,
                                          i == 0 ? VB_GROUND : (long)i - 1, (long)i, k[i], 0, 0,
                                          NULL),
                     0);
    if (tie_end)
        cr_assert_eq(vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, (long)n - 1, VB_GROUND,
                                          k[n], 0, 0, NULL),
                     0);
    return model;
}

static void solve(vb_model *model, vb_system *sys, vb_modes *modes)
{
    vb_error err;
    vb_error_clear(&err);
    int s = vb_model_assemble(model, sys, &err);
    cr_assert_eq(s, VB_OK, "assemble: %s", err.message);
    s = vb_modal_solve(sys, NULL, modes, &err);
    cr_assert_eq(s, VB_OK, "modal: %s", err.message);
}

static double frob(const double *A, size_t n)
{
    double s = 0;
    for (size_t k = 0; k < n * n; k++)
        s += A[k] * A[k];
    return sqrt(s);
}

/* LAPACK-style checks: |KΦ - MΦΛ|/(|K||Φ| n ε) < 20 and |ΦᵀMΦ - I| < 1e-12 n. */
static void check_eigen_properties(const vb_system *sys, const vb_modes *m)
{
    size_t n = sys->n;
    int N = (int)n;
    double *KP = malloc(n * n * sizeof *KP), *MP = malloc(n * n * sizeof *MP);
    double *G = malloc(n * n * sizeof *G);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1, sys->K, N, m->shape, N, 0,
                KP, N);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1, sys->M, N, m->shape, N, 0,
                MP, N);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            KP[j * n + i] -= MP[j * n + i] * m->lambda[j];
    /* The residual is scaled by |K| |Φ| with Φ mass-normalised; M^-1/2 scales it. */
    double scale = frob(sys->K, n) * frob(m->shape, n) * (double)n * DBL_EPSILON;
    double resid = frob(KP, n) / scale;
    cr_assert(resid < 20, "scaled residual %g >= 20 (n = %zu)", resid, n);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, N, N, N, 1, m->shape, N, MP, N, 0, G, N);
    for (size_t i = 0; i < n; i++)
        G[i * n + i] -= 1;
    double orth = 0;
    for (size_t k = 0; k < n * n; k++)
        orth = fmax(orth, fabs(G[k]));
    cr_assert(orth < 1e-12 * (double)n, "|PhiT M Phi - I| = %g (n = %zu)", orth, n);
    double sum = 0;
    for (size_t j = 0; j < n; j++)
        sum += m->effective_mass[j];
    check_close(sum, m->total_mass, 1e-10, 0);
    free(KP);
    free(MP);
    free(G);
}

Test(modal, sdof_closed_form)
{
    double m = 5, k = 20;
    vb_model *model = chain(1, &m, &k, 0);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    check_close(modes.omega_rad_s[0], 2.0, 1e-15, 0);
    check_close(modes.freq_hz[0], 2.0 / (2 * VB_PI), 1e-15, 0);
    check_close(modes.period_s[0], VB_PI, 1e-15, 0);
    check_close(modes.shape[0], 1 / sqrt(5.0), 1e-15, 0); /* mass-normalised */
    check_close(modes.effective_mass[0], 5, 1e-15, 0);
    cr_assert_eq(modes.damped, 0);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

Test(modal, two_equal_masses_three_springs)
{
    double m[2] = {2.385, 2.385}, k[3] = {417.3, 417.3, 417.3};
    vb_model *model = chain(2, m, k, 1);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    check_close(modes.omega_rad_s[0], sqrt(k[0] / m[0]), 1e-14, 0);
    check_close(modes.omega_rad_s[1], sqrt(3 * k[0] / m[0]), 1e-14, 0);
    /* Shapes [1, 1] and [1, -1] up to scale: compare ratios, not entries. */
    check_close(modes.shape[1] / modes.shape[0], 1.0, 1e-13, 0);
    check_close(modes.shape[3] / modes.shape[2], -1.0, 1e-13, 0);
    check_eigen_properties(&sys, &modes);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* Uniform fixed-free chain of n equal masses and springs (shear building):
 * ω_j = 2 sqrt(k/m) sin((2j - 1) π / (2 (2n + 1))). */
Test(modal, uniform_shear_building_n1_to_10)
{
    for (size_t n = 1; n <= 10; n++) {
        double *m = malloc(n * sizeof *m), *k = malloc(n * sizeof *k);
        for (size_t i = 0; i < n; i++)
            m[i] = 3.7e4, k[i] = 6.1e7;
        vb_model *model = chain(n, m, k, 0);
        vb_system sys;
        vb_modes modes;
        solve(model, &sys, &modes);
        for (size_t j = 1; j <= n; j++) {
            double want = 2 * sqrt(k[0] / m[0]) * sin((2.0 * j - 1) * VB_PI / (2.0 * (2 * n + 1)));
            check_close(modes.omega_rad_s[j - 1], want, 1e-12, 0);
        }
        check_eigen_properties(&sys, &modes);
        vb_modes_free(&modes);
        vb_system_free(&sys);
        vb_model_free(model);
        free(m);
        free(k);
    }
}

/* Random fixed-free chain: properties only (dense path forced by shuffling isn't
 * needed; a full-coupled model below covers dsyevd). */
Test(modal, random_chain_properties)
{
    size_t n = 300;
    unsigned long long seed = 2385;
    double *m = malloc(n * sizeof *m), *k = malloc(n * sizeof *k);
    for (size_t i = 0; i < n; i++)
        m[i] = 1 + 9 * test_rand(&seed), k[i] = 1e3 * (1 + 99 * test_rand(&seed));
    vb_model *model = chain(n, m, k, 0);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    for (size_t j = 1; j < n; j++)
        cr_assert(modes.lambda[j] >= modes.lambda[j - 1]);
    check_eigen_properties(&sys, &modes);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
    free(m);
    free(k);
}

/* Every DOF springs to every other: K is full, so the dsyevd path runs. */
Test(modal, fully_coupled_dense_path)
{
    size_t n = 40;
    unsigned long long seed = 77;
    vb_model *model = vb_model_create("dense");
    char name[16];
    for (size_t i = 0; i < n; i++) {
        snprintf(name, sizeof name, "d%zu", i);
        vb_model_add_dof(model, name, VB_DOF_TRANSLATION, 0.5 + test_rand(&seed), 0, NULL, NULL);
        vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, (long)i, VB_GROUND,
                             10 * test_rand(&seed), 0, 0, NULL);
    }
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n; j++)
            vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, (long)i, (long)j, test_rand(&seed),
                                 0, 0, NULL);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    check_eigen_properties(&sys, &modes);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* A full (non-diagonal) positive definite M exercises dsygvd. */
Test(modal, full_mass_matrix_dsygvd)
{
    double M[4] = {2.0, 0.3, 0.3, 1.5}, K[4] = {300, -100, -100, 100};
    double K0[4], M0[4];
    memcpy(K0, K, sizeof K);
    memcpy(M0, M, sizeof M);
    vb_system sys = {.n = 2,
                     .n_full = 2,
                     .dof = (size_t[2]){0, 1},
                     .M = M,
                     .K = K,
                     .C = (double[4]){0},
                     .r = (double[2]){1, 1}};
    vb_modes modes;
    cr_assert_eq(vb_modal_solve(&sys, NULL, &modes, NULL), VB_OK);
    /* Closed form: det(K - λM) = 0 is a quadratic a λ² + b λ + c. */
    double a = M0[0] * M0[3] - M0[1] * M0[1];
    double b = -(K0[0] * M0[3] + K0[3] * M0[0] - 2 * K0[1] * M0[1]);
    double c = K0[0] * K0[3] - K0[1] * K0[1];
    double d = sqrt(b * b - 4 * a * c);
    check_close(modes.lambda[0], (-b - d) / (2 * a), 1e-13, 0);
    check_close(modes.lambda[1], (-b + d) / (2 * a), 1e-13, 0);
    check_eigen_properties(&sys, &modes);
    vb_modes_free(&modes);
}

Test(modal, mass_not_positive_definite)
{
    double M[4] = {2.0, 0.0, 0.0, -1.5}, K[4] = {300, -100, -100, 100};
    vb_system sys = {.n = 2,
                     .n_full = 2,
                     .dof = (size_t[2]){0, 1},
                     .M = M,
                     .K = K,
                     .C = (double[4]){0},
                     .r = (double[2]){1, 1}};
    vb_modes modes;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_modal_solve(&sys, NULL, &modes, &err), VB_ENOTPOSDEF);
    cr_assert(strstr(err.message, "dpotrf") && strstr(err.message, "order 2"), "%s", err.message);
    cr_assert_eq(vb_status_exit_code(err.status), 1);
}

/* Three discs on a free-free shaft: rigid mode, then the two roots of
 * J1J2J3 ω⁴ − [k1 J3 (J1+J2) + k2 J1 (J2+J3)] ω² + k1 k2 (J1+J2+J3) = 0. */
Test(modal, free_free_three_rotor)
{
    vb_model *model = NULL;
    vb_error err;
    cr_assert_eq(vb_model_read_yaml(src_path("examples/torsional-three-rotor.yaml"), &model, &err),
                 0, "%s", err.message);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    double J1 = 0.8, J2 = 2.5, J3 = 1.2, G = 79.3e9;
    double k1 = G * VB_PI * pow(0.05, 4) / (32 * 0.4);
    double ka = G * VB_PI * pow(0.06, 4) / (32 * 0.3), kb = G * VB_PI * pow(0.045, 4) / (32 * 0.25);
    double k2 = ka * kb / (ka + kb);
    double a = J1 * J2 * J3, b = -(k1 * J3 * (J1 + J2) + k2 * J1 * (J2 + J3)),
           c = k1 * k2 * (J1 + J2 + J3);
    double d = sqrt(b * b - 4 * a * c);
    cr_assert_eq(modes.kind[0], VB_MODE_RIGID);
    cr_assert_eq(modes.omega_rad_s[0], 0.0);
    cr_assert_eq(modes.period_s[0], 0.0);
    check_close(modes.lambda[1], (-b - d) / (2 * a), 1e-12, 0);
    check_close(modes.lambda[2], (-b + d) / (2 * a), 1e-12, 0);
    /* Rotational DOFs carry no translational mass. */
    cr_assert_eq(modes.total_mass, 0.0);
    check_eigen_properties(&sys, &modes);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* A negative-stiffness spring makes the SDOF unstable: growth rate, not NaN. */
Test(modal, negative_stiffness_unstable)
{
    double M[1] = {2.0}, K[1] = {-8.0};
    vb_system sys = {.n = 1,
                     .n_full = 1,
                     .dof = (size_t[1]){0},
                     .M = M,
                     .K = K,
                     .C = (double[1]){0},
                     .r = (double[1]){1}};
    vb_modes modes;
    cr_assert_eq(vb_modal_solve(&sys, NULL, &modes, NULL), VB_OK);
    cr_assert_eq(modes.kind[0], VB_MODE_UNSTABLE);
    check_close(modes.omega_rad_s[0], 2.0, 1e-15, 0);
    cr_assert_eq(modes.freq_hz[0], 0.0);
    vb_modes_free(&modes);
}

/* Springs in series through a massless node: k = k1 k2 / (k1 + k2). */
Test(modal, massless_node_series_springs)
{
    vb_model *model = vb_model_create("series");
    long x, node;
    vb_model_add_dof(model, "x", VB_DOF_TRANSLATION, 3.1, 0, &x, NULL);
    vb_model_add_dof(model, "node", VB_DOF_UNSET, 0.0, 0, &node, NULL);
    vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, VB_GROUND, node, 700.0, 0, 0, NULL);
    vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, node, x, 300.0, 0, 0, NULL);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    cr_assert_eq(sys.n, 1);
    check_close(modes.omega_rad_s[0], sqrt(700.0 * 300.0 / 1000.0 / 3.1), 1e-14, 0);
    /* The node moves k2/(k1+k2) = 0.3 of the mass's displacement. */
    check_close(VB_AT(modes.shape_full, 2, node, 0) / VB_AT(modes.shape_full, 2, x, 0), 0.3, 1e-14,
                0);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

Test(modal, sdof_viscous_damping)
{
    double m = 5, k = 20, c = 1.7;
    vb_model *model = chain(1, &m, &k, 0);
    vb_model_add_element(model, VB_ELEMENT_DAMPER, NULL, VB_GROUND, 0, c, 0, 0, NULL);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    double zeta = c / (2 * sqrt(k * m));
    cr_assert_eq(modes.damped, 1);
    check_close(modes.zeta[0], zeta, 1e-14, 0);
    check_close(modes.damped_freq_hz[0], 2 * sqrt(1 - zeta * zeta) / (2 * VB_PI), 1e-14, 0);
    cr_assert_eq(modes.damped_kind[0], VB_DAMPED_UNDERDAMPED);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

Test(modal, sdof_overdamped)
{
    double m = 5, k = 20, c = 2 * 2.5 * sqrt(20.0 * 5.0);
    vb_model *model = chain(1, &m, &k, 0);
    vb_model_add_element(model, VB_ELEMENT_DAMPER, NULL, VB_GROUND, 0, c, 0, 0, NULL);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    check_close(modes.zeta[0], 2.5, 1e-13, 0);
    cr_assert_eq(modes.damped_freq_hz[0], 0.0);
    cr_assert_eq(modes.damped_kind[0], VB_DAMPED_OVERDAMPED);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* Rayleigh {zeta, f1, f2}: ζ = α/(2ω) + βω/2 at every mode; equals zeta at f1, f2. */
Test(modal, rayleigh_damping)
{
    double m[3] = {2e5, 2e5, 1e5}, k[3] = {1.8e8, 1.2e8, 0.6e8};
    vb_model *model = chain(3, m, k, 0);
    model->damping.kind = VB_DAMPING_RAYLEIGH;
    vb_system sys0;
    vb_modes m0;
    solve(model, &sys0, &m0);
    double f1 = m0.freq_hz[0], f3 = m0.freq_hz[2];
    cr_assert_eq(
        vb_rayleigh_from_zeta(0.05, f1, f3, &model->damping.alpha, &model->damping.beta, NULL), 0);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    cr_assert(modes.proportional);
    check_close(modes.zeta[0], 0.05, 1e-12, 0);
    check_close(modes.zeta[2], 0.05, 1e-12, 0);
    double w2 = modes.omega_rad_s[1];
    check_close(modes.zeta[1], model->damping.alpha / (2 * w2) + model->damping.beta * w2 / 2,
                1e-12, 0);
    vb_modes_free(&m0);
    vb_modes_free(&modes);
    vb_system_free(&sys0);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* Modal ratios are reproduced exactly, one per mode. */
Test(modal, modal_damping_ratios)
{
    double m[3] = {2e5, 2e5, 1e5}, k[3] = {1.8e8, 1.2e8, 0.6e8};
    vb_model *model = chain(3, m, k, 0);
    double z[3] = {0.02, 0.03, 0.05};
    model->damping.kind = VB_DAMPING_MODAL;
    model->damping.n_zeta = 3;
    model->damping.zeta = malloc(sizeof z);
    memcpy(model->damping.zeta, z, sizeof z);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    for (int j = 0; j < 3; j++)
        check_close(modes.zeta[j], z[j], 1e-12, 0);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* Non-proportional damping (one dashpot at the base of a 3-storey building):
 * the state-space roots must satisfy det(s²M + sC + K) = 0; check by the
 * residual of the quadratic eigenproblem's smallest singular value via the
 * 2-DOF special case with a closed-form characteristic polynomial. */
Test(modal, nonproportional_two_dof_characteristic_polynomial)
{
    double m1 = 1.3, m2 = 0.7, k1 = 400, k2 = 250, c1 = 3.9;
    vb_model *model = vb_model_create("np");
    vb_model_add_dof(model, "a", VB_DOF_TRANSLATION, m1, 0, NULL, NULL);
    vb_model_add_dof(model, "b", VB_DOF_TRANSLATION, m2, 0, NULL, NULL);
    vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, VB_GROUND, 0, k1, 0, 0, NULL);
    vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, 0, 1, k2, 0, 0, NULL);
    vb_model_add_element(model, VB_ELEMENT_DAMPER, NULL, VB_GROUND, 0, c1, 0, 0, NULL);
    vb_system sys;
    vb_modes modes;
    solve(model, &sys, &modes);
    cr_assert_eq(modes.proportional, 0);
    for (int j = 0; j < 2; j++) {
        /* s = -ζ ωn + i ωd must make det(s² M + s C + K) vanish:
         * (m1 s² + c1 s + k1 + k2)(m2 s² + k2) - k2² = 0. */
        double wn = modes.damped_omega_n_rad_s[j], z = modes.zeta[j];
        double re = -z * wn, im = wn * sqrt(1 - z * z);
        double s2r = re * re - im * im, s2i = 2 * re * im;
        double ar = m1 * s2r + c1 * re + k1 + k2, ai = m1 * s2i + c1 * im;
        double br = m2 * s2r + k2, bi = m2 * s2i;
        double pr = ar * br - ai * bi - k2 * k2, pi = ar * bi + ai * br;
        double scale = (k1 + k2) * k2;
        cr_assert(hypot(pr, pi) < 1e-10 * scale, "mode %d: |p(s)| = %g", j + 1, hypot(pr, pi));
    }
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* |det(s² M + s C + K)| of a 3×3 system relative to Hadamard's bound (the
 * product of the row norms), so it is scale-free: ~ε at a root, O(1) elsewhere. */
static double det3_rel(const double *M, const double *C, const double *K, double complex s)
{
    double complex A[9];
    for (int k = 0; k < 9; k++)
        A[k] = s * s * M[k] + s * C[k] + K[k];
    double complex d = A[0] * (A[4] * A[8] - A[7] * A[5]) - A[3] * (A[1] * A[8] - A[7] * A[2]) +
                       A[6] * (A[1] * A[5] - A[4] * A[2]);
    double bound = 1;
    for (int i = 0; i < 3; i++)
        bound *= sqrt(pow(cabs(A[i]), 2) + pow(cabs(A[i + 3]), 2) + pow(cabs(A[i + 6]), 2));
    return cabs(d) / bound;
}

/* A heavily non-proportional 3-DOF chain (one large dashpot at the top):
 * every elastic mode gets its roots (underdamped or overdamped), and each
 * reported root satisfies det(s²M + sC + K) = 0. */
Test(modal, heavily_nonproportional_every_mode_assigned)
{
    double m[3] = {1.7, 0.9, 2.3}, k[3] = {850, 430, 610};
    vb_model *model = chain(3, m, k, 0);
    double cs[3] = {3.0, 40.0, 160.0};
    for (int trial = 0; trial < 3; trial++) {
        vb_model_add_element(model, VB_ELEMENT_DAMPER, NULL, 1, 2, cs[trial], 0, 0, NULL);
        vb_system sys;
        vb_modes modes;
        solve(model, &sys, &modes);
        cr_assert_eq(modes.proportional, 0);
        for (int j = 0; j < 3; j++) {
            cr_assert(modes.damped_kind[j] == VB_DAMPED_UNDERDAMPED ||
                          modes.damped_kind[j] == VB_DAMPED_OVERDAMPED,
                      "c = %g: mode %d unassigned", cs[trial], j + 1);
            double wn = modes.damped_omega_n_rad_s[j], z = modes.zeta[j];
            double complex s1, s2;
            if (z < 1) {
                s1 = -z * wn + I * wn * sqrt(1 - z * z);
                s2 = conj(s1);
            } else {
                s1 = -wn * (z - sqrt(z * z - 1));
                s2 = -wn * (z + sqrt(z * z - 1));
            }
            double r1 = det3_rel(sys.M, sys.C, sys.K, s1), r2 = det3_rel(sys.M, sys.C, sys.K, s2);
            cr_assert(r1 < 1e-10 && r2 < 1e-10, "c = %g mode %d: relative |det| %g, %g", cs[trial],
                      j + 1, r1, r2);
            /* A point off the roots is not a root: the check can fail. */
            cr_assert(det3_rel(sys.M, sys.C, sys.K, 1.1 * s1 + 0.5) > 1e-6);
        }
        vb_modes_free(&modes);
        vb_system_free(&sys);
    }
    vb_model_free(model);
}
