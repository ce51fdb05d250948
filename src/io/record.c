/*
 * record.c: reading ground-motion records (vibra/record.h): format
 * detection, unit conversion, and the line and number helpers the format
 * readers share (record_impl.h).
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/record_impl.h"
#include "io/file_impl.h"
#include "vibra/base/alloc.h"

vb_record_opts vb_record_opts_default(void)
{
    vb_record_opts o = {.format = VB_RECORD_AUTO, .units = VB_UNITS_AUTO, .dt_s = 0, .column = 1};
    return o;
}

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
    char tok[64];
    while (i < n) {
        while (i < n && is_sep(s[i]))
            i++;
        if (i >= n) break;
        size_t j = i;
        while (j < n && !is_sep(s[j]) && j - i < sizeof tok - 1)
            j++;
        memcpy(tok, s + i, j - i);
        tok[j - i] = '\0';
        char *end = NULL;
        errno = 0;
        double v = strtod(tok, &end);
        if (end == tok || !isfinite(v)) { /* a subnormal (ERANGE) is a number */
            *bad = i;
            *count = k;
            return 1;
        }
        if (k < max) vals[k] = v;
        k++;
        i += (size_t)(end - tok); /* a sign right after a number starts the next one */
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

/* Unit spellings, longest first within a family so "cm/s/s" wins over "m/s/s". */
static const struct {
    const char *text;
    vb_accel_units units;
} unit_words[] = {
    {"cm/s/s", VB_UNITS_GAL},     {"cm/s^2", VB_UNITS_GAL},   {"cm/s**2", VB_UNITS_GAL},
    {"cm/sec/sec", VB_UNITS_GAL}, {"cm/sec^2", VB_UNITS_GAL}, {"cm/s2", VB_UNITS_GAL},
    {"cm/sec2", VB_UNITS_GAL},    {"gal)", VB_UNITS_GAL},     {"gal]", VB_UNITS_GAL},
    {"in gal", VB_UNITS_GAL},     {"of gal", VB_UNITS_GAL},   {"m/s/s", VB_UNITS_M_S2},
    {"m/s^2", VB_UNITS_M_S2},     {"m/s**2", VB_UNITS_M_S2},  {"m/sec/sec", VB_UNITS_M_S2},
    {"m/sec^2", VB_UNITS_M_S2},   {"m/s2", VB_UNITS_M_S2},    {"units of g", VB_UNITS_G},
    {"(g)", VB_UNITS_G},          {"[g]", VB_UNITS_G},        {"in g ", VB_UNITS_G},
};

vb_accel_units rec_units_hint(const char *s, size_t n, int accel_context)
{
    for (size_t w = 0; w < sizeof unit_words / sizeof unit_words[0]; w++) {
        const char *p = rec_find(s, n, unit_words[w].text);
        if (!p) continue;
        size_t m = strlen(unit_words[w].text);
        /* a word ending in a letter must end there: "units of g" is not "units of gal" */
        if (isalpha((unsigned char)unit_words[w].text[m - 1]) && p + m < s + n &&
            isalpha((unsigned char)p[m]))
            continue;
        /* "m/s..." preceded by "c" is cm/s..., found earlier in the list. */
        if (unit_words[w].units == VB_UNITS_M_S2 && p > s && tolower((unsigned char)p[-1]) == 'c')
            continue;
        return unit_words[w].units;
    }
    if (accel_context && rec_find(s, n, "cm/s")) return VB_UNITS_GAL;
    return VB_UNITS_AUTO;
}

void rec_set_title(vb_record *rec, const char *s, size_t n)
{
    while (n > 0 && isspace((unsigned char)*s))
        s++, n--;
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        n--;
    if (n >= sizeof rec->title) n = sizeof rec->title - 1;
    memcpy(rec->title, s, n);
    rec->title[n] = '\0';
}

static int skip_line(const char *s, size_t n)
{
    while (n > 0 && isspace((unsigned char)*s))
        s++, n--;
    return n == 0 || *s == '*';
}

static int read_values(rec_lines *L, size_t count, rec_buf *b)
{
    const char *s;
    size_t n;
    double vals[64];
    while (b->n < count && rec_next_line(L, &s, &n)) {
        if (skip_line(s, n)) continue;
        size_t k = 0, bad = 0;
        if (rec_scan(s, n, vals, 64, &k, &bad))
            return rec_fail(L, L->line, VB_EPARSE, "character %zu: not a number: '%.*s'", bad + 1,
                            rec_token_len(s + bad, n - bad), s + bad);
        if (k > 64) return rec_fail(L, L->line, VB_EPARSE, "more than 64 values on a line");
        if (b->n + k > count)
            return rec_fail(L, L->line, VB_EPARSE, "more values than the %zu the header states",
                            count);
        for (size_t i = 0; i < k; i++)
            if (rec_push(b, vals[i])) return rec_fail(L, L->line, VB_ENOMEM, "out of memory");
    }
    if (b->n < count)
        return rec_fail(L, L->line, VB_EPARSE,
                        "truncated: the header states %zu values, the file ends after %zu", count,
                        b->n);
    while (rec_next_line(L, &s, &n))
        if (!skip_line(s, n) && rec_numeric(s, n))
            return rec_fail(L, L->line, VB_EPARSE, "more values than the %zu the header states",
                            count);
    return VB_OK;
}

int rec_read_values(rec_lines *L, size_t count, double dt, vb_record *rec)
{
    rec_buf b = {0};
    int st = read_values(L, count, &b);
    if (st) {
        free(b.v);
        return st;
    }
    rec->n = b.n;
    rec->accel_m_s2 = b.v;
    rec->dt_s = dt;
    return VB_OK;
}

static int looks_smc(const char *text, size_t len)
{
    rec_lines L;
    rec_lines_init(&L, text, len, "", NULL);
    const char *s;
    size_t n;
    for (int i = 0; i < 11; i++)
        if (!rec_next_line(&L, &s, &n)) return 0;
    for (int i = 0; i < 6; i++) {
        double v[9];
        size_t k = 0, bad = 0;
        if (!rec_next_line(&L, &s, &n) || rec_scan(s, n, v, 9, &k, &bad) || k != 8) return 0;
        for (int j = 0; j < 8; j++)
            if (v[j] != floor(v[j])) return 0;
    }
    return 1;
}

static vb_record_format detect(const char *text, size_t len)
{
    if (looks_smc(text, len)) return VB_RECORD_SMC;
    rec_lines L;
    rec_lines_init(&L, text, len, "", NULL);
    const char *s;
    size_t n;
    for (int i = 0; i < 64 && rec_next_line(&L, &s, &n); i++) {
        if (i < 12 && rec_find(s, n, "NPTS") && rec_find(s, n, "DT")) return VB_RECORD_AT2;
        if (rec_find(s, n, "SAMPLING_INTERVAL_S") || rec_find(s, n, "Time Increment (s)"))
            return VB_RECORD_ESM;
    }
    return VB_RECORD_TEXT;
}

/* Units, count and time step checked; values converted to m/s², each
 * checked again after the conversion (1.9e307 g is finite, 1.9e307 · 9.81
 * is not). */
static int finish(rec_lines *L, const vb_record_opts *o, vb_record *rec)
{
    if (o->units != VB_UNITS_AUTO) rec->file_units = o->units;
    if (rec->file_units == VB_UNITS_AUTO)
        return rec_fail(L, 0, VB_EINVAL,
                        "the file does not state its units: give them (g, m/s2 or gal)");
    if (rec->n < 2) return rec_fail(L, 0, VB_EPARSE, "fewer than 2 samples");
    if (!(rec->dt_s >= VB_RECORD_DT_MIN_S && rec->dt_s <= VB_RECORD_DT_MAX_S))
        return rec_fail(L, 0, VB_EPARSE, "time step %g s is outside %g .. %g s", rec->dt_s,
                        VB_RECORD_DT_MIN_S, VB_RECORD_DT_MAX_S);
    double f = vb_units_to_m_s2(rec->file_units);
    for (size_t i = 0; i < rec->n; i++) {
        double a = rec->accel_m_s2[i] * f;
        if (!isfinite(a))
            return rec_fail(L, 0, VB_ERANGE,
                            "sample %zu (%g %s) is out of range after conversion to m/s2", i + 1,
                            rec->accel_m_s2[i], vb_units_name(rec->file_units));
        rec->accel_m_s2[i] = a;
    }
    return VB_OK;
}

int vb_record_parse(const char *text, size_t len, const char *name, const vb_record_opts *opts,
                    vb_record *rec, vb_error *err)
{
    vb_record_opts o = opts ? *opts : vb_record_opts_default();
    memset(rec, 0, sizeof *rec);
    rec_lines L;
    rec_lines_init(&L, text, len, name, err);
    if (o.column < 1) return rec_fail(&L, 0, VB_EINVAL, "column must be >= 1");
    rec->format = o.format == VB_RECORD_AUTO ? detect(text, len) : o.format;
    int s;
    switch (rec->format) {
    case VB_RECORD_AT2:
        s = rec_read_at2(&L, &o, rec);
        break;
    case VB_RECORD_ESM:
        s = rec_read_esm(&L, &o, rec);
        break;
    case VB_RECORD_SMC:
        s = rec_read_smc(&L, &o, rec);
        break;
    default:
        s = rec_read_text(&L, &o, rec);
        break;
    }
    if (!s) s = finish(&L, &o, rec);
    if (s) vb_record_free(rec);
    return s;
}

int vb_record_read(const char *path, const vb_record_opts *opts, vb_record *rec, vb_error *err)
{
    char *text = NULL;
    size_t len = 0;
    memset(rec, 0, sizeof *rec);
    int s = vb_file_read(path, &text, &len, err);
    if (s) return s;
    s = vb_record_parse(text, len, path, opts, rec, err);
    free(text);
    return s;
}

void vb_record_free(vb_record *rec)
{
    if (!rec) return;
    free(rec->accel_m_s2);
    rec->accel_m_s2 = NULL;
    rec->n = 0;
}

double vb_units_to_m_s2(vb_accel_units units)
{
    switch (units) {
    case VB_UNITS_G:
        return VB_G_STANDARD;
    case VB_UNITS_M_S2:
        return 1.0;
    case VB_UNITS_GAL:
        return 0.01;
    default:
        return 0.0;
    }
}

const char *vb_units_name(vb_accel_units units)
{
    switch (units) {
    case VB_UNITS_G:
        return "g";
    case VB_UNITS_M_S2:
        return "m/s2";
    case VB_UNITS_GAL:
        return "gal";
    default:
        return "auto";
    }
}

int vb_units_parse(const char *s, vb_accel_units *units, vb_error *err)
{
    if (!strcmp(s, "g"))
        *units = VB_UNITS_G;
    else if (!strcmp(s, "m/s2") || !strcmp(s, "m/s^2"))
        *units = VB_UNITS_M_S2;
    else if (!strcmp(s, "gal") || !strcmp(s, "cm/s2") || !strcmp(s, "cm/s^2"))
        *units = VB_UNITS_GAL;
    else
        return vb_error_set(err, VB_EINVAL, "units must be g, m/s2 or gal, not '%s'", s);
    return VB_OK;
}

const char *vb_record_format_name(vb_record_format format)
{
    switch (format) {
    case VB_RECORD_AT2:
        return "AT2";
    case VB_RECORD_ESM:
        return "ESM";
    case VB_RECORD_SMC:
        return "SMC";
    case VB_RECORD_TEXT:
        return "text";
    default:
        return "auto";
    }
}
