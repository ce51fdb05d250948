/*
 * vibra/plot/plot_stab.h: the stabilisation diagram of a parametric modal
 * identification (LSCE, LSCF, SSI-cov; vibra/ident/stab.h) as a figure
 * (needs PLplot to draw; the figure itself is plain data).
 *
 * One panel: frequency (Hz) along x, model order up the y axis, a dot for
 * every pole of every order coloured by its status (Okabe-Ito palette):
 *   new     grey           (no match at the previous order: 'o')
 *   freq    sky blue       (frequency stable only: 'f')
 *   damp    orange         (frequency and damping stable: 'd')
 *   vec     reddish purple (frequency and vector stable: 'v')
 *   stable  bluish green   (every criterion that applies: '+')
 * drawn in that order (stable on top), each named in the legend with its
 * letter. The plot API has a single y axis, so the backdrop (the sum over
 * FRFs of |H|^2 for EMA, the first singular value for OMA) is drawn as a
 * blue line on a log scale mapped onto the order axis: log10 of the backdrop
 * from its smallest positive value (at most 8 decades below its largest;
 * values below or <= 0 are drawn at the bottom) up to its largest spans
 * order 0 to the highest order; the legend gives the decades it covers.
 * The selected poles get vertical markers labelled with their frequency.
 * Poles outside the backdrop's frequency range are not drawn.
 *
 * The figure holds copies of everything it draws (the title too); the
 * caller frees it with vb_figure_free.
 *
 * Tested (tests/plot/test_plot_stab.c): series per status hold exactly the
 * diagram's poles of that status, the backdrop's mapping onto the order
 * axis is the stated one, the markers sit at the selected poles, the
 * figure renders as SVG, bad arguments are refused.
 */
#ifndef VIBRA_PLOT_STAB_H
#define VIBRA_PLOT_STAB_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/ident/stab.h"
#include "vibra/plot/plot.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* The diagram d over the backdrop (n_freq lines freq_hz, increasing, and
 * backdrop values; n_freq 0 and NULL pointers for none), with vertical
 * markers at the n_sel selected poles sel (indices into d->pole; NULL when
 * n_sel is 0). title NULL: "stabilisation diagram". VB_EINVAL: nothing to
 * draw (no pole and no backdrop), a selected index out of range, a
 * non-finite value, frequencies not increasing. VB_ENOMEM. */
int vb_plot_stab_figure(const vb_stab_diagram *d, size_t n_freq, const double *freq_hz,
                        const double *backdrop, const size_t *sel, size_t n_sel, const char *title,
                        vb_figure **fig, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
