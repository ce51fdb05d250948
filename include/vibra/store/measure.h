/*
 * vibra/store/measure.h: the analysis of one route measurement: the quantities
 * a condition-monitoring store keeps and trends (docs/store.md, "Quantities").
 *
 * Quantities (a name, its unit; absent when it cannot be computed, e.g. no
 * bearing on the point, a band above the Nyquist frequency):
 *
 *   velocity_rms    mm/s   overall velocity RMS in the ISO 10816-3 band (10-1000 Hz,
 *                          2-1000 Hz below 600 rpm, top cut to Nyquist), computed as
 *                          `vibra levels` computes it (Welch PSD, nfft 8192 or the
 *                          largest power of two the record holds, integrated once)
 *   accel_rms       m/s^2  overall acceleration RMS (DC included, as `vibra levels`)
 *   accel_peak      m/s^2  max |a|
 *   crest           1      peak / RMS
 *   kurtosis        1      m4 / m2^2 (not excess: normal 3)
 *   order_1x, order_2x, order_3x
 *                   mm/s   velocity line amplitude (RMS) at 1x, 2x, 3x running speed
 *                          (vb_diagnose lines; 0 when searched and not found)
 *   gmf             m/s^2  gear-mesh line (machines with gear teeth)
 *   envelope_bpfo, envelope_bpfi, envelope_bsf, envelope_ftf
 *                   m/s^2  envelope-spectrum line amplitude at the bearing's defect
 *                          frequency (points with a bearing)
 *   accel_band_10_1000, accel_band_1000_5000, accel_band_5000_20000
 *                   m/s^2  acceleration RMS in the band from the same PSD
 *
 * Input conversion: a signal whose unit is a physical unit is taken as
 * physical and must be of the point's kind (acceleration: m/s^2, g;
 * velocity: m/s, mm/s), converted to SI; a signal in volts (V, mV) or without
 * a unit is divided by the point's sensitivity. Anything else (Pa, a velocity
 * on an acceleration point, ...) is VB_EINVAL naming both units.
 *
 * The caller frees a result with vb_measure_free. The library never prints.
 */
#ifndef VIBRA_STORE_MEASURE_H
#define VIBRA_STORE_MEASURE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/io/route.h"
#include "vibra/signal/diagnose.h"
#include "vibra/signal/signal.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_QUANTITY_MAX 40

typedef struct vb_quantity_value {
    char name[VB_QUANTITY_MAX];
    double value;
} vb_quantity_value;

typedef struct vb_measure {
    double fs_hz;
    size_t n_samples;
    double shaft_hz;    /* used for the orders (given, or estimated) */
    int shaft_estimated; /* 1: no speed given, estimated from the spectrum */
    vb_quantity_value *values; /* in the order of the list above */
    size_t n_values;
    char zone; /* ISO zone 'A'..'D' of velocity_rms, 0 when the machine has no iso_group */
    vb_finding *findings; /* strongest first, as vb_diagnose */
    size_t n_findings;
    vb_spectrum velocity; /* velocity spectrum, mm/s RMS per line (for reports) */
} vb_measure;

/* Analyse channel `channel` (0-based) of sig, measured at point p of machine m,
 * at rpm (> 0; 0: the machine's rpm, else from the machine's speed_channel in
 * sig (once-per-revolution pulses; VB_EINVAL when the channel is missing or
 * holds fewer than two pulses), else estimated from the spectrum). */
int vb_measure_analyze(const vb_signal *sig, size_t channel, const vb_route_machine *m,
                       const vb_route_point *p, double rpm, vb_measure *out, vb_error *err);
void vb_measure_free(vb_measure *mr);

/* The value of a quantity in a result; NULL when absent. */
const vb_quantity_value *vb_measure_find(const vb_measure *mr, const char *name);
/* The unit of a quantity name ("mm/s", "m/s^2", "1"), NULL for an unknown name. */
const char *vb_quantity_unit(const char *name);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
