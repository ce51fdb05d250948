/*
 * record_read.c: reading ground-motion records (vibra/io/record_read.h):
 * format detection, unit conversion, and the helpers the format readers share
 * (record_impl.h); lines and numbers come from text_lines.c.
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
