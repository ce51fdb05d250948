/*
 * cmd_report.c: `vibra report MODEL -o report.html`: one self-contained HTML
 * page with the model summary, the modes table and the mode-shape figure, the
 * frequency response, and the time response when the model defines loads; or,
 * for a signal file (anything not .yaml/.yml), the signal's levels, ISO zone
 * and diagnosis (cli/report_signal.c). With --spectrum, models also get the
 * response-spectrum section (vb_report_rsa). A measurement store (a file
 * that starts with SQLite's header) gets the fleet report
 * (vb_report_fleet), opened read-only, for every machine or --machine M.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "machine_report.h"
#include "vibra/io/yaml_kind.h"
#include "commands.h"
#include "load_args.h"
#include "machine_args.h"
#include "signal_report_cmd.h"
#include "signal_cli.h"
#include "vibra/modal/modal.h"
#include "vibra/spectra/rsa.h"
#include "vibra/io/spectrum_read.h"
#include "vibra/write/spectra_write.h"

#ifdef VIBRA_HAVE_PLOT
#include "vibra/report/report.h"
#include "vibra/report/report_response.h"
#include "vibra/report/report_rsa.h"
#include "vibra/report/report_torsion.h"
#include "vibra/report/report_estimate.h"
#include "vibra/report/report_rotor.h"
#include "vibra/report/report_fleet.h"
#endif
#include "record_args.h"
#include "vibra/io/rotor_io.h"

static struct {
    const char *output;
    const char *title;
    const char *group, *foundation; /* signal reports: ISO 10816-3 zone */
    const char *spectrum, *combine; /* models: response-spectrum section */
    double damping;                 /* NaN: not given (0.05) */
    const char *operating;          /* rotors: operating range MIN:MAX rpm */
    const char *machine;            /* stores: one machine's page */
} opt;

#ifdef VIBRA_HAVE_PLOT
/* The design spectrum of --spectrum, read in run(). */
static vb_design_spectrum spectrum;
#endif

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
    {"spectrum", CLI_STRING, &opt.spectrum, "FILE", NULL,
     "model: add a response-spectrum section for this design spectrum (CSV with period_s, "
     "psa_m_s2; vibra rspec output works)"},
    {"damping", CLI_DOUBLE, &opt.damping, "Z", NULL,
     "model: damping ratio of the spectrum rows and of CQC (default 0.05)"},
    {"combine", CLI_CHOICE, &opt.combine, NULL, "srss|cqc|abs",
     "model: modal combination of the response-spectrum section (default cqc)"},
    {"operating", CLI_STRING, &opt.operating, "MIN:MAX", NULL,
     "rotor: operating speed range, rpm (--rpm: the operating speed)"},
    {"machine", CLI_STRING, &opt.machine, "M", NULL,
     "store: the page of machine M only (default: every machine of the store)"},
};

static const cli_alias aliases[] = {{'o', "output"}};

#ifdef VIBRA_HAVE_PLOT
/* The response-spectrum section of --spectrum; its errors name the spectrum file. */
static int build_rsa(vb_report *rep, const vb_model *model, const vb_system *sys,
                     const vb_modes *modes, vb_error *err)
{
    vb_rsa_opts o = vb_rsa_opts_default();
    if (opt.combine) vb_rsa_combine_parse(opt.combine, &o.combine, NULL);
    if (!isnan(opt.damping)) o.zeta = opt.damping;
    int s = vb_report_rsa(rep, model, sys, modes, &spectrum, opt.spectrum, &o, err);
    if (s && !err->file[0]) vb_error_locate(err, opt.spectrum, 0, 0, NULL);
    return s;
}

/* Model and modes; then the frequency response, the time response when the
 * model file defines loads or initial conditions, and the response spectrum
 * when --spectrum is given. */
static int build(vb_report *rep, const vb_model *model, const vb_system *sys, const vb_modes *modes,
                 const vb_loads *loads, vb_error *err)
{
    int s = vb_report_model(rep, model, sys, err);
    if (!s) s = vb_report_modes(rep, model, modes, err);
    if (!s && vb_report_torsion_applies(model)) s = vb_report_torsion(rep, model, modes, err);
    if (!s) s = vb_report_estimate(rep, model, err); /* beam models only */
    if (!s) s = vb_report_frf(rep, model, sys, loads, err);
    if (!s) s = vb_report_response(rep, model, sys, loads, err);
    return s || !opt.spectrum ? s : build_rsa(rep, model, sys, modes, err);
}

static int write_report(const char *path, const vb_model *model, const vb_system *sys,
                        const vb_modes *modes, const vb_loads *loads)
{
    vb_error err;
    vb_error_clear(&err);
    vb_report *rep = NULL;
    const char *title = opt.title ? opt.title : model->name ? model->name : "vibra report";
    int s = vb_report_create(title, path, &rep, &err);
    if (!s) s = build(rep, model, sys, modes, loads, &err);
    if (!s) s = vb_report_write(rep, opt.output, &err);
    vb_report_free(rep);
    return s ? cli_report(&err) : 0;
}

static int run_model(const char *path)
{
    int s;
    vb_model *model = NULL;
    vb_system sys;
    vb_modes modes;
    if ((s = cli_load_modes(path, &model, &sys, &modes))) return s;
    vb_loads loads;
    vb_loads_init(&loads);
    s = cli_load_loads(path, model, &loads);
    if (!s) s = write_report(path, model, &sys, &modes, &loads);
    vb_loads_free(&loads);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
    return s;
}
#endif

/* The rotordynamic audit of a rotor file (vibra/report/report_rotor.h). */
static int rotor_report(const char *path)
{
    if (cli_mach.gear || cli_mach.bearing || cli_mach.geometry || cli_mach.env_band ||
        cli_mach.nfft)
        return cli_fail(2, "report: a rotor file takes --rpm and --operating, not the signal "
                           "options");
#ifndef VIBRA_HAVE_PLOT
    (void)path;
    return cli_fail(2, "report: vibra was built without PLplot, which the report needs");
#else
    vb_report_rotor_opts o = vb_report_rotor_opts_default();
    vb_diagnose_opts d;
    if (cli_machine_opts("report", &d)) return 2;
    if (cli_mach.rpm) o.rpm = 60 * d.shaft_hz;
    if (opt.operating) {
        double v[3];
        size_t n = 0;
        if (cli_parse_range("report", "operating", opt.operating, v, &n)) return 2;
        if (n != 2 || !(v[0] > 0 && v[1] >= v[0]))
            return cli_fail(2, "report: --operating '%s': want MIN:MAX rpm with 0 < MIN <= MAX",
                            opt.operating);
        o.op_min_rpm = v[0], o.op_max_rpm = v[1];
    }
    vb_rotor_model *model = NULL;
    vb_error err;
    vb_error_clear(&err);
    if (vb_rotor_read_yaml(path, &model, &err)) return cli_report(&err);
    if (!opt.operating && model->has_operating) /* the file's operating_rpm */
        o.op_min_rpm = model->operating_rpm[0], o.op_max_rpm = model->operating_rpm[1];
    vb_report *rep = NULL;
    const char *title = opt.title          ? opt.title
                        : model->name      ? model->name
                                           : "rotordynamic audit";
    int s = vb_report_create(title, path, &rep, &err);
    if (!s) s = vb_report_rotor(rep, &model->rotor, &o, &err);
    if (!s) s = vb_report_write(rep, opt.output, &err);
    vb_report_free(rep);
    vb_rotor_model_free(model);
    if (s && !err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
    return s ? cli_report(&err) : 0;
#endif
}

/* Engine and field-balancing files get their own sections; -1 for any other file. */
static int machine_file(const char *path, int rsa_opts)
{
    if (strcmp(path, "-") == 0) return -1; /* a stream is read once: the model reader's */
    vb_yaml_kind kind;
    vb_error err;
    vb_error_clear(&err);
    int s = vb_yaml_file_kind(path, &kind, &err);
    if (s == VB_ENOMEM) return cli_report(&err);
    if (s) return -1; /* a file that cannot be read or parsed: the model reader says why */
    if (kind == VB_YAML_MODEL) return -1;
    if (opt.operating && kind != VB_YAML_ROTOR)
        return cli_fail(2, "report: --operating needs a rotor file, not the %s file '%s'",
                        vb_yaml_kind_name(kind), path);
    if (rsa_opts)
        return cli_fail(2, "report: --spectrum, --damping and --combine need a MODEL file, not "
                           "the %s file '%s'",
                        vb_yaml_kind_name(kind), path);
    if (kind == VB_YAML_ENGINE || kind == VB_YAML_LOCOMOTIVE) {
        vb_diagnose_opts d; /* --rpm: the engine's speed */
        if (cli_machine_opts("report", &d)) return 2;
        return cli_engine_report(path, opt.output, opt.title, cli_mach.rpm ? 60 * d.shaft_hz : NAN);
    }
    if (kind == VB_YAML_BALANCE_RUNS) return cli_balance_field_report(path, opt.output);
    if (kind == VB_YAML_ROTOR) return rotor_report(path);
    return cli_fail(2, "report: '%s' is a %s file, which has no report yet (see 'vibra %s')", path,
                    vb_yaml_kind_name(kind), "balance masses");
}

/* 1 when the file starts with SQLite's 16-byte header (a measurement store,
 * or another SQLite database, which the store's open refuses by name). */
static int is_sqlite(const char *path)
{
    if (strcmp(path, "-") == 0) return 0;
    FILE *f = fopen(path, "rb");
    if (!f) return 0; /* the readers below say why */
    char h[16];
    size_t got = fread(h, 1, sizeof h, f);
    fclose(f);
    return got == sizeof h && memcmp(h, "SQLite format 3", 16) == 0;
}

/* The fleet report of a store (vibra/report/report_fleet.h). */
static int fleet_report(const char *path, int other_opts)
{
    if (other_opts)
        return cli_fail(2, "report: a store '%s' takes --machine and --title, not the model, "
                           "signal or rotor options", path);
#ifndef VIBRA_HAVE_PLOT
    return cli_fail(2, "report: vibra was built without PLplot, which the report needs");
#else
    vb_error err;
    vb_error_clear(&err);
    vb_store *s = NULL;
    if (vb_store_open(path, VB_STORE_READ_ONLY, &s, &err)) return cli_report(&err);
    char title[160];
    if (opt.title) snprintf(title, sizeof title, "%s", opt.title);
    else if (opt.machine) snprintf(title, sizeof title, "Machine %s", opt.machine);
    else snprintf(title, sizeof title, "Fleet report");
    vb_report *rep = NULL;
    int st = vb_report_create(title, path, &rep, &err);
    if (!st) st = vb_report_fleet(rep, s, opt.machine, &err);
    if (!st) st = vb_report_write(rep, opt.output, &err);
    vb_report_free(rep);
    vb_store_close(s);
    return st ? cli_report(&err) : 0;
#endif
}

static int run(int argc, char **argv)
{
    opt.output = NULL;
    opt.title = NULL;
    opt.group = NULL;
    opt.foundation = "rigid";
    opt.spectrum = opt.combine = NULL;
    opt.damping = NAN;
    opt.operating = NULL;
    opt.machine = NULL;
    cli_signal_args_reset();
    cli_machine_args_reset();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_report, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "report: give one MODEL file (see 'vibra report --help')");
    if (!opt.output) return cli_fail(2, "report: give the output file with -o FILE.html");
    int rsa_opts = opt.spectrum || opt.combine || !isnan(opt.damping);
    if (is_sqlite(pos[0]))
        return fleet_report(pos[0], rsa_opts || opt.operating || opt.group ||
                                        cli_mach.rpm || cli_mach.gear || cli_mach.bearing ||
                                        cli_mach.geometry || cli_mach.env_band || cli_mach.nfft);
    if (opt.machine)
        return cli_fail(2, "report: --machine needs a measurement store (vibra store init), not "
                           "'%s'", pos[0]);
    if (cli_is_signal_file(pos[0])) {
        if (rsa_opts)
            return cli_fail(2,
                            "report: --spectrum, --damping and --combine need a MODEL file, "
                            "not the signal '%s'",
                            pos[0]);
        return cli_report_signal(pos[0], opt.output, opt.title, opt.group, opt.foundation);
    }
    if ((s = machine_file(pos[0], rsa_opts)) >= 0) return s;
    if (opt.operating) return cli_fail(2, "report: --operating needs a rotor file");
    if (rsa_opts && !opt.spectrum)
        return cli_fail(2, "report: --damping and --combine need --spectrum FILE");
    if (!isnan(opt.damping) && !(opt.damping >= 0 && opt.damping < 1))
        return cli_fail(2, "report: --damping must be in [0, 1)");
#ifndef VIBRA_HAVE_PLOT
    return cli_fail(2, "report: vibra was built without PLplot, which the report needs");
#else
    double *t = NULL, *a = NULL;
    if (opt.spectrum) {
        vb_error err;
        vb_error_clear(&err);
        if (vb_design_spectrum_read(opt.spectrum, isnan(opt.damping) ? 0.05 : opt.damping, &t, &a,
                                    &spectrum.n, &err))
            return cli_report(&err);
        spectrum.period_s = t, spectrum.psa_m_s2 = a;
    }
    s = run_model(pos[0]);
    free(t);
    free(a);
    return s;
#endif
}

const cli_command cmd_report = {
    .name = "report",
    .run = run,
    .summary = "a self-contained HTML report: model, modes, frequency and time response; "
               "or a signal's levels and diagnosis",
    .usage = "MODEL|SIGNAL|STORE -o FILE.html [--title TEXT] [model: --spectrum FILE --damping Z "
             "--combine srss|cqc|abs] [signal: --fs F --unit g --rpm R "
             "--bearing-geometry ... --group 1|2] [store: --machine M]",
    .details = "A MODEL with --spectrum also gets the section Response-spectrum analysis\n"
               "(per-mode table, combined peaks, base shear, the spectrum with the modal\n"
               "periods marked), as 'vibra rsa' computes it.\n"
               "A SIGNAL (CSV, WAV, .mat, UFF) gets the sections Signal (levels, ISO zone)\n"
               "and Diagnosis (findings, lines, spectrum and envelope figure) of 'vibra analyze'.\n"
               "A STORE (vibra store init) gets the fleet report: the state of every point\n"
               "(ISO zone, alarms), the alarms with projections, and per machine the trends,\n"
               "the latest spectrum beside the baseline and the findings (--machine M: one).\n"
               "One HTML file with everything inline (styles and SVG figures), viewable\n"
               "offline in any browser and printable. See docs/report.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
    .aliases = aliases,
    .n_aliases = sizeof aliases / sizeof aliases[0],
};
