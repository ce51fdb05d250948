/*
 * signal_csv.c: the text/CSV signal backend (format rules in vibra/signal_io.h).
 *
 * The file is streamed in blocks of CSV_BLOCK bytes (fread into one buffer;
 * lines up to VB_FILE_MAX_LINE, 1 MiB), so its length is not bounded by
 * memory; "-" is standard input. Lines are cut in place in the buffer (the
 * newline becomes a NUL) and their numbers parsed where they lie with
 * vb_numconv_strtod (strtod's results, several times faster): a row of plain
 * numbers is parsed in one pass without splitting or copying; any row that
 * pass does not accept (quotes, odd spacing, a bad field) goes through the
 * general split, which gives the same values and names the fault. At open
 * it reads the header (if any)
 * and the first data rows ahead (up to CSV_AHEAD): they fix the separator and the column count and,
 * with a time column, fs from the time span of those rows (so a time column
 * printed with few decimals still gives fs to ~1e-6). Every error names the file, the line and the
 * column at fault. A table whose first column (after a time column) is a
 * frequency (freq_hz: vibra frf, spectrum, frf-estimate) is refused: its
 * rows are not samples.
 */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/file_impl.h"
#include "io/signal_impl.h"
#include "base/util_internal.h"
#include "vibra/base/numconv.h"
#include "vibra/io/freq_table.h"
#include "vibra/base/alloc.h"

#define CSV_MAX_COLS 4096
#define CSV_AHEAD    1024 /* rows read at open: fs from a fit over them */
#define CSV_BLOCK    ((size_t)1 << 20) /* bytes per fread */

struct csv_state {
    FILE *f;
    long line;    /* lines read so far */
    char sep;     /* ',', ';', '\t' or ' ' (any run of blanks) */
    size_t ncols; /* columns per row, time column included */
    int time_col; /* 1 if column 1 is time */
    char *text;   /* the current line (NUL-terminated, inside buf) */
    char *buf;    /* file bytes [beg, end) not yet cut into lines */
    size_t cap, beg, end;
    int eof;
    char *fields[CSV_MAX_COLS];
    double *pend; /* CSV_AHEAD rows of ncols, read ahead at open */
    long pend_line[CSV_AHEAD];
    size_t n_pend, pend_pos;
};

static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    char *e = s + strlen(s);
    while (e > s && isspace((unsigned char)e[-1]))
        *--e = '\0';
    if (e - s >= 2 && (*s == '"' || *s == '\'') && e[-1] == *s) {
        e[-1] = '\0';
        s++;
    }
    return s;
}

static int line_too_long(const char *path, long line, vb_error *err)
{
    vb_error_set(err, VB_ERANGE, "line longer than the limit of 1 MiB");
    vb_error_locate(err, path, line, 0, NULL);
    return VB_ERANGE;
}

/* Read the next block after the bytes still unused (moved to the front).
 * 0, or < 0 (a status, err set) for a read error. */
static int fill(struct csv_state *c, const char *path, vb_error *err)
{
    size_t left = c->end - c->beg;
    if (left) memmove(c->buf, c->buf + c->beg, left);
    c->beg = 0;
    c->end = left;
    if (c->cap - c->end < CSV_BLOCK + 1) {
        size_t ncap = c->end + CSV_BLOCK + 1;
        char *p = vb_realloc(c->buf, ncap);
        if (!p) return vb_error_set(err, VB_ENOMEM, "out of memory");
        c->buf = p;
        c->cap = ncap;
    }
    size_t got = fread(c->buf + c->end, 1, CSV_BLOCK, c->f);
    if (got == 0 && ferror(c->f)) {
        vb_error_set(err, VB_EIO, "read failed: %s", strerror(errno));
        vb_error_locate(err, path, 0, 0, NULL);
        return VB_EIO;
    }
    if (got == 0) c->eof = 1;
    c->end += got;
    return VB_OK;
}

/* Next line, cut in place (no line end) into c->text; 1, 0 at end of file,
 * < 0 (a status, err set) for a read error or an overlong line. */
static int raw_line(struct csv_state *c, const char *path, vb_error *err)
{
    int s0 = c->buf ? VB_OK : fill(c, path, err); /* the first block */
    if (s0) return s0;
    for (;;) {
        char *p = c->buf + c->beg;
        char *nl = c->end > c->beg ? memchr(p, '\n', c->end - c->beg) : NULL;
        size_t k = nl ? (size_t)(nl - p) : c->end - c->beg;
        if (k > VB_FILE_MAX_LINE) return line_too_long(path, c->line + 1, err);
        if (nl || (c->eof && k > 0)) {
            p[k] = '\0'; /* the newline, or the spare byte after the last block */
            c->beg += k + (nl ? 1 : 0);
            c->text = p;
            return 1;
        }
        if (c->eof) return 0;
        int s = fill(c, path, err);
        if (s) return s;
    }
}

/* Next non-blank, non-comment line into c->text; 0 at end of file, < 0 (a
 * status, err set) for a read error or an overlong line. */
static int next_line(struct csv_state *c, const char *path, vb_error *err)
{
    for (;;) {
        int k = raw_line(c, path, err);
        if (k <= 0) return k;
        c->line++;
        char *p = c->text;
        while (isspace((unsigned char)*p))
            p++;
        if (*p && *p != '#') return 1;
    }
}

static char guess_sep(const char *line)
{
    if (strchr(line, ',')) return ',';
    if (strchr(line, ';')) return ';';
    if (strchr(line, '\t')) return '\t';
    return ' ';
}

/* Split c->text into c->fields; returns the count (CSV_MAX_COLS + 1: too many). */
static size_t split(struct csv_state *c)
{
    size_t n = 0;
    char *p = c->text;
    if (c->sep == ' ') {
        for (char *tok = strtok(p, " \t\r\n"); tok; tok = strtok(NULL, " \t\r\n")) {
            if (n == CSV_MAX_COLS) return n + 1;
            c->fields[n++] = tok;
        }
        return n;
    }
    for (;;) {
        char *q = strchr(p, c->sep);
        if (q) *q = '\0';
        if (n == CSV_MAX_COLS) return n + 1;
        c->fields[n++] = trim(p);
        if (!q) break;
        p = q + 1;
    }
    return n;
}

static int parse_number(const char *field, double *v)
{
    char *end = NULL;
    errno = 0;
    *v = vb_numconv_strtod(field, &end);
    return end != field && *end == '\0' && (errno != ERANGE || isfinite(*v)); /* subnormal ok */
}

static const char *col_name(const vb_signal_reader *r, size_t j)
{
    struct csv_state *c = r->csv;
    if (c->time_col && j == 0) return "time";
    return r->names[j - (size_t)c->time_col];
}

static int is_blank(char ch)
{
    return ch == ' ' || ch == '\t' || ch == '\r';
}

/* The current line as ncols plain finite numbers between separators (and
 * blanks) into row, without changing the line: 1, or 0 when the line needs
 * the general split (it may still be a valid row, or hold the error to name).
 * Blanks skipped here are a subset of those split and trim skip, and a field
 * is taken only when the number is all of it, so what this accepts split
 * accepts with the same values. */
static int parse_row_fast(const struct csv_state *c, double *row)
{
    const char *p = c->text;
    for (size_t j = 0; j < c->ncols; j++) {
        char *end;
        errno = 0;
        double v = vb_numconv_strtod(p, &end);
        if (end == p || errno == ERANGE || !isfinite(v)) return 0;
        row[j] = v;
        const char *q = end;
        while (is_blank(*q))
            q++;
        if (j + 1 == c->ncols) return *q == '\0';
        if (c->sep == ' ') {
            if (q == end) return 0;
        } else if (*q++ != c->sep) {
            return 0;
        }
        p = q;
    }
    return 0;
}

/* Parse the current line's fields into row[0..ncols-1]. */
static int parse_row(vb_signal_reader *r, double *row, vb_error *err)
{
    struct csv_state *c = r->csv;
    if (parse_row_fast(c, row)) return VB_OK;
    size_t n = split(c);
    if (n != c->ncols)
        return vb_signal_fail_line(err, VB_EPARSE, r->path, c->line, NULL,
                                   "expected %zu columns, found %zu", c->ncols, n);
    for (size_t j = 0; j < n; j++) {
        if (!parse_number(c->fields[j], &row[j]))
            return vb_signal_fail_line(err, VB_EPARSE, r->path, c->line, col_name(r, j),
                                       "'%.40s' is not a number", c->fields[j]);
        if (!isfinite(row[j]))
            return vb_signal_fail_line(err, VB_EPARSE, r->path, c->line, col_name(r, j),
                                       "sample is not finite ('%.40s')", c->fields[j]);
    }
    return VB_OK;
}

static int is_time_name(const char *name)
{
    char low[16];
    size_t i = 0;
    for (; name[i] && i + 1 < sizeof low; i++)
        low[i] = (char)tolower((unsigned char)name[i]);
    low[i] = '\0';
    if (strncmp(low, "time", 4) == 0) return 1;
    return low[0] == 't' &&
           (low[1] == '\0' || low[1] == '_' || low[1] == '[' || low[1] == ' ' || low[1] == '(');
}

/* Header row (already split into n fields): column names. */
static int take_header(vb_signal_reader *r, size_t n, vb_error *err)
{
    struct csv_state *c = r->csv;
    c->ncols = n;
    c->time_col = n > 1 && is_time_name(c->fields[0]);
    const char *first = c->fields[c->time_col];
    if (vb_freq_column_name(first))
        return vb_signal_fail_line(err, VB_EPARSE, r->path, c->line, first,
                                   "a frequency table (rows are frequencies), not a time signal; "
                                   "vibra damping --method halfpower reads it");
    int s = vb_signal_reader_alloc_names(r, n - (size_t)c->time_col, err);
    for (size_t j = (size_t)c->time_col; !s && j < n; j++) {
        free(r->names[j - (size_t)c->time_col]);
        if (!(r->names[j - (size_t)c->time_col] = vb_util_strdup(c->fields[j])))
            s = vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return s;
}

/* First non-comment line: header or first data row; then read rows ahead. */
static int read_head(vb_signal_reader *r, vb_error *err)
{
    struct csv_state *c = r->csv;
    int k = next_line(c, r->path, err);
    if (k < 0) return k;
    if (k == 0)
        return vb_signal_fail_line(err, VB_EPARSE, r->path, c->line, NULL,
                                   "the file holds no samples");
    c->sep = guess_sep(c->text);
    size_t n = split(c);
    if (n > CSV_MAX_COLS)
        return vb_signal_fail_line(err, VB_EPARSE, r->path, c->line, NULL, "more than %d columns",
                                   CSV_MAX_COLS);
    double v;
    int header = !parse_number(c->fields[0], &v);
    int s = VB_OK;
    if (header) {
        if ((s = take_header(r, n, err))) return s;
    } else {
        c->ncols = n;
        if ((s = vb_signal_reader_alloc_names(r, n, err))) return s;
        c->pend_line[0] = c->line;
        if (!(c->pend = vb_malloc(CSV_AHEAD * n * sizeof(double))))
            return vb_error_set(err, VB_ENOMEM, "out of memory");
        for (size_t j = 0; j < n; j++)
            if (!parse_number(c->fields[j], &c->pend[j]) || !isfinite(c->pend[j]))
                return vb_signal_fail_line(err, VB_EPARSE, r->path, c->line, r->names[j],
                                           "'%.40s' is not a finite number", c->fields[j]);
        c->n_pend = 1;
    }
    if (!c->pend && !(c->pend = vb_malloc(CSV_AHEAD * c->ncols * sizeof(double))))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    while (c->n_pend < CSV_AHEAD && (k = next_line(c, r->path, err)) > 0) {
        if ((s = parse_row(r, c->pend + c->n_pend * c->ncols, err))) return s;
        c->pend_line[c->n_pend++] = c->line;
    }
    if (k < 0) return k;
    if (c->n_pend == 0)
        return vb_signal_fail_line(err, VB_EPARSE, r->path, c->line, NULL,
                                   "the file holds a header but no samples");
    return VB_OK;
}

static int csv_open(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o,
                    vb_error *err)
{
    (void)o;
    if (!(r->csv = vb_calloc(1, sizeof *r->csv)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    int s = vb_file_open(path, &r->csv->f, err);
    if (!s) s = read_head(r, err);
    if (s) return s;
    struct csv_state *c = r->csv;
    if (c->time_col && c->n_pend >= 2) {
        size_t m = c->n_pend - 1;
        double dt = (c->pend[m * c->ncols] - c->pend[0]) / (double)m;
        if (!(dt > 0))
            return vb_signal_fail_line(err, VB_EPARSE, path, c->pend_line[m], "time",
                                       "time does not increase");
        r->fs_hz = 1.0 / dt;
    }
    return VB_OK;
}

/* Copy row (time column dropped) to out; keep its time when asked. */
static int emit(vb_signal_reader *r, const double *row, double *out, vb_error *err)
{
    struct csv_state *c = r->csv;
    size_t tc = (size_t)c->time_col;
    memcpy(out, row + tc, (c->ncols - tc) * sizeof(double));
    if (!tc || !r->keep_times) return VB_OK;
    if (vb_util_grow((void **)&r->times, &r->cap_times, r->n_times + 1, sizeof(double)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    r->times[r->n_times++] = row[0];
    return VB_OK;
}

static int csv_read(vb_signal_reader *r, size_t max_frames, double *frames, size_t *n_read,
                    vb_error *err)
{
    struct csv_state *c = r->csv;
    size_t n = 0, nc = r->n_channels;
    double row[CSV_MAX_COLS];
    int s = VB_OK, k = 1;
    while (!s && n < max_frames && c->pend_pos < c->n_pend)
        s = emit(r, c->pend + c->ncols * c->pend_pos++, frames + nc * n++, err);
    if (!c->time_col) { /* rows straight into frames */
        while (!s && n < max_frames && (k = next_line(c, r->path, err)) > 0)
            s = parse_row(r, frames + nc * n++, err);
    }
    while (!s && n < max_frames && (k = next_line(c, r->path, err)) > 0) {
        if (!(s = parse_row(r, row, err))) s = emit(r, row, frames + nc * n++, err);
    }
    if (!s && k < 0) s = k;
    *n_read = s ? 0 : n;
    return s;
}

static void csv_close(vb_signal_reader *r)
{
    if (!r->csv) return;
    vb_file_close(r->csv->f);
    free(r->csv->buf);
    free(r->csv->pend);
    free(r->csv);
    r->csv = NULL;
}

const vb_signal_backend vb_signal_backend_csv = {
    "csv", ".csv.txt.dat.tsv", csv_open, csv_read, csv_close, 0,
};
