/*
 * plotopt.h: the --plot FILE and --plot-data FILE.csv options shared by every
 * command that draws its result (modes, and later frf, simulate, rspec, ...).
 *
 * Put CLI_PLOT_OPTIONS(var) in the command's option table, call
 * cli_plot_reset before parsing and cli_plot_check right after it (so a bad
 * extension exits 2 before any work), build a vb_figure (plain structs from
 * vibra/plot.h, no PLplot needed), and hand it to cli_plot_figure when
 * cli_plot_wanted. Without PLplot, cli_plot_check refuses --plot/--plot-data,
 * so a command needs no #ifdef unless it calls a vb_plot_* function itself.
 */
#ifndef VIBRA_CLI_PLOTOPT_H
#define VIBRA_CLI_PLOTOPT_H

#include "cli.h"
#include "vibra/plot/plot.h"

typedef struct cli_plot_opts {
    const char *plot;      /* figure file (.svg, .png, .pdf), NULL: none */
    const char *plot_data; /* CSV of the data drawn, NULL: none */
} cli_plot_opts;

/* clang-format off */
#define CLI_PLOT_OPTIONS(o)                                                                    \
    {"plot", CLI_STRING, &(o).plot, "FILE", NULL,                                              \
     "draw the result into FILE; the format comes from the extension (.svg, .png, .pdf)"},    \
    {"plot-data", CLI_STRING, &(o).plot_data, "FILE.csv", NULL,                                \
     "write exactly the data drawn as CSV (panel,series,label,x,y,z)"}
/* clang-format on */

void cli_plot_reset(cli_plot_opts *o);

/* 1 if a figure or its data was asked for. */
int cli_plot_wanted(const cli_plot_opts *o);

/* -1 if the options are usable, else the exit status after printing why
 * (2: unknown extension, or vibra built without PLplot). */
int cli_plot_check(const char *cmd, const cli_plot_opts *o);

/* Write fig to --plot and its data to --plot-data (those given). Returns 0 or
 * the exit status after printing the error. */
int cli_plot_figure(const cli_plot_opts *o, const vb_figure *fig);

/* For a figure made by a library builder (vb_plot_*_figure) that returned
 * status: report the builder's error (err), or draw fig like cli_plot_figure.
 * fig (may be NULL on failure) is freed either way. */
int cli_plot_built(const char *cmd, const cli_plot_opts *o, int status, vb_figure *fig,
                   const vb_error *err);

#endif
