/*
 * vibra/plot/plot_spectra.h: figures of response and shock spectra (built on
 * vibra/plot.h; present only when vibra is built with PLplot, VIBRA_HAVE_PLOT).
 *
 * vb_plot_rspec_figure: PSA (m/s²) against period (s), one line per damping
 * ratio, log-log or linear axes.
 * vb_plot_tripartite_figure: four-coordinate ("tripartite") paper: PSV (m/s)
 * against period or frequency on log-log axes, with the diagonals of constant
 * displacement (SD = PSV/ω, m) and constant pseudo-acceleration
 * (PSA = ω·PSV, m/s²) at every decade that crosses the plot, drawn dashed
 * (displacement grey, acceleration sky blue). PSV must be > 0. The spectrum
 * figure needs PSA (VB_EINVAL when the spectrum was computed without it).
 *
 * The figure and every array it points to are owned by the caller: free with
 * vb_figure_free. Errors: VB_EINVAL (no data, a non-positive value on a log
 * axis), VB_ENOMEM.
 */
#ifndef VIBRA_PLOT_SPECTRA_H
#define VIBRA_PLOT_SPECTRA_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/plot/plot.h"
#include "vibra/spectra/rspec.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* title may be NULL; log_axes 1 for log-log, 0 for linear. */
int vb_plot_rspec_figure(const vb_rspec *rs, const char *title, int log_axes, vb_figure **fig,
                         vb_error *err);

typedef struct vb_tripartite {
    const char *title;         /* may be NULL */
    size_t n;                  /* points per curve, >= 2 */
    const double *x;           /* n periods (s) or frequencies (Hz), > 0 */
    int x_is_freq;             /* 1: x holds frequencies */
    size_t n_curves;           /* >= 1 */
    const double *const *psv;  /* n_curves arrays of n values, m/s, > 0 */
    const char *const *labels; /* n_curves legend texts, or NULL */
} vb_tripartite;

int vb_plot_tripartite_figure(const vb_tripartite *t, vb_figure **fig, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
