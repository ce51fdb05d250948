/*
 * table_csv.c: two-column numeric CSV tables (time, value) for tabulated loads.
 *
 * Each cell is parsed with strtod and an end check (surrounding blanks are
 * allowed), so "1.5x" or "nan" is an error naming its line.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "vibra/io/load_io.h"
#include "io/file_impl.h"
#include "io/text_lines_impl.h"
#include "io/yaml_impl.h"

/* Parse one cell [s, e) as a finite number. Returns 1 on success. */
static int cell_number(const char *s, const char *e, double *out)
{
    while (s < e && isspace((unsigned char)*s))
        s++;
    while (e > s && isspace((unsigned char)e[-1]))
        e--;
    if (s == e) return 0;
    char buf[128];
    size_t n = (size_t)(e - s);
    if (n >= sizeof buf) return 0;
    memcpy(buf, s, n);
    buf[n] = '\0';
    char *end = NULL;
    errno = 0;
    double v = strtod(buf, &end);
    if (end != buf + n || !isfinite(v)) return 0; /* ERANGE on underflow: still a number */
    *out = v;
    return 1;
}

typedef struct table {
    double *t, *v;
    size_t n, cap_t, cap_v;
    int header; /* a header row was seen */
} table;

static int push(table *tb, double t, double v)
{
    void *pt = tb->t, *pv = tb->v;
    if (vb_util_grow(&pt, &tb->cap_t, tb->n + 1, sizeof(double))) return VB_ENOMEM;
    tb->t = pt;
    if (vb_util_grow(&pv, &tb->cap_v, tb->n + 1, sizeof(double))) return VB_ENOMEM;
    tb->v = pv;
    tb->t[tb->n] = t;
    tb->v[tb->n++] = v;
    return VB_OK;
}

static int fail_line(vb_error *err, const char *path, long line, int status, const char *msg)
{
    vb_error_set(err, status, "%s", msg);
    vb_error_locate(err, path, line, 0, NULL);
    return status;
}

/* One line [s, e) without its newline. */
static int parse_row(table *tb, const char *s, const char *e, const char *path, long line,
                     vb_error *err)
{
    const char *p = s;
    while (p < e && isspace((unsigned char)*p))
        p++;
    if (p == e || *p == '#') return VB_OK;
    const char *comma = memchr(s, ',', (size_t)(e - s));
    double t, v;
    int ok_t = cell_number(s, comma ? comma : e, &t);
    if (!ok_t && tb->n == 0 && !tb->header) { /* the first non-comment row names columns */
        tb->header = 1;
        return VB_OK;
    }
    if (!comma || memchr(comma + 1, ',', (size_t)(e - comma - 1)))
        return fail_line(err, path, line, VB_EPARSE, "expected two columns: t_s,value");
    if (!ok_t || !cell_number(comma + 1, e, &v))
        return fail_line(err, path, line, VB_EPARSE, "cell is not a finite number");
    if (tb->n > 0 && !(t > tb->t[tb->n - 1]))
        return fail_line(err, path, line, VB_EMODEL, "time must increase from row to row");
    if (push(tb, t, v)) return vb_error_set(err, VB_ENOMEM, "out of memory");
    return VB_OK;
}

int vb_table_read_csv(const char *path, double **t, double **v, size_t *n, vb_error *err)
{
    *t = *v = NULL;
    *n = 0;
    char *text = NULL;
    size_t len = 0;
    int s = vb_file_read(path, &text, &len, err);
    if (s) return s;
    table tb = {0};
    long line = 1;
    for (const char *p = text; s == VB_OK && p < text + len; line++) {
        const char *e = memchr(p, '\n', (size_t)(text + len - p));
        if (!e) e = text + len;
        const char *ee = (e > p && e[-1] == '\r') ? e - 1 : e;
        s = parse_row(&tb, p, ee, path, line, err);
        p = e + 1;
    }
    free(text);
    if (s == VB_OK && tb.n == 0) s = fail_line(err, path, 0, VB_EPARSE, "no data rows");
    if (s) {
        free(tb.t);
        free(tb.v);
        return s;
    }
    *t = tb.t;
    *v = tb.v;
    *n = tb.n;
    return VB_OK;
}
