/*
 * text_lines.c: what every text reader of the io area shares
 * (text_lines_impl.h): lines of a file read by vb_file_read walked with
 * their numbers for messages, numbers scanned from a line with strtod and an
 * end check, growable arrays of doubles.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "io/file_impl.h"
#include "io/text_lines_impl.h"
#include "vibra/base/numconv.h"
#include "vibra/base/alloc.h"

void rec_lines_init(rec_lines *L, const char *text, size_t len, const char *name, vb_error *err)
{
    L->text = text;
    L->len = len;
    L->pos = 0;
    L->line = 0;
    L->name = name;
    L->err = err;
    if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) L->pos = 3; /* UTF-8 BOM */
}

int rec_lines_open(rec_lines *L, const char *path, char **text, vb_error *err)
{
    size_t len = 0;
    int s = vb_file_read(path, text, &len, err);
    if (!s) rec_lines_init(L, *text, len, path, err);
    return s;
}

int rec_next_line(rec_lines *L, const char **s, size_t *n)
{
    if (L->pos >= L->len) return 0;
    const char *p = L->text + L->pos;
    const char *nl = memchr(p, '\n', L->len - L->pos);
    size_t k = nl ? (size_t)(nl - p) : L->len - L->pos;
    L->pos += k + (nl ? 1 : 0);
    while (k > 0 && p[k - 1] == '\r')
        k--;
    *s = p;
    *n = k;
    L->line++;
    return 1;
}

int rec_fail(const rec_lines *L, long line, int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vb_error_vset(L->err, status, fmt, ap);
    va_end(ap);
    vb_error_locate(L->err, L->name, line, 0, NULL);
    return status;
}

static int is_sep(char c)
{
    return c == ' ' || c == '\t' || c == ',' || c == ';';
}

int rec_token_len(const char *s, size_t n)
{
    size_t k = 0;
    while (k < n && k < 20 && !is_sep(s[k]))
        k++;
    return (int)k;
}

int rec_scan(const char *s, size_t n, double *vals, size_t max, size_t *count, size_t *bad)
{
    size_t i = 0, k = 0;
    while (i < n) {
        while (i < n && is_sep(s[i]))
            i++;
        if (i >= n) break;
        size_t j = i;
        while (j < n && !is_sep(s[j]))
            j++;
        double v;
        size_t used = vb_numconv_parse(s + i, j - i, &v);
        if (used == 0 || !isfinite(v)) { /* a subnormal (ERANGE) is a number */
            *bad = i;
            *count = k;
            return 1;
        }
        if (k < max) vals[k] = v;
        k++;
        i += used; /* a sign right after a number starts the next one */
    }
    *count = k;
    return 0;
}

int rec_blank(const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isspace((unsigned char)s[i])) return 0;
    return 1;
}

int rec_numeric(const char *s, size_t n)
{
    size_t count = 0, bad = 0;
    double v;
    return rec_scan(s, n, &v, 1, &count, &bad) == 0 && count > 0;
}

int rec_push(rec_buf *b, double v)
{
    if (b->n == b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 1024;
        double *q = vb_realloc(b->v, cap * sizeof *q);
        if (!q) return VB_ENOMEM;
        b->v = q;
        b->cap = cap;
    }
    b->v[b->n++] = v;
    return VB_OK;
}

const char *rec_find(const char *s, size_t n, const char *needle)
{
    size_t m = strlen(needle);
    for (size_t i = 0; i + m <= n; i++) {
        size_t j = 0;
        while (j < m && tolower((unsigned char)s[i + j]) == tolower((unsigned char)needle[j]))
            j++;
        if (j == m) return s + i;
    }
    return NULL;
}

