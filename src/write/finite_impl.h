/*
 * finite_impl.h: the writers' check that a result holds finite numbers only.
 *
 * A writer asked to print Inf or NaN where a number belongs refuses with
 * VB_ERANGE before printing anything, so neither a file nor stdout gets a
 * number that an overflow made (CSV "inf", a JSON null standing for one).
 * Values that are NaN on purpose ("none") are not passed here.
 */
#ifndef VIBRA_FINITE_IMPL_H
#define VIBRA_FINITE_IMPL_H

#include <math.h>
#include <stddef.h>

/* 1 when x[0..n) are all finite; x NULL (an array that was not computed) counts as finite. */
static inline int vb_write_finite(size_t n, const double *x)
{
    if (!x) return 1; /* an array not computed (e.g. rspec quantities not asked for) */
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i])) return 0;
    return 1;
}

#endif
