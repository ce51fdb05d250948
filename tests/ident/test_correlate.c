/*
 * test_correlate.c: test-analysis correlation (vibra/ident/correlate.h)
 * against hand-made cases: identical shapes pair on the diagonal with MAC 1
 * and COMAC 1; a permuted, scaled and phase-rotated test set pairs by shape
 * not by order; a perturbed DOF lowers its COMAC most; shared pairs.
 */
#include <math.h>

#include "check.h"
#include "vibra/vibra.h"

/* Model: 4 DOFs, 3 modes (columns), high-entropy values. */
static const double B[12] = {0.313, 0.592, 0.848, 1.0,   /* mode 1 */
                             0.847, 0.713, -0.219, -0.93, /* mode 2 */
                             1.0,   -0.596, -0.283, 0.72}; /* mode 3 */
static const double FM[3] = {3.17, 8.93, 14.21};

Test(correlate, identical_shapes_pair_on_the_diagonal)
{
    double ai[12] = {0};
    double ft[3] = {3.2, 8.8, 14.5};
    vb_correlation c;
    vb_error err;
    cr_assert_eq(vb_correlate(4, 3, ft, B, ai, 3, FM, B, &c, &err), 0, "%s", err.message);
    for (size_t i = 0; i < 3; i++) {
        cr_assert_eq(c.pair[i], i);
        check_close(c.pair_mac[i], 1, 1e-14, 0);
        check_close(c.freq_diff_pct[i], 100 * (ft[i] - FM[i]) / FM[i], 1e-14, 0);
        cr_assert(!c.shared[i]);
    }
    for (size_t k = 0; k < 4; k++)
        check_close(c.comac[k], 1, 1e-14, 0);
    cr_assert_eq(c.n_comac_pairs, 3);
    vb_correlation_free(&c);
}

Test(correlate, pairs_by_shape_whatever_the_order_scale_and_phase)
{
    /* test mode 0 = model mode 2 times (0.3 - 1.1i), test 1 = model 0 times
     * -2.5, test 2 = model 1 times i */
    const size_t perm[3] = {2, 0, 1};
    const double sr[3] = {0.3, -2.5, 0}, si[3] = {-1.1, 0, 1};
    double ar[12], ai[12], ft[3];
    for (size_t i = 0; i < 3; i++) {
        ft[i] = FM[perm[i]] * 1.013;
        for (size_t k = 0; k < 4; k++) {
            ar[i * 4 + k] = sr[i] * B[perm[i] * 4 + k];
            ai[i * 4 + k] = si[i] * B[perm[i] * 4 + k];
        }
    }
    vb_correlation c;
    vb_error err;
    cr_assert_eq(vb_correlate(4, 3, ft, ar, ai, 3, FM, B, &c, &err), 0);
    for (size_t i = 0; i < 3; i++) {
        cr_assert_eq(c.pair[i], perm[i]);
        check_close(c.pair_mac[i], 1, 1e-13, 0);
        check_close(c.freq_diff_pct[i], 1.3, 1e-12, 0);
    }
    vb_correlation_free(&c);
}

/* Perturbing DOF 2 of every test mode: its COMAC drops below the others'. */
Test(correlate, comac_points_at_the_changed_dof)
{
    double ar[12];
    for (size_t k = 0; k < 12; k++)
        ar[k] = B[k];
    ar[0 * 4 + 2] *= -0.4;
    ar[1 * 4 + 2] += 0.9;
    ar[2 * 4 + 2] *= 3.1;
    vb_correlation c;
    vb_error err;
    cr_assert_eq(vb_correlate(4, 3, FM, ar, NULL, 3, FM, B, &c, &err), 0);
    for (size_t k = 0; k < 4; k++)
        if (k != 2) cr_assert(c.comac[2] < c.comac[k] - 0.1, "COMAC %g vs %g", c.comac[2], c.comac[k]);
    /* the closed form at DOF 2 (vb_comac, mac.c: each shape scaled to unit
     * norm and the model's turned onto the test's phase, here its sign, then
     * (sum x y)^2 / (sum x^2 sum y^2) over the pairs) */
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t j = 0; j < 3; j++) {
        double na = 0, nb = 0, d = 0;
        for (size_t k = 0; k < 4; k++) {
            na += ar[j * 4 + k] * ar[j * 4 + k];
            nb += B[j * 4 + k] * B[j * 4 + k];
            d += ar[j * 4 + k] * B[j * 4 + k];
        }
        double x = ar[j * 4 + 2] / sqrt(na), y = (d < 0 ? -1 : 1) * B[j * 4 + 2] / sqrt(nb);
        sxy += x * y, sxx += x * x, syy += y * y;
    }
    check_close(c.comac[2], sxy * sxy / (sxx * syy), 1e-13, 0);
    vb_correlation_free(&c);
}

Test(correlate, shared_model_mode_and_errors)
{
    /* two test modes both nearest model mode 1; the weaker one is shared */
    double ar[8] = {0.313, 0.592, 0.848, 1.0, 0.30, 0.62, 0.80, 1.0};
    double ft[2] = {3.1, 3.3};
    vb_correlation c;
    vb_error err;
    cr_assert_eq(vb_correlate(4, 2, ft, ar, NULL, 3, FM, B, &c, &err), 0);
    cr_assert_eq(c.pair[0], 0);
    cr_assert_eq(c.pair[1], 0);
    cr_assert(!c.shared[0] && c.shared[1]);
    cr_assert_eq(c.n_comac_pairs, 1);
    vb_correlation_free(&c);
    double bad[2] = {3.1, NAN};
    cr_assert_eq(vb_correlate(4, 2, bad, ar, NULL, 3, FM, B, &c, &err), VB_EINVAL);
    cr_assert_eq(vb_correlate(0, 2, ft, ar, NULL, 3, FM, B, &c, &err), VB_EINVAL);
    double fz[3] = {0, 1, 2};
    cr_assert_eq(vb_correlate(4, 2, ft, ar, NULL, 3, fz, B, &c, &err), VB_EINVAL);
}
