/*
 * batch_pool.c: the task threads of `vibra batch` and the coordinator's
 * bookkeeping (batch_pool.h). One mutex guards the queue, the counts and
 * the output, so rows are written one at a time in completion order.
 */
#include "batch_pool.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/alloc.h"

typedef struct slot_arg {
    batch_ctx *c;
    int slot;
    int status;
} slot_arg;

static void *thread_main(void *p)
{
    slot_arg *a = p;
    batch_ctx *c = a->c;
    batch_row row;
    int have = 0;
    size_t task = 0;
    batch_worker worker;
    batch_worker_init(&worker, c->worker_exe);
    for (;;) {
        int more = c->exchange(c, a->slot, have ? &row : NULL, &task);
        if (have) batch_row_free(&row);
        have = 0;
        if (!more) break;
        if (batch_task_run(c->m, task, c->exe, c->worker_exe ? &worker : NULL, &row) != 0) {
            batch_row_free(&row);
            a->status = VB_ENOMEM;
            break;
        }
        have = 1;
    }
    batch_worker_stop(&worker);
    return NULL;
}

int batch_pool_run(batch_ctx *c, int threads)
{
    if (threads < 1) threads = 1;
    pthread_t *th = vb_calloc((size_t)threads, sizeof *th);
    slot_arg *args = vb_calloc((size_t)threads, sizeof *args);
    int st = 0, started = 0;
    if (!th || !args) st = VB_ENOMEM;
    for (int i = 0; !st && i < threads; i++) {
        args[i] = (slot_arg){c, i, 0};
        if (pthread_create(&th[i], NULL, thread_main, &args[i]) != 0) {
            if (i == 0) st = errno ? errno : EAGAIN;
            break;
        }
        started++;
    }
    for (int i = 0; i < started; i++) {
        pthread_join(th[i], NULL);
        if (args[i].status) st = args[i].status;
    }
    free(th);
    free(args);
    return st;
}

volatile sig_atomic_t batch_interrupted;

/* A row of a task that died of the same signal that stops the batch is not
 * the task's result: it is left out, so that --resume runs the task again. */
static int killed_by_stop(const batch_row *row)
{
    int sig = row->exit_code - 128;
    return batch_interrupted && row->status == BATCH_FAILED &&
           (sig == SIGINT || sig == SIGTERM || sig == SIGHUP);
}

int batch_take(batch_ctx *c, size_t *task)
{
    pthread_mutex_lock(&c->lock);
    int more = !c->write_status && !batch_interrupted && c->next < c->n_todo;
    if (more) *task = c->todo[c->next++];
    pthread_mutex_unlock(&c->lock);
    return more;
}

void batch_record(batch_ctx *c, const batch_row *row)
{
    pthread_mutex_lock(&c->lock);
    if (!c->write_status && !killed_by_stop(row)) {
        c->write_status = batch_out_write(c->out, row, c->write_msg, sizeof c->write_msg);
        if (!c->write_status) {
            c->counts[row->status]++;
            c->n_done++;
            cli_progress_update(&c->progress, (double)c->n_done);
        }
    }
    pthread_mutex_unlock(&c->lock);
}

int batch_local_exchange(batch_ctx *c, int slot, const batch_row *row, size_t *task)
{
    (void)slot;
    if (row) batch_record(c, row);
    return batch_take(c, task);
}
