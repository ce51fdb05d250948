/*
 * cmd_report.c: `vibra report MODEL -o report.html`: one self-contained HTML
 * page with the model summary, the modes table and the mode-shape figure; or,
 * for a signal file (anything not .yaml/.yml), the signal's levels, ISO zone
 * and diagnosis (cli/report_signal.c).
 */
#include <stdio.h>

#include "cli.h"
#include "commands.h"
#include "load.h"
#include "machine_args.h"
#include "report_signal.h"
#include "signal_cli.h"
#include "vibra/modal.h"

#ifdef VIBRA_HAVE_PLOT
#include "vibra/report.h"
#endif

static struct {
    const char *output;
    const char *title;
    const char *group, *foundation; /* signal reports: ISO 10816-3 zone */
} opt;

static const cli_option options[] = {
    {"output", CLI_STRING, &opt.output, "FILE.html", NULL,
     "write the report to FILE.html (required; '-' for standard output)"},
    {"title", CLI_STRING, &opt.title, "TEXT", NULL, "page title (default: the model's name)"},
    CLI_SIGNAL_INPUT_OPTIONS,
    CLI_MACHINE_OPTIONS,
    {"group", CLI_CHOICE, &opt.group, NULL, "1|2",
     "signal: ISO 10816-3 machine group for the zone of the overall velocity"},
    {"foundation", CLI_CHOICE, &opt.foundation, NULL, "rigid|flexible",
     "signal: foundation for the ISO zone (default rigid)"},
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
    opt.group = NULL;
    opt.foundation = "rigid";
    cli_signal_args_reset();
    cli_machine_args_reset();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_report, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "report: give one MODEL file (see 'vibra report --help')");
    if (!opt.output) return cli_fail(2, "report: give the output file with -o FILE.html");
    if (cli_is_signal_file(pos[0]))
        return cli_report_signal(pos[0], opt.output, opt.title, opt.group, opt.foundation);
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
    .usage = "MODEL|SIGNAL -o FILE.html [--title TEXT] [signal: --fs F --unit g --rpm R "
             "--bearing-geometry ... --group 1|2]",
    .details = "A SIGNAL (CSV, WAV, .mat, UFF) gets the sections Signal (levels, ISO zone)\n"
               "and Diagnosis (findings, lines, spectrum and envelope figure) of 'vibra analyze'.\n"
               "One HTML file with everything inline (styles and SVG figures), viewable\n"
               "offline in any browser and printable. See docs/report.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
    .aliases = aliases,
    .n_aliases = sizeof aliases / sizeof aliases[0],
};
