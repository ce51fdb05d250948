/*
 * uff58.c: the Universal File helpers of uff58_internal.h: the line cursor,
 * fixed fields, the dataset 58 header and its data blocks (ASCII fixed
 * fields, 58b binary), shared by the time-record, FRF and geometry readers.
 */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/uff58_internal.h"

int uff_get_line(uff_cursor *c, const char **s, size_t *n)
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

int uff_fail(uff_cursor *c, const char *fmt, const char *what)
{
    vb_error_set(c->err, VB_EPARSE, fmt, what);
    vb_error_locate(c->err, c->path, c->line, 0, NULL);
    return VB_EPARSE;
}

int uff_is_delim(const char *s, size_t n)
{
    while (n && isspace((unsigned char)*s))
        s++, n--;
    while (n && isspace((unsigned char)s[n - 1]))
        n--;
    return n == 2 && s[0] == '-' && s[1] == '1';
}

size_t uff_numbers(const char *s, size_t n, double *v, size_t max)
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

void uff_field(const char *s, size_t n, size_t from, size_t w, char *out, size_t cap)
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

int uff_whole(double v, int def)
{
    return v == floor(v) && v >= INT_MIN && v <= INT_MAX ? (int)v : def;
}

void uff_skip_dataset(uff_cursor *c)
{
    const char *s;
    size_t n;
    while (uff_get_line(c, &s, &n))
        if (uff_is_delim(s, n)) return;
}

int uff_dataset_type(const char *s, size_t n, int *binary)
{
    double type;
    *binary = n > 6 && s[6] == 'b';
    if (uff_numbers(s, n < 6 ? n : 6, &type, 1) != 1) return -1;
    return uff_whole(type, -1);
}

int uff_next_58(uff_cursor *c, const char **s, size_t *n)
{
    while (uff_get_line(c, s, n)) {
        if (!uff_is_delim(*s, *n) || !uff_get_line(c, s, n)) continue;
        int binary;
        if (uff_dataset_type(*s, *n, &binary) == 58) return 1;
        uff_skip_dataset(c);
    }
    return 0;
}

/* Record 6: by columns (I5,I10,I5,I10,1X,A10,I10,I4,1X,A10,I10,I4), or by
 * whitespace tokens when the columns do not hold numbers. */
static int record6(uff_cursor *c, const char *s, size_t n, uff58_header *h)
{
    double v[1];
    if (uff_numbers(s, n, v, 1) < 1) return uff_fail(c, "%s", "record 6: no function type");
    h->func_type = uff_whole(v[0], -1);
    h->line6 = c->line;
    char a[24], b[24], d1[8], d2[8];
    uff_field(s, n, 41, 10, a, sizeof a);
    uff_field(s, n, 51, 4, d1, sizeof d1);
    uff_field(s, n, 66, 10, b, sizeof b);
    uff_field(s, n, 76, 4, d2, sizeof d2);
    double x, y;
    if (uff_numbers(d1, strlen(d1), &x, 1) == 1 && uff_numbers(d2, strlen(d2), &y, 1) == 1 &&
        a[0] && b[0]) {
        snprintf(h->resp_node, sizeof h->resp_node, "%s", a);
        snprintf(h->ref_node, sizeof h->ref_node, "%s", b);
        h->resp_dir = uff_whole(x, 99);
        h->ref_dir = uff_whole(y, 99);
        return VB_OK;
    }
    /* free format: type id version loadcase name node dir name node dir */
    char tmp[256], *tok[12];
    size_t k = n < sizeof tmp - 1 ? n : sizeof tmp - 1, nt = 0;
    memcpy(tmp, s, k);
    tmp[k] = '\0';
    for (char *p = strtok(tmp, " \t"); p && nt < 12; p = strtok(NULL, " \t"))
        tok[nt++] = p;
    if (nt == 10) {
        snprintf(h->resp_node, sizeof h->resp_node, "%s", tok[5]);
        snprintf(h->ref_node, sizeof h->ref_node, "%s", tok[8]);
        h->resp_dir = uff_whole(strtod(tok[6], NULL), 99);
        h->ref_dir = uff_whole(strtod(tok[9], NULL), 99);
    } else
        h->resp_dir = h->ref_dir = 99; /* unknown: the FRF reader refuses it */
    return VB_OK;
}

static void characteristics(const char *s, size_t n, int *type, char *unit, size_t cap)
{
    double v[1];
    *type = uff_numbers(s, n < 10 ? n : 10, v, 1) == 1 ? uff_whole(v[0], 0) : 0;
    uff_field(s, n, 47, 21, unit, cap);
}

int uff58_read_header(uff_cursor *c, uff58_header *h)
{
    const char *s;
    size_t n;
    double v[8];
    for (int i = 1; i <= 11; i++) {
        if (!uff_get_line(c, &s, &n)) return uff_fail(c, "%s", "dataset 58 ends inside its header");
        if (i == 1) uff_field(s, n, 0, 80, h->name, sizeof h->name);
        if (i == 6) {
            int st = record6(c, s, n, h);
            if (st) return st;
        }
        if (i == 7) {
            if (uff_numbers(s, n, v, 5) < 5)
                return uff_fail(c, "%s", "record 7: needs data type, points, spacing, x min, dx");
            h->line7 = c->line;
            h->ord_type = uff_whole(v[0], -1);
            h->even = uff_whole(v[2], 0) == 1;
            h->x0 = v[3];
            h->dx = v[4];
            if (!(v[1] >= 1) || v[1] > 1e12 || v[1] != floor(v[1]))
                return uff_fail(c, "%s", "record 7: bad number of points");
            h->n = (size_t)v[1];
        }
        if (i == 8) characteristics(s, n, &h->abs_type, h->abs_unit, sizeof h->abs_unit);
        if (i == 9) characteristics(s, n, &h->num_type, h->unit, sizeof h->unit);
        if (i == 10) characteristics(s, n, &h->den_type, h->den_unit, sizeof h->den_unit);
    }
    return VB_OK;
}

int uff58_binary_info(uff_cursor *c, const char *s, size_t n, int *order, double *nbytes)
{
    double h[4] = {0};
    if (n <= 7 || uff_numbers(s + 7, n - 7, h, 4) < 4)
        return uff_fail(c, "%s", "58b header needs byte order, format, lines and bytes");
    *order = uff_whole(h[0], 0);
    *nbytes = h[3];
    return VB_OK;
}

int uff58_binary_size(uff_cursor *c, double nbytes, size_t *out)
{
    if (!(nbytes >= 0) || nbytes != floor(nbytes) || nbytes > (double)(c->len - c->pos)) {
        if (c->err) c->err->offset_bytes = (long long)c->pos;
        vb_error_set(c->err, VB_EPARSE,
                     "58b header: byte count %g is not a whole number of the %zu bytes left in "
                     "the file",
                     nbytes, c->len - c->pos);
        vb_error_locate(c->err, c->path, c->line, 0, NULL);
        return VB_EPARSE;
    }
    *out = (size_t)nbytes;
    return VB_OK;
}

static int host_little(void)
{
    uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b == 1;
}

double uff_load_float(const unsigned char *p, int size, int order)
{
    int swap = (order == 1) != host_little();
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

int uff_read_ascii(uff_cursor *c, size_t w, size_t count, double *y)
{
    size_t got = 0;
    const char *s;
    size_t n;
    while (got < count) {
        if (!uff_get_line(c, &s, &n))
            return uff_fail(c, "%s", "data ends before the stated points");
        if (uff_is_delim(s, n)) return uff_fail(c, "%s", "fewer data values than record 7 states");
        for (size_t from = 0; from < n && got < count; from += w) {
            char f[32];
            uff_field(s, n, from, w, f, sizeof f);
            if (!f[0]) continue;
            char *end = NULL;
            errno = 0;
            double x = strtod(f, &end);
            if (end == f || *end || !isfinite(x))
                return uff_fail(c, "'%s' is not a finite number", f);
            y[got++] = x;
        }
    }
    return VB_OK;
}

int uff_read_binary(uff_cursor *c, int size, int order, size_t nbytes, size_t count, double *y)
{
    if (nbytes < count * (size_t)size || c->pos + count * (size_t)size > c->len) {
        if (c->err) c->err->offset_bytes = (long long)c->pos;
        vb_error_set(c->err, VB_EPARSE, "binary data shorter than %zu points of %d bytes", count,
                     size);
        vb_error_locate(c->err, c->path, 0, 0, NULL);
        return VB_EPARSE;
    }
    for (size_t i = 0; i < count; i++) {
        size_t at = c->pos + i * (size_t)size;
        double x = uff_load_float((const unsigned char *)c->buf + at, size, order);
        if (!isfinite(x)) {
            if (c->err) c->err->offset_bytes = (long long)at;
            vb_error_set(c->err, VB_EPARSE, "sample %zu is not finite", i + 1);
            vb_error_locate(c->err, c->path, 0, 0, NULL);
            return VB_EPARSE;
        }
        y[i] = x;
    }
    return VB_OK;
}
