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
 *  - 40 dB, one reference, orders 10..60: vb_stab_build (no vectors) and
 *    vb_stab_select pick exactly the three modes, within 0.1 % and 5 %
 *    (without the edge guard of ema_lsce.c three computational poles near
 *    the band's top were picked too);
 *  - at most n poles at order n; bad sizes; every allocation made to fail.
 */
#include <string.h>

#include "ema_synth.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/stab.h"

static void run_sweep(const vb_frfset *set, size_t lo, size_t hi, size_t pmin, size_t pmax,
                      size_t step, sweep *sw)
{
    syn_sweep(ema_lsce_poles, set, lo, hi, pmin, pmax, step, sw);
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
        cr_assert(w <= rtol, "%s, order %zu: a pole off by %.3g (rtol %g)", what, sw->orders[i], w,
                  rtol);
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
        cr_assert(sw.per[i].n <= sw.orders[i], "order %zu: %zu poles", sw.orders[i], sw.per[i].n);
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
            cr_assert(best < 1e-7, "order %zu, model pole %zu: off by %.3g", sw.orders[i], j, best);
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
                      "%s, order %zu, mode %zu (%g Hz): frequency off %.3g, damping off %.3g", what,
                      sw->orders[i], j, m->f_hz[j], df, dz);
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
    syn_bad_sizes(ema_lsce_poles, 20, "41");
}

Test(ema_lsce, out_of_memory_at_every_allocation)
{
    syn_model m = syn_model_poly();
    vb_frfset *set = syn_set(&m, 121, 0.0, 0.7);
    syn_fault_injection(ema_lsce_poles, set);
    vb_frfset_free(set);
}

Test(ema_lsce, stabilisation_selects_the_modes)
{
    syn_model m = syn_model_single();
    vb_frfset *set = syn_set(&m, 381, 5.0, 0.25);
    syn_noise(set, 40, 0xfeedbeefULL);
    sweep sw;
    run_sweep(set, 0, set->n_freq, 10, 60, 2, &sw);
    size_t nper[SYN_NORD_MAX], total = 0;
    for (size_t i = 0; i < sw.n; i++)
        nper[i] = sw.per[i].n, total += sw.per[i].n;
    double *f = malloc(total * sizeof(double)), *z = malloc(total * sizeof(double));
    for (size_t i = 0, q = 0; i < sw.n; i++)
        for (size_t k = 0; k < sw.per[i].n; k++, q++) {
            double complex s = CMPLX(sw.per[i].s_re[k], sw.per[i].s_im[k]);
            f[q] = cabs(s) / (2 * SYN_PI), z[q] = -creal(s) / cabs(s);
        }
    vb_stab_tol tol = vb_stab_tol_default();
    vb_stab_diagram d;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_stab_build(sw.n, sw.orders, nper, f, z, 0, NULL, NULL, &tol, &d, &err), VB_OK,
                 "%s", err.message);
    size_t n_sel = 0, *sel = NULL;
    cr_assert_eq(vb_stab_select(&d, &tol, &n_sel, &sel, &err), VB_OK, "%s", err.message);
    cr_assert_eq(n_sel, m.n_modes, "selected %zu poles, want %zu", n_sel, m.n_modes);
    for (size_t j = 0; j < n_sel; j++) {
        const vb_stab_pole *p = &d.pole[sel[j]];
        double df = fabs(p->freq_hz - m.f_hz[j]) / m.f_hz[j];
        double dz = fabs(p->zeta - m.zeta[j]) / m.zeta[j];
        cr_assert(df < 1e-3 && dz < 0.05, "selected %zu (%g Hz, order %zu): off %.3g, %.3g", j,
                  p->freq_hz, p->order, df, dz);
        cr_log_info("mode %zu: %.4f Hz (true %.4f), zeta %.5f (true %.5f), order %zu", j,
                    p->freq_hz, m.f_hz[j], p->zeta, m.zeta[j], p->order);
    }
    free(sel);
    vb_stab_diagram_free(&d);
    free(f), free(z);
    sweep_free(&sw);
    vb_frfset_free(set);
}
