/*
 * spectrum_impl.h: window internals shared by src/spectrum*.c and src/window.c.
 */
#ifndef VIBRA_SPECTRUM_IMPL_H
#define VIBRA_SPECTRUM_IMPL_H

#include <stddef.h>

#include "vibra/signal/spectrum.h"

/* Cosine-sum coefficients a_0..a_{m-1} of w (w = sum (-1)^j a_j cos(2 pi j i/n));
 * returns 0 (and *m = 0) for windows that are not cosine sums (Kaiser). */
int vb_window_cosine_coefs(const vb_window *w, const double **a, size_t *m);

/* The window's tone response |W(d)| / W(0) at d bins from the tone (large-n
 * limit, sinc kernels); cosine-sum windows only. */
double vb_window_response(const double *a, size_t m, double d);

#endif
