/*
 * record_args.c: record loading and number-list parsing for subcommands.
 */
#include "record_args.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "vibra/base/alloc.h"

void cli_record_args_reset(cli_record_args *a)
{
    a->units = NULL;
    a->dt_s = 0;
    a->column = NULL;
}

int cli_load_record(const char *cmd, const char *path, const cli_record_args *a, vb_record *rec)
{
    vb_error err;
    vb_error_clear(&err);
    vb_record_opts o = vb_record_opts_default();
    if (a->units && vb_units_parse(a->units, &o.units, &err)) return cli_report(&err);
    if (a->dt_s < 0) return cli_fail(2, "%s: --dt must be positive", cmd);
    o.dt_s = a->dt_s;
    if (a->column) {
        char *end = NULL;
        errno = 0;
        unsigned long c = strtoul(a->column, &end, 10);
        if (end == a->column || *end)
            o.column_name = a->column;
        else if (errno || c < 1 || c > 64 || a->column[0] == '-')
            return cli_fail(2, "%s: --column must be a whole number from 1 to 64 or a name", cmd);
        else
            o.column = (size_t)c;
    }
    if (vb_record_read(path, &o, rec, &err)) {
        if (err.status == VB_EINVAL && strstr(err.message, "units"))
            snprintf(err.message, sizeof err.message,
                     "the file does not state its units: give --units g|m/s2|gal");
        else if (err.status == VB_EINVAL && strstr(err.message, "time step"))
            snprintf(err.message, sizeof err.message,
                     "one column and no time step in the header: give --dt");
        return cli_report(&err);
    }
    return 0;
}

static int number(const char *cmd, const char *opt, const char *s, size_t len, double *v)
{
    char buf[64];
    if (len == 0 || len >= sizeof buf)
        return cli_fail(2, "%s: --%s: empty or overlong number in '%s'", cmd, opt, s);
    memcpy(buf, s, len);
    buf[len] = '\0';
    char *end = NULL;
    errno = 0;
    *v = strtod(buf, &end);
    if (end == buf || *end || !isfinite(*v) || errno == ERANGE)
        return cli_fail(2, "%s: --%s needs numbers, not '%s'", cmd, opt, buf);
    return 0;
}

int cli_parse_list(const char *cmd, const char *opt, const char *s, double **vals, size_t *n)
{
    size_t cap = 1;
    for (const char *p = s; *p; p++)
        cap += *p == ',';
    *vals = vb_malloc(cap * sizeof **vals);
    *n = 0;
    if (!*vals) return cli_fail(1, "%s: out of memory", cmd);
    for (const char *p = s;;) {
        const char *c = strchr(p, ',');
        size_t len = c ? (size_t)(c - p) : strlen(p);
        if (number(cmd, opt, p, len, &(*vals)[(*n)++])) {
            free(*vals);
            *vals = NULL;
            return 2;
        }
        if (!c) break;
        p = c + 1;
    }
    return 0;
}

int cli_parse_range(const char *cmd, const char *opt, const char *s, double v[3], size_t *n)
{
    *n = 0;
    for (const char *p = s;;) {
        const char *c = strchr(p, ':');
        size_t len = c ? (size_t)(c - p) : strlen(p);
        if (*n == 3) return cli_fail(2, "%s: --%s takes FIRST:LAST[:COUNT], not '%s'", cmd, opt, s);
        if (number(cmd, opt, p, len, &v[(*n)++])) return 2;
        if (!c) break;
        p = c + 1;
    }
    if (*n < 2) return cli_fail(2, "%s: --%s takes FIRST:LAST[:COUNT], not '%s'", cmd, opt, s);
    return 0;
}
