/*
 * vibra/base/alloc.h: the one allocation function family of libvibra, and the
 * fault injection that tests use to make the n-th allocation fail.
 *
 * Every allocation the library makes itself goes through vb_malloc, vb_calloc
 * or vb_realloc (memory from them is released with free()). Allocations made
 * inside other libraries (libfyaml, FFTW plans, GSL workspaces, LAPACK) are not
 * counted. vb_calloc and vb_realloc_array check n * size for overflow and
 * return NULL for it, as for no memory.
 *
 * Fault injection (for tests, as SQLite's test_malloc): after
 * vb_alloc_fail_at(n) with n > 0, the n-th counted allocation from then on
 * returns NULL, and every later one too when `sticky` is set; n = 0 turns
 * injection off. vb_alloc_count() is the number of counted allocations since
 * the last vb_alloc_fail_at call. The counters are atomic, so the functions
 * may be called from several threads; the injection state is process-wide
 * and meant only for tests.
 */
#ifndef VIBRA_BASE_ALLOC_H
#define VIBRA_BASE_ALLOC_H

#include <stddef.h>

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

void *vb_malloc(size_t size);
void *vb_calloc(size_t n, size_t size);
void *vb_realloc(void *p, size_t size);
/* realloc of n items of size bytes, NULL if n * size overflows (p unchanged). */
void *vb_realloc_array(void *p, size_t n, size_t size);

/* Make the n-th counted allocation from now fail (0: never); with sticky != 0
 * every allocation after it fails as well. Resets vb_alloc_count(). */
void vb_alloc_fail_at(long n, int sticky);
/* Counted allocations since the last vb_alloc_fail_at. */
long vb_alloc_count(void);
/* Number of allocations that injection made fail since the last vb_alloc_fail_at. */
long vb_alloc_failed(void);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
