/*
 * vibra/write/correlate_write.h: a test-analysis correlation
 * (vibra/ident/correlate.h) as a table and as JSON.
 *
 * JSON layout: {"model", "test", "dofs": [{"dof", "model_dof", "sign",
 * "comac"}], "model_modes": [{"mode", "freq_hz"}], "pairs": [{"test_mode",
 * "model_mode", "test_freq_hz", "model_freq_hz", "freq_diff_pct", "mac",
 * "shared"}], "mac": [[...]] (test modes x model modes), "comac_pairs"}.
 * Mode numbers are 1-based: test modes in the file's order, model modes as
 * `vibra modes` numbers them. Writers write to a stream the caller owns and
 * return VB_EIO if the stream reports an error, and VB_ERANGE, having
 * written nothing, when a number to print is not finite.
 */
#ifndef VIBRA_CORRELATE_WRITE_H
#define VIBRA_CORRELATE_WRITE_H

#include <stddef.h>
#include <stdio.h>

#include "vibra/ident/correlate.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* What the writers print beside the numbers of a vb_correlation c. */
typedef struct vb_correlate_labels {
    const char *model, *test;          /* names or files */
    const char *const *dof;            /* c->n_dofs measured DOF labels */
    const char *const *model_dof;      /* c->n_dofs model DOF names */
    const double *sign;                /* c->n_dofs, +1 or -1 */
    const double *test_freq_hz;        /* c->n_test */
    const double *model_freq_hz;       /* c->n_model */
    const size_t *model_mode;          /* c->n_model: 1-based mode numbers */
} vb_correlate_labels;

int vb_correlate_write_table(FILE *out, const vb_correlate_labels *l, const vb_correlation *c);
int vb_correlate_write_json(FILE *out, const vb_correlate_labels *l, const vb_correlation *c);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
