/*
 * cmd_simulate.c: `vibra simulate MODEL --duration T`: time response to the
 * model file's loads and initial conditions, streamed to CSV or JSON.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "progress_line.h"
#include "cli.h"
#include "commands.h"
#include "load_args.h"
#include "vibra/response/transient.h"
#include "vibra/write/response_write.h"
#include "history_tee.h"
#include "plotopt.h"
#include "simulate_nonlinear.h"
#include "simulate_sparse_cli.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_response.h"
#include "vibra/base/alloc.h"
#endif

static struct {
    double duration, dt, beta, gamma, alpha, rtol, atol, spp;
    const char *method, *format, *write;
    cli_plot_opts plot;
    int spring_forces, reaction;
    int sparse, dense;  /* the large-model path (simulate_sparse_cli.c) */
    cli_nl_sim_args nl; /* the nonlinear options (simulate_nonlinear.h) */
} opt;

static const cli_option options[] = {
    {"duration", CLI_DOUBLE, &opt.duration, "T", NULL, "simulated time, s (required, > 0)"},
    {"dt", CLI_DOUBLE, &opt.dt, "H", NULL, "output interval and fixed step, s (default T/1000)"},
    {"method", CLI_CHOICE, &opt.method, NULL, "exact|newmark|hht|rk45|analytic",
     "integrator (default exact, rk45 on nonlinear models; analytic: closed form, one-DOF "
     "models)"},
    {"beta", CLI_DOUBLE, &opt.beta, "B", NULL,
     "Newmark beta (default 1/4; 1/6 linear acceleration)"},
    {"gamma", CLI_DOUBLE, &opt.gamma, "G", NULL, "Newmark gamma (default 1/2)"},
    {"alpha", CLI_DOUBLE, &opt.alpha, "A", NULL, "HHT alpha in [-1/3, 0] (default -0.05)"},
    {"rtol", CLI_DOUBLE, &opt.rtol, "R", NULL, "rk45 relative tolerance (default 1e-8)"},
    {"atol", CLI_DOUBLE, &opt.atol, "A", NULL, "rk45 absolute tolerance (default 1e-12)"},
    {"steps-per-period", CLI_DOUBLE, &opt.spp, "N", NULL,
     "accuracy rule: dt <= shortest period / N for newmark and hht, and per load period "
     "(default 10; 0 disables)"},
    {"spring-forces", CLI_FLAG, &opt.spring_forces, NULL, NULL, "add a force column per spring"},
    {"reaction", CLI_FLAG, &opt.reaction, NULL, NULL, "add the force on the ground"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
    {"write", CLI_STRING, &opt.write, "FILE", NULL, "write to FILE instead of standard output"},
    CLI_PLOT_OPTIONS(opt.plot), /* x, v, a over time, at most 20000 points per line */
    CLI_NL_SIM_OPTIONS(opt.nl),
    {"sparse", CLI_FLAG, &opt.sparse, NULL, NULL,
     "newmark or hht on sparse matrices, for large models (automatic above 2000 DOFs; "
     "see docs/simulate.md)"},
    {"dense", CLI_FLAG, &opt.dense, NULL, NULL, "use the dense path whatever the size"},
};

/* The large-model path, when --sparse or the model's size asks for it. */
static int sparse_hook(const char *path, int *handled)
{
    cli_simulate_sparse_args a = {.sparse = opt.sparse,
                                  .dense = opt.dense,
                                  .method = opt.method,
                                  .duration = opt.duration,
                                  .dt = opt.dt,
                                  .beta = opt.beta,
                                  .gamma = opt.gamma,
                                  .alpha = opt.alpha,
                                  .spp = opt.spp,
                                  .format = opt.format,
                                  .write = opt.write,
                                  .spring_forces = opt.spring_forces,
                                  .reaction = opt.reaction,
                                  .plot = cli_plot_wanted(&opt.plot)};
    return cli_simulate_sparse_run(path, &a, handled);
}


static void defaults(void)
{
    vb_transient_opts d = vb_transient_opts_default();
    memset(&opt, 0, sizeof opt);
    opt.duration = NAN, opt.dt = NAN;
    opt.beta = d.beta, opt.gamma = d.gamma, opt.alpha = d.alpha;
    opt.rtol = d.rtol, opt.atol = d.atol, opt.spp = d.steps_per_period;
    opt.method = NULL, opt.format = "csv"; /* method NULL: exact (rk45 on nonlinear models) */
    cli_nl_sim_reset(&opt.nl);
}

/* Models with nonlinear elements, and the nonlinear options, go to simulate_nonlinear.c. */
static int nonlinear_hook(const char *path)
{
    cli_nl_sim_common c = {.method = opt.method,
                           .duration = opt.duration,
                           .dt = opt.dt,
                           .beta = opt.beta,
                           .gamma = opt.gamma,
                           .rtol = opt.rtol,
                           .atol = opt.atol,
                           .spp = opt.spp,
                           .format = opt.format,
                           .write = opt.write,
                           .plot = &opt.plot,
                           .spring_forces = opt.spring_forces,
                           .reaction = opt.reaction};
    return cli_simulate_nonlinear(path, &c, &opt.nl);
}

static int build_opts(vb_transient_opts *o)
{
    *o = vb_transient_opts_default();
    if (isnan(opt.duration)) return cli_fail(2, "simulate: give --duration T (s)");
    vb_error err;
    vb_error_clear(&err);
    if (vb_transient_method_parse(opt.method, &o->method, &err)) return cli_report(&err);
    o->duration_s = opt.duration;
    o->dt_s = isnan(opt.dt) ? opt.duration / 1000 : opt.dt;
    o->beta = opt.beta, o->gamma = opt.gamma, o->alpha = opt.alpha;
    o->rtol = opt.rtol, o->atol = opt.atol, o->steps_per_period = opt.spp;
    return -1;
}

static int has_ground_motion(const vb_loads *l)
{
    for (size_t i = 0; i < l->n; i++)
        if (l->load[i].kind == VB_LOAD_GROUND) return 1;
    return 0;
}

static int simulate(const char *path, const vb_model *model, const vb_system *sys,
                    const vb_loads *loads, const vb_transient_opts *to)
{
    vb_history_opts ho = {.json = strcmp(opt.format, "json") == 0,
                          .spring_forces = opt.spring_forces,
                          .reaction = opt.reaction,
                          .method = opt.method,
                          .dt_s = to->duration_s / ceil(to->duration_s / to->dt_s * (1 - 1e-12)),
                          .relative = has_ground_motion(loads)};
    cli_tee T = {.stride = 1};
    size_t samples = (size_t)llround(to->duration_s / ho.dt_s) + 1;
    if (cli_plot_wanted(&opt.plot) && cli_tee_alloc(&T, samples, model->n_dofs)) {
        cli_tee_free(&T);
        return 1;
    }
    vb_outfile o;
    int s = cli_file_open(&o, opt.write);
    if (s) {
        cli_tee_free(&T);
        return s;
    }
    vb_error err;
    vb_error_clear(&err);
    s = vb_history_writer_init(&T.w, o.f, model, sys, &ho, &err);
    cli_progress pl; /* per 1 % of the steps, on stderr (progress_line.h) */
    cli_progress_begin(&pl, "simulate", 0, "steps");
    vb_transient_opts tp = *to;
    tp.progress = (vb_progress){cli_progress_cb, &pl};
    if (s == VB_OK) s = vb_transient_solve(sys, loads, &tp, cli_tee_sink, &T, &err);
    cli_progress_end(&pl);
    if (s == VB_OK) s = vb_history_writer_finish(&T.w);
    vb_history_writer_free(&T.w);
    if (s == VB_EIO && !err.message[0]) vb_error_set(&err, VB_EIO, "writing the output failed");
    if (s == VB_ENOCONV && !err.message[0])
        vb_error_set(&err, s, "the response is not finite at t = %g s (an unstable model?)",
                     T.w.diverged_t_s);
    if (s) {
        err.status = s;
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    }
    s = cli_file_close(&o, s);
    if (s == 0 && cli_plot_wanted(&opt.plot)) {
        char title[256];
        snprintf(title, sizeof title, "time response (%s)", opt.method);
        s = cli_tee_plot(&T, model, title, &opt.plot);
    }
    cli_tee_free(&T);
    return s;
}

static int run(int argc, char **argv)
{
    defaults();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_simulate, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1)
        return cli_fail(2, "simulate: give one MODEL file (see 'vibra simulate --help')");
    int handled = 0;
    if (!opt.sparse && (s = nonlinear_hook(pos[0])) >= 0) return s;
    if ((s = sparse_hook(pos[0], &handled)) || handled) return s;
    if (!opt.method) opt.method = "exact";
    vb_transient_opts to;
    if ((s = build_opts(&to)) >= 0) return s;
    if ((s = cli_plot_check("simulate", &opt.plot)) >= 0) return s;
    vb_model *model = NULL;
    vb_system sys;
    if ((s = cli_load_system(pos[0], &model, &sys))) return s;
    vb_loads loads;
    vb_loads_init(&loads);
    if ((s = cli_load_loads(pos[0], model, &loads)) == 0) {
        if (sys.loss_factor > 0)
            cli_warn("simulate: damping.loss_factor is a frequency-domain model and is ignored");
        s = simulate(pos[0], model, &sys, &loads, &to);
    }
    vb_loads_free(&loads);
    vb_system_free(&sys);
    vb_model_free(model);
    return s;
}

const cli_command cmd_simulate = {
    .name = "simulate",
    .run = run,
    .summary = "time response to the model's loads and initial conditions",
    .usage = "MODEL --duration T [--dt H] [--method exact|newmark|hht|rk45|analytic] "
             "[--format csv|json] [--spring-forces] [--reaction] [--write FILE] [--plot F] "
             "[--plot-data F.csv] [--poincare FILE] [--phase F] [--lyapunov] [--dof D] "
             "[--settle-periods P] [--record-periods Q] [--newton-tol TOL] [--newton-iter N] "
             "[--sparse | --dense]",
    .details = "Displacement, velocity and acceleration of every DOF (CSV columns\n"
               "t_s,<dof>_disp_m,<dof>_vel_m_s,<dof>_acc_m_s2; _rad, _rad_s, _rad_s2 for\n"
               "rotations), streamed as they are computed. exact: state-space\n"
               "exponential with first-order hold (exact for tabulated loads at their samples,\n"
               "and for harmonic and unbalance loads at any dt);\n"
               "newmark: beta/gamma settable; hht: alpha-damped; rk45: adaptive Dormand-Prince\n"
               "(as MATLAB ode45) with dense output; analytic: closed-form SDOF response. With\n"
               "ground_acceleration the motion is relative to the ground.\n"
               "Models with nonlinear elements: rk45 (default) or newmark with Newton\n"
               "iterations; --poincare, --phase and --lyapunov give the steady state of the\n"
               "forced response (docs/simulate-nonlinear.md).",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
