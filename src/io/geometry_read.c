/*
 * geometry_read.c: test geometry (vibra/io/geometry_io.h) from YAML or from
 * Universal File datasets 15 / 2411 (nodes) and 82 (trace lines).
 */
#include "vibra/io/geometry_io.h"
#include "io/file_impl.h"
#include "io/uff58_internal.h"
#include "io/yaml_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct gbuild {
    vb_geometry *g;
    size_t cap_p, cap_l;
} gbuild;

void vb_geometry_free(vb_geometry *g)
{
    if (!g) return;
    free(g->name);
    free(g->xyz);
    free(g->line);
    free(g);
}

size_t vb_geometry_find(const vb_geometry *g, const char *name)
{
    for (size_t i = 0; i < g->n_points; i++)
        if (strcmp(g->name[i], name) == 0) return i;
    return (size_t)-1;
}

static int add_point(gbuild *b, const char *name, const double *xyz, vb_error *err)
{
    vb_geometry *g = b->g;
    size_t cap = b->cap_p;
    if (vb_util_grow((void **)&g->name, &cap, g->n_points + 1, sizeof *g->name))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    cap = b->cap_p;
    if (vb_util_grow((void **)&g->xyz, &cap, g->n_points + 1, 3 * sizeof(double)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    b->cap_p = cap;
    snprintf(g->name[g->n_points], VB_DOF_NAME_MAX, "%s", name);
    memcpy(g->xyz + 3 * g->n_points, xyz, 3 * sizeof(double));
    g->n_points++;
    return VB_OK;
}

static int add_line(gbuild *b, size_t a, size_t c, vb_error *err)
{
    vb_geometry *g = b->g;
    if (vb_util_grow((void **)&g->line, &b->cap_l, g->n_lines + 1, 2 * sizeof(size_t)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    g->line[2 * g->n_lines] = a;
    g->line[2 * g->n_lines + 1] = c;
    g->n_lines++;
    return VB_OK;
}

static int fail_at(vb_error *err, int status, const char *file, long line, const char *key,
                   const char *msg, const char *what)
{
    vb_error_set(err, status, msg, what);
    vb_error_locate(err, file, line, 0, key);
    return status;
}

/* ---- UFF ---- */

static int uff15(uff_cursor *c, gbuild *b, int two_line)
{
    const char *s;
    size_t n;
    while (uff_get_line(c, &s, &n)) {
        if (uff_is_delim(s, n)) return VB_OK;
        double v[7];
        size_t k = uff_numbers(s, n, v, 7);
        double xyz[3];
        if (two_line) {
            if (k < 1) return uff_fail(c, "%s", "dataset 2411: node line needs a label");
            if (!uff_get_line(c, &s, &n) || uff_numbers(s, n, xyz, 3) != 3)
                return uff_fail(c, "%s", "dataset 2411: node needs x, y, z on its second line");
        } else {
            if (k != 7)
                return uff_fail(c, "%s", "dataset 15: a node line needs label, 3 fields, x, y, z");
            memcpy(xyz, v + 4, sizeof xyz);
        }
        char name[32];
        snprintf(name, sizeof name, "%.0f", v[0]);
        if (vb_geometry_find(b->g, name) != (size_t)-1)
            return fail_at(c->err, VB_EPARSE, c->path, c->line, "node", "node %s defined twice",
                           name);
        int st = add_point(b, name, xyz, c->err);
        if (st) return st;
    }
    return VB_OK;
}

static int uff82(uff_cursor *c, gbuild *b, size_t **pend, size_t *npend, size_t *cap)
{
    const char *s;
    size_t n;
    double h[3];
    if (!uff_get_line(c, &s, &n) || uff_numbers(s, n, h, 3) < 2 || !(h[1] >= 0) || h[1] > 1e7)
        return uff_fail(c, "%s",
                        "dataset 82: record 1 needs trace line number, node count, colour");
    size_t count = (size_t)h[1], got = 0;
    if (!uff_get_line(c, &s, &n)) return uff_fail(c, "%s", "dataset 82 ends before its name line");
    long prev = 0;
    while (got < count) {
        if (!uff_get_line(c, &s, &n) || uff_is_delim(s, n))
            return uff_fail(c, "%s", "dataset 82: fewer node labels than its count");
        double v[8];
        size_t k = uff_numbers(s, n, v, 8);
        for (size_t i = 0; i < k && got < count; i++, got++) {
            long node = uff_whole(v[i], -1);
            if (node < 0)
                return uff_fail(c, "%s", "dataset 82: node labels must be whole numbers >= 0");
            if (node != 0 && prev != 0) {
                if (vb_util_grow((void **)pend, cap, *npend + 2, sizeof **pend))
                    return vb_error_set(c->err, VB_ENOMEM, "out of memory");
                (*pend)[(*npend)++] = (size_t)prev;
                (*pend)[(*npend)++] = (size_t)node;
            }
            prev = node;
        }
        if (k == 0) return uff_fail(c, "%s", "dataset 82: a node line holds no label");
    }
    uff_skip_dataset(c);
    (void)b;
    return VB_OK;
}

static int read_uff(const char *path, gbuild *b, vb_error *err)
{
    char *buf = NULL;
    size_t len = 0, *pend = NULL, npend = 0, cap = 0;
    int st = vb_file_read(path, &buf, &len, err);
    uff_cursor c = {buf, len, 0, 0, path, err};
    const char *s;
    size_t n;
    while (!st && uff_get_line(&c, &s, &n)) {
        if (!uff_is_delim(s, n) || !uff_get_line(&c, &s, &n)) continue;
        int binary, t = uff_dataset_type(s, n, &binary);
        if (t == 15 || t == 2411)
            st = uff15(&c, b, t == 2411);
        else if (t == 82)
            st = uff82(&c, b, &pend, &npend, &cap);
        else
            uff_skip_dataset(&c);
    }
    if (!st && b->g->n_points == 0)
        st = fail_at(err, VB_EPARSE, path, 0, NULL, "%s",
                     "no node dataset (15 or 2411) in the file: no geometry");
    for (size_t i = 0; !st && i < npend; i += 2) {
        char a[32], z[32];
        snprintf(a, sizeof a, "%zu", pend[i]);
        snprintf(z, sizeof z, "%zu", pend[i + 1]);
        size_t ia = vb_geometry_find(b->g, a), iz = vb_geometry_find(b->g, z);
        if (ia == (size_t)-1 || iz == (size_t)-1)
            st = fail_at(err, VB_EPARSE, path, 0, "dataset 82",
                         "trace line node %s is not a node of the file", ia == (size_t)-1 ? a : z);
        else
            st = add_line(b, ia, iz, err);
    }
    free(pend);
    free(buf);
    return st;
}

/* ---- YAML ---- */

static const char *const point_keys[] = {"name", "x", "y", "z", NULL};
static const char *const top_keys[] = {"points", "lines", NULL};

static int ypoint(const vb_yaml *y, struct fy_node *p, size_t i, gbuild *b)
{
    char path[40], *name = NULL;
    snprintf(path, sizeof path, "points[%zu]", i);
    int st = vb_yaml_expect_map(y, p, path);
    if (!st) st = vb_yaml_check_keys(y, p, point_keys, path);
    struct fy_node *nm = st ? NULL : vb_yaml_get(p, "name");
    if (!st && !nm) st = vb_yaml_fail(y, p, path, VB_EMODEL, "missing key 'name'");
    if (!st) st = vb_yaml_string(y, nm, path, &name);
    if (!st && (!name[0] || strlen(name) >= VB_DOF_NAME_MAX))
        st = vb_yaml_fail(y, nm, path, VB_EMODEL, "point name must have 1 to %d characters",
                          VB_DOF_NAME_MAX - 1);
    if (!st && vb_geometry_find(b->g, name) != (size_t)-1)
        st = vb_yaml_fail(y, nm, path, VB_EMODEL, "point '%s' is defined twice", name);
    double xyz[3] = {0, 0, 0};
    if (!st) st = vb_yaml_required_number(y, p, "x", path, &xyz[0]);
    if (!st) st = vb_yaml_required_number(y, p, "y", path, &xyz[1]);
    struct fy_node *z = st ? NULL : vb_yaml_get(p, "z");
    if (!st && z) st = vb_yaml_number(y, z, "z", &xyz[2]);
    if (!st) st = add_point(b, name, xyz, y->err);
    free(name);
    return st;
}

static int yline(const vb_yaml *y, struct fy_node *l, size_t i, gbuild *b)
{
    char path[40];
    snprintf(path, sizeof path, "lines[%zu]", i);
    int st = vb_yaml_expect_seq(y, l, path);
    if (!st && fy_node_sequence_item_count(l) != 2)
        st = vb_yaml_fail(y, l, path, VB_EMODEL, "a line joins two points: [a, b]");
    size_t idx[2] = {0, 0};
    for (int k = 0; !st && k < 2; k++) {
        struct fy_node *e = fy_node_sequence_get_by_index(l, k);
        char *s = NULL;
        st = vb_yaml_string(y, e, path, &s);
        if (!st && (idx[k] = vb_geometry_find(b->g, s)) == (size_t)-1)
            st = vb_yaml_fail(y, e, path, VB_EMODEL, "'%s' is not one of the points", s);
        free(s);
    }
    if (!st) st = add_line(b, idx[0], idx[1], y->err);
    return st;
}

static int read_yaml(const char *path, gbuild *b, vb_error *err)
{
    char *text = NULL;
    size_t len = 0;
    int st = vb_file_read(path, &text, &len, err);
    vb_yaml y;
    memset(&y, 0, sizeof y);
    if (!st) st = vb_yaml_parse(&y, text, len, path, err);
    struct fy_node *root = st ? NULL : vb_yaml_root(&y), *n;
    if (!st && !root)
        st = fail_at(err, VB_EMODEL, path, 1, "points", "%s", "the geometry file is empty");
    if (!st) st = vb_yaml_expect_map(&y, root, "geometry");
    if (!st) st = vb_yaml_check_keys(&y, root, top_keys, "");
    if (!st && !(n = vb_yaml_get(root, "points")))
        st = vb_yaml_fail(&y, root, "points", VB_EMODEL, "missing key 'points'");
    if (!st) st = vb_yaml_expect_seq(&y, n, "points");
    void *it = NULL;
    struct fy_node *t;
    for (size_t i = 0; !st && (t = fy_node_sequence_iterate(n, &it)); i++)
        st = ypoint(&y, t, i, b);
    if (!st && b->g->n_points == 0) st = vb_yaml_fail(&y, n, "points", VB_EMODEL, "no points");
    if (!st && (n = vb_yaml_get(root, "lines")) && !(st = vb_yaml_expect_seq(&y, n, "lines"))) {
        it = NULL;
        for (size_t i = 0; !st && (t = fy_node_sequence_iterate(n, &it)); i++)
            st = yline(&y, t, i, b);
    }
    vb_yaml_free(&y);
    free(text);
    return st;
}

int vb_geometry_read(const char *path, vb_geometry **out, vb_error *err)
{
    *out = NULL;
    gbuild b = {vb_calloc(1, sizeof(vb_geometry)), 0, 0};
    if (!b.g) return vb_error_set(err, VB_ENOMEM, "out of memory");
    size_t n = strlen(path);
    int uff =
        n > 4 && (strcasecmp(path + n - 4, ".uff") == 0 || strcasecmp(path + n - 4, ".unv") == 0);
    int st = uff ? read_uff(path, &b, err) : read_yaml(path, &b, err);
    if (st)
        vb_geometry_free(b.g);
    else
        *out = b.g;
    return st;
}
