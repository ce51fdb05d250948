/*
 * vibra/ident/mac.h: correlation of mode shapes, and how real an identified
 * complex shape is.
 *
 * Shapes are complex vectors of length n given as separate real and imaginary
 * parts; an imaginary part may be NULL (a real shape, e.g. a model's mode).
 *
 *   MAC(a, b) = |a^H b|^2 / ((a^H a)(b^H b))                 in [0, 1]
 *     (Allemang & Brown 1982; Allemang, "The modal assurance criterion -
 *      twenty years of use and abuse", Sound and Vibration 37(8), 2003).
 *   COMAC_i   = |sum_j a_ij conj(b'_ij)|^2 / (sum_j |a_ij|^2 sum_j |b'_ij|^2)
 *     over the mode pairs j, per DOF i (Lieven & Ewins 1988, "Spatial
 *     correlation of mode shapes, the coordinate modal assurance criterion",
 *     6th IMAC), where each pair is first brought to one scale: a_j and b_j
 *     to unit norm and b'_j = b_j e^(i arg(b_j^H a_j)), so that a sign flip
 *     or a wrong amplitude at DOF i lowers COMAC_i whatever the shapes'
 *     normalisation.
 *   MPC = ((l1 - l2) / (l1 + l2))^2 with l1 >= l2 the eigenvalues of the 2x2
 *     covariance [Sxx Sxy; Sxy Syy] of the (real, imaginary) parts of the
 *     components: 1 for a shape whose components all lie on one line in the
 *     complex plane (a normal mode), 0 for circular scatter (Pappa, Elliott &
 *     Schenk 1993, "Consistent-mode indicator", JGCD 16(5)).
 *   MPD = the mean phase deviation, degrees: the |component|-weighted mean of
 *     the angles between each component and the best-fit line through the
 *     origin (the principal axis above); 0 for a normal mode.
 * A zero vector has MAC 0 with everything and MPC 0. No owned memory.
 */
#ifndef VIBRA_MAC_H
#define VIBRA_MAC_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

double vb_mac(size_t n, const double *a_re, const double *a_im, const double *b_re,
              const double *b_im);

/* mac[i * nb + j] = MAC(a_i, b_j). Shape i of a starts at a_re + i * lda (and
 * a_im likewise; a_im NULL: real), j of b at b_re + j * ldb. */
void vb_mac_matrix(size_t n, size_t na, const double *a_re, const double *a_im, size_t lda,
                   size_t nb, const double *b_re, const double *b_im, size_t ldb, double *mac);

/* comac[i], i < n: over m shape pairs (a_j, b_j), j < m, laid out as above.
 * A DOF where both are zero in every pair gets 0. */
void vb_comac(size_t n, size_t m, const double *a_re, const double *a_im, size_t lda,
              const double *b_re, const double *b_im, size_t ldb, double *comac);

/* MPC and MPD (degrees) of one complex shape. */
void vb_mpc_mpd(size_t n, const double *re, const double *im, double *mpc, double *mpd_deg);

/* Scale a complex shape in place so that its largest-magnitude component is
 * 1 + 0i (ties: the first). A zero shape is left as it is. */
void vb_shape_normalise(size_t n, double *re, double *im);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
