/*
 * batch_worker.h: long-lived worker processes of `vibra batch`.
 *
 * Starting a process per task costs more than most tasks: a fork of vibra
 * (75 shared libraries) takes several ms of CPU in page-table copies,
 * copy-on-write faults and lazy symbol binding, and a new program ~60 ms,
 * against well under a millisecond for the response spectra of a record.
 * So each task thread keeps one worker: a vibra program started once
 * (posix_spawn of the executable with the hidden first argument
 * BATCH_WORKER_ARG, so no fork of a threaded or MPI process) that runs its
 * tasks one after another, in-process, with its stdout and stderr on two
 * temporary files the thread reads after each task.
 *
 * Only commands that keep no state from one run to the next run in a worker
 * (batch_worker_reusable: their option variables are reset before each run,
 * and they hold no other static state); every other command still gets a
 * process of its own. A worker is replaced after a task that did not exit 0
 * (an error path may leave memory behind) and after BATCH_WORKER_MAX_TASKS
 * tasks, and a worker that dies takes only its current task with it: that
 * task's row is "failed" with the signal, and the next task starts a new
 * worker.
 *
 * Protocol, over two pipes on the worker's descriptors 3 (requests) and 4
 * (replies): a request is a 4-byte length and that many bytes of
 * NUL-terminated arguments (the command name first); the reply is the
 * command's 4-byte exit status, sent after its output is flushed. End of
 * file on the request pipe ends the worker (exit 0).
 */
#ifndef VIBRA_CLI_BATCH_WORKER_H
#define VIBRA_CLI_BATCH_WORKER_H

#include <stddef.h>
#include <sys/types.h>

#define BATCH_WORKER_ARG "--batch-worker"
#define BATCH_WORKER_MAX_TASKS 1000

typedef struct batch_worker {
    const char *exe; /* the vibra program workers run */
    pid_t pid;      /* 0: none running */
    int req, reply; /* our ends of the two pipes */
    int fd_out, fd_err; /* the worker's stdout and stderr (shared file offsets) */
    long tasks;     /* tasks run by this worker */
} batch_worker;

/* A worker slot with nothing running; its workers will run exe. */
void batch_worker_init(batch_worker *w, const char *exe);

/* 1 when the command can run in a worker (batch_worker.c lists them). */
int batch_worker_reusable(const char *command);

/* Run argv (NULL-terminated; argv[0] the command) in w, starting a worker
 * if none runs. *code: the exit status, 128 + N for
 * signal N; the output and the error text are read from w->fd_out and
 * w->fd_err from offset 0. 0, or -1 with message set when no worker could
 * be started or talked to (then the task did not run). */
int batch_worker_run(batch_worker *w, char *const argv[], int *code, char *message,
                     size_t message_size);

/* End the worker (if any) and close its files. */
void batch_worker_stop(batch_worker *w);

/* The worker program's side: serve requests until end of file (main.c
 * calls it when argv[1] is BATCH_WORKER_ARG); returns the exit status. */
int batch_worker_main(void);

#endif
