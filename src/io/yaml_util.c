/*
 * yaml_util.c: schema-checking helpers over libfyaml for vibra's readers.
 *
 * libfyaml prints diagnostics to stderr unless told otherwise; the library
 * must never print, so the parser gets a diagnostic object that collects
 * errors, and the first one becomes the vb_error.
 */
#include "io/yaml_impl.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_impl.h"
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
    struct fy_parse_cfg cfg = {.flags = FYPCF_QUIET | FYPCF_COLLECT_DIAG, .diag = y->diag};
    y->doc = fy_document_build_from_string(&cfg, y->text, len);
    if (!y->doc) return syntax_error(y);
    return VB_OK;
}

void vb_yaml_free(vb_yaml *y)
{
    if (y->doc) fy_document_destroy(y->doc);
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
    int bad = end == s || *end != '\0' || !isfinite(v) || errno == ERANGE;
    if (bad) status = vb_yaml_fail(y, node, key, VB_EMODEL, "'%s' is not a finite number", s);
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
