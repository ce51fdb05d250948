/*
 * vibra/plot/plot_oma.h: the figure of an operational modal analysis
 * (vibra/ident/oma.h).
 *
 * FDD and EFDD: the singular values s_1 >= s_2 >= ... of the cross-spectral
 * density matrix against frequency on a logarithmic y axis (unit^2/Hz), with
 * a labelled marker at each identified mode. SSI-cov: the stabilisation
 * diagram of the model orders (vb_plot_stab_figure, vibra/plot/plot_stab.h)
 * with the selected modes marked. The figure and its arrays are owned by the
 * caller: free with vb_figure_free.
 */
#ifndef VIBRA_PLOT_OMA_H
#define VIBRA_PLOT_OMA_H

#include "vibra/base/error.h"
#include "vibra/ident/oma.h"
#include "vibra/plot/plot.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* VB_EINVAL: an FDD result without spectra or an SSI result without a
 * diagram; VB_ENOMEM. */
int vb_plot_oma_figure(const vb_oma_result *res, vb_figure **fig, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
