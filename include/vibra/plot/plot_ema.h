/*
 * vibra/plot/plot_ema.h: figures of an experimental modal analysis
 * (vibra/ident/ema.h): the auto-MAC matrix as a colour map, the mode
 * shapes on the test geometry (the undeformed geometry in grey and
 * deformed frames overlaid, a static picture of the animation), and a
 * measured FRF against the one the identified model synthesises, and the
 * stabilisation diagram (vibra/plot/plot_stab.h's figure over the set's
 * power sum).
 *
 * Each builder fills *fig with memory it owns: free with vb_figure_free.
 * VB_EINVAL (naming what is missing), VB_ENOMEM.
 */
#ifndef VIBRA_PLOT_EMA_H
#define VIBRA_PLOT_EMA_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/ident/ema.h"
#include "vibra/ident/frfset.h"
#include "vibra/io/geometry_io.h"
#include "vibra/plot/plot.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* The auto-MAC of the identified shapes; needs 2 modes or more. Axis ticks
 * name each mode's frequency. */
int vb_plot_ema_mac_figure(const vb_ema_result *res, vb_figure **fig, vb_error *err);

typedef struct vb_ema_shape_plot_opts {
    size_t max_modes; /* at most this many modes, lowest first; 0: 6 */
    size_t n_frames;  /* deformed frames overlaid, at phases k pi / n_frames; 0: 4 */
    double scale;     /* largest displacement drawn as this fraction of the geometry's
                         extent; 0: 0.15 */
} vb_ema_shape_plot_opts;

/* Shapes on geom, one panel per mode, in the plane of the geometry's two
 * largest extents. Translational DOFs (directions 1-3) displace their point
 * along their axis (sign included); rotations are not drawn. Points without
 * a measured DOF stay put. geom NULL: the shape components against the
 * response index instead (real part after normalisation, and imaginary).
 * opts NULL: defaults. VB_EINVAL when a response's point is not in geom. */
int vb_plot_ema_shapes_figure(const vb_frfset *set, const vb_ema_result *res,
                              const vb_geometry *geom, const vb_ema_shape_plot_opts *opts,
                              vb_figure **fig, vb_error *err);

/* Measured and synthesised magnitude (log) and phase (deg) of FRF (o, r)
 * over the result's band. VB_EINVAL for o, r out of range. */
int vb_plot_ema_frf_figure(const vb_frfset *set, const vb_ema_result *res, size_t o, size_t r,
                           vb_figure **fig, vb_error *err);

/* The stabilisation diagram of a parametric result (vb_plot_stab_figure)
 * over the band's power sum sum |H|^2, markers at the selected poles.
 * VB_EINVAL when the method made no diagram (peak, circle). */
int vb_plot_ema_stab_figure(const vb_frfset *set, const vb_ema_result *res, vb_figure **fig,
                            vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
