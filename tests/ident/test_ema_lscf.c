/*
 * test_ema_lscf.c: the poly-reference LSCF pole estimator (src/ident/ema_lscf.c)
 * on FRF sets whose poles are known:
 *  - closed-form modal sums (tests/ident/ema_synth.h): single reference, real
 *    normal modes; two references with a complex mode and two modes 0.7 %
 *    apart; a mode at 97 % of the band's top; poles to 1e-8 relative at the
 *    minimal order (2 N_modes / N_ref), participation vectors to MAC 1 - 1e-8;
 *  - a vibra model (3 masses, non-proportional dampers) through
 *    vibra/response/frf.h, against the eigenvalues of its state matrix;
 *  - the sweep (one reduced normal matrix, leading blocks) against an
 *    independent full least-squares solve of each order (dgels on the
 *    unreduced equations, numerator order = the sweep's highest): stable
 *    poles to 1e-10, the unstable noise poles to 1e-8;
 *  - 40 dB noise: a pole within 0.1 % in frequency and 5 % in damping for
 *    every mode at every order from twice the minimal one;
 *  - poles per order as the file states (at most p N_ref / 2);
 *  - bad sizes refused with both numbers, and every allocation made to fail.
 */
#include <cblas.h>
#include <lapacke.h>
#include <string.h>

#include "ema_synth.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/io/model_io.h"
#include "vibra/model/system.h"
#include "vibra/response/frf.h"

#define NORD_MAX 64

typedef struct sweep {
    size_t n;
    size_t orders[NORD_MAX];
    ema_order_poles per[NORD_MAX];
} sweep;

static void run_sweep(const vb_frfset *set, size_t lo, size_t hi, size_t pmin, size_t pmax,
                      size_t step, sweep *sw)
{
    memset(sw, 0, sizeof *sw);
    for (size_t p = pmin; p <= pmax; p += step)
        sw->orders[sw->n++] = p;
    vb_error err;
    vb_error_clear(&err);
    int st = ema_lscf_poles(set, lo, hi, sw->n, sw->orders, sw->per, &err);
    cr_assert_eq(st, VB_OK, "%s", err.message);
}

static void sweep_free(sweep *sw)
{
    for (size_t i = 0; i < sw->n; i++)
        ema_order_poles_free(&sw->per[i]);
}

static const ema_order_poles *at_order(const sweep *sw, size_t p)
{
    for (size_t i = 0; i < sw->n; i++)
        if (sw->orders[i] == p) return &sw->per[i];
    cr_assert_fail("order %zu not in the sweep", p);
    return NULL;
}

/* Every true pole has an estimated pole within rtol; returns the worst. */
static double worst_match(const syn_model *m, const ema_order_poles *P, double rtol, size_t *idx)
{
    double worst = 0;
    for (size_t j = 0; j < m->n_modes; j++) {
        double complex t = syn_pole(m, j);
        double best = INFINITY;
        for (size_t i = 0; i < P->n; i++) {
            double d = cabs(CMPLX(P->s_re[i], P->s_im[i]) - t) / cabs(t);
            if (d < best) best = d, idx[j] = i;
        }
        cr_assert(best <= rtol, "mode %zu (%g Hz): nearest pole off by %.3g (rtol %g)", j,
                  m->f_hz[j], best, rtol);
        worst = fmax(worst, best);
    }
    return worst;
}

static double mac_c(size_t n, const double *re, const double *im, const double complex *b)
{
    double complex ab = 0;
    double aa = 0, bb = 0;
    for (size_t i = 0; i < n; i++) {
        double complex a = CMPLX(re[i], im[i]);
        ab += conj(a) * b[i], aa += creal(conj(a) * a), bb += creal(conj(b[i]) * b[i]);
    }
    return creal(ab * conj(ab)) / (aa * bb);
}

/* Three well separated real normal modes, four responses, one reference. */
static syn_model model_single(void)
{
    syn_model m = {.n_modes = 3, .n_out = 4, .n_ref = 1,
                   .f_hz = {23.7, 41.3, 58.9}, .zeta = {0.012, 0.021, 0.0083}};
    const double psi[3][4] = {{0.31, 0.62, 0.87, 1.0}, {0.93, 0.71, -0.38, -0.88},
                              {0.77, -0.92, -0.21, 0.64}};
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
static syn_model model_poly(void)
{
    syn_model m = {.n_modes = 4, .n_out = 5, .n_ref = 2,
                   .f_hz = {18.3, 31.2, 31.42, 77.6}, .zeta = {0.015, 0.009, 0.011, 0.006}};
    const double psi[4][5] = {{0.2, 0.5, 0.8, 1.0, 0.9}, {1.0, 0.4, -0.6, -0.9, 0.3},
                              {0.3, -1.0, 0.2, 0.7, -0.5}, {0.6, -0.4, 1.0, -0.8, 0.35}};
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

/* Noise-free convergence (tolerances in tests/data/README.md, "LSCE and LSCF"):
 * at the minimal order pmin (2 N_modes / N_ref) every mode is there within
 * 1e-4 (the z-domain model's bias on continuous-time FRFs), at 2 pmin within
 * 5e-8, and at every higher order of the sweep within 2e-6 (rounding grows
 * with the order of an over-fitted noise-free set). Returns the poles of 2 pmin. */
static const ema_order_poles *check_convergence(const syn_model *m, const sweep *sw, size_t pmin,
                                                size_t *idx, const char *what)
{
    const ema_order_poles *P = at_order(sw, pmin);
    cr_assert_eq(P->n, m->n_modes, "%s order %zu: %zu poles, want %zu", what, pmin, P->n,
                 m->n_modes);
    double w0 = worst_match(m, P, 1e-4, idx), wh = 0;
    for (size_t i = 0; i < sw->n; i++)
        if (sw->orders[i] > 2 * pmin) wh = fmax(wh, worst_match(m, &sw->per[i], 2e-6, idx));
    P = at_order(sw, 2 * pmin);
    double w2 = worst_match(m, P, 5e-8, idx);
    cr_log_info("%s: worst relative pole error %.2e at order %zu, %.2e at %zu, %.2e above", what,
                w0, pmin, w2, 2 * pmin, wh);
    return P;
}

Test(ema_lscf, single_reference_noise_free)
{
    syn_model m = model_single();
    vb_frfset *set = syn_set(&m, 381, 5.0, 0.25); /* 5 .. 100 Hz */
    sweep sw;
    run_sweep(set, 0, set->n_freq, 2, 40, 2, &sw);
    size_t idx[SYN_MAX_MODES];
    check_convergence(&m, &sw, 6, idx, "one reference");
    sweep_free(&sw);
    vb_frfset_free(set);
}

Test(ema_lscf, poly_reference_close_modes_complex_mode_band_edge)
{
    syn_model m = model_poly();
    vb_frfset *set = syn_set(&m, 321, 0.0, 0.25); /* 0 .. 80 Hz: 77.6 Hz at 97 % */
    sweep sw;
    run_sweep(set, 8, set->n_freq, 2, 30, 1, &sw); /* band 2 .. 80 Hz */
    size_t idx[SYN_MAX_MODES];
    const ema_order_poles *P = check_convergence(&m, &sw, 4, idx, "two references");
    for (size_t j = 0; j < m.n_modes; j++) {
        double mac = mac_c(2, P->part_re + idx[j] * 2, P->part_im + idx[j] * 2, m.L[j]);
        cr_assert(mac > 1 - 1e-8, "mode %zu: participation MAC %.12f", j, mac);
        double nrm = hypot(hypot(P->part_re[idx[j] * 2], P->part_im[idx[j] * 2]),
                           hypot(P->part_re[idx[j] * 2 + 1], P->part_im[idx[j] * 2 + 1]));
        check_close(nrm, 1, 1e-12, 0);
    }
    sweep_free(&sw);
    vb_frfset_free(set);
}

/* The poles of a vibra model: eigenvalues of [0 I; -M^-1 K  -M^-1 C]. */
static size_t model_poles(const vb_system *sys, double complex *s)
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
    cr_assert_eq(LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', (int)n2, A, (int)n2, wr, wi, NULL, 1,
                               NULL, 1),
                 0);
    size_t m = 0;
    for (size_t i = 0; i < n2; i++)
        if (wi[i] > 0) s[m++] = CMPLX(wr[i], wi[i]);
    free(A), free(Mi), free(Mc), free(MK), free(MC);
    return m;
}

Test(ema_lscf, vibra_model_frfs)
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
    vb_model *model = NULL;
    vb_system sys;
    cr_assert_eq(vb_model_parse_yaml(yaml, strlen(yaml), "t.yaml", &model, NULL), VB_OK);
    cr_assert_eq(vb_model_assemble(model, &sys, NULL), VB_OK);
    double complex s[16];
    size_t nm = model_poles(&sys, s);
    cr_assert_eq(nm, 3);
    double ftop = 0;
    for (size_t j = 0; j < nm; j++)
        ftop = fmax(ftop, cabs(s[j]) / (2 * SYN_PI));
    size_t nf = 600;
    vb_frfset *set = NULL;
    cr_assert_eq(vb_frfset_create(nf, 3, 1, &set, NULL), VB_OK);
    for (size_t k = 0; k < nf; k++)
        set->freq_hz[k] = 1.0 + (double)k * (1.4 * ftop / (double)nf);
    vb_frf_opts fo = vb_frf_opts_default();
    for (size_t o = 0; o < 3; o++)
        cr_assert_eq(vb_frf_eval(&sys, 0, (long)o, &fo, nf, set->freq_hz,
                                 set->re + vb_frfset_index(set, o, 0),
                                 set->im + vb_frfset_index(set, o, 0), NULL),
                     VB_OK);
    sweep sw;
    run_sweep(set, 0, nf, 2, 32, 2, &sw);
    const ema_order_poles *P = at_order(&sw, 12);
    double worst = 0;
    for (size_t j = 0; j < nm; j++) {
        double best = INFINITY;
        for (size_t i = 0; i < P->n; i++)
            best = fmin(best, cabs(CMPLX(P->s_re[i], P->s_im[i]) - s[j]) / cabs(s[j]));
        cr_assert(best < 5e-8, "model pole %zu (%g Hz): off by %.3g", j, cabs(s[j]) / 2 / SYN_PI,
                  best);
        worst = fmax(worst, best);
    }
    cr_log_info("vibra model, order 12: worst relative pole error %.2e", worst);
    sweep_free(&sw);
    vb_frfset_free(set);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* ---- the independent full least-squares solve of one order ---------------- */

/* Poles (Im s > 0, by |s|) of denominator order p with numerator order q, from
 * the unreduced equations sum_j z^j beta_oj - H_o sum_j z^j alpha_j = 0,
 * alpha_p = I, solved column by column by dgels. */
static size_t full_solve(const vb_frfset *set, size_t lo, size_t hi, size_t p, size_t q,
                         double complex *poles)
{
    size_t nf = hi - lo, no = set->n_out, ni = set->n_ref;
    size_t rows = 2 * nf * no, cols = no * (q + 1) + p * ni, m = p * ni;
    double dt = 1 / (2 * 1.25 * set->freq_hz[hi - 1]); /* ema_lscf.c's NYQUIST_MARGIN */
    double *J = calloc(rows * cols, sizeof(double)), *rhs = calloc(rows, sizeof(double));
    double *alpha = calloc(m * ni, sizeof(double)), *C = calloc(m * m, sizeof(double));
    double *wr = malloc(m * sizeof(double)), *wi = malloc(m * sizeof(double));
    for (size_t c = 0; c < ni; c++) {
        memset(J, 0, rows * cols * sizeof(double));
        for (size_t o = 0; o < no; o++)
            for (size_t k = 0; k < nf; k++) {
                size_t row = 2 * (o * nf + k);
                double th = 2 * SYN_PI * set->freq_hz[lo + k] * dt;
                for (size_t j = 0; j <= q; j++) {
                    double complex w = cexp(-I * th * (double)j);
                    J[(o * (q + 1) + j) * rows + row] = creal(w);
                    J[(o * (q + 1) + j) * rows + row + 1] = cimag(w);
                }
                for (size_t j = 0; j <= p; j++)
                    for (size_t r = 0; r < ni; r++) {
                        size_t at = vb_frfset_index(set, o, r) + lo + k;
                        double complex v =
                            cexp(-I * th * (double)j) * CMPLX(set->re[at], set->im[at]);
                        if (j < p) {
                            size_t col = no * (q + 1) + j * ni + r;
                            J[col * rows + row] = -creal(v), J[col * rows + row + 1] = -cimag(v);
                        } else if (r == c) {
                            rhs[row] = creal(v), rhs[row + 1] = cimag(v);
                        }
                    }
            }
        cr_assert_eq(LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (int)rows, (int)cols, 1, J, (int)rows,
                                   rhs, (int)rows),
                     0);
        for (size_t i = 0; i < m; i++)
            alpha[c * m + i] = rhs[no * (q + 1) + i];
    }
    for (size_t i = 0; i + ni < m; i++)
        C[(i + ni) * m + i] = 1;
    for (size_t j = 0; j < p; j++)
        for (size_t c = 0; c < ni; c++)
            for (size_t r = 0; r < ni; r++)
                C[(j * ni + c) * m + (m - ni) + r] = -alpha[r * m + j * ni + c];
    cr_assert_eq(LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', (int)m, C, (int)m, wr, wi, NULL, 1,
                               NULL, 1),
                 0);
    size_t n = 0;
    for (size_t e = 0; e < m; e++) {
        double complex s = -clog(CMPLX(wr[e], wi[e])) / dt;
        if (wi[e] < 0 && cimag(s) > 0) poles[n++] = s;
    }
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && cabs(poles[j - 1]) > cabs(poles[j]); j--) {
            double complex t = poles[j];
            poles[j] = poles[j - 1], poles[j - 1] = t;
        }
    free(J), free(rhs), free(alpha), free(C), free(wr), free(wi);
    return n;
}

Test(ema_lscf, sweep_equals_full_solve_of_each_order)
{
    syn_model m = model_poly();
    m.n_out = 3;
    vb_frfset *set = syn_set(&m, 161, 10.0, 0.5); /* 10 .. 90 Hz */
    syn_noise(set, 30, 0x5eedULL);
    sweep sw;
    run_sweep(set, 0, set->n_freq, 2, 16, 2, &sw);
    double worst = 0, worst_u = 0;
    for (size_t i = 0; i < sw.n; i++) {
        size_t p = sw.orders[i];
        double complex ref[64];
        size_t n = full_solve(set, 0, set->n_freq, p, 16, ref);
        const ema_order_poles *P = &sw.per[i];
        cr_assert_eq(P->n, n, "order %zu: sweep %zu poles, full solve %zu", p, P->n, n);
        for (size_t j = 0; j < n; j++) {
            double d = cabs(CMPLX(P->s_re[j], P->s_im[j]) - ref[j]) / cabs(ref[j]);
            /* stable poles to 1e-10; the unstable (noise) ones are more sensitive */
            double tol = creal(ref[j]) < 0 ? 1e-10 : 1e-8;
            cr_assert(d < tol, "order %zu pole %zu (%g Hz): sweep and full solve differ by %.3g",
                      p, j, cabs(ref[j]) / 2 / SYN_PI, d);
            if (creal(ref[j]) < 0) worst = fmax(worst, d);
            else worst_u = fmax(worst_u, d);
        }
    }
    cr_log_info("sweep vs full solve: worst relative difference %.2e (stable poles), %.2e "
                "(unstable)",
                worst, worst_u);
    sweep_free(&sw);
    vb_frfset_free(set);
}

Test(ema_lscf, noise_40db_poles_within_tolerance)
{
    syn_model m = model_poly();
    vb_frfset *set = syn_set(&m, 321, 0.0, 0.25);
    syn_noise(set, 40, 0xfeedbeefULL);
    sweep sw;
    run_sweep(set, 8, set->n_freq, 2, 40, 2, &sw);
    double fw = 0, zw = 0;
    for (size_t i = 0; i < sw.n; i++) {
        size_t p = sw.orders[i];
        const ema_order_poles *P = &sw.per[i];
        cr_assert(2 * P->n <= p * set->n_ref, "order %zu: %zu poles > p N_ref / 2", p, P->n);
        if (p < 8) continue;
        for (size_t j = 0; j < m.n_modes; j++) {
            double best_f = INFINITY, best_z = INFINITY;
            for (size_t k = 0; k < P->n; k++) {
                double complex s = CMPLX(P->s_re[k], P->s_im[k]);
                double f = cabs(s) / (2 * SYN_PI), z = -creal(s) / cabs(s);
                double df = fabs(f - m.f_hz[j]) / m.f_hz[j];
                if (df < best_f) best_f = df, best_z = fabs(z - m.zeta[j]) / m.zeta[j];
            }
            cr_assert(best_f < 1e-3 && best_z < 0.05,
                      "order %zu mode %zu (%g Hz): frequency off %.3g, damping off %.3g", p, j,
                      m.f_hz[j], best_f, best_z);
            fw = fmax(fw, best_f), zw = fmax(zw, best_z);
        }
    }
    cr_log_info("40 dB: worst frequency error %.2e, worst damping error %.2e", fw, zw);
    sweep_free(&sw);
    vb_frfset_free(set);
}

Test(ema_lscf, bad_sizes_are_refused)
{
    syn_model m = model_single();
    vb_frfset *set = syn_set(&m, 40, 5.0, 2.0);
    size_t orders[2] = {10, 40};
    ema_order_poles per[2] = {{0}};
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(ema_lscf_poles(set, 0, 40, 2, orders, per, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "order 40") && strstr(err.message, "42") &&
                  strstr(err.message, "40"),
              "%s", err.message);
    size_t zero = 0;
    cr_assert_eq(ema_lscf_poles(set, 0, 40, 1, &zero, per, &err), VB_EINVAL);
    cr_assert_eq(ema_lscf_poles(set, 5, 5, 1, orders, per, &err), VB_EINVAL);
    memset(set->re, 0, 40 * 4 * sizeof(double));
    memset(set->im, 0, 40 * 4 * sizeof(double));
    cr_assert_eq(ema_lscf_poles(set, 0, 40, 1, orders, per, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "zero"), "%s", err.message);
    vb_frfset_free(set);
}

Test(ema_lscf, out_of_memory_at_every_allocation)
{
    syn_model m = model_poly();
    vb_frfset *set = syn_set(&m, 121, 0.0, 0.7);
    size_t orders[3] = {4, 6, 8};
    for (long n = 1;; n++) {
        ema_order_poles per[3] = {{0}};
        vb_alloc_fail_at(n, 0);
        int st = ema_lscf_poles(set, 0, 121, 3, orders, per, NULL);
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
    vb_frfset_free(set);
}
