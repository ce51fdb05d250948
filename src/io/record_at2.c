/*
 * record_at2.c: PEER NGA AT2 accelerograms (vibra/io/record_read.h).
 *
 * Header lines until the one with NPTS and DT (within the first 12 lines),
 * in either layout:
 *   current / PEA:  "NPTS=  16396, DT=   0.005 SEC"   (keys, any order)
 *   older:          "  4000    .0100    NPTS, DT"    (numbers, then the names)
 * Units come from the header text ("UNITS OF G"). Then exactly NPTS values.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/record_impl.h"

/* The number after "key" and an optional '=' or ':' in s[0..n). */
static int value_after(const char *s, size_t n, const char *key, double *v)
{
    const char *p = rec_find(s, n, key);
    if (!p) return 1;
    p += strlen(key);
    const char *end = s + n;
    while (p < end && (*p == ' ' || *p == '=' || *p == ':'))
        p++;
    const char *q = p;
    while (q < end && *q != ',' && *q != ' ' && *q != '\t')
        q++;
    size_t count = 0, bad = 0;
    return rec_scan(p, (size_t)(q - p), v, 1, &count, &bad) || count != 1;
}

static int parse_npts_line(const char *s, size_t n, double *npts, double *dt)
{
    if (!value_after(s, n, "NPTS", npts) && !value_after(s, n, "DT", dt)) return 0;
    /* older layout: the numbers come first */
    const char *names = rec_find(s, n, "NPTS");
    double v[2];
    size_t count = 0, bad = 0;
    if (names && !rec_scan(s, (size_t)(names - s), v, 2, &count, &bad) && count == 2) {
        *npts = v[0];
        *dt = v[1];
        return 0;
    }
    return 1;
}

int rec_read_at2(rec_lines *L, const vb_record_opts *o, vb_record *rec)
{
    (void)o;
    const char *s;
    size_t n;
    double npts = 0, dt = 0;
    int found = 0;
    rec->file_units = VB_UNITS_AUTO;
    while (!found && L->line < 12 && rec_next_line(L, &s, &n)) {
        if (L->line == 1) rec_set_title(rec, s, n);
        if ((rec_find(s, n, "VELOCITY") || rec_find(s, n, "DISPLACEMENT")) &&
            !rec_find(s, n, "ACCEL"))
            return rec_fail(L, L->line, VB_EUNSUPPORTED,
                            "not an acceleration record (velocity or displacement)");
        if (rec->file_units == VB_UNITS_AUTO) rec->file_units = rec_units_hint(s, n, 0);
        if (rec_find(s, n, "NPTS")) {
            if (parse_npts_line(s, n, &npts, &dt))
                return rec_fail(L, L->line, VB_EPARSE, "NPTS, DT: cannot read the two numbers");
            found = 1;
        }
    }
    if (!found)
        return rec_fail(L, L->line, VB_EPARSE,
                        "truncated or malformed header: no NPTS/DT line in the first 12 lines");
    if (npts < 2 || npts != floor(npts) || npts > 1e9)
        return rec_fail(L, L->line, VB_EPARSE, "NPTS must be a whole number >= 2, not %g", npts);
    if (!(dt > 0)) return rec_fail(L, L->line, VB_EPARSE, "DT must be positive, not %g", dt);
    return rec_read_values(L, (size_t)npts, dt, rec);
}
