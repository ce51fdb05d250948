/*
 * figure.c: --plot output shared by subcommands.
 */
#include "figure.h"

#include <stdio.h>

#include "cli.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot.h"
#endif

int cli_plots_available(const char *cmd)
{
#ifdef VIBRA_HAVE_PLOT
    (void)cmd;
    return 0;
#else
    return cli_fail(2, "%s: this vibra was built without PLplot: no plots", cmd);
#endif
}

int cli_save_figure(const char *cmd, int status, struct vb_figure *fig, const vb_error *err,
                    const char *path)
{
#ifdef VIBRA_HAVE_PLOT
    vb_error e = *err;
    if (!status) status = vb_plot_write(fig, path, &e);
    vb_figure_free(fig);
    if (!status) return 0;
    if (!e.file[0])
        return cli_fail(vb_status_exit_code(status), "%s: plot '%s': %s", cmd, path, e.message);
    return cli_report(&e);
#else
    (void)status, (void)fig, (void)err, (void)path;
    return cli_plots_available(cmd);
#endif
}
