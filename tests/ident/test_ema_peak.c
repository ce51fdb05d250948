/*
 * test_ema_peak.c: the single-mode methods (src/ident/ema_peak.c), peak
 * picking with half-power damping and the Kennedy-Pancu circle fit, on
 * closed-form FRF sets of three well-separated modes (ema_fixture.h;
 * tests/data/README.md, "Experimental modal analysis").
 *
 * Tolerances are what these methods achieve on well-separated light
 * modes (zeta 1.2-2.1 %, 6-15 lines in each half-power band, df 0.05 Hz),
 * measured here (largest errors over the three modes and three kinds) and
 * stated as the methods' accuracy in docs/ema.md:
 *   peak, no noise:      frequency 0.032 %, damping 2.4 %, MAC >= 0.9905
 *                        (the other modes' tails are not removed)
 *   peak, SNR 40 dB:     frequency 0.079 %, damping 2.3 %, MAC >= 0.9906
 *   circle, no noise:    frequency 0.0002 %, damping 0.16 %, MAC >= 0.99999
 *   circle, SNR 40 dB:   frequency 0.0013 %, damping 0.19 %, MAC >= 0.99999
 * The tests allow about twice those: peak 0.1 % / 5 % / MAC 0.985, circle
 * 0.01 % / 1 % / MAC 0.9999 (noise: 0.02 % / 1 %).
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "ema_fixture.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/ema.h"
#include "vibra/ident/mac.h"

static const double F[3] = {12.31, 31.73, 58.94}, Z[3] = {0.0121, 0.0207, 0.0153};
static const double PSI[24] = {0.21, 0.43, 0.62,  0.78,  0.90,  0.97,  1.00,  0.98,
                               0.62, 0.98, 0.86,  0.34,  -0.27, -0.79, -1.00, -0.83,
                               0.93, 0.71, -0.22, -0.95, -0.64, 0.38,  0.99,  0.55};
static const double L[3] = {2.1e-2, 1.3e-2, 0.8e-2};

static synth_model model(int kind)
{
    synth_model m = {3, 8, 1, F, Z, PSI, NULL, L, NULL, 0, 0, 0, 0, kind};
    return m;
}

typedef struct tol {
    double f, z, mac;
} tol;

static void run(vb_ema_method method, int kind, double noise, tol t)
{
    synth_model m = model(kind);
    vb_frfset *s = synth_set(&m, 1601, 0, 0.05, noise, 777);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = method;
    o.n_modes_max = 3;
    vb_ema_result res;
    vb_error err;
    int rc = vb_ema_identify(s, &o, &res, &err);
    cr_assert_eq(rc, VB_OK, "%s", err.message);
    cr_assert_eq(res.n_modes, 3, "%zu modes", res.n_modes);
    for (size_t q = 0; q < 3; q++) {
        const vb_ema_mode *md = &res.mode[q];
        cr_log_info("%s kind %d noise %g: mode %zu f %.6g (err %.3g %%) zeta %.5g (err %.3g %%) "
                    "MAC %.6f MPC %.4f",
                    vb_ema_method_name(method), kind, noise, q + 1, md->freq_hz,
                    100 * (md->freq_hz / F[q] - 1), md->zeta, 100 * (md->zeta / Z[q] - 1),
                    vb_mac(8, md->shape_re, md->shape_im, PSI + 8 * q, NULL), md->mpc);
        check_close(md->freq_hz, F[q], t.f, 0);
        check_close(md->zeta, Z[q], t.z, 0);
        double mac = vb_mac(8, md->shape_re, md->shape_im, PSI + 8 * q, NULL);
        cr_assert_gt(mac, t.mac, "mode %zu MAC %g", q + 1, mac);
    }
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

Test(ema_peak, receptance)
{
    run(VB_EMA_PEAK, VB_FRF_KIND_RECEPTANCE, 0, (tol){1e-3, 0.05, 0.985});
}
Test(ema_peak, mobility)
{
    run(VB_EMA_PEAK, VB_FRF_KIND_MOBILITY, 0, (tol){1e-3, 0.05, 0.985});
}
Test(ema_peak, accelerance)
{
    run(VB_EMA_PEAK, VB_FRF_KIND_ACCELERANCE, 0, (tol){1e-3, 0.05, 0.985});
}
Test(ema_peak, noise_40db)
{
    run(VB_EMA_PEAK, VB_FRF_KIND_ACCELERANCE, 0.01, (tol){1e-3, 0.05, 0.985});
}
Test(ema_circle, receptance)
{
    run(VB_EMA_CIRCLE, VB_FRF_KIND_RECEPTANCE, 0, (tol){1e-4, 0.01, 0.9999});
}
Test(ema_circle, mobility)
{
    run(VB_EMA_CIRCLE, VB_FRF_KIND_MOBILITY, 0, (tol){1e-4, 0.01, 0.9999});
}
Test(ema_circle, accelerance)
{
    run(VB_EMA_CIRCLE, VB_FRF_KIND_ACCELERANCE, 0, (tol){1e-4, 0.01, 0.9999});
}
Test(ema_circle, noise_40db)
{
    run(VB_EMA_CIRCLE, VB_FRF_KIND_ACCELERANCE, 0.01, (tol){2e-4, 0.01, 0.9999});
}

Test(ema_peak, prominence_and_limit)
{
    synth_model m = model(VB_FRF_KIND_RECEPTANCE);
    vb_frfset *s = synth_set(&m, 1601, 0, 0.05, 0, 1);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = VB_EMA_PEAK;
    o.n_modes_max = 1; /* the strongest peak only */
    vb_ema_result res;
    vb_error err;
    cr_assert_eq(vb_ema_identify(s, &o, &res, &err), VB_OK, "%s", err.message);
    cr_assert_eq(res.n_modes, 1);
    check_close(res.mode[0].freq_hz, F[0], 1e-3, 0);
    vb_ema_result_free(&res);
    o.n_modes_max = 0;
    o.band_lo_hz = 20;
    o.band_hi_hz = 45;
    cr_assert_eq(vb_ema_identify(s, &o, &res, &err), VB_OK, "%s", err.message);
    cr_assert_eq(res.n_modes, 1);
    check_close(res.mode[0].freq_hz, F[1], 1e-3, 0);
    vb_ema_result_free(&res);
    vb_frfset_free(s);
}

Test(ema_peak, errors)
{
    synth_model m = model(VB_FRF_KIND_RECEPTANCE);
    vb_frfset *s = synth_set(&m, 1601, 0, 0.05, 0, 1);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = VB_EMA_PEAK;
    vb_ema_result res;
    vb_error err;
    o.band_lo_hz = 200, o.band_hi_hz = 300; /* beyond the last line (80 Hz) */
    cr_assert_eq(vb_ema_identify(s, &o, &res, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "band"), "%s", err.message);
    o.band_lo_hz = 15, o.band_hi_hz = 25; /* lines but no resonance */
    cr_assert_eq(vb_ema_identify(s, &o, &res, &err), VB_ENOCONV);
    cr_assert(strstr(err.message, "no resonance peak"), "%s", err.message);
    o.band_lo_hz = 30, o.band_hi_hz = 20;
    cr_assert_eq(vb_ema_identify(s, &o, &res, &err), VB_EINVAL);
    o = vb_ema_opts_default();
    o.peak_prominence = 0.5;
    cr_assert_eq(vb_ema_identify(s, &o, &res, &err), VB_EINVAL);
    vb_ema_method mm;
    cr_assert_eq(vb_ema_method_parse("circle", &mm, &err), VB_OK);
    cr_assert_eq(mm, VB_EMA_CIRCLE);
    cr_assert_eq(vb_ema_method_parse("prony", &mm, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "lscf"), "%s", err.message);
    cr_assert_str_eq(vb_ema_method_name(VB_EMA_LSCE), "lsce");
    vb_frfset_free(s);
}

Test(ema_circle, fault_injection)
{
    synth_model m = model(VB_FRF_KIND_MOBILITY);
    vb_frfset *s = synth_set(&m, 801, 0, 0.1, 0, 1);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = VB_EMA_CIRCLE;
    fixture_inject(s, &o);
    vb_frfset_free(s);
}
