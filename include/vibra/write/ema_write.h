/*
 * vibra/write/ema_write.h: writing an experimental modal analysis
 * (vibra/ident/ema.h) as a table, a stabilisation listing or JSON.
 *
 * Table: mode, f (Hz), zeta (%), MPC, MPD (deg), then the fit summary (mean
 * and worst relative fit error over the FRFs, and the worst FRF).
 * Stabilisation listing: per model order, its poles with one letter of
 * status each (o new, f frequency, d frequency and damping, v frequency and
 * vector, + stable), the letters of vibra/plot/plot_stab.h's legend.
 * JSON (the shape `vibra oma` and `vibra correlate` share):
 *   {"method", "band_hz": [lo, hi], "dofs": [...],
 *    "modes": [{"freq_hz", "zeta", "mpc", "mpd_deg",
 *               "shape": [{"dof", "re", "im"}]}],
 *    "stabilisation": {"orders": [{"order", "poles": [{"freq_hz", "zeta", "status"}]}]}
 *                     (parametric methods only),
 *    "auto_mac": [[...]], "fit_error": [{"dof", "ref", "rel_error"}]}
 * Writers write to a stream the caller owns: VB_EIO on a stream error,
 * VB_ERANGE (nothing written) when a value is not finite.
 */
#ifndef VIBRA_EMA_WRITE_H
#define VIBRA_EMA_WRITE_H

#include <stdio.h>

#include "vibra/ident/ema.h"
#include "vibra/ident/frfset.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

int vb_ema_write_table(FILE *out, const vb_frfset *set, const vb_ema_result *res);
int vb_ema_write_stab(FILE *out, const vb_ema_result *res);
int vb_ema_write_json(FILE *out, const vb_frfset *set, const vb_ema_result *res);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
