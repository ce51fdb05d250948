/*
 * vibra/write/runup_write.h: order tracks and critical speeds of a run-up
 * (vibra/signal/runup.h) as CSV and JSON.
 *
 * CSV: '#' lines stating the record, the speed source, the resampling and
 * the scaling (amplitude peak in the signal's unit, phase lag behind the
 * tacho pulse in degrees, unwrapped), one '#' line per critical speed, then
 * the header rpm,order_<n>_amplitude,order_<n>_phase_deg,...,time_s and one
 * row per block in time order.
 * JSON: {file, channel, unit, fs_hz, speed_source, samples_per_rev,
 * block_revs, window, amplitude_scaling, phase_convention, rpm[], time_s[],
 * tracks: [{order, amplitude[], phase_deg[]}], critical_speeds: [{order,
 * rpm, amplitude, phase_deg, rpm_low, rpm_high, amplification_factor,
 * phase_change_deg}]}.
 * Both refuse non-finite numbers (VB_ERANGE, nothing printed); VB_EIO when
 * the stream fails. The caller owns everything passed in.
 */
#ifndef VIBRA_RUNUP_WRITE_H
#define VIBRA_RUNUP_WRITE_H

#include <stdio.h>

#include "vibra/signal/runup.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_runup_context {
    const char *file, *channel, *unit; /* the analysed record */
    double fs_hz;
    const char *speed_source;          /* one line: "tacho 'key' (1 pulse/rev, level 2.5)" */
    const vb_runup_critical *critical; /* on track critical_order (index), may be NULL */
    size_t n_critical, critical_order;
} vb_runup_context;

int vb_runup_write_csv(FILE *out, const vb_order_result *r, const vb_runup_context *c);
int vb_runup_write_json(FILE *out, const vb_order_result *r, const vb_runup_context *c);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
