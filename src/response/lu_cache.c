/*
 * lu_cache.c: SuiteSparse allocation hooks that keep large freed blocks for
 * reuse while a session is open (see lu_cache_internal.h).
 *
 * A table of the recorded blocks (pointer, size, kept or in use) under one
 * mutex; SuiteSparse makes a handful of large allocations per factorisation,
 * so a linear search of a small table costs nothing against them. When the
 * table is full a new block is simply not recorded (served and freed by the
 * previous allocator). Every recorded block came from the previous allocator,
 * so the previous realloc and free are valid on it.
 */
#include "response/lu_cache_internal.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <SuiteSparse_config.h>

#define SLOTS 256

typedef struct block {
    void *p;
    size_t size; /* bytes obtained from the previous allocator */
    int kept;    /* 1: free, waiting for reuse; 0: in use by SuiteSparse */
} block;

static struct {
    pthread_mutex_t mu;
    block b[SLOTS];
    size_t n;
    long sessions;
    void *(*malloc_fn)(size_t);
    void *(*calloc_fn)(size_t, size_t);
    void *(*realloc_fn)(void *, size_t);
    void (*free_fn)(void *);
} C = {.mu = PTHREAD_MUTEX_INITIALIZER};

static pthread_once_t hooks_once = PTHREAD_ONCE_INIT;

/* Index of p in the table, or -1 (mutex held). */
static long find(const void *p)
{
    for (size_t i = 0; i < C.n; i++)
        if (C.b[i].p == p) return (long)i;
    return -1;
}

/* The smallest kept block of n..2n bytes, taken (mutex held); NULL if none. */
static void *take(size_t n)
{
    long best = -1;
    for (size_t i = 0; i < C.n; i++)
        if (C.b[i].kept && C.b[i].size >= n && C.b[i].size / 2 <= n &&
            (best < 0 || C.b[i].size < C.b[best].size))
            best = (long)i;
    if (best < 0) return NULL;
    C.b[best].kept = 0;
    return C.b[best].p;
}

/* Record p (n bytes, in use); unrecorded when the table is full (mutex held). */
static void record(void *p, size_t n)
{
    if (p && C.n < SLOTS) C.b[C.n++] = (block){.p = p, .size = n, .kept = 0};
}

static void drop(long i)
{
    C.b[i] = C.b[--C.n];
}

static void *hook_malloc(size_t n)
{
    if (n < VB_LU_CACHE_MIN) return C.malloc_fn(n);
    pthread_mutex_lock(&C.mu);
    void *p = C.sessions > 0 ? take(n) : NULL;
    int open = C.sessions > 0;
    pthread_mutex_unlock(&C.mu);
    if (p || !open) return p ? p : C.malloc_fn(n);
    p = C.malloc_fn(n);
    pthread_mutex_lock(&C.mu);
    record(p, n);
    pthread_mutex_unlock(&C.mu);
    return p;
}

static void *hook_calloc(size_t count, size_t size)
{
    if (size != 0 && count > (size_t)-1 / size) return NULL;
    size_t n = count * size;
    if (n < VB_LU_CACHE_MIN) return C.calloc_fn(count, size);
    pthread_mutex_lock(&C.mu);
    void *p = C.sessions > 0 ? take(n) : NULL;
    int open = C.sessions > 0;
    pthread_mutex_unlock(&C.mu);
    if (p) return memset(p, 0, n);
    p = C.calloc_fn(count, size);
    if (open) {
        pthread_mutex_lock(&C.mu);
        record(p, n);
        pthread_mutex_unlock(&C.mu);
    }
    return p;
}

static void hook_free(void *p)
{
    if (!p) return;
    pthread_mutex_lock(&C.mu);
    long i = find(p);
    if (i >= 0 && C.sessions > 0) {
        C.b[i].kept = 1;
        pthread_mutex_unlock(&C.mu);
        return;
    }
    if (i >= 0) drop(i);
    pthread_mutex_unlock(&C.mu);
    C.free_fn(p);
}

/* A recorded block shrinks in place (UMFPACK trims its LU storage at the end
 * of each factorisation; keeping the whole block lets the next one reuse it);
 * one that grows is handed to the previous realloc and recorded again. */
static void *hook_realloc(void *p, size_t n)
{
    if (!p) return hook_malloc(n);
    pthread_mutex_lock(&C.mu);
    long i = find(p);
    if (i >= 0 && n <= C.b[i].size && n > 0) {
        pthread_mutex_unlock(&C.mu);
        return p;
    }
    int open = C.sessions > 0;
    pthread_mutex_unlock(&C.mu);
    if (i < 0) return C.realloc_fn(p, n);
    void *q = C.realloc_fn(p, n);
    if (!q && n > 0) return NULL; /* p is still valid and recorded */
    pthread_mutex_lock(&C.mu);
    if ((i = find(p)) >= 0) drop(i);
    if (open && n >= VB_LU_CACHE_MIN) record(q, n);
    pthread_mutex_unlock(&C.mu);
    return q;
}

static void install(void)
{
    C.malloc_fn = SuiteSparse_config.malloc_func ? SuiteSparse_config.malloc_func : malloc;
    C.calloc_fn = SuiteSparse_config.calloc_func ? SuiteSparse_config.calloc_func : calloc;
    C.realloc_fn = SuiteSparse_config.realloc_func ? SuiteSparse_config.realloc_func : realloc;
    C.free_fn = SuiteSparse_config.free_func ? SuiteSparse_config.free_func : free;
    /* free first: a block from hook_malloc must never reach a free that does not know it */
    SuiteSparse_config.free_func = hook_free;
    SuiteSparse_config.realloc_func = hook_realloc;
    SuiteSparse_config.calloc_func = hook_calloc;
    __atomic_thread_fence(__ATOMIC_RELEASE);
    SuiteSparse_config.malloc_func = hook_malloc;
}

void vb_lu_cache_begin(void)
{
    pthread_once(&hooks_once, install);
    pthread_mutex_lock(&C.mu);
    C.sessions++;
    pthread_mutex_unlock(&C.mu);
}

void vb_lu_cache_end(void)
{
    void *gone[SLOTS];
    size_t n_gone = 0;
    pthread_mutex_lock(&C.mu);
    if (C.sessions > 0 && --C.sessions == 0)
        for (size_t i = C.n; i-- > 0;)
            if (C.b[i].kept) gone[n_gone++] = C.b[i].p, drop((long)i);
    pthread_mutex_unlock(&C.mu);
    for (size_t i = 0; i < n_gone; i++)
        C.free_fn(gone[i]);
}

size_t vb_lu_cache_kept_bytes(void)
{
    size_t s = 0;
    pthread_mutex_lock(&C.mu);
    for (size_t i = 0; i < C.n; i++)
        if (C.b[i].kept) s += C.b[i].size;
    pthread_mutex_unlock(&C.mu);
    return s;
}
