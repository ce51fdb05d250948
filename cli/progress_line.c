/*
 * progress_line.c: the progress line on stderr (progress_line.h).
 *
 * On a terminal the line is redrawn in place (carriage return, padded to 79
 * columns) at most 5 times a second and cleared at the end; forced into a
 * file or pipe (--progress) it is one line per report at most once a second,
 * plus the final count, so a log keeps readable lines without carriage
 * returns. The time left is the remaining units over the mean rate so far
 * ("--:--" before the first unit is done).
 */
#define _POSIX_C_SOURCE 200809L
#include "progress_line.h"

#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static cli_progress_mode progress_mode = CLI_PROGRESS_AUTO;

void cli_progress_set_mode(cli_progress_mode mode) { progress_mode = mode; }
cli_progress_mode cli_progress_get_mode(void) { return progress_mode; }

int cli_progress_take_options(int argc, char **argv)
{
    int w = 1;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--") == 0) {
            while (i < argc) argv[w++] = argv[i++];
            break;
        }
        if (strcmp(argv[i], "--quiet") == 0)
            progress_mode = CLI_PROGRESS_QUIET;
        else if (strcmp(argv[i], "--progress") == 0)
            progress_mode = CLI_PROGRESS_ON;
        else
            argv[w++] = argv[i];
    }
    argv[w] = NULL;
    return w;
}

double cli_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void cli_progress_begin(cli_progress *p, const char *label, double total, const char *unit)
{
    memset(p, 0, sizeof *p);
    p->label = label;
    p->unit = unit ? unit : "";
    p->total = total > 0 ? total : 0;
    p->t0 = cli_now_s();
    p->tty = isatty(STDERR_FILENO);
    p->shown = progress_mode == CLI_PROGRESS_ON || (progress_mode == CLI_PROGRESS_AUTO && p->tty);
    pthread_mutex_init(&p->lock, NULL);
}

/* "1:05" or "2:03:07"; "--:--" when unknown. */
static void clock_text(char *out, size_t size, double s)
{
    if (!(s >= 0) || s > 1e7) {
        snprintf(out, size, "--:--");
        return;
    }
    long t = (long)(s + 0.5);
    if (t >= 3600)
        snprintf(out, size, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else
        snprintf(out, size, "%ld:%02ld", t / 60, t % 60);
}

/* The line's text: "label: done/total unit (pct %), rate unit/s, m:ss left". */
static void line_text(const cli_progress *p, double t, char *line, size_t size)
{
    double el = t - p->t0, rate = el > 0 ? p->done / el : 0.0;
    char rate_s[32], left_s[16];
    snprintf(rate_s, sizeof rate_s, rate >= 100 ? "%.0f" : "%.3g", rate);
    if (p->total > 0) {
        double done = p->done < p->total ? p->done : p->total;
        clock_text(left_s, sizeof left_s, rate > 0 ? (p->total - done) / rate : -1.0);
        snprintf(line, size, "%s: %.0f/%.0f %s (%.0f %%), %s/s, %s left", p->label, done,
                 p->total, p->unit, 100.0 * done / p->total, rate_s, left_s);
    } else {
        clock_text(left_s, sizeof left_s, el);
        snprintf(line, size, "%s: %.0f %s, %s/s, %s elapsed", p->label, p->done, p->unit, rate_s,
                 left_s);
    }
}

/* On a terminal the line is redrawn in place; into a file or pipe (--progress)
 * each report is a line of its own. */
static void draw(cli_progress *p, double t)
{
    char line[160];
    line_text(p, t, line, sizeof line);
    if (p->tty)
        fprintf(stderr, "\r%-79.79s", line);
    else
        fprintf(stderr, "%s\n", line);
    fflush(stderr);
    p->drawn = 1;
    p->last_draw = t;
}

void cli_progress_update(cli_progress *p, double done)
{
    if (!p->shown) return;
    pthread_mutex_lock(&p->lock);
    if (done > p->done) p->done = done;
    double t = cli_now_s();
    if (t - p->last_draw >= (p->tty ? 0.2 : 1.0)) draw(p, t);
    pthread_mutex_unlock(&p->lock);
}

void cli_progress_end(cli_progress *p)
{
    if (p->shown && p->drawn && p->tty) {
        fprintf(stderr, "\r%79s\r", "");
        fflush(stderr);
    } else if (p->shown && p->drawn) {
        draw(p, cli_now_s()); /* the last count, into the log */
    }
    pthread_mutex_destroy(&p->lock);
}

void cli_progress_cb(void *user, double done, double total)
{
    cli_progress *p = user;
    if (total > 0 && p->shown) {
        pthread_mutex_lock(&p->lock);
        p->total = total;
        pthread_mutex_unlock(&p->lock);
    }
    cli_progress_update(p, done);
}
