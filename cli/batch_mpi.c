/*
 * batch_mpi.c: `mpirun -n P vibra batch ...`: the tasks shared among MPI
 * ranks (batch_pool.h, docs/batch.md).
 *
 * Rank 0 coordinates: it has read the manifest and opened the output, runs
 * its own task threads (batch_pool.c) in a helper thread and, on its main
 * thread, answers the other ranks. Each worker rank first says how many task
 * threads it runs (tag HELLO); each of its threads then sends a REQUEST
 * holding the row it just finished (none the first time) and gets back the
 * next task index, or -1 to stop, on tag TASK + its slot. Tasks are handed
 * out one at a time, so long and short ones mix; rank 0 writes every row, so
 * the output has one writer and each row stays atomic. Every rank reads the
 * manifest itself (the same file), so only indices and rows travel.
 *
 * A rank that dies makes OpenMPI's mpirun end the whole job: the rows finished
 * so far are on disk and `--resume` runs the rest (docs/batch.md). Testing
 * aid: VIBRA_BATCH_TEST_DIE_AFTER=K makes each worker rank raise SIGKILL on
 * itself after handing in its K-th row.
 *
 * MPI calls of a worker's threads are serialised by a mutex (each exchange is
 * one send and one receive), so MPI_THREAD_SERIALIZED is enough; rank 0 calls
 * MPI from its main thread only. Rank 0 polls with MPI_Iprobe and a 1 ms
 * sleep rather than blocking, so that it does not spin a core its own task
 * threads need.
 */
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "batch_pool.h"
#include "vibra/base/alloc.h"

int batch_mpi_launched(void)
{
    const char *vars[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"};
    for (size_t i = 0; i < sizeof vars / sizeof vars[0]; i++) {
        const char *v = getenv(vars[i]);
        if (v && atol(v) > 1) return 1;
    }
    return 0;
}

#ifndef VIBRA_HAVE_MPI

int batch_mpi_init(int *rank, int *size, char *msg, size_t msg_size)
{
    *rank = 0;
    *size = 1;
    snprintf(msg, msg_size,
             "started by mpirun, but this vibra was built without MPI "
             "(install libopenmpi-dev and rebuild)");
    return 2;
}
int batch_mpi_agree(int status)
{
    return status;
}
int batch_mpi_run(batch_ctx *c, int jobs)
{
    return batch_pool_run(c, jobs);
}
void batch_mpi_finalize(void) {}

#else
#include <mpi.h>

enum { TAG_HELLO = 10, TAG_REQUEST = 11, TAG_TASK = 100 };

static int mpi_rank;
static pthread_mutex_t mpi_lock = PTHREAD_MUTEX_INITIALIZER;

int batch_mpi_init(int *rank, int *size, char *msg, size_t msg_size)
{
    int provided = 0;
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
        snprintf(msg, msg_size, "MPI_Init_thread failed");
        return 1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    mpi_rank = *rank;
    if (provided < MPI_THREAD_SERIALIZED) {
        snprintf(msg, msg_size,
                 "this MPI does not allow calls from threads (MPI_THREAD_SERIALIZED)");
        MPI_Finalize();
        return 1;
    }
    return 0;
}

int batch_mpi_agree(int status)
{
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return status;
}

void batch_mpi_finalize(void)
{
    MPI_Finalize();
}

/* ---- rows on the wire ---- */

typedef struct wire {
    unsigned char *b;
    size_t n, cap, at;
    int bad;
} wire;

static void wput(wire *w, const void *p, size_t n)
{
    if (w->n + n > w->cap) {
        size_t nc = 2 * (w->n + n) + 64;
        unsigned char *nb = vb_realloc(w->b, nc);
        if (!nb) {
            w->bad = 1;
            return;
        }
        w->b = nb;
        w->cap = nc;
    }
    memcpy(w->b + w->n, p, n);
    w->n += n;
}

static void wget(wire *w, void *p, size_t n)
{
    if (w->at + n > w->n) {
        w->bad = 1;
        memset(p, 0, n);
        return;
    }
    memcpy(p, w->b + w->at, n);
    w->at += n;
}

static void pack(wire *w, int32_t slot, const batch_row *r)
{
    int32_t has = r != NULL;
    wput(w, &slot, sizeof slot);
    wput(w, &has, sizeof has);
    if (!r) return;
    uint64_t task = r->task, ml = strlen(r->message), ol = r->output_len, nv = r->n_values;
    int32_t st = (int32_t)r->status, code = r->exit_code;
    wput(w, &task, 8);
    wput(w, &st, 4);
    wput(w, &code, 4);
    wput(w, &r->seconds, 8);
    wput(w, &ml, 8);
    wput(w, r->message, ml);
    wput(w, &ol, 8);
    wput(w, r->output, ol);
    wput(w, &nv, 8);
    if (nv) {
        wput(w, r->values, nv * sizeof *r->values);
        wput(w, r->has, nv);
    }
}

/* A row from the wire into r (its own copies); 0, or -1 on a damaged message. */
static int unpack(wire *w, size_t n_tasks, batch_row *r)
{
    uint64_t task = 0, ml = 0, ol = 0, nv = 0;
    int32_t st = 0, code = 0;
    memset(r, 0, sizeof *r);
    wget(w, &task, 8);
    wget(w, &st, 4);
    wget(w, &code, 4);
    wget(w, &r->seconds, 8);
    wget(w, &ml, 8);
    if (w->bad || ml > w->n || !(r->message = vb_malloc(ml + 1))) return -1;
    wget(w, r->message, ml);
    r->message[ml] = '\0';
    wget(w, &ol, 8);
    if (w->bad || ol > w->n || !(r->output = vb_malloc(ol + 1))) return -1;
    wget(w, r->output, ol);
    r->output[ol] = '\0';
    r->output_len = ol;
    wget(w, &nv, 8);
    if (w->bad || nv > w->n) return -1;
    if (nv) {
        r->values = vb_malloc(nv * sizeof *r->values);
        r->has = vb_malloc(nv);
        if (!r->values || !r->has) return -1;
        wget(w, r->values, nv * sizeof *r->values);
        wget(w, r->has, nv);
    }
    r->n_values = nv;
    r->task = task;
    r->status = st >= 0 && st <= 2 ? (batch_status)st : BATCH_FAILED;
    r->exit_code = code;
    return w->bad || task >= n_tasks ? -1 : 0;
}

/* ---- a worker rank ---- */

static int worker_exchange(batch_ctx *c, int slot, const batch_row *row, size_t *task)
{
    wire w = {0};
    pack(&w, slot, row);
    if (w.bad) {
        free(w.b);
        return 0;
    }
    int64_t next = -1;
    pthread_mutex_lock(&mpi_lock);
    MPI_Send(w.b, (int)w.n, MPI_BYTE, 0, TAG_REQUEST, MPI_COMM_WORLD);
    MPI_Recv(&next, 1, MPI_INT64_T, 0, TAG_TASK + slot, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (row && c->die_after > 0 && ++c->ran >= c->die_after) raise(SIGKILL); /* testing aid */
    pthread_mutex_unlock(&mpi_lock);
    free(w.b);
    if (next < 0) return 0;
    *task = (size_t)next;
    return 1;
}

static int run_worker(batch_ctx *c, int jobs)
{
    const char *die = getenv("VIBRA_BATCH_TEST_DIE_AFTER");
    c->die_after = die ? atol(die) : 0;
    int32_t n = jobs;
    MPI_Send(&n, 1, MPI_INT32_T, 0, TAG_HELLO, MPI_COMM_WORLD);
    c->exchange = worker_exchange;
    return batch_pool_run(c, jobs);
}

/* ---- rank 0 ---- */

typedef struct local_arg {
    batch_ctx *c;
    int jobs, status;
} local_arg;

static void *local_main(void *p)
{
    local_arg *a = p;
    a->status = batch_pool_run(a->c, a->jobs);
    return NULL;
}

static void answer(batch_ctx *c, MPI_Status *ps, long *stopped)
{
    int n = 0;
    MPI_Get_count(ps, MPI_BYTE, &n);
    wire w = {vb_malloc(n > 0 ? (size_t)n : 1), (size_t)(n > 0 ? n : 0), (size_t)(n > 0 ? n : 1), 0,
              0};
    int32_t slot = 0, has = 0;
    int64_t next = -1;
    if (!w.b) {
        MPI_Recv(NULL, 0, MPI_BYTE, ps->MPI_SOURCE, TAG_REQUEST, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        c->write_status = 1;
        snprintf(c->write_msg, sizeof c->write_msg, "out of memory receiving a row");
    } else
        MPI_Recv(w.b, n, MPI_BYTE, ps->MPI_SOURCE, TAG_REQUEST, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    wget(&w, &slot, 4);
    wget(&w, &has, 4);
    if (has) {
        batch_row r;
        if (unpack(&w, c->m->n_tasks, &r) == 0)
            batch_record(c, &r);
        else if (!c->write_status) {
            c->write_status = 1;
            snprintf(c->write_msg, sizeof c->write_msg, "a damaged row came from rank %d",
                     ps->MPI_SOURCE);
        }
        batch_row_free(&r);
    }
    size_t t;
    if (batch_take(c, &t))
        next = (int64_t)t;
    else
        (*stopped)++;
    MPI_Send(&next, 1, MPI_INT64_T, ps->MPI_SOURCE, TAG_TASK + slot, MPI_COMM_WORLD);
    free(w.b);
}

static int run_root(batch_ctx *c, int jobs)
{
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    long remote = 0, stopped = 0;
    for (int i = 1; i < size; i++) {
        int32_t n = 0;
        MPI_Recv(&n, 1, MPI_INT32_T, MPI_ANY_SOURCE, TAG_HELLO, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        remote += n;
    }
    local_arg a = {c, jobs, 0};
    pthread_t th;
    int local = pthread_create(&th, NULL, local_main, &a) == 0;
    const struct timespec nap = {0, 1000000};
    while (stopped < remote) {
        int flag = 0;
        MPI_Status ps;
        MPI_Iprobe(MPI_ANY_SOURCE, TAG_REQUEST, MPI_COMM_WORLD, &flag, &ps);
        if (flag)
            answer(c, &ps, &stopped);
        else
            nanosleep(&nap, NULL);
    }
    if (local) pthread_join(th, NULL);
    return a.status;
}

int batch_mpi_run(batch_ctx *c, int jobs)
{
    return mpi_rank == 0 ? run_root(c, jobs) : run_worker(c, jobs);
}

#endif
