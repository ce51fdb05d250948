/*
 * text_lines_impl.h: what the text readers of the io area share (not
 * installed): records, design spectra, tables.
 *
 * Files are read with vb_file_read (io/file_impl.h). A rec_lines walks a text
 * buffer of known length (not necessarily NUL-terminated) line by line, counting lines so every message can name
 * the file and line. rec_scan splits a line into numbers with strtod (blanks,
 * tabs, commas and semicolons separate them; a sign may also start a new
 * number directly, as in Fortran E-format fields that run together,
 * "1.2E-06-5.9E-06"; a subnormal is a number). rec_buf is a growable array of doubles.
 */
#ifndef VIBRA_TEXT_LINES_IMPL_H
#define VIBRA_TEXT_LINES_IMPL_H

#include <stddef.h>

#include "vibra/base/error.h"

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

#endif
