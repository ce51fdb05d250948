/*
 * batch_run.h: one task of `vibra batch` run as a child process, and its row.
 *
 * A task runs as `command input options... --quiet` in a child process: by
 * default a fork of this process that calls the command's function (no
 * program start-up), with --exec a new vibra process (posix_spawn), stdin /dev/null, stdout and
 * stderr into unlinked temporary files read back when the child ends. A study task first writes its
 * model from the template (batch_study.c) and adds
 * `--format json`, then picks its quantities out of the JSON output.
 * Ownership: batch_task_run fills a row the caller frees with batch_row_free.
 */
#ifndef VIBRA_CLI_BATCH_RUN_H
#define VIBRA_CLI_BATCH_RUN_H

#include <stddef.h>

#include "batch_worker.h"
#include "vibra/io/batch_manifest.h"

typedef enum batch_status { BATCH_OK, BATCH_BAD_INPUT, BATCH_FAILED } batch_status;

extern const char *const batch_status_names[3]; /* "ok", "bad_input", "failed" */

typedef struct batch_row {
    size_t task; /* index into the manifest's tasks */
    batch_status status;
    int exit_code;  /* the child's exit status, 128 + N for signal N; 2 when not spawned */
    double seconds; /* wall time of the task */
    char *message;  /* "" when ok */
    char *output;   /* the command's stdout for plain tasks, "" for study tasks */
    size_t output_len;
    double *values;     /* study tasks: parameters then collected quantities */
    unsigned char *has; /* 1 where values[i] is set */
    size_t n_values;
} batch_row;

void batch_row_free(batch_row *r);

/* Run task i of m: in the worker w (NULL: none) when its command runs in
 * workers, else in a new process of the executable exe (NULL: a fork of
 * this process); fills r (never fails: a failure becomes the row's status
 * and message). Returns 0, or VB_ENOMEM when even the row could
 * not be made. */
int batch_task_run(const vb_batch_manifest *m, size_t i, const char *exe, batch_worker *w,
                   batch_row *r);

/* Run argv (NULL-terminated, argv[1] the command) and capture: in the worker
 * w when w is not NULL and the command runs in workers (batch_worker.h),
 * else in a new process: exe spawned with argv, or (exe NULL) a fork that
 * runs argv[1]'s command. Waits for the end. *out (malloc'ed,
 * NUL-terminated) is stdout; message gets the last "vibra: error:" line of
 * stderr, else its last line. Returns the exit code (128+N for signal N) or
 * -1 when the child could not be started (message says why). */
int batch_spawn(const char *exe, batch_worker *w, char *const argv[], char **out, size_t *out_len,
                char *message, size_t message_size);

/* An unlinked temporary file (close-on-exec) in $TMPDIR or /tmp; -1 on failure. */
int batch_temp_fd(void);

/* *code: the exit code of wait status ws (128 + N for signal N; message
 * names the signal). Returns 0. */
int batch_wait_status(int ws, int *code, char *message, size_t message_size);

/* The study part (batch_study.c): write the model of study task t from its
 * template into a new file (*path, malloc'ed; the caller unlinks and frees it).
 * 0, or -1 with message set (a bad template: bad input). */
int batch_study_write_model(const vb_batch_manifest *m, const vb_batch_task *t, char **path,
                            char *message, size_t message_size);
/* Fill r->values with the study's parameters and the quantities collected
 * from json; -1 with message set when one is missing. */
int batch_study_collect(const vb_batch_manifest *m, const vb_batch_task *t, const char *json,
                        size_t len, batch_row *r, char *message, size_t message_size);

#endif
