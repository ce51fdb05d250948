/*
 * test_oma_fdd.c: FDD and EFDD on the simulated white-noise response of a
 * known 3-DOF model (tests/ident/oma_sim.h), and the error paths.
 *
 * Sources of every reference value: tests/data/README.md, "Operational modal
 * analysis".
 */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "oma_sim.h"
#include "vibra/vibra.h"

/* 800 s at 100 Hz, 2 % measurement noise: 77 Welch segments of 2048. */
static vb_signal *record_fdd(sim_ref *ref)
{
    return sim_record(100.0, 800.0, 0.02, 0x5eed0a3aULL, ref);
}

static vb_oma_result run(const vb_signal *sig, vb_oma_method m)
{
    vb_oma_opts o = vb_oma_opts_default();
    o.method = m;
    o.nfft = 2048;
    o.band_lo_hz = 1;
    o.band_hi_hz = 30;
    vb_oma_result r;
    vb_error err;
    vb_error_clear(&err);
    int s = vb_oma_identify(sig, &o, &r, &err);
    cr_assert_eq(s, VB_OK, "oma: %s", err.message);
    return r;
}

/* Each reference mode found once, frequency within rtol_f, MAC > 0.99;
 * damping within rtol_z when rtol_z > 0. */
static void check_modes(const vb_oma_result *r, const sim_ref *ref, double rtol_f, double rtol_z,
                        const char *what)
{
    cr_assert_eq(r->n_modes, SIM_N, "%s: %zu modes, want %d", what, r->n_modes, SIM_N);
    for (size_t j = 0; j < r->n_modes; j++) {
        const vb_oma_mode *m = &r->mode[j];
        size_t k = sim_nearest(ref, m->freq_hz);
        cr_assert_eq(k, j, "%s: mode %zu at %g Hz is nearest reference %zu", what, j, m->freq_hz,
                     k);
        double mac = vb_mac(SIM_N, m->shape_re, m->shape_im, ref->shape + j * SIM_N, NULL);
        printf("%s mode %zu: f %.5f (ref %.5f, %+.3f %%) zeta %.5f (ref %.5f, %+.1f %%) MAC "
               "%.6f MPC %.4f\n",
               what, j + 1, m->freq_hz, ref->freq_hz[j],
               100 * (m->freq_hz / ref->freq_hz[j] - 1), m->zeta, ref->zeta[j],
               100 * (m->zeta / ref->zeta[j] - 1), mac, m->mpc);
        check_close(m->freq_hz, ref->freq_hz[j], rtol_f, 0);
        cr_assert(mac > 0.99, "%s: mode %zu MAC %g", what, j, mac);
        if (rtol_z > 0) check_close(m->zeta, ref->zeta[j], rtol_z, 0);
        cr_assert(m->mpc > 0.95, "%s: mode %zu MPC %g (a normal mode)", what, j, m->mpc);
        check_close(hypot(m->shape_re[0], m->shape_im[0]) > 0 ? 1 : 0, 1, 0, 0);
    }
}

Test(oma_fdd, fdd_frequencies_and_shapes)
{
    sim_ref ref;
    vb_signal *sig = record_fdd(&ref);
    vb_oma_result r = run(sig, VB_OMA_FDD);
    cr_assert_eq(r.method, VB_OMA_FDD);
    cr_assert_eq(r.n_sv, SIM_N);
    check_modes(&r, &ref, 0.01, 0, "fdd");
    /* The half-power damping of FDD is rough: within a factor 2. */
    for (size_t j = 0; j < r.n_modes; j++)
        if (isfinite(r.mode[j].zeta)) check_close(r.mode[j].zeta, ref.zeta[j], 1.0, 0);
    /* Singular values are ordered and non-negative on every line. */
    for (size_t q = 0; q < r.n_freq; q++)
        for (size_t j = 0; j + 1 < r.n_sv; j++)
            cr_assert(r.sv[j * r.n_freq + q] >= r.sv[(j + 1) * r.n_freq + q] &&
                      r.sv[(j + 1) * r.n_freq + q] >= 0);
    vb_oma_result_free(&r);
    vb_signal_free(sig);
}

Test(oma_fdd, efdd_damping)
{
    sim_ref ref;
    vb_signal *sig = record_fdd(&ref);
    vb_oma_result r = run(sig, VB_OMA_EFDD);
    check_modes(&r, &ref, 0.005, 0.20, "efdd");
    vb_oma_result_free(&r);
    vb_signal_free(sig);
}

/* The trace of the spectral matrix (sum of singular values) integrates to the
 * total variance of the channels (Parseval, one-sided PSD scaling). */
Test(oma_fdd, parseval)
{
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_create(8192, 2, 256.0, &sig, &err), 0);
    unsigned long long st = 77;
    double var = 0;
    for (size_t c = 0; c < 2; c++) {
        double *x = vb_signal_channel(sig, c), m = 0, v = 0;
        for (size_t t = 0; t < 8192; t++)
            x[t] = sim_gauss(&st) * (c ? 0.37 : 2.1);
        for (size_t t = 0; t < 8192; t++)
            m += x[t] / 8192.0;
        for (size_t t = 0; t < 8192; t++)
            v += (x[t] - m) * (x[t] - m) / 8192.0;
        var += v;
    }
    vb_oma_opts o = vb_oma_opts_default();
    o.method = VB_OMA_FDD;
    o.nfft = 256;
    o.peak_prominence = 1;
    vb_oma_result r;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), 0, "%s", err.message);
    double df = r.freq_hz[1] - r.freq_hz[0], tr = 0;
    for (size_t q = 0; q < r.n_freq; q++)
        for (size_t j = 0; j < r.n_sv; j++)
            tr += r.sv[j * r.n_freq + q] * df;
    /* Welch with a Hann window at 50 % overlap: the sum estimates the variance
     * within a few per cent for 63 segments. */
    check_close(tr, var, 0.05, 0);
    vb_oma_result_free(&r);
    vb_signal_free(sig);
}

Test(oma_fdd, errors)
{
    vb_signal *one = NULL, *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_create(4096, 1, 100.0, &one, &err), 0);
    cr_assert_eq(vb_signal_create(4096, 2, 100.0, &sig, &err), 0);
    unsigned long long st = 5;
    for (size_t i = 0; i < 8192; i++)
        sig->data[i] = sim_gauss(&st);
    vb_oma_opts o = vb_oma_opts_default();
    vb_oma_result r;
    cr_assert_eq(vb_oma_identify(one, &o, &r, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "at least 2 channels"), "%s", err.message);
    o.band_lo_hz = 20.01;
    o.band_hi_hz = 20.03;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "spectral lines"), "%s", err.message);
    o = vb_oma_opts_default();
    o.band_hi_hz = 80;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "Nyquist"), "%s", err.message);
    o = vb_oma_opts_default();
    o.nfft = 8192;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_EINVAL);
    o = vb_oma_opts_default();
    o.peak_prominence = 1e9; /* white noise: no peak that prominent */
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_ENOCONV);
    cr_assert_eq(r.n_modes, 0);
    sig->data[17] = NAN;
    o = vb_oma_opts_default();
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_EINVAL);
    vb_oma_method m;
    cr_assert_eq(vb_oma_method_parse("ssi-cov", &m, &err), 0);
    cr_assert_eq(m, VB_OMA_SSI_COV);
    cr_assert_str_eq(vb_oma_method_name(VB_OMA_EFDD), "efdd");
    cr_assert_eq(vb_oma_method_parse("fft", &m, &err), VB_EINVAL);
    vb_signal_free(one);
    vb_signal_free(sig);
}

/* Every allocation made to fail in turn: a clean error, nothing leaked. */
Test(oma_fdd, fault_injection)
{
    sim_ref ref;
    vb_signal *sig = sim_record(100.0, 120.0, 0.02, 99, &ref);
    vb_oma_opts o = vb_oma_opts_default();
    o.nfft = 1024;
    o.band_lo_hz = 1;
    o.band_hi_hz = 30;
    vb_oma_result r;
    vb_error err;
    for (long n = 1; n < 200; n++) {
        vb_alloc_fail_at(n, 0);
        int s = vb_oma_identify(sig, &o, &r, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (s == VB_OK) {
            vb_oma_result_free(&r);
            if (!failed) break;
            continue;
        }
        cr_assert_eq(s, VB_ENOMEM, "allocation %ld: %s", n, err.message);
    }
    vb_signal_free(sig);
}
