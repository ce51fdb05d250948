/*
 * signal_cli.h: what the signal subcommands share: the input options (--fs,
 * --channel, --calibration, --unit), loading a signal the CLI way (errors on
 * stderr, exit status returned), unit handling, key=value and integer
 * parsing, and writing to stdout or --output through vb_outfile.
 */
#ifndef VIBRA_SIGNAL_CLI_H
#define VIBRA_SIGNAL_CLI_H

#include <stdio.h>

#include "cli.h"
#include "vibra/signal/levels.h"
#include "vibra/signal/octave.h"
#include "vibra/write/outfile.h"
#include "vibra/io/signal_io.h"
#include "vibra/signal/spectrum.h"

typedef struct cli_signal_args {
    const char *fs; /* text, checked > 0 */
    const char *channel;
    double calibration;
    const char *unit;
    const char *output; /* NULL or "-": stdout */
} cli_signal_args;

extern cli_signal_args cli_sig;

/* The option-table entries for cli_sig's input options, and with --output. */
/* clang-format off */
#define CLI_SIGNAL_INPUT_OPTIONS                                                               \
    {"fs", CLI_STRING, &cli_sig.fs, "HZ", NULL,                                                \
     "sample rate (needed when the file gives none; overrides the file)"},                    \
    {"channel", CLI_STRING, &cli_sig.channel, "C", NULL,                                       \
     "CSV column name or 1-based number, or .mat variable (X097_DE_time, bearing.gs)"},       \
    {"calibration", CLI_DOUBLE, &cli_sig.calibration, "K", NULL,                               \
     "multiply samples by K to get physical units (default 1)"},                              \
    {"unit", CLI_STRING, &cli_sig.unit, "UNIT", NULL,                                          \
     "physical unit after calibration: m/s^2, g, gal, m/s, mm/s, m, Pa (default: the "     \
     "file's, or the column name's as in acc_g, vel_mm_s; else m/s^2)"}
#define CLI_SIGNAL_OPTIONS                                                                     \
    CLI_SIGNAL_INPUT_OPTIONS,                                                                  \
    {"output", CLI_STRING, &cli_sig.output, "FILE", NULL,                                      \
     "write the result to FILE (default stdout)"}
/* clang-format on */

/* Reset cli_sig to its defaults (call before cli_parse). */
void cli_signal_args_reset(void);

/* Read options from cli_sig. Returns 0 or an exit status after printing. */
int cli_signal_read_opts(const char *cmd, vb_signal_read_opts *o);

/* Load one channel of path (the --channel one; the first, with a warning,
 * when the file has several and none is named). Returns 0 or an exit status. */
int cli_load_channel(const char *cmd, const char *path, vb_signal **out);

/* 1 if unit is an acceleration vibra knows (m/s^2, g, gal = cm/s^2, mm/s^2);
 * *to_si is the factor to m/s^2. */
int cli_is_accel(const char *unit, double *to_si);

/* 1 if unit is a velocity vibra knows (m/s, mm/s, cm/s, in/s); *to_si is the
 * factor to m/s. */
int cli_is_velocity(const char *unit, double *to_si);

/* Convert an acceleration signal in g, gal, ... to m/s^2 in place (no-op otherwise). */
void cli_accel_to_si(vb_signal *sig);

/* Parse a positive integer option text (NULL keeps *v). Returns 0 or 2 after printing. */
int cli_parse_size(const char *cmd, const char *opt, const char *text, size_t *v);
/* Parse "LO-HI" (Hz). Returns 0 or 2 after printing. */
int cli_parse_band(const char *cmd, const char *opt, const char *text, double *lo, double *hi);
/* Parse "k1=v1,k2=v2" against keys (NULL-terminated); values[i] set and seen[i] = 1.
 * Returns 0 or 2 after printing. */
int cli_parse_kv(const char *cmd, const char *opt, const char *text, const char *const *keys,
                 double *values, int *seen);

/* One channel of a file read block by block (bounded memory). */
typedef struct cli_stream {
    const char *cmd; /* for messages */
    vb_signal_reader *r;
    size_t nc, sel; /* channels per frame, the one used */
    double fs_hz;
    char unit[VB_SIGNAL_UNIT_MAX]; /* the file's or --unit's; m/s^2 when none */
    char channel[128];
    size_t n_read; /* samples pumped so far */
} cli_stream;

/* Where pumped blocks go (NULL members are skipped). plan receives the
 * samples times plan_scale (g -> m/s^2 for velocity); stats and bank the
 * samples as read. With plan_opts set (and plan NULL), the pump makes the
 * plan from them at the first block; with fit_nfft too, a record that ends
 * within that block and is shorter than plan_opts->nfft gets the largest
 * power of two it holds as nfft instead (a note says so). */
typedef struct cli_sinks {
    vb_spectrum_plan *plan;
    double plan_scale;
    vb_stats *stats;
    vb_octave_bank *bank;
    const vb_spectrum_opts *plan_opts;
    int fit_nfft;
} cli_sinks;

/* Open path (the --channel one; the first, with a warning, when the file has
 * several and none is named). Returns 0 or an exit status after printing. */
int cli_stream_open(const char *cmd, const char *path, cli_stream *st);
/* Read every block into the sinks. Returns 0 or an exit status after printing. */
int cli_stream_pump(cli_stream *st, cli_sinks *sinks);
void cli_stream_close(cli_stream *st);

/* Open --output (or stdout). Returns 0 or 3 after printing. */
int cli_output_open(vb_outfile *o);
/* Commit it; status is the writer's; returns the exit status. */
int cli_output_close(vb_outfile *o, int status);

#endif
