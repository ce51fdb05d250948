/*
 * frfset_csv.c: one FRF from the CSV that `vibra frf-estimate` or
 * `vibra frf --no-refine` writes (vibra/io/frfset_io.h), the DOF-label and
 * kind parsers, and the reader dispatch by extension.
 *
 * Layout: comment lines (#) first, then a header row naming the columns,
 * then one numeric row per line. The columns are found by name: freq_hz;
 * re and im, or h1_re and h1_im, or h2_re and h2_im; coherence if present.
 * The comment lines of `vibra frf` ("# receptance, input A, output B, ..."
 * and "# abs in m/N, ...") give the kind, the labels and the unit; that of
 * `vibra frf-estimate` ("... H1 = Gxy/Gxx in (m/s^2)/(N), ...") the unit and
 * from it the kind. The grid must be uniform: the first step sets the
 * spacing and a later step off it by more than 1e-6 of it is refused at its
 * line (the refined grid of `vibra frf` ends there: --no-refine).
 */
#include "io/frfset_impl.h"
#include "io/text_lines_impl.h"
#include "vibra/base/alloc.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define GRID_RTOL 1e-6
#define MAX_COLS  32

int frfset_fail(vb_error *err, int status, const char *file, long line, const char *key,
                const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vb_error_vset(err, status, fmt, ap);
    va_end(ap);
    vb_error_locate(err, file, line, 0, key);
    return status;
}

vb_frfset_read_opts vb_frfset_read_opts_default(void)
{
    vb_frfset_read_opts o = {NULL, NULL, VB_FRF_KIND_UNKNOWN};
    return o;
}

int vb_dof_label_parse(const char *s, vb_dof_label *d, vb_error *err)
{
    memset(d, 0, sizeof *d);
    size_t n = strlen(s), cut = n;
    for (size_t i = n; i-- > 1;)
        if (s[i] == '+' || s[i] == '-') {
            int dir;
            if (vb_dof_dir_parse(s + i, &dir, NULL) == VB_OK) {
                cut = i;
                d->dir = dir;
            }
            break;
        }
    int bare = 0; /* the whole text a signed direction: no point */
    if ((s[0] == '+' || s[0] == '-') && vb_dof_dir_parse(s, &bare, NULL) == VB_OK) cut = 0;
    if (cut == 0 || cut >= VB_DOF_NAME_MAX)
        return vb_error_set(err, VB_EINVAL,
                            "DOF '%s': need a point name of 1 to %d characters "
                            "and an optional direction (+X, -Z, +RY, ...)",
                            s, VB_DOF_NAME_MAX - 1);
    memcpy(d->point, s, cut);
    d->point[cut] = '\0';
    return VB_OK;
}

vb_frf_kind vb_frf_kind_from_text(const char *s)
{
    char t[128];
    size_t k = 0;
    for (; *s && k + 1 < sizeof t; s++)
        if (*s != '(' && *s != ')' && !isspace((unsigned char)*s))
            t[k++] = (char)tolower((unsigned char)*s);
    t[k] = '\0';
    static const struct {
        const char *w;
        vb_frf_kind kind;
    } words[] = {
        {"accelerance", VB_FRF_KIND_ACCELERANCE}, {"inertance", VB_FRF_KIND_ACCELERANCE},
        {"mobility", VB_FRF_KIND_MOBILITY},       {"receptance", VB_FRF_KIND_RECEPTANCE},
        {"compliance", VB_FRF_KIND_RECEPTANCE},   {"m/s^2/n", VB_FRF_KIND_ACCELERANCE},
        {"m/s2/n", VB_FRF_KIND_ACCELERANCE},      {"g/n", VB_FRF_KIND_ACCELERANCE},
        {"m/s/n", VB_FRF_KIND_MOBILITY},          {"m/n", VB_FRF_KIND_RECEPTANCE},
    };
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++) {
        const char *p = strstr(t, words[i].w);
        if (!p) continue;
        /* a unit must stand alone: "mm/s/n" is not "m/s/n" with a prefix we know */
        if (words[i].w[1] == '/' || words[i].w[1] == '\0') {
            if (p != t && isalpha((unsigned char)p[-1]) && p[-1] != 'm') continue;
        }
        return words[i].kind;
    }
    return VB_FRF_KIND_UNKNOWN;
}

typedef struct csv_meta {
    vb_frf_kind kind;
    char unit[32];
    char input[VB_DOF_NAME_MAX], output[VB_DOF_NAME_MAX];
} csv_meta;

/* "text, input A, output B, ..." / "abs in UNIT, ..." / "... in UNIT, ..." */
static void comment(const char *s, size_t n, csv_meta *m)
{
    char t[512];
    size_t k = n < sizeof t - 1 ? n : sizeof t - 1;
    memcpy(t, s, k);
    t[k] = '\0';
    for (char *p = strtok(t + 1, ","); p; p = strtok(NULL, ",")) {
        while (isspace((unsigned char)*p))
            p++;
        char *e = p + strlen(p);
        while (e > p && isspace((unsigned char)e[-1]))
            *--e = '\0';
        if (strncmp(p, "input ", 6) == 0)
            snprintf(m->input, sizeof m->input, "%s", p + 6);
        else if (strncmp(p, "output ", 7) == 0)
            snprintf(m->output, sizeof m->output, "%s", p + 7);
        else {
            const char *in = strstr(p, " in ");
            if (in && !m->unit[0] && strncmp(p, "phase", 5) != 0) {
                in += 4;
                size_t u = strcspn(in, " ;");
                snprintf(m->unit, sizeof m->unit, "%.*s", (int)u, in);
            }
            if (m->kind == VB_FRF_KIND_UNKNOWN) {
                vb_frf_kind kd = vb_frf_kind_from_text(p);
                if (kd != VB_FRF_KIND_UNKNOWN && !strstr(p, " in ")) m->kind = kd;
            }
        }
    }
}

typedef struct csv_cols {
    int f, re, im, coh, n;
} csv_cols;

static int find_cols(const char *s, size_t n, csv_cols *c)
{
    c->f = c->re = c->im = c->coh = -1;
    c->n = 0;
    char t[1024];
    size_t k = n < sizeof t - 1 ? n : sizeof t - 1;
    memcpy(t, s, k);
    t[k] = '\0';
    for (char *p = strtok(t, ",;\t"); p && c->n < MAX_COLS; p = strtok(NULL, ",;\t"), c->n++) {
        while (isspace((unsigned char)*p))
            p++;
        size_t l = strcspn(p, " \r");
        p[l] = '\0';
        if (!strcmp(p, "freq_hz") || !strcmp(p, "frequency_hz") || !strcmp(p, "freq"))
            c->f = c->n;
        else if (!strcmp(p, "re") || !strcmp(p, "h1_re") || !strcmp(p, "h2_re") ||
                 !strcmp(p, "h_re"))
            c->re = c->n;
        else if (!strcmp(p, "im") || !strcmp(p, "h1_im") || !strcmp(p, "h2_im") ||
                 !strcmp(p, "h_im"))
            c->im = c->n;
        else if (!strcmp(p, "coherence"))
            c->coh = c->n;
    }
    return c->f >= 0 && c->re >= 0 && c->im >= 0;
}

typedef struct csv_rows {
    rec_buf f, re, im, coh;
} csv_rows;

static void rows_free(csv_rows *r)
{
    free(r->f.v);
    free(r->re.v);
    free(r->im.v);
    free(r->coh.v);
}

static int grid_step(rec_lines *L, const rec_buf *f, double x)
{
    size_t n = f->n;
    if (n >= 1 && !(x > f->v[n - 1]))
        return rec_fail(L, L->line, VB_EINVAL,
                        "frequency %.9g Hz does not increase (after %.9g Hz)", x, f->v[n - 1]);
    if (n < 2) return VB_OK;
    double df = f->v[1] - f->v[0], step = x - f->v[n - 1];
    if (fabs(step - df) <= GRID_RTOL * df + 1e-12 * fabs(x)) return VB_OK;
    return rec_fail(L, L->line, VB_EINVAL,
                    "frequency grid is not uniform here (%.9g Hz after %.9g Hz; spacing %.9g Hz "
                    "expected): FRF sets need a uniform grid; `vibra frf` refines its grid around "
                    "resonances unless given --no-refine",
                    x, f->v[n - 1], df);
}

static int read_rows(rec_lines *L, csv_meta *m, csv_rows *r, long *first)
{
    const char *s;
    size_t n;
    csv_cols c = {-1, -1, -1, -1, 0};
    int have_header = 0;
    while (rec_next_line(L, &s, &n)) {
        if (rec_blank(s, n)) continue;
        if (!have_header && s[0] == '#') {
            comment(s, n, m);
            continue;
        }
        if (!have_header) {
            if (!find_cols(s, n, &c))
                return rec_fail(L, L->line, VB_EPARSE,
                                "the header row must name freq_hz and re, im (vibra frf "
                                "--no-refine) or h1_re, h1_im / h2_re, h2_im (vibra "
                                "frf-estimate)");
            have_header = 1;
            continue;
        }
        double v[MAX_COLS];
        size_t cnt = 0, bad = 0;
        if (rec_scan(s, n, v, MAX_COLS, &cnt, &bad)) {
            while (bad > 0 && !strchr(",; \t", s[bad - 1]))
                bad--; /* the token's start */
            return rec_fail(L, L->line, VB_EPARSE, "'%.*s' is not a finite number",
                            rec_token_len(s + bad, n - bad), s + bad);
        }
        if (cnt != (size_t)c.n)
            return rec_fail(L, L->line, VB_EPARSE, "%zu values where the header names %d columns",
                            cnt, c.n);
        if (r->f.n == 0) *first = L->line;
        int st = grid_step(L, &r->f, v[c.f]);
        if (st) return st;
        if (rec_push(&r->f, v[c.f]) || rec_push(&r->re, v[c.re]) || rec_push(&r->im, v[c.im]) ||
            (c.coh >= 0 && rec_push(&r->coh, v[c.coh])))
            return vb_error_set(L->err, VB_ENOMEM, "out of memory");
    }
    if (!have_header) return rec_fail(L, 0, VB_EPARSE, "no header row (freq_hz,re,im,...)");
    if (r->f.n < 2) return rec_fail(L, 0, VB_EPARSE, "an FRF needs at least 2 frequency lines");
    return VB_OK;
}

static int label(const char *given, const char *from_file, vb_dof_label *d, const char *path,
                 const char *key, vb_error *err)
{
    const char *s = given ? given : from_file[0] ? from_file : "1";
    if (vb_dof_label_parse(s, d, err) == VB_OK) return VB_OK;
    vb_error_locate(err, path, 0, 0, key);
    return err ? err->status : VB_EINVAL;
}

int frfset_csv_read(const char *path, const vb_frfset_read_opts *o, vb_frfset **out,
                    frfset_lines *lines, vb_error *err)
{
    *out = NULL;
    rec_lines L;
    char *text = NULL;
    csv_meta m;
    memset(&m, 0, sizeof m);
    m.kind = VB_FRF_KIND_UNKNOWN;
    csv_rows r;
    memset(&r, 0, sizeof r);
    long first = 0;
    int st = rec_lines_open(&L, path, &text, err);
    if (!st) st = read_rows(&L, &m, &r, &first);
    vb_frfset *set = NULL;
    if (!st) st = vb_frfset_create(r.f.n, 1, 1, &set, err);
    if (!st) st = label(o ? o->response : NULL, m.output, &set->out[0], path, "response", err);
    if (!st) st = label(o ? o->reference : NULL, m.input, &set->ref[0], path, "reference", err);
    if (!st && r.coh.n == r.f.n && !(set->coherence = vb_malloc(r.f.n * sizeof(double))))
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (!st) {
        memcpy(set->freq_hz, r.f.v, r.f.n * sizeof(double));
        memcpy(set->re, r.re.v, r.f.n * sizeof(double));
        memcpy(set->im, r.im.v, r.f.n * sizeof(double));
        if (set->coherence) memcpy(set->coherence, r.coh.v, r.f.n * sizeof(double));
        snprintf(set->unit, sizeof set->unit, "%s", m.unit);
        set->kind = o && o->kind != VB_FRF_KIND_UNKNOWN ? o->kind
                    : m.kind != VB_FRF_KIND_UNKNOWN     ? m.kind
                                                        : vb_frf_kind_from_text(m.unit);
        if (set->freq_hz[0] < 0)
            st = frfset_fail(err, VB_EINVAL, path, first, "freq_hz", "negative frequency %g Hz",
                             set->freq_hz[0]);
    }
    if (lines) {
        lines->first = first;
        lines->per_row = 1;
    }
    rows_free(&r);
    free(text);
    if (st)
        vb_frfset_free(set);
    else
        *out = set;
    return st;
}

int vb_frfset_read_csv(const char *path, const vb_frfset_read_opts *opts, vb_frfset **out,
                       vb_error *err)
{
    return frfset_csv_read(path, opts, out, NULL, err);
}

static int has_ext(const char *path, const char *ext)
{
    size_t n = strlen(path), e = strlen(ext);
    return n > e && strcasecmp(path + n - e, ext) == 0;
}

int vb_frfset_read(const char *path, const vb_frfset_read_opts *opts, vb_frfset **out,
                   vb_frfset_read_info *info, vb_error *err)
{
    if (info) memset(info, 0, sizeof *info);
    if (has_ext(path, ".yaml") || has_ext(path, ".yml"))
        return vb_frfset_read_manifest(path, opts, out, err);
    if (has_ext(path, ".uff") || has_ext(path, ".unv"))
        return vb_frfset_read_uff(path, opts, out, info, err);
    return vb_frfset_read_csv(path, opts, out, err);
}
