/*
 * history_tee.h: the time-history writer of `vibra simulate` plus, for --plot,
 * every stride-th sample of every model DOF (at most CLI_TEE_MAX_SAMPLES kept),
 * shared by the linear and the nonlinear paths.
 */
#ifndef VIBRA_CLI_HISTORY_TEE_H
#define VIBRA_CLI_HISTORY_TEE_H

#include <stddef.h>

#include "plotopt.h"
#include "vibra/model/model.h"
#include "vibra/write/response_write.h"

#define CLI_TEE_MAX_SAMPLES 20000

typedef struct cli_tee {
    vb_history_writer w;
    size_t stride, k, n, cap, nf;
    double *t, *x, *v, *a; /* DOF-major: x[d * cap + sample]; NULL without --plot */
    struct cli_progress *progress; /* told the time of each sample; NULL: none */
} cli_tee;

/* A vb_transient_sink: writes the sample through T->w, keeps every
 * stride-th one when the arrays are allocated, and reports t to
 * T->progress when set. */
int cli_tee_sink(void *user, double t, size_t n, const double *x, const double *v,
                 const double *a);

/* Room for `samples` output samples of nf model DOFs (strided down to at most
 * CLI_TEE_MAX_SAMPLES). Returns 0, or exit status 1 after the message. */
int cli_tee_alloc(cli_tee *T, size_t samples, size_t nf);
void cli_tee_free(cli_tee *T);

/* Draw the kept samples (vb_plot_history_figure) under title to o's file;
 * the arrays are compacted in place. Returns the exit status. */
int cli_tee_plot(cli_tee *T, const vb_model *model, const char *title, const cli_plot_opts *o);

#endif
