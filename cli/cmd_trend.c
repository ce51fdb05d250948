/*
 * cmd_trend.c: `vibra trend DB --machine M [--point P] [--quantity Q]
 * [--since DATE] [--format csv|json] [--plot FILE]`: the history of a stored
 * quantity per point with the alarm state of every measurement, the limits
 * and the projection to danger (docs/trend.md). The store is opened
 * read-only, so a trend can be read while another process adds to it.
 */
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "plotopt.h"
#include "vibra/store/store.h"
#include "vibra/store/trend.h"
#include "vibra/write/trend_write.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_trend.h"
#endif

static struct {
    const char *machine, *point, *quantity, *since, *format;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    {"machine", CLI_STRING, &opt.machine, "M", NULL, "the machine (required)"},
    {"point", CLI_STRING, &opt.point, "P", NULL, "one point (default: every point of the machine)"},
    {"quantity", CLI_STRING, &opt.quantity, "Q", NULL,
     "a stored quantity: velocity_rms (default), accel_rms, envelope_bpfo, order_1x, ... "
     "(docs/store.md)"},
    {"since", CLI_STRING, &opt.since, "DATE", NULL,
     "only measurements taken at or after DATE (ISO 8601; the baseline always uses the first)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
    CLI_PLOT_OPTIONS(opt.plot),
};

static int plot_trends(const vb_trend *t, size_t n)
{
#ifdef VIBRA_HAVE_PLOT
    if (!cli_plot_wanted(&opt.plot)) return 0;
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    int st = vb_plot_trend_figure(t, n, &fig, &err);
    return cli_plot_built("trend", &opt.plot, st, fig, &err);
#else
    (void)t;
    (void)n;
    return 0;
#endif
}

static int write_trends(const vb_trend *t, size_t n)
{
    int st = strcmp(opt.format, "json") == 0 ? vb_trend_write_json(stdout, t, n)
                                             : vb_trend_write_csv(stdout, t, n);
    return st ? cli_write_failed("trend", st) : 0;
}

/* The trends of the points asked for into *t (*n of them); 0 or an exit status. */
static int query(vb_store *s, long long since_s, vb_trend **t, size_t *n)
{
    vb_error err;
    vb_error_clear(&err);
    char(*names)[VB_NAME_MAX] = NULL;
    size_t np = 1;
    if (!opt.point && vb_trend_points(s, opt.machine, &names, &np, &err)) return cli_report(&err);
    *t = calloc(np ? np : 1, sizeof **t);
    *n = 0;
    if (!*t) {
        free(names);
        return cli_fail(1, "trend: out of memory");
    }
    int st = 0;
    for (size_t i = 0; i < np && !st; i++) {
        const char *p = opt.point ? opt.point : names[i];
        if (vb_trend_query(s, opt.machine, p, opt.quantity, since_s, &(*t)[i], &err))
            st = cli_report(&err);
        else
            (*n)++;
    }
    free(names);
    return st;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.quantity = "velocity_rms";
    opt.format = "csv";
    cli_plot_reset(&opt.plot);
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_trend, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "trend: give one store DB (see 'vibra trend --help')");
    if (!opt.machine) return cli_fail(2, "trend: --machine M is required");
    if ((s = cli_plot_check("trend", &opt.plot)) >= 0) return s;
    vb_error err;
    vb_error_clear(&err);
    long long since_s = LLONG_MIN;
    if (opt.since && vb_time_parse(opt.since, &since_s, NULL, &err)) {
        vb_error_locate(&err, NULL, 0, 0, "--since");
        return cli_report(&err);
    }
    vb_store *st = NULL;
    if (vb_store_open(pos[0], VB_STORE_READ_ONLY, &st, &err)) return cli_report(&err);
    vb_trend *t = NULL;
    size_t n = 0;
    s = query(st, since_s, &t, &n);
    size_t with = 0;
    for (size_t i = 0; i < n; i++) with += t[i].n > 0;
    if (!s && !with)
        cli_warn("trend: no measurement of %s at machine '%s'%s%s%s", opt.quantity, opt.machine,
                 opt.point ? " point '" : "", opt.point ? opt.point : "", opt.point ? "'" : "");
    if (!s && with) s = plot_trends(t, n);
    if (!s) s = write_trends(t, n);
    for (size_t i = 0; i < n; i++) vb_trend_free(&t[i]);
    free(t);
    vb_store_close(st);
    return s;
}

const cli_command cmd_trend = {
    .name = "trend",
    .run = run,
    .summary = "history of a stored quantity per point, with alarm states and a projection",
    .usage = "DB --machine M [--point P] [--quantity Q] [--since DATE] [--format csv|json]\n"
             "       [--plot FILE] [--plot-data FILE.csv]",
    .details = "Each measurement of the point (every point of the machine without --point) with\n"
               "its state under the alarm rules: absolute limits (the route's, or the ISO\n"
               "10816-3 zone boundaries for velocity_rms: alert at B/C, danger at C/D) and the\n"
               "baseline (median of the first measurements times the route's alert and danger\n"
               "factors). The projection to danger is a least-squares line through the latest\n"
               "measurements with the slope's 90 % interval: an estimate under linear growth.\n"
               "--plot draws the history over the ISO zone bands or the limit lines.\n"
               "The store is opened read-only. See docs/trend.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
