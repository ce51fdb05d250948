/*
 * matrices_yaml_impl.h: the `matrices:` entry of a model file (whole K, M and
 * C from Matrix Market files, docs/model-format.md), read by the model reader
 * (model_yaml.c); private to src/io.
 */
#ifndef VIBRA_MATRICES_YAML_IMPL_H
#define VIBRA_MATRICES_YAML_IMPL_H

#include "io/yaml_impl.h"
#include "vibra/model/model.h"

/* Largest count of M's non-empty rows for which M is checked positive
 * definite there by a dense Cholesky factorisation; above it only its 2×2
 * principal minors are checked (m_ij² <= m_ii m_jj). */
#define VB_MATRICES_CHOLESKY_MAX 2000

/* Read root's `matrices: {k, m, c (optional), dofs (optional)}` (absent is
 * fine) into model->matrices, adding one DOF per row in order (named by the
 * dofs file, one name a line with an optional second column translation or
 * rotation; else dof1..dofN), each with M's diagonal as its mass. Paths are
 * relative to the model file's folder. Checks: equal sizes of K, M, C and
 * the names; M's diagonal >= 0 and not all zero, a zero diagonal only on an
 * empty row, M positive definite on its non-empty rows. Errors name the file,
 * line and key (VB_EMODEL, VB_EPARSE, VB_EIO as the Matrix Market reader). */
int vb_matrices_yaml_read(const vb_yaml *y, struct fy_node *root, vb_model *model);

#endif
