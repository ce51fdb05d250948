/*
 * window.c: periodic (DFT-even) data windows as a const table (vibra/spectrum.h).
 *
 * Cosine-sum windows share one evaluator over their coefficient list; Kaiser
 * uses GSL's modified Bessel function I0. Coefficients are those of
 * scipy.signal.windows, so results compare bin for bin.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_sf_bessel.h>

#include "signal/spectrum_impl.h"
#include "base/util_internal.h"
#include "vibra/signal/window.h"

typedef struct window_entry {
    vb_window_kind kind;
    const char *name;
    size_t n_coef;
    double coef[5]; /* cosine-sum a_0..a_4: w = sum (-1)^j a_j cos(2 pi j i / n) */
} window_entry;

static const window_entry windows[] = {
    {VB_WINDOW_RECT, "rect", 1, {1.0}},
    {VB_WINDOW_HANN, "hann", 2, {0.5, 0.5}},
    {VB_WINDOW_HAMMING, "hamming", 2, {0.54, 0.46}},
    {VB_WINDOW_FLATTOP,
     "flattop",
     5,
     {0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368}},
    {VB_WINDOW_BLACKMAN_HARRIS, "blackman-harris", 4, {0.35875, 0.48829, 0.14128, 0.01168}},
    {VB_WINDOW_KAISER, "kaiser", 0, {0}},
};
#define N_WINDOWS (sizeof windows / sizeof windows[0])

static const window_entry *entry(vb_window_kind k)
{
    for (size_t i = 0; i < N_WINDOWS; i++)
        if (windows[i].kind == k) return &windows[i];
    return &windows[0];
}

int vb_window_parse(const char *text, vb_window *w, vb_error *err)
{
    w->beta = 0;
    if (strncmp(text, "kaiser:", 7) == 0) {
        char *end = NULL;
        errno = 0;
        double b = strtod(text + 7, &end);
        if (end == text + 7 || *end || !(b >= 0 && b <= 50))
            return vb_error_set(err, VB_EINVAL, "window '%s': Kaiser beta must be in [0, 50]",
                                text);
        w->kind = VB_WINDOW_KAISER;
        w->beta = b;
        return VB_OK;
    }
    for (size_t i = 0; i < N_WINDOWS; i++)
        if (windows[i].n_coef && strcmp(text, windows[i].name) == 0) {
            w->kind = windows[i].kind;
            return VB_OK;
        }
    return vb_error_set(err, VB_EINVAL,
                        "unknown window '%s' (hann, hamming, flattop, blackman-harris, "
                        "kaiser:B, rect)",
                        text);
}

const char *vb_window_name(const vb_window *w, char *buf, size_t n)
{
    if (w->kind == VB_WINDOW_KAISER)
        snprintf(buf, n, "kaiser:%g", w->beta);
    else
        snprintf(buf, n, "%s", entry(w->kind)->name);
    return buf;
}

void vb_window_fill(const vb_window *w, size_t n, double *out)
{
    const window_entry *e = entry(w->kind);
    if (w->kind == VB_WINDOW_KAISER) {
        double i0b = gsl_sf_bessel_I0(w->beta);
        for (size_t i = 0; i < n; i++) {
            double r = 2.0 * (double)i / (double)n - 1.0;
            out[i] = gsl_sf_bessel_I0(w->beta * sqrt(fmax(0.0, 1.0 - r * r))) / i0b;
        }
        return;
    }
    for (size_t i = 0; i < n; i++) {
        double v = 0, sign = 1, x = VB_TWO_PI * (double)i / (double)n;
        for (size_t j = 0; j < e->n_coef; j++, sign = -sign)
            v += sign * e->coef[j] * cos((double)j * x);
        out[i] = v;
    }
}

int vb_window_cosine_coefs(const vb_window *w, const double **a, size_t *m)
{
    const window_entry *e = entry(w->kind);
    *a = e->coef;
    *m = e->n_coef;
    return e->n_coef > 0;
}

static double sinc(double x)
{
    return fabs(x) < 1e-12 ? 1.0 : sin(VB_PI * x) / (VB_PI * x);
}

double vb_window_response(const double *a, size_t m, double d)
{
    /* the (-1)^j of the coefficients cancels the phase of the shifted kernels */
    double v = a[0] * sinc(d);
    for (size_t j = 1; j < m; j++)
        v += 0.5 * a[j] * (sinc(d - (double)j) + sinc(d + (double)j));
    return fabs(v) / a[0];
}
