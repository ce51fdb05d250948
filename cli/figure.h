/*
 * figure.h: saving a figure from a subcommand (--plot FILE), or saying that
 * this vibra was built without plots.
 */
#ifndef VIBRA_CLI_FIGURE_H
#define VIBRA_CLI_FIGURE_H

#include "vibra/error.h"

struct vb_figure;

/* After a figure builder returned status (fig may be NULL then): write fig to
 * path, free it, and return 0 or the exit status after printing the error. */
int cli_save_figure(const char *cmd, int status, struct vb_figure *fig, const vb_error *err,
                    const char *path);

/* 0 if plots are available, else exit status 2 after printing why. */
int cli_plots_available(const char *cmd);

#endif
