/*
 * progress_line.c: the progress line on stderr (progress_line.h).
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

static double now_s(void)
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
    p->t0 = now_s();
    p->shown = progress_mode == CLI_PROGRESS_ON ||
               (progress_mode == CLI_PROGRESS_AUTO && isatty(STDERR_FILENO));
    pthread_mutex_init(&p->lock, NULL);
}

static void draw(cli_progress *p, double t)
{
    double el = t - p->t0, rate = el > 0 ? p->done / el : 0.0;
    char line[160];
    int len;
    if (p->total > 0) {
        double left = rate > 0 ? (p->total - p->done) / rate : 0.0;
        long s = (long)(left + 0.5);
        len = snprintf(line, sizeof line, "%s: %.0f/%.0f %s (%.0f %%), %.3g/s, %ld:%02ld left",
                       p->label, p->done, p->total, p->unit, 100.0 * p->done / p->total, rate,
                       s / 60, s % 60);
    } else {
        len = snprintf(line, sizeof line, "%s: %.0f %s, %.3g/s", p->label, p->done, p->unit, rate);
    }
    (void)len;
    fprintf(stderr, "\r%-79.79s", line);
    fflush(stderr);
    p->drawn = 1;
    p->last_draw = t;
}

void cli_progress_update(cli_progress *p, double done)
{
    if (!p->shown) return;
    pthread_mutex_lock(&p->lock);
    if (done > p->done) p->done = done;
    double t = now_s();
    if (t - p->last_draw >= 0.2) draw(p, t);
    pthread_mutex_unlock(&p->lock);
}

void cli_progress_end(cli_progress *p)
{
    if (p->shown && p->drawn) {
        fprintf(stderr, "\r%79s\r", "");
        fflush(stderr);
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
