/*
 * cmd_sweep.c: `vibra sweep MODEL --param omega|amplitude|static_load --range
 * A:B --points N`: brute-force bifurcation diagram of a nonlinear model by
 * time integration (vibra/nonlinear/sweep.h), as CSV or JSON, --plot the
 * diagram.
 */
#include <math.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "load_args.h"
#include "plotopt.h"
#include "progress_line.h"
#include "record_args.h"
#include "vibra/nonlinear/sweep.h"
#include "vibra/write/sweep_write.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_sweep.h"
#endif

/* NaN marks a number that was not given (the parser only stores finite numbers). */
static struct {
    const char *param, *range, *direction, *start, *dof, *format;
    double points, settle, record, samples, threads, rtol;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    {"param", CLI_CHOICE, &opt.param, NULL, "omega|amplitude|static_load",
     "the parameter swept: forcing frequency (rad/s), harmonic load amplitude, or mean load on "
     "--dof (default omega)"},
    {"range", CLI_STRING, &opt.range, "A:B", NULL, "parameter range, A < B (required)"},
    {"points", CLI_DOUBLE, &opt.points, "N", NULL, "parameter values, evenly spaced, >= 2"},
    {"direction", CLI_CHOICE, &opt.direction, NULL, "up|down|both",
     "sweep order; both overlays the up and down sweeps (default up)"},
    {"start", CLI_CHOICE, &opt.start, NULL, "continue|fixed",
     "each value from the previous one's final state (continue, default: shows jumps and "
     "hysteresis) or from the model's initial state (fixed: values in parallel)"},
    {"settle-periods", CLI_DOUBLE, &opt.settle, "P", NULL,
     "forcing periods integrated before recording"},
    {"record-periods", CLI_DOUBLE, &opt.record, "Q", NULL,
     "forcing periods recorded: Q Poincare points per value, >= 1"},
    {"samples-per-period", CLI_DOUBLE, &opt.samples, "N", NULL,
     "dense-output samples per period for the maximum, >= 8"},
    {"dof", CLI_STRING, &opt.dof, "DOF", NULL,
     "write only this DOF; with --param static_load the DOF loaded (default: the harmonic "
     "load's)"},
    {"threads", CLI_DOUBLE, &opt.threads, "N", NULL, "threads (default: OpenMP's maximum)"},
    {"rtol", CLI_DOUBLE, &opt.rtol, "R", NULL, "relative tolerance of the integrator"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
    CLI_PLOT_OPTIONS(opt.plot),
};

static int given(double v)
{
    return !isnan(v);
}

/* A whole number in [lo, hi] into *out unless not given; 0 or exit status 2. */
static int count(const char *name, double v, double lo, double hi, size_t *out)
{
    if (!given(v)) return 0;
    if (!(v >= lo && v <= hi && v == floor(v)))
        return cli_fail(2, "sweep: --%s must be a whole number in %g..%g, not %g", name, lo, hi, v);
    *out = (size_t)v;
    return 0;
}

static int options_to(vb_sweep_opts *o)
{
    *o = vb_sweep_opts_default();
    if (!opt.range) return cli_fail(2, "sweep: give --range A:B (see 'vibra sweep --help')");
    double v[3];
    size_t k = 0;
    if (cli_parse_range("sweep", "range", opt.range, v, &k)) return 2;
    if (k != 2) return cli_fail(2, "sweep: --range must be A:B, not '%s'", opt.range);
    o->from = v[0], o->to = v[1];
    if (opt.param && vb_sweep_param_parse(opt.param, &o->param))
        return cli_fail(2, "sweep: unknown --param '%s'", opt.param);
    if (opt.direction && vb_sweep_direction_parse(opt.direction, &o->direction))
        return cli_fail(2, "sweep: unknown --direction '%s'", opt.direction);
    if (opt.start && vb_sweep_start_parse(opt.start, &o->start))
        return cli_fail(2, "sweep: unknown --start '%s'", opt.start);
    size_t th = 0;
    if (count("points", opt.points, 2, 1e7, &o->n_points) ||
        count("settle-periods", opt.settle, 0, 1e9, &o->settle_periods) ||
        count("record-periods", opt.record, 1, 1e6, &o->record_periods) ||
        count("samples-per-period", opt.samples, 8, 1e5, &o->samples_per_period) ||
        count("threads", opt.threads, 1, 1024, &th))
        return 2;
    o->n_threads = (int)th;
    if (given(opt.rtol)) {
        if (!(opt.rtol > 0 && opt.rtol < 1))
            return cli_fail(2, "sweep: --rtol must be in (0, 1), not %g", opt.rtol);
        o->flow.rtol = opt.rtol;
    }
    return 0;
}

/* --dof as a retained DOF index into *out (-1 when not given); 0 or exit status 2. */
static int find_dof(const char *path, const vb_model *model, const vb_nl_system *nls, long *out)
{
    *out = -1;
    if (!opt.dof) return 0;
    long d = cli_find_dof("sweep", path, model, opt.dof);
    if (d < 0) return 2;
    for (size_t i = 0; i < nls->n; i++)
        if (nls->sys.dof[i] == (size_t)d) {
            *out = (long)i;
            return 0;
        }
    return cli_fail(2, "sweep: '%s': DOF '%s' has no mass (sweeps record DOFs with mass)", path,
                    opt.dof);
}

static int plot_sweep(const vb_nl_system *nls, const vb_sweep *s, long dof)
{
#ifdef VIBRA_HAVE_PLOT
    if (!cli_plot_wanted(&opt.plot)) return 0;
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int st = vb_plot_sweep_figure(nls, s, dof, &fig, &err);
    return cli_plot_built("sweep", &opt.plot, st, fig, &err);
#else
    (void)nls, (void)s, (void)dof;
    return 0; /* cli_plot_check refused --plot already */
#endif
}

static int sweep(const char *path, const vb_model *model, const vb_nl_system *nls, vb_sweep_opts *o)
{
    long dof;
    int s = find_dof(path, model, nls, &dof);
    if (s) return s;
    if (o->param == VB_SWEEP_STATIC_LOAD) o->dof = dof;
    vb_error err;
    vb_error_clear(&err);
    vb_sweep res;
    cli_progress pl; /* runs done, on stderr (progress_line.h) */
    cli_progress_begin(&pl, "sweep", 0, "runs");
    o->progress = (vb_progress){cli_progress_cb, &pl};
    s = vb_sweep_solve(nls, o, &res, &err);
    cli_progress_end(&pl);
    if (s) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    vb_sweep_write_opts wo = vb_sweep_write_opts_default();
    wo.dof = dof;
    if (!(s = plot_sweep(nls, &res, dof))) {
        s = strcmp(opt.format, "json") == 0 ? vb_sweep_write_json(stdout, nls, &res, &wo)
                                            : vb_sweep_write_csv(stdout, nls, &res, &wo);
        if (s) s = cli_write_failed("sweep", s);
    }
    vb_sweep_free(&res);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.format = "csv";
    opt.points = opt.settle = opt.record = opt.samples = opt.threads = opt.rtol = NAN;
    cli_plot_reset(&opt.plot);
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_sweep, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "sweep: give one MODEL file (see 'vibra sweep --help')");
    if ((s = cli_plot_check("sweep", &opt.plot)) >= 0) return s;
    vb_sweep_opts o;
    if ((s = options_to(&o))) return s;
    vb_model *model = NULL;
    vb_loads loads;
    vb_nl_system *nls = NULL;
    if ((s = cli_load_nonlinear(pos[0], &model, &loads, &nls))) return s;
    s = sweep(pos[0], model, nls, &o);
    vb_nl_system_free(nls);
    vb_loads_free(&loads);
    vb_model_free(model);
    return s;
}

const cli_command cmd_sweep = {
    .name = "sweep",
    .run = run,
    .summary = "bifurcation diagram of a nonlinear model by time integration (parameter sweep)",
    .usage = "MODEL --range A:B [--param omega|amplitude|static_load] [--points N]\n"
             "       [--direction up|down|both] [--start continue|fixed] [--settle-periods P]\n"
             "       [--record-periods Q] [--samples-per-period N] [--dof DOF] [--threads N]\n"
             "       [--rtol R] [--format csv|json] [--plot FILE] [--plot-data FILE.csv]",
    .details = "At each parameter value the model is integrated (adaptive Dormand-Prince 5(4))\n"
               "over P + Q forcing periods T = 2 pi/omega; after P periods the state is sampled\n"
               "once per period (stroboscopic Poincare points at omega t = 0 mod 2 pi) and the\n"
               "largest |x| over the Q periods is found between dense-output samples (cubic\n"
               "Hermite maximum). With --start continue each value starts from the previous\n"
               "value's final state, so jumps and hysteresis show; --direction both runs the up\n"
               "and down sweeps on two threads. --param omega is in rad/s; amplitude scales the\n"
               "harmonic load to the value; static_load sets the mean load on --dof.\n"
               "CSV: param,<dof>_poincare,<dof>_max,...,direction, one row per Poincare point.\n"
               "Defaults and theory: docs/sweep.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
