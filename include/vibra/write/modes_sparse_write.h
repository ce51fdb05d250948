/*
 * vibra/write/modes_sparse_write.h: the modes of a large sparse model
 * (vibra/modal/modes_sparse.h) as a table, CSV or JSON.
 *
 * The layout follows the dense modes writers (vibra/write/modal_write.h) so a
 * reader of one reads the other: CSV columns mode, kind, omega_rad_s, freq_hz,
 * period_s, participation, effective_mass_kg, effective_mass_cumulative_pct,
 * shape_<dof>..., freq_rpm, then residual (the scaled residual ρ of the mode).
 * JSON: {"model", "total_mass_kg", "n_dofs", "dofs": [{"name", "kind",
 * "massless"}], "method": {"name", "sigma_rad2_s2", "lanczos_vectors",
 * "iterations", "operator_applications", "factor_bytes", "band_hz" (null for
 * the lowest modes), "sturm_count" (null for the lowest modes)},
 * "modes": [{"mode", "kind", "omega_rad_s", "freq_hz", "freq_rpm", "period_s",
 * "participation", "effective_mass_kg", "effective_mass_cumulative_pct",
 * "residual", "shape": {dof: value}}]}. The table leaves the shapes out above
 * VB_MODES_SPARSE_TABLE_SHAPES_MAX DOFs (CSV and JSON always carry them).
 * CSV and JSON carry 17 significant digits. Writers write to a stream the
 * caller owns and return VB_EIO when it reports an error, and VB_ERANGE,
 * having written nothing, when a value to print is not finite.
 */
#ifndef VIBRA_WRITE_MODES_SPARSE_WRITE_H
#define VIBRA_WRITE_MODES_SPARSE_WRITE_H

#include <stdio.h>

#include "vibra/modal/modes_sparse.h"
#include "vibra/model/model.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_MODES_SPARSE_TABLE_SHAPES_MAX 200

int vb_modes_sparse_write_table(FILE *out, const vb_model *model, const vb_modes_sparse *modes);
int vb_modes_sparse_write_csv(FILE *out, const vb_model *model, const vb_modes_sparse *modes);
int vb_modes_sparse_write_json(FILE *out, const vb_model *model, const vb_modes_sparse *modes);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
