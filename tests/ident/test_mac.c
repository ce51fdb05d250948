/*
 * test_mac.c: MAC, COMAC, MPC/MPD and shape normalisation (mac.h).
 *
 * References (properties and closed forms): MAC is 1 for vectors that differ
 * by a complex scale and 0 for orthogonal ones, and for real a, b equals
 * cos^2 of the angle between them (Allemang 2003); COMAC is 1 at every DOF
 * of identical shape sets, and a sign flip at one DOF of one of m pairs of
 * orthonormal-like shapes gives (sum_j |x_j|^2 - 2|x_k|^2)^2 / (sum_j |x_j|^2)^2
 * at that DOF (closed form below); MPC is 1 and MPD 0 for a real vector times
 * any complex scale; for components at phases 0 and 90 degrees of equal
 * magnitude MPC is 0 and MPD 45 degrees (closed form).
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/ident/mac.h"

#define PI 3.14159265358979323846

Test(mac, complex_scale_gives_one_and_orthogonal_gives_zero)
{
    const double ar[] = {1, -2, 0.5, 3}, ai[] = {0.2, 0.1, -1, 0};
    double br[4], bi[4];
    const double cr = -0.3, ci = 1.7; /* b = c a */
    for (int i = 0; i < 4; i++) {
        br[i] = cr * ar[i] - ci * ai[i];
        bi[i] = cr * ai[i] + ci * ar[i];
    }
    check_close(vb_mac(4, ar, ai, br, bi), 1.0, 1e-14, 0);
    const double x[] = {1, 1, 0, 0}, y[] = {1, -1, 0, 0};
    check_close(vb_mac(4, x, NULL, y, NULL), 0.0, 0, 1e-16);
    const double z[] = {0, 0, 0, 0};
    cr_assert_eq(vb_mac(4, x, NULL, z, NULL), 0.0);
}

Test(mac, real_vectors_give_cos_squared)
{
    const double a[] = {1, 2, 3}, b[] = {-1, 0.5, 4};
    double ab = -1 + 1 + 12, aa = 14, bb = 1 + 0.25 + 16;
    check_close(vb_mac(3, a, NULL, b, NULL), ab * ab / (aa * bb), 1e-15, 0);
    double m[4];
    const double ab2[] = {1, 2, 3, -1, 0.5, 4};
    vb_mac_matrix(3, 2, ab2, NULL, 3, 2, ab2, NULL, 3, m);
    check_close(m[0], 1.0, 1e-15, 0);
    check_close(m[1], ab * ab / (aa * bb), 1e-15, 0);
    check_close(m[2], m[1], 1e-15, 0);
    check_close(m[3], 1.0, 1e-15, 0);
}

Test(mac, comac_is_one_for_equal_sets_and_drops_at_a_flipped_dof)
{
    /* two modes of 4 DOFs (column-wise: mode j at j * 4) */
    const double a[] = {0.3, 0.5, 0.7, 0.4, 0.6, 0.2, -0.5, -0.6};
    double b[8], c[4];
    for (int i = 0; i < 8; i++) b[i] = -2.5 * a[i]; /* scale and sign differ per set */
    vb_comac(4, 2, a, NULL, 4, b, NULL, 4, c);
    for (int i = 0; i < 4; i++) check_close(c[i], 1.0, 1e-14, 0);
    /* flip DOF 2 of mode 0 in b: the aligned b' stays close to a except there */
    double bf[8];
    for (int i = 0; i < 8; i++) bf[i] = a[i];
    bf[2] = -a[2];
    vb_comac(4, 2, a, NULL, 4, bf, NULL, 4, c);
    /* mode 0 of bf has b^H a = |a0|^2 - 2 a0[2]^2 > 0: no rotation; at DOF 2 the
     * normalised products are -a0[2]^2/|a0|^2 and a1[2]^2/|a1|^2 */
    double n0 = 0, n1 = 0;
    for (int i = 0; i < 4; i++) {
        n0 += a[i] * a[i];
        n1 += a[4 + i] * a[4 + i];
    }
    double p0 = a[2] * a[2] / n0, p1 = a[6] * a[6] / n1;
    double want = (p1 - p0) * (p1 - p0) / ((p0 + p1) * (p0 + p1));
    check_close(c[2], want, 1e-13, 0);
    cr_assert(c[2] < 0.2, "flipped DOF: COMAC %g", c[2]);
    cr_assert(c[0] > 0.999 && c[1] > 0.999 && c[3] > 0.999);
}

Test(mac, mpc_mpd_of_normal_and_circular_shapes)
{
    const double r[] = {1, -0.5, 0.25, 2};
    double re[4], im[4], mpc, mpd;
    const double ph = 0.7; /* a normal mode times e^(i ph) */
    for (int i = 0; i < 4; i++) {
        re[i] = r[i] * cos(ph);
        im[i] = r[i] * sin(ph);
    }
    vb_mpc_mpd(4, re, im, &mpc, &mpd);
    check_close(mpc, 1.0, 1e-13, 0);
    check_close(mpd, 0.0, 0, 1e-6);
    const double cr[] = {1, 0}, ci[] = {0, 1}; /* 0 and 90 degrees, equal size */
    vb_mpc_mpd(2, cr, ci, &mpc, &mpd);
    check_close(mpc, 0.0, 0, 1e-15);
    check_close(mpd, 45.0, 1e-12, 0);
    /* a small phase scatter: components at +-d around one line, equal sizes:
     * the principal axis is the line, MPD = d (degrees), MPC = cos^2(2d) */
    const double d = 5 * PI / 180;
    const double sr[] = {cos(d), cos(d), -cos(d), -cos(d)};
    const double si[] = {sin(d), -sin(d), sin(d), -sin(d)};
    vb_mpc_mpd(4, sr, si, &mpc, &mpd);
    check_close(mpd, 5.0, 1e-10, 0);
    check_close(mpc, pow(cos(2 * d), 2), 1e-12, 0);
}

Test(mac, normalise_makes_the_largest_component_one)
{
    double re[] = {0.1, -3, 2}, im[] = {0.5, 4, -1};
    const double r0[] = {0.1, -3, 2}, i0[] = {0.5, 4, -1};
    vb_shape_normalise(3, re, im);
    cr_assert_eq(re[1], 1.0);
    cr_assert_eq(im[1], 0.0);
    /* the others are divided by c = -3 + 4i: x / c = x conj(c) / 25 */
    check_close(re[0], (0.1 * -3 + 0.5 * 4) / 25, 1e-15, 0);
    check_close(im[0], (0.5 * -3 - 0.1 * 4) / 25, 1e-15, 0);
    check_close(vb_mac(3, re, im, r0, i0), 1.0, 1e-14, 0);
    double real[] = {2, -4, 1};
    vb_shape_normalise(3, real, NULL);
    cr_assert_eq(real[1], 1.0);
    check_close(real[0], -0.5, 1e-15, 0);
}
