/*
 * history_tee.c: the time-history writer with the samples kept for --plot
 * (cli/history_tee.h).
 */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "history_tee.h"

#include "progress_line.h"
#include "vibra/base/alloc.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_response.h"
#endif

int cli_tee_sink(void *user, double t, size_t n, const double *x, const double *v,
                 const double *a)
{
    cli_tee *T = user;
    int s = vb_history_sink(&T->w, t, n, x, v, a);
    if (T->progress) cli_progress_update(T->progress, t);
    if (s || !T->t || T->k++ % T->stride != 0 || T->n >= T->cap) return s;
    T->t[T->n] = t;
    for (size_t d = 0; d < T->nf; d++) {
        T->x[d * T->cap + T->n] = T->w.xf[d];
        T->v[d * T->cap + T->n] = T->w.vf[d];
        T->a[d * T->cap + T->n] = T->w.af[d];
    }
    T->n++;
    return 0;
}

int cli_tee_alloc(cli_tee *T, size_t samples, size_t nf)
{
    T->stride = samples > CLI_TEE_MAX_SAMPLES
                    ? (samples + CLI_TEE_MAX_SAMPLES - 1) / CLI_TEE_MAX_SAMPLES
                    : 1;
    T->cap = (samples + T->stride - 1) / T->stride;
    T->nf = nf;
    T->t = vb_malloc(T->cap * sizeof(double));
    T->x = vb_malloc(T->cap * nf * sizeof(double));
    T->v = vb_malloc(T->cap * nf * sizeof(double));
    T->a = vb_malloc(T->cap * nf * sizeof(double));
    return T->t && T->x && T->v && T->a ? 0 : cli_fail(1, "simulate: out of memory for --plot");
}

void cli_tee_free(cli_tee *T)
{
    free(T->t), free(T->x), free(T->v), free(T->a);
    T->t = T->x = T->v = T->a = NULL;
}

int cli_tee_plot(cli_tee *T, const vb_model *model, const char *title, const cli_plot_opts *o)
{
#ifdef VIBRA_HAVE_PLOT
    for (size_t d = 1; d < T->nf; d++) {
        memmove(T->x + d * T->n, T->x + d * T->cap, T->n * sizeof(double));
        memmove(T->v + d * T->n, T->v + d * T->cap, T->n * sizeof(double));
        memmove(T->a + d * T->n, T->a + d * T->cap, T->n * sizeof(double));
    }
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int st = vb_plot_history_figure(model, T->n, T->t, T->x, T->v, T->a, title, &fig, &err);
    return cli_plot_built("simulate", o, st, fig, &err);
#else
    (void)T, (void)model, (void)title, (void)o;
    return 0;
#endif
}
