/*
 * vibra/frf_io.h: FRF results as CSV or JSON.
 *
 * CSV: comment lines (quantity, DOFs, the unit of abs), then the header row
 * freq_hz,re,im,abs,phase_deg and one row per frequency, 17 significant
 * digits. Peaks CSV: peak,freq_hz,amplitude,phase_deg,f1_hz,f2_hz,q,zeta
 * (the last four empty when a half-power point lies outside the range).
 * JSON: {"quantity", "input", "output", "unit", "method", "freq_hz": [...],
 * "re": [...], "im": [...], "abs": [...], "phase_deg": [...], "peaks": [{...}]}.
 * Writers return VB_EIO if the stream reports an error, and VB_ERANGE, having
 * written nothing, when a value to print is not finite.
 */
#ifndef VIBRA_FRF_IO_H
#define VIBRA_FRF_IO_H

#include <stdio.h>

#include "vibra/response/frf.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What the writers name in their headers; input is NULL for base excitation. */
typedef struct vb_frf_labels {
    const char *input, *output, *method;
} vb_frf_labels;

int vb_frf_write_csv(FILE *out, const vb_frf *frf, const vb_frf_labels *labels);
int vb_frf_write_peaks_csv(FILE *out, const vb_frf *frf, const vb_frf_labels *labels);
int vb_frf_write_json(FILE *out, const vb_frf *frf, const vb_frf_labels *labels);

#ifdef __cplusplus
}
#endif
#endif
