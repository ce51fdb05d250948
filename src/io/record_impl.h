/*
 * record_impl.h: what the record readers share (not installed). Lines and
 * numbers come from text_lines_impl.h (length-bounded; a subnormal is a number). Each format's reader fills a vb_record
 * with the values as they are in the file; record_read.c converts units
 * afterwards.
 */
#ifndef VIBRA_RECORD_IMPL_H
#define VIBRA_RECORD_IMPL_H

#include <stddef.h>

#include "io/text_lines_impl.h"
#include "vibra/base/error.h"
#include "vibra/io/record_read.h"

/* Units named in a piece of header text, VB_UNITS_AUTO if none is found.
 * accel_context: the file says elsewhere that the series is an acceleration,
 * so a bare "cm/s" (SCEC BBP labels) is read as cm/s². */
vb_accel_units rec_units_hint(const char *s, size_t n, int accel_context);
/* Case-insensitive search of needle in s[0..n); pointer to the match or NULL. */
const char *rec_find(const char *s, size_t n, const char *needle);
/* Copy a trimmed line into the record's title. */
void rec_set_title(vb_record *rec, const char *s, size_t n);

/* Read `count` values (the last lines of a fixed-count format) from the line
 * after the current one into rec (n, accel_m_s2 as in the file, dt_s = dt);
 * blank lines and lines starting with '*' are skipped. VB_EPARSE for a bad
 * token, for fewer values than count at the end of the text (truncated) and
 * for numbers after the last value; nothing is kept then. */
int rec_read_values(rec_lines *L, size_t count, double dt, vb_record *rec);

/* Format readers. Each sets rec->n, dt_s, accel_m_s2 (values as in the
 * file), file_units (VB_UNITS_AUTO if the file does not say) and title. */
int rec_read_at2(rec_lines *L, const vb_record_opts *o, vb_record *rec);
int rec_read_esm(rec_lines *L, const vb_record_opts *o, vb_record *rec);
int rec_read_smc(rec_lines *L, const vb_record_opts *o, vb_record *rec);
int rec_read_text(rec_lines *L, const vb_record_opts *o, vb_record *rec);

#endif
