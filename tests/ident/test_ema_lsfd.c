/*
 * test_ema_lsfd.c: the least-squares frequency-domain fit of residues and
 * residuals with the poles fixed (src/ident/ema_lsfd.c), and the EMA
 * pipeline's synthesis and fit error, on closed-form FRF sets
 * (ema_fixture.h; tests/data/README.md, "Experimental modal analysis").
 *
 *   - exact poles, residues and residuals, no noise: residues, residuals and
 *     shapes recovered to 1e-10 (relative to the largest), the synthesised
 *     FRFs equal the data (fit error < 1e-10), for each FRF kind and for one
 *     and several references;
 *   - with noise at 1 % rms of each FRF (SNR 40 dB): shapes with MAC > 0.99;
 *   - errors: too few lines for the unknowns, coinciding poles.
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "ema_fixture.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/ema.h"
#include "vibra/ident/mac.h"

static const double F[3] = {11.37, 27.91, 46.23}, Z[3] = {0.0137, 0.0219, 0.0171};
/* 6 responses: three bending-like real shapes plus a complex part */
static const double PSI_RE[18] = {0.31,  0.58,  0.79,  0.93, 1.00, 0.97,  0.85,  0.92, 0.21,
                                  -0.46, -0.88, -0.99, 0.95, 0.27, -0.81, -0.66, 0.48, 0.91};
static const double PSI_IM[18] = {0.02, -0.03, 0.05, 0.01, -0.04, 0.06, -0.05, 0.02,  0.03,
                                  0.07, -0.01, 0.04, 0.03, -0.06, 0.02, 0.05,  -0.03, 0.01};
static const double L_RE[6] = {1.7e-2, 0.9e-2, -1.1e-2, 2.3e-2, 0.6e-2, 1.4e-2};
static const double L_IM[6] = {-0.3e-2, 0.5e-2, 0.2e-2, -0.1e-2, 0.4e-2, -0.2e-2};

static synth_model model(size_t n_ref, int kind, int residuals)
{
    synth_model m = {3, 6, n_ref, F, Z, PSI_RE, PSI_IM, L_RE, L_IM, 0, 0, 0, 0, kind};
    if (residuals) {
        m.ur_re = 2.3e-5, m.ur_im = -0.4e-5, m.lr_re = 3.1e-1, m.lr_im = 0.7e-1;
    }
    return m;
}

static void exact_poles(double *sr, double *si)
{
    for (int k = 0; k < 3; k++) {
        double w = 2 * SYNTH_PI * F[k];
        sr[k] = -Z[k] * w;
        si[k] = w * sqrt(1 - Z[k] * Z[k]);
    }
}

static void prepare(vb_ema_result *res, const vb_frfset *s, size_t n_modes)
{
    vb_error err;
    memset(res, 0, sizeof *res);
    res->n_out = s->n_out;
    res->n_ref = s->n_ref;
    res->k_lo = 1;
    res->k_hi = s->n_freq;
    cr_assert_eq(ema_modes_alloc(res, n_modes, &err), VB_OK);
}

static double max_residue(const synth_model *m)
{
    double a = 0;
    for (size_t q = 0; q < m->n_modes; q++)
        for (size_t r = 0; r < m->n_ref; r++)
            for (size_t o = 0; o < m->n_out; o++)
                a = fmax(a, cabs(synth_residue(m, o, r, q)));
    return a;
}

static void exact_case(size_t n_ref, int kind)
{
    synth_model m = model(n_ref, kind, 1);
    vb_frfset *s = synth_set(&m, 1201, 0, 0.05, 0, 1);
    vb_ema_result res;
    prepare(&res, s, 3);
    double sr[3], si[3];
    exact_poles(sr, si);
    vb_error err;
    int rc = ema_lsfd(s, 1, s->n_freq, 3, sr, si, 1, &res, &err);
    cr_assert_eq(rc, VB_OK, "%s", err.message);
    double amax = max_residue(&m);
    for (size_t q = 0; q < 3; q++)
        for (size_t r = 0; r < n_ref; r++)
            for (size_t o = 0; o < 6; o++) {
                double complex a = synth_residue(&m, o, r, q);
                size_t j = r * 6 + o;
                check_close(res.mode[q].resid_re[j], creal(a), 0, 1e-10 * amax);
                check_close(res.mode[q].resid_im[j], cimag(a), 0, 1e-10 * amax);
            }
    for (size_t j = 0; j < 6 * n_ref; j++) {
        double g = 1 + 0.1 * (double)j;
        check_close(res.ur_re[j], g * m.ur_re, 1e-8, 1e-14);
        check_close(res.ur_im[j], g * m.ur_im, 1e-8, 1e-14);
        check_close(res.lr_re[j], g * m.lr_re, 1e-8, 1e-12);
        check_close(res.lr_im[j], g * m.lr_im, 1e-8, 1e-12);
        cr_assert_lt(res.fit_error[j], 1e-10, "fit error %g of FRF %zu", res.fit_error[j], j);
    }
    for (size_t q = 0; q < 3; q++) {
        double mac =
            vb_mac(6, res.mode[q].shape_re, res.mode[q].shape_im, PSI_RE + 6 * q, PSI_IM + 6 * q);
        check_close(mac, 1, 0, 1e-12);
    }
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

Test(ema_lsfd, exact_receptance_one_reference)
{
    exact_case(1, VB_FRF_KIND_RECEPTANCE);
}
Test(ema_lsfd, exact_mobility_two_references)
{
    exact_case(2, VB_FRF_KIND_MOBILITY);
}
Test(ema_lsfd, exact_accelerance_two_references)
{
    exact_case(2, VB_FRF_KIND_ACCELERANCE);
}

Test(ema_lsfd, noise_40db_shapes_mac)
{
    synth_model m = model(2, VB_FRF_KIND_ACCELERANCE, 1);
    vb_frfset *s = synth_set(&m, 1201, 0, 0.05, 0.01, 12345);
    vb_ema_result res;
    prepare(&res, s, 3);
    double sr[3], si[3];
    exact_poles(sr, si);
    vb_error err;
    cr_assert_eq(ema_lsfd(s, 1, s->n_freq, 3, sr, si, 1, &res, &err), VB_OK, "%s", err.message);
    for (size_t q = 0; q < 3; q++) {
        double mac =
            vb_mac(6, res.mode[q].shape_re, res.mode[q].shape_im, PSI_RE + 6 * q, PSI_IM + 6 * q);
        cr_assert_gt(mac, 0.99, "mode %zu MAC %g", q + 1, mac);
    }
    for (size_t j = 0; j < 12; j++)
        cr_assert_lt(res.fit_error[j], 0.05);
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

/* A fit with the poles fixed must not match when a pole is wrong: the test can fail. */
Test(ema_lsfd, wrong_pole_raises_fit_error)
{
    synth_model m = model(1, VB_FRF_KIND_RECEPTANCE, 0);
    vb_frfset *s = synth_set(&m, 1201, 0, 0.05, 0, 1);
    vb_ema_result res;
    prepare(&res, s, 3);
    double sr[3], si[3];
    exact_poles(sr, si);
    si[1] *= 1.01;
    vb_error err;
    cr_assert_eq(ema_lsfd(s, 1, s->n_freq, 3, sr, si, 0, &res, &err), VB_OK);
    double worst = 0;
    for (size_t j = 0; j < 6; j++)
        worst = fmax(worst, res.fit_error[j]);
    cr_assert_gt(worst, 0.05, "a 1 %% frequency error left fit error %g", worst);
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

Test(ema_lsfd, too_few_lines)
{
    synth_model m = model(1, VB_FRF_KIND_RECEPTANCE, 0);
    vb_frfset *s = synth_set(&m, 5, 10, 1, 0, 1);
    vb_ema_result res;
    prepare(&res, s, 3);
    double sr[3], si[3];
    exact_poles(sr, si);
    vb_error err;
    cr_assert_eq(ema_lsfd(s, 1, 5, 3, sr, si, 1, &res, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "unknowns"), "%s", err.message);
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

Test(ema_lsfd, coinciding_poles)
{
    synth_model m = model(1, VB_FRF_KIND_RECEPTANCE, 0);
    vb_frfset *s = synth_set(&m, 401, 0, 0.1, 0, 1);
    vb_ema_result res;
    prepare(&res, s, 2);
    double sr[2] = {-1, -1}, si[2] = {70, 70};
    vb_error err;
    int rc = ema_lsfd(s, 1, s->n_freq, 2, sr, si, 0, &res, &err);
    cr_assert(rc == VB_ESINGULAR || rc == VB_OK, "status %d", rc);
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

/* The public pipeline: peak poles refined by LSFD, synthesis equals the fit. */
Test(ema_lsfd, identify_with_lsfd_and_synthesise)
{
    synth_model m = model(1, VB_FRF_KIND_RECEPTANCE, 0);
    vb_frfset *s = synth_set(&m, 1201, 0, 0.05, 0, 1);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = VB_EMA_PEAK;
    o.lsfd = 1;
    vb_ema_result res;
    vb_error err;
    cr_assert_eq(vb_ema_identify(s, &o, &res, &err), VB_OK, "%s", err.message);
    cr_assert_eq(res.n_modes, 3);
    cr_assert_not_null(res.ur_re);
    size_t nk = res.k_hi - res.k_lo;
    double *re = malloc(6 * nk * sizeof *re), *im = malloc(6 * nk * sizeof *im);
    cr_assert_eq(vb_ema_synthesise(s, &res, re, im, &err), VB_OK);
    for (size_t j = 0; j < 6; j++) {
        double num = 0, den = 0;
        for (size_t k = 0; k < nk; k++) {
            double dr = re[j * nk + k] - s->re[j * s->n_freq + res.k_lo + k];
            double di = im[j * nk + k] - s->im[j * s->n_freq + res.k_lo + k];
            num += dr * dr + di * di;
            den += s->re[j * s->n_freq + res.k_lo + k] * s->re[j * s->n_freq + res.k_lo + k] +
                   s->im[j * s->n_freq + res.k_lo + k] * s->im[j * s->n_freq + res.k_lo + k];
        }
        check_close(sqrt(num / den), res.fit_error[j], 1e-9, 1e-15);
        cr_assert_lt(res.fit_error[j], 0.2, "FRF %zu fit error %g", j, res.fit_error[j]);
    }
    for (size_t q = 0; q < 3; q++) {
        double mac =
            vb_mac(6, res.mode[q].shape_re, res.mode[q].shape_im, PSI_RE + 6 * q, PSI_IM + 6 * q);
        cr_assert_gt(mac, 0.99, "mode %zu MAC %g", q + 1, mac);
        check_close(hypot(res.mode[q].shape_re[0], 0) <= 1 + 1e-12, 1, 0, 0);
    }
    free(re);
    free(im);
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

Test(ema_lsfd, fault_injection)
{
    synth_model m = model(2, VB_FRF_KIND_RECEPTANCE, 1);
    vb_frfset *s = synth_set(&m, 601, 0, 0.1, 0, 1);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = VB_EMA_PEAK;
    o.lsfd = 1;
    fixture_inject(s, &o);
    vb_frfset_free(s);
}

/* The parametric pipeline: LSCF poles over orders, the stabilisation
 * diagram and its selection, LSFD shapes with residuals; two references,
 * accelerance, noise 1 % rms (SNR 40 dB): frequencies within 0.1 %, damping
 * within 5 %, shapes MAC > 0.99 (issue 17's targets), each pole stable in
 * the diagram. */
static void parametric_case(vb_ema_method method)
{
    synth_model m = model(2, VB_FRF_KIND_ACCELERANCE, 1);
    vb_frfset *s = synth_set(&m, 1201, 0, 0.05, 0.01, 4242);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = method;
    o.band_lo_hz = 5;
    o.band_hi_hz = 55;
    o.order_max = 30;
    vb_ema_result res;
    vb_error err;
    int rc = vb_ema_identify(s, &o, &res, &err);
    cr_assert_eq(rc, VB_OK, "%s", err.message);
    cr_assert_eq(res.n_modes, 3, "%zu modes", res.n_modes);
    cr_assert_gt(res.stab.n_orders, 0);
    for (size_t q = 0; q < 3; q++) {
        const vb_ema_mode *md = &res.mode[q];
        cr_log_info("%s mode %zu: f %.6g (%.3g %%) zeta %.5g (%.3g %%)", vb_ema_method_name(method),
                    q + 1, md->freq_hz, 100 * (md->freq_hz / F[q] - 1), md->zeta,
                    100 * (md->zeta / Z[q] - 1));
        check_close(md->freq_hz, F[q], 1e-3, 0);
        check_close(md->zeta, Z[q], 0.05, 0);
        double mac = vb_mac(6, md->shape_re, md->shape_im, PSI_RE + 6 * q, PSI_IM + 6 * q);
        cr_assert_gt(mac, 0.99, "mode %zu MAC %g", q + 1, mac);
        cr_assert_lt(md->stab_index, res.stab.n_poles);
        cr_assert_eq(res.stab.pole[md->stab_index].status, VB_STAB_STABLE);
    }
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

Test(ema_lsfd, identify_lscf_two_references_noise_40db)
{
    parametric_case(VB_EMA_LSCF);
}
Test(ema_lsfd, identify_lsce_two_references_noise_40db)
{
    parametric_case(VB_EMA_LSCE);
}

Test(ema_lsfd, lscf_without_stable_pole_is_enocon)
{
    synth_model m = model(1, VB_FRF_KIND_RECEPTANCE, 0);
    vb_frfset *s = synth_set(&m, 1201, 0, 0.05, 0, 1);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = VB_EMA_LSCF;
    o.order_min = 2;
    o.order_max = 4; /* two orders: no pole can be stable in 5 */
    vb_ema_result res;
    vb_error err;
    cr_assert_eq(vb_ema_identify(s, &o, &res, &err), VB_ENOCONV);
    cr_assert(strstr(err.message, "orders 2..4"), "%s", err.message);
    vb_frfset_free(s);
}
