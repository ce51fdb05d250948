/*
 * vibra/signal/window.h: data windows for spectra (vibra/signal/spectrum.h):
 * rectangular, Hann, Hamming, flat-top, Blackman-Harris and Kaiser, as
 * periodic (DFT-even) windows. A vb_window is a plain value; the caller owns
 * every array.
 */
#ifndef VIBRA_WINDOW_H
#define VIBRA_WINDOW_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef enum vb_window_kind {
    VB_WINDOW_RECT,
    VB_WINDOW_HANN,
    VB_WINDOW_HAMMING,
    VB_WINDOW_FLATTOP,
    VB_WINDOW_BLACKMAN_HARRIS,
    VB_WINDOW_KAISER
} vb_window_kind;

typedef struct vb_window {
    vb_window_kind kind;
    double beta; /* Kaiser shape parameter, >= 0 (8.6 ~ Blackman-Harris-like) */
} vb_window;

/* Parse "rect", "hann", "hamming", "flattop", "blackman-harris" or "kaiser:B"
 * (B finite, 0 <= B <= 50). VB_EINVAL naming the text otherwise. */
int vb_window_parse(const char *text, vb_window *w, vb_error *err);
/* Name as vb_window_parse accepts it ("kaiser:8.6"), into buf of size n. */
const char *vb_window_name(const vb_window *w, char *buf, size_t n);
/* Periodic (DFT-even) window of length n >= 1 into out: the symmetric window
 * of length n + 1 without its last point, as scipy.signal.get_window and
 * analysers use. Coefficients: Hann 0.5 - 0.5 cos; Hamming 0.54 - 0.46 cos;
 * flat-top a = 0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368
 * (scipy.signal.windows.flattop, D'Antona & Ferrero 2006); Blackman-Harris
 * 4-term 0.35875, 0.48829, 0.14128, 0.01168 (Harris 1978, -92 dB); Kaiser
 * I0(B sqrt(1 - (2i/n - 1)^2)) / I0(B).
 * Validated: coherent gain and ENBW against closed forms (tests/test_spectrum.c). */
void vb_window_fill(const vb_window *w, size_t n, double *out);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
