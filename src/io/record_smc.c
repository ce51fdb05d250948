/*
 * record_smc.c: USGS SMC accelerograms (vibra/io/record_read.h).
 *
 * Layout (USGS Open-File Report "SMC format"): 11 text lines (the first
 * starts with the data-type code: 0 unknown, 1 uncorrected or 2 corrected
 * acceleration; 3 velocity and 4 displacement are refused), 6 lines of 48
 * integers (8 per line; null -32768; the 16th is the number of comment lines,
 * the 17th the number of samples), 10 lines of 50 reals (5 per line; null
 * 1.7e38; the 2nd is the sampling rate in samples/s), the comment lines, then
 * the samples in cm/s².
 */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>

#include "io/record_impl.h"

/* Read `lines` lines of exactly `per_line` numbers into v. */
static int header_block(rec_lines *L, int lines, size_t per_line, double *v, const char *what)
{
    const char *s;
    size_t n;
    for (int i = 0; i < lines; i++) {
        if (!rec_next_line(L, &s, &n))
            return rec_fail(L, L->line, VB_EPARSE, "truncated header: the %s header ends early",
                            what);
        size_t k = 0, bad = 0;
        if (rec_scan(s, n, v + (size_t)i * per_line, per_line, &k, &bad) || k != per_line)
            return rec_fail(L, L->line, VB_EPARSE, "%s header: expected %zu numbers", what,
                            per_line);
    }
    return VB_OK;
}

int rec_read_smc(rec_lines *L, const vb_record_opts *o, vb_record *rec)
{
    (void)o;
    const char *s;
    size_t n;
    for (int i = 0; i < 11; i++) {
        if (!rec_next_line(L, &s, &n))
            return rec_fail(L, L->line, VB_EPARSE, "truncated header: fewer than 11 text lines");
        if (i == 0) {
            if (n > 0 && (s[0] == '3' || s[0] == '4'))
                return rec_fail(L, 1, VB_EUNSUPPORTED, "not an acceleration record (SMC type %c)",
                                s[0]);
            rec_set_title(rec, s, n);
        }
        if (i == 1 && !rec_blank(s, n)) rec_set_title(rec, s, n);
    }
    double ints[48], reals[50];
    int st = header_block(L, 6, 8, ints, "integer");
    if (!st) st = header_block(L, 10, 5, reals, "real");
    if (st) return st;
    double ncom = ints[15], count = ints[16], sps = reals[1];
    if (ncom < 0 || ncom != floor(ncom))
        return rec_fail(L, 12, VB_EPARSE, "integer header: bad number of comment lines %g", ncom);
    if (count < 2 || count != floor(count) || count > 1e9)
        return rec_fail(L, 12, VB_EPARSE, "integer header: bad number of samples %g", count);
    if (!(sps > 0) || sps > 1e30)
        return rec_fail(L, 18, VB_EPARSE, "real header: no sampling rate");
    for (double i = 0; i < ncom; i++)
        if (!rec_next_line(L, &s, &n))
            return rec_fail(L, L->line, VB_EPARSE, "truncated: comment lines end early");
    rec->file_units = VB_UNITS_GAL;
    return rec_read_values(L, (size_t)count, 1.0 / sps, rec);
}
