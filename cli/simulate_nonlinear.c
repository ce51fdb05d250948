/*
 * simulate_nonlinear.c: `vibra simulate` on nonlinear models: the time
 * history (same CSV/JSON as the linear simulate, through the history writer),
 * and with --poincare, --phase or --lyapunov the steady state of the forced
 * response (vibra/nonlinear/nl_simulate.h): Poincaré CSV, phase portrait,
 * summary (steady_state, lyapunov_exponent_per_s, ...).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "history_tee.h"
#include "load_args.h"
#include "progress_line.h"
#include "simulate_nonlinear.h"
#include "vibra/base/alloc.h"
#include "vibra/io/model_io.h"
#include "vibra/nonlinear/nl_simulate.h"
#include "vibra/write/nl_simulate_write.h"
#include "vibra/write/response_write.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_phase.h"
#include "vibra/plot/plot_response.h"
#endif

#define PHASE_SAMPLES    64 /* phase-portrait states per recorded period */
#define PHASE_PERIODS    20 /* the trajectory drawn: the last 20 recorded periods */

void cli_nl_sim_reset(cli_nl_sim_args *a)
{
    memset(a, 0, sizeof *a);
    a->settle_periods = a->record_periods = a->newton_tol = a->newton_iter = NAN;
}

static int nonlinear_only(const cli_nl_sim_args *a)
{
    return a->poincare || a->phase || a->lyapunov || a->dof || !isnan(a->settle_periods) ||
           !isnan(a->record_periods) || !isnan(a->newton_tol) || !isnan(a->newton_iter);
}

/* 1 if the model has nonlinear elements, 0 if not or unreadable (the linear path
 * reports that), or the exit status + 2 after reporting a lack of memory. */
static int has_nonlinear_elements(const char *path)
{
    vb_model *m = NULL;
    vb_error err;
    vb_error_clear(&err);
    int s = vb_model_read_yaml(path, &m, &err);
    if (s == VB_ENOMEM) return 2 + cli_report(&err);
    if (s) return 0;
    int nl = m->n_nonlinear > 0;
    vb_model_free(m);
    return nl;
}

/* A count option given as a double: a whole number >= lo. */
static int count_opt(const char *name, double v, double lo, size_t dflt, size_t *out)
{
    if (isnan(v)) {
        *out = dflt;
        return -1;
    }
    if (!(v >= lo && v <= 1e9 && v == floor(v)))
        return cli_fail(2, "simulate: --%s must be a whole number >= %g, not %g", name, lo, v);
    *out = (size_t)v;
    return -1;
}

static int parse_method(const char *path, const cli_nl_sim_common *c, vb_nl_method *m)
{
    const char *name = c->method ? c->method : "rk45";
    if (strcmp(name, "rk45") == 0 || strcmp(name, "newmark") == 0) {
        vb_error err;
        vb_error_clear(&err);
        return vb_nl_method_parse(name, m, &err) ? cli_report(&err) : -1;
    }
    return cli_fail(2,
                    "simulate: '%s': --method %s is for linear models; for nonlinear elements "
                    "and the nonlinear options use --method rk45 or newmark",
                    path, name);
}

/* ---- the time history ---- */


static void newton_note(const vb_nl_newmark_stats *ns, double tol)
{
    fprintf(stderr,
            "vibra: newmark: %zu steps, %zu Newton iterations (%.3g per step, at most %zu), "
            "largest accepted relative residual %.3g (tolerance %g)\n",
            ns->steps, ns->iterations, ns->steps ? (double)ns->iterations / (double)ns->steps : 0.0,
            ns->max_iterations, ns->max_residual, tol);
}

static int history(const char *path, const vb_nl_system *nls, const cli_nl_sim_common *c,
                   const vb_nl_sim_opts *so, const double *x0, const double *v0)
{
    const vb_model *model = nls->model;
    vb_history_opts ho = {.json = strcmp(c->format, "json") == 0,
                          .spring_forces = c->spring_forces,
                          .reaction = c->reaction,
                          .method = vb_nl_method_name(so->method),
                          .dt_s = so->duration_s / ceil(so->duration_s / so->dt_s * (1 - 1e-12))};
    cli_tee T = {.stride = 1};
    size_t samples = (size_t)llround(so->duration_s / ho.dt_s) + 1;
    if (cli_plot_wanted(c->plot) && cli_tee_alloc(&T, samples, model->n_dofs)) {
        cli_tee_free(&T);
        return 1;
    }
    vb_outfile o;
    int s = cli_file_open(&o, c->write);
    vb_nl_newmark_stats ns;
    if (s == 0) {
        vb_error err;
        vb_error_clear(&err);
        s = vb_history_writer_init(&T.w, o.f, model, &nls->sys, &ho, &err);
        cli_progress pl; /* simulated time, on stderr (progress_line.h) */
        cli_progress_begin(&pl, "simulate", so->duration_s, "s");
        T.progress = &pl;
        if (s == VB_OK) s = vb_nl_simulate(nls, so, x0, v0, cli_tee_sink, &T, &ns, &err);
        cli_progress_end(&pl);
        T.progress = NULL;
        if (s == VB_OK) s = vb_history_writer_finish(&T.w);
        vb_history_writer_free(&T.w);
        if (s == VB_EIO && !err.message[0]) vb_error_set(&err, VB_EIO, "writing the output failed");
        if (s == VB_ENOCONV && !err.message[0])
            vb_error_set(&err, s, "the response is not finite at t = %g s (it diverged)",
                         T.w.diverged_t_s);
        if (s) {
            err.status = s;
            if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
            s = cli_report(&err);
        }
        s = cli_file_close(&o, s);
    }
    if (s == 0 && so->method == VB_NL_METHOD_NEWMARK) newton_note(&ns, so->newmark.newton_tol);
    if (s == 0 && cli_plot_wanted(c->plot)) {
        char title[256];
        snprintf(title, sizeof title, "nonlinear time response (%s)", ho.method);
        s = cli_tee_plot(&T, model, title, c->plot);
    }
    cli_tee_free(&T);
    return s;
}

/* ---- the steady state ---- */

static int write_poincare(const char *file, const vb_nl_system *nls, const vb_nl_steady *st,
                          long dof)
{
    vb_outfile o;
    int s = cli_file_open(&o, file);
    if (s) return s;
    s = vb_poincare_write_csv(o.f, nls, st, dof >= 0 ? &dof : NULL, dof >= 0 ? 1 : 0);
    if (s == VB_ENOMEM)
        s = cli_fail(1, "simulate --poincare: out of memory");
    else if (s)
        s = cli_write_failed("simulate --poincare", s);
    return cli_file_close(&o, s);
}

static int write_phase(const char *file, const vb_nl_system *nls, const vb_nl_steady *st, long dof)
{
#ifdef VIBRA_HAVE_PLOT
    size_t n = nls->n, m = 2 * n, np = st->n_points, nt = st->n_phase;
    size_t skip = nt > PHASE_PERIODS * PHASE_SAMPLES ? nt - PHASE_PERIODS * PHASE_SAMPLES : 0;
    nt -= skip;
    double *row = vb_malloc(n * sizeof(double));
    double *buf = vb_malloc(2 * (np + nt + 1) * sizeof(double));
    if (!row || !buf) {
        free(row), free(buf);
        return cli_fail(1, "simulate: out of memory for --phase");
    }
    vb_system_t_row(&nls->sys, dof, row);
    double *px = buf, *pv = buf + np, *x = buf + 2 * np, *v = x + nt;
    for (size_t k = 0; k < np + nt; k++) {
        const double *y = k < np ? st->y + m * k : st->y_phase + m * (skip + k - np);
        double a = 0, b = 0;
        for (size_t i = 0; i < n; i++)
            a += row[i] * y[i], b += row[i] * y[n + i];
        if (k < np)
            px[k] = a, pv[k] = b;
        else
            x[k - np] = a, v[k - np] = b;
    }
    char label[32], title[160];
    snprintf(title, sizeof title, "%s: %s", nls->model->dofs[dof].name,
             vb_nl_steady_label(st, label, sizeof label));
    vb_phase_data d = {.dof = nls->model->dofs[dof].name,
                       .rotation = nls->model->dofs[dof].kind == VB_DOF_ROTATION,
                       .n = nt,
                       .x = x,
                       .v = v,
                       .n_points = np,
                       .px = px,
                       .pv = pv};
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int s = vb_plot_phase_figure(&d, title, &fig, &err);
    cli_plot_opts po = {.plot = file};
    s = cli_plot_built("simulate --phase", &po, s, fig, &err);
    free(row), free(buf);
    return s;
#else
    (void)file, (void)nls, (void)st, (void)dof;
    return cli_fail(2, "simulate: --phase needs vibra built with PLplot");
#endif
}

static int write_summary(const vb_nl_steady *st, const vb_nl_steady_opts *so,
                         const cli_nl_sim_common *c, int to_stdout)
{
    vb_nl_steady_info info = {
        .method = st->autonomous ? "rk45" : vb_nl_method_name(so->method),
        .opts = so,
        .newton = so->method == VB_NL_METHOD_NEWMARK && !st->autonomous ? &st->newton : NULL};
    FILE *f = to_stdout ? stdout : stderr;
    int s = strcmp(c->format, "json") == 0 ? vb_nl_steady_write_json(f, st, &info)
                                           : vb_nl_steady_write_table(f, st, &info);
    return s ? cli_write_failed("simulate", s) : 0;
}

static int steady_opts(const cli_nl_sim_common *c, const cli_nl_sim_args *a,
                       const vb_nl_system *nls, vb_nl_method m, vb_nl_steady_opts *so)
{
    *so = vb_nl_steady_opts_default();
    so->method = m;
    so->rtol = c->rtol, so->atol = c->atol;
    so->newmark.beta = c->beta, so->newmark.gamma = c->gamma;
    if (!isnan(a->newton_tol)) so->newmark.newton_tol = a->newton_tol;
    int s;
    if ((s = count_opt("newton-iter", a->newton_iter, 1, so->newmark.newton_iter,
                       &so->newmark.newton_iter)) >= 0)
        return s;
    if ((s = count_opt("settle-periods", a->settle_periods, 0, so->settle_periods,
                       &so->settle_periods)) >= 0)
        return s;
    if ((s = count_opt("record-periods", a->record_periods, 2, so->record_periods,
                       &so->record_periods)) >= 0)
        return s;
    so->lyapunov = a->lyapunov;
    so->samples_per_period = a->phase ? PHASE_SAMPLES : 0;
    if (m == VB_NL_METHOD_NEWMARK && !isnan(c->dt) && nls->omega > 0) {
        double N = ceil(VB_TWO_PI / nls->omega / c->dt * (1 - 1e-12));
        so->steps_per_period = N > 1e9 ? (size_t)1e9 : (size_t)N;
    }
    return -1;
}

static int steady(const char *path, const vb_nl_system *nls, const cli_nl_sim_common *c,
                  const cli_nl_sim_args *a, vb_nl_method m, long dof, const double *x0,
                  const double *v0)
{
    vb_nl_steady_opts so;
    int s = steady_opts(c, a, nls, m, &so);
    if (s >= 0) return s;
    if (a->poincare && nls->periodic && nls->omega == 0)
        return cli_fail(2,
                        "simulate: '%s': --poincare needs a harmonic or unbalance load (one "
                        "sample per forcing period); for an autonomous model --lyapunov and "
                        "--phase use the section v = 0 upward",
                        path);
    if (dof >= 0) { /* the section DOF of an autonomous model: a retained one */
        size_t i = 0;
        while (i < nls->n && nls->sys.dof[i] != (size_t)dof)
            i++;
        if (i == nls->n && nls->omega == 0)
            return cli_fail(2, "simulate: '%s': --dof %s has no mass: no section there", path,
                            a->dof);
        so.section_dof = i < nls->n ? i : 0;
    }
    vb_error err;
    vb_error_clear(&err);
    vb_nl_steady st;
    if ((s = vb_nl_steady_solve(nls, &so, x0, v0, &st, &err))) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    long d = dof;
    if (d < 0) d = (long)nls->sys.dof[0]; /* the first DOF with mass */
    if (a->poincare) s = write_poincare(a->poincare, nls, &st, dof);
    if (s == 0 && a->phase) s = write_phase(a->phase, nls, &st, d);
    if (s == 0) s = write_summary(&st, &so, c, isnan(c->duration) || c->write != NULL);
    vb_nl_steady_free(&st);
    return s;
}

/* ---- the command ---- */

static int check_args(const char *path, const cli_nl_sim_common *c, const cli_nl_sim_args *a,
                      int analysis)
{
    if (isnan(c->duration) && !analysis)
        return cli_fail(2, "simulate: give --duration T (s), or --poincare, --phase or "
                           "--lyapunov for the steady state");
    if (!isnan(a->newton_tol) && !(a->newton_tol > 0 && a->newton_tol < 1))
        return cli_fail(2, "simulate: --newton-tol must be in (0, 1), not %g", a->newton_tol);
    cli_plot_opts po = {.plot = a->phase};
    int s;
    if ((s = cli_plot_check("simulate --phase", &po)) >= 0) return s;
    if ((s = cli_plot_check("simulate", c->plot)) >= 0) return s;
    (void)path;
    return -1;
}

static int run_loaded(const char *path, const vb_nl_system *nls, const vb_loads *loads,
                      const cli_nl_sim_common *c, const cli_nl_sim_args *a, vb_nl_method m)
{
    size_t n = nls->n;
    double *x0 = vb_calloc(2 * n + 1, sizeof(double));
    if (!x0) return cli_fail(1, "simulate: out of memory");
    double *v0 = x0 + n;
    vb_error err;
    vb_error_clear(&err);
    int s = -1;
    if (vb_loads_initial_state(loads, &nls->sys, x0, v0, &err)) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    }
    long dof = -1;
    if (s < 0 && a->dof && (dof = cli_find_dof("simulate", path, nls->model, a->dof)) < 0) s = 2;
    if (s < 0 && !isnan(c->duration)) {
        vb_nl_sim_opts so = vb_nl_sim_opts_default();
        so.method = m, so.duration_s = c->duration;
        so.dt_s = isnan(c->dt) ? c->duration / 1000 : c->dt;
        so.rtol = c->rtol, so.atol = c->atol, so.steps_per_period = c->spp;
        so.newmark.beta = c->beta, so.newmark.gamma = c->gamma;
        if (!isnan(a->newton_tol)) so.newmark.newton_tol = a->newton_tol;
        if ((s = count_opt("newton-iter", a->newton_iter, 1, so.newmark.newton_iter,
                           &so.newmark.newton_iter)) < 0)
            s = history(path, nls, c, &so, x0, v0);
    }
    if (s <= 0 && (a->poincare || a->phase || a->lyapunov))
        s = steady(path, nls, c, a, m, dof, x0, v0);
    free(x0);
    return s < 0 ? 0 : s;
}

int cli_simulate_nonlinear(const char *path, const cli_nl_sim_common *c, const cli_nl_sim_args *a)
{
    if (!nonlinear_only(a)) {
        int nl = has_nonlinear_elements(path);
        if (nl == 0) return -1;
        if (nl > 1) return nl - 2;
    }
    vb_nl_method m = VB_NL_METHOD_RK45;
    int analysis = a->poincare || a->phase || a->lyapunov, s;
    if ((s = parse_method(path, c, &m)) >= 0) return s;
    if ((s = check_args(path, c, a, analysis)) >= 0) return s;
    vb_model *model = NULL;
    vb_loads loads;
    vb_nl_system *nls = NULL;
    if ((s = cli_load_nonlinear(path, &model, &loads, &nls))) return s;
    s = run_loaded(path, nls, &loads, c, a, m);
    vb_nl_system_free(nls);
    vb_loads_free(&loads);
    vb_model_free(model);
    return s;
}
