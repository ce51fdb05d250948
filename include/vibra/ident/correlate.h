/*
 * vibra/ident/correlate.h: test-analysis correlation: identified (test)
 * modes against a model's modes at the mapped DOFs (`vibra correlate`,
 * docs/correlate.md).
 *
 * Inputs are shapes at the same n DOFs: the test modes complex (a_re, a_im,
 * mode i at a_re + i n), the model modes real (b, mode j at b + j n).
 *   MAC matrix    mac[i * n_model + j] = MAC(test i, model j)      (mac.h)
 *   pairing rule  each test mode is paired with the model mode of highest
 *                 MAC (ties: the nearer in frequency); a model mode may be
 *                 claimed by several test modes: all those pairs are kept,
 *                 and every one but the highest-MAC is flagged shared (a
 *                 sign of too few or badly placed DOFs, or spurious test
 *                 modes);
 *   frequency     freq_diff_pct = 100 (f_test - f_model) / f_model;
 *   COMAC         per DOF over the pairs that are not shared (vb_comac;
 *                 Lieven & Ewins 1988): a DOF whose COMAC is low is where
 *                 test and model disagree.
 * The caller frees the result with vb_correlation_free.
 */
#ifndef VIBRA_CORRELATE_H
#define VIBRA_CORRELATE_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_correlation {
    size_t n_dofs, n_test, n_model;
    double *mac;           /* n_test x n_model, row-major */
    size_t *pair;          /* n_test: the paired model mode */
    double *pair_mac;      /* n_test */
    double *freq_diff_pct; /* n_test */
    int *shared;           /* n_test: 1 if a higher-MAC test mode holds the same model mode */
    size_t n_comac_pairs;  /* pairs the COMAC is over */
    double *comac;         /* n_dofs */
} vb_correlation;

/* VB_EINVAL: no DOF, no test or no model mode, a frequency that is not
 * finite and > 0, a non-finite shape value; VB_ENOMEM. */
int vb_correlate(size_t n_dofs, size_t n_test, const double *test_freq_hz, const double *a_re,
                 const double *a_im, size_t n_model, const double *model_freq_hz,
                 const double *b, vb_correlation *out, vb_error *err);
void vb_correlation_free(vb_correlation *c);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
