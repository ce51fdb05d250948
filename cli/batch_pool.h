/*
 * batch_pool.h: the threads of `vibra batch` that run tasks, and the shared
 * state they hand rows to (one machine: straight to the output; a worker MPI
 * rank: to the coordinator, batch_mpi.c).
 *
 * Each thread loops: exchange(finished row or NULL) -> next task index, run
 * it (batch_task_run), until exchange says there is nothing left. Tasks are
 * handed out one at a time, so long and short tasks mix.
 */
#ifndef VIBRA_CLI_BATCH_POOL_H
#define VIBRA_CLI_BATCH_POOL_H

#include <pthread.h>
#include <stddef.h>

#include "batch_out.h"
#include "batch_run.h"
#include "progress_line.h"

typedef struct batch_ctx batch_ctx;

/* Hand in row (NULL on the first call; the callee does not keep it) and get
 * the next task into *task; 0 when there is none (the thread ends). slot is
 * the thread's number on its rank. */
typedef int (*batch_exchange_fn)(batch_ctx *c, int slot, const batch_row *row, size_t *task);

struct batch_ctx {
    const vb_batch_manifest *m;
    const char *exe;        /* the program a task of its own runs (NULL: a fork) */
    const char *worker_exe; /* the program of the long-lived workers (NULL: none, --fresh) */
    batch_exchange_fn exchange;
    pthread_mutex_t lock;
    /* the coordinator's state (rank 0 or the only process) */
    batch_out *out;
    size_t *todo; /* task indices still to run */
    size_t n_todo, next;
    size_t n_total, n_done, counts[3];
    int write_status; /* 0, or the exit status of a failed write (no more tasks handed out) */
    char write_msg[1024];
    cli_progress progress;
    /* a worker rank's state (batch_mpi.c) */
    int rank;
    long die_after; /* VIBRA_BATCH_TEST_DIE_AFTER: raise SIGKILL after this many tasks; 0 never */
    long ran;
};

/* Set by SIGINT, SIGTERM or SIGHUP (cmd_batch.c): no more tasks are handed
 * out, and rows of tasks killed by that signal are not written. */
#include <signal.h>
extern volatile sig_atomic_t batch_interrupted;

/* Run threads threads (>= 1) until exchange ends each; 0, or VB_ENOMEM /
 * an errno when threads could not be made. */
int batch_pool_run(batch_ctx *c, int threads);

/* The coordinator's part: record a finished row (write it, count it, update
 * the progress line) and hand out the next task; thread-safe. */
int batch_local_exchange(batch_ctx *c, int slot, const batch_row *row, size_t *task);
/* Record a row only (rows that come from other ranks); thread-safe. */
void batch_record(batch_ctx *c, const batch_row *row);
/* Take the next task index; 0 when none is left. */
int batch_take(batch_ctx *c, size_t *task);

/* MPI (batch_mpi.c). 1 when this process was started by mpirun/mpiexec
 * with more than one process (OMPI_COMM_WORLD_SIZE, PMI_SIZE). */
int batch_mpi_launched(void);
/* MPI_Init_thread; *rank and *size. 0, or an exit status with msg set (2:
 * vibra was built without MPI). */
int batch_mpi_init(int *rank, int *size, char *msg, size_t msg_size);
/* Rank 0's status told to every rank (a collective call); returns it. */
int batch_mpi_agree(int status);
/* Run the batch: rank 0 coordinates (c->out open, c->todo filled) and runs
 * up to jobs threads of tasks itself, other ranks run jobs threads each.
 * Returns this rank's exit status. */
int batch_mpi_run(batch_ctx *c, int jobs);
void batch_mpi_finalize(void);

#endif
