/*
 * simulate_sparse_cli.c: `vibra simulate MODEL --sparse ...`: Newmark or HHT
 * on the sparse matrices of a large model (vibra/response/transient_sparse.h),
 * streamed through the dense path's history writer (same CSV columns and
 * JSON keys: every DOF of the model is kept on the sparse path, so the
 * writer's expansion is the identity map).
 */
#include "simulate_sparse_cli.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "load_args.h"
#include "progress_line.h"
#include "vibra/io/model_io.h"
#include "vibra/response/transient_sparse.h"

static int build_opts(const cli_simulate_sparse_args *a, vb_transient_sparse_opts *o)
{
    *o = vb_transient_sparse_opts_default();
    if (a->sparse && a->dense) return cli_fail(2, "simulate: give --sparse or --dense, not both");
    if (isnan(a->duration)) return cli_fail(2, "simulate: give --duration T (s)");
    if (a->plot) return cli_fail(2, "simulate: --plot is not available on the sparse path (--dense)");
    vb_error err;
    vb_error_clear(&err);
    if (a->method && vb_transient_method_parse(a->method, &o->method, &err))
        return cli_report(&err);
    if (o->method != VB_TRANSIENT_NEWMARK && o->method != VB_TRANSIENT_HHT)
        return cli_fail(2, "simulate: the sparse path integrates by newmark or hht (--method; "
                           "--dense for %s)",
                        a->method);
    o->duration_s = a->duration;
    o->dt_s = isnan(a->dt) ? a->duration / 1000 : a->dt;
    o->beta = a->beta, o->gamma = a->gamma, o->alpha = a->alpha, o->steps_per_period = a->spp;
    return -1;
}

static int has_ground_motion(const vb_loads *l)
{
    for (size_t i = 0; i < l->n; i++)
        if (l->load[i].kind == VB_LOAD_GROUND) return 1;
    return 0;
}

/* The writer's view of the sparse system: every DOF kept, nothing condensed. */
static void writer_system(const vb_sparse_system *s, vb_system *w)
{
    memset(w, 0, sizeof *w);
    w->n = s->n, w->n_full = s->n_full, w->dof = s->dof, w->kind = s->kind, w->r = s->r;
}

static int simulate(const char *path, const cli_simulate_sparse_args *a, const vb_model *model,
                    const vb_sparse_system *sys, const vb_loads *loads,
                    vb_transient_sparse_opts *o)
{
    vb_system ws;
    writer_system(sys, &ws);
    vb_history_opts ho = {.json = strcmp(a->format, "json") == 0,
                          .spring_forces = a->spring_forces,
                          .reaction = a->reaction,
                          .method = vb_transient_method_name(o->method),
                          .dt_s = o->duration_s / ceil(o->duration_s / o->dt_s * (1 - 1e-12)),
                          .relative = has_ground_motion(loads)};
    vb_outfile out;
    int s = cli_file_open(&out, a->write);
    if (s) return s;
    vb_error err;
    vb_error_clear(&err);
    vb_history_writer w;
    cli_progress p;
    cli_progress_begin(&p, "simulate", 0, "steps");
    o->progress.fn = cli_progress_cb, o->progress.user = &p;
    s = vb_history_writer_init(&w, out.f, model, &ws, &ho, &err);
    if (s == VB_OK) s = vb_transient_sparse_solve(sys, loads, o, vb_history_sink, &w, &err);
    if (s == VB_OK) s = vb_history_writer_finish(&w);
    cli_progress_end(&p);
    if (s == VB_EIO && !err.message[0]) vb_error_set(&err, VB_EIO, "writing the output failed");
    if (s == VB_ENOCONV && !err.message[0])
        vb_error_set(&err, s, "the response is not finite at t = %g s (an unstable model?)",
                     w.diverged_t_s);
    vb_history_writer_free(&w);
    if (s) {
        err.status = s;
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    }
    return cli_file_close(&out, s);
}

static int run_sparse(const char *path, vb_model *model, const cli_simulate_sparse_args *a,
                      vb_transient_sparse_opts *o)
{
    vb_error err;
    vb_error_clear(&err);
    vb_sparse_system sys;
    if (vb_model_assemble_sparse(model, &sys, &err)) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    vb_loads loads;
    vb_loads_init(&loads);
    int s = cli_load_loads(path, model, &loads);
    if (s == 0 && sys.n_zeta_modal > 0)
        s = cli_fail(2, "simulate: '%s': modal damping ratios are not a sparse damping matrix; "
                        "use dampers or rayleigh damping on the sparse path, or --dense",
                     path);
    if (s == 0) {
        if (sys.loss_factor > 0)
            cli_warn("simulate: damping.loss_factor is a frequency-domain model and is ignored");
        s = simulate(path, a, model, &sys, &loads, o);
    }
    vb_loads_free(&loads);
    vb_sparse_system_free(&sys);
    return s;
}

int cli_simulate_sparse_run(const char *path, const cli_simulate_sparse_args *a, int *handled)
{
    vb_error err;
    vb_error_clear(&err);
    vb_model *model = NULL;
    int path_rule = cli_sparse_probe(path, a->sparse, a->dense, &model);
    *handled = path_rule <= 0;
    if (path_rule != 0) return path_rule < 0 ? -path_rule : 0;
    vb_transient_sparse_opts o;
    int s = build_opts(a, &o);
    if (s < 0 && !model && vb_model_read_yaml(path, &model, &err)) s = cli_report(&err);
    if (s < 0 && model->n_nonlinear)
        s = cli_fail(2, "simulate: '%s': the sparse path is for linear models", path);
    if (s < 0) s = run_sparse(path, model, a, &o);
    vb_model_free(model);
    return s < 0 ? 0 : s;
}
