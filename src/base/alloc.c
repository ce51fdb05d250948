/*
 * alloc.c: libvibra's allocation functions with fault injection (vibra/base/alloc.h).
 *
 * A counter of allocations and the index at which injection starts failing;
 * both atomic so that threads running analyses side by side stay consistent.
 * Without injection the cost is one relaxed atomic increment per allocation.
 */
#include "vibra/base/alloc.h"

#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>

static atomic_long alloc_count;
static atomic_long alloc_fail_at;
static atomic_long alloc_failed;
static atomic_int alloc_sticky;

/* 1 when this allocation is to fail. */
static int inject(void)
{
    long at = atomic_load_explicit(&alloc_fail_at, memory_order_relaxed);
    long k = atomic_fetch_add_explicit(&alloc_count, 1, memory_order_relaxed) + 1;
    if (at <= 0) return 0;
    if (k == at || (k > at && atomic_load_explicit(&alloc_sticky, memory_order_relaxed))) {
        atomic_fetch_add_explicit(&alloc_failed, 1, memory_order_relaxed);
        return 1;
    }
    return 0;
}

void *vb_malloc(size_t size)
{
    if (inject()) return NULL;
    return malloc(size ? size : 1);
}

void *vb_calloc(size_t n, size_t size)
{
    if (size && n > SIZE_MAX / size) return NULL;
    if (inject()) return NULL;
    return calloc(n ? n : 1, size ? size : 1);
}

void *vb_realloc(void *p, size_t size)
{
    if (inject()) return NULL;
    return realloc(p, size ? size : 1);
}

void *vb_realloc_array(void *p, size_t n, size_t size)
{
    if (size && n > SIZE_MAX / size) return NULL;
    return vb_realloc(p, n * size);
}

void vb_alloc_fail_at(long n, int sticky)
{
    atomic_store(&alloc_fail_at, 0);
    atomic_store(&alloc_count, 0);
    atomic_store(&alloc_failed, 0);
    atomic_store(&alloc_sticky, sticky != 0);
    atomic_store(&alloc_fail_at, n > 0 ? n : 0);
}

long vb_alloc_count(void)
{
    return atomic_load(&alloc_count);
}

long vb_alloc_failed(void)
{
    return atomic_load(&alloc_failed);
}
