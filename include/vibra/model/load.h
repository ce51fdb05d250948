/*
 * vibra/model/load.h: excitations and initial conditions of a lumped model.
 *
 * A vb_loads is a set of forces on DOFs, ground accelerations and initial
 * conditions, kept apart from vb_model so the model stays a pure structural
 * description (the same model file carries both; vb_loads_read_yaml in
 * vibra/load_io.h reads the `loads:` and `initial:` sections). Each load is a
 * function of time; loads on one DOF add up.
 *
 *   harmonic   F = amplitude · sin(2π freq_hz t + phase_rad)
 *   step       F = amplitude for t >= t0_s, else 0
 *   ramp       F = rate · (t − t0_s) for t0 <= t <= t1, rate · (t1 − t0) after
 *   impulse    ∫F dt = magnitude (N·s) at t0_s: a velocity jump, not a force
 *              (vb_loads_eval leaves it out; integrators apply it)
 *   pulse      half-sine amplitude·sin(π τ/duration), rectangular amplitude,
 *              triangular amplitude·(1 − |2τ/duration − 1|), τ = t − t0 in [0, duration]
 *   table      samples (t_s, force_N), linear between samples, 0 outside them
 *   unbalance  F = me · ω² · sin(ω t + phase_rad), ω = 2π speed_rpm/60
 *   ground     ground acceleration a_g(t) (table, times scale): in relative
 *              coordinates the effective force is −M r a_g(t) on the retained DOFs
 *              (r: influence vector, 1 on translational DOFs)
 *
 * Forces are given at model DOFs (massless ones too); vb_loads_eval maps them
 * to the retained DOFs of a vb_system by Tᵀ (exact for Guyan condensation).
 * Limitation: the displacement recovered at a massless DOF (T x) leaves out
 * the static deflection K_mm⁻¹ f_m of loads applied to massless DOFs
 * themselves; the response of the DOFs with mass is exact.
 * The caller owns a vb_loads and frees it with vb_loads_free, which frees the
 * table samples too.
 *
 * Validated in tests/test_load.c: each shape at chosen times against its
 * formula, tables at and between samples, ground force = −M r a_g, corners and
 * one-sided limits of every kind (issue 9).
 */
#ifndef VIBRA_LOAD_H
#define VIBRA_LOAD_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/model/system.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_load_kind {
    VB_LOAD_HARMONIC,
    VB_LOAD_STEP,
    VB_LOAD_RAMP,
    VB_LOAD_IMPULSE,
    VB_LOAD_PULSE,
    VB_LOAD_TABLE,
    VB_LOAD_UNBALANCE,
    VB_LOAD_GROUND /* ground acceleration through the influence vector */
} vb_load_kind;

typedef enum vb_pulse_shape {
    VB_PULSE_HALF_SINE,
    VB_PULSE_RECTANGULAR,
    VB_PULSE_TRIANGULAR
} vb_pulse_shape;

typedef struct vb_load {
    vb_load_kind kind;
    long dof;          /* model DOF index; -1 for VB_LOAD_GROUND */
    double amplitude;  /* N (N·m on a rotation); impulse: N·s; unbalance: me ω² */
    double freq_hz;    /* harmonic and unbalance: Hz */
    double phase_rad;  /* harmonic and unbalance */
    double t0_s, t1_s; /* start (all but harmonic/table/unbalance); ramp end */
    double rate;       /* ramp: N/s */
    double duration_s; /* pulse */
    vb_pulse_shape shape;
    size_t n_samples; /* table and ground: samples, times strictly increasing */
    double *t_s;      /* owned by the vb_loads */
    double *value;    /* N (table) or m/s² (ground, scale applied) */
    long line;        /* line in the model file, 0 if none */
} vb_load;

typedef struct vb_initial {
    long dof;    /* model DOF index (must carry mass) */
    double x, v; /* m and m/s (rad, rad/s on a rotation) */
    long line;
} vb_initial;

typedef struct vb_loads {
    size_t n;
    vb_load *load;
    size_t n_initial;
    vb_initial *initial;
    size_t cap, cap_initial;
} vb_loads;

void vb_loads_init(vb_loads *loads);
void vb_loads_free(vb_loads *loads);

/* Append a copy of load (table samples are copied too). Checks the parameters:
 * finite, duration > 0, t1 > t0 for a ramp, table times strictly increasing
 * and at least one sample; VB_EINVAL naming the field otherwise. */
int vb_loads_add(vb_loads *loads, const vb_load *load, vb_error *err);
int vb_loads_add_initial(vb_loads *loads, const vb_initial *ic, vb_error *err);

/* Value of one load at time t (impulse: 0; ground: a_g(t) in m/s²). */
double vb_load_eval(const vb_load *load, double t_s);

/* Force vector at time t on the n retained DOFs of sys: f = Tᵀ f_model − M r a_g.
 * f has sys->n entries; work has sys->n_full entries. */
void vb_loads_eval(const vb_loads *loads, const vb_system *sys, double t_s, double *f,
                   double *work);

/* Corners: the times where a load's formula changes, so that it is smooth
 * (analytic) between them: step and impulse t0; ramp t0 and t1; pulse start and
 * end, and the apex of a triangle; every table sample. Harmonic and unbalance
 * loads have none. Integrators split their steps there (vibra/transient.h).
 * vb_load_next_corner returns the earliest corner in (t_a, t_b), or t_b if none;
 * vb_loads_next_corner the earliest over all loads. */
double vb_load_next_corner(const vb_load *load, double t_a, double t_b);
double vb_loads_next_corner(const vb_loads *loads, double t_a, double t_b);

/* The formula of the smooth piece (between two corners) that holds t_piece,
 * evaluated at t: at a corner, the one-sided limit from the side of t_piece
 * (e.g. a step at t0 gives 0 at t0 for t_piece < t0, its amplitude for
 * t_piece > t0). t_piece must not be a corner itself; t is normally in the piece
 * or at its ends. vb_loads_eval_piece maps like vb_loads_eval. */
double vb_load_eval_piece(const vb_load *load, double t_s, double t_piece);
void vb_loads_eval_piece(const vb_loads *loads, const vb_system *sys, double t_s, double t_piece,
                         double *f, double *work);

/* Impulses as momentum p = Tᵀ Σ magnitude e_dof for those with t0 in [t_a, t_b)
 * (p has sys->n entries, overwritten; work n_full). Returns how many there were. */
size_t vb_loads_impulses(const vb_loads *loads, const vb_system *sys, double t_a, double t_b,
                         double *p, double *work);

/* Initial displacement and velocity at the retained DOFs (x0, v0: sys->n each).
 * VB_EMODEL, located at the entry's line, for a DOF without mass. */
int vb_loads_initial_state(const vb_loads *loads, const vb_system *sys, double *x0, double *v0,
                           vb_error *err);

/* Name of a load kind as written in the model file ("harmonic", "ground_acceleration", ...). */
const char *vb_load_kind_name(vb_load_kind kind);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
