/*
 * cli.h: what the subcommands share: the option table, messages, output files.
 *
 * Each subcommand lives in cli/cmd_<name>.c, which defines a `const cli_command
 * cmd_<name>` whose run function returns the process exit status (0 ok, 1 numerical failure, 2
 * usage or bad input, 3 I/O failure). Options are declared once in a table of cli_option; the same
 * table parses argv and prints --help, so the two cannot disagree.
 */
#ifndef VIBRA_CLI_H
#define VIBRA_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "vibra/base/error.h"

typedef enum cli_opt_type {
    CLI_FLAG,   /* int target set to 1 */
    CLI_STRING, /* const char * target */
    CLI_DOUBLE, /* double target, strtod with end check, finite */
    CLI_CHOICE  /* const char * target, one of the '|'-separated choices */
} cli_opt_type;

typedef struct cli_option {
    const char *name; /* long name without "--" */
    cli_opt_type type;
    void *target;
    const char *metavar; /* shown in help, e.g. "FORMAT"; NULL for flags */
    const char *choices; /* CLI_CHOICE: "table|csv|json" */
    const char *help;
} cli_option;

/* A one-letter alias of a long option: {'o', "output"} lets "-o FILE" mean "--output FILE". */
typedef struct cli_alias {
    char letter;
    const char *name;
} cli_alias;

typedef struct cli_command {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary; /* one line for `vibra --help` */
    const char *usage;   /* "MODEL [options]" */
    const char *details; /* paragraph after the usage, may be NULL */
    const cli_option *options;
    size_t n_options;
    const cli_alias *aliases; /* may be NULL */
    size_t n_aliases;
} cli_command;

/* The subcommand table (cli/main.c). */
extern const cli_command *const cli_commands[];
extern const size_t cli_n_commands;
const cli_command *cli_find_command(const char *name);

/* Parse argv[1..] against cmd's options (and --help). Positional arguments
 * are collected into positional (up to max_positional). Returns -1 when the
 * command should go on, or an exit status: 0 after printing help, 2 after a
 * usage error (message printed). */
int cli_parse(const cli_command *cmd, int argc, char **argv, const char **positional,
              size_t max_positional, size_t *n_positional);
void cli_print_help(FILE *out, const cli_command *cmd);

/* "vibra: error: <formatted err>" on stderr; returns the exit status for err. */
int cli_report(const vb_error *err);
/* "vibra: error: <printf message>" on stderr; returns status. */
int cli_fail(int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* After a writer failed with status (VB_ERANGE: a non-finite value it refused
 * to print; else an I/O failure): the message, "cmd: " first when cmd is not
 * NULL, and the exit status, 2 or 3. */
int cli_write_failed(const char *cmd, int status);
/* "vibra: warning: ..." on stderr. */
void cli_warn(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

#endif
