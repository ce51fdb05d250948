/*
 * record_esm.c: ESM / ITACA ASCII accelerograms (vibra/io/record_read.h).
 *
 * "KEY: value" header lines up to the first line of numbers. The time step is
 * SAMPLING_INTERVAL_S (ESM) or "Time Increment (s)" (ITACA), the count NDATA
 * or "Number of Data", the units UNITS (ESM) or else the first header line
 * naming them ("Accelaration time series in m/s/s"). Then NDATA values.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/record_impl.h"

/* The number after the first ':' of the line; 1 if there is none. */
static int colon_value(const rec_lines *L, const char *s, size_t n, double *v)
{
    const char *c = memchr(s, ':', n);
    size_t count = 0, bad = 0;
    if (!c || rec_scan(c + 1, (size_t)(s + n - c - 1), v, 1, &count, &bad) || count != 1)
        return rec_fail(L, L->line, VB_EPARSE, "expected a number after ':'");
    return VB_OK;
}

static int header_line(rec_lines *L, const char *s, size_t n, double *dt, double *count,
                       vb_accel_units *units, vb_accel_units *hint)
{
    int st = VB_OK;
    if (rec_find(s, n, "SAMPLING_INTERVAL_S") == s || rec_find(s, n, "Time Increment") == s)
        st = colon_value(L, s, n, dt);
    else if (rec_find(s, n, "NDATA") == s || rec_find(s, n, "Number of Data") == s)
        st = colon_value(L, s, n, count);
    else if (rec_find(s, n, "UNITS") == s)
        *units = rec_units_hint(s, n, 1);
    else if (*hint == VB_UNITS_AUTO && !rec_find(s, n, "PGA") && !rec_find(s, n, "PGV") &&
             !rec_find(s, n, "PGD"))
        *hint = rec_units_hint(s, n, 1);
    return st;
}

int rec_read_esm(rec_lines *L, const vb_record_opts *o, vb_record *rec)
{
    (void)o;
    const char *s;
    size_t n;
    double dt = 0, count = 0;
    vb_accel_units units = VB_UNITS_AUTO, hint = VB_UNITS_AUTO;
    size_t mark = L->pos;
    long mark_line = L->line;
    while (rec_next_line(L, &s, &n)) {
        if (rec_numeric(s, n)) break;
        if (L->line == 1) rec_set_title(rec, s, n);
        int st = header_line(L, s, n, &dt, &count, &units, &hint);
        if (st) return st;
        mark = L->pos;
        mark_line = L->line;
    }
    L->pos = mark; /* back to the start of the data */
    L->line = mark_line;
    if (!(dt > 0))
        return rec_fail(L, L->line, VB_EPARSE,
                        "truncated or malformed header: no positive sampling interval");
    if (count < 2 || count != floor(count) || count > 1e9)
        return rec_fail(L, L->line, VB_EPARSE,
                        "truncated or malformed header: no number of data >= 2");
    rec->file_units = units != VB_UNITS_AUTO ? units : hint;
    return rec_read_values(L, (size_t)count, dt, rec);
}
