/*
 * uff58_internal.h: what the Universal File readers of src/io share
 * (library-internal): a line cursor over a file read whole, the number and
 * fixed-field helpers, and the header of a dataset 58 / 58b record
 * (function at nodal DOF), read once for the time-record reader
 * (signal_uff.c), the FRF reader (frfset_uff.c) and the geometry reader
 * (geometry_read.c, datasets 15, 2411, 82).
 *
 * Dataset 58 header (I-DEAS / SDRC "Universal Dataset Number 58"): after the
 * "58" (or "58b ...") line, five ID lines (record 1: the name), record 6
 * (I5,I10,I5,I10,1X,A10,I10,I4,1X,A10,I10,I4: function type, id, version,
 * load case, response entity, node, direction, reference entity, node,
 * direction), record 7 (ordinate type 2/4 real single/double, 5/6 complex
 * single/double; points; spacing 1 even; x min; dx), records 8-11 (data
 * characteristics: I10 specific data type, 3I5 exponents, 2X, A20 label,
 * 1X, A20 units; record 8 the abscissa, 9 the ordinate or numerator, 10 the
 * denominator, 11 the z axis).
 */
#ifndef VIBRA_UFF58_INTERNAL_H
#define VIBRA_UFF58_INTERNAL_H

#include <stddef.h>

#include "vibra/base/error.h"

typedef struct uff_cursor {
    const char *buf;
    size_t len, pos;
    long line; /* 1-based line of the text at pos */
    const char *path;
    vb_error *err;
} uff_cursor;

typedef struct uff58_header {
    char name[96]; /* record 1 */
    int func_type; /* record 6: 1 time, 4 FRF, 9 PSD, ... */
    char resp_node[24], ref_node[24];
    int resp_dir, ref_dir; /* -6..6 */
    int ord_type, even;    /* record 7 */
    size_t n;
    double x0, dx;
    long line6, line7;                /* lines of records 6 and 7 */
    int abs_type, num_type, den_type; /* records 8-10 specific data types */
    char abs_unit[32], unit[32], den_unit[32];
} uff58_header;

/* Next line [*s, *s + *n) without its line end; 0 at end of buffer. */
int uff_get_line(uff_cursor *c, const char **s, size_t *n);
/* VB_EPARSE at the cursor's line with the message fmt (one %s: what). */
int uff_fail(uff_cursor *c, const char *fmt, const char *what);
/* 1 if the line is the "-1" dataset delimiter. */
int uff_is_delim(const char *s, size_t n);
/* Whitespace-separated finite numbers of a line (at most max): the count. */
size_t uff_numbers(const char *s, size_t n, double *v, size_t max);
/* Columns [from, from + w) of a line, trimmed, into out. */
void uff_field(const char *s, size_t n, size_t from, size_t w, char *out, size_t cap);
/* v as an int when it is a whole number an int holds, else def. */
int uff_whole(double v, int def);
/* Skip to the line after the next "-1" delimiter. */
void uff_skip_dataset(uff_cursor *c);
/* The dataset number of the line after a delimiter (s, n): 58 for "58b" too;
 * -1 when it is not a number. *binary: 1 for 58b. */
int uff_dataset_type(const char *s, size_t n, int *binary);
/* Walk to the next dataset 58 / 58b, skipping datasets of other numbers:
 * its "58" line into (s, n); 0 at the end of the file. */
int uff_next_58(uff_cursor *c, const char **s, size_t *n);
/* The 11 header lines after the dataset line. */
int uff58_read_header(uff_cursor *c, uff58_header *h);
/* The 58b header's byte count (field 4 of the "58b" line), checked against
 * the bytes left; and its byte order (1 little, 2 big endian). */
int uff58_binary_info(uff_cursor *c, const char *s, size_t n, int *order, double *nbytes);
int uff58_binary_size(uff_cursor *c, double nbytes, size_t *out);
/* Binary float of size 4 or 8 at p, byte order 1 little / 2 big endian. */
double uff_load_float(const unsigned char *p, int size, int order);
/* Values in ASCII fixed fields of width w until count are read. */
int uff_read_ascii(uff_cursor *c, size_t w, size_t count, double *y);
/* count binary values of size bytes from the cursor (not moved). */
int uff_read_binary(uff_cursor *c, int size, int order, size_t nbytes, size_t count, double *y);

#endif
