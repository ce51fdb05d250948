/*
 * plotopt.c: --plot and --plot-data for the commands that draw (plotopt.h).
 */
#include <string.h>

#include "plotopt.h"

void cli_plot_reset(cli_plot_opts *o)
{
    o->plot = NULL;
    o->plot_data = NULL;
}

int cli_plot_wanted(const cli_plot_opts *o)
{
    return o->plot != NULL || o->plot_data != NULL;
}

#ifdef VIBRA_HAVE_PLOT

int cli_plot_check(const char *cmd, const cli_plot_opts *o)
{
    if (o->plot && !vb_plot_format_ok(o->plot))
        return cli_fail(2, "%s: --plot '%s': the file must end in .svg, .png or .pdf", cmd,
                        o->plot);
    return -1;
}

int cli_plot_figure(const cli_plot_opts *o, const vb_figure *fig)
{
    vb_error err;
    vb_error_clear(&err);
    if (o->plot && vb_plot_write(fig, o->plot, &err)) return cli_report(&err);
    if (o->plot_data && vb_plot_write_data(fig, o->plot_data, &err)) {
        if (!err.file[0]) vb_error_locate(&err, o->plot_data, 0, 0, NULL);
        return cli_report(&err);
    }
    return 0;
}

int cli_plot_built(const char *cmd, const cli_plot_opts *o, int status, vb_figure *fig,
                   const vb_error *err)
{
    int s = 0;
    if (status)
        s = err->file[0] ? cli_report(err)
                         : cli_fail(vb_status_exit_code(status), "%s: plot: %s", cmd, err->message);
    else
        s = cli_plot_figure(o, fig);
    vb_figure_free(fig);
    return s;
}

#else

int cli_plot_check(const char *cmd, const cli_plot_opts *o)
{
    if (cli_plot_wanted(o))
        return cli_fail(2, "%s: --plot and --plot-data need vibra built with PLplot", cmd);
    return -1;
}

int cli_plot_figure(const cli_plot_opts *o, const vb_figure *fig)
{
    (void)fig;
    return cli_plot_wanted(o) ? cli_fail(2, "--plot and --plot-data need vibra built with PLplot")
                              : 0;
}

int cli_plot_built(const char *cmd, const cli_plot_opts *o, int status, vb_figure *fig,
                   const vb_error *err)
{
    (void)status, (void)fig, (void)err;
    return cli_plot_check(cmd, o) >= 0 ? 2 : 0;
}

#endif
