/*
 * transient_impl.h: the integrator table and the problem it steps (not installed).
 *
 * Each integrator is a const vb_integrator: init makes its state (factorised
 * matrices, workspaces) once; step advances (x, v, a) from t to t + h;
 * restart tells it the state was changed from outside (an impulse); free
 * releases the state. Steps allocate nothing.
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
    double h;                     /* fixed step, s */
    double *Minv, *MinvK, *MinvC; /* n×n */
    double *f, *fwork;            /* n force, n_full scratch for vb_loads_eval */
    double *tmp;                  /* n scratch */
} vb_tr_problem;

typedef struct vb_integrator {
    const char *name;
    int handles_impulses; /* 1: the method includes impulses itself (analytic) */
    int (*init)(void **state, const vb_tr_problem *pb, const double *x0, const double *v0,
                vb_error *err);
    int (*step)(void *state, vb_tr_problem *pb, double t, double *x, double *v, double *a,
                vb_error *err);
    void (*restart)(void *state, vb_tr_problem *pb, double t, const double *x, const double *v);
    void (*free)(void *state);
} vb_integrator;

extern const vb_integrator vb_integrator_exact, vb_integrator_newmark, vb_integrator_hht,
    vb_integrator_rk45, vb_integrator_analytic;

/* f(t) into pb->f. */
void vb_tr_force(vb_tr_problem *pb, double t);
/* a = M⁻¹ (f(t) − C v − K x). */
void vb_tr_accel(vb_tr_problem *pb, double t, const double *x, const double *v, double *a);
/* The same for a force f already evaluated (f may be pb->f). */
void vb_tr_accel_f(vb_tr_problem *pb, const double *f, const double *x, const double *v, double *a);
/* y = A x for n×n column-major A (y and x distinct). */
void vb_tr_matvec(size_t n, const double *A, const double *x, double *y);

#endif
