/*
 * modes_sparse_cli.h: the large-model path of `vibra modes` (--modes, --band,
 * --sparse, --dense, --max-iter), kept out of cmd_modes.c.
 */
#ifndef VIBRA_CLI_MODES_SPARSE_CLI_H
#define VIBRA_CLI_MODES_SPARSE_CLI_H

/* Models with more DOFs than this take the sparse path unless --dense. */
#define CLI_MODES_SPARSE_THRESHOLD 2000

struct vb_model;

typedef struct cli_modes_sparse_args {
    const char *modes;    /* --modes N, NULL if not given */
    const char *band;     /* --band A:B (Hz), NULL if not given */
    const char *max_iter; /* --max-iter N, NULL if not given */
    const char *ncv;      /* --ncv N (Lanczos vectors), NULL if not given */
    int sparse, dense;    /* --sparse / --dense */
    int damped;           /* --damped */
    int plot;             /* 1 if --plot or --plot-data was given */
    const char *format;   /* table|csv|json */
} cli_modes_sparse_args;

/* The size rule of frf and simulate: which path runs a command on path.
 * Returns 1 for the dense path: --dense; or, without --sparse, a model that
 * does not read (the dense path reports its error its own way), has at most
 * CLI_MODES_SPARSE_THRESHOLD DOFs, or has nonlinear elements. Returns 0 for
 * the sparse path, with *model the model read (NULL under --sparse: the
 * caller reads it after checking its options). Returns minus the exit status
 * when reading ran out of memory (reported here: the dense path's second read
 * could succeed and hide it). */
int cli_sparse_probe(const char *path, int sparse, int dense, struct vb_model **model);

/* Run `vibra modes path` when the options or the model's size call for the
 * sparse path or for a subset of the dense modes: *handled = 1 and the exit
 * status is returned. *handled = 0 (and 0 returned): a plain small model, for
 * the dense path of cmd_modes.c as before. */
int cli_modes_sparse_run(const char *path, const cli_modes_sparse_args *a, int *handled);

#endif
