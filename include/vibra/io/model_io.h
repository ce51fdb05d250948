/*
 * vibra/io/model_io.h: reading models from YAML files.
 *
 * The schema (docs/model-format.md) has the top-level keys name, masses,
 * springs, dampers and damping. Every error names the file, the 1-based line
 * and the key at fault. On success *model is a new vb_model that the caller
 * frees with vb_model_free; on failure *model is NULL.
 */
#ifndef VIBRA_MODEL_IO_H
#define VIBRA_MODEL_IO_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/model/model.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Read and validate the model in the YAML file at path. VB_EIO if the file
 * cannot be read, VB_EPARSE for a YAML syntax error, VB_EMODEL for a schema
 * or model error. */
int vb_model_read_yaml(const char *path, vb_model **model, vb_error *err);

/* The same from text in memory (len bytes); source names it in messages. */
int vb_model_parse_yaml(const char *text, size_t len, const char *source, vb_model **model,
                        vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
