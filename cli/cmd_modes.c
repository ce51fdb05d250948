/*
 * cmd_modes.c: `vibra modes MODEL`: natural frequencies and mode shapes.
 */
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "load_args.h"
#include "modes_sparse_cli.h"
#include "plotopt.h"
#include "vibra/modal/modal.h"
#include "vibra/write/modal_write.h"

static struct {
    const char *format;
    int damped;
    cli_plot_opts plot;
    cli_modes_sparse_args large; /* --modes, --band, --sparse, --dense, --max-iter */
} opt;

static const cli_option options[] = {
    {"format", CLI_CHOICE, &opt.format, NULL, "table|csv|json",
     "output format (default table; csv and json carry 17 significant digits)"},
    {"damped", CLI_FLAG, &opt.damped, NULL, NULL,
     "add damped natural frequency and damping ratio per mode (automatic when the model "
     "has damping)"},
    CLI_PLOT_OPTIONS(opt.plot),
    {"modes", CLI_STRING, &opt.large.modes, "N",
     NULL, "only the lowest N modes (sparse path: shift-invert Lanczos; default 10 there)"},
    {"band", CLI_STRING, &opt.large.band, "A:B", NULL,
     "the modes with natural frequencies in [A, B] Hz (sparse path, complete by Sturm counts)"},
    {"sparse", CLI_FLAG, &opt.large.sparse, NULL, NULL,
     "use the sparse path (automatic above 2000 DOFs; see docs/modes.md)"},
    {"dense", CLI_FLAG, &opt.large.dense, NULL, NULL, "use the dense path whatever the size"},
    {"max-iter", CLI_STRING, &opt.large.max_iter, "N", NULL,
     "sparse path: at most N Lanczos restarts (default 1000)"},
    {"ncv", CLI_STRING, &opt.large.ncv, "N", NULL,
     "sparse path: N Lanczos vectors (default max(3 x modes, 20))"},
};

static int write_modes(const vb_model *model, const vb_modes *modes)
{
    if (strcmp(opt.format, "json") == 0) return vb_modes_write_json(stdout, model, modes);
    if (strcmp(opt.format, "csv") == 0) return vb_modes_write_csv(stdout, model, modes);
    return vb_modes_write_table(stdout, model, modes);
}

/* The mode-shape figure for --plot / --plot-data; 0 or an exit status. */
static int plot_modes(const vb_model *model, const vb_modes *modes)
{
#ifdef VIBRA_HAVE_PLOT
    if (!cli_plot_wanted(&opt.plot)) return 0;
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    if (vb_plot_modes_figure(model, modes, NULL, &fig, &err)) return cli_report(&err);
    int s = cli_plot_figure(&opt.plot, fig);
    vb_figure_free(fig);
    return s;
#else
    (void)model;
    (void)modes;
    return 0; /* cli_plot_check refused --plot already */
#endif
}

static int run(int argc, char **argv)
{
    opt.format = "table";
    opt.damped = 0;
    cli_plot_reset(&opt.plot);
    memset(&opt.large, 0, sizeof opt.large);
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_modes, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "modes: give one MODEL file (see 'vibra modes --help')");
    if ((s = cli_plot_check("modes", &opt.plot)) >= 0) return s;
    int handled = 0;
    opt.large.damped = opt.damped;
    opt.large.plot = cli_plot_wanted(&opt.plot);
    opt.large.format = opt.format;
    if ((s = cli_modes_sparse_run(pos[0], &opt.large, &handled)) || handled) return s;
    vb_model *model = NULL;
    vb_system sys;
    vb_modes modes;
    if ((s = cli_load_modes(pos[0], &model, &sys, &modes))) return s;
    if (opt.damped && !modes.damped)
        cli_warn("modes: '%s' has no damping; damped modes equal the undamped ones", pos[0]);
    if (!(s = plot_modes(model, &modes)) && (s = write_modes(model, &modes)))
        s = cli_write_failed("modes", s);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
    return s;
}

const cli_command cmd_modes = {
    .name = "modes",
    .run = run,
    .summary = "natural frequencies, mode shapes, damping and participation of a model",
    .usage = "MODEL [--format table|csv|json] [--damped] [--plot FILE] [--plot-data FILE.csv]\n"
             "       [--modes N | --band A:B] [--sparse | --dense] [--max-iter N] [--ncv N]",
    .details = "Undamped modes from K phi = w^2 M phi (LAPACK), ascending and mass-normalised;\n"
               "rigid-body and unstable (negative-stiffness) modes are labelled. With damping\n"
               "in the model, the damped natural frequency and damping ratio of each mode come\n"
               "from the state-space eigenproblem, so non-proportional damping works.\n"
               "Participation and effective mass are for ground motion along every\n"
               "translational DOF.\n"
               "--plot draws the mode shapes (each mode scaled to a largest amplitude of 1,\n"
               "DOFs upward from the ground like floors); see docs/plots.md.\n"
               "Large models (more than 2000 DOFs, or --sparse): the lowest N modes (--modes,\n"
               "default 10) or those in a band (--band) by shift-invert Lanczos (ARPACK) on\n"
               "sparse factors (CHOLMOD), each with its residual; see docs/modes.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
