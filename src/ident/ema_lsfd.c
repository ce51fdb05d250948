/*
 * ema_lsfd.c: least-squares frequency-domain fit (LSFD) of residues and
 * residuals with the poles fixed (ema_impl.h), and the shapes from them.
 *
 * For each FRF (o, r) the model of ema.h,
 *   H(w) = (i w)^p [ sum_m ( A_m a_m(w) + conj(A_m) b_m(w) ) + UR - LR / w^2 ],
 *   a_m = 1 / (i w - s_m),  b_m = 1 / (i w - conj s_m),
 * is linear in the real unknowns x = (Re A_m, Im A_m, Re UR, Im UR, Re LR,
 * Im LR): A a + conj(A) b = Re A (a + b) + Im A i (a - b). Each line gives
 * two real equations (real and imaginary parts), so the design matrix X is
 * 2 L x (2 M + 4) for L lines (2 M without residuals). X depends only on the
 * poles and the grid, never on the FRF, so every FRF of the set is one
 * right-hand side of a single least-squares problem X x = h: one QR
 * factorisation (LAPACK dgels) serves them all. The columns are scaled to
 * unit norm first (the a_m peak at 1 / (zeta w_m), the lower residual at
 * 1 / w^2), and the solution unscaled after.
 *
 * The shape of mode m is the dominant left singular vector of its n_out x
 * n_ref residue matrix A_m (zgesvd): with A_orm = psi_om L_rm the matrix has
 * rank one and that vector is psi up to a complex scale (which
 * vb_shape_normalise removes); with one reference it is the residue column.
 *
 * Validated (tests/ident/test_ema_lsfd.c) on FRF sets synthesised in closed
 * form from known poles, residues and residuals: residues back to 1e-10
 * relative without noise; with noise, shapes with MAC > 0.99.
 */
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559

/* Column c (complex values v over the L lines) into X's rows 0..2L. */
static void put_col(double *X, size_t ld, size_t c, size_t L, size_t k, double vr, double vi)
{
    X[c * ld + 2 * k] = vr;
    X[c * ld + 2 * k + 1] = vi;
    (void)L;
}

static void design(const vb_frfset *set, size_t k_lo, size_t L, size_t n_modes, const double *s_re,
                   const double *s_im, int residuals, double *X, size_t ld)
{
    int p = ema_kind_power(set);
    for (size_t k = 0; k < L; k++) {
        double w = TWO_PI * set->freq_hz[k_lo + k], pr, pi;
        ema_iw_power(w, p, &pr, &pi);
        for (size_t m = 0; m < n_modes; m++) {
            double d1r = -s_re[m], d1i = w - s_im[m], d2r = -s_re[m], d2i = w + s_im[m];
            double n1 = d1r * d1r + d1i * d1i, n2 = d2r * d2r + d2i * d2i;
            double ar = d1r / n1, ai = -d1i / n1, br = d2r / n2, bi = -d2i / n2;
            double c1r = ar + br, c1i = ai + bi;    /* a + b */
            double c2r = -(ai - bi), c2i = ar - br; /* i (a - b) */
            put_col(X, ld, 2 * m, L, k, c1r * pr - c1i * pi, c1r * pi + c1i * pr);
            put_col(X, ld, 2 * m + 1, L, k, c2r * pr - c2i * pi, c2r * pi + c2i * pr);
        }
        if (!residuals) continue;
        size_t c = 2 * n_modes;
        double q = -1 / (w * w);
        put_col(X, ld, c, L, k, pr, pi);
        put_col(X, ld, c + 1, L, k, -pi, pr);
        put_col(X, ld, c + 2, L, k, q * pr, q * pi);
        put_col(X, ld, c + 3, L, k, -q * pi, q * pr);
    }
}

static int alloc_residuals(vb_ema_result *res, size_t nf, vb_error *err)
{
    res->ur_re = vb_calloc(nf, sizeof(double));
    res->ur_im = vb_calloc(nf, sizeof(double));
    res->lr_re = vb_calloc(nf, sizeof(double));
    res->lr_im = vb_calloc(nf, sizeof(double));
    if (!res->ur_re || !res->ur_im || !res->lr_re || !res->lr_im)
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    return VB_OK;
}

/* x (column j of B, first nc rows, scaled) into the result's residues and residuals. */
static void unpack(vb_ema_result *res, size_t n_modes, int residuals, const double *B, size_t ld,
                   size_t nf, const double *scale)
{
    for (size_t j = 0; j < nf; j++) {
        const double *x = B + j * ld;
        for (size_t m = 0; m < n_modes; m++) {
            res->mode[m].resid_re[j] = x[2 * m] * scale[2 * m];
            res->mode[m].resid_im[j] = x[2 * m + 1] * scale[2 * m + 1];
        }
        if (!residuals) continue;
        size_t c = 2 * n_modes;
        res->ur_re[j] = x[c] * scale[c];
        res->ur_im[j] = x[c + 1] * scale[c + 1];
        res->lr_re[j] = x[c + 2] * scale[c + 2];
        res->lr_im[j] = x[c + 3] * scale[c + 3];
    }
}

static int solve(double *X, size_t rows, size_t nc, double *B, size_t nf, double *scale,
                 vb_error *err)
{
    for (size_t c = 0; c < nc; c++) {
        double s = 0;
        for (size_t i = 0; i < rows; i++)
            s += X[c * rows + i] * X[c * rows + i];
        scale[c] = s > 0 ? 1 / sqrt(s) : 1;
        for (size_t i = 0; i < rows; i++)
            X[c * rows + i] *= scale[c];
    }
    lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)rows, (lapack_int)nc,
                                    (lapack_int)nf, X, (lapack_int)rows, B, (lapack_int)rows);
    if (info > 0)
        return vb_error_set(err, VB_ESINGULAR,
                            "LSFD: the design matrix is rank deficient (column %d): two poles "
                            "coincide or a pole lies outside the band",
                            (int)info);
    if (info < 0) return vb_error_set(err, VB_ELAPACK, "LSFD: dgels argument %d", (int)-info);
    return VB_OK;
}

int ema_lsfd(const vb_frfset *set, size_t k_lo, size_t k_hi, size_t n_modes, const double *s_re,
             const double *s_im, int residuals, vb_ema_result *res, vb_error *err)
{
    size_t L = k_hi - k_lo, rows = 2 * L, nc = 2 * n_modes + (residuals ? 4 : 0);
    size_t nf = set->n_out * set->n_ref;
    if (nc == 0) return VB_OK;
    if (rows < nc)
        return vb_error_set(err, VB_EINVAL,
                            "LSFD: %zu lines give %zu equations for %zu unknowns per FRF (%zu "
                            "modes%s): widen the band",
                            L, rows, nc, n_modes, residuals ? " and residuals" : "");
    for (size_t k = 0; residuals && k < L; k++)
        if (!(set->freq_hz[k_lo + k] > 0))
            return vb_error_set(err, VB_EINVAL, "LSFD: the lower residual needs lines above 0 Hz");
    double *X = vb_calloc(rows * nc, sizeof *X), *B = vb_malloc(rows * nf * sizeof *B);
    double *scale = vb_calloc(nc, sizeof *scale);
    int rc = X && B && scale ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    if (!rc && residuals && !res->ur_re) rc = alloc_residuals(res, nf, err);
    if (!rc) {
        design(set, k_lo, L, n_modes, s_re, s_im, residuals, X, rows);
        for (size_t j = 0; j < nf; j++)
            for (size_t k = 0; k < L; k++) {
                B[j * rows + 2 * k] = set->re[j * set->n_freq + k_lo + k];
                B[j * rows + 2 * k + 1] = set->im[j * set->n_freq + k_lo + k];
            }
        rc = solve(X, rows, nc, B, nf, scale, err);
    }
    if (!rc) unpack(res, n_modes, residuals, B, rows, nf, scale);
    for (size_t m = 0; !rc && m < n_modes; m++) {
        res->mode[m].s_re = s_re[m];
        res->mode[m].s_im = s_im[m];
        rc = ema_shape_from_residues(res, m, err);
    }
    free(X);
    free(B);
    free(scale);
    free(res->fit_error);
    res->fit_error = NULL;
    if (!rc) rc = ema_fit_error(set, res, err);
    return rc;
}

int ema_dominant_vector(size_t n, size_t nc, const double *re, const double *im, double *u_re,
                        double *u_im, vb_error *err)
{
    size_t kmin = n < nc ? n : nc;
    double complex *a = vb_malloc(n * nc * sizeof *a), *u = vb_malloc(n * kmin * sizeof *u);
    double complex *vt = vb_malloc(kmin * nc * sizeof *vt);
    double *s = vb_malloc(kmin * sizeof *s), *sup = vb_malloc((kmin + 1) * sizeof *sup);
    int rc = a && u && vt && s && sup ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    if (!rc) {
        for (size_t i = 0; i < n * nc; i++)
            a[i] = re[i] + I * im[i];
        lapack_int info =
            LAPACKE_zgesvd(LAPACK_COL_MAJOR, 'S', 'N', (lapack_int)n, (lapack_int)nc, a,
                           (lapack_int)n, s, u, (lapack_int)n, vt, (lapack_int)kmin, sup);
        if (info != 0)
            rc = vb_error_set(err, info > 0 ? VB_ENOCONV : VB_ELAPACK,
                              "residue matrix SVD (zgesvd) failed: info %d", (int)info);
    }
    for (size_t i = 0; !rc && i < n; i++) {
        u_re[i] = creal(u[i]) * s[0];
        u_im[i] = cimag(u[i]) * s[0];
    }
    free(a);
    free(u);
    free(vt);
    free(s);
    free(sup);
    return rc;
}
