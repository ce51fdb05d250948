/*
 * yaml_impl.h: helpers over libfyaml for schema-checked readers (not installed).
 *
 * A vb_yaml holds one parsed document, the file name for messages and the
 * caller's vb_error. Every getter reports its failure there with the file, the
 * 1-based line of the offending node and the key path, then returns non-zero,
 * so readers can be written as a chain of `if ((s = get...)) return s;`.
 */
#ifndef VIBRA_YAML_IMPL_H
#define VIBRA_YAML_IMPL_H

#include <libfyaml.h>
#include <stddef.h>

#include "vibra/base/error.h"

typedef struct vb_yaml {
    struct fy_parser *parser; /* the document is the parser's */
    struct fy_document *doc;
    struct fy_diag *diag;
    const char *source; /* file name for messages */
    char *text;         /* owned copy of the text the document points into */
    vb_error *err;
} vb_yaml;

/* Parse len bytes of text (copied). VB_EPARSE with line and column on a syntax
 * error, on a byte that is not UTF-8, a NUL byte, a bare CR line end, a
 * directive other than %YAML, an anchor or alias, nesting deeper than 32, or
 * a second document.
 * An empty document gives a NULL root, not an error. The caller frees y with
 * vb_yaml_free after a failure too (it may hold the parser and its diagnostics). */
int vb_yaml_parse(vb_yaml *y, const char *text, size_t len, const char *source, vb_error *err);

/* vb_file_read of path ("-": standard input) then vb_yaml_parse with path as
 * the source; y is always safe to vb_yaml_free afterwards. */
int vb_yaml_load(vb_yaml *y, const char *path, vb_error *err);

/* 1-based line of the first line of y's text that is not blank, a comment or
 * a document marker (--- or ...); 0 if there is none. */
long vb_yaml_content_line(const vb_yaml *y);

void vb_yaml_free(vb_yaml *y);
struct fy_node *vb_yaml_root(const vb_yaml *y);

/* 1-based line of a node (its first token), 0 if unknown. */
long vb_yaml_line(struct fy_node *node);

/* Report status with a message at node's line and the key path. Returns status. */
int vb_yaml_fail(const vb_yaml *y, struct fy_node *node, const char *key, int status,
                 const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* Value under key in mapping map, or NULL if absent. */
struct fy_node *vb_yaml_get(struct fy_node *map, const char *key);

/* Fail with VB_EMODEL unless node is a mapping / a sequence / a scalar. */
int vb_yaml_expect_map(const vb_yaml *y, struct fy_node *node, const char *key);
int vb_yaml_expect_seq(const vb_yaml *y, struct fy_node *node, const char *key);

/* Fail with VB_EMODEL (naming the key) if map has a key not in the
 * NULL-terminated list allowed. path prefixes the key in the message. */
int vb_yaml_check_keys(const vb_yaml *y, struct fy_node *map, const char *const *allowed,
                       const char *path);

/* Scalar text of node as a NUL-terminated malloc'ed string (*out), VB_EMODEL
 * if node is not a scalar. */
int vb_yaml_string(const vb_yaml *y, struct fy_node *node, const char *key, char **out);

/* Finite double from a scalar, parsed with strtod and an end check: "1e3" is
 * a number, "1e3x", "", ".nan" and "inf" are errors naming key. */
int vb_yaml_number(const vb_yaml *y, struct fy_node *node, const char *key, double *out);

/* vb_yaml_number of map[key]; VB_EMODEL "missing key" if absent. */
int vb_yaml_required_number(const vb_yaml *y, struct fy_node *map, const char *key,
                            const char *path, double *out);

/* The name of names[0..n) that word most likely stands for (the nearest by
 * Damerau-Levenshtein distance within 1 edit for words up to 3 characters,
 * 2 for longer ones, case-insensitive; else one that word begins), or NULL:
 * the "did you mean" of unknown DOF names. */
const char *vb_yaml_nearest_name(const char *word, size_t n, const char *const *names);

#endif
