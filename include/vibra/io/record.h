/*
 * vibra/record.h: reading ground-motion records (accelerograms) from files.
 *
 * vb_record_read reads one acceleration component from a file and converts it
 * to m/s² (g = 9.80665 m/s², 1 gal = 0.01 m/s²). Formats (detected from the
 * content when opts.format is VB_RECORD_AUTO):
 *
 *   AT2   PEER NGA: 4 header lines, the 4th holding NPTS and DT, either as
 *         "NPTS=  4000, DT= .0100 SEC" (current and PEA layouts, in any order)
 *         or as "4000  .0100  NPTS, DT" (older layout); values follow, any
 *         number per line, until NPTS values are read. Header lines before the
 *         NPTS line may be any text (OpenSees' elCentro.at2 has six); a
 *         trailing "*** End Data ***" line is allowed.
 *   ESM   Engineering Strong Motion / ITACA ASCII: "KEY: value" header lines
 *         (SAMPLING_INTERVAL_S or "Time Increment (s)", NDATA or "Number of
 *         Data", UNITS or a "... in m/s/s" line), then the values.
 *   SMC   USGS SMC: 11 text lines, 48 integers (8 per line; the 16th is the
 *         number of comment lines, the 17th the number of samples), 50 reals
 *         (5 per line; the 2nd is the sampling rate, samples/s), the comment
 *         lines, then the values. SMC accelerations are in cm/s².
 *   TEXT  one- or two-(or more-)column text or CSV, separated by blanks,
 *         commas, semicolons or tabs; lines starting with '#' or '%' and
 *         leading non-numeric lines are a header, read for "dt=VALUE" and for
 *         units. With several columns the first is time (it must be uniform
 *         to 1 % of dt) and opts.column picks the value column. One column
 *         needs dt from the header, from a leading "NPTS DT" line (eqsig
 *         layout) or from opts.dt_s. The SCEC Broadband Platform's .bbp
 *         files are this layout ('#' header, time and three components);
 *         their acceleration files label the columns "cm/s", which is read
 *         as cm/s² when the header says the series is an acceleration.
 *
 * The time step must lie in [VB_RECORD_DT_MIN_S, VB_RECORD_DT_MAX_S]; a value
 * that overflows when converted to m/s² is VB_ERANGE naming the sample. The
 * file is read as src/io/file_impl.h says ("-" is standard input; devices
 * are refused; at most 1 GiB).
 *
 * Units come from the header text ("UNITS OF G", "(g)", "m/s^2", "m/s/s",
 * "cm/s^2", "gal", ...) unless opts.units overrides them; a file that states
 * none and no override is an error. Errors name the file and the line:
 * VB_EIO (cannot read), VB_EPARSE (bad number, truncated data, missing
 * NPTS/DT), VB_EINVAL (units unknown, bad dt).
 *
 * The caller owns the vb_record and frees it with vb_record_free.
 * Validated (tests/test_record.c) on every record in ../shared/refdata of a
 * supported format against the point counts, time steps and peak values
 * stated in their SOURCES.md, and on malformed inputs.
 */
#ifndef VIBRA_RECORD_H
#define VIBRA_RECORD_H

#include <stddef.h>

#include "vibra/base/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The time steps a record may have, s. */
#define VB_RECORD_DT_MIN_S 1e-6
#define VB_RECORD_DT_MAX_S 1.0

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

typedef struct vb_record_opts {
    vb_record_format format; /* default VB_RECORD_AUTO */
    vb_accel_units units;    /* default VB_UNITS_AUTO; otherwise overrides the file */
    double dt_s;             /* time step for one-column text without one; 0 = none */
    size_t column;           /* text: 1-based value column after the time; default 1 */
} vb_record_opts;

vb_record_opts vb_record_opts_default(void);

#define VB_RECORD_TITLE_MAX 256

typedef struct vb_record {
    size_t n;                        /* number of samples, >= 2 */
    double dt_s;                     /* time step, s, > 0 */
    double *accel_m_s2;              /* n samples, m/s² */
    vb_accel_units file_units;       /* units the values had in the file (or as overridden) */
    vb_record_format format;         /* format that was read */
    char title[VB_RECORD_TITLE_MAX]; /* first header line, "" if none */
} vb_record;

/* Read path into rec. opts may be NULL for the defaults. */
int vb_record_read(const char *path, const vb_record_opts *opts, vb_record *rec, vb_error *err);

/* The same from len bytes of text in memory; name is used in messages. */
int vb_record_parse(const char *text, size_t len, const char *name, const vb_record_opts *opts,
                    vb_record *rec, vb_error *err);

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
#endif
