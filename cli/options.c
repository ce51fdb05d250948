/*
 * options.c: the option table parser and help printer, and diagnostics.
 *
 * Accepts "--name value", "--name=value", flags "--name", and "-x value" for
 * options with a one-letter alias. Unknown options,
 * missing values, numbers with trailing garbage and choices not in the list
 * are usage errors (exit 2) that name the option.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static void vmessage(const char *level, const char *fmt, va_list ap)
{
    fprintf(stderr, "vibra: %s: ", level);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

int cli_fail(int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmessage("error", fmt, ap);
    va_end(ap);
    return status;
}

int cli_write_failed(const char *cmd, int status)
{
    const char *sep = cmd ? ": " : "";
    if (status == VB_ERANGE)
        return cli_fail(2,
                        "%s%sthe result has a value that is not finite (an overflow); nothing "
                        "written",
                        cmd ? cmd : "", sep);
    return cli_fail(3, "%s%swriting the output failed", cmd ? cmd : "", sep);
}

void cli_warn(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmessage("warning", fmt, ap);
    va_end(ap);
}

int cli_report(const vb_error *err)
{
    char buf[VB_ERROR_MESSAGE_MAX + VB_ERROR_FILE_MAX + VB_ERROR_KEY_MAX + 64];
    fprintf(stderr, "vibra: error: %s\n", vb_error_format(err, buf, sizeof buf));
    return vb_status_exit_code(err->status);
}

static int in_choices(const char *value, const char *choices)
{
    size_t n = strlen(value);
    for (const char *p = choices; *p;) {
        const char *bar = strchr(p, '|');
        size_t len = bar ? (size_t)(bar - p) : strlen(p);
        if (len == n && strncmp(p, value, n) == 0) return 1;
        if (!bar) break;
        p = bar + 1;
    }
    return 0;
}

static int set_value(const cli_command *cmd, const cli_option *o, const char *value)
{
    if (o->type == CLI_STRING) {
        *(const char **)o->target = value;
    } else if (o->type == CLI_CHOICE) {
        if (!in_choices(value, o->choices))
            return cli_fail(2, "%s: --%s must be one of %s, not '%s'", cmd->name, o->name,
                            o->choices, value);
        *(const char **)o->target = value;
    } else if (o->type == CLI_DOUBLE) {
        char *end = NULL;
        errno = 0;
        double v = strtod(value, &end);
        if (end == value || *end || !isfinite(v) || errno == ERANGE)
            return cli_fail(2, "%s: --%s needs a finite number, not '%s'", cmd->name, o->name,
                            value);
        *(double *)o->target = v;
    }
    return -1;
}

static const cli_option *find_option(const cli_command *cmd, const char *name, size_t len);

static const char *alias_of(const cli_command *cmd, const char *long_name)
{
    for (size_t i = 0; i < cmd->n_aliases; i++)
        if (strcmp(cmd->aliases[i].name, long_name) == 0) return &cmd->aliases[i].letter;
    return NULL;
}

static const cli_option *find_short(const cli_command *cmd, char c)
{
    for (size_t i = 0; i < cmd->n_aliases; i++)
        if (cmd->aliases[i].letter == c)
            return find_option(cmd, cmd->aliases[i].name, strlen(cmd->aliases[i].name));
    return NULL;
}

/* "-x" at argv[*i]: a one-letter alias; may consume argv[*i + 1]. */
static int parse_short(const cli_command *cmd, int argc, char **argv, int *i)
{
    const cli_option *o = argv[*i][2] ? NULL : find_short(cmd, argv[*i][1]);
    if (!o)
        return cli_fail(2, "%s: unknown option '%s' (see 'vibra %s --help')", cmd->name, argv[*i],
                        cmd->name);
    if (o->type == CLI_FLAG) {
        *(int *)o->target = 1;
        return -1;
    }
    if (*i + 1 >= argc) return cli_fail(2, "%s: %s needs a value", cmd->name, argv[*i]);
    return set_value(cmd, o, argv[++*i]);
}

static const cli_option *find_option(const cli_command *cmd, const char *name, size_t len)
{
    for (size_t i = 0; i < cmd->n_options; i++)
        if (strlen(cmd->options[i].name) == len && strncmp(cmd->options[i].name, name, len) == 0)
            return &cmd->options[i];
    return NULL;
}

/* One "--..." argument at argv[*i]; may consume argv[*i + 1]. */
static int parse_long(const cli_command *cmd, int argc, char **argv, int *i)
{
    const char *arg = argv[*i] + 2, *eq = strchr(arg, '=');
    size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
    if (len == 4 && strncmp(arg, "help", 4) == 0) {
        cli_print_help(stdout, cmd);
        return 0;
    }
    const cli_option *o = find_option(cmd, arg, len);
    if (!o)
        return cli_fail(2, "%s: unknown option '--%.*s' (see 'vibra %s --help')", cmd->name,
                        (int)len, arg, cmd->name);
    if (o->type == CLI_FLAG) {
        if (eq) return cli_fail(2, "%s: --%s takes no value", cmd->name, o->name);
        *(int *)o->target = 1;
        return -1;
    }
    if (eq) return set_value(cmd, o, eq + 1);
    if (*i + 1 >= argc) return cli_fail(2, "%s: --%s needs a value", cmd->name, o->name);
    return set_value(cmd, o, argv[++*i]);
}

int cli_parse(const cli_command *cmd, int argc, char **argv, const char **positional,
              size_t max_positional, size_t *n_positional)
{
    *n_positional = 0;
    int only_positional = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!only_positional && strcmp(a, "--") == 0) {
            only_positional = 1;
        } else if (!only_positional && strcmp(a, "-h") == 0) {
            cli_print_help(stdout, cmd);
            return 0;
        } else if (!only_positional && a[0] == '-' && a[1] == '-') {
            int s = parse_long(cmd, argc, argv, &i);
            if (s >= 0) return s;
        } else if (!only_positional && a[0] == '-' && a[1] != '\0') {
            int s = parse_short(cmd, argc, argv, &i);
            if (s >= 0) return s;
        } else {
            if (*n_positional >= max_positional)
                return cli_fail(2, "%s: unexpected argument '%s'", cmd->name, a);
            positional[(*n_positional)++] = a;
        }
    }
    return -1;
}

void cli_print_help(FILE *out, const cli_command *cmd)
{
    fprintf(out, "usage: vibra %s %s\n\n%s\n", cmd->name, cmd->usage, cmd->summary);
    if (cmd->details) fprintf(out, "\n%s\n", cmd->details);
    fprintf(out, "\noptions:\n");
    for (size_t i = 0; i < cmd->n_options; i++) {
        const cli_option *o = &cmd->options[i];
        char left[192];
        const char *meta = o->type == CLI_CHOICE ? o->choices : o->metavar;
        char alias[8] = "";
        const char *letter = alias_of(cmd, o->name);
        if (letter) snprintf(alias, sizeof alias, "-%c, ", *letter);
        snprintf(left, sizeof left, "%s--%s%s%s", alias, o->name, meta ? " " : "",
                 meta ? meta : "");
        fprintf(out, "  %-30s %s\n", left, o->help);
    }
    fprintf(out, "  %-30s %s\n", "--help", "show this help");
}
