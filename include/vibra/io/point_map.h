/*
 * vibra/io/point_map.h: the map from measured DOFs to a model's DOFs, for
 * test-analysis correlation (`vibra correlate`, docs/correlate.md):
 *
 *   map:
 *     - {dof: "1+Z", model: floor1, sign: 1}
 *     - {dof: "2-Z", model: floor2, sign: -1}   # sensor mounted the other way
 *
 * dof is a measured DOF label as the identified-modes JSON names it (its
 * "dofs" list: a Universal-File point and direction, or a channel name);
 * model is a DOF name of the model (docs/model-format.md: the names under
 * masses, springs, ...); sign is +1 or -1 (default +1) and multiplies the
 * measured component before it is compared. Every error names the file,
 * line and key; an unknown model DOF names the nearest existing one; a
 * measured DOF or a model DOF mapped twice is refused. The caller frees the
 * map with vb_point_map_free.
 */
#ifndef VIBRA_POINT_MAP_H
#define VIBRA_POINT_MAP_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/model/model.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_point_map_entry {
    char *dof;       /* measured DOF label */
    size_t model_dof; /* index into the model's DOFs */
    double sign;     /* +1 or -1 */
    long line;       /* line of the entry in the file */
} vb_point_map_entry;

typedef struct vb_point_map {
    size_t n;
    vb_point_map_entry *entry;
} vb_point_map;

/* VB_EIO (unreadable), VB_EPARSE (syntax), VB_EMODEL (schema: missing or
 * unknown keys, unknown model DOF, bad sign, duplicates, an empty map). */
int vb_point_map_read(const char *path, const vb_model *model, vb_point_map *out, vb_error *err);
void vb_point_map_free(vb_point_map *m);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
