/*
 * vibra/plot/plot_runup.h: figures of a run-up or coast-down
 * (vibra/signal/runup.h):
 *   tracks     amplitude of every tracked order against rpm, critical speeds
 *              marked;
 *   bode       amplitude over phase lag (deg, unwrapped) of one order against
 *              rpm, sharing the speed axis, critical speeds and their
 *              half-power speeds marked;
 *   nyquist    the polar plot of one order: R = A e^{-i lag} drawn as
 *              (A cos lag, -A sin lag) over the run (the convention of
 *              vibra rotor --unbalance's polar figure);
 *   waterfall  Campbell-style colour map: short-time spectra (Hz, in dB re 1
 *              unit, peak) of successive frames against the frames' rpm,
 *              nearest frame on a uniform grid of 200 speeds, with the order
 *              lines f = n rpm / 60 of the tracked orders.
 * Each figure and its arrays are owned by it: free with vb_figure_free.
 * Errors: VB_EINVAL (no blocks, a bad order index), VB_ENOMEM.
 */
#ifndef VIBRA_PLOT_RUNUP_H
#define VIBRA_PLOT_RUNUP_H

#include "vibra/base/error.h"
#include "vibra/plot/plot.h"
#include "vibra/signal/runup.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* What the figures show beyond the tracks: the unit of the amplitudes, the
 * critical speeds found on track critical_order (may be none). */
typedef struct vb_runup_plot_info {
    const char *title; /* NULL: "Run-up" */
    const char *unit;
    const vb_runup_critical *critical;
    size_t n_critical, critical_order;
} vb_runup_plot_info;

int vb_plot_runup_tracks_figure(const vb_order_result *r, const vb_runup_plot_info *in,
                                vb_figure **fig, vb_error *err);
int vb_plot_runup_bode_figure(const vb_order_result *r, size_t order_index,
                              const vb_runup_plot_info *in, vb_figure **fig, vb_error *err);
int vb_plot_runup_nyquist_figure(const vb_order_result *r, size_t order_index,
                                 const vb_runup_plot_info *in, vb_figure **fig, vb_error *err);
/* g's frames at frame_rpm[0..g->n_frames) (amplitude scaling), frequency axis
 * up to f_max_hz (<= 0: the whole spectrum); orders drawn as lines. */
int vb_plot_runup_waterfall_figure(const vb_spectrogram *g, const double *frame_rpm,
                                   double f_max_hz, const vb_order_result *r,
                                   const vb_runup_plot_info *in, vb_figure **fig, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
