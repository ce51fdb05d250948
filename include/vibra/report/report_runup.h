/*
 * vibra/report/report_runup.h: the report section "Run-up" of a run-up or
 * coast-down (vibra/signal/runup.h): the record and speed facts, the
 * critical speeds with their amplification factors and phase changes, and
 * the figures of vibra/plot/plot_runup.h (order tracks, waterfall with order
 * lines, Bode and Nyquist plots of the critical-speed order). The section
 * belongs to the report the caller owns (vibra/report/report.h).
 */
#ifndef VIBRA_REPORT_RUNUP_H
#define VIBRA_REPORT_RUNUP_H

#include "vibra/base/error.h"
#include "vibra/report/report.h"
#include "vibra/signal/runup.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_report_runup_info {
    const char *file, *channel, *unit, *speed_source;
    double fs_hz;
    const vb_order_result *tracks;
    const vb_runup_critical *critical; /* on track critical_order, may be none */
    size_t n_critical, critical_order;
    const vb_spectrogram *waterfall; /* may be NULL: no waterfall figure */
    const double *frame_rpm;         /* waterfall->n_frames */
    double waterfall_f_max_hz;
} vb_report_runup_info;

/* VB_EINVAL (no tracks), VB_ENOMEM, or a figure's error. */
int vb_report_runup(vb_report *rep, const vb_report_runup_info *in, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
