/*
 * point_map.c: reading the measured-to-model DOF map (vibra/io/point_map.h)
 * through the schema-checked YAML helpers (yaml_impl.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/yaml_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/io/point_map.h"

static const char *const entry_keys[] = {"dof", "model", "sign", NULL};
static const char *const top_keys[] = {"map", NULL};

/* "unknown DOF" with the nearest model DOF name when there is one. */
static int unknown_dof(const vb_yaml *y, struct fy_node *node, const char *key,
                       const vb_model *model, const char *name)
{
    const char **names = vb_malloc((model->n_dofs ? model->n_dofs : 1) * sizeof *names);
    if (!names) return vb_yaml_fail(y, node, key, VB_ENOMEM, "out of memory");
    for (size_t i = 0; i < model->n_dofs; i++)
        names[i] = model->dofs[i].name;
    const char *near = vb_yaml_nearest_name(name, model->n_dofs, names);
    int s = near ? vb_yaml_fail(y, node, key, VB_EMODEL,
                                "the model has no DOF '%s' (did you mean '%s'?)", name, near)
                 : vb_yaml_fail(y, node, key, VB_EMODEL,
                                "the model has no DOF '%s' (it has %zu DOFs, e.g. '%s')", name,
                                model->n_dofs, model->n_dofs ? names[0] : "");
    free(names);
    return s;
}

static int read_entry(const vb_yaml *y, struct fy_node *e, size_t i, const vb_model *model,
                      vb_point_map_entry *out)
{
    char path[48], key[64];
    snprintf(path, sizeof path, "map[%zu]", i + 1);
    int s = vb_yaml_expect_map(y, e, path);
    if (!s) s = vb_yaml_check_keys(y, e, entry_keys, path);
    if (s) return s;
    out->line = vb_yaml_line(e);
    struct fy_node *d = vb_yaml_get(e, "dof"), *m = vb_yaml_get(e, "model");
    snprintf(key, sizeof key, "%s.%s", path, !d ? "dof" : "model");
    if (!d || !m) return vb_yaml_fail(y, e, key, VB_EMODEL, "missing key");
    snprintf(key, sizeof key, "%s.dof", path);
    if ((s = vb_yaml_string(y, d, key, &out->dof))) return s;
    if (!out->dof[0]) return vb_yaml_fail(y, d, key, VB_EMODEL, "empty DOF label");
    char *name = NULL;
    snprintf(key, sizeof key, "%s.model", path);
    if ((s = vb_yaml_string(y, m, key, &name))) return s;
    long k = vb_model_find_dof(model, name);
    if (k < 0) s = unknown_dof(y, m, key, model, name);
    free(name);
    if (s) return s;
    out->model_dof = (size_t)k;
    out->sign = 1;
    struct fy_node *sg = vb_yaml_get(e, "sign");
    if (sg) {
        snprintf(key, sizeof key, "%s.sign", path);
        if ((s = vb_yaml_number(y, sg, key, &out->sign))) return s;
        if (out->sign != 1 && out->sign != -1)
            return vb_yaml_fail(y, sg, key, VB_EMODEL, "sign must be 1 or -1, not %g", out->sign);
    }
    return VB_OK;
}

static int check_unique(const vb_yaml *y, struct fy_node *list, const vb_point_map *m,
                        const vb_model *model)
{
    for (size_t i = 0; i < m->n; i++)
        for (size_t j = 0; j < i; j++) {
            char key[48];
            snprintf(key, sizeof key, "map[%zu]", i + 1);
            struct fy_node *e = fy_node_sequence_get_by_index(list, (int)i);
            if (strcmp(m->entry[i].dof, m->entry[j].dof) == 0)
                return vb_yaml_fail(y, e, key, VB_EMODEL, "measured DOF '%s' is mapped twice",
                                    m->entry[i].dof);
            if (m->entry[i].model_dof == m->entry[j].model_dof)
                return vb_yaml_fail(y, e, key, VB_EMODEL,
                                    "model DOF '%s' is mapped twice (entries %zu and %zu)",
                                    model->dofs[m->entry[i].model_dof].name, j + 1, i + 1);
        }
    return VB_OK;
}

static int read_doc(vb_yaml *y, const vb_model *model, vb_point_map *out)
{
    struct fy_node *root = vb_yaml_root(y);
    if (!root)
        return vb_yaml_fail(y, NULL, "map", VB_EMODEL, "no map: the file is empty");
    int s = vb_yaml_expect_map(y, root, "map");
    if (!s) s = vb_yaml_check_keys(y, root, top_keys, "");
    if (s) return s;
    struct fy_node *list = vb_yaml_get(root, "map");
    if (!list) return vb_yaml_fail(y, root, "map", VB_EMODEL, "missing key");
    if ((s = vb_yaml_expect_seq(y, list, "map"))) return s;
    size_t n = (size_t)fy_node_sequence_item_count(list);
    if (!n) return vb_yaml_fail(y, root, "map", VB_EMODEL, "the map has no entries");
    out->entry = vb_calloc(n, sizeof *out->entry);
    if (!out->entry) return vb_yaml_fail(y, list, "map", VB_ENOMEM, "out of memory");
    void *it = NULL;
    struct fy_node *e;
    for (size_t i = 0; (e = fy_node_sequence_iterate(list, &it)); i++) {
        out->n = i + 1;
        if ((s = read_entry(y, e, i, model, &out->entry[i]))) return s;
    }
    return check_unique(y, list, out, model);
}

int vb_point_map_read(const char *path, const vb_model *model, vb_point_map *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    vb_yaml y;
    int s = vb_yaml_load(&y, path, err);
    if (!s) s = read_doc(&y, model, out);
    vb_yaml_free(&y);
    if (s) vb_point_map_free(out);
    return s;
}

void vb_point_map_free(vb_point_map *m)
{
    if (!m) return;
    for (size_t i = 0; i < m->n; i++)
        free(m->entry[i].dof);
    free(m->entry);
    memset(m, 0, sizeof *m);
}
