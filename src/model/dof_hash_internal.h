/*
 * dof_hash_internal.h: a look inside the model's DOF-name hash (model.c), for
 * the complexity test (tests/model/test_dof_hash.c); not installed.
 */
#ifndef VIBRA_DOF_HASH_INTERNAL_H
#define VIBRA_DOF_HASH_INTERNAL_H

#include <stddef.h>

#include "vibra/model/model.h"

/* Slots vb_model_find_dof looks at to find (or miss) name: 1 for a lookup that
 * hits its first slot; 0 if the model has no hash (no DOF added yet). */
size_t vb_model_dof_probes(const vb_model *model, const char *name);

#endif
