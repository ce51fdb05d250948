/*
 * test_frf.c: frequency response against closed forms and properties.
 *
 * SDOF: H = 1/(k − mω² + icω); its peak |H|max = 1/(2kζ√(1−ζ²)) at
 * ωn√(1−2ζ²); half-power points ω² = ωn²(1 − 2ζ² ∓ 2ζ√(1−ζ²)) (solve
 * |H|² = |H|max²/2). Properties: reciprocity, modal = direct for classical
 * damping, transmissibility 1 at r = √2, accelerance → 1/m.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "base/util_internal.h"
#include "vibra/response/frf.h"

/* Chain ground–k–m1–k–m2 ... –mn with dampers c along it (rayleigh alpha, beta). */
static void chain(size_t n, const double *m, double k, double c, double alpha, double beta,
                  vb_model **model, vb_system *sys)
{
    vb_model *md = vb_model_create("chain");
    char name[16];
    for (size_t i = 0; i < n; i++) {
        snprintf(name, sizeof name, "x%zu", i + 1);
        cr_assert_eq(vb_model_add_dof(md, name, VB_DOF_TRANSLATION, m[i], 0, NULL, NULL), 0);
        long a = (long)i - 1;
        cr_assert_eq(vb_model_add_element(md, VB_ELEMENT_SPRING, NULL, a < 0 ? VB_GROUND : a,
                                          (long)i, k * (1 + 0.1 * i), 0, 0, NULL),
                     0);
        if (c > 0)
            cr_assert_eq(vb_model_add_element(md, VB_ELEMENT_DAMPER, NULL, a < 0 ? VB_GROUND : a,
                                              (long)i, c * (1 + 0.3 * i), 0, 0, NULL),
                         0);
    }
    if (alpha > 0 || beta > 0) {
        md->damping.kind = VB_DAMPING_RAYLEIGH;
        md->damping.alpha = alpha;
        md->damping.beta = beta;
    }
    cr_assert_eq(vb_model_assemble(md, sys, NULL), 0);
    *model = md;
}

static double complex at(const vb_system *s, long in, long out, vb_frf_quantity q,
                         vb_frf_method meth, double f)
{
    vb_frf_opts o = vb_frf_opts_default();
    o.quantity = q;
    o.method = meth;
    double re, im;
    vb_error e;
    int st = vb_frf_eval(s, in, out, &o, 1, &f, &re, &im, &e);
    cr_assert_eq(st, VB_OK, "%s", e.message);
    return re + I * im;
}

Test(frf, sdof_receptance_direct_and_modal)
{
    double m = 2.3, k = 5.1e3, c = 7.9;
    vb_model *md;
    vb_system s;
    chain(1, &m, k, c, 0, 0, &md, &s);
    double fs[] = {0, 1.3, 7.4, 7.5, 55.0};
    for (int i = 0; i < 5; i++) {
        double w = 2 * VB_PI * fs[i];
        double complex want = 1.0 / (k - m * w * w + I * c * w);
        for (int meth = 0; meth < 2; meth++) {
            double complex got = at(&s, 0, 0, VB_FRF_RECEPTANCE, meth, fs[i]);
            check_close(creal(got), creal(want), 1e-12, 1e-12 * cabs(want));
            check_close(cimag(got), cimag(want), 1e-12, 1e-12 * cabs(want));
        }
        double complex mob = at(&s, 0, 0, VB_FRF_MOBILITY, VB_FRF_DIRECT, fs[i]);
        check_close(cabs(mob), w * cabs(want), 1e-12, 1e-300);
    }
    vb_system_free(&s);
    vb_model_free(md);
}

Test(frf, peak_and_half_power_on_a_coarse_grid)
{
    double m = 2.3, k = 5.1e3, zeta = 0.002;
    double wn = sqrt(k / m), c = 2 * zeta * sqrt(k * m);
    vb_model *md;
    vb_system s;
    chain(1, &m, k, c, 0, 0, &md, &s);
    vb_frf_opts o = vb_frf_opts_default();
    o.from_hz = 0.37;
    o.to_hz = 3 * wn / (2 * VB_PI);
    o.points = 7; /* the resonance falls between samples */
    vb_frf f;
    vb_error e;
    cr_assert_eq(vb_frf_solve(&s, 0, 0, &o, &f, &e), VB_OK, "%s", e.message);
    cr_assert_eq(f.n_peaks, 1);
    double hmax = 1 / (2 * k * zeta * sqrt(1 - zeta * zeta));
    check_close(f.peaks[0].amplitude, hmax, 1e-9, 0);
    check_close(f.peaks[0].freq_hz, wn * sqrt(1 - 2 * zeta * zeta) / (2 * VB_PI), 1e-6, 0);
    double tabulated = 0;
    for (size_t i = 0; i < f.n; i++)
        tabulated = fmax(tabulated, hypot(f.re[i], f.im[i]));
    check_close(tabulated, hmax, 1e-3, 0); /* the 0.1 % */
    double r = 2 * zeta * sqrt(1 - zeta * zeta);
    check_close(f.peaks[0].f1_hz, wn * sqrt(1 - 2 * zeta * zeta - r) / (2 * VB_PI), 1e-8, 0);
    check_close(f.peaks[0].f2_hz, wn * sqrt(1 - 2 * zeta * zeta + r) / (2 * VB_PI), 1e-8, 0);
    check_close(f.peaks[0].zeta, zeta, 1e-5, 0); /* half-power estimate, O(ζ²) exact here */
    check_close(f.peaks[0].phase_deg, -90, 1e-2, 0);
    cr_assert_str_eq(f.unit, "m/N");
    for (size_t i = 1; i < f.n; i++)
        cr_assert(f.freq_hz[i] > f.freq_hz[i - 1]);
    vb_frf_free(&f);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(frf, reciprocity_nonproportional)
{
    double m[] = {1.3, 0.7, 2.1, 0.9};
    vb_model *md;
    vb_system s;
    chain(4, m, 800, 3.3, 0, 0, &md, &s);
    double fs[] = {0.5, 3.1, 4.4, 9.7};
    for (int f = 0; f < 4; f++)
        for (long i = 0; i < 4; i++)
            for (long j = i + 1; j < 4; j++) {
                double complex a = at(&s, i, j, VB_FRF_RECEPTANCE, VB_FRF_DIRECT, fs[f]);
                double complex b = at(&s, j, i, VB_FRF_RECEPTANCE, VB_FRF_DIRECT, fs[f]);
                check_close(cabs(a - b), 0, 0, 1e-12 * cabs(a));
            }
    vb_system_free(&s);
    vb_model_free(md);
}

Test(frf, modal_equals_direct_for_classical_damping_banded)
{
    double m[10];
    for (int i = 0; i < 10; i++)
        m[i] = 1.0 + 0.17 * i;
    vb_model *md;
    vb_system s;
    chain(10, m, 1.2e4, 0, 0.3, 2e-4, &md, &s);
    s.loss_factor = 0.01;
    for (int q = 0; q <= VB_FRF_FORCE_TRANSMISSIBILITY; q++)
        for (double f = 0.3; f < 40; f *= 1.37) {
            double complex a = at(&s, 2, 7, q, VB_FRF_DIRECT, f);
            double complex b = at(&s, 2, 7, q, VB_FRF_MODAL, f);
            check_close(cabs(a - b), 0, 0, 1e-9 * cabs(a));
        }
    vb_frf_opts o = vb_frf_opts_default();
    o.method = VB_FRF_MODAL;
    vb_frf fr;
    cr_assert_eq(vb_frf_solve(&s, 2, 7, &o, &fr, NULL), VB_OK);
    cr_assert(fr.modal_exact);
    cr_assert(fr.n_peaks >= 5, "%zu peaks", fr.n_peaks);
    vb_frf_free(&fr);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(frf, transmissibility_is_one_at_sqrt2)
{
    double m = 1.9, k = 3.3e3, zetas[] = {0, 0.02, 0.3, 1.0, 2.5};
    for (int i = 0; i < 5; i++) {
        vb_model *md;
        vb_system s;
        chain(1, &m, k, 2 * zetas[i] * sqrt(k * m), 0, 0, &md, &s);
        double f = sqrt(2.0) * sqrt(k / m) / (2 * VB_PI);
        check_close(cabs(at(&s, -1, 0, VB_FRF_TRANSMISSIBILITY, VB_FRF_DIRECT, f)), 1, 1e-12, 0);
        check_close(cabs(at(&s, 0, 0, VB_FRF_FORCE_TRANSMISSIBILITY, VB_FRF_DIRECT, f)), 1, 1e-12,
                    0);
        /* relative motion: |Z/Y| = r²/D = 2/|1 − 2 + 2iζ√2| */
        double want = 2 / hypot(1.0, 2 * sqrt(2.0) * zetas[i]);
        check_close(cabs(at(&s, -1, 0, VB_FRF_RELATIVE_TRANSMISSIBILITY, VB_FRF_DIRECT, f)), want,
                    1e-12, 0);
        vb_system_free(&s);
        vb_model_free(md);
    }
}

Test(frf, accelerance_tends_to_one_over_m)
{
    double m = 0.83, k = 2.0e4;
    vb_model *md;
    vb_system s;
    chain(1, &m, k, 4.0, 0, 0, &md, &s);
    double fn = sqrt(k / m) / (2 * VB_PI);
    double complex a = at(&s, 0, 0, VB_FRF_ACCELERANCE, VB_FRF_DIRECT, 1e4 * fn);
    check_close(cabs(a), 1 / m, 1e-7, 0); /* error ~ (fn/f)² = 1e-8 */
    vb_system_free(&s);
    vb_model_free(md);
}

Test(frf, bad_ranges)
{
    double m = 1;
    vb_model *md;
    vb_system s;
    chain(1, &m, 100, 1, 0, 0, &md, &s);
    vb_frf_opts o = vb_frf_opts_default();
    vb_frf f;
    vb_error e;
    o.from_hz = 5, o.to_hz = 5;
    cr_assert_eq(vb_frf_solve(&s, 0, 0, &o, &f, &e), VB_ERANGE);
    o.from_hz = -1, o.to_hz = 5;
    cr_assert_eq(vb_frf_solve(&s, 0, 0, &o, &f, &e), VB_ERANGE);
    o.from_hz = 0, o.log_spacing = 1;
    cr_assert_eq(vb_frf_solve(&s, 0, 0, &o, &f, &e), VB_ERANGE);
    o.log_spacing = 0, o.points = 1;
    cr_assert_eq(vb_frf_solve(&s, 0, 0, &o, &f, &e), VB_ERANGE);
    o.points = 10;
    cr_assert_eq(vb_frf_solve(&s, 0, 3, &o, &f, &e), VB_EINVAL);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(frf, every_mode_of_a_lightly_damped_chain_is_a_peak)
{
    double m[10];
    for (int i = 0; i < 10; i++)
        m[i] = 1.0 + 0.17 * i;
    vb_model *md;
    vb_system s;
    chain(10, m, 1.2e4, 0, 0.0, 1e-5, &md, &s);
    vb_frf_opts o = vb_frf_opts_default();
    o.points = 50;
    vb_frf fr;
    cr_assert_eq(vb_frf_solve(&s, 9, 9, &o, &fr, NULL), VB_OK);
    cr_assert_eq(fr.n_peaks, 10, "%zu peaks", fr.n_peaks);
    vb_frf_free(&fr);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(frf, hysteretic_sdof_peaks_at_wn_with_height_one_over_k_eta)
{
    /* H = 1/(k(1 + iη) − mω²): |H| is largest at ω = ωn exactly, where it is 1/(kη),
     * and the half-power points are ω² = ωn²(1 ∓ η). */
    double m = 1.7, k = 3.1e4, eta = 0.02, wn = sqrt(k / m);
    vb_model *md;
    vb_system s;
    chain(1, &m, k, 0, 0, 0, &md, &s);
    s.loss_factor = eta;
    vb_frf_opts o = vb_frf_opts_default();
    o.points = 11;
    vb_frf f;
    cr_assert_eq(vb_frf_solve(&s, 0, 0, &o, &f, NULL), VB_OK);
    cr_assert_eq(f.n_peaks, 1);
    check_close(f.peaks[0].freq_hz, wn / (2 * VB_PI), 1e-7, 0);
    check_close(f.peaks[0].amplitude, 1 / (k * eta), 1e-12, 0);
    check_close(f.peaks[0].f1_hz, wn * sqrt(1 - eta) / (2 * VB_PI), 1e-8, 0);
    check_close(f.peaks[0].f2_hz, wn * sqrt(1 + eta) / (2 * VB_PI), 1e-8, 0);
    vb_frf_free(&f);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(frf, peaks_of_a_nonclassically_damped_chain_are_true_maxima)
{
    /* Non-proportional dampers: the direct plan does the searches. Each peak must
     * be at least as high as a dense sweep around it finds, and not higher than H. */
    double m[] = {1.3, 0.7, 2.1, 0.9};
    vb_model *md;
    vb_system s;
    chain(4, m, 800, 0.9, 0, 0, &md, &s);
    vb_frf_opts o = vb_frf_opts_default();
    o.points = 40;
    vb_frf f;
    cr_assert_eq(vb_frf_solve(&s, 0, 3, &o, &f, NULL), VB_OK);
    cr_assert(f.n_peaks >= 3, "%zu peaks", f.n_peaks);
    for (size_t k = 0; k < f.n_peaks; k++) {
        double fp = f.peaks[k].freq_hz, best = 0;
        for (int j = -2000; j <= 2000; j++) {
            double fj = fp * (1 + 1e-5 * j); /* ±2 % in steps of 1e-5 */
            best = fmax(best, cabs(at(&s, 0, 3, VB_FRF_RECEPTANCE, VB_FRF_DIRECT, fj)));
        }
        cr_assert(f.peaks[k].amplitude >= best * (1 - 1e-9), "peak %zu: %g < sweep %g", k,
                  f.peaks[k].amplitude, best);
        check_close(f.peaks[k].amplitude, best, 1e-6, 0); /* the sweep is within 1e-5 of it */
    }
    vb_frf_free(&f);
    vb_system_free(&s);
    vb_model_free(md);
}
