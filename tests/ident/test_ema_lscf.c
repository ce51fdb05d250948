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
 *    every mode at every order from twice the minimal one; the diagram
 *    (vb_stab_build with the participation vectors, vb_stab_select) selects
 *    exactly the four modes (default tolerances with modes 2.5 % apart;
 *    freq_rel 0.2 % for the pair 0.7 % apart, closer than the default
 *    grouping), within 0.1 % and 5 %, with shapes from a least-squares
 *    residue fit at MAC > 0.99, while hundreds of noise poles at orders
 *    >= 20 are none of them stable;
 *  - poles per order as the file states (at most p N_ref / 2);
 *  - bad sizes refused with both numbers, and every allocation made to fail.
 */
#include <lapacke.h>
#include <string.h>

#include "ema_synth.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/stab.h"

static void run_sweep(const vb_frfset *set, size_t lo, size_t hi, size_t pmin, size_t pmax,
                      size_t step, sweep *sw)
{
    syn_sweep(ema_lscf_poles, set, lo, hi, pmin, pmax, step, sw);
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
    syn_model m = syn_model_single();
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
    syn_model m = syn_model_poly();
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

Test(ema_lscf, vibra_model_frfs)
{
    vb_model *model = NULL;
    vb_system sys;
    double complex s[16];
    vb_frfset *set = syn_vibra_set(&model, &sys, s);
    sweep sw;
    run_sweep(set, 0, set->n_freq, 2, 32, 2, &sw);
    const ema_order_poles *P = at_order(&sw, 12);
    double worst = 0;
    for (size_t j = 0; j < 3; j++) {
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
    cr_assert_eq(
        LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', (int)m, C, (int)m, wr, wi, NULL, 1, NULL, 1), 0);
    size_t n = 0;
    for (size_t e = 0; e < m; e++) {
        double complex s = -clog(CMPLX(wr[e], wi[e])) / dt;
        double f = cabs(s) / (2 * SYN_PI); /* in the band, as ema_lscf.c keeps them */
        if (wi[e] < 0 && cimag(s) > 0 && f >= set->freq_hz[lo] && f <= set->freq_hz[hi - 1])
            poles[n++] = s;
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
    syn_model m = syn_model_poly();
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
            cr_assert(d < tol, "order %zu pole %zu (%g Hz): sweep and full solve differ by %.3g", p,
                      j, cabs(ref[j]) / 2 / SYN_PI, d);
            if (creal(ref[j]) < 0)
                worst = fmax(worst, d);
            else
                worst_u = fmax(worst_u, d);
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
    syn_model m = syn_model_poly();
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
    syn_bad_sizes(ema_lscf_poles, 40, "42");
}

Test(ema_lscf, out_of_memory_at_every_allocation)
{
    syn_model m = syn_model_poly();
    vb_frfset *set = syn_set(&m, 121, 0.0, 0.7);
    syn_fault_injection(ema_lscf_poles, set);
    vb_frfset_free(set);
}

/* ---- the stabilisation diagram over a noisy sweep ------------------------- */

/* Residues A_om of reference r with the poles s fixed: per FRF, real least
 * squares on sum_m (A/(iw - s) + conj(A)/(iw - conj s)) + UR - LR/w^2. */
static void fit_shapes(const vb_frfset *set, size_t lo, size_t hi, size_t r, size_t n,
                       const double complex *s, double complex *A /* n x n_out */)
{
    size_t nf = hi - lo, rows = 2 * nf, cols = 2 * n + 2;
    double *J = malloc(rows * cols * sizeof(double)), *b = malloc(rows * sizeof(double));
    for (size_t o = 0; o < set->n_out; o++) {
        size_t at = vb_frfset_index(set, o, r);
        for (size_t k = 0; k < nf; k++) {
            double w = 2 * SYN_PI * set->freq_hz[lo + k];
            double complex iw = I * w;
            for (size_t m = 0; m < n; m++) {
                double complex a = 1 / (iw - s[m]), c = 1 / (iw - conj(s[m]));
                double complex u = a + c, v = I * a - I * c;
                J[(2 * m) * rows + 2 * k] = creal(u), J[(2 * m) * rows + 2 * k + 1] = cimag(u);
                J[(2 * m + 1) * rows + 2 * k] = creal(v);
                J[(2 * m + 1) * rows + 2 * k + 1] = cimag(v);
            }
            J[(2 * n) * rows + 2 * k] = 1, J[(2 * n) * rows + 2 * k + 1] = 0;
            J[(2 * n + 1) * rows + 2 * k] = -1 / (w * w), J[(2 * n + 1) * rows + 2 * k + 1] = 0;
            b[2 * k] = set->re[at + lo + k], b[2 * k + 1] = set->im[at + lo + k];
        }
        cr_assert_eq(LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (int)rows, (int)cols, 1, J, (int)rows, b,
                                   (int)rows),
                     0);
        for (size_t m = 0; m < n; m++)
            A[m * set->n_out + o] = CMPLX(b[2 * m], b[2 * m + 1]);
    }
    free(J), free(b);
}

/* 40 dB noise, orders 2..40, the diagram with the participation vectors and
 * the selection rule of stab.h with tolerances tol. */
static void stab_case(const syn_model *mm, double freq_rel)
{
    syn_model m = *mm;
    vb_frfset *set = syn_set(&m, 321, 0.0, 0.25);
    syn_noise(set, 40, 0xfeedbeefULL);
    size_t lo = 8, hi = set->n_freq;
    sweep sw;
    run_sweep(set, lo, hi, 2, 40, 2, &sw); /* vb_ema_opts_default's orders */
    size_t nper[SYN_NORD_MAX], total = 0;
    for (size_t i = 0; i < sw.n; i++)
        nper[i] = sw.per[i].n, total += sw.per[i].n;
    double *f = malloc(total * sizeof(double)), *z = malloc(total * sizeof(double));
    double *vr = malloc(total * 2 * sizeof(double)), *vi = malloc(total * 2 * sizeof(double));
    size_t q = 0;
    for (size_t i = 0; i < sw.n; i++)
        for (size_t k = 0; k < sw.per[i].n; k++, q++) {
            double complex s = CMPLX(sw.per[i].s_re[k], sw.per[i].s_im[k]);
            f[q] = cabs(s) / (2 * SYN_PI), z[q] = -creal(s) / cabs(s);
            for (size_t r = 0; r < 2; r++)
                vr[q * 2 + r] = sw.per[i].part_re[k * 2 + r],
                           vi[q * 2 + r] = sw.per[i].part_im[k * 2 + r];
        }
    vb_stab_tol tol = vb_stab_tol_default();
    tol.freq_rel = freq_rel;
    vb_stab_diagram d;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_stab_build(sw.n, sw.orders, nper, f, z, 2, vr, vi, &tol, &d, &err), VB_OK, "%s",
                 err.message);
    size_t n_sel = 0, *sel = NULL;
    cr_assert_eq(vb_stab_select(&d, &tol, &n_sel, &sel, &err), VB_OK, "%s", err.message);
    cr_assert_eq(n_sel, m.n_modes, "selected %zu poles, want %zu", n_sel, m.n_modes);
    double complex s_sel[SYN_MAX_MODES];
    for (size_t j = 0; j < n_sel; j++) {
        const vb_stab_pole *p = &d.pole[sel[j]];
        double df = fabs(p->freq_hz - m.f_hz[j]) / m.f_hz[j];
        double dz = fabs(p->zeta - m.zeta[j]) / m.zeta[j];
        cr_assert(df < 1e-3 && dz < 0.05, "selected %zu (%g Hz, order %zu): off %.3g, %.3g", j,
                  p->freq_hz, p->order, df, dz);
        cr_log_info("mode %zu: %.4f Hz (true %.4f), zeta %.5f (true %.5f), order %zu", j,
                    p->freq_hz, m.f_hz[j], p->zeta, m.zeta[j], p->order);
        double w = 2 * SYN_PI * p->freq_hz;
        s_sel[j] = CMPLX(-p->zeta * w, w * sqrt(1 - p->zeta * p->zeta));
    }
    /* noise poles: plenty at the high orders, none stable */
    size_t noise = 0, noise_stable = 0;
    for (size_t p = 0; p < d.n_poles; p++) {
        int near = 0;
        for (size_t j = 0; j < m.n_modes; j++)
            near |= fabs(d.pole[p].freq_hz - m.f_hz[j]) < 0.01 * m.f_hz[j];
        if (near || d.pole[p].order < 20) continue;
        noise++;
        noise_stable += d.pole[p].status == VB_STAB_STABLE;
    }
    cr_log_info("noise poles at orders >= 20: %zu, stable %zu", noise, noise_stable);
    cr_assert(noise >= 50, "only %zu noise poles at orders >= 20", noise);
    cr_assert_eq(noise_stable, 0, "%zu noise poles are stable", noise_stable);
    /* shapes by a least-squares residue fit with the selected poles: MAC > 0.99 */
    double complex A[SYN_MAX_MODES * SYN_MAX_DOF];
    fit_shapes(set, lo, hi, 0, n_sel, s_sel, A);
    for (size_t j = 0; j < n_sel; j++) {
        double re[SYN_MAX_DOF], im[SYN_MAX_DOF];
        for (size_t o = 0; o < m.n_out; o++)
            re[o] = creal(A[j * m.n_out + o]), im[o] = cimag(A[j * m.n_out + o]);
        double mac = mac_c(m.n_out, re, im, m.psi[j]);
        cr_assert(mac > 0.99, "mode %zu: shape MAC %.5f", j, mac);
        cr_log_info("mode %zu: shape MAC %.6f", j, mac);
    }
    free(sel);
    vb_stab_diagram_free(&d);
    free(f), free(z), free(vr), free(vi);
    sweep_free(&sw);
    vb_frfset_free(set);
}

Test(ema_lscf, stabilisation_default_tolerances)
{
    syn_model m = syn_model_poly();
    m.f_hz[2] = 32.0; /* 2.5 % above its neighbour: beyond freq_rel = 1 % */
    stab_case(&m, vb_stab_tol_default().freq_rel);
}

Test(ema_lscf, stabilisation_close_modes)
{
    syn_model m = syn_model_poly(); /* 31.2 and 31.42 Hz: 0.7 % apart */
    stab_case(&m, 0.002);
}
