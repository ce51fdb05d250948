/*
 * frfset_impl.h: what the FRF-set readers share (private to src/io/):
 * single-file reads that also say on which line each grid value stood, so
 * the manifest reader can name the first line where two files differ.
 */
#ifndef VIBRA_FRFSET_IMPL_H
#define VIBRA_FRFSET_IMPL_H

#include "vibra/io/frfset_io.h"

/* The grid's lines in the file: row k at line first + k (CSV; rows are
 * contiguous, comments are allowed only before the column header), or every
 * row at line first (UFF: record 7 defines the grid). */
typedef struct frfset_lines {
    long first;
    int per_row;
} frfset_lines;

int frfset_csv_read(const char *path, const vb_frfset_read_opts *o, vb_frfset **out,
                    frfset_lines *lines, vb_error *err);
int frfset_uff_read(const char *path, const vb_frfset_read_opts *o, vb_frfset **out,
                    vb_frfset_read_info *info, frfset_lines *lines, vb_error *err);

/* A failure at file, line, key with a printf message. Returns status. */
int frfset_fail(vb_error *err, int status, const char *file, long line, const char *key,
                const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

#endif
