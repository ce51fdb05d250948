/*
 * signal_uff.c: Universal File Format dataset 58 (ASCII) and 58b (binary)
 * time records as a signal (rules in vibra/signal_io.h).
 *
 * Layout of a dataset 58 record (I-DEAS / SDRC UFF documentation, "Universal
 * Dataset Number 58, Function at Nodal DOF"): line "    -1", line "    58"
 * (or "    58b  order fpfmt nlines nbytes ..." for binary), five ID lines,
 * record 6 (function type: 1 = time response, ...), record 7 (ordinate data
 * type 2/4 = real single/double, 5/6 complex; number of points; abscissa
 * spacing 1 = even; x min; dx), records 8-11 (axis labels and units), then the
 * data: ASCII in fixed fields (E13.5, 6 a line for single, E20.12, 4 a line
 * for double; partly filled last lines allowed) or, for 58b, nbytes of IEEE
 * floats in the byte order the header states, right after the 11th line.
 * Records that are not time responses are skipped. The file is read whole
 * (UFF files are small next to their data); ASCII errors give the line and
 * binary errors the byte offset.
 */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/file_impl.h"
#include "io/signal_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

typedef struct cursor {
    const char *buf;
    size_t len, pos;
    long line; /* 1-based line of the text at pos */
    const char *path;
    vb_error *err;
} cursor;

typedef struct record {
    char name[96], unit[VB_SIGNAL_UNIT_MAX];
    int func_type, ord_type, even;
    size_t n;
    double dx;
    double *y;
    long line7; /* line of record 7 (points and spacing) */
} record;

/* Next line [*s, *s + *n) without its line end; 0 at end of buffer. */
static int get_line(cursor *c, const char **s, size_t *n)
{
    if (c->pos >= c->len) return 0;
    const char *p = c->buf + c->pos, *e = memchr(p, '\n', c->len - c->pos);
    size_t k = e ? (size_t)(e - p) : c->len - c->pos;
    c->pos += k + (e ? 1 : 0);
    c->line++;
    if (k > 0 && p[k - 1] == '\r') k--;
    *s = p;
    *n = k;
    return 1;
}

static int fail(cursor *c, const char *fmt, const char *what)
{
    vb_signal_fail_line(c->err, VB_EPARSE, c->path, c->line, NULL, fmt, what);
    return VB_EPARSE;
}

static int is_delim(const char *s, size_t n)
{
    while (n && isspace((unsigned char)*s))
        s++, n--;
    while (n && isspace((unsigned char)s[n - 1]))
        n--;
    return n == 2 && s[0] == '-' && s[1] == '1';
}

/* Whitespace-separated numbers of a line (at most max). Returns the count. */
static size_t numbers(const char *s, size_t n, double *v, size_t max)
{
    char tmp[256];
    size_t k = n < sizeof tmp - 1 ? n : sizeof tmp - 1, cnt = 0;
    memcpy(tmp, s, k);
    tmp[k] = '\0';
    char *p = tmp, *end;
    while (cnt < max) {
        errno = 0;
        double x = strtod(p, &end);
        if (end == p || !isfinite(x)) break; /* a subnormal (ERANGE) is a number */
        v[cnt++] = x;
        p = end;
    }
    return cnt;
}

/* Columns [from, from + w) of a line, trimmed, into out. */
static void field(const char *s, size_t n, size_t from, size_t w, char *out, size_t cap)
{
    size_t k = 0;
    for (size_t i = from; i < from + w && i < n && k + 1 < cap; i++)
        out[k++] = s[i];
    while (k && isspace((unsigned char)out[k - 1]))
        k--;
    out[k] = '\0';
    char *p = out;
    while (isspace((unsigned char)*p))
        p++;
    memmove(out, p, strlen(p) + 1);
}

/* v as an int when it is a whole number an int holds, else def (a header
 * field of 1e300 must not be cast: that is undefined behaviour). */
static int whole(double v, int def)
{
    return v == floor(v) && v >= INT_MIN && v <= INT_MAX ? (int)v : def;
}

/* The 11 header lines after the dataset line (ID 1-5, records 6-11). */
static int read_header(cursor *c, record *r)
{
    const char *s;
    size_t n;
    double v[8];
    for (int i = 1; i <= 11; i++) {
        if (!get_line(c, &s, &n)) return fail(c, "%s", "dataset 58 ends inside its header");
        if (i == 1) field(s, n, 0, 80, r->name, sizeof r->name);
        if (i == 6) {
            if (numbers(s, n, v, 1) < 1) return fail(c, "%s", "record 6: no function type");
            r->func_type = whole(v[0], -1);
        }
        if (i == 7) {
            if (numbers(s, n, v, 5) < 5)
                return fail(c, "%s", "record 7: needs data type, points, spacing, x min, dx");
            r->line7 = c->line;
            r->ord_type = whole(v[0], -1);
            r->even = whole(v[2], 0) == 1;
            r->dx = v[4];
            if (!(v[1] >= 1) || v[1] > 1e12 || v[1] != floor(v[1]))
                return fail(c, "%s", "record 7: bad number of points");
            r->n = (size_t)v[1];
        }
        if (i == 9) field(s, n, 47, 20, r->unit, sizeof r->unit);
    }
    return VB_OK;
}

static int is_real(const record *r)
{
    return r->ord_type == 2 || r->ord_type == 4;
}

/* ASCII data: fixed fields of width 13 (single) or 20 (double). */
static int read_ascii(cursor *c, record *r)
{
    size_t w = r->ord_type == 2 ? 13 : 20, got = 0;
    const char *s;
    size_t n;
    while (got < r->n) {
        if (!get_line(c, &s, &n)) return fail(c, "%s", "data ends before the stated points");
        if (is_delim(s, n)) return fail(c, "%s", "fewer data values than record 7 states");
        for (size_t from = 0; from < n && got < r->n; from += w) {
            char f[32];
            field(s, n, from, w, f, sizeof f);
            if (!f[0]) continue;
            char *end = NULL;
            errno = 0;
            double x = strtod(f, &end);
            if (end == f || *end || !isfinite(x)) return fail(c, "'%s' is not a finite number", f);
            r->y[got++] = x;
        }
    }
    return VB_OK;
}

static double load_float(const unsigned char *p, int size, int swap)
{
    unsigned char b[8];
    for (int i = 0; i < size; i++)
        b[i] = swap ? p[size - 1 - i] : p[i];
    if (size == 4) {
        float f;
        memcpy(&f, b, 4);
        return f;
    }
    double d;
    memcpy(&d, b, 8);
    return d;
}

static int host_little(void)
{
    uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b == 1;
}

static int read_binary(cursor *c, record *r, int order, size_t nbytes)
{
    int size = r->ord_type == 2 ? 4 : 8;
    if (nbytes < r->n * (size_t)size || c->pos + r->n * (size_t)size > c->len) {
        if (c->err) c->err->offset_bytes = (long long)c->pos;
        return vb_signal_fail_line(c->err, VB_EPARSE, c->path, 0, NULL,
                                   "binary data shorter than %zu points of %d bytes", r->n, size);
    }
    int swap = (order == 1) != host_little();
    for (size_t i = 0; i < r->n; i++) {
        size_t at = c->pos + i * (size_t)size;
        double x = load_float((const unsigned char *)c->buf + at, size, swap);
        if (!isfinite(x)) {
            if (c->err) c->err->offset_bytes = (long long)at;
            return vb_signal_fail_line(c->err, VB_EPARSE, c->path, 0, NULL,
                                       "sample %zu is not finite", i + 1);
        }
        r->y[i] = x;
    }
    return VB_OK;
}

/* Skip to the next "-1" delimiter line (end of the current dataset). */
static void skip_dataset(cursor *c)
{
    const char *s;
    size_t n;
    while (get_line(c, &s, &n))
        if (is_delim(s, n)) return;
}

/* The binary block of nbytes (a 58b header field) after the header: it
 * must be a whole number of bytes that the file holds, so the read
 * position only moves forward (2^64 - 2048 once wrapped it backwards). */
static int binary_size(cursor *c, double nbytes, size_t *out)
{
    if (!(nbytes >= 0) || nbytes != floor(nbytes) || nbytes > (double)(c->len - c->pos)) {
        if (c->err) c->err->offset_bytes = (long long)c->pos;
        vb_signal_fail_line(c->err, VB_EPARSE, c->path, c->line, NULL,
                            "58b header: byte count %g is not a whole number of the %zu bytes "
                            "left in the file",
                            nbytes, c->len - c->pos);
        return VB_EPARSE;
    }
    *out = (size_t)nbytes;
    return VB_OK;
}

/* Points declared in record 7 against the bytes left: an ASCII value takes
 * at least 1 byte, a binary one 4 or 8, so a 1 KB file declaring 1e11
 * points is refused before anything is allocated. */
static int check_points(cursor *c, const record *r, int binary, size_t nbytes)
{
    size_t size = r->ord_type == 2 ? 4 : 8, room = binary ? nbytes / size : c->len - c->pos;
    if (r->n <= room) return VB_OK;
    if (c->err) c->err->offset_bytes = (long long)c->pos;
    vb_signal_fail_line(c->err, VB_EPARSE, c->path, r->line7, NULL,
                        "record 7 states %zu points, the %zu bytes of data left hold at most %zu",
                        r->n, binary ? nbytes : c->len - c->pos, room);
    return VB_EPARSE;
}

/* One dataset 58/58b starting after its "58" line s[0..n). kept: 1 if r holds data. */
static int read_58(cursor *c, const char *s, size_t n, record *r, int *kept)
{
    *kept = 0;
    int binary = n > 6 && s[6] == 'b';
    double h[4] = {0};
    size_t nbytes = 0;
    if (binary && numbers(s + 7, n - 7, h, 4) < 4)
        return fail(c, "%s", "58b header needs byte order, format, lines and bytes");
    int s_ = read_header(c, r);
    if (s_) return s_;
    if (binary && (s_ = binary_size(c, h[3], &nbytes))) return s_;
    if (binary && h[0] != 1 && h[0] != 2)
        return fail(c, "%s", "58b header: byte order must be 1 (little endian) or 2 (big endian)");
    if (r->func_type != 1 || !is_real(r) || !r->even) {
        c->pos += nbytes;
        skip_dataset(c);
        return VB_OK;
    }
    if (!(r->dx > 0)) return fail(c, "%s", "record 7: abscissa increment must be > 0");
    if ((s_ = check_points(c, r, binary, nbytes))) return s_;
    if (!(r->y = vb_malloc(r->n * sizeof(double))))
        return vb_error_set(c->err, VB_ENOMEM, "out of memory");
    s_ = binary ? read_binary(c, r, whole(h[0], 0), nbytes) : read_ascii(c, r);
    if (s_) return s_;
    c->pos += nbytes;
    skip_dataset(c);
    *kept = 1;
    return VB_OK;
}

/* Records (growing array) into one signal: equal length and spacing. */
static int to_signal(cursor *c, record *rec, size_t nrec, vb_signal **out)
{
    for (size_t k = 1; k < nrec; k++)
        if (rec[k].n != rec[0].n || fabs(rec[k].dx - rec[0].dx) > 1e-9 * rec[0].dx)
            return vb_signal_fail_line(c->err, VB_EPARSE, c->path, 0, rec[k].name,
                                       "time record %zu differs in length or spacing from the "
                                       "first",
                                       k + 1);
    int s = vb_signal_create(rec[0].n, nrec, 1.0 / rec[0].dx, out, c->err);
    for (size_t k = 0; !s && k < nrec; k++) {
        memcpy(vb_signal_channel(*out, k), rec[k].y, rec[0].n * sizeof(double));
        s = vb_signal_set_name(*out, k, rec[k].name, c->err);
    }
    if (!s) snprintf((*out)->unit, sizeof(*out)->unit, "%s", rec[0].unit);
    return s;
}

static int parse(cursor *c, vb_signal **out)
{
    record *rec = NULL;
    size_t nrec = 0, cap = 0;
    const char *s;
    size_t n;
    int st = VB_OK;
    while (!st && get_line(c, &s, &n)) {
        if (!is_delim(s, n) || !get_line(c, &s, &n)) continue;
        double type;
        if (numbers(s, n < 6 ? n : 6, &type, 1) != 1 || type != 58) {
            skip_dataset(c);
            continue;
        }
        if (vb_util_grow((void **)&rec, &cap, nrec + 1, sizeof *rec)) {
            st = vb_error_set(c->err, VB_ENOMEM, "out of memory");
            break;
        }
        memset(&rec[nrec], 0, sizeof *rec);
        int kept = 0;
        st = read_58(c, s, n, &rec[nrec], &kept);
        if (kept || st) nrec++;
    }
    if (!st && nrec == 0)
        st = vb_signal_fail_line(c->err, VB_EPARSE, c->path, 0, NULL,
                                 "no dataset 58 time record (function type 1, real, even)");
    if (!st) st = to_signal(c, rec, nrec, out);
    for (size_t k = 0; k < nrec; k++)
        free(rec[k].y);
    free(rec);
    return st;
}

static int uff_open(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o,
                    vb_error *err)
{
    (void)o;
    char *buf = NULL;
    size_t len = 0;
    int s = vb_file_read(path, &buf, &len, err);
    cursor c = {buf, len, 0, 0, path, err};
    vb_signal *sig = NULL;
    if (!s) s = parse(&c, &sig);
    free(buf);
    if (!s)
        s = vb_signal_reader_adopt(r, sig, err);
    else
        vb_signal_free(sig);
    return s;
}

const vb_signal_backend vb_signal_backend_uff = {
    "uff", ".uff.unv", uff_open, vb_signal_mem_read, NULL, 0,
};
