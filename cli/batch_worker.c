/*
 * batch_worker.c: long-lived worker processes of `vibra batch`
 * (batch_worker.h).
 */
#define _GNU_SOURCE
#include "batch_worker.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "batch_run.h"
#include "cli.h"
#include "progress_line.h"
#include "vibra/base/alloc.h"

extern char **environ;

enum { WORKER_FD = 3, REQUEST_MAX = 1 << 20 };

/* Commands audited to keep no state between runs: each resets its option
 * struct at the start of run(), and neither it nor the cli helpers it uses
 * hold other static variables. A command added here must be too. */
static const char *const reusable[] = {
    "analyze", "damping", "frf",    "frf-estimate", "gm",    "levels",   "modes",
    "noise",   "random",  "rspec",  "rsa",          "simulate", "spectrum", "srs",
};

int batch_worker_reusable(const char *command)
{
    for (size_t i = 0; i < sizeof reusable / sizeof reusable[0]; i++)
        if (strcmp(command, reusable[i]) == 0) return 1;
    return 0;
}

void batch_worker_init(batch_worker *w, const char *exe)
{
    memset(w, 0, sizeof *w);
    w->exe = exe;
    w->req = w->reply = w->fd_out = w->fd_err = -1;
}

/* ---- I/O helpers ---- */

/* Read n bytes; 1 when all came, 0 at end of file first, -1 on an error. */
static int read_full(int fd, void *buf, size_t n)
{
    char *p = buf;
    size_t got = 0;
    while (got < n) {
        ssize_t k = read(fd, p + got, n - got);
        if (k < 0 && errno == EINTR) continue;
        if (k < 0) return -1;
        if (k == 0) return got ? -1 : 0;
        got += (size_t)k;
    }
    return 1;
}

/* Send n bytes without SIGPIPE when the peer is gone; 0, or -1. */
static int send_full(int fd, const void *buf, size_t n)
{
    const char *p = buf;
    while (n) {
        ssize_t k = send(fd, p, n, MSG_NOSIGNAL);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) return -1;
        p += k;
        n -= (size_t)k;
    }
    return 0;
}

/* fd moved to a number >= 10 (close-on-exec), so that the worker's dup2
 * onto 1, 2 and 3 can never overwrite another of its sources. */
static int high_fd(int fd)
{
    if (fd < 0) return -1;
    int h = fcntl(fd, F_DUPFD_CLOEXEC, 10);
    close(fd);
    return h;
}

/* ---- the batch's side ---- */

static void close_fd(int *fd)
{
    if (*fd >= 0) close(*fd);
    *fd = -1;
}

/* Reap the worker; its wait status into *ws (0 when unknown). */
static void reap(batch_worker *w, int *ws)
{
    *ws = 0;
    close_fd(&w->req);
    w->reply = -1;
    if (w->pid > 0)
        while (waitpid(w->pid, ws, 0) < 0 && errno == EINTR) {
        }
    w->pid = 0;
    w->tasks = 0;
}

static int start(batch_worker *w, char *message, size_t size)
{
    int sv[2] = {-1, -1};
    if (w->fd_out < 0) w->fd_out = high_fd(batch_temp_fd());
    if (w->fd_err < 0) w->fd_err = high_fd(batch_temp_fd());
    if (w->fd_out < 0 || w->fd_err < 0 ||
        socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
        snprintf(message, size, "cannot start a worker: %s", strerror(errno));
        return -1;
    }
    sv[0] = high_fd(sv[0]);
    sv[1] = high_fd(sv[1]);
    posix_spawn_file_actions_t fa;
    int e = sv[0] < 0 || sv[1] < 0 ? EMFILE : posix_spawn_file_actions_init(&fa);
    if (e == 0) {
        posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_adddup2(&fa, w->fd_out, 1);
        posix_spawn_file_actions_adddup2(&fa, w->fd_err, 2);
        posix_spawn_file_actions_adddup2(&fa, sv[1], WORKER_FD);
        char *argv[] = {(char *)w->exe, BATCH_WORKER_ARG, NULL};
        e = posix_spawn(&w->pid, w->exe, &fa, NULL, argv, environ);
        posix_spawn_file_actions_destroy(&fa);
    }
    if (sv[1] >= 0) close(sv[1]);
    if (e != 0) {
        if (sv[0] >= 0) close(sv[0]);
        w->pid = 0;
        snprintf(message, size, "cannot run '%s': %s", w->exe, strerror(e));
        return -1;
    }
    w->req = w->reply = sv[0];
    w->tasks = 0;
    return 0;
}

/* The request: the arguments, NUL-terminated, behind their total length. */
static char *pack(char *const argv[], uint32_t *len)
{
    size_t n = 0;
    for (int i = 0; argv[i]; i++)
        n += strlen(argv[i]) + 1;
    if (n > REQUEST_MAX) return NULL;
    char *b = vb_malloc(4 + n);
    if (!b) return NULL;
    *len = (uint32_t)n;
    memcpy(b, len, 4);
    char *p = b + 4;
    for (int i = 0; argv[i]; i++) {
        size_t k = strlen(argv[i]) + 1;
        memcpy(p, argv[i], k);
        p += k;
    }
    return b;
}

static int rewind_files(const batch_worker *w)
{
    return ftruncate(w->fd_out, 0) || lseek(w->fd_out, 0, SEEK_SET) ||
           ftruncate(w->fd_err, 0) || lseek(w->fd_err, 0, SEEK_SET);
}

int batch_worker_run(batch_worker *w, char *const argv[], int *code, char *message,
                     size_t size)
{
    uint32_t len = 0;
    char *req = pack(argv, &len);
    if (!req) {
        snprintf(message, size, "the task's arguments are too long or out of memory");
        return -1;
    }
    int sent = -1, ws = 0;
    /* A worker that died between tasks never saw this one: one fresh try. */
    for (int attempt = 0; sent != 0 && attempt < 2; attempt++) {
        if (w->pid > 0 && attempt > 0) reap(w, &ws);
        if (w->pid <= 0 && start(w, message, size) != 0) break;
        if (rewind_files(w) != 0) {
            snprintf(message, size, "cannot reuse a worker's output file: %s", strerror(errno));
            break;
        }
        sent = send_full(w->req, req, 4 + (size_t)len);
    }
    free(req);
    if (sent != 0) {
        if (!message[0]) snprintf(message, size, "cannot reach a worker: %s", strerror(errno));
        return -1;
    }
    int32_t st = 0;
    if (read_full(w->reply, &st, sizeof st) == 1) {
        *code = st;
        if (st != 0 || ++w->tasks >= BATCH_WORKER_MAX_TASKS) reap(w, &ws);
        return 0;
    }
    reap(w, &ws); /* the worker died in the task (a signal, or an exit() of the command) */
    return batch_wait_status(ws, code, message, size);
}

void batch_worker_stop(batch_worker *w)
{
    int ws;
    reap(w, &ws);
    close_fd(&w->fd_out);
    close_fd(&w->fd_err);
}

/* ---- the worker's side ---- */

/* Every option variable of c back to zero, as in a new process: commands
 * set their defaults in run(), assuming the rest is zero. */
static void reset_options(const cli_command *c)
{
    for (size_t i = 0; i < c->n_options; i++) {
        const cli_option *o = &c->options[i];
        if (!o->target) continue;
        if (o->type == CLI_FLAG)
            *(int *)o->target = 0;
        else if (o->type == CLI_DOUBLE)
            *(double *)o->target = 0.0;
        else
            *(const char **)o->target = NULL;
    }
}

static int run_one(int argc, char **argv)
{
    const cli_command *c = cli_find_command(argv[0]);
    if (!c || !batch_worker_reusable(argv[0]))
        return cli_fail(2, "batch worker: '%s' does not run in a worker", argv[0]);
    reset_options(c);
    clearerr(stdout);
    argc = cli_progress_take_options(argc, argv);
    int st = c->run(argc, argv);
    if (fflush(stdout) != 0 && st == 0) st = 3;
    return st;
}

int batch_worker_main(void)
{
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGHUP, SIG_DFL);
    if (fcntl(WORKER_FD, F_SETFD, FD_CLOEXEC) != 0)
        return cli_fail(2, "%s is for vibra batch only", BATCH_WORKER_ARG);
    for (;;) {
        uint32_t len;
        int r = read_full(WORKER_FD, &len, sizeof len);
        if (r == 0) return 0;
        if (r < 0 || len == 0 || len > REQUEST_MAX) return 3;
        char *buf = vb_malloc((size_t)len + 1);
        char **argv = buf ? vb_calloc((size_t)len + 1, sizeof *argv) : NULL;
        if (!argv || read_full(WORKER_FD, buf, len) != 1) return 3;
        buf[len] = '\0';
        int argc = 0;
        for (char *p = buf; p < buf + len; p += strlen(p) + 1)
            argv[argc++] = p;
        int32_t st = run_one(argc, argv);
        fflush(stderr);
        free(argv);
        free(buf);
        if (send_full(WORKER_FD, &st, sizeof st) != 0) return 3;
    }
}
