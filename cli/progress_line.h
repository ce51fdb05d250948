/*
 * progress_line.h: the progress line of long commands, on stderr.
 *
 * A command that runs long (batch, rspec on many records, long simulations,
 * sweep, hbm, large modes) opens a cli_progress with its label and total and
 * updates it; the line "label: done/total unit (pct %), rate/s, m:ss left" is
 * redrawn in place at most 5 times a second, and cleared at the end (forced
 * into a file or pipe: one line a second and the last count). It is
 * shown only when stderr is a terminal, unless forced: `--progress` shows it
 * anyway, `--quiet` never (cli_progress_set_mode, read by main.c from any
 * command's arguments). Nothing ever goes to stdout. Updates may come from
 * several threads (a mutex guards the state).
 */
#ifndef VIBRA_CLI_PROGRESS_LINE_H
#define VIBRA_CLI_PROGRESS_LINE_H

#include <pthread.h>

typedef enum cli_progress_mode {
    CLI_PROGRESS_AUTO,  /* shown when stderr is a terminal */
    CLI_PROGRESS_QUIET, /* never */
    CLI_PROGRESS_ON     /* always (even into a file or pipe) */
} cli_progress_mode;

typedef struct cli_progress {
    const char *label;
    const char *unit;
    double total, done;
    double t0, last_draw; /* monotonic seconds */
    int shown;            /* 1 when this progress draws at all */
    int tty;              /* 1 when stderr is a terminal (redrawn in place) */
    int drawn;            /* 1 when a line is on screen */
    pthread_mutex_t lock;
} cli_progress;

/* Monotonic clock, seconds (CLOCK_MONOTONIC). */
double cli_now_s(void);

void cli_progress_set_mode(cli_progress_mode mode);
cli_progress_mode cli_progress_get_mode(void);

/* Remove --quiet and --progress from argv (from index 1 on), setting the mode;
 * returns the new argc. */
int cli_progress_take_options(int argc, char **argv);

/* total 0: unknown (no percentage or ETA). unit: "tasks", "steps", ... */
void cli_progress_begin(cli_progress *p, const char *label, double total, const char *unit);
void cli_progress_update(cli_progress *p, double done);
/* Clears the line. */
void cli_progress_end(cli_progress *p);

/* A vb_progress callback (user = cli_progress *): updates done (and total when
 * the routine knows it better). */
void cli_progress_cb(void *user, double done, double total);

#endif
