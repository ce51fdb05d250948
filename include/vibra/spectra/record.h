/*
 * vibra/spectra/record.h: a ground-motion record (accelerogram) in memory.
 *
 * A vb_record is one acceleration component sampled at a uniform time step,
 * in m/s² (g = 9.80665 m/s², 1 gal = 0.01 m/s²), with the units and format it
 * had in its file. The spectra read records; vibra/io/record_read.h fills one
 * from a file. The caller owns the vb_record and frees it with vb_record_free.
 */
#ifndef VIBRA_RECORD_H
#define VIBRA_RECORD_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Standard gravity, m/s², used for records in g. */
#define VB_G_STANDARD 9.80665

typedef enum vb_accel_units {
    VB_UNITS_AUTO = 0, /* from the file's header */
    VB_UNITS_G,        /* standard gravity */
    VB_UNITS_M_S2,     /* m/s² */
    VB_UNITS_GAL       /* cm/s² */
} vb_accel_units;

typedef enum vb_record_format {
    VB_RECORD_AUTO = 0,
    VB_RECORD_AT2,
    VB_RECORD_ESM,
    VB_RECORD_SMC,
    VB_RECORD_TEXT
} vb_record_format;

#define VB_RECORD_TITLE_MAX 256

typedef struct vb_record {
    size_t n;                        /* number of samples, >= 2 */
    double dt_s;                     /* time step, s, > 0 */
    double *accel_m_s2;              /* n samples, m/s² */
    vb_accel_units file_units;       /* units the values had in the file (or as overridden) */
    vb_record_format format;         /* format that was read */
    char title[VB_RECORD_TITLE_MAX]; /* first header line, "" if none */
} vb_record;

/* Free rec->accel_m_s2 and zero the count; rec itself is the caller's. */
void vb_record_free(vb_record *rec);

/* m/s² per unit: 9.80665, 1, 0.01 (0 for VB_UNITS_AUTO). */
double vb_units_to_m_s2(vb_accel_units units);
/* "g", "m/s2", "gal", "auto". */
const char *vb_units_name(vb_accel_units units);
/* Parse "g", "m/s2" (or "m/s^2"), "gal" (or "cm/s2"); VB_EINVAL otherwise. */
int vb_units_parse(const char *s, vb_accel_units *units, vb_error *err);
/* "AT2", "ESM", "SMC", "text". */
const char *vb_record_format_name(vb_record_format format);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
