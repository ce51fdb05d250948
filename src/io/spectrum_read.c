/*
 * spectrum_read.c: design-spectrum CSV and plain number lists
 * (vibra/io/spectrum_read.h), on the text readers' line and number helpers (text_lines.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/text_lines_impl.h"
#include "vibra/io/spectrum_read.h"
#include "vibra/base/alloc.h"
#include "vibra/io/record_read.h"

/* Index of column `name` in the comma-separated header, -1 if absent. */
static long column_of(const char *s, size_t n, const char *name)
{
    size_t m = strlen(name);
    const char *end = s + n;
    for (long c = 0; s <= end; c++) {
        const char *e = memchr(s, ',', (size_t)(end - s));
        if (!e) e = end;
        const char *a = s, *b = e;
        while (a < b && (*a == ' ' || *a == '"'))
            a++;
        while (b > a && (b[-1] == ' ' || b[-1] == '"'))
            b--;
        if ((size_t)(b - a) == m && memcmp(a, name, m) == 0) return c;
        if (e == end) break;
        s = e + 1;
    }
    return -1;
}

typedef struct sp_rows {
    rec_buf t, a, z;
} sp_rows;

static int read_rows(rec_lines *L, sp_rows *r, long ct, long ca, long cz)
{
    const char *s;
    size_t n;
    double v[64];
    while (rec_next_line(L, &s, &n)) {
        if (rec_blank(s, n) || s[0] == '#') continue;
        size_t k = 0, bad = 0;
        if (rec_scan(s, n, v, 64, &k, &bad))
            return rec_fail(L, L->line, VB_EPARSE, "character %zu: not a number", bad + 1);
        long need = ct > ca ? ct : ca;
        if (cz > need) need = cz;
        if ((long)k <= need || k > 64)
            return rec_fail(L, L->line, VB_EPARSE, "%zu values, expected at least %ld", k,
                            need + 1);
        if (rec_push(&r->t, v[ct]) || rec_push(&r->a, v[ca]) ||
            rec_push(&r->z, cz >= 0 ? v[cz] : -1))
            return rec_fail(L, L->line, VB_ENOMEM, "out of memory");
    }
    return VB_OK;
}

static int cmp_pair(const void *x, const void *y)
{
    const double *a = x, *b = y;
    return (a[0] > b[0]) - (a[0] < b[0]);
}

/* The distinct dampings of the rows, "0.02, 0.05", into buf. */
static void dampings(const sp_rows *r, char *buf, size_t n)
{
    buf[0] = '\0';
    for (size_t i = 0; i < r->z.n; i++) {
        if (r->z.v[i] < 0) continue; /* no damping column */
        int seen = 0;
        for (size_t j = 0; j < i && !seen; j++)
            seen = fabs(r->z.v[j] - r->z.v[i]) <= 1e-9;
        size_t len = strlen(buf);
        if (!seen && len + 32 < n)
            snprintf(buf + len, n - len, "%s%g", len ? ", " : "damping ", r->z.v[i]);
    }
    if (!buf[0]) snprintf(buf, n, "%zu rows", r->t.n);
}

/* Keep the rows of damping zeta, sorted by period. */
static int select_rows(rec_lines *L, sp_rows *r, double zeta, double **t, double **a, size_t *n)
{
    double z0 = r->z.n ? r->z.v[0] : -1;
    double *pairs = vb_malloc(2 * (r->t.n + 1) * sizeof *pairs);
    if (!pairs) return rec_fail(L, 0, VB_ENOMEM, "out of memory");
    size_t m = 0;
    for (size_t i = 0; i < r->t.n; i++) {
        if (zeta < 0 && fabs(r->z.v[i] - z0) > 1e-9) {
            free(pairs);
            return rec_fail(L, 0, VB_EINVAL, "the spectrum has several dampings: choose one");
        }
        if (zeta >= 0 && z0 >= 0 && fabs(r->z.v[i] - zeta) > 1e-9) continue;
        pairs[2 * m] = r->t.v[i];
        pairs[2 * m + 1] = r->a.v[i];
        m++;
    }
    if (m < 2) {
        free(pairs);
        char have[256];
        dampings(r, have, sizeof have);
        return rec_fail(L, 0, VB_EINVAL,
                        "fewer than 2 spectrum rows for damping %g (the file has %s)", zeta, have);
    }
    qsort(pairs, m, 2 * sizeof *pairs, cmp_pair);
    *t = vb_malloc(m * sizeof **t);
    *a = vb_malloc(m * sizeof **a);
    if (!*t || !*a) {
        free(pairs);
        return rec_fail(L, 0, VB_ENOMEM, "out of memory");
    }
    for (size_t i = 0; i < m; i++)
        (*t)[i] = pairs[2 * i], (*a)[i] = pairs[2 * i + 1];
    *n = m;
    free(pairs);
    return VB_OK;
}

/* PSA column names in vibra's style and their factor to m/s^2. */
static const struct {
    const char *name;
    double to_m_s2;
} psa_columns[] = {
    {"psa_m_s2", 1.0}, {"psa_g", VB_G_STANDARD}, {"psa_cm_s2", 0.01}, {"psa_gal", 0.01}};

static int header_row(rec_lines *L, long *ct, long *ca, long *cz, double *scale)
{
    const char *s;
    size_t n;
    while (rec_next_line(L, &s, &n)) {
        if (rec_blank(s, n) || s[0] == '#') continue;
        *ct = column_of(s, n, "period_s");
        *ca = -1;
        for (size_t i = 0; *ca < 0 && i < sizeof psa_columns / sizeof psa_columns[0]; i++)
            if ((*ca = column_of(s, n, psa_columns[i].name)) >= 0) *scale = psa_columns[i].to_m_s2;
        *cz = column_of(s, n, "damping");
        if (*ct < 0 || *ca < 0)
            return rec_fail(L, L->line, VB_EPARSE,
                            "header row must name the columns period_s and psa_m_s2 (or psa_g, "
                            "psa_cm_s2)");
        return VB_OK;
    }
    return rec_fail(L, L->line, VB_EPARSE, "no header row");
}

int vb_design_spectrum_read(const char *path, double zeta, double **t, double **a, size_t *n,
                            vb_error *err)
{
    *t = *a = NULL;
    *n = 0;
    char *text = NULL;
    rec_lines L;
    int s = rec_lines_open(&L, path, &text, err);
    if (s) return s;
    sp_rows r = {{0}, {0}, {0}};
    long ct = -1, ca = -1, cz = -1;
    double scale = 1.0;
    s = header_row(&L, &ct, &ca, &cz, &scale);
    if (!s) s = read_rows(&L, &r, ct, ca, cz);
    for (size_t i = 0; !s && i < r.a.n; i++)
        r.a.v[i] *= scale;
    if (!s) s = select_rows(&L, &r, zeta, t, a, n);
    if (s) {
        free(*t);
        free(*a);
        *t = *a = NULL;
    }
    free(r.t.v);
    free(r.a.v);
    free(r.z.v);
    free(text);
    return s;
}

int vb_numbers_read(const char *path, double **values, size_t *n, vb_error *err)
{
    *values = NULL;
    *n = 0;
    char *text = NULL;
    rec_lines L;
    int s = rec_lines_open(&L, path, &text, err);
    if (s) return s;
    rec_buf b = {0};
    const char *line;
    size_t ln;
    double v[64];
    while (!s && rec_next_line(&L, &line, &ln)) {
        if (rec_blank(line, ln) || line[0] == '#') continue;
        size_t k = 0, bad = 0;
        if (rec_scan(line, ln, v, 64, &k, &bad) || k > 64)
            s = rec_fail(&L, L.line, VB_EPARSE, "character %zu: not a number", bad + 1);
        for (size_t i = 0; !s && i < k; i++)
            if (rec_push(&b, v[i])) s = rec_fail(&L, L.line, VB_ENOMEM, "out of memory");
    }
    free(text);
    if (s) {
        free(b.v);
        return s;
    }
    *values = b.v;
    *n = b.n;
    return VB_OK;
}
