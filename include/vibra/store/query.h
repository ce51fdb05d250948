/*
 * vibra/store/query.h: read-only questions to a measurement store that the
 * trends and alarms (vibra/store/trend.h) do not answer, for the fleet report
 * (vibra/report/report_fleet.h): the machines and points of the store with
 * their first and latest measurement, a measurement's stored velocity
 * spectrum, the baseline spectrum of a point, and the findings of a point
 * with the date each first appeared.
 *
 * Baseline spectrum: the line-by-line median of the velocity spectra of the
 * point's first `count` measurements (the route's baseline count) that share
 * the first one's frequency grid (f0_hz, df_hz, n); a median, so one odd
 * record among them does not shift it.
 *
 * Findings: per fault name (vb_finding.fault) found at a point: the first and
 * latest time it was found, in how many measurements, whether the latest
 * measurement has it and, if so, since when it has been found without a
 * break (the first measurement of the latest unbroken run of measurements
 * holding it), with the latest finding's evidence.
 *
 * All queries bind their parameters; none writes. The caller frees results
 * with the matching _free function.
 *
 * Validated (tests/store/test_store_query.c) on stores filled row by row:
 * counts, first and latest per point, float32 spectra read back to the bit,
 * the baseline median against a median taken by hand, findings runs broken
 * and resumed.
 */
#ifndef VIBRA_STORE_QUERY_H
#define VIBRA_STORE_QUERY_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/store/store.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_QUERY_TEXT     64
#define VB_QUERY_EVIDENCE 256

typedef struct vb_store_point_info {
    long long point_id;
    char machine[VB_QUERY_TEXT], machine_type[VB_QUERY_TEXT];
    char point[VB_QUERY_TEXT], location[VB_QUERY_TEXT], direction[16];
    char bearing[VB_QUERY_TEXT]; /* "" when none */
    double rpm;                  /* the machine's; 0 when not given */
    int iso_group;               /* 0: none */
    char foundation[16];
    size_t n_measurements;
    long long first_id, latest_id; /* 0 when the point has no measurement */
    long long first_s, latest_s;   /* seconds since 1970 (vb_time_parse) */
    char latest_zone;              /* 'A'..'D' of the latest measurement; 0 none */
    double latest_shaft_hz;        /* of the latest measurement; 0 when none */
} vb_store_point_info;

/* The points of the store (machine: only that machine's; NULL: all), in the
 * order of the route (machine, then point). VB_EINVAL for a machine name not
 * in the store (naming the machines it has). */
int vb_store_points(vb_store *s, const char *machine, vb_store_point_info **out, size_t *n,
                    vb_error *err);
void vb_store_points_free(vb_store_point_info *p);

/* A velocity spectrum: amplitude[i] in mm/s RMS at f0_hz + i df_hz. */
typedef struct vb_store_spectrum {
    long long measurement_id; /* the measurement; for a baseline, the first of them */
    size_t n_used;            /* spectra in a baseline median (1 for one measurement) */
    double f0_hz, df_hz;
    size_t n;
    double *amplitude;
} vb_store_spectrum;

/* The stored spectrum of a measurement. VB_EINVAL when it has none. */
int vb_store_spectrum_get(vb_store *s, long long measurement_id, vb_store_spectrum *out,
                          vb_error *err);
/* The baseline spectrum of a point over its first count (>= 1) measurements.
 * VB_EINVAL when the point has no stored spectrum. */
int vb_store_baseline_spectrum(vb_store *s, long long point_id, size_t count,
                               vb_store_spectrum *out, vb_error *err);
void vb_store_spectrum_free(vb_store_spectrum *sp);

typedef struct vb_store_finding_info {
    char fault[VB_QUERY_TEXT];
    long long first_s, latest_s; /* first and latest measurement holding it */
    size_t n_measurements;       /* measurements holding it */
    int in_latest;               /* 1: the point's latest measurement holds it */
    long long since_s;           /* in_latest: start of its latest unbroken run */
    double freq_hz, amplitude;   /* of its latest finding */
    char unit[32];
    char evidence[VB_QUERY_EVIDENCE];
} vb_store_finding_info;

/* The findings of a point, those of the latest measurement first (by rank),
 * then the others by latest time, newest first. */
int vb_store_findings(vb_store *s, long long point_id, vb_store_finding_info **out, size_t *n,
                      vb_error *err);
void vb_store_findings_free(vb_store_finding_info *f);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
