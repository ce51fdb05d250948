/*
 * vibra/report/report_oma.h: the report section of an operational modal
 * analysis, "Operational modal analysis": the record and the method's
 * settings, the figure of vibra/plot/plot_oma.h (singular-value spectra with
 * the picked peaks, or the SSI stabilisation diagram), the mode table
 * (frequency, damping ratio, MPC, MPD and the shape per channel) and the
 * auto-MAC matrix. The section belongs to the report the caller owns
 * (vibra/report/report.h).
 */
#ifndef VIBRA_REPORT_OMA_H
#define VIBRA_REPORT_OMA_H

#include "vibra/base/error.h"
#include "vibra/ident/oma.h"
#include "vibra/report/report.h"
#include "vibra/signal/signal.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* sig is the record analysed (channel names, fs, length), opts the options
 * used. VB_ENOMEM; the figure's errors. */
int vb_report_oma(vb_report *rep, const vb_signal *sig, const vb_oma_opts *opts,
                  const vb_oma_result *res, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
