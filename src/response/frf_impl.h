/*
 * frf_impl.h: the FRF evaluation plan, shared by frf.c and frf_grid.c (not installed).
 */
#ifndef VIBRA_FRF_IMPL_H
#define VIBRA_FRF_IMPL_H

#include <complex.h>
#include <lapacke.h>
#include <stddef.h>

#include "vibra/response/frf.h"

typedef struct vb_frf_plan {
    const vb_system *sys;
    vb_frf_quantity quantity;
    vb_frf_method method;
    double eta;        /* loss factor */
    double *u, *w, a0; /* H = a0 + g(ω) wᵀ Z⁻¹ u */
    size_t kd, ldab;   /* half bandwidth; leading dimension of Z */
    int banded;
    double complex *Z, *x; /* dense n×n or band (3kd+1)×n; solution */
    lapack_int *ipiv;
    double *lambda, *cr, *wphi, *phiu; /* modal: ω_r², φᵀCφ, wᵀφ, φᵀu */
    int modal_exact;
} vb_frf_plan;

/* Make the plan (workspaces, vectors, modes for the modal method). */
int vb_frf_plan_init(vb_frf_plan *p, const vb_system *sys, long input, long output,
                     const vb_frf_opts *opts, vb_error *err);
/* H at one frequency; VB_ESINGULAR or VB_ELAPACK on failure. No allocation. */
int vb_frf_plan_eval(vb_frf_plan *p, double freq_hz, double complex *h);
void vb_frf_plan_free(vb_frf_plan *p);

#endif
