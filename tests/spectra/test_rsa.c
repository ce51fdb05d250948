/*
 * test_rsa.c: modal response-spectrum analysis against closed forms (SDOF,
 * two-storey shear building) and properties (effective-mass sum, CQC vs
 * SRSS vs ABS, per-mode base shear equal to the ground-spring forces).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/modal/modal.h"
#include "vibra/model/system.h"
#include "vibra/spectra/rsa.h"

typedef struct fixture {
    vb_model *model;
    vb_system sys;
    vb_modes modes;
} fixture;

/* A shear building: floors of mass m[i], storey springs k[i] below floor i. */
static void building(fixture *f, size_t n, const double *m, const double *k)
{
    f->model = vb_model_create("test");
    char name[16];
    for (size_t i = 0; i < n; i++) {
        snprintf(name, sizeof name, "floor%zu", i + 1);
        cr_assert_eq(vb_model_add_dof(f->model, name, VB_DOF_TRANSLATION, m[i], 0, NULL, NULL),
                     VB_OK);
        cr_assert_eq(vb_model_add_element(f->model, VB_ELEMENT_SPRING, NULL,
                                          i ? (long)i - 1 : VB_GROUND, (long)i, k[i], 0, 0, NULL),
                     VB_OK);
    }
    cr_assert_eq(vb_model_assemble(f->model, &f->sys, NULL), VB_OK);
    cr_assert_eq(vb_modal_solve(&f->sys, NULL, &f->modes, NULL), VB_OK);
}

static void fixture_free(fixture *f)
{
    vb_modes_free(&f->modes);
    vb_system_free(&f->sys);
    vb_model_free(f->model);
}

/* PSA(T) = 3.7 + 1.3 T on 0.01..20 s: linear, so interpolation is exact. */
static const double sp_t[] = {0.01, 20.0}, sp_a[] = {3.7 + 0.013, 3.7 + 26.0};
static const vb_design_spectrum spectrum = {2, sp_t, sp_a};
static double psa(double T)
{
    return 3.7 + 1.3 * T;
}

Test(rsa, sdof_closed_form)
{
    double m = 2.385e4, k = 3.1e6;
    fixture f;
    building(&f, 1, &m, &k);
    vb_rsa r;
    cr_assert_eq(vb_rsa_solve(f.model, &f.sys, &f.modes, &spectrum, NULL, &r, NULL), VB_OK);
    double w = sqrt(k / m), T = 2 * 3.14159265358979323846 / w;
    check_close(r.period_s[0], T, 1e-12, 0);
    check_close(r.base_shear_n, m * psa(T), 1e-12, 0);
    check_close(r.floor_displacement_m[0], psa(T) / (w * w), 1e-12, 0);
    check_close(r.storey_shear_n[0], m * psa(T), 1e-12, 0);
    check_close(r.mass_pct_included, 100, 1e-12, 0);
    cr_assert_eq(r.mass_warning, 0);
    vb_rsa_free(&r);
    fixture_free(&f);
}

/* Two equal floors m, two equal storeys k: ω² = (3 ∓ √5)/2 · k/m,
 * φ ∝ [1, (1+√5)/2] and [1, (1-√5)/2]; Γ_j = Σφ/Σφ² (unnormalised φ);
 * modal roof displacement Γ_j φ_2j SD_j, combined by SRSS. */
Test(rsa, two_storey_closed_form_srss)
{
    double m[] = {1.7e5, 1.7e5}, k[] = {2.9e7, 2.9e7}, s5 = sqrt(5.0);
    fixture f;
    building(&f, 2, m, k);
    vb_rsa_opts o = vb_rsa_opts_default();
    o.combine = VB_RSA_SRSS;
    vb_rsa r;
    cr_assert_eq(vb_rsa_solve(f.model, &f.sys, &f.modes, &spectrum, &o, &r, NULL), VB_OK);
    double roof2 = 0, base2 = 0, drift1_2 = 0;
    for (int j = 0; j < 2; j++) {
        double w2 = (j ? 3 + s5 : 3 - s5) / 2 * k[0] / m[0], w = sqrt(w2);
        double phi2 = j ? (1 - s5) / 2 : (1 + s5) / 2;
        double gam = (1 + phi2) / (1 + phi2 * phi2);
        double sd = psa(2 * 3.14159265358979323846 / w) / w2;
        roof2 += pow(gam * phi2 * sd, 2);
        drift1_2 += pow(gam * sd, 2);
        base2 += pow(m[0] * gam * (1 + phi2) * sd * w2, 2);
    }
    check_close(r.floor_displacement_m[1], sqrt(roof2), 1e-10, 0);
    check_close(r.drift_m[0], sqrt(drift1_2), 1e-10, 0);
    check_close(r.base_shear_n, sqrt(base2), 1e-10, 0);
    vb_rsa_free(&r);
    fixture_free(&f);
}

static void five_storey(fixture *f)
{
    double m[] = {3.1e5, 2.9e5, 2.9e5, 2.7e5, 1.9e5}, k[] = {4.1e8, 3.6e8, 3.3e8, 2.6e8, 1.7e8};
    building(f, 5, m, k);
}

Test(rsa, effective_mass_sums_and_warning)
{
    fixture f;
    five_storey(&f);
    vb_rsa r;
    cr_assert_eq(vb_rsa_solve(f.model, &f.sys, &f.modes, &spectrum, NULL, &r, NULL), VB_OK);
    double s = 0;
    for (size_t j = 0; j < r.n_modes; j++)
        s += r.effective_mass_kg[j];
    check_close(s, 3.1e5 + 2 * 2.9e5 + 2.7e5 + 1.9e5, 1e-12, 0);
    check_close(r.cumulative_mass_pct[4], 100, 1e-12, 0);
    cr_assert_eq(r.mass_warning, 0);
    vb_rsa_free(&r);
    vb_rsa_opts o = vb_rsa_opts_default();
    o.n_modes = 1;
    cr_assert_eq(vb_rsa_solve(f.model, &f.sys, &f.modes, &spectrum, &o, &r, NULL), VB_OK);
    cr_assert_eq(r.n_modes, 1);
    cr_assert(r.mass_pct_included < 90, "%g", r.mass_pct_included);
    cr_assert_eq(r.mass_warning, 1);
    vb_rsa_free(&r);
    fixture_free(&f);
}

/* Per mode, the inertia forces' resultant m_eff·PSA equals the force in the
 * ground spring (equilibrium), to rounding. */
Test(rsa, modal_base_shear_is_ground_spring_force)
{
    fixture f;
    five_storey(&f);
    vb_rsa r;
    cr_assert_eq(vb_rsa_solve(f.model, &f.sys, &f.modes, &spectrum, NULL, &r, NULL), VB_OK);
    for (size_t j = 0; j < r.n_modes; j++)
        check_close(fabs(r.modal_force_n[j * r.n_springs + 0]), fabs(r.modal_base_shear_n[j]), 1e-9,
                    0);
    vb_rsa_free(&r);
    fixture_free(&f);
}

/* Well separated modes (five-storey frequencies ratios >= 2.5 here) have
 * ρ_ij < 0.02 at 5 %, so CQC is within 1 % of SRSS; ABS bounds both. */
Test(rsa, cqc_srss_abs)
{
    fixture f;
    five_storey(&f);
    vb_rsa rs[3];
    vb_rsa_combine rules[] = {VB_RSA_SRSS, VB_RSA_CQC, VB_RSA_ABS};
    for (int i = 0; i < 3; i++) {
        vb_rsa_opts o = vb_rsa_opts_default();
        o.combine = rules[i];
        o.n_modes = 2;
        cr_assert_eq(vb_rsa_solve(f.model, &f.sys, &f.modes, &spectrum, &o, &rs[i], NULL), VB_OK);
    }
    double beta = f.modes.omega_rad_s[1] / f.modes.omega_rad_s[0];
    cr_assert(beta > 2.5, "beta %g", beta);
    for (size_t d = 0; d < 5; d++) {
        check_close(rs[1].floor_displacement_m[d], rs[0].floor_displacement_m[d], 1e-2, 0);
        cr_assert(rs[2].floor_displacement_m[d] >= rs[1].floor_displacement_m[d]);
        cr_assert(rs[2].floor_displacement_m[d] >= rs[0].floor_displacement_m[d]);
    }
    check_close(rs[1].base_shear_n, rs[0].base_shear_n, 1e-2, 0);
    for (int i = 0; i < 3; i++)
        vb_rsa_free(&rs[i]);
    fixture_free(&f);
}

/* ρ: 1 on the diagonal, symmetric for equal damping, Der Kiureghian's
 * value at β = 0.9, ζ = 0.05: 8ζ²(1+β)β^1.5/((1-β²)² + 4ζ²β(1+β)²). */
Test(rsa, cqc_correlation)
{
    check_close(vb_rsa_cqc_rho(3.3, 3.3, 0.05, 0.05), 1, 0, 0);
    check_close(vb_rsa_cqc_rho(3.3, 2.97, 0.05, 0.05), vb_rsa_cqc_rho(2.97, 3.3, 0.05, 0.05), 1e-14,
                0);
    double b = 0.9, z = 0.05;
    double want =
        8 * z * z * (1 + b) * pow(b, 1.5) / (pow(1 - b * b, 2) + 4 * z * z * b * pow(1 + b, 2));
    check_close(vb_rsa_cqc_rho(1.0, 0.9, z, z), want, 1e-14, 0);
    double r[2] = {1.0, 1.0}, w[2] = {1.0, 1.0};
    check_close(vb_rsa_combine_values(VB_RSA_CQC, 2, r, 1, w, 0.05), 2.0, 1e-15, 0);
    check_close(vb_rsa_combine_values(VB_RSA_SRSS, 2, r, 1, w, 0.05), sqrt(2.0), 1e-15, 0);
}

Test(rsa, errors)
{
    double m = 1e3, k = 1e9; /* T = 0.0063 s, below the spectrum */
    fixture f;
    building(&f, 1, &m, &k);
    vb_rsa r;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_rsa_solve(f.model, &f.sys, &f.modes, &spectrum, NULL, &r, &err), VB_ERANGE);
    cr_assert(strstr(err.message, "mode 1"), "%s", err.message);
    double bad_t[] = {1.0, 0.5};
    vb_design_spectrum bad = {2, bad_t, sp_a};
    cr_assert_eq(vb_rsa_solve(f.model, &f.sys, &f.modes, &bad, NULL, &r, &err), VB_EINVAL);
    fixture_free(&f);
}
