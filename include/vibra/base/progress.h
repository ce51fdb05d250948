/*
 * vibra/base/progress.h: the progress callback of long-running library routines.
 *
 * A routine that takes an options struct with a vb_progress member calls
 * progress.fn(progress.user, done, total) now and then from the thread that
 * runs it (from several threads at once when the routine is threaded, so the
 * callback must be thread-safe): done of total units (steps, periods, points,
 * tasks; total 0 when unknown). fn NULL means no reports. The library itself
 * never prints; the CLI turns reports into a line on stderr (cli/progress_line.h).
 */
#ifndef VIBRA_BASE_PROGRESS_H
#define VIBRA_BASE_PROGRESS_H

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef void (*vb_progress_fn)(void *user, double done, double total);

typedef struct vb_progress {
    vb_progress_fn fn; /* NULL: no reports */
    void *user;        /* passed back to fn */
} vb_progress;

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
