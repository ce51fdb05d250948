/*
 * damping_impl.h: the damping model of a vb_model applied to its assembled
 * system (damping.c; used by assemble.c, not installed).
 */
#ifndef VIBRA_DAMPING_IMPL_H
#define VIBRA_DAMPING_IMPL_H

#include "vibra/base/error.h"
#include "vibra/model/system.h"

/* Add model->damping (Rayleigh or modal ratios) to sys->C, after
 * condensation; sets sys->has_damping and sys->damping_model_modal. VB_EMODEL
 * (located at the damping entry) for a modal list whose length is neither 1
 * nor sys->n; the eigen kernel's codes for the undamped modes. */
int vb_damping_apply(const vb_model *model, vb_system *sys, vb_error *err);

#endif
