/*
 * matrix_market.c: the Matrix Market reader (vibra/io/matrix_market.h).
 *
 * One pass over the whole file in memory, line by line: the banner, comments,
 * the size line, then the entries into triplet arrays (row, column, value and
 * the line each came from, for messages). Indices are parsed by hand (digits
 * only, overflow checked); values by mm_number, the one place a number is
 * parsed (strtod with end-pointer and finiteness checks), so a faster exact
 * parser can replace it without touching the rest. The triplets become a
 * symmetric CSC through vb_csc_from_triplets (duplicates summed). A general
 * file is first assembled in full to check a_ij = a_ji to 1e-12 · max|a|.
 */
#include "vibra/io/matrix_market.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "io/file_impl.h"
#include "vibra/base/alloc.h"

/* Relative tolerance of the symmetry check of a general file. */
#define MM_SYM_RTOL 1e-12

typedef struct mm_reader {
    const char *p, *end; /* the rest of the text (NUL after end) */
    long line;           /* 1-based line of the line last read */
    const char *source;
    vb_error *err;
    vb_mm_info info;
    size_t n;           /* rows = columns */
    size_t nt, cap;     /* triplets read, allocated */
    int64_t *row, *col; /* 0-based */
    double *val;
    long *lines;   /* line of each triplet */
    int side;      /* symmetric coordinate file: 0 unknown, 1 lower, 2 upper */
    size_t ai, aj; /* array file: position of the next value */
} mm_reader;

static int fail(mm_reader *r, long line, const char *field, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

static int fail(mm_reader *r, long line, const char *field, int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vb_error_vset(r->err, status, fmt, ap);
    va_end(ap);
    vb_error_locate(r->err, r->source, line, 0, field);
    return status;
}

/* Next line [*s, *s + *n) without its line end; 0 at the end of the text. */
static int next_line(mm_reader *r, const char **s, size_t *n)
{
    if (r->p >= r->end) return 0;
    const char *nl = memchr(r->p, '\n', (size_t)(r->end - r->p));
    const char *e = nl ? nl : r->end;
    *s = r->p;
    *n = (size_t)(e - r->p);
    if (*n && (*s)[*n - 1] == '\r') (*n)--;
    r->p = nl ? nl + 1 : r->end;
    r->line++;
    return 1;
}

static const char *skip_blanks(const char *s, const char *e)
{
    while (s < e && (*s == ' ' || *s == '\t'))
        s++;
    return s;
}

static int is_blank_line(const char *s, size_t n)
{
    return skip_blanks(s, s + n) == s + n;
}

/* A 1-based index token at *s (digits only) into *v; advances *s. 0 on success. */
static int mm_index(const char **s, const char *e, uint64_t *v)
{
    const char *p = skip_blanks(*s, e);
    if (p == e || !isdigit((unsigned char)*p)) return 1;
    uint64_t x = 0;
    for (; p < e && isdigit((unsigned char)*p); p++) {
        if (x > (UINT64_MAX - 9) / 10) return 1;
        x = x * 10 + (uint64_t)(*p - '0');
    }
    if (p < e && *p != ' ' && *p != '\t') return 1;
    *v = x;
    *s = p;
    return 0;
}

/* A finite number token at *s into *v; advances *s. 0 on success. The one
 * place numbers are parsed: strtod stops at the blank or line end after the
 * token (the text is NUL-terminated), and the token must end there. */
static int mm_number(const char **s, const char *e, double *v)
{
    const char *p = skip_blanks(*s, e);
    if (p == e || isspace((unsigned char)*p)) return 1;
    char *q = NULL;
    double x = strtod(p, &q);
    if (q == p || q > e || (q < e && *q != ' ' && *q != '\t') || !isfinite(x)) return 1;
    *v = x;
    *s = q;
    return 0;
}

/* Length of the token at s for quoting (at most 24 bytes). */
static int token_len(const char *s, const char *e)
{
    const char *p = skip_blanks(s, e), *q = p;
    while (q < e && *q != ' ' && *q != '\t' && q - p < 24)
        q++;
    return (int)(q - p);
}

/* The next word of the banner, lower-cased into w (size 24). */
static int banner_word(const char **s, const char *e, char *w)
{
    const char *p = skip_blanks(*s, e);
    size_t k = 0;
    while (p < e && *p != ' ' && *p != '\t') {
        if (k < 23) w[k++] = (char)tolower((unsigned char)*p);
        p++;
    }
    w[k] = '\0';
    *s = p;
    return k > 0;
}

static int read_banner(mm_reader *r)
{
    const char *s;
    size_t n;
    if (!next_line(r, &s, &n))
        return fail(r, 1, "banner", VB_EPARSE, "empty file: expected a %%%%MatrixMarket banner");
    const char *e = s + n, *p = s;
    char obj[24], fmt[24], field[24], sym[24], first[24];
    if (!banner_word(&p, e, first) || strcmp(first, "%%matrixmarket") != 0)
        return fail(r, 1, "banner", VB_EPARSE,
                    "not a Matrix Market file: the first line must start with %%%%MatrixMarket");
    if (!banner_word(&p, e, obj) || !banner_word(&p, e, fmt) || !banner_word(&p, e, field) ||
        !banner_word(&p, e, sym) || skip_blanks(p, e) != e)
        return fail(r, 1, "banner", VB_EPARSE,
                    "expected '%%%%MatrixMarket matrix coordinate|array real|integer "
                    "symmetric|general'");
    if (strcmp(obj, "matrix") != 0)
        return fail(r, 1, "banner", VB_EUNSUPPORTED, "object '%s': only 'matrix' is read", obj);
    if (strcmp(fmt, "coordinate") != 0 && strcmp(fmt, "array") != 0)
        return fail(r, 1, "banner", VB_EPARSE, "format '%s': expected coordinate or array", fmt);
    r->info.array = strcmp(fmt, "array") == 0;
    if (strcmp(field, "pattern") == 0)
        return fail(r, 1, "banner", VB_EUNSUPPORTED,
                    "field 'pattern' has no values: a stiffness or mass matrix needs real ones");
    if (strcmp(field, "real") != 0 && strcmp(field, "integer") != 0)
        return fail(r, 1, "banner", VB_EUNSUPPORTED,
                    "field '%s': only real or integer matrices are read", field);
    if (strcmp(sym, "symmetric") != 0 && strcmp(sym, "general") != 0)
        return fail(r, 1, "banner", VB_EUNSUPPORTED,
                    "symmetry '%s': a stiffness or mass matrix must be symmetric (or general "
                    "with symmetric values)",
                    sym);
    r->info.symmetric = strcmp(sym, "symmetric") == 0;
    return VB_OK;
}

/* The next line that is not a comment or blank; 0 at the end of the text. */
static int next_data_line(mm_reader *r, const char **s, size_t *n)
{
    while (next_line(r, s, n))
        if (!(*n && (*s)[0] == '%') && !is_blank_line(*s, *n)) return 1;
    return 0;
}

static int read_size(mm_reader *r)
{
    const char *s;
    size_t n;
    if (!next_data_line(r, &s, &n))
        return fail(r, r->line, "size", VB_EPARSE, "no size line after the banner");
    r->info.size_line = r->line;
    const char *p = s, *e = s + n;
    uint64_t rows, cols, nnz = 0;
    int bad = mm_index(&p, e, &rows) || mm_index(&p, e, &cols) ||
              (!r->info.array && mm_index(&p, e, &nnz));
    if (bad || skip_blanks(p, e) != e)
        return fail(r, r->line, "size", VB_EPARSE, "expected the size line '%s'",
                    r->info.array ? "rows columns" : "rows columns entries");
    if (rows != cols)
        return fail(r, r->line, "size", VB_EMODEL,
                    "the matrix is %llu x %llu: a stiffness or mass matrix must be square",
                    (unsigned long long)rows, (unsigned long long)cols);
    if (rows == 0 || rows > VB_MM_MAX_DIM)
        return fail(r, r->line, "size", VB_EPARSE, "%llu rows: expected 1 to %zu",
                    (unsigned long long)rows, VB_MM_MAX_DIM);
    r->n = (size_t)rows;
    if (r->info.array) nnz = r->info.symmetric ? rows * (rows + 1) / 2 : rows * rows;
    /* Every entry takes at least two bytes of text ("1\n"): a count beyond
     * that is refused before anything is allocated for it. */
    if (nnz > (uint64_t)(r->end - r->p) / 2 + 1)
        return fail(r, r->line, "size", VB_EPARSE,
                    "the size line promises %llu entries, more than the %zu bytes that follow "
                    "can hold",
                    (unsigned long long)nnz, (size_t)(r->end - r->p));
    r->info.entries = (size_t)nnz;
    return VB_OK;
}

static int reserve(mm_reader *r, size_t need)
{
    if (need <= r->cap) return VB_OK;
    size_t cap = need;
    int64_t *row = vb_realloc(r->row, cap * sizeof *row);
    if (row) r->row = row;
    int64_t *col = row ? vb_realloc(r->col, cap * sizeof *col) : NULL;
    if (col) r->col = col;
    double *val = col ? vb_realloc(r->val, cap * sizeof *val) : NULL;
    if (val) r->val = val;
    long *lines = val ? vb_realloc(r->lines, cap * sizeof *lines) : NULL;
    if (!lines) return vb_error_set(r->err, VB_ENOMEM, "out of memory reading %zu entries", need);
    r->lines = lines;
    r->cap = cap;
    return VB_OK;
}

static void push(mm_reader *r, uint64_t i, uint64_t j, double v)
{
    r->row[r->nt] = (int64_t)i;
    r->col[r->nt] = (int64_t)j;
    r->val[r->nt] = v;
    r->lines[r->nt++] = r->line;
}

/* One `i j value` line of a coordinate file. */
static int read_coordinate_entry(mm_reader *r, const char *s, size_t n)
{
    const char *p = s, *e = s + n;
    uint64_t i, j;
    double v;
    if (mm_index(&p, e, &i))
        return fail(r, r->line, "row", VB_EPARSE, "row index '%.*s' is not a whole number",
                    token_len(p, e), skip_blanks(p, e));
    if (mm_index(&p, e, &j))
        return fail(r, r->line, "column", VB_EPARSE, "column index '%.*s' is not a whole number",
                    token_len(p, e), skip_blanks(p, e));
    if (i < 1 || i > r->n)
        return fail(r, r->line, "row", VB_EPARSE, "row index %llu outside 1..%zu",
                    (unsigned long long)i, r->n);
    if (j < 1 || j > r->n)
        return fail(r, r->line, "column", VB_EPARSE, "column index %llu outside 1..%zu",
                    (unsigned long long)j, r->n);
    if (mm_number(&p, e, &v))
        return fail(r, r->line, "value", VB_EPARSE, "value '%.*s' is not a finite number",
                    token_len(p, e), skip_blanks(p, e));
    if (skip_blanks(p, e) != e)
        return fail(r, r->line, "value", VB_EPARSE, "unexpected text '%.*s' after the value",
                    token_len(p, e), skip_blanks(p, e));
    if (r->info.symmetric && i != j) {
        int side = i > j ? 1 : 2;
        if (r->side && r->side != side)
            return fail(r, r->line, "row", VB_EPARSE,
                        "entry (%llu, %llu) is in the %s triangle, earlier ones in the %s: a "
                        "symmetric file gives one triangle",
                        (unsigned long long)i, (unsigned long long)j, side == 1 ? "lower" : "upper",
                        side == 1 ? "upper" : "lower");
        r->side = side;
    }
    push(r, i - 1, j - 1, v);
    return VB_OK;
}

/* Values of an array file, column by column (the lower triangle if symmetric);
 * any number of values per line. */
static int read_array_values(mm_reader *r, const char *s, size_t n, size_t *k)
{
    const char *p = s, *e = s + n;
    while (skip_blanks(p, e) != e) {
        double v;
        if (*k == r->info.entries)
            return fail(r, r->line, "value", VB_EPARSE,
                        "more values than the %zu the size line gives", r->info.entries);
        if (mm_number(&p, e, &v))
            return fail(r, r->line, "value", VB_EPARSE, "value '%.*s' is not a finite number",
                        token_len(p, e), skip_blanks(p, e));
        size_t i = r->ai, j = r->aj;
        if (v != 0 || i == j) push(r, i, j, v);
        (*k)++;
        if (++r->ai == r->n) /* next column: rows j+1.. (symmetric) or 0.. */
            r->aj++, r->ai = r->info.symmetric ? r->aj : 0;
    }
    return VB_OK;
}

static int read_entries(mm_reader *r)
{
    const char *s;
    size_t n, k = 0;
    size_t want = r->info.entries;
    int s_ = reserve(r, want ? want : 1);
    if (s_) return s_;
    while (next_data_line(r, &s, &n)) {
        if (r->info.array) {
            if ((s_ = read_array_values(r, s, n, &k))) return s_;
            continue;
        }
        if (r->nt == want)
            return fail(r, r->line, "size", VB_EPARSE,
                        "more entries than the %zu the size line (line %ld) gives", want,
                        r->info.size_line);
        if ((s_ = read_coordinate_entry(r, s, n))) return s_;
    }
    size_t got = r->info.array ? k : r->nt;
    if (got != want)
        return fail(r, r->info.size_line, "size", VB_EPARSE,
                    "the size line gives %zu %s but the file holds %zu", want,
                    r->info.array ? "values" : "entries", got);
    return VB_OK;
}

/* A general file: a_ij = a_ji to MM_SYM_RTOL · max|a|, else refused at the
 * first asymmetric entry in file order; then only the upper triangle is kept. */
static int check_general(mm_reader *r)
{
    vb_csc *A = NULL;
    int s = vb_csc_from_triplets(r->n, r->n, 0, r->nt, r->row, r->col, r->val, &A, r->err);
    if (s) return s;
    double amax = 0;
    for (size_t k = 0; k < A->nnz; k++)
        amax = fmax(amax, fabs(A->values[k]));
    double tol = MM_SYM_RTOL * amax;
    for (size_t k = 0; k < r->nt && s == VB_OK; k++) {
        size_t i = (size_t)r->row[k], j = (size_t)r->col[k];
        double a = vb_csc_get(A, i, j), b = vb_csc_get(A, j, i);
        if (fabs(a - b) > tol)
            s = fail(r, r->lines[k], "value", VB_EMODEL,
                     "the matrix is not symmetric: entry (%zu, %zu) = %.17g but (%zu, %zu) = "
                     "%.17g",
                     i + 1, j + 1, a, j + 1, i + 1, b);
    }
    vb_csc_free(A);
    size_t m = 0;
    for (size_t k = 0; k < r->nt; k++)
        if (r->row[k] <= r->col[k]) {
            r->row[m] = r->row[k], r->col[m] = r->col[k], r->val[m] = r->val[k];
            m++;
        }
    r->nt = m;
    return s;
}

/* Duplicates summed beyond the range of a double are refused at the last
 * line that names the entry. */
static int check_sums(mm_reader *r, const vb_csc *a)
{
    for (size_t j = 0; j < a->n_cols; j++)
        for (int64_t k = a->colptr[j]; k < a->colptr[j + 1]; k++) {
            if (isfinite(a->values[k])) continue;
            int64_t i = a->rowind[k];
            long line = r->info.size_line;
            for (size_t t = 0; t < r->nt; t++)
                if ((r->row[t] == i && r->col[t] == (int64_t)j) ||
                    (r->row[t] == (int64_t)j && r->col[t] == i))
                    line = r->lines[t];
            return fail(r, line, "value", VB_EPARSE,
                        "the entries of (%lld, %zu) sum beyond the range of a double",
                        (long long)i + 1, j + 1);
        }
    return VB_OK;
}

/* text is NUL-terminated at text[len]. */
static int parse(const char *text, size_t len, const char *source, vb_csc **out, vb_mm_info *info,
                 vb_error *err)
{
    mm_reader r = {.p = text, .end = text + len, .source = source, .err = err};
    int s = read_banner(&r);
    if (s == VB_OK) s = read_size(&r);
    if (s == VB_OK) s = read_entries(&r);
    if (s == VB_OK && !r.info.symmetric) s = check_general(&r);
    if (s == VB_OK) {
        s = vb_csc_from_triplets(r.n, r.n, 1, r.nt, r.row, r.col, r.val, out, err);
        if (s) vb_error_locate(err, source, 0, 0, NULL);
    }
    if (s == VB_OK && (s = check_sums(&r, *out))) {
        vb_csc_free(*out);
        *out = NULL;
    }
    free(r.row);
    free(r.col);
    free(r.val);
    free(r.lines);
    if (s == VB_OK && info) *info = r.info;
    return s;
}

int vb_matrix_market_parse(const char *text, size_t len, const char *source, vb_csc **out,
                           vb_mm_info *info, vb_error *err)
{
    *out = NULL;
    if (!text && len) return vb_error_set(err, VB_EINVAL, "text is NULL");
    char *copy = vb_malloc(len + 1);
    if (!copy) return vb_error_set(err, VB_ENOMEM, "out of memory");
    if (len) memcpy(copy, text, len);
    copy[len] = '\0';
    int s = parse(copy, len, source, out, info, err);
    free(copy);
    return s;
}

int vb_matrix_market_read(const char *path, vb_csc **out, vb_mm_info *info, vb_error *err)
{
    *out = NULL;
    char *text = NULL;
    size_t len = 0;
    int s = vb_file_read(path, &text, &len, err);
    if (s) return s;
    s = parse(text, len, path, out, info, err);
    free(text);
    return s;
}
