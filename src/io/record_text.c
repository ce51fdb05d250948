/*
 * record_text.c: one- or multi-column text and CSV records, SCEC BBP files
 * (vibra/io/record_read.h).
 *
 * Header: lines starting with '#' or '%' anywhere, and the non-numeric lines
 * before the first row of numbers. It is searched for "dt = VALUE" (or
 * "dt: VALUE") and for units; the last header line is also split into column
 * names, and the name of the chosen column is searched for units first (so
 * "time,acc (g)" and "# Time (s), NS (cm/s), ..." work); a name in vibra's
 * style (t_s,acc_g) states them outright, and a column can be chosen by name. A first row "NPTS DT"
 * followed by one-column rows is the eqsig layout. Every data row must have
 * the same number of values.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/record_impl.h"
#include "vibra/io/freq_table.h"
#include "vibra/io/signal_io.h"

typedef struct text_state {
    double dt_hint;       /* from "dt=" in the header, 0 if none */
    vb_accel_units units; /* from the header text */
    int accel;            /* the header mentions an acceleration */
    const char *names;    /* last header line (column names) */
    size_t names_n;
    long names_line; /* its line number */
    size_t ncols;    /* values per data row, 0 before the first */
    long first_line; /* line of the first data row */
    rec_buf t, a;    /* time column (if any) and the chosen column */
} text_state;

static int is_comment(const char *s, size_t n)
{
    while (n > 0 && isspace((unsigned char)*s))
        s++, n--;
    return n > 0 && (*s == '#' || *s == '%');
}

static void dt_hint(const char *s, size_t n, double *dt)
{
    for (const char *p = s; (p = rec_find(p, (size_t)(s + n - p), "dt"));) {
        int word = p == s || !isalnum((unsigned char)p[-1]);
        const char *q = p + 2, *end = s + n;
        while (q < end && *q == ' ')
            q++;
        if (word && q < end && (*q == '=' || *q == ':')) {
            double v;
            size_t count = 0, bad = 0;
            const char *e = ++q;
            while (e < end && *e != ',' && *e != ';')
                e++;
            while (q < e && *q == ' ')
                q++;
            const char *f = q;
            while (f < e && *f != ' ' && *f != '\t')
                f++;
            if (!rec_scan(q, (size_t)(f - q), &v, 1, &count, &bad) && count == 1 && v > 0) {
                *dt = v;
                return;
            }
        }
        p += 2;
    }
}

static void header(text_state *st, const char *s, size_t n, long line)
{
    st->names_line = line;
    if (st->dt_hint == 0) dt_hint(s, n, &st->dt_hint);
    if (rec_find(s, n, "accel")) st->accel = 1;
    st->names = s;
    st->names_n = n;
}

/* Name of header column col (0-based, counting the time column) into buf,
 * trimmed of blanks and quotes; 0 if the header has no such column. */
static int column_name(const text_state *st, size_t col, char *buf, size_t n)
{
    if (!st->names) return VB_UNITS_AUTO; /* no header line */
    const char *s = st->names, *end = st->names + st->names_n;
    for (size_t c = 0; s && s <= end; c++) {
        const char *e = memchr(s, ',', (size_t)(end - s));
        if (!e) e = end;
        if (c == col) {
            const char *a = s, *b = e;
            while (a < b && (isspace((unsigned char)*a) || *a == '"'))
                a++;
            while (b > a && (isspace((unsigned char)b[-1]) || b[-1] == '"'))
                b--;
            snprintf(buf, n, "%.*s", (int)(b - a), a);
            return 1;
        }
        if (e == end) break;
        s = e + 1;
    }
    return 0;
}

/* Units of column col: from its name in vibra's style (acc_g), else from the
 * header text of its name; VB_EINVAL when the name states a unit that is no
 * acceleration. */
static int column_units(rec_lines *L, const text_state *st, size_t col, vb_accel_units *units)
{
    char name[128], unit[VB_SIGNAL_UNIT_MAX];
    *units = VB_UNITS_AUTO;
    if (!column_name(st, col, name, sizeof name)) return VB_OK;
    if (!vb_column_unit(name, unit, sizeof unit)) {
        *units = rec_units_hint(name, strlen(name), st->accel);
        return VB_OK;
    }
    if (vb_units_parse(unit, units, NULL) == VB_OK) return VB_OK;
    *units = VB_UNITS_AUTO;
    return rec_fail(L, st->names_line, VB_EINVAL,
                    "column '%s' holds %s, not an acceleration: choose an acceleration column "
                    "(--column NAME, e.g. one ending in _m_s2 or _g)",
                    name, unit);
}

/* The 1-based value column named name (time column not counted). */
static int find_column(rec_lines *L, const text_state *st, const char *name, size_t *col)
{
    char buf[128];
    for (size_t c = 1; column_name(st, c, buf, sizeof buf); c++)
        if (strcmp(buf, name) == 0) {
            *col = c;
            return VB_OK;
        }
    return rec_fail(L, L->line, VB_EINVAL, "no column '%s' in the header row", name);
}

static int data_row(rec_lines *L, text_state *st, const char *s, size_t n, size_t *colp)
{
    size_t col = *colp;
    double v[64];
    size_t k = 0, bad = 0;
    if (rec_scan(s, n, v, 64, &k, &bad))
        return rec_fail(L, L->line, VB_EPARSE, "character %zu: not a number: '%.*s'", bad + 1,
                        rec_token_len(s + bad, n - bad), s + bad);
    if (k > 64) return rec_fail(L, L->line, VB_EPARSE, "more than 64 columns");
    if (st->ncols == 0) {
        st->ncols = k;
        st->first_line = L->line;
        if (k > 1 && col >= k)
            return rec_fail(L, L->line, VB_EINVAL, "column %zu asked for, the rows have %zu", col,
                            k - 1);
    } else if (k != st->ncols) {
        return rec_fail(L, L->line, VB_EPARSE, "%zu values, the rows before have %zu", k,
                        st->ncols);
    }
    int bad_mem =
        k == 1 ? rec_push(&st->a, v[0]) : rec_push(&st->t, v[0]) || rec_push(&st->a, v[col]);
    return bad_mem ? rec_fail(L, L->line, VB_ENOMEM, "out of memory") : VB_OK;
}

/* eqsig: "NPTS DT" as the first row, one value per row after it. */
static int npts_dt_row(text_state *st, double *npts)
{
    if (st->ncols != 2 || st->a.n != 1) return 0;
    double n0 = st->t.v[0], dt = st->a.v[0];
    return n0 >= 2 && n0 == floor(n0) && dt > 0 && (*npts = n0, 1);
}

static int read_rows(rec_lines *L, text_state *st, const vb_record_opts *o, size_t *col, int *eqsig,
                     double *npts)
{
    const char *s;
    size_t n;
    while (rec_next_line(L, &s, &n)) {
        if (rec_blank(s, n)) continue;
        if (is_comment(s, n) || (st->ncols == 0 && !rec_numeric(s, n))) {
            header(st, s, n, L->line);
            continue;
        }
        if (st->ncols == 0 && o->column_name) {
            int r = find_column(L, st, o->column_name, col);
            if (r) return r;
        }
        if (st->ncols == 2 && st->a.n == 1 && rec_numeric(s, n)) {
            double v[2];
            size_t k = 0, bad = 0;
            if (!rec_scan(s, n, v, 2, &k, &bad) && k == 1 && npts_dt_row(st, npts)) {
                *eqsig = 1;
                st->dt_hint = st->a.v[0];
                st->ncols = 1;
                st->t.n = st->a.n = 0;
            }
        }
        int r = data_row(L, st, s, n, col);
        if (r) return r;
    }
    return VB_OK;
}

static int time_step(rec_lines *L, const text_state *st, const vb_record_opts *o, double *dt)
{
    size_t n = st->a.n;
    if (st->ncols == 1) {
        *dt = o->dt_s > 0 ? o->dt_s : st->dt_hint;
        if (!(*dt > 0))
            return rec_fail(L, st->first_line, VB_EINVAL,
                            "one column and no time step: give dt (the header has no 'dt=')");
        return VB_OK;
    }
    if (o->dt_s > 0)
        return rec_fail(L, st->first_line, VB_EINVAL,
                        "the file has a time column; dt is only for one-column files");
    const double *t = st->t.v;
    *dt = (t[n - 1] - t[0]) / (double)(n - 1);
    if (!(*dt > 0)) return rec_fail(L, st->first_line, VB_EPARSE, "time does not increase");
    for (size_t i = 0; i < n; i++)
        if (fabs(t[i] - t[0] - (double)i * *dt) > 0.01 * *dt)
            return rec_fail(L, st->first_line + (long)i, VB_EPARSE,
                            "time %g is off the uniform step %g (1 %% tolerance)", t[i], *dt);
    return VB_OK;
}

int rec_read_text(rec_lines *L, const vb_record_opts *o, vb_record *rec)
{
    text_state st = {0};
    int eqsig = 0;
    double npts = 0;
    size_t col = o->column;
    int s = read_rows(L, &st, o, &col, &eqsig, &npts);
    if (!s && st.a.n < 2) s = rec_fail(L, L->line, VB_EPARSE, "fewer than 2 rows of numbers");
    if (!s && eqsig && (double)st.a.n != npts)
        s = rec_fail(L, L->line, VB_EPARSE, "truncated: NPTS %g in the header, %zu values", npts,
                     st.a.n);
    char first[128];
    if (!s && st.ncols > 1 && column_name(&st, 0, first, sizeof first) &&
        vb_freq_column_name(first))
        s = rec_fail(L, st.names_line, VB_EPARSE,
                     "column 1 is '%s': a frequency table (rows are frequencies), not a record",
                     first);
    double dt = 0;
    if (!s) s = time_step(L, &st, o, &dt);
    if (!s) {
        if (o->units == VB_UNITS_AUTO)
            s = column_units(L, &st, st.ncols == 1 ? 0 : col, &rec->file_units);
        if (!s && rec->file_units == VB_UNITS_AUTO) {
            rec_lines H;
            rec_lines_init(&H, L->text, L->len, L->name, NULL);
            const char *h;
            size_t hn;
            while (rec->file_units == VB_UNITS_AUTO && rec_next_line(&H, &h, &hn) &&
                   H.line < st.first_line)
                rec->file_units = rec_units_hint(h, hn, st.accel);
        }
        rec->n = st.a.n;
        rec->accel_m_s2 = st.a.v;
        rec->dt_s = dt;
        st.a.v = NULL;
    }
    free(st.t.v);
    free(st.a.v);
    return s;
}
