/*
 * system_impl.h: rows of the condensation T = [I; R] of a vb_system, for the
 * response modules (not installed).
 *
 * A model DOF is either retained (index i in sys->dof) or condensed (index k
 * in sys->massless, displacement R(k,:) · x). These helpers apply Tᵀ and
 * rows of T vector by vector without allocating, for use inside time steps;
 * T itself is applied by vb_system_expand (vibra/model.h).
 */
#ifndef VIBRA_SYSTEM_IMPL_H
#define VIBRA_SYSTEM_IMPL_H

#include <stddef.h>

#include "vibra/model/model.h"

/* Row d of T (n entries): the retained displacements' weights in model DOF d. */
void vb_system_t_row(const vb_system *sys, long d, double *row);

/* f (n) = Tᵀ g for g at every model DOF (n_full): forces onto the retained DOFs. */
void vb_system_t_apply_transpose(const vb_system *sys, const double *g, double *f);

/* (T r)_d: how model DOF d moves when the ground translates by 1 (1 for a
 * translational DOF, 0 for a rotation). */
double vb_system_influence(const vb_system *sys, long d);

/* Natural frequencies ω_r (rad/s) of the elastic undamped modes into omega
 * (sys->n entries, ascending; 0 for rigid and unstable modes). */
int vb_system_natural_omega(const vb_system *sys, double *omega, vb_error *err);

#endif
