/*
 * cmd_report.c: `vibra report MODEL -o report.html`: one self-contained HTML
 * page with the model summary, the modes table and the mode-shape figure.
 */
#include <stdio.h>

#include "cli.h"
#include "commands.h"
#include "load.h"
#include "vibra/modal.h"

#ifdef VIBRA_HAVE_PLOT
#include "vibra/report.h"
#endif

static struct {
    const char *output;
    const char *title;
} opt;

static const cli_option options[] = {
    {"output", CLI_STRING, &opt.output, "FILE.html", NULL,
     "write the report to FILE.html (required; '-' for standard output)"},
    {"title", CLI_STRING, &opt.title, "TEXT", NULL, "page title (default: the model's name)"},
};

static const cli_alias aliases[] = {{'o', "output"}};

#ifdef VIBRA_HAVE_PLOT
static int build(vb_report *rep, const vb_model *model, const vb_system *sys, const vb_modes *modes,
                 vb_error *err)
{
    int s = vb_report_model(rep, model, sys, err);
    return s ? s : vb_report_modes(rep, model, modes, err);
}

static int write_report(const char *path, const vb_model *model, const vb_system *sys,
                        const vb_modes *modes)
{
    vb_error err;
    vb_error_clear(&err);
    vb_report *rep = NULL;
    const char *title = opt.title ? opt.title : model->name ? model->name : "vibra report";
    int s = vb_report_create(title, path, &rep, &err);
    if (!s) s = build(rep, model, sys, modes, &err);
    if (!s) s = vb_report_write(rep, opt.output, &err);
    vb_report_free(rep);
    return s ? cli_report(&err) : 0;
}
#endif

static int run(int argc, char **argv)
{
    opt.output = NULL;
    opt.title = NULL;
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_report, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "report: give one MODEL file (see 'vibra report --help')");
    if (!opt.output) return cli_fail(2, "report: give the output file with -o FILE.html");
#ifndef VIBRA_HAVE_PLOT
    return cli_fail(2, "report: vibra was built without PLplot, which the report needs");
#else
    vb_model *model = NULL;
    vb_system sys;
    vb_modes modes;
    if ((s = cli_load_modes(pos[0], &model, &sys, &modes))) return s;
    s = write_report(pos[0], model, &sys, &modes);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
    return s;
#endif
}

const cli_command cmd_report = {
    .name = "report",
    .run = run,
    .summary = "a self-contained HTML report: model summary, modes table, mode-shape figure",
    .usage = "MODEL -o FILE.html [--title TEXT]",
    .details = "One HTML file with everything inline (styles and SVG figures), viewable\n"
               "offline in any browser and printable. See docs/report.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
    .aliases = aliases,
    .n_aliases = sizeof aliases / sizeof aliases[0],
};
