/*
 * hugepage_internal.h: ask the kernel to back a large buffer with huge pages
 * (library-internal; see util_internal.h for what *_internal.h means).
 *
 * A freshly allocated buffer of tens of megabytes (a sparse factor's values, a
 * Lanczos basis) is mapped page by page as it is first written: one page fault
 * per 4 KiB, which on a virtual machine costs microseconds each. On a 100 172-DOF
 * lattice the factor's 43 MB took 11 000 faults, a third of the factorisation's
 * time; with 2 MiB pages it takes a few dozen. The advice changes no value, only
 * how the memory is mapped, and is ignored where the kernel has no transparent
 * huge pages (or they are disabled); the kernel may still fall back to small
 * pages when memory is fragmented.
 */
#ifndef VIBRA_HUGEPAGE_INTERNAL_H
#define VIBRA_HUGEPAGE_INTERNAL_H

#include <stddef.h>

/* madvise(MADV_HUGEPAGE) on the whole pages inside [p, p + bytes), when bytes is
 * at least 4 MiB (two huge pages) and the system has the call; else nothing.
 * Call it before the buffer is first written. Never fails. */
void vb_hugepage_advise(void *p, size_t bytes);

#endif
