/*
 * test_ema_lsce.c: the least-squares complex exponential pole estimator
 * (src/ident/ema_lsce.c) on FRF sets whose poles are known (closed-form
 * modal sums of tests/ident/ema_synth.h, a vibra model's FRFs):
 *  - noise-free, one reference, three modes: every pole within 1e-7 at
 *    every order from 18 to 60;
 *  - noise-free, two references, modes 0.7 % apart (overlapping) and one at
 *    97 % of the band's top: within 1e-5 from order 24, 1e-6 from 46;
 *  - a vibra model (non-proportional damping): within 1e-7 from order 18;
 *  - 40 dB noise, one reference, and two references with modes 2.5 % apart
 *    and one at 90 % of the band's top: a pole within 0.1 % in frequency
 *    and 5 % in damping for every mode at every order from 40 to 60;
 *  - at most n poles at order n; bad sizes; every allocation made to fail.
 */
#include <string.h>

#include "ema_synth.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"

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
    int st = ema_lsce_poles(set, lo, hi, sw->n, sw->orders, sw->per, &err);
    cr_assert_eq(st, VB_OK, "%s", err.message);
}

static void sweep_free(sweep *sw)
{
    for (size_t i = 0; i < sw->n; i++)
        ema_order_poles_free(&sw->per[i]);
}

static double worst_of(const syn_model *m, const ema_order_poles *P)
{
    double worst = 0;
    for (size_t j = 0; j < m->n_modes; j++) {
        double complex t = syn_pole(m, j);
        double best = INFINITY;
        for (size_t i = 0; i < P->n; i++)
            best = fmin(best, cabs(CMPLX(P->s_re[i], P->s_im[i]) - t) / cabs(t));
        worst = fmax(worst, best);
    }
    return worst;
}

/* Every mode within rtol at every order of the sweep from pmin on; the worst. */
static double converged(const syn_model *m, const sweep *sw, size_t pmin, double rtol,
                        const char *what)
{
    double worst = 0;
    for (size_t i = 0; i < sw->n; i++) {
        if (sw->orders[i] < pmin) continue;
        double w = worst_of(m, &sw->per[i]);
        cr_assert(w <= rtol, "%s, order %zu: a pole off by %.3g (rtol %g)", what, sw->orders[i],
                  w, rtol);
        worst = fmax(worst, w);
    }
    cr_log_info("%s: worst relative pole error %.2e from order %zu", what, worst, pmin);
    return worst;
}

Test(ema_lsce, single_reference_noise_free)
{
    syn_model m = syn_model_single();
    vb_frfset *set = syn_set(&m, 381, 5.0, 0.25);
    sweep sw;
    run_sweep(set, 0, set->n_freq, 2, 60, 2, &sw);
    for (size_t i = 0; i < sw.n; i++)
        cr_assert(sw.per[i].n <= sw.orders[i], "order %zu: %zu poles", sw.orders[i],
                  sw.per[i].n);
    cr_assert_eq(sw.per[2].n, 6, "order 6: %zu poles, want 6", sw.per[2].n);
    converged(&m, &sw, 18, 1e-7, "one reference");
    sweep_free(&sw);
    vb_frfset_free(set);
}

Test(ema_lsce, two_references_overlapping_modes_band_edge_noise_free)
{
    syn_model m = syn_model_poly();
    vb_frfset *set = syn_set(&m, 321, 0.0, 0.25);
    sweep sw;
    run_sweep(set, 8, set->n_freq, 2, 60, 2, &sw);
    converged(&m, &sw, 24, 1e-5, "two references, from 24");
    converged(&m, &sw, 46, 1e-6, "two references, from 46");
    sweep_free(&sw);
    vb_frfset_free(set);
}

Test(ema_lsce, vibra_model_frfs)
{
    vb_model *model = NULL;
    vb_system sys;
    double complex s[16];
    vb_frfset *set = syn_vibra_set(&model, &sys, s);
    sweep sw;
    run_sweep(set, 0, set->n_freq, 2, 40, 2, &sw);
    double worst = 0;
    for (size_t i = 0; i < sw.n; i++) {
        if (sw.orders[i] < 18) continue;
        const ema_order_poles *P = &sw.per[i];
        for (size_t j = 0; j < 3; j++) {
            double best = INFINITY;
            for (size_t k = 0; k < P->n; k++)
                best = fmin(best, cabs(CMPLX(P->s_re[k], P->s_im[k]) - s[j]) / cabs(s[j]));
            cr_assert(best < 1e-7, "order %zu, model pole %zu: off by %.3g", sw.orders[i], j,
                      best);
            worst = fmax(worst, best);
        }
    }
    cr_log_info("vibra model: worst relative pole error %.2e from order 18", worst);
    sweep_free(&sw);
    vb_frfset_free(set);
    vb_system_free(&sys);
    vb_model_free(model);
}

static void check_noisy(const syn_model *m, const sweep *sw, size_t pmin, const char *what)
{
    double fw = 0, zw = 0;
    for (size_t i = 0; i < sw->n; i++) {
        if (sw->orders[i] < pmin) continue;
        const ema_order_poles *P = &sw->per[i];
        for (size_t j = 0; j < m->n_modes; j++) {
            double complex t = syn_pole(m, j);
            double best = INFINITY, df = 0, dz = 0;
            for (size_t k = 0; k < P->n; k++) {
                double complex e = CMPLX(P->s_re[k], P->s_im[k]);
                double d = cabs(e - t);
                if (d < best)
                    best = d, df = fabs(cabs(e) / cabs(t) - 1),
                    dz = fabs(-creal(e) / cabs(e) / m->zeta[j] - 1);
            }
            cr_assert(df < 1e-3 && dz < 0.05,
                      "%s, order %zu, mode %zu (%g Hz): frequency off %.3g, damping off %.3g",
                      what, sw->orders[i], j, m->f_hz[j], df, dz);
            fw = fmax(fw, df), zw = fmax(zw, dz);
        }
    }
    cr_log_info("%s, 40 dB: worst frequency error %.2e, damping error %.2e", what, fw, zw);
}

Test(ema_lsce, noise_40db)
{
    syn_model m = syn_model_single();
    vb_frfset *set = syn_set(&m, 381, 5.0, 0.25);
    syn_noise(set, 40, 0xfeedbeefULL);
    sweep sw;
    run_sweep(set, 0, set->n_freq, 40, 60, 2, &sw);
    check_noisy(&m, &sw, 40, "one reference");
    sweep_free(&sw);
    vb_frfset_free(set);
    m = syn_model_poly();
    m.f_hz[2] = 32.0, m.f_hz[3] = 72.0;
    set = syn_set(&m, 321, 0.0, 0.25);
    syn_noise(set, 40, 0xfeedbeefULL);
    run_sweep(set, 8, set->n_freq, 40, 60, 2, &sw);
    check_noisy(&m, &sw, 40, "two references");
    sweep_free(&sw);
    vb_frfset_free(set);
}

Test(ema_lsce, bad_sizes_are_refused)
{
    syn_model m = syn_model_single();
    vb_frfset *set = syn_set(&m, 40, 5.0, 2.0);
    size_t orders[2] = {10, 20};
    ema_order_poles per[2] = {{0}};
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(ema_lsce_poles(set, 0, 40, 2, orders, per, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "order 20") && strstr(err.message, "41") &&
                  strstr(err.message, "40"),
              "%s", err.message);
    size_t zero = 0;
    cr_assert_eq(ema_lsce_poles(set, 0, 40, 1, &zero, per, &err), VB_EINVAL);
    cr_assert_eq(ema_lsce_poles(set, 5, 5, 1, orders, per, &err), VB_EINVAL);
    memset(set->re, 0, 40 * 4 * sizeof(double));
    memset(set->im, 0, 40 * 4 * sizeof(double));
    cr_assert_eq(ema_lsce_poles(set, 0, 40, 1, orders, per, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "zero"), "%s", err.message);
    vb_frfset_free(set);
}

Test(ema_lsce, out_of_memory_at_every_allocation)
{
    syn_model m = syn_model_poly();
    vb_frfset *set = syn_set(&m, 121, 0.0, 0.7);
    size_t orders[3] = {4, 6, 8};
    for (long n = 1;; n++) {
        ema_order_poles per[3] = {{0}};
        vb_alloc_fail_at(n, 0);
        int st = ema_lsce_poles(set, 0, 121, 3, orders, per, NULL);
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
