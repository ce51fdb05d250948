/*
 * batch_mpi.c: `mpirun -n P vibra batch ...`: the tasks shared among MPI
 * ranks (batch_pool.h, docs/batch.md).
 *
 * Rank 0 coordinates: it has read the manifest and opened the output, runs
 * its own task threads (batch_pool.c) in a helper thread and, on its main
 * thread, answers the other ranks. Each worker rank first says how many task
 * threads it runs (tag HELLO); each of its threads then sends a REQUEST
 * holding the row it just finished (none the first time) and gets back the
 * next task index (-1: stop; -2: wait, ask again) on tag TASK + its slot. Tasks are handed
 * out one at a time, so long and short ones mix; rank 0 writes every row, so
 * the output has one writer and each row stays atomic. Every rank reads the
 * manifest itself (the same file), so only indices and rows travel.
 *
 * A rank that dies. Every rank returns MPI errors (MPI_ERRORS_RETURN)
 * rather than aborting. A worker rank sends an empty heartbeat (tag BEAT)
 * at least every second while its threads run; rank 0 takes a rank that
 * has sent nothing for VIBRA_BATCH_RANK_TIMEOUT seconds (default 10), or
 * whose messages fail, for dead: the tasks it was given and did not hand
 * back go to the head of the queue, and whatever it still sends is dropped,
 * so no row is written twice. While tasks are out on worker ranks, a thread
 * that finds the queue empty waits (a worker's thread is told TASK_WAIT and
 * asks again) instead of ending, so the survivors can take a dead rank's
 * tasks over. With Open MPI 4.1 this helps only when mpirun keeps the job
 * alive past a dead process (`mpirun --enable-recovery`, i.e. the MCA
 * parameter orte_enable_recovery); by default mpirun ends every rank, rank 0
 * gets SIGTERM, stops handing out tasks and says that --resume runs the rest
 * (docs/batch.md). Testing aid: VIBRA_BATCH_TEST_DIE_AFTER=K makes each
 * worker rank (K:R: only rank R) raise SIGKILL on itself after handing in
 * its K-th row, so that the task it has just been given stays unfinished.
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
#include <unistd.h>

#include "batch_pool.h"
#include "cli.h"
#include "progress_line.h"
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

enum { TAG_HELLO = 10, TAG_REQUEST = 11, TAG_BEAT = 12, TAG_TASK = 100 };
/* Replies to a request besides a task index. */
#define TASK_STOP       (-1)
#define TASK_WAIT       (-2)
#define TASK_STOP_DEAD  (-3) /* stop; a rank died, so do not wait in MPI_Finalize */
/* Seconds: rank 0's poll nap, a waiting thread's nap before it asks again,
 * how often rank 0 looks for silent ranks, the longest pause between a
 * worker's heartbeats, the default silence after which a rank is taken for
 * dead (VIBRA_BATCH_RANK_TIMEOUT), and how long rank 0 still answers after an
 * interruption. */
#define POLL_S          0.001
#define WAIT_S          0.05
#define CHECK_S         0.1
#define BEAT_S          1.0
#define RANK_TIMEOUT_S  10.0
#define GRACE_S         0.25
#define FINALIZE_WAIT_S 5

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
    /* a failed call returns its error (and a dead peer is handled) instead of
     * aborting every rank */
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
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

/* Finalizing with a dead peer. Open MPI 4.1's MPI_Finalize waits for every
 * process of the job (a PMIx fence), and with a process dead under
 * --enable-recovery that wait sometimes never ends (seen on this machine in
 * about one run in three; mpirun then waits for the survivors forever). Under
 * recovery mpirun accepts a process that exits without MPI_Finalize, so: rank
 * 0, which knows when it took a rank for dead, skips MPI_Finalize then (its
 * results are closed by now), as does a worker told so with its last stop
 * (TASK_STOP_DEAD); every rank otherwise finalizes under a watchdog that, after FINALIZE_WAIT_S,
 * flushes stdio and _exit()s with the rank's status. Without recovery mpirun has ended the job on
 * the death, and MPI_Finalize is called as usual. */
static int final_status; /* this rank's exit status, for the watchdog */
static int peer_died;    /* rank 0 took a worker rank for dead (a worker: was told so) */

static int recovery_on(void)
{
    const char *v = getenv("OMPI_MCA_orte_enable_recovery");
    return v && (strcmp(v, "1") == 0 || strcmp(v, "true") == 0 || strcmp(v, "yes") == 0);
}

typedef struct watchdog {
    pthread_mutex_t m;
    pthread_cond_t cv;
    int done;
} watchdog;

static void *watchdog_main(void *p)
{
    watchdog *w = p;
    struct timespec t;
    clock_gettime(CLOCK_REALTIME, &t);
    t.tv_sec += (time_t)FINALIZE_WAIT_S;
    pthread_mutex_lock(&w->m);
    while (!w->done)
        if (pthread_cond_timedwait(&w->cv, &w->m, &t) != 0) break;
    int done = w->done;
    pthread_mutex_unlock(&w->m);
    if (!done) {
        fflush(NULL);
        _exit(final_status);
    }
    return NULL;
}

void batch_mpi_finalize(void)
{
    if (!recovery_on()) {
        MPI_Finalize();
        return;
    }
    if (peer_died) return; /* a rank died: MPI_Finalize could wait for it forever */
    watchdog w = {PTHREAD_MUTEX_INITIALIZER, PTHREAD_COND_INITIALIZER, 0};
    pthread_t th;
    int watching = pthread_create(&th, NULL, watchdog_main, &w) == 0;
    MPI_Finalize();
    if (watching) {
        pthread_mutex_lock(&w.m);
        w.done = 1;
        pthread_cond_signal(&w.cv);
        pthread_mutex_unlock(&w.m);
        pthread_join(th, NULL);
    }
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

/* ---- timing ---- */

static void nap_s(double s)
{
    struct timespec t = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
    nanosleep(&t, NULL);
}

/* VIBRA_BATCH_RANK_TIMEOUT: seconds of silence after which rank 0 takes a
 * worker rank for dead (default RANK_TIMEOUT_S, at least 0.5). */
static double rank_timeout_s(void)
{
    const char *v = getenv("VIBRA_BATCH_RANK_TIMEOUT");
    char *end = NULL;
    double t = v ? strtod(v, &end) : 0;
    return v && end != v && *end == '\0' && t >= 0.5 && t <= 1e6 ? t : RANK_TIMEOUT_S;
}

/* ---- a worker rank ---- */

static long die_rank = -1; /* VIBRA_BATCH_TEST_DIE_AFTER=K:R: only rank R dies; -1 every worker */

static int worker_exchange(batch_ctx *c, int slot, const batch_row *row, size_t *task)
{
    wire w = {0};
    pack(&w, slot, row);
    int64_t next = TASK_STOP;
    while (!w.bad) {
        pthread_mutex_lock(&mpi_lock);
        int e = MPI_Send(w.b, (int)w.n, MPI_BYTE, 0, TAG_REQUEST, MPI_COMM_WORLD);
        if (e == MPI_SUCCESS)
            e = MPI_Recv(&next, 1, MPI_INT64_T, 0, TAG_TASK + slot, MPI_COMM_WORLD,
                         MPI_STATUS_IGNORE);
        if (row && c->die_after > 0 && (die_rank < 0 || die_rank == mpi_rank) &&
            ++c->ran >= c->die_after)
            raise(SIGKILL); /* testing aid: the task just handed out stays unfinished */
        pthread_mutex_unlock(&mpi_lock);
        if (e != MPI_SUCCESS) next = TASK_STOP; /* rank 0 is gone: stop */
        if (next == TASK_STOP_DEAD) peer_died = 1;
        if (next != TASK_WAIT) break;
        /* nothing to hand out now, but tasks are still out on other ranks */
        row = NULL;
        w.n = 0;
        pack(&w, slot, NULL);
        nap_s(WAIT_S);
    }
    free(w.b);
    if (next < 0) return 0;
    *task = (size_t)next;
    return 1;
}

/* The heartbeat: an empty TAG_BEAT to rank 0 every beat_s while the rank's
 * task threads run, so that rank 0 tells a long task from a dead rank. */
typedef struct beat {
    pthread_mutex_t m;
    pthread_cond_t cv;
    int done;
    double every_s;
} beat;

static void *beat_main(void *p)
{
    beat *b = p;
    pthread_mutex_lock(&b->m);
    while (!b->done) {
        struct timespec t;
        clock_gettime(CLOCK_REALTIME, &t);
        double at = (double)t.tv_nsec * 1e-9 + b->every_s;
        t.tv_sec += (time_t)at;
        t.tv_nsec = (long)((at - (double)(time_t)at) * 1e9);
        pthread_cond_timedwait(&b->cv, &b->m, &t);
        if (b->done) break;
        pthread_mutex_lock(&mpi_lock);
        int e = MPI_Send(NULL, 0, MPI_BYTE, 0, TAG_BEAT, MPI_COMM_WORLD);
        pthread_mutex_unlock(&mpi_lock);
        if (e != MPI_SUCCESS) break;
    }
    pthread_mutex_unlock(&b->m);
    return NULL;
}

static int run_worker(batch_ctx *c, int jobs)
{
    const char *die = getenv("VIBRA_BATCH_TEST_DIE_AFTER");
    char *end = NULL;
    c->die_after = die ? strtol(die, &end, 10) : 0;
    if (die && end && *end == ':') die_rank = strtol(end + 1, NULL, 10);
    int32_t n = jobs < 1 ? 1 : jobs;
    if (MPI_Send(&n, 1, MPI_INT32_T, 0, TAG_HELLO, MPI_COMM_WORLD) != MPI_SUCCESS) return 1;
    beat b = {PTHREAD_MUTEX_INITIALIZER, PTHREAD_COND_INITIALIZER, 0, rank_timeout_s() / 8};
    if (b.every_s > BEAT_S) b.every_s = BEAT_S;
    pthread_t th;
    int beating = pthread_create(&th, NULL, beat_main, &b) == 0;
    c->exchange = worker_exchange;
    int st = batch_pool_run(c, jobs);
    final_status = st;
    if (beating) {
        pthread_mutex_lock(&b.m);
        b.done = 1;
        pthread_cond_signal(&b.cv);
        pthread_mutex_unlock(&b.m);
        pthread_join(th, NULL);
    }
    return st;
}

/* ---- rank 0 ---- */

/* What rank 0 knows of a worker rank. */
typedef struct peer {
    int hello, dead;
    int32_t n_slots;
    int64_t *task;          /* per slot: the task handed out and not yet back, or -1 */
    unsigned char *stopped; /* per slot: told to stop */
    double last_s;          /* when it last sent anything */
} peer;

typedef struct coord {
    batch_ctx *c;
    int size;
    peer *peers; /* [size], [0] unused */
    double timeout_s;
    pthread_mutex_t lock; /* guards out */
    long out;             /* tasks out on live worker ranks */
} coord;

/* Rank 0's own task threads read the coordinator through this (one batch a
 * process). */
static coord *the_coord;

static long out_get(coord *co)
{
    pthread_mutex_lock(&co->lock);
    long n = co->out;
    pthread_mutex_unlock(&co->lock);
    return n;
}

static void out_add(coord *co, long d)
{
    pthread_mutex_lock(&co->lock);
    co->out += d;
    pthread_mutex_unlock(&co->lock);
}

static int stopping(batch_ctx *c)
{
    pthread_mutex_lock(&c->lock);
    int s = batch_interrupted || c->write_status;
    pthread_mutex_unlock(&c->lock);
    return s;
}

/* Rank 0's task threads: like batch_local_exchange, but while tasks are out
 * on worker ranks a thread waits rather than ends, so that it can take over a
 * dead rank's tasks. The count drops only after the tasks are queued again,
 * so a last take after seeing 0 misses none. */
static int root_local_exchange(batch_ctx *c, int slot, const batch_row *row, size_t *task)
{
    (void)slot;
    if (row) batch_record(c, row);
    for (;;) {
        if (batch_take(c, task)) return 1;
        if (out_get(the_coord) == 0) return batch_take(c, task);
        if (stopping(c)) return 0;
        nap_s(WAIT_S);
    }
}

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

/* Put task t back at the head of the queue: the entries before next were
 * handed out, t among them, so next > 0. */
static void requeue(batch_ctx *c, size_t t)
{
    pthread_mutex_lock(&c->lock);
    if (c->next > 0) c->todo[--c->next] = t;
    pthread_mutex_unlock(&c->lock);
}

/* Take rank r for dead: its unfinished tasks go back to the queue, and
 * anything it still sends is dropped (so a rank only slow, not dead, cannot
 * write a row twice). */
static void declare_dead(coord *co, int r, const char *why)
{
    peer *p = &co->peers[r];
    if (p->dead) return;
    p->dead = 1;
    peer_died = 1;
    long k = 0;
    for (int32_t s = 0; s < p->n_slots; s++)
        if (p->task[s] >= 0) {
            requeue(co->c, (size_t)p->task[s]);
            p->task[s] = -1;
            k++;
        }
    out_add(co, -k);
    cli_warn(
        "batch: rank %d %s: taken for dead; its %ld unfinished task%s run%s on the other ranks", r,
        why, k, k == 1 ? "" : "s", k == 1 ? "s" : "");
}

static int peer_done(const peer *p)
{
    if (p->dead) return 1;
    if (!p->hello) return 0;
    for (int32_t s = 0; s < p->n_slots; s++)
        if (!p->stopped[s]) return 0;
    return 1;
}

static int hello(coord *co, int r)
{
    peer *p = &co->peers[r];
    int32_t n = 0;
    int e = MPI_Recv(&n, 1, MPI_INT32_T, r, TAG_HELLO, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (e != MPI_SUCCESS || p->hello || n < 1 || n > 1 << 20) return -1;
    p->task = vb_malloc((size_t)n * sizeof *p->task);
    p->stopped = vb_calloc((size_t)n, 1);
    if (!p->task || !p->stopped) return -1;
    for (int32_t s = 0; s < n; s++)
        p->task[s] = -1;
    p->n_slots = n;
    p->hello = 1;
    return 0;
}

/* The row of a request from a live rank, if it is the task that slot was given. */
static void take_row(coord *co, int r, int32_t slot, wire *w)
{
    batch_ctx *c = co->c;
    peer *p = &co->peers[r];
    batch_row row;
    int ok = unpack(w, c->m->n_tasks, &row) == 0;
    if (ok && !p->dead && p->task[slot] == (int64_t)row.task) {
        batch_record(c, &row);
        p->task[slot] = -1;
        out_add(co, -1);
    } else if (!p->dead) {
        pthread_mutex_lock(&c->lock);
        if (!c->write_status) {
            c->write_status = 1;
            snprintf(c->write_msg, sizeof c->write_msg,
                     ok ? "rank %d handed in a task it was not given"
                        : "a damaged row came from rank %d",
                     r);
        }
        pthread_mutex_unlock(&c->lock);
    }
    batch_row_free(&row);
}

/* A request: the finished row (if any), then the next task, TASK_WAIT while
 * none is queued but some are out on worker ranks, or TASK_STOP. */
static void answer(coord *co, MPI_Status *ps)
{
    batch_ctx *c = co->c;
    int r = ps->MPI_SOURCE, n = 0;
    peer *p = &co->peers[r];
    MPI_Get_count(ps, MPI_BYTE, &n);
    wire w = {vb_malloc(n > 0 ? (size_t)n : 1), (size_t)(n > 0 ? n : 0), (size_t)(n > 0 ? n : 1), 0,
              0};
    int e = MPI_Recv(w.b, w.b ? n : 0, MPI_BYTE, r, TAG_REQUEST, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    int32_t slot = -1, has = 0;
    if (!w.b) w.bad = 1;
    wget(&w, &slot, 4);
    wget(&w, &has, 4);
    if (e != MPI_SUCCESS || w.bad || !p->hello || slot < 0 || slot >= p->n_slots) {
        free(w.b);
        if (e != MPI_SUCCESS)
            declare_dead(co, r, "could not be heard");
        else if (!p->dead)
            declare_dead(co, r, "sent a damaged request");
        if (e == MPI_SUCCESS && p->hello && slot >= 0 && slot < p->n_slots) {
            int64_t stop = TASK_STOP; /* so that the thread does not wait for ever */
            p->stopped[slot] = 1;
            MPI_Send(&stop, 1, MPI_INT64_T, r, TAG_TASK + slot, MPI_COMM_WORLD);
        }
        return;
    }
    if (has) take_row(co, r, slot, &w);
    free(w.b);
    int64_t next = TASK_STOP;
    size_t t;
    if (p->dead || p->stopped[slot])
        next = TASK_STOP;
    else if (batch_take(c, &t)) {
        next = (int64_t)t;
        p->task[slot] = next;
        out_add(co, 1);
    } else if (out_get(co) > 0 && !stopping(c))
        next = TASK_WAIT;
    if (next == TASK_STOP) {
        p->stopped[slot] = 1;
        if (peer_died) next = TASK_STOP_DEAD;
    }
    if (MPI_Send(&next, 1, MPI_INT64_T, r, TAG_TASK + slot, MPI_COMM_WORLD) != MPI_SUCCESS)
        declare_dead(co, r, "could not be reached");
}

/* One message from any worker rank, or a nap when there is none. */
static void poll_once(coord *co)
{
    int flag = 0;
    MPI_Status ps;
    if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &ps) != MPI_SUCCESS ||
        !flag) {
        nap_s(POLL_S);
        return;
    }
    int r = ps.MPI_SOURCE;
    if (r <= 0 || r >= co->size) return;
    co->peers[r].last_s = cli_now_s();
    if (ps.MPI_TAG == TAG_REQUEST) {
        answer(co, &ps);
        return;
    }
    if (ps.MPI_TAG == TAG_HELLO) {
        if (hello(co, r) != 0) declare_dead(co, r, "sent a damaged greeting");
        return;
    }
    MPI_Recv(NULL, 0, MPI_BYTE, r, ps.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE); /* a beat */
}

/* Every rank done or dead; after an interruption, GRACE_S at most. */
static int all_done(coord *co, double interrupted_at)
{
    if (interrupted_at > 0 && cli_now_s() - interrupted_at > GRACE_S) return 1;
    for (int r = 1; r < co->size; r++)
        if (!peer_done(&co->peers[r])) return 0;
    return 1;
}

static void check_silence(coord *co)
{
    double t = cli_now_s();
    char why[64];
    for (int r = 1; r < co->size; r++) {
        peer *p = &co->peers[r];
        if (!peer_done(p) && t - p->last_s > co->timeout_s) {
            snprintf(why, sizeof why, "sent nothing for %.3g s", t - p->last_s);
            declare_dead(co, r, why);
        }
    }
}

static int run_root(batch_ctx *c, int jobs)
{
    coord co = {c, 1, NULL, rank_timeout_s(), PTHREAD_MUTEX_INITIALIZER, 0};
    MPI_Comm_size(MPI_COMM_WORLD, &co.size);
    if (!(co.peers = vb_calloc((size_t)co.size, sizeof *co.peers))) return VB_ENOMEM;
    double t0 = cli_now_s(), last_check = t0, interrupted_at = 0;
    for (int r = 1; r < co.size; r++)
        co.peers[r].last_s = t0;
    the_coord = &co;
    c->exchange = root_local_exchange;
    local_arg a = {c, jobs, 0};
    pthread_t th;
    int local = pthread_create(&th, NULL, local_main, &a) == 0;
    while (!all_done(&co, interrupted_at)) {
        poll_once(&co);
        if (batch_interrupted && interrupted_at == 0) interrupted_at = cli_now_s();
        if (cli_now_s() - last_check > CHECK_S) {
            check_silence(&co);
            last_check = cli_now_s();
        }
    }
    if (local) pthread_join(th, NULL);
    the_coord = NULL;
    /* for the finalize watchdog: cmd_batch.c's status, as far as known here */
    final_status = c->write_status                      ? c->write_status
                   : batch_interrupted                  ? 130
                   : a.status || c->n_done != c->n_todo ? 1
                                                        : 0;
    if (batch_interrupted && !recovery_on())
        cli_warn("batch: the job was stopped (under Open MPI 4.1 mpirun ends every rank when one "
                 "dies, unless started with --enable-recovery): the rows finished are in the "
                 "results, and --resume runs the rest");
    for (int r = 1; r < co.size; r++) {
        free(co.peers[r].task);
        free(co.peers[r].stopped);
    }
    free(co.peers);
    pthread_mutex_destroy(&co.lock);
    return local ? a.status : VB_ENOMEM;
}

int batch_mpi_run(batch_ctx *c, int jobs)
{
    return mpi_rank == 0 ? run_root(c, jobs) : run_worker(c, jobs);
}

#endif
