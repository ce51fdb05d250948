/*
 * test_oma_ssi.c: covariance-driven SSI on the simulated white-noise
 * response of a known 3-DOF model (tests/ident/oma_sim.h): frequencies,
 * damping ratios and shapes of the selected modes, the stabilisation
 * diagram, and the error paths.
 *
 * Sources of every reference value: tests/data/README.md, "Operational modal
 * analysis".
 */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "oma_sim.h"
#include "vibra/vibra.h"

static vb_oma_opts ssi_opts(void)
{
    vb_oma_opts o = vb_oma_opts_default();
    o.method = VB_OMA_SSI_COV;
    o.band_lo_hz = 1;
    o.band_hi_hz = 30;
    return o;
}

/* One hour at 100 Hz (about 19 000 cycles of the lowest mode), 2 %
 * measurement noise. */
Test(oma_ssi, modes_of_a_known_model, .timeout = 120)
{
    sim_ref ref;
    vb_signal *sig = sim_record(100.0, 3600.0, 0.02, 0x51c0fe11ULL, &ref);
    vb_oma_opts o = ssi_opts();
    vb_oma_result r;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_OK, "%s", err.message);
    /* The diagram selects exactly the physical modes. */
    cr_assert_eq(r.n_modes, SIM_N, "%zu modes selected", r.n_modes);
    cr_assert_eq(r.stab.n_orders, (o.order_max - o.order_min) / o.order_step + 1);
    cr_assert_eq(r.stab.vec_len, SIM_N);
    for (size_t j = 0; j < r.n_modes; j++) {
        const vb_oma_mode *m = &r.mode[j];
        cr_assert_eq(sim_nearest(&ref, m->freq_hz), j);
        double mac = vb_mac(SIM_N, m->shape_re, m->shape_im, ref.shape + j * SIM_N, NULL);
        printf("ssi-cov mode %zu: f %.5f (ref %.5f, %+.3f %%) zeta %.5f (ref %.5f, %+.2f %%) "
               "MAC %.6f\n",
               j + 1, m->freq_hz, ref.freq_hz[j], 100 * (m->freq_hz / ref.freq_hz[j] - 1),
               m->zeta, ref.zeta[j], 100 * (m->zeta / ref.zeta[j] - 1), mac);
        check_close(m->freq_hz, ref.freq_hz[j], 0.003, 0);
        check_close(m->zeta, ref.zeta[j], 0.08, 0);
        cr_assert(mac > 0.999, "mode %zu MAC %g", j, mac);
        cr_assert(m->stab_index < r.stab.n_poles);
        const vb_stab_pole *p = &r.stab.pole[m->stab_index];
        cr_assert_eq(p->status, VB_STAB_STABLE);
        check_close(p->freq_hz, m->freq_hz, 0, 0);
    }
    /* Every order's poles lie in the band; the physical poles are stable in
     * most orders above the true order 6. */
    size_t stable_near[SIM_N] = {0};
    for (size_t i = 0; i < r.stab.n_orders; i++)
        for (size_t p = r.stab.first[i]; p < r.stab.first[i + 1]; p++) {
            const vb_stab_pole *q = &r.stab.pole[p];
            cr_assert(q->freq_hz >= 1 && q->freq_hz <= 30);
            cr_assert_eq(q->order, r.stab.order[i]);
            for (size_t j = 0; j < SIM_N; j++)
                if (q->status == VB_STAB_STABLE && fabs(q->freq_hz / ref.freq_hz[j] - 1) < 0.01)
                    stable_near[j]++;
        }
    for (size_t j = 0; j < SIM_N; j++)
        cr_assert(stable_near[j] >= r.stab.n_orders / 2, "mode %zu stable in %zu of %zu orders",
                  j, stable_near[j], r.stab.n_orders);
    vb_oma_result_free(&r);
    vb_signal_free(sig);
}

/* A noise-free record of the exact discrete system: the correlations are
 * those of a 6-state model up to the finite-sample error only, so the poles
 * come out much closer than with noise. */
Test(oma_ssi, noise_free_given_rows, .timeout = 120)
{
    sim_ref ref;
    vb_signal *sig = sim_record(100.0, 1200.0, 0.0, 31337, &ref);
    vb_oma_opts o = ssi_opts();
    o.block_rows = 40;
    vb_oma_result r;
    vb_error err;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_OK, "%s", err.message);
    cr_assert_eq(r.n_modes, SIM_N);
    for (size_t j = 0; j < SIM_N; j++)
        check_close(r.mode[j].freq_hz, ref.freq_hz[j], 0.005, 0);
    vb_oma_result_free(&r);
    vb_signal_free(sig);
}

Test(oma_ssi, errors)
{
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_create(500, 2, 100.0, &sig, &err), 0);
    unsigned long long st = 9;
    for (size_t i = 0; i < 1000; i++)
        sig->data[i] = sim_gauss(&st);
    vb_oma_opts o = ssi_opts();
    vb_oma_result r;
    /* the automatic rule: 30 block rows (need 600 samples), or
     * ceil(order_max / 2) + 1 = 51 for order_max 100 */
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "600 samples for 30 block rows"), "%s", err.message);
    o.order_max = 100;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "1020 samples for 51 block rows"), "%s", err.message);
    o = ssi_opts();
    o.order_min = 10;
    o.order_max = 4;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_EINVAL);
    o = ssi_opts();
    o.block_rows = 5;
    o.order_max = 40; /* 5 rows of 2 channels hold order 8 */
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "order_max"), "%s", err.message);
    /* white noise: no pole stable over 5 orders in a narrow band */
    o = ssi_opts();
    o.block_rows = 10;
    o.order_max = 16;
    o.band_lo_hz = 10;
    o.band_hi_hz = 11;
    int s = vb_oma_identify(sig, &o, &r, &err);
    cr_assert_eq(s, VB_ENOCONV, "status %d: %s", s, err.message);
    vb_signal_free(sig);
}

Test(oma_ssi, fault_injection, .timeout = 120)
{
    sim_ref ref;
    vb_signal *sig = sim_record(100.0, 120.0, 0.02, 4242, &ref);
    vb_oma_opts o = ssi_opts();
    o.order_max = 12;
    vb_oma_result r;
    vb_error err;
    for (long n = 1; n < 400; n++) {
        vb_alloc_fail_at(n, 0);
        int s = vb_oma_identify(sig, &o, &r, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (s == VB_OK) {
            vb_oma_result_free(&r);
            if (!failed) break;
            continue;
        }
        cr_assert(s == VB_ENOMEM || s == VB_ENOCONV, "allocation %ld: %d %s", n, s, err.message);
    }
    vb_signal_free(sig);
}
