/*
 * lu_cache_internal.h: reuse of SuiteSparse's large memory blocks between the
 * numeric factorisations of one run (library-internal, not installed; used
 * by frf_sparse.c and its test).
 *
 * Each umfpack_zl_numeric allocates its LU storage afresh (one block of about
 * 1.6× the factor, 160 MB for a 100 000-DOF lattice) and umfpack_zl_free_numeric
 * gives it back. The C library maps a block that large from the kernel and
 * unmaps it on free, so every frequency paid a page fault per 4 KiB page
 * touched: measured, 18 % of the time in the kernel's fault path and the
 * factorisation 3–4× slower than with the memory reused.
 *
 * While a session is open (vb_lu_cache_begin .. vb_lu_cache_end, sessions may
 * nest and overlap across threads), blocks of at least VB_LU_CACHE_MIN bytes
 * that SuiteSparse allocates are recorded, and when SuiteSparse frees one it is
 * kept instead; a later request of n bytes takes the smallest kept block of
 * n..2n bytes. When the last session closes, the kept blocks are freed. Outside
 * sessions every request goes straight to the allocator that was installed
 * before (normally malloc and free). The hooks are SuiteSparse_config's
 * allocation functions, installed once per process (pthread_once) and chained
 * to the previous ones; a block allocated before they were installed, or not
 * recorded, is freed by the previous allocator, so the hooks are safe for
 * every other SuiteSparse user in the process (CHOLMOD included). A kept block
 * holds stale data, which is fine for malloc; calloc clears what it returns.
 *
 * Memory: at most the blocks that were live at once (one LU per thread);
 * nothing is kept after the run. Values are unchanged: UMFPACK does not depend
 * on the contents of fresh memory (tests/response/test_frf_sparse.c compares
 * runs with and without the cache bit for bit).
 */
#ifndef VIBRA_LU_CACHE_INTERNAL_H
#define VIBRA_LU_CACHE_INTERNAL_H

#include <stddef.h>

/* Smallest block kept: below it the C library serves from its heap anyway. */
#define VB_LU_CACHE_MIN ((size_t)4 << 20)

/* Open a session (installs the hooks on first use). */
void vb_lu_cache_begin(void);
/* Close it; the last one to close frees every kept block. */
void vb_lu_cache_end(void);
/* Bytes held in kept (free) blocks now; for the tests. */
size_t vb_lu_cache_kept_bytes(void);

#endif
