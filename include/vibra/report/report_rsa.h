/*
 * vibra/report/report_rsa.h: the report's response-spectrum section (needs PLplot,
 * like vibra/report.h).
 *
 * vb_report_rsa runs vb_rsa_solve (vibra/rsa.h) on the model under the design
 * spectrum sp with opts (NULL: vb_rsa_opts_default()) and adds the section
 * "Response-spectrum analysis": facts (spectrum source, damping, combination
 * rule, modes included, mass participation reached, base shear in N), a
 * warning paragraph when the modes carry less than opts->mass_target_pct of
 * the mass, the per-mode table (period s, Γ, effective mass kg and cumulative
 * %, PSA m/s², SD m, modal base shear N), the combined peak displacement of
 * every DOF (m), the combined drift (m) and storey shear (N) of every spring,
 * and a figure of PSA (m/s²) against period (s) with the first six modal
 * periods marked "T1 = ... s" (log period axis when every period is > 0).
 * source names the spectrum in the text (may be NULL). Errors are those of
 * vb_rsa_solve (VB_ERANGE: a mode outside the spectrum) and of the report.
 */
#ifndef VIBRA_REPORT_RSA_H
#define VIBRA_REPORT_RSA_H

#include "vibra/base/error.h"
#include "vibra/modal/modal.h"
#include "vibra/model/system.h"
#include "vibra/report/report.h"
#include "vibra/spectra/rsa.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

int vb_report_rsa(vb_report *rep, const vb_model *model, const vb_system *sys,
                  const vb_modes *modes, const vb_design_spectrum *sp, const char *source,
                  const vb_rsa_opts *opts, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
