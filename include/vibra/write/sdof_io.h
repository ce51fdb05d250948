/*
 * vibra/sdof_io.h: the SDOF calculator's results as a table or JSON.
 *
 * JSON keys are the snake_case names of vb_sdof_result with their units
 * (omega_n_rad_s, f_n_hz, log_decrement, ...); a quantity that does not
 * exist is null, the table shows "none". Writers return VB_EIO if the stream
 * reports an error.
 */
#ifndef VIBRA_SDOF_IO_H
#define VIBRA_SDOF_IO_H

#include <stdio.h>

#include "vibra/response/sdof.h"

#ifdef __cplusplus
extern "C" {
#endif

int vb_sdof_write_table(FILE *out, const vb_sdof_result *r);
int vb_sdof_write_json(FILE *out, const vb_sdof_result *r);

#ifdef __cplusplus
}
#endif
#endif
