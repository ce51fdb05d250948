/*
 * frf_sparse_cli.h: the large-model path of `vibra frf` (--sparse, --dense),
 * kept out of cmd_frf.c.
 */
#ifndef VIBRA_CLI_FRF_SPARSE_CLI_H
#define VIBRA_CLI_FRF_SPARSE_CLI_H

#include "modes_sparse_cli.h" /* CLI_MODES_SPARSE_THRESHOLD: one size rule for every command */

typedef struct cli_frf_sparse_args {
    int sparse, dense;                 /* --sparse / --dense */
    const char *input, *output;        /* DOF names, NULL if not given */
    const char *quantity, *method;     /* as given (method must be direct on the sparse path) */
    const char *format, *write;        /* csv|json; output file or NULL */
    double from_hz, to_hz, points;     /* the grid (to_hz 0: not given) */
    double modal_cutoff;               /* --method modal: modes below modal_cutoff · to_hz (> 1) */
    int log, peaks, plot;              /* --log, --peaks, --plot/--plot-data given */
} cli_frf_sparse_args;

/* Run `vibra frf path` on the sparse path when --sparse is given or the model
 * has more than CLI_MODES_SPARSE_THRESHOLD DOFs (and not --dense): *handled = 1
 * and the exit status is returned. Otherwise *handled = 0 and 0 is returned. */
int cli_frf_sparse_run(const char *path, const cli_frf_sparse_args *a, int *handled);

#endif
