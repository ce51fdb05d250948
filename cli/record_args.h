/*
 * record_args.h: what the record-reading subcommands (rspec, gm, srs) share:
 * the --units/--dt/--column options, loading a record with CLI-style errors,
 * and parsing number lists ("0.02,0.05") and ranges ("0.01:10:200").
 */
#ifndef VIBRA_CLI_RECORD_ARGS_H
#define VIBRA_CLI_RECORD_ARGS_H

#include <stddef.h>

#include "cli.h"
#include "vibra/io/record_read.h"

typedef struct cli_record_args {
    const char *units;  /* NULL: from the file */
    double dt_s;        /* 0: from the file */
    const char *column; /* 1-based value column or its header name; NULL: 1 */
} cli_record_args;

#define CLI_RECORD_OPTIONS(a)                                                                      \
    {"units", CLI_CHOICE,   &(a).units,                                                            \
     NULL,    "g|m/s2|gal", "units of the values in the file (default: as its header states)"},    \
        {"dt", CLI_DOUBLE, &(a).dt_s, "S", NULL, "time step of a one-column file, s"},             \
    {                                                                                              \
        "column", CLI_STRING, &(a).column, "N|NAME", NULL,                                         \
            "value column after the time column of a text file, by number or header name "         \
            "(default 1)"                                                                          \
    }

void cli_record_args_reset(cli_record_args *a);

/* Read path; on failure print the error and return the exit status (else 0). */
int cli_load_record(const char *cmd, const char *path, const cli_record_args *a, vb_record *rec);

/* Comma-separated numbers into a malloc'ed array (caller frees); 0 or exit status 2. */
int cli_parse_list(const char *cmd, const char *opt, const char *s, double **vals, size_t *n);

/* "a:b" or "a:b:c" into v (count in *n, 2 or 3); 0 or exit status 2. */
int cli_parse_range(const char *cmd, const char *opt, const char *s, double v[3], size_t *n);

#endif
