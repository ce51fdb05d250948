/*
 * simulate_sparse_cli.h: the large-model path of `vibra simulate` (--sparse,
 * --dense), kept out of cmd_simulate.c.
 */
#ifndef VIBRA_CLI_SIMULATE_SPARSE_CLI_H
#define VIBRA_CLI_SIMULATE_SPARSE_CLI_H

#include "modes_sparse_cli.h" /* CLI_MODES_SPARSE_THRESHOLD: one size rule for every command */
#include "vibra/write/response_write.h"

typedef struct cli_simulate_sparse_args {
    int sparse, dense;          /* --sparse / --dense */
    const char *method;         /* NULL: newmark on the sparse path */
    double duration, dt;        /* dt NAN: duration/1000 */
    double beta, gamma, alpha, spp;
    const char *format, *write; /* csv|json; output file or NULL */
    int spring_forces, reaction, plot;
} cli_simulate_sparse_args;

/* Run `vibra simulate path` on the sparse path when --sparse is given or the
 * model has more than CLI_MODES_SPARSE_THRESHOLD DOFs (and not --dense):
 * *handled = 1 and the exit status is returned. Otherwise *handled = 0, 0. */
int cli_simulate_sparse_run(const char *path, const cli_simulate_sparse_args *a, int *handled);

#endif
