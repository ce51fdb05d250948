/*
 * cmd_alarms.c: `vibra alarms DB [--machine M] [--format table|json]`: the
 * points whose latest measurement of some quantity is in alert or danger,
 * worst first (latest value over its danger limit), each with the date its
 * alarm first held (docs/alarms.md). Exit 0 whether or not there are alarms
 * (the list is the answer; 1 stays for numerical failures); the store is
 * opened read-only.
 */
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "vibra/store/store.h"
#include "vibra/store/trend.h"
#include "vibra/write/trend_write.h"

static struct {
    const char *machine, *format;
} opt;

static const cli_option options[] = {
    {"machine", CLI_STRING, &opt.machine, "M", NULL, "only this machine (default: all)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
};

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.format = "table";
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_alarms, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "alarms: give one store DB (see 'vibra alarms --help')");
    vb_error err;
    vb_error_clear(&err);
    vb_store *st = NULL;
    if (vb_store_open(pos[0], VB_STORE_READ_ONLY, &st, &err)) return cli_report(&err);
    vb_alarm *a = NULL;
    size_t n = 0;
    if (vb_alarms_current(st, opt.machine, &a, &n, &err))
        s = cli_report(&err);
    else {
        int w = strcmp(opt.format, "json") == 0 ? vb_alarms_write_json(stdout, a, n)
                                                : vb_alarms_write_table(stdout, a, n);
        s = w ? cli_write_failed("alarms", w) : 0;
    }
    vb_alarms_free(a);
    vb_store_close(st);
    return s;
}

const cli_command cmd_alarms = {
    .name = "alarms",
    .run = run,
    .summary = "points now in alert or danger, worst first, with the date each alarm first held",
    .usage = "DB [--machine M] [--format table|json]",
    .details = "For every point and stored quantity, the state of the latest measurement under\n"
               "the alarm rules of 'vibra trend' (absolute limits or ISO 10816-3 zones, and the\n"
               "baseline factors). Listed worst first by the ratio of the latest value to the\n"
               "lower danger limit in force; 'since' is the first measurement of the unbroken\n"
               "run at or above alert that the latest one ends. Exit status 0 with or without\n"
               "alarms. The store is opened read-only. See docs/alarms.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
