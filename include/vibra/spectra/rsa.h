/*
 * vibra/spectra/rsa.h: modal response-spectrum analysis (RSA) of a lumped model.
 *
 * Given the modes of an assembled model and a pseudo-acceleration spectrum
 * PSA(T) for ground motion along every translational DOF, each mode j
 * (period T_j, participation Γ_j, mass-normalised shape φ_j) has the peak
 * modal responses
 *     displacement  u_j = Γ_j φ_j SD_j,  SD_j = PSA(T_j) / ω_j²   (m)
 *     spring j's deformation (inter-storey drift) u_a - u_b, its force
 *     (storey shear) k (u_a - u_b), and base shear V_j = m_eff,j PSA(T_j),
 * and each response r is combined over the included modes by
 *     SRSS  sqrt(Σ r_j²)
 *     CQC   sqrt(Σ_i Σ_j ρ_ij r_i r_j), Der Kiureghian (1981):
 *           ρ_ij = 8 sqrt(ζ_i ζ_j)(ζ_i + β ζ_j) β^1.5 /
 *                  ((1-β²)² + 4 ζ_i ζ_j β (1+β²) + 4 (ζ_i² + ζ_j²) β²),  β = ω_j/ω_i
 *     ABS   Σ |r_j|   (an upper bound of both).
 * PSA(T) is interpolated linearly in T between the spectrum's points; a mode
 * outside the spectrum's period range is an error (VB_ERANGE), as is a rigid
 * or unstable mode (VB_EMODEL). When the included modes carry less than 90 %
 * of the total mass, mass_warning is set (the library does not print).
 *
 * The caller owns the vb_rsa and frees it with vb_rsa_free.
 *
 * Validated (tests/test_rsa.c): SDOF base shear m·PSA and displacement
 * PSA/ω²; a two-storey closed form; effective masses summing to the total
 * mass; CQC equal to SRSS for well-separated modes and ABS bounding both;
 * ground-spring forces of each mode summing to its base shear.
 */
#ifndef VIBRA_RSA_H
#define VIBRA_RSA_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/modal/modal.h"
#include "vibra/model/system.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_rsa_combine { VB_RSA_SRSS = 0, VB_RSA_CQC, VB_RSA_ABS } vb_rsa_combine;

/* A pseudo-acceleration spectrum: n >= 2 strictly ascending periods. The
 * arrays are the caller's. */
typedef struct vb_design_spectrum {
    size_t n;
    const double *period_s;
    const double *psa_m_s2;
} vb_design_spectrum;

typedef struct vb_rsa_opts {
    vb_rsa_combine combine; /* default VB_RSA_CQC */
    double zeta;            /* damping ratio of every mode for CQC, default 0.05 */
    size_t n_modes;         /* modes to include (lowest first); 0 = all; default 0 */
    double mass_target_pct; /* warning threshold, default 90 */
} vb_rsa_opts;

vb_rsa_opts vb_rsa_opts_default(void);

typedef struct vb_rsa {
    size_t n_modes;   /* included */
    size_t n_dofs;    /* model DOFs (massless ones too) */
    size_t n_springs; /* spring elements of the model */
    vb_rsa_combine combine;
    /* per mode, n_modes each */
    double *period_s, *participation, *effective_mass_kg, *cumulative_mass_pct;
    double *psa_m_s2, *sd_m, *modal_base_shear_n;
    double *modal_disp_m;  /* n_dofs × n_modes, column-major: mode j in column j */
    double *modal_drift_m; /* n_springs × n_modes */
    double *modal_force_n; /* n_springs × n_modes */
    /* combined peaks */
    double *floor_displacement_m; /* n_dofs */
    double *drift_m;              /* n_springs: deformation u_a - u_b */
    double *storey_shear_n;       /* n_springs: spring force */
    double base_shear_n;
    size_t *spring; /* n_springs: element index in the model */
    double total_mass_kg;
    double mass_pct_included;
    int mass_warning; /* 1 if mass_pct_included < mass_target_pct */
} vb_rsa;

/* RSA of model (assembled into sys, modes from vb_modal_solve) under
 * spectrum sp. */
int vb_rsa_solve(const vb_model *model, const vb_system *sys, const vb_modes *modes,
                 const vb_design_spectrum *sp, const vb_rsa_opts *opts, vb_rsa *out, vb_error *err);
void vb_rsa_free(vb_rsa *rsa);

/* Der Kiureghian's CQC correlation coefficient of two modes (ρ = 1 for equal
 * frequencies; 0 when both dampings are 0 and the frequencies differ). */
double vb_rsa_cqc_rho(double omega_i, double omega_j, double zeta_i, double zeta_j);

/* Combine n modal values r by the rule (omega and zeta only for CQC). */
double vb_rsa_combine_values(vb_rsa_combine rule, size_t n, const double *r, size_t stride,
                             const double *omega, double zeta);

/* PSA at period T by linear interpolation; VB_ERANGE outside the spectrum. */
int vb_design_spectrum_eval(const vb_design_spectrum *sp, double period_s, double *psa_m_s2,
                            vb_error *err);

/* Name of spring element e of model: its label, else "a-b" (DOF names or
 * "ground"), "a-b#2", "a-b#3" for further unlabelled springs between the same
 * DOFs, so names stay unique. Returns the label or buf (n bytes). */
const char *vb_rsa_spring_name(const vb_model *model, size_t e, char *buf, size_t n);

/* "srss", "cqc", "abs"; parse: VB_EINVAL for others. */
const char *vb_rsa_combine_name(vb_rsa_combine rule);
int vb_rsa_combine_parse(const char *s, vb_rsa_combine *rule, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
