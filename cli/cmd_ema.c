/*
 * cmd_ema.c: `vibra ema FRFSET`: experimental modal analysis of a measured
 * FRF set (manifest YAML, UFF file or one CSV): natural frequencies,
 * damping, shapes, MPC/MPD, fit error, stabilisation diagram; table, JSON,
 * plot and report.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "plotopt.h"
#include "vibra/ident/ema.h"
#include "vibra/io/frfset_io.h"
#include "vibra/io/geometry_io.h"
#include "vibra/write/ema_write.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_ema.h"
#include "vibra/report/report_ema.h"
#endif

static struct {
    const char *method, *band, *order_min, *order_max, *order_step, *modes, *geometry, *format;
    const char *report, *response, *reference, *quantity, *figure, *frf;
    double prominence;
    int stabilisation, lsfd, no_residuals;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    {"method", CLI_CHOICE, &opt.method, NULL, "peak|circle|lsce|lscf",
     "identification method (default lscf; see docs/ema.md)"},
    {"band", CLI_STRING, &opt.band, "A:B", NULL, "fit the lines from A to B Hz (default all)"},
    {"order-min", CLI_STRING, &opt.order_min, "N", NULL, "lsce, lscf: lowest model order"},
    {"order-max", CLI_STRING, &opt.order_max, "N", NULL, "lsce, lscf: highest model order"},
    {"order-step", CLI_STRING, &opt.order_step, "N", NULL, "lsce, lscf: order step"},
    {"stabilisation", CLI_FLAG, &opt.stabilisation, NULL, NULL,
     "print the stabilisation diagram (table format) and plot it with --plot"},
    {"modes", CLI_STRING, &opt.modes, "N", NULL, "peak, circle: at most the N strongest peaks"},
    {"prominence", CLI_DOUBLE, &opt.prominence, "X", NULL,
     "peak, circle: a peak stands X times above its lower neighbouring valley of sum |H|^2"},
    {"lsfd", CLI_FLAG, &opt.lsfd, NULL, NULL,
     "peak, circle: refit residues, residuals and shapes by LSFD with the poles found"},
    {"no-residuals", CLI_FLAG, &opt.no_residuals, NULL, NULL,
     "LSFD without upper and lower residuals"},
    {"response", CLI_STRING, &opt.response, "DOF", NULL,
     "single-FRF CSV: its response DOF (\"12+Z\")"},
    {"reference", CLI_STRING, &opt.reference, "DOF", NULL, "single-FRF CSV: its reference DOF"},
    {"quantity", CLI_CHOICE, &opt.quantity, NULL, "receptance|mobility|accelerance",
     "what the FRFs are when the files do not say"},
    {"geometry", CLI_STRING, &opt.geometry, "G", NULL,
     "test geometry (YAML points/lines or UFF 15/2411 + 82) for the shape plot and report"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
    CLI_PLOT_OPTIONS(opt.plot),
    {"figure", CLI_CHOICE, &opt.figure, NULL, "shapes|mac|frf|stab",
     "what --plot draws (default: stab with --stabilisation, shapes with --geometry, else frf)"},
    {"frf", CLI_STRING, &opt.frf, "O/R", NULL,
     "the FRF --figure frf draws, 1-based response/reference (default 1/1)"},
    {"report", CLI_STRING, &opt.report, "F.html", NULL, "write an HTML report section to F.html"},
};

static int parse_size(const char *name, const char *text, size_t *v)
{
    if (!text) return 0;
    char *end;
    errno = 0;
    unsigned long long x = strtoull(text, &end, 10);
    if (end == text || *end || errno || x == 0 || text[0] == '-')
        return cli_fail(2, "ema: --%s: '%s' is not a whole number >= 1", name, text);
    *v = (size_t)x;
    return 0;
}

static int parse_band(const char *text, double *lo, double *hi)
{
    if (!text) return 0;
    char *end;
    *lo = strtod(text, &end);
    if (end == text || *end != ':') return cli_fail(2, "ema: --band: '%s' is not A:B (Hz)", text);
    const char *b = end + 1;
    *hi = strtod(b, &end);
    if (end == b || *end || !isfinite(*lo) || !isfinite(*hi) || *lo < 0 || *hi <= *lo)
        return cli_fail(2, "ema: --band: '%s' is not A:B with 0 <= A < B (Hz)", text);
    return 0;
}

static int build_opts(vb_ema_opts *o)
{
    *o = vb_ema_opts_default();
    vb_error err;
    vb_error_clear(&err);
    if (opt.method && vb_ema_method_parse(opt.method, &o->method, &err))
        return cli_fail(2, "ema: --method: %s", err.message);
    if (parse_band(opt.band, &o->band_lo_hz, &o->band_hi_hz) ||
        parse_size("order-min", opt.order_min, &o->order_min) ||
        parse_size("order-max", opt.order_max, &o->order_max) ||
        parse_size("order-step", opt.order_step, &o->order_step) ||
        parse_size("modes", opt.modes, &o->n_modes_max))
        return 2;
    if (!isnan(opt.prominence)) o->peak_prominence = opt.prominence;
    o->lsfd = opt.lsfd;
    o->residuals = !opt.no_residuals;
    if (o->order_min > o->order_max)
        return cli_fail(2, "ema: --order-min %zu is above --order-max %zu", o->order_min,
                        o->order_max);
    return 0;
}

static int read_set(const char *path, vb_frfset **set)
{
    vb_frfset_read_opts ro = vb_frfset_read_opts_default();
    ro.response = opt.response;
    ro.reference = opt.reference;
    if (opt.quantity) ro.kind = vb_frf_kind_from_text(opt.quantity);
    vb_frfset_read_info info;
    vb_error err;
    vb_error_clear(&err);
    if (vb_frfset_read(path, &ro, set, &info, &err)) return cli_report(&err);
    if (info.n_skipped)
        cli_warn("ema: '%s': %zu dataset 58 records that are not FRFs skipped (the first of "
                 "function type %d)",
                 path, info.n_skipped, info.skipped_type);
    return 0;
}

static int write_result(const vb_frfset *set, const vb_ema_result *r)
{
    int s;
    if (strcmp(opt.format, "json") == 0)
        s = vb_ema_write_json(stdout, set, r);
    else {
        s = vb_ema_write_table(stdout, set, r);
        if (!s && opt.stabilisation && r->stab.n_orders) s = vb_ema_write_stab(stdout, r);
    }
    return s ? cli_write_failed("ema", s) : 0;
}

#ifdef VIBRA_HAVE_PLOT
static int frf_choice(const vb_frfset *set, size_t *o, size_t *r)
{
    *o = *r = 0;
    if (!opt.frf) return 0;
    char *end;
    unsigned long a = strtoul(opt.frf, &end, 10), b = 1;
    if (*end == '/') b = strtoul(end + 1, &end, 10);
    if (*end || a < 1 || b < 1 || a > set->n_out || b > set->n_ref)
        return cli_fail(2, "ema: --frf: '%s' is not O/R with 1 <= O <= %zu, 1 <= R <= %zu", opt.frf,
                        set->n_out, set->n_ref);
    *o = a - 1;
    *r = b - 1;
    return 0;
}

static int plot(const vb_frfset *set, const vb_ema_result *r, const vb_geometry *g)
{
    if (!cli_plot_wanted(&opt.plot)) return 0;
    const char *what = opt.figure ? opt.figure : opt.stabilisation ? "stab" : g ? "shapes" : "frf";
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int st;
    if (strcmp(what, "stab") == 0)
        st = vb_plot_ema_stab_figure(set, r, &fig, &err);
    else if (strcmp(what, "mac") == 0)
        st = vb_plot_ema_mac_figure(r, &fig, &err);
    else if (strcmp(what, "shapes") == 0)
        st = vb_plot_ema_shapes_figure(set, r, g, NULL, &fig, &err);
    else {
        size_t o, rr;
        if ((st = frf_choice(set, &o, &rr))) return st;
        st = vb_plot_ema_frf_figure(set, r, o, rr, &fig, &err);
    }
    return cli_plot_built("ema", &opt.plot, st, fig, &err);
}

static int report(const char *path, const vb_frfset *set, const vb_ema_result *r,
                  const vb_geometry *g)
{
    if (!opt.report) return 0;
    vb_error err;
    vb_error_clear(&err);
    vb_report *rep = NULL;
    int s = vb_report_create("experimental modal analysis", path, &rep, &err);
    if (!s) s = vb_report_ema(rep, set, r, g, NULL, &err);
    if (!s) s = vb_report_write(rep, opt.report, &err);
    vb_report_free(rep);
    return s ? cli_report(&err) : 0;
}
#else
static int plot(const vb_frfset *set, const vb_ema_result *r, const vb_geometry *g)
{
    (void)set, (void)r, (void)g;
    return 0; /* cli_plot_check refused --plot already */
}
static int report(const char *path, const vb_frfset *set, const vb_ema_result *r,
                  const vb_geometry *g)
{
    (void)path, (void)set, (void)r, (void)g;
    return opt.report ? cli_fail(2, "ema: --report: vibra was built without PLplot") : 0;
}
#endif

static void reset(void)
{
    memset(&opt, 0, sizeof opt);
    opt.format = "table";
    opt.prominence = NAN;
    cli_plot_reset(&opt.plot);
}

static int run(int argc, char **argv)
{
    reset();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_ema, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "ema: give one FRF set (see 'vibra ema --help')");
    if ((s = cli_plot_check("ema", &opt.plot)) >= 0) return s;
    vb_ema_opts o;
    if ((s = build_opts(&o))) return s;
    vb_frfset *set = NULL;
    vb_geometry *g = NULL;
    vb_error err;
    vb_error_clear(&err);
    if ((s = read_set(pos[0], &set))) return s;
    if (opt.geometry && vb_geometry_read(opt.geometry, &g, &err)) s = cli_report(&err);
    vb_ema_result r;
    memset(&r, 0, sizeof r);
    if (!s && vb_ema_identify(set, &o, &r, &err)) s = cli_report(&err);
    if (!s) s = plot(set, &r, g);
    if (!s) s = report(pos[0], set, &r, g);
    if (!s) s = write_result(set, &r);
    vb_ema_result_free(&r);
    vb_geometry_free(g);
    vb_frfset_free(set);
    return s;
}

const cli_command cmd_ema = {
    .name = "ema",
    .run = run,
    .summary = "experimental modal analysis: modes, damping and shapes from measured FRFs",
    .usage =
        "FRFSET [--method peak|circle|lsce|lscf] [--band A:B] [--order-max N] [--order-min N]\n"
        "       [--stabilisation] [--geometry G] [--format table|json] [--plot F] [--report F]",
    .details = "FRFSET is a manifest (YAML: frfs: [{file, point, direction, reference}]), a UFF\n"
               "file of dataset 58 FRF records, or one CSV of 'vibra frf --no-refine' or 'vibra\n"
               "frf-estimate'. peak: peak picking of sum |H|^2 with half-power damping; circle:\n"
               "Kennedy-Pancu circle fit per mode; lsce, lscf: parametric poles over model orders\n"
               "with a stabilisation diagram and automatic selection, shapes by LSFD with upper\n"
               "and lower residuals. Tolerances, rules and JSON keys: docs/ema.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
