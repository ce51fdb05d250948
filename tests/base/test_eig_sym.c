/*
 * test_eig_sym.c: the generalised symmetric eigen kernel (base/eig_sym.c) and
 * the diagonal test, by residual and orthogonality, never entry by entry.
 *
 * Matrices: a 2-DOF chain with a diagonal M (closed form: ω² = (k/m)(3 ∓ √5)/2
 * for m1 = m2 = m, k1 = k2 = k), the same chain with a full (consistent) M, and
 * a free-free pair with one rigid mode.
 */
#include <float.h>
#include <math.h>

#include "check.h"
#include "base/eig_sym_internal.h"
#include "base/util_internal.h"

/* LAPACK's scaled residual |K φ - λ M φ| / (|K| |φ| n ε) < 20 (|.| the max
 * entry) and |φᵀ M φ - I| < 1e-12, for n = 2. */
static void check_modes(const double *M, const double *K, const double *lambda,
                        const double *phi)
{
    double nk = 0, np = 0;
    for (int i = 0; i < 4; i++)
        nk = fmax(nk, fabs(K[i])), np = fmax(np, fabs(phi[i]));
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            double r = 0;
            for (int k = 0; k < 2; k++)
                r += (K[k * 2 + i] - lambda[j] * M[k * 2 + i]) * phi[j * 2 + k];
            cr_assert(fabs(r) / (nk * np * 2 * DBL_EPSILON) < 20, "scaled residual %g",
                      fabs(r) / (nk * np * 2 * DBL_EPSILON));
        }
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            double o = 0;
            for (int i = 0; i < 2; i++)
                for (int k = 0; k < 2; k++)
                    o += phi[a * 2 + i] * M[k * 2 + i] * phi[b * 2 + k];
            check_close(o, a == b ? 1.0 : 0.0, 0, 1e-12);
        }
}

Test(eig_sym, chain_diagonal_and_full_mass)
{
    double m = 2.385, k = 1.7e3;
    double K[4] = {2 * k, -k, -k, k};
    double Md[4] = {m, 0, 0, m}, Mf[4] = {m, 0.1 * m, 0.1 * m, m};
    double lambda[2], phi[4];
    cr_assert_eq(vb_eig_sym_solve(2, Md, K, lambda, phi, NULL), VB_OK);
    check_close(lambda[0], k / m * (3 - sqrt(5)) / 2, 1e-13, 0);
    check_close(lambda[1], k / m * (3 + sqrt(5)) / 2, 1e-13, 0);
    check_modes(Md, K, lambda, phi);
    cr_assert_eq(vb_eig_sym_solve(2, Mf, K, lambda, phi, NULL), VB_OK);
    check_modes(Mf, K, lambda, phi);
}

Test(eig_sym, omega_zero_for_rigid_mode)
{
    double k = 4.1e2, m = 1.25;
    double K[4] = {k, -k, -k, k}, M[4] = {m, 0, 0, m}, omega[2], phi[4];
    cr_assert_eq(vb_eig_sym_omega(2, M, K, VB_EIG_RIGID_RTOL, omega, phi, NULL), VB_OK);
    cr_assert_eq(omega[0], 0.0);
    check_close(omega[1], sqrt(2 * k / m), 1e-13, 0);
}

Test(eig_sym, bad_input)
{
    double K[4] = {1, 0, 0, NAN}, M[4] = {1, 0, 0, 1}, Mneg[4] = {1, 0.5, 0.5, -1};
    double lambda[2], phi[4];
    cr_assert_eq(vb_eig_sym_solve(0, M, K, lambda, phi, NULL), VB_EINVAL);
    cr_assert_eq(vb_eig_sym_solve(2, M, K, lambda, phi, NULL), VB_EINVAL);
    double K2[4] = {1, 0, 0, 1};
    cr_assert_eq(vb_eig_sym_solve(2, Mneg, K2, lambda, phi, NULL), VB_ENOTPOSDEF);
}

Test(util, is_diagonal)
{
    double A[4] = {2.5, 0, 0, -3.1}, B[4] = {2.5, 1e-12, 0, -3.1}, Z[4] = {0};
    cr_assert(vb_util_is_diagonal(2, A, 0));
    cr_assert(!vb_util_is_diagonal(2, B, 0));
    cr_assert(vb_util_is_diagonal(2, B, 1e-10));
    cr_assert(!vb_util_is_diagonal(2, B, 1e-14));
    cr_assert(vb_util_is_diagonal(2, Z, 0));
}
