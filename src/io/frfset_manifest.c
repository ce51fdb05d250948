/*
 * frfset_manifest.c: an FRF set from a YAML manifest listing one-FRF files
 * (vibra/io/frfset_io.h):
 *
 *   quantity: accelerance          # optional: receptance | mobility | accelerance
 *   frfs:
 *     - {file: h_1.csv, point: 1, direction: +Z, reference: 1, reference_direction: +Z}
 *     - {file: h_2.csv, point: 2, direction: +Z, reference: 1}
 *
 * file paths are relative to the manifest's folder; point and reference are
 * required; direction is optional (a scalar DOF) and reference_direction
 * defaults to direction. Every file must hold one FRF on the first file's
 * grid (same line count, each frequency within 1e-9 of the spacing); the
 * kinds the files state must agree with each other and with quantity; each
 * (response, reference) pair appears once and every pair of the responses
 * and references named is present (the message lists what is missing).
 */
#include "io/frfset_impl.h"
#include "io/file_impl.h"
#include "io/yaml_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct entry {
    char *path;
    long line;
    vb_dof_label out, ref;
    vb_frfset *set;
    frfset_lines lines;
} entry;

static const char *const entry_keys[] = {
    "file", "point", "direction", "reference", "reference_direction", NULL};
static const char *const top_keys[] = {"frfs", "quantity", NULL};

static char *resolve(const char *manifest, const char *path)
{
    const char *slash = strrchr(manifest, '/');
    size_t a = (path[0] == '/' || !slash) ? 0 : (size_t)(slash - manifest) + 1, b = strlen(path);
    char *r = vb_malloc(a + b + 1);
    if (!r) return NULL;
    memcpy(r, manifest, a);
    memcpy(r + a, path, b + 1);
    return r;
}

static int has_ext(const char *path, const char *ext)
{
    size_t n = strlen(path), e = strlen(ext);
    return n > e && strcasecmp(path + n - e, ext) == 0;
}

/* Label from map[point_key] and map[dir_key] (dir_key absent: dir_default). */
static int ylabel(const vb_yaml *y, struct fy_node *map, const char *point_key, const char *dir_key,
                  int dir_default, vb_dof_label *d, const char *path)
{
    struct fy_node *p = vb_yaml_get(map, point_key), *dn = vb_yaml_get(map, dir_key);
    char *s = NULL, key[96];
    snprintf(key, sizeof key, "%s.%s", path, point_key);
    if (!p) return vb_yaml_fail(y, map, key, VB_EMODEL, "missing key '%s'", point_key);
    int st = vb_yaml_string(y, p, key, &s);
    if (!st && (!s[0] || strlen(s) >= VB_DOF_NAME_MAX))
        st = vb_yaml_fail(y, p, key, VB_EMODEL, "point name must have 1 to %d characters",
                          VB_DOF_NAME_MAX - 1);
    if (!st) snprintf(d->point, sizeof d->point, "%s", s);
    free(s);
    s = NULL;
    d->dir = dir_default;
    if (st || !dn) return st;
    snprintf(key, sizeof key, "%s.%s", path, dir_key);
    if (!(st = vb_yaml_string(y, dn, key, &s))) {
        vb_error tmp;
        vb_error_clear(&tmp);
        if (vb_dof_dir_parse(s, &d->dir, &tmp))
            st = vb_yaml_fail(y, dn, key, VB_EMODEL, "%s", tmp.message);
    }
    free(s);
    return st;
}

static int read_file(entry *e, const vb_frfset_read_opts *o, vb_error *err)
{
    vb_frfset_read_opts fo = vb_frfset_read_opts_default();
    fo.kind = o ? o->kind : VB_FRF_KIND_UNKNOWN;
    if (has_ext(e->path, ".uff") || has_ext(e->path, ".unv"))
        return frfset_uff_read(e->path, &fo, &e->set, NULL, &e->lines, err);
    return frfset_csv_read(e->path, &fo, &e->set, &e->lines, err);
}

static int yentry(const vb_yaml *y, struct fy_node *n, size_t i, const char *manifest,
                  const vb_frfset_read_opts *o, entry *e, vb_error *err)
{
    char path[48];
    snprintf(path, sizeof path, "frfs[%zu]", i);
    e->line = vb_yaml_line(n);
    int st = vb_yaml_expect_map(y, n, path);
    if (!st) st = vb_yaml_check_keys(y, n, entry_keys, path);
    struct fy_node *f = st ? NULL : vb_yaml_get(n, "file");
    if (!st && !f) st = vb_yaml_fail(y, n, path, VB_EMODEL, "missing key 'file'");
    char *file = NULL, key[64];
    snprintf(key, sizeof key, "%s.file", path);
    if (!st) st = vb_yaml_string(y, f, key, &file);
    if (!st && !(e->path = resolve(manifest, file)))
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    free(file);
    if (!st) st = ylabel(y, n, "point", "direction", 0, &e->out, path);
    if (!st) st = ylabel(y, n, "reference", "reference_direction", e->out.dir, &e->ref, path);
    if (!st) st = read_file(e, o, err);
    if (!st && (e->set->n_out != 1 || e->set->n_ref != 1))
        st = frfset_fail(err, VB_EINVAL, y->source, e->line, key,
                         "'%s' holds %zu x %zu FRFs; a manifest entry names one file of one FRF",
                         e->path, e->set->n_out, e->set->n_ref);
    return st;
}

/* The first line where b's grid differs from a's, or 0 when they agree. */
static int same_grid(const entry *a, const entry *b, const char *manifest, vb_error *err)
{
    const vb_frfset *x = a->set, *z = b->set;
    double df = x->n_freq > 1 ? x->freq_hz[1] - x->freq_hz[0] : 1;
    size_t n = x->n_freq < z->n_freq ? x->n_freq : z->n_freq;
    for (size_t k = 0; k <= n; k++) {
        if (k == n && x->n_freq == z->n_freq) return VB_OK;
        if (k < n && fabs(x->freq_hz[k] - z->freq_hz[k]) <= 1e-9 * df) continue;
        long la = a->lines.first + (a->lines.per_row ? (long)k : 0);
        long lb = b->lines.first + (b->lines.per_row ? (long)k : 0);
        if (k == n)
            return frfset_fail(err, VB_EINVAL, manifest, b->line, "file",
                               "'%s' has %zu frequency lines, '%s' has %zu: every FRF of the set "
                               "must be on the same grid",
                               b->path, z->n_freq, a->path, x->n_freq);
        return frfset_fail(err, VB_EINVAL, manifest, b->line, "file",
                           "'%s' line %ld has %.9g Hz where '%s' line %ld has %.9g Hz: every FRF "
                           "of the set must be on the same grid",
                           b->path, lb, z->freq_hz[k], a->path, la, x->freq_hz[k]);
    }
    return VB_OK;
}

static int same_dof(const vb_dof_label *a, const vb_dof_label *b)
{
    return a->dir == b->dir && strcmp(a->point, b->point) == 0;
}

static size_t add_dof(vb_dof_label *list, size_t *n, const vb_dof_label *d)
{
    for (size_t i = 0; i < *n; i++)
        if (same_dof(&list[i], d)) return i;
    list[*n] = *d;
    return (*n)++;
}

static int missing_list(const char *have, const vb_dof_label *outs, size_t no,
                        const vb_dof_label *refs, size_t nr, const char *manifest, vb_error *err)
{
    char msg[400] = "";
    size_t miss = 0, len = 0;
    for (size_t j = 0; j < no * nr; j++) {
        if (have[j]) continue;
        if (miss++ < 6) {
            char a[VB_DOF_NAME_MAX + 8], b[VB_DOF_NAME_MAX + 8];
            vb_dof_label_format(&outs[j % no], a, sizeof a);
            vb_dof_label_format(&refs[j / no], b, sizeof b);
            len += (size_t)snprintf(msg + len, sizeof msg - len, "%s%s/%s", miss > 1 ? ", " : "", a,
                                    b);
            if (len >= sizeof msg) len = sizeof msg - 1;
        }
    }
    if (!miss) return VB_OK;
    return frfset_fail(err, VB_EINVAL, manifest, 0, "frfs",
                       "the FRF set is not rectangular: %zu responses x %zu references need %zu "
                       "FRFs, %zu missing (response/reference): %s%s",
                       no, nr, no * nr, miss, msg, miss > 6 ? ", ..." : "");
}

static int build(entry *e, size_t ne, vb_frf_kind kind, const char *manifest, vb_frfset **out,
                 vb_error *err)
{
    vb_dof_label *outs = vb_calloc(ne, sizeof *outs), *refs = vb_calloc(ne, sizeof *refs);
    size_t *oi = vb_calloc(ne, sizeof *oi), *ri = vb_calloc(ne, sizeof *ri), no = 0, nr = 0;
    int st = outs && refs && oi && ri ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; !st && i < ne; i++) {
        oi[i] = add_dof(outs, &no, &e[i].out);
        ri[i] = add_dof(refs, &nr, &e[i].ref);
    }
    char *h2 = st ? NULL : vb_calloc(no * nr, 1);
    if (!st && !h2) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; !st && i < ne; i++)
        if (h2[ri[i] * no + oi[i]]++) {
            char a[VB_DOF_NAME_MAX + 8], b[VB_DOF_NAME_MAX + 8];
            vb_dof_label_format(&e[i].out, a, sizeof a);
            vb_dof_label_format(&e[i].ref, b, sizeof b);
            st = frfset_fail(err, VB_EINVAL, manifest, e[i].line, "frfs",
                             "FRF %s/%s (response/reference) is listed twice", a, b);
        }
    if (!st) st = missing_list(h2, outs, no, refs, nr, manifest, err);
    vb_frfset *s = NULL;
    if (!st) st = vb_frfset_create(e[0].set->n_freq, no, nr, &s, err);
    int coh = 1;
    for (size_t i = 0; i < ne; i++)
        coh = coh && e[i].set->coherence;
    size_t nf = st ? 0 : e[0].set->n_freq;
    if (!st && coh && !(s->coherence = vb_calloc(no * nr * nf, sizeof(double))))
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; !st && i < ne; i++) {
        size_t i0 = vb_frfset_index(s, oi[i], ri[i]);
        memcpy(s->re + i0, e[i].set->re, nf * sizeof(double));
        memcpy(s->im + i0, e[i].set->im, nf * sizeof(double));
        if (coh) memcpy(s->coherence + i0, e[i].set->coherence, nf * sizeof(double));
    }
    if (!st) {
        memcpy(s->freq_hz, e[0].set->freq_hz, nf * sizeof(double));
        memcpy(s->out, outs, no * sizeof *outs);
        memcpy(s->ref, refs, nr * sizeof *refs);
        s->kind = kind;
        memcpy(s->unit, e[0].set->unit, sizeof s->unit);
        *out = s;
    } else
        vb_frfset_free(s);
    free(outs);
    free(refs);
    free(oi);
    free(ri);
    free(h2);
    return st;
}

static const char *kind_word(vb_frf_kind k)
{
    return k == VB_FRF_KIND_RECEPTANCE    ? "receptance"
           : k == VB_FRF_KIND_MOBILITY    ? "mobility"
           : k == VB_FRF_KIND_ACCELERANCE ? "accelerance"
                                          : "unknown";
}

/* The set's kind: quantity (or the caller's), else the files', which must agree. */
static int set_kind(const vb_yaml *y, struct fy_node *root, const entry *e, size_t ne,
                    const vb_frfset_read_opts *o, vb_frf_kind *kind)
{
    *kind = o ? o->kind : VB_FRF_KIND_UNKNOWN;
    struct fy_node *q = vb_yaml_get(root, "quantity");
    if (q && *kind == VB_FRF_KIND_UNKNOWN) {
        char *s = NULL;
        int st = vb_yaml_string(y, q, "quantity", &s);
        if (!st && (*kind = vb_frf_kind_from_text(s)) == VB_FRF_KIND_UNKNOWN)
            st = vb_yaml_fail(y, q, "quantity", VB_EMODEL,
                              "quantity '%s' is not receptance, mobility or accelerance", s);
        free(s);
        if (st) return st;
    }
    for (size_t i = 0; i < ne; i++) {
        vb_frf_kind k = e[i].set->kind;
        if (k == VB_FRF_KIND_UNKNOWN) continue;
        if (*kind == VB_FRF_KIND_UNKNOWN) *kind = k;
        if (k != *kind && !(o && o->kind != VB_FRF_KIND_UNKNOWN) && !q)
            return frfset_fail(y->err, VB_EINVAL, y->source, e[i].line, "file",
                               "'%s' is a %s where the set's FRFs are %ss", e[i].path, kind_word(k),
                               kind_word(*kind));
    }
    return VB_OK;
}

static int read_entries(const vb_yaml *y, struct fy_node *root, const char *manifest,
                        const vb_frfset_read_opts *o, entry **es, size_t *ne, vb_error *err)
{
    struct fy_node *n = vb_yaml_get(root, "frfs");
    if (!n) return vb_yaml_fail(y, root, "frfs", VB_EMODEL, "missing key 'frfs'");
    int st = vb_yaml_expect_seq(y, n, "frfs");
    size_t cnt = st ? 0 : (size_t)fy_node_sequence_item_count(n);
    if (!st && cnt == 0) st = vb_yaml_fail(y, n, "frfs", VB_EMODEL, "frfs lists no file");
    if (!st && !(*es = vb_calloc(cnt, sizeof **es)))
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    void *it = NULL;
    struct fy_node *t;
    for (size_t i = 0; !st && (t = fy_node_sequence_iterate(n, &it)); i++) {
        st = yentry(y, t, i, manifest, o, &(*es)[i], err);
        *ne = i + 1;
        if (!st && i > 0) st = same_grid(&(*es)[0], &(*es)[i], manifest, err);
    }
    return st;
}

int vb_frfset_read_manifest(const char *path, const vb_frfset_read_opts *opts, vb_frfset **out,
                            vb_error *err)
{
    *out = NULL;
    char *text = NULL;
    size_t len = 0;
    int st = vb_file_read(path, &text, &len, err);
    vb_yaml y;
    memset(&y, 0, sizeof y);
    if (!st) st = vb_yaml_parse(&y, text, len, path, err);
    struct fy_node *root = st ? NULL : vb_yaml_root(&y);
    if (!st && !root) st = frfset_fail(err, VB_EMODEL, path, 1, "frfs", "the manifest is empty");
    if (!st) st = vb_yaml_expect_map(&y, root, "manifest");
    if (!st) st = vb_yaml_check_keys(&y, root, top_keys, "");
    entry *e = NULL;
    size_t ne = 0;
    vb_frf_kind kind = VB_FRF_KIND_UNKNOWN;
    if (!st) st = read_entries(&y, root, path, opts, &e, &ne, err);
    if (!st) st = set_kind(&y, root, e, ne, opts, &kind);
    if (!st) st = build(e, ne, kind, path, out, err);
    for (size_t i = 0; i < ne; i++) {
        free(e[i].path);
        vb_frfset_free(e[i].set);
    }
    free(e);
    vb_yaml_free(&y);
    free(text);
    return st;
}
