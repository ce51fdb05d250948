/*
 * vibra/io/record_read.h: reading ground-motion records (accelerograms) from
 * files into a vb_record (vibra/spectra/record.h).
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
 * Units come from the name of the chosen column in vibra's style (acc_g,
 * acc_m_s2, acc_cm_s2, acc_gal: vb_column_unit), else from the header text
 * ("UNITS OF G", "(g)", "m/s^2", "m/s/s", "cm/s^2", "gal", ...), unless
 * opts.units overrides them; a file that states none and no override is an
 * error, and so is a column whose name states a unit that is not an
 * acceleration (x_disp_m, x_vel_m_s: VB_EINVAL naming the column). Errors name the file and the
 * line: VB_EIO (cannot read), VB_EPARSE (bad number, truncated data, missing NPTS/DT), VB_EINVAL
 * (units unknown, bad dt).
 *
 * The time step must lie in [VB_RECORD_DT_MIN_S, VB_RECORD_DT_MAX_S]; a value
 * that overflows when converted to m/s² is VB_ERANGE naming the sample. The
 * file is read as src/io/file_impl.h says ("-" is standard input; devices
 * are refused; at most 1 GiB).
 *
 * The caller owns the vb_record and frees it with vb_record_free
 * (vibra/spectra/record.h).
 * Validated (tests/io/test_record_read.c) on every record in ../shared/refdata of a
 * supported format against the point counts, time steps and peak values
 * stated in their SOURCES.md, and on malformed inputs.
 */
#ifndef VIBRA_RECORD_READ_H
#define VIBRA_RECORD_READ_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/spectra/record.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* The time steps a record may have, s. */
#define VB_RECORD_DT_MIN_S 1e-6
#define VB_RECORD_DT_MAX_S 1.0

typedef struct vb_record_opts {
    vb_record_format format; /* default VB_RECORD_AUTO */
    vb_accel_units units;    /* default VB_UNITS_AUTO; otherwise overrides the file */
    double dt_s;             /* time step for one-column text without one; 0 = none */
    size_t column;           /* text: 1-based value column after the time; default 1 */
    const char *column_name; /* text: the value column by its header name; NULL = by
                                number; default NULL */
} vb_record_opts;

vb_record_opts vb_record_opts_default(void);

/* Read path into rec. opts may be NULL for the defaults. */
int vb_record_read(const char *path, const vb_record_opts *opts, vb_record *rec, vb_error *err);

/* The same from len bytes of text in memory; name is used in messages. */
int vb_record_parse(const char *text, size_t len, const char *name, const vb_record_opts *opts,
                    vb_record *rec, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
