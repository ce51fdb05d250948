/*
 * transient_impl.h: the integrator table and the problem it steps (not installed).
 *
 * Each integrator is a const vb_integrator: init makes its state (factorised
 * matrices, workspaces) once; step advances (x, v, a) from t to t + h, where h
 * is the output step pb->h or a piece of it: the driver splits a step at every
 * corner of the loads (vb_loads_next_corner) so that the loads are smooth over
 * each step it hands out, and sets pb->t_piece inside it so that vb_tr_force
 * takes one-sided values at the corners; restart tells it the state was changed
 * from outside (an impulse) or the force jumped (a corner); free releases the
 * state. Steps allocate nothing.
 */
#ifndef VIBRA_TRANSIENT_IMPL_H
#define VIBRA_TRANSIENT_IMPL_H

#include <stddef.h>

#include "vibra/response/transient.h"

typedef struct vb_tr_problem {
    const vb_system *sys;
    const vb_loads *loads;
    const vb_transient_opts *opts;
    size_t n;
    double h;                     /* fixed (output) step, s */
    double t_piece;               /* a time inside the smooth piece of the loads being stepped
                                     (between two corners); NAN: evaluate the loads at t */
    double t_break;               /* the next corner after the piece (or the duration): no
                                     method evaluates the loads beyond it */
    int at_corner;                /* 1: the step starts at a corner, forces cached from the
                                     previous step are stale */
    double *Minv, *MinvK, *MinvC; /* n×n */
    double *f, *fwork;            /* n force, n_full scratch for vb_loads_eval */
    double *tmp;                  /* n scratch */
} vb_tr_problem;

typedef struct vb_integrator {
    const char *name;
    int handles_loads; /* 1: the method includes impulses and corners itself (analytic) */
    int (*init)(void **state, const vb_tr_problem *pb, const double *x0, const double *v0,
                vb_error *err);
    int (*step)(void *state, vb_tr_problem *pb, double t, double h, double *x, double *v, double *a,
                vb_error *err);
    void (*restart)(void *state, vb_tr_problem *pb, double t, const double *x, const double *v);
    void (*free)(void *state);
} vb_integrator;

extern const vb_integrator vb_integrator_exact, vb_integrator_newmark, vb_integrator_hht,
    vb_integrator_rk45, vb_integrator_analytic;

/* f(t) into pb->f, on the piece through pb->t_piece. */
void vb_tr_force(vb_tr_problem *pb, double t);
/* a = M⁻¹ (f(t) − C v − K x). */
void vb_tr_accel(vb_tr_problem *pb, double t, const double *x, const double *v, double *a);
/* The same for a force f already evaluated (f may be pb->f). */
void vb_tr_accel_f(vb_tr_problem *pb, const double *f, const double *x, const double *v, double *a);
/* 1 if step lengths h1 and h2 differ only by the rounding of times within the
 * run (pieces are differences of such times), so one propagator serves both:
 * the state error that makes, |h1 − h2| |z'|, is below that of the times. */
int vb_tr_same_h(const vb_tr_problem *pb, double h1, double h2);
/* y = A x for n×n column-major A (y and x distinct). */
void vb_tr_matvec(size_t n, const double *A, const double *x, double *y);

#endif
