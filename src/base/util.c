/*
 * util.c: memory helpers shared by the library's modules.
 */
#include "base/util_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/error.h"
#include "vibra/base/alloc.h"

char *vb_util_strdup(const char *s)
{
    if (!s) return NULL;
    size_t n = strlen(s) + 1;
    char *d = vb_malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

int vb_util_grow(void **p, size_t *cap, size_t need, size_t item_size)
{
    if (need <= *cap) return VB_OK;
    size_t ncap = *cap ? 2 * *cap : 8;
    while (ncap < need)
        ncap *= 2;
    void *q = vb_realloc(*p, ncap * item_size);
    if (!q) return VB_ENOMEM;
    *p = q;
    *cap = ncap;
    return VB_OK;
}

double *vb_util_zeros(size_t n)
{
    return n ? vb_calloc(n, sizeof(double)) : NULL;
}

int vb_util_is_diagonal(size_t n, const double *A, double rtol)
{
    double off = 0, diag = 0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            double a = fabs(VB_AT(A, n, i, j));
            if (i == j)
                diag = fmax(diag, a);
            else
                off = fmax(off, a);
        }
    return off <= rtol * diag;
}
