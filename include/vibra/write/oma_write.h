/*
 * vibra/write/oma_write.h: operational modal analysis results
 * (vibra/ident/oma.h) as a table for people and as the identified-modes JSON
 * that `vibra correlate` reads (docs/oma.md, vibra/io/modes_json_io.h):
 *
 *   {"method", "band_hz": [lo, hi], "dofs": [channel names],
 *    "modes": [{"freq_hz", "zeta", "mpc", "mpd_deg",
 *               "shape": [{"dof", "re", "im"}]}],
 *    "stabilisation": {"orders": [{"order", "poles": [{"freq_hz", "zeta",
 *                      "status"}]}]}          (SSI-cov only),
 *    "auto_mac": [[...]]}                     (n_modes x n_modes)
 *
 * A quantity that does not exist is left out (a mode's zeta when FDD's
 * half-power band or EFDD's bell gave none). The band is the one analysed:
 * opts' band, its upper edge the Nyquist frequency when given as 0. Writers
 * write to a stream the caller owns and return VB_EIO if the stream reports
 * an error, VB_ERANGE, having written nothing, when a number to print is not
 * finite, and VB_ENOMEM (nothing written) when the auto-MAC finds no memory.
 */
#ifndef VIBRA_OMA_WRITE_H
#define VIBRA_OMA_WRITE_H

#include <stdio.h>

#include "vibra/ident/oma.h"
#include "vibra/signal/signal.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

int vb_oma_write_table(FILE *out, const vb_signal *sig, const vb_oma_opts *opts,
                       const vb_oma_result *res);
int vb_oma_write_json(FILE *out, const vb_signal *sig, const vb_oma_opts *opts,
                      const vb_oma_result *res);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
