/*
 * vibra/response/frf.h: frequency response functions of an assembled system.
 *
 * The dynamic stiffness Z(ω) = K(1 + iη) + iωC − ω²M (η: the model's
 * hysteretic loss factor) gives the receptance H = cᵀ Z⁻¹ b between an input
 * force at model DOF `input` (b = Tᵀ e_in) and the displacement at model DOF
 * `output` (c = row `output` of T). Quantities:
 *
 *   receptance        X/F                    m/N    (rad/(N·m) on rotations)
 *   mobility          iω X/F                 (m/s)/N
 *   accelerance       −ω² X/F                (m/s²)/N; tends to 1/m for a mass
 *   transmissibility  X_abs/Y for base motion Y along r: 1 + ω² cᵀ Z⁻¹ M r  (1)
 *   relative-transmissibility  (X − Y)/Y = ω² cᵀ Z⁻¹ M r                     (1)
 *   force-transmissibility     F_ground/F = 1 + ω² rᵀ M Z⁻¹ b, the force the
 *                     structure puts on the ground per unit applied force  (1)
 *
 * Methods: direct (a complex LU solve per frequency, LAPACK zgbsv when M, C, K
 * are banded, zgesv otherwise) and modal superposition over the undamped
 * modes, H = Σ (cᵀφ_r)(φ_rᵀb)/(ω_r²(1+iη) − ω² + iω φ_rᵀCφ_r), exact when the
 * damping is classical (vb_frf.modal_exact says whether it was).
 *
 * vb_frf_solve samples a linear or log grid, then refines every resonance: each
 * local maximum of |H| on the grid, augmented by the natural frequencies in
 * range, is located by golden-section search to a relative frequency tolerance
 * of 1e-10 and inserted with points either side, so the tabulated peak is the
 * true maximum to far better than 0.1 %. Each peak reports its frequency,
 * amplitude, phase and the half-power points f1 < f2 (|H| = peak/√2, found by
 * bisection on H itself), Q = f_peak/(f2 − f1) and ζ = (f2 − f1)/(2 f_peak).
 * With the direct method on a classically damped system the searches use the
 * modal sum (equal to rounding, O(n) per frequency); the tabulated H is direct.
 *
 * A model with a rigid-body (or unstable) mode has no static response: 0 Hz is
 * then left out of the grid.
 *
 * The caller owns a vb_frf and frees it with vb_frf_free.
 *
 * Validated in tests/test_frf.c: SDOF receptance, phase and half-power points
 * against closed forms; reciprocity H_ij = H_ji; modal = direct for classical
 * damping; transmissibility = 1 at r = √2 for every ζ; accelerance → 1/m; the
 * peak of a lightly damped SDOF on a coarse grid within 1e-6 of the true one.
 */
#ifndef VIBRA_FRF_H
#define VIBRA_FRF_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/model/system.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_frf_quantity {
    VB_FRF_RECEPTANCE,
    VB_FRF_MOBILITY,
    VB_FRF_ACCELERANCE,
    VB_FRF_TRANSMISSIBILITY,
    VB_FRF_RELATIVE_TRANSMISSIBILITY,
    VB_FRF_FORCE_TRANSMISSIBILITY
} vb_frf_quantity;

typedef enum vb_frf_method { VB_FRF_DIRECT, VB_FRF_MODAL } vb_frf_method;

typedef struct vb_frf_opts {
    vb_frf_quantity quantity; /* default receptance */
    vb_frf_method method;     /* default direct */
    double from_hz, to_hz;    /* grid range, 0 <= from_hz < to_hz; default 0 .. 2 × highest
                                 natural frequency when to_hz is 0 */
    size_t points;            /* grid points >= 2, default 1000 */
    int log_spacing;          /* 1: logarithmic grid (needs from_hz > 0); default 0 */
    int refine;               /* 1: refine resonances and find peaks (default 1) */
} vb_frf_opts;

vb_frf_opts vb_frf_opts_default(void);

typedef struct vb_frf_peak {
    double freq_hz, amplitude, phase_deg;
    int has_bandwidth; /* 1 if both half-power points lie in the range */
    double f1_hz, f2_hz, q, zeta;
} vb_frf_peak;

typedef struct vb_frf {
    size_t n; /* frequencies, ascending */
    double *freq_hz, *re, *im;
    vb_frf_quantity quantity;
    char unit[32]; /* unit of |H|, e.g. "m/N", "1" */
    size_t n_peaks;
    vb_frf_peak *peaks;
    int modal_exact; /* modal method: 1 if the damping was classical */
} vb_frf;

/* H at the n given frequencies (Hz, >= 0) into re, im. input and output are
 * model DOF indices (input is ignored for the base transmissibilities).
 * VB_EINVAL for a bad DOF or quantity (force transmissibility needs a
 * translational input), VB_ESINGULAR when Z(ω) is singular (an undamped
 * system exactly at resonance), VB_ENOMEM. */
int vb_frf_eval(const vb_system *sys, long input, long output, const vb_frf_opts *opts, size_t n,
                const double *freq_hz, double *re, double *im, vb_error *err);

/* The grid, refinement and peaks described above. opts may be NULL. VB_ERANGE
 * for a bad range (from_hz >= to_hz, from_hz < 0, log with from_hz = 0) or
 * points < 2. */
int vb_frf_solve(const vb_system *sys, long input, long output, const vb_frf_opts *opts,
                 vb_frf *frf, vb_error *err);
void vb_frf_free(vb_frf *frf);

/* "receptance", "mobility", ... as accepted by --quantity. */
const char *vb_frf_quantity_name(vb_frf_quantity q);
/* The quantity named s (as vb_frf_quantity_name gives it); VB_EINVAL otherwise. */
int vb_frf_quantity_parse(const char *s, vb_frf_quantity *q, vb_error *err);
/* "direct", "modal" as accepted by --method; parse gives VB_EINVAL otherwise. */
const char *vb_frf_method_name(vb_frf_method m);
int vb_frf_method_parse(const char *s, vb_frf_method *m, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
