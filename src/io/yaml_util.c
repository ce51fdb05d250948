/*
 * yaml_util.c: schema-checking helpers over libfyaml for vibra's readers.
 *
 * libfyaml prints diagnostics to stderr unless told otherwise; the library
 * must never print, so the parser gets a diagnostic object that collects
 * errors, and the first one becomes the vb_error. The text is checked
 * before libfyaml sees it (check_text) and the tree after (check_node).
 *
 * An unknown key is reported with the allowed key it most likely stands for
 * (a table of synonyms, then the nearest by Damerau-Levenshtein distance).
 */
#include "io/yaml_impl.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "base/util_internal.h"
#include "io/file_impl.h"
#include "vibra/base/alloc.h"

/* Swallow libfyaml's text output; errors are read back from the collection. */
static void quiet_output(struct fy_diag *diag, void *user, const char *buf, size_t len)
{
    (void)diag, (void)user, (void)buf, (void)len;
}

static struct fy_diag *quiet_diag(void)
{
    struct fy_diag_cfg dcfg;
    fy_diag_cfg_default(&dcfg);
    dcfg.fp = NULL;
    dcfg.output_fn = quiet_output;
    dcfg.colorize = false;
    struct fy_diag *diag = fy_diag_create(&dcfg);
    if (diag) fy_diag_set_collect_errors(diag, true);
    return diag;
}

/* The first collected error as a vb_error (libfyaml's line and column are
 * 1-based here). No error collected means the text held no document at all
 * (empty, or comments only): that is not a syntax error, the root is NULL. */
static int syntax_error(vb_yaml *y)
{
    void *it = NULL;
    struct fy_diag_error *e = fy_diag_errors_iterate(y->diag, &it);
    if (!e) return VB_OK;
    vb_error_set(y->err, VB_EPARSE, "YAML syntax error: %s", e->msg ? e->msg : "unreadable");
    vb_error_locate(y->err, y->source, e->line, e->column, NULL);
    return VB_EPARSE;
}

/* Fail at line, column (1-based) of the text with a message. */
static int text_fail(vb_yaml *y, long line, long col, const char *msg)
{
    vb_error_set(y->err, VB_EPARSE, "column %ld: %s", col, msg);
    vb_error_locate(y->err, y->source, line, col, NULL);
    return VB_EPARSE;
}

/* Length of the UTF-8 sequence at s[0..n) (RFC 3629: no overlong forms, no
 * surrogates, nothing above U+10FFFF), 0 if it is not valid. */
static size_t utf8_len(const unsigned char *s, size_t n)
{
    if (s[0] < 0x80) return 1;
    size_t k = s[0] >= 0xC2 && s[0] <= 0xDF   ? 2
               : s[0] >= 0xE0 && s[0] <= 0xEF ? 3
               : s[0] >= 0xF0 && s[0] <= 0xF4 ? 4
                                              : 0;
    if (k == 0 || k > n) return 0;
    for (size_t i = 1; i < k; i++)
        if ((s[i] & 0xC0) != 0x80) return 0;
    if (s[0] == 0xE0 && s[1] < 0xA0) return 0; /* overlong */
    if (s[0] == 0xED && s[1] > 0x9F) return 0; /* surrogate */
    if (s[0] == 0xF0 && s[1] < 0x90) return 0; /* overlong */
    if (s[0] == 0xF4 && s[1] > 0x8F) return 0; /* above U+10FFFF */
    return k;
}

/* A line that starts with '%' is a directive: only %YAML 1.1 / 1.2 is allowed. */
static int allowed_directive(const char *s, size_t n)
{
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
        n--;
    return (n == 9 && (memcmp(s, "%YAML 1.1", 9) == 0 || memcmp(s, "%YAML 1.2", 9) == 0));
}

/* The text must be UTF-8 without NUL bytes or bare carriage returns, and use
 * no directive but %YAML: libfyaml ends a document silently at a byte that is
 * not UTF-8 (so the model after a Latin-1 comment was lost) and its directive
 * scanner looped forever on "%\xa0" and "a: 1\r%\xc0". A UTF-8 BOM is fine. No
 * tab outside comments: libfyaml crashed destroying its parser after "? k: \t:v}". */
static int check_text(vb_yaml *y, const char *text, size_t len)
{
    const unsigned char *s = (const unsigned char *)text;
    size_t i = len >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0, line_start = 0;
    long line = 1, col = 1;
    int comment = 0; /* inside a comment ('#' at the start or after a space) */
    while (i < len) {
        if (s[i] == '#' && (i == line_start || s[i - 1] == ' ')) comment = 1;
        /* Tabs: YAML forbids them in indentation, and libfyaml 0.8 crashes when it
         * cleans up after some of them (a complex key '? k:' then a tab), so they
         * are refused everywhere outside comments. */
        if (s[i] == '\t' && !comment)
            return text_fail(y, line, col,
                             "a tab character: YAML is indented and separated with spaces "
                             "(replace the tab with spaces)");
        const char *nl = i == line_start && s[i] == '%' ? memchr(text + i, '\n', len - i) : NULL;
        if (i == line_start && s[i] == '%' &&
            !allowed_directive(text + i, nl ? (size_t)(nl - text) - i : len - i))
            return text_fail(y, line, col,
                             "YAML directives other than '%YAML 1.1' and '%YAML 1.2' are not "
                             "supported");
        if (s[i] == 0) return text_fail(y, line, col, "a NUL byte: this is not a text file");
        if (s[i] == '\r' && (i + 1 == len || s[i + 1] != '\n'))
            return text_fail(y, line, col,
                             "a carriage return without a line feed: save the file with LF "
                             "or CR LF line endings");
        size_t k = utf8_len(s + i, len - i);
        if (k == 0)
            return text_fail(y, line, col,
                             "a byte that is not UTF-8 (a Latin-1 character such as é, ° or "
                             "µ?): save the file as UTF-8");
        i += k;
        col++;
        if (s[i - 1] == '\n') {
            line++;
            col = 1;
            line_start = i;
            comment = 0;
        }
    }
    return VB_OK;
}

/* Depth of nesting a model needs (root, section, entry, key, list, shaft
 * segment, ...), with room to spare. */
#define MAX_DEPTH 32

/* Anchors and aliases are refused (vibra does not resolve them: an alias was
 * read as its own name, "*k" as the text "k"); nesting deeper than MAX_DEPTH
 * is refused so that nothing recurses without bound. */
static int check_node(vb_yaml *y, struct fy_node *node, int depth)
{
    if (!node) return VB_OK;
    if (fy_node_is_alias(node) || fy_node_get_anchor(node))
        return vb_yaml_fail(y, node, NULL, VB_EPARSE,
                            "YAML anchors (&name) and aliases (*name) are not supported: "
                            "write the value out");
    if (depth > MAX_DEPTH)
        return vb_yaml_fail(y, node, NULL, VB_EPARSE, "nested deeper than %d levels", MAX_DEPTH);
    void *it = NULL;
    int s = VB_OK;
    if (fy_node_is_sequence(node)) {
        struct fy_node *item;
        while (!s && (item = fy_node_sequence_iterate(node, &it)))
            s = check_node(y, item, depth + 1);
    } else if (fy_node_is_mapping(node)) {
        struct fy_node_pair *p;
        while (!s && (p = fy_node_mapping_iterate(node, &it))) {
            s = check_node(y, fy_node_pair_key(p), depth + 1);
            if (!s) s = check_node(y, fy_node_pair_value(p), depth + 1);
        }
    }
    return s;
}

long vb_yaml_content_line(const vb_yaml *y)
{
    long line = 1;
    for (const char *p = y->text; p && *p; line++) {
        const char *q = p;
        while (*q == ' ' || *q == '\t' || *q == '\r')
            q++;
        if (*q && *q != '\n' && *q != '#' && strncmp(q, "---", 3) != 0 && strncmp(q, "...", 3) != 0)
            return line;
        const char *nl = strchr(p, '\n');
        p = nl ? nl + 1 : NULL;
    }
    return 0;
}

int vb_yaml_parse(vb_yaml *y, const char *text, size_t len, const char *source, vb_error *err)
{
    memset(y, 0, sizeof *y);
    y->source = source;
    y->err = err;
    y->text = vb_malloc(len + 1);
    y->diag = quiet_diag();
    if (!y->text || !y->diag) return vb_error_set(err, VB_ENOMEM, "out of memory");
    memcpy(y->text, text, len);
    y->text[len] = '\0';
    int s = check_text(y, text, len);
    if (s) return s;
    struct fy_parse_cfg cfg = {.flags = FYPCF_QUIET | FYPCF_COLLECT_DIAG, .diag = y->diag};
    if (!(y->parser = fy_parser_create(&cfg)) || fy_parser_set_string(y->parser, y->text, len))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    y->doc = fy_parse_load_document(y->parser);
    if (!y->doc) return syntax_error(y);
    /* the whole text is one document: a second one (after ---) would be ignored */
    struct fy_document *more = fy_parse_load_document(y->parser);
    if (more) {
        long line = vb_yaml_line(fy_document_root(more));
        fy_parse_document_destroy(y->parser, more);
        vb_error_set(err, VB_EPARSE, "a second YAML document (after '---'): a file holds one");
        vb_error_locate(err, y->source, line, 0, NULL);
        return VB_EPARSE;
    }
    if ((s = syntax_error(y))) return s;
    return check_node(y, fy_document_root(y->doc), 0);
}

void vb_yaml_free(vb_yaml *y)
{
    if (y->doc) fy_parse_document_destroy(y->parser, y->doc);
    if (y->parser) fy_parser_destroy(y->parser);
    if (y->diag) fy_diag_destroy(y->diag);
    free(y->text);
    memset(y, 0, sizeof *y);
}

struct fy_node *vb_yaml_root(const vb_yaml *y)
{
    return y->doc ? fy_document_root(y->doc) : NULL;
}

long vb_yaml_line(struct fy_node *node)
{
    if (!node) return 0;
    if (fy_node_is_scalar(node)) {
        struct fy_token *t = fy_node_get_scalar_token(node);
        const struct fy_mark *m = t ? fy_token_start_mark(t) : NULL;
        return m ? m->line + 1 : 0;
    }
    void *it = NULL;
    if (fy_node_is_mapping(node)) {
        struct fy_node_pair *p = fy_node_mapping_iterate(node, &it);
        return p ? vb_yaml_line(fy_node_pair_key(p)) : 0;
    }
    if (fy_node_is_sequence(node)) return vb_yaml_line(fy_node_sequence_iterate(node, &it));
    return 0;
}

int vb_yaml_fail(const vb_yaml *y, struct fy_node *node, const char *key, int status,
                 const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vb_error_vset(y->err, status, fmt, ap);
    va_end(ap);
    vb_error_locate(y->err, y->source, vb_yaml_line(node), 0, key);
    return status;
}

struct fy_node *vb_yaml_get(struct fy_node *map, const char *key)
{
    return map ? fy_node_mapping_lookup_by_string(map, key, strlen(key)) : NULL;
}

int vb_yaml_expect_map(const vb_yaml *y, struct fy_node *node, const char *key)
{
    if (node && fy_node_is_mapping(node)) return VB_OK;
    return vb_yaml_fail(y, node, key, VB_EMODEL, "expected a mapping {key: value, ...}");
}

int vb_yaml_expect_seq(const vb_yaml *y, struct fy_node *node, const char *key)
{
    if (node && fy_node_is_sequence(node)) return VB_OK;
    return vb_yaml_fail(y, node, key, VB_EMODEL, "expected a list [...]");
}

static int allowed_key(const char *k, size_t len, const char *const *allowed)
{
    for (; *allowed; allowed++)
        if (strlen(*allowed) == len && memcmp(*allowed, k, len) == 0) return 1;
    return 0;
}

/* Words newcomers write for a key, and the key they mean; a pair applies
 * where its key is allowed, so "mass" is "m" in a mass and "masses" at the
 * top, and "zeta" under damping is "modal" (under rayleigh it is itself). */
static const struct {
    const char *word, *key;
} synonyms[] = {
    {"zeta", "modal"},
    {"damping_ratio", "modal"},
    {"ratios", "modal"},
    {"xi", "modal"},
    {"eta", "loss_factor"},
    {"loss", "loss_factor"},
    {"mass", "m"},
    {"mass", "masses"},
    {"inertia", "J"},
    {"stiffness", "k"},
    {"damping", "c"},
    {"viscous", "c"},
    {"spring", "springs"},
    {"damper", "dampers"},
    {"load", "loads"},
    {"force", "loads"},
    {"initial_conditions", "initial"},
    {"frequency", "freq_hz"},
    {"freq", "freq_hz"},
    {"f", "freq_hz"},
    {"phase", "phase_deg"},
    {"x0", "x"},
    {"v0", "v"},
    {"displacement", "x"},
    {"velocity", "v"},
    {"node", "dof"},
    {"nodes", "between"},
    {"dofs", "between"},
    {"ends", "between"},
    {"rpm", "speed_rpm"},
    {"speed", "speed_rpm"},
    {"label", "name"},
    {"length", "L"},
    {"diameter", "d"},
    {"shear_modulus", "G"},
};

#define KEY_MAX 32

/* Optimal-string-alignment (restricted Damerau-Levenshtein) distance of a and
 * b, case-insensitive: insertions, deletions, substitutions and swaps of two
 * neighbours cost 1. Both shorter than KEY_MAX. */
static size_t osa_distance(const char *a, size_t la, const char *b, size_t lb)
{
    size_t d[KEY_MAX + 1][KEY_MAX + 1];
    for (size_t i = 0; i <= la; i++)
        d[i][0] = i;
    for (size_t j = 0; j <= lb; j++)
        d[0][j] = j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            int ca = tolower((unsigned char)a[i - 1]), cb = tolower((unsigned char)b[j - 1]);
            size_t best = d[i - 1][j - 1] + (ca != cb);
            if (d[i - 1][j] + 1 < best) best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && ca == tolower((unsigned char)b[j - 2]) &&
                cb == tolower((unsigned char)a[i - 2]) && d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[la][lb];
}

/* The allowed key k[0..len) most likely stands for, or NULL: a synonym, else
 * the nearest key within 1 edit (keys up to 3 characters) or 2 (longer), or
 * one that k begins (mass -> masses). */
static const char *nearest_key(const char *k, size_t len, const char *const *allowed)
{
    for (size_t i = 0; i < sizeof synonyms / sizeof synonyms[0]; i++)
        if (strlen(synonyms[i].word) == len && strncasecmp(synonyms[i].word, k, len) == 0 &&
            allowed_key(synonyms[i].key, strlen(synonyms[i].key), allowed))
            return synonyms[i].key;
    if (len >= KEY_MAX) return NULL;
    const char *best = NULL;
    size_t best_d = (len <= 3 ? 1 : 2) + 1;
    for (const char *const *a = allowed; *a; a++) {
        size_t la = strlen(*a);
        size_t d = la < KEY_MAX ? osa_distance(k, len, *a, la) : best_d;
        if (d < best_d) best = *a, best_d = d;
    }
    for (const char *const *a = allowed; !best && len >= 3 && *a; a++)
        if (strlen(*a) > len && strncasecmp(*a, k, len) == 0) best = *a;
    return best;
}

int vb_yaml_check_keys(const vb_yaml *y, struct fy_node *map, const char *const *allowed,
                       const char *path)
{
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(map, &it))) {
        struct fy_node *k = fy_node_pair_key(p);
        size_t len = 0;
        const char *s = k && fy_node_is_scalar(k) ? fy_node_get_scalar(k, &len) : NULL;
        if (!s) return vb_yaml_fail(y, k, path, VB_EMODEL, "keys must be plain names");
        if (!allowed_key(s, len, allowed)) {
            char key[VB_ERROR_KEY_MAX];
            snprintf(key, sizeof key, "%s%s%.*s", path, path[0] ? "." : "", (int)len, s);
            const char *near = nearest_key(s, len, allowed);
            if (near)
                return vb_yaml_fail(y, k, key, VB_EMODEL, "unknown key '%.*s' (did you mean '%s'?)",
                                    (int)len, s, near);
            return vb_yaml_fail(y, k, key, VB_EMODEL, "unknown key '%.*s'", (int)len, s);
        }
    }
    return VB_OK;
}

int vb_yaml_string(const vb_yaml *y, struct fy_node *node, const char *key, char **out)
{
    *out = NULL;
    size_t len = 0;
    const char *s = node && fy_node_is_scalar(node) ? fy_node_get_scalar(node, &len) : NULL;
    if (!s) return vb_yaml_fail(y, node, key, VB_EMODEL, "expected a single value");
    if (!(*out = vb_malloc(len + 1))) return vb_error_set(y->err, VB_ENOMEM, "out of memory");
    memcpy(*out, s, len);
    (*out)[len] = '\0';
    return VB_OK;
}

int vb_yaml_number(const vb_yaml *y, struct fy_node *node, const char *key, double *out)
{
    char *s = NULL;
    int status = vb_yaml_string(y, node, key, &s);
    if (status) return status;
    char *end = NULL;
    errno = 0;
    double v = strtod(s, &end);
    int bad = end == s || *end != '\0' || !isfinite(v); /* subnormal (ERANGE): a number */
    int overflow = bad && errno == ERANGE;
    if (bad)
        status = vb_yaml_fail(
            y, node, key, VB_EMODEL,
            overflow ? "'%s' is out of range (|x| > 1.8e308)" : "'%s' is not a finite number", s);
    free(s);
    if (!bad) *out = v;
    return status;
}

int vb_yaml_required_number(const vb_yaml *y, struct fy_node *map, const char *key,
                            const char *path, double *out)
{
    char full[VB_ERROR_KEY_MAX];
    snprintf(full, sizeof full, "%s%s%s", path, path[0] ? "." : "", key);
    struct fy_node *v = vb_yaml_get(map, key);
    if (!v) return vb_yaml_fail(y, map, full, VB_EMODEL, "missing key '%s'", key);
    return vb_yaml_number(y, v, full, out);
}

const char *vb_yaml_nearest_name(const char *word, size_t n, const char *const *names)
{
    size_t len = strlen(word);
    if (len >= KEY_MAX) return NULL;
    const char *best = NULL;
    size_t best_d = (len <= 3 ? 1 : 2) + 1;
    for (size_t i = 0; i < n; i++) {
        size_t la = strlen(names[i]);
        size_t d = la < KEY_MAX ? osa_distance(word, len, names[i], la) : best_d;
        if (d < best_d) best = names[i], best_d = d;
    }
    for (size_t i = 0; !best && len >= 3 && i < n; i++)
        if (strlen(names[i]) > len && strncasecmp(names[i], word, len) == 0) best = names[i];
    return best;
}

int vb_yaml_load(vb_yaml *y, const char *path, vb_error *err)
{
    memset(y, 0, sizeof *y);
    char *text = NULL;
    size_t len = 0;
    int s = vb_file_read(path, &text, &len, err);
    if (s) return s;
    s = vb_yaml_parse(y, text, len, path, err);
    free(text);
    return s;
}
