/*
 * vibra/response/sdof.h: every textbook quantity of a single-degree-of-freedom oscillator.
 *
 * m x'' + c x' + k x = F(t). vb_sdof_solve takes m, k and either c or ζ, and
 * optionally initial conditions (x0, v0) and a harmonic force F0 sin(Ωt) at
 * freq_hz, and fills a vb_sdof_result with the closed forms below (SI units,
 * ω in rad/s, f in Hz). A quantity that does not exist for the given damping
 * (ωd for ζ ≥ 1, the displacement resonance for ζ ≥ 1/√2, ...) is NaN and the
 * matching has_* flag says so; infinite ones (Q of an undamped system, the
 * amplitude of undamped resonance) are +inf. Writers print NaN as "none"/null.
 *
 *   ωn = √(k/m), c_c = 2√(km), ζ = c/c_c, ωd = ωn√(1−ζ²)
 *   δ = 2πζ/√(1−ζ²)
 *   Q and half-power bandwidth of the velocity response (mobility) |V| ∝ r/D: its
 *     peak is at ωn for every ζ and its half-power points r = √(1+ζ²) ∓ ζ are
 *     exactly Δω = 2ζωn apart, so Q = ωn/Δω = 1/(2ζ) exactly. The displacement
 *     response's half-power points ω² = ωn²(1 − 2ζ² ∓ 2ζ√(1−ζ²)) give
 *     Δω_x ≈ 2ζωn only for small ζ; both exist for ζ < sin(π/8) = 0.3827 (NaN above).
 *   static deflection mg/k; resonances ωn√(1−2ζ²) (x), ωn (v), ωn/√(1−2ζ²) (a)
 *   free response from x0, v0:
 *     ζ < 1  x = A e^{−ζωn t} sin(ωd t + φ),
 *            A = √(x0² + ((v0 + ζωn x0)/ωd)²), φ = atan2(x0 ωd, v0 + ζωn x0)
 *     ζ = 1  x = (C1 + C2 t) e^{−ωn t}, C1 = x0, C2 = v0 + ωn x0
 *     ζ > 1  x = C1 e^{s1 t} + C2 e^{s2 t}, s1,2 = −ωn(ζ ∓ √(ζ²−1)),
 *            C1 = (v0 − s2 x0)/(s1 − s2), C2 = (s1 x0 − v0)/(s1 − s2)
 *   forced, r = Ω/ωn, D = √((1−r²)² + (2ζr)²): X = (F0/k)/D, lag θ = atan2(2ζr, 1−r²),
 *     undefined (NaN) at undamped resonance, where X is infinite (θ → π/2 as ζ → 0
 *     there, but jumps from 0 to π across r = 1 at ζ = 0);
 *     magnification 1/D, transmissibility T = √(1+(2ζr)²)/D (force to ground and
 *     base-excitation displacement), unbalance m X/(m e) = r²/D,
 *     base-excitation relative motion Z/Y = r²/D.
 *   energy dissipated per cycle of the steady state E = π c Ω X² (viscous; see below
 *     for friction and hysteresis).
 *   Equivalent viscous damping (the damper that dissipates the same energy per cycle
 *     at amplitude X and frequency Ω): Coulomb friction of force F_f,
 *     c_eq = 4F_f/(π Ω X) (E = 4 F_f X); hysteretic damping of loss factor η,
 *     c_eq = ηk/Ω (E = π η k X²). When friction or a loss factor is given, the steady
 *     state uses c + c_eq: with friction X solves F0² = X²(k−mΩ²)² + (cΩX + 4F_f/π)²
 *     (Den Hartog's equivalent linearisation, J. P. Den Hartog, Trans. ASME 53,
 *     1931), which has a solution only for F0 > 4F_f/π (else the mass sticks: NaN).
 *
 * Reference: S. S. Rao, Mechanical Vibrations, 6th ed., ch. 2-3.
 * Validated in tests/test_sdof.c against the formulas, evaluated independently,
 * for undamped, under-, critically and over-damped cases and ζ ≥ 1/√2; (issue 9)
 * half-power points against |V| and |X| evaluated by complex arithmetic, the
 * critically and overdamped free responses against the hyperbolic closed form
 * and their initial conditions, the energy per cycle against ∮ c v dx by
 * quadrature, and the equivalent dampings against their energy balance.
 */
#ifndef VIBRA_SDOF_H
#define VIBRA_SDOF_H

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_STANDARD_GRAVITY 9.80665 /* m/s², for the static deflection */

typedef struct vb_sdof_params {
    double m_kg;    /* mass, finite > 0 */
    double k_n_m;   /* stiffness, finite > 0 */
    int zeta_given; /* 1: use zeta; 0: use c_ns_m */
    double c_ns_m;  /* viscous damping, >= 0 (default 0) */
    double zeta;    /* damping ratio, >= 0 */
    int ic_given;   /* 1: compute the free response of x0, v0 */
    double x0_m, v0_m_s;
    int force_given;    /* 1: harmonic force F0 sin(2π freq_hz t) */
    double F0_n;        /* force amplitude, N, finite */
    double freq_hz;     /* forcing frequency, finite >= 0 */
    double me_kg_m;     /* rotating unbalance m·e (kg·m) at freq_hz; 0: not given */
    double friction_n;  /* Coulomb friction force F_f >= 0, N; 0: none */
    double loss_factor; /* hysteretic loss factor η >= 0; 0: none */
    double Y_m;         /* base displacement amplitude (m) at freq_hz; 0: not given */
    double g_m_s2;      /* gravity for the static deflection (default VB_STANDARD_GRAVITY) */
} vb_sdof_params;

/* m = 1, k = 1, no damping, nothing else given, standard gravity. */
vb_sdof_params vb_sdof_params_default(void);

typedef enum vb_damping_class {
    VB_UNDAMPED,          /* ζ = 0 */
    VB_UNDERDAMPED,       /* 0 < ζ < 1 */
    VB_CRITICALLY_DAMPED, /* ζ = 1 */
    VB_OVERDAMPED         /* ζ > 1 */
} vb_damping_class;

typedef struct vb_sdof_result {
    double m_kg, k_n_m, c_ns_m, zeta;
    double friction_n, loss_factor; /* as given (0: none) */
    vb_damping_class damping_class;
    double omega_n_rad_s, f_n_hz, period_s;
    double c_critical_ns_m;
    double omega_d_rad_s, f_d_hz, period_d_s; /* NaN for ζ >= 1 */
    double log_decrement;                     /* NaN for ζ >= 1 */
    double q_factor;                          /* velocity response, 1/(2ζ); +inf for ζ = 0 */
    double half_power_bandwidth_rad_s, half_power_bandwidth_hz;     /* velocity: 2ζωn exactly */
    double half_power_bandwidth_x_rad_s, half_power_bandwidth_x_hz; /* displacement response;
                                                                       NaN for ζ >= sin(π/8) */
    double static_deflection_m;
    /* resonance frequencies (peak of |X|, |V|, |A| under harmonic force) */
    double omega_res_displacement_rad_s; /* NaN for ζ >= 1/√2 */
    double omega_res_velocity_rad_s;     /* always ωn */
    double omega_res_acceleration_rad_s; /* NaN for ζ >= 1/√2 */
    int has_free; /* initial conditions given: the free response of the damping class */
    double free_amplitude_m, free_phase_rad; /* ζ < 1; NaN otherwise */
    double free_c1_m;                        /* ζ >= 1: C1 (m) */
    double free_c2_m, free_c2_m_s;           /* ζ > 1: C2 (m); ζ = 1: C2 (m/s) */
    double free_s1_1_s, free_s2_1_s;         /* ζ >= 1: exponents (1/s); s2 NaN at ζ = 1 */
    int has_forced;
    double freq_ratio;             /* r = Ω/ωn */
    double steady_amplitude_m;     /* X; +inf at undamped resonance */
    double phase_lag_rad;          /* θ in [0, π]; NaN at undamped resonance (undefined) */
    double magnification_factor;   /* X k / F0 = 1/D */
    double force_transmissibility; /* |F_T|/F0 */
    double transmitted_force_n;    /* F0 · T */
    double unbalance_ratio;        /* m X/(m e) = r²/D */
    double unbalance_amplitude_m;  /* (me/m) r²/D; NaN when me not given */
    double base_transmissibility;  /* X/Y absolute */
    double base_relative_ratio;    /* Z/Y relative = r²/D */
    double base_amplitude_m;       /* Y·T; NaN when Y not given */
    double energy_per_cycle_j;     /* π (c + c_eq) Ω X², all dissipation per cycle */
    double c_eq_friction_ns_m;     /* 4F_f/(π Ω X); NaN when no friction is given */
    double c_eq_hysteretic_ns_m;   /* η k/Ω; NaN when no loss factor is given */
} vb_sdof_result;

/* Displacement and velocity of the free response at t (s) for the result of
 * vb_sdof_solve with initial conditions (has_free), from the closed form of its
 * damping class; NaN without has_free. */
void vb_sdof_free_eval(const vb_sdof_result *r, double t_s, double *x_m, double *v_m_s);

/* Fill res from p. VB_EINVAL (naming the parameter) for m or k not > 0, c, ζ,
 * friction or loss factor < 0, non-finite values, freq_hz < 0. */
int vb_sdof_solve(const vb_sdof_params *p, vb_sdof_result *res, vb_error *err);

/* "undamped", "underdamped", "critically damped", "overdamped". */
const char *vb_damping_class_name(vb_damping_class c);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
