/*
 * hugepage.c: transparent huge pages for large buffers (base/hugepage_internal.h).
 *
 * madvise(2) with MADV_HUGEPAGE marks the range for the kernel's transparent
 * huge pages (Linux since 2.6.38; with /sys/kernel/mm/transparent_hugepage/enabled
 * set to "madvise" only such ranges get them). The range is shrunk to whole
 * small pages, so the advice never reaches memory outside the buffer. A failure
 * (no THP, an old kernel, a range not from mmap) leaves the buffer as it was,
 * which is always correct.
 */
#define _DEFAULT_SOURCE /* madvise */
#include "hugepage_internal.h"

#include <stdint.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

void vb_hugepage_advise(void *p, size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const size_t min_bytes = (size_t)4 << 20;
    long page = sysconf(_SC_PAGESIZE);
    if (!p || bytes < min_bytes || page <= 0) return;
    uintptr_t mask = (uintptr_t)page - 1;
    uintptr_t a = ((uintptr_t)p + mask) & ~mask, e = ((uintptr_t)p + bytes) & ~mask;
    if (e > a) (void)madvise((void *)a, e - a, MADV_HUGEPAGE);
#else
    (void)p, (void)bytes;
#endif
}
