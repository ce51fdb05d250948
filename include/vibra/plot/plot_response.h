/*
 * vibra/plot/plot_response.h: figures of frequency and time responses (needs PLplot).
 *
 * vb_plot_frf_write draws a Bode plot of a vb_frf (|H| on a log axis over
 * the phase in degrees, sharing the frequency axis, a marker at each peak) or,
 * with nyquist = 1, the Nyquist plot (Im H against Re H). Points where |H| is 0
 * (e.g. mobility at 0 Hz) are left out of the log-magnitude panel; the
 * frequency axis is logarithmic when the grid starts above 0 and spans at
 * least one decade; the phase axis is fixed to ±180° with ticks every 90°.
 *
 * vb_plot_history_write draws displacement, velocity and acceleration panels
 * over time, one line per DOF (the first VB_PLOT_PALETTE_SIZE DOFs).
 * x, v, a hold n_samples values per DOF, DOF-major: x[d * n_samples + k].
 *
 * The _write functions draw through vb_plot_write (format from the extension;
 * nothing is left behind on failure) and keep nothing.
 */
#ifndef VIBRA_PLOT_RESPONSE_H
#define VIBRA_PLOT_RESPONSE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/response/frf.h"
#include "vibra/model/model.h"
#include "vibra/plot/plot.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* The figures themselves, for a report: *fig holds copies of everything it
 * draws; the caller frees it with vb_figure_free. title may be NULL. */
int vb_plot_frf_figure(const vb_frf *frf, const char *title, int nyquist, vb_figure **fig,
                       vb_error *err);
int vb_plot_history_figure(const vb_model *model, size_t n_samples, const double *t_s,
                           const double *x, const double *v, const double *a, const char *title,
                           vb_figure **fig, vb_error *err);

/* Make the figure, draw it into path, free it. */
int vb_plot_frf_write(const vb_frf *frf, const char *title, int nyquist, const char *path,
                      vb_error *err);

int vb_plot_history_write(const vb_model *model, size_t n_samples, const double *t_s,
                          const double *x, const double *v, const double *a, const char *title,
                          const char *path, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
