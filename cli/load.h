/*
 * load.h: read a model file and assemble it, reporting errors the CLI way.
 */
#ifndef VIBRA_CLI_LOAD_H
#define VIBRA_CLI_LOAD_H

#include "vibra/modal.h"
#include "vibra/model.h"

/* Read path and assemble it. Returns 0, or the exit status after printing the
 * error (then *model is NULL and sys is empty). The caller frees both. */
int cli_load_system(const char *path, vb_model **model, vb_system *sys);

/* cli_load_system, then the modes with default options. Returns 0, or the exit
 * status after printing the error (then nothing is left to free). The caller
 * frees modes, sys and model. */
int cli_load_modes(const char *path, vb_model **model, vb_system *sys, vb_modes *modes);

#endif
