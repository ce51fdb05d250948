/*
 * vibra/write/spectra_write.h: writing response spectra, ground-motion
 * measures, shock spectra and RSA results (design spectra are read by
 * vibra/io/spectrum_read.h).
 *
 * Writers write to a stream the caller owns (17 significant digits in CSV
 * and JSON) and return VB_EIO if the stream reports an error (VB_ERANGE,
 * having written nothing, when a value to print is not finite). Every output
 * names the record's file, its units in the file and states that values are
 * in SI units (accelerations m/s²); CSV carries that as one leading '#'
 * line, which vb_design_spectrum_read skips.
 *
 * rspec CSV: "damping,period_s,freq_hz,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2,
 *   t_sd_s,t_sv_s,t_sa_s", one row per damping and period; a quantity the
 *   spectrum was not asked for (NULL array, vb_rspec_opts.quantities) has no
 *   column, in CSV and JSON alike.
 * rspec JSON: {"record", "units_in_file", "n_samples", "dt_s", "spectra":
 *   [{"damping", "period_s": [...], "sd_m": [...], ...}]}.
 * RSA JSON: combined peaks at the top level ("base_shear_n",
 *   "floor_displacement_m": {dof: m}, "drift_m", "storey_shear_n": {spring: ...}),
 *   per-mode values in "modes": [...], and "mass_warning".
 */
#ifndef VIBRA_SPECTRA_WRITE_H
#define VIBRA_SPECTRA_WRITE_H

#include <stdio.h>

#include "vibra/base/error.h"
#include "vibra/spectra/gm.h"
#include "vibra/model/model.h"
#include "vibra/spectra/record.h"
#include "vibra/spectra/rsa.h"
#include "vibra/spectra/rspec.h"
#include "vibra/spectra/srs.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* What the outputs say about the input record. */
typedef struct vb_record_info {
    const char *source; /* file name */
    const vb_record *record;
} vb_record_info;

int vb_rspec_write_csv(FILE *out, const vb_record_info *in, const vb_rspec *rs);
int vb_rspec_write_json(FILE *out, const vb_record_info *in, const vb_rspec *rs);
int vb_gm_write_table(FILE *out, const vb_record_info *in, const vb_gm *g);
int vb_gm_write_json(FILE *out, const vb_record_info *in, const vb_gm *g);
/* The chosen peak kind in CSV ("freq_hz,<peak>_<quantity unit>"); JSON has all four. */
int vb_srs_write_csv(FILE *out, const vb_record_info *in, const vb_srs *s, vb_srs_peak peak);
int vb_srs_write_json(FILE *out, const vb_record_info *in, const vb_srs *s, vb_srs_peak peak);
int vb_rsa_write_table(FILE *out, const vb_model *model, const vb_rsa *r);
int vb_rsa_write_json(FILE *out, const vb_model *model, const vb_rsa *r);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
