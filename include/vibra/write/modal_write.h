/*
 * vibra/write/modal_write.h: writing modal results as a table, CSV or JSON.
 *
 * Tables are for people (rounded, aligned); CSV and JSON carry 17 significant
 * digits so every double round-trips. Shapes are the mass-normalised modes at
 * every model DOF, massless ones included. Writers write to a stream the
 * caller owns and return VB_EIO if the stream reports an error, and
 * VB_ERANGE, having written nothing, when a value to print is not finite.
 *
 * JSON layout: {"model", "total_mass_kg", "n_dofs", "dofs": [{"name","kind"}],
 * "modes": [{"mode", "kind", "omega_rad_s", "freq_hz", "period_s",
 * ["zeta", "damped_freq_hz", "damped_kind",] "participation",
 * "effective_mass_kg", "effective_mass_cumulative_pct", "shape": {dof: value}}]}.
 * period_s is null for rigid and unstable modes.
 */
#ifndef VIBRA_MODAL_WRITE_H
#define VIBRA_MODAL_WRITE_H

#include <stdio.h>

#include "vibra/modal/modal.h"
#include "vibra/model/model.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

int vb_modes_write_table(FILE *out, const vb_model *model, const vb_modes *modes);
int vb_modes_write_csv(FILE *out, const vb_model *model, const vb_modes *modes);
int vb_modes_write_json(FILE *out, const vb_model *model, const vb_modes *modes);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
