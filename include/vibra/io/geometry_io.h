/*
 * vibra/io/geometry_io.h: test geometry for mode-shape display: named
 * points with coordinates and optional trace lines between them.
 *
 * Sources:
 *   YAML  points: [{name, x, y, z}]   (z optional, 0)
 *         lines: [[a, b], ...]        (optional, point names)
 *   UFF   dataset 15 (nodes: label, 3 coordinate systems / colour, x y z in
 *         one line) or 2411 (two lines per node: label ... then x y z), and
 *         dataset 82 (trace lines: id, node count, colour; a name line; the
 *         node labels, 8 a line, 0 lifting the pen between runs).
 * Coordinates are taken as written: coordinate systems (dataset 18/2420)
 * are not applied. The format is chosen by the
 * extension (.uff/.unv: UFF, else YAML). The caller frees with
 * vb_geometry_free. Errors carry file, line and key (VB_EMODEL, VB_EPARSE),
 * VB_EIO, VB_ENOMEM.
 *
 * Validated (tests/io/test_frfset_read.c) on files written by the test and
 * on TestLab_161_164_18_15_82.uff of ../shared/refdata/pyuff.
 */
#ifndef VIBRA_GEOMETRY_IO_H
#define VIBRA_GEOMETRY_IO_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/ident/frfset.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_geometry {
    size_t n_points;
    char (*name)[VB_DOF_NAME_MAX]; /* n_points names */
    double *xyz;                   /* 3 n_points: x, y, z of point i at 3 i */
    size_t n_lines;
    size_t *line; /* 2 n_lines point indices: line l joins line[2l], line[2l+1] */
} vb_geometry;

int vb_geometry_read(const char *path, vb_geometry **out, vb_error *err);
void vb_geometry_free(vb_geometry *g);

/* Index of the point named name, or (size_t)-1. */
size_t vb_geometry_find(const vb_geometry *g, const char *name);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
