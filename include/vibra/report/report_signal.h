/*
 * vibra/report/report_signal.h: the report sections of the signal analyses,
 * "Signal" (record facts, overall levels, ISO zone) and "Diagnosis" (running
 * speed, findings with their evidence, the line tables and the diagnosis
 * figure of vibra/plot/plot_signal.h). The sections belong to the report the
 * caller owns (vibra/report/report.h).
 */
#ifndef VIBRA_REPORT_SIGNAL_H
#define VIBRA_REPORT_SIGNAL_H

#include "vibra/base/error.h"
#include "vibra/report/report.h"
#include "vibra/signal/diagnose.h"
#include "vibra/signal/levels.h"
#include "vibra/signal/signal.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* What the "Signal" section states about a record. */
typedef struct vb_report_signal_info {
    const char *file, *channel, *unit;
    double fs_hz;
    vb_stats_result stats;
    int has_zone;
    double velocity_rms_mm_s; /* the overall velocity the zone rates */
    vb_iso_zone zone;
    int group;
    const char *foundation;
} vb_report_signal_info;

/* Sections "Signal" (record facts, overall levels, ISO zone) and, when d is
 * not NULL, "Diagnosis" (running speed, findings with their evidence, the
 * line tables and the diagnosis figure). */
int vb_report_signal(vb_report *rep, const vb_report_signal_info *info, const vb_diagnosis *d,
                     vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
