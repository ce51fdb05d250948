/*
 * vibra/report/report_ema.h: the "Experimental modal analysis" section of
 * the HTML report: the FRF set and method, the stabilisation diagram (when
 * the method made one), the mode table (frequency, damping, MPC, MPD), the
 * auto-MAC matrix (figure and table), the mode shapes on the geometry (or
 * against the response index without one), the measured against the
 * synthesised FRF of the driving point (or the first FRF) and of the worst
 * fitted FRF, and the fit error per FRF.
 */
#ifndef VIBRA_REPORT_EMA_H
#define VIBRA_REPORT_EMA_H

#include "vibra/base/error.h"
#include "vibra/ident/ema.h"
#include "vibra/ident/frfset.h"
#include "vibra/io/geometry_io.h"
#include "vibra/plot/plot.h"
#include "vibra/report/report.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* geom may be NULL; stab_fig (the stabilisation diagram, vibra/plot/plot_stab.h)
 * may be NULL and is not taken over. */
int vb_report_ema(vb_report *rep, const vb_frfset *set, const vb_ema_result *res,
                  const vb_geometry *geom, const vb_figure *stab_fig, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
