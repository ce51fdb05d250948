/*
 * record_impl.h: what the record readers share (not installed).
 *
 * A rec_lines walks a NUL-terminated text buffer line by line, counting lines
 * so every message can name the file and line. rec_scan splits a line into
 * numbers with strtod (blanks, tabs, commas and semicolons separate them; a
 * sign may also start a new number directly, as in Fortran E-format fields
 * that run together, "1.2E-06-5.9E-06"; a subnormal is a number). rec_buf
 * is a growable array of doubles. Each format's reader fills a vb_record
 * with the values as they are in the file; record.c converts units
 * afterwards.
 */
#ifndef VIBRA_RECORD_IMPL_H
#define VIBRA_RECORD_IMPL_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/io/record.h"

typedef struct rec_lines {
    const char *text; /* whole buffer of len bytes, not necessarily NUL-terminated */
    size_t len;
    size_t pos;       /* start of the next line */
    long line;        /* 1-based number of the line last returned, 0 before the first */
    const char *name; /* file name for messages */
    vb_error *err;
} rec_lines;

typedef struct rec_buf {
    double *v;
    size_t n, cap;
} rec_buf;

void rec_lines_init(rec_lines *L, const char *text, size_t len, const char *name, vb_error *err);
/* Read the file at path and init L over it; *text is the caller's to free
 * (also on failure, when it is NULL). VB_EIO naming the file. */
int rec_lines_open(rec_lines *L, const char *path, char **text, vb_error *err);
/* Next line without its line ending (\n, \r\n, \r\r\n). 0 at the end of the text. */
int rec_next_line(rec_lines *L, const char **s, size_t *n);
/* Fail with status and a message at the current line (line 0: the whole file). */
int rec_fail(const rec_lines *L, long line, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Parse the numbers of s[0..n) into vals (at most max; more is counted in
 * *count but not stored). Returns 0, or 1 if a token is not a finite number
 * (then *bad is its 0-based column). */
int rec_scan(const char *s, size_t n, double *vals, size_t max, size_t *count, size_t *bad);
/* Length of the token at s (at most 20 bytes and n), for messages that quote
 * it from a line that is not NUL-terminated. */
int rec_token_len(const char *s, size_t n);
/* 1 if the line is empty or blanks only. */
int rec_blank(const char *s, size_t n);
/* 1 if the line holds at least one number and nothing else. */
int rec_numeric(const char *s, size_t n);

int rec_push(rec_buf *b, double v);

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
