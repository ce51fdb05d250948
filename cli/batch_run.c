/*
 * batch_run.c: one task of `vibra batch` run as a child process (batch_run.h).
 *
 * Tasks are checked before anything is spawned: an unknown command (or batch
 * itself), an input file that cannot be read, or standard input as input
 * become a bad_input row at once. The child gets /dev/null as stdin and two
 * unlinked temporary files (O_CLOEXEC, so children spawned at the same time
 * by other threads never inherit them) as stdout and stderr. The status
 * follows the exit status: 0 ok, 2 bad_input, anything else (1, 3, a signal)
 * failed.
 */
#define _GNU_SOURCE
#include "batch_run.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "batch_worker.h"
#include "cli.h"
#include "progress_line.h"
#include "vibra/base/alloc.h"

extern char **environ;

const char *const batch_status_names[3] = {"ok", "bad_input", "failed"};

void batch_row_free(batch_row *r)
{
    free(r->message);
    free(r->output);
    free(r->values);
    free(r->has);
    memset(r, 0, sizeof *r);
}

int batch_temp_fd(void)
{
    const char *dir = getenv("TMPDIR");
    char path[4096];
    snprintf(path, sizeof path, "%s/vibra-batch-XXXXXX", dir && dir[0] ? dir : "/tmp");
    int fd = mkostemp(path, O_CLOEXEC);
    if (fd >= 0) unlink(path);
    return fd;
}

/* The whole of fd (from offset 0) into a malloc'ed NUL-terminated buffer. */
static char *slurp(int fd, size_t *len)
{
    struct stat st;
    *len = 0;
    if (fstat(fd, &st) != 0 || lseek(fd, 0, SEEK_SET) != 0) return NULL;
    size_t n = (size_t)st.st_size;
    char *b = vb_malloc(n + 1);
    if (!b) return NULL;
    size_t got = 0;
    while (got < n) {
        ssize_t k = read(fd, b + got, n - got);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) break;
        got += (size_t)k;
    }
    b[got] = '\0';
    *len = got;
    return b;
}

/* The message of a child's stderr: its last "vibra: error: " line without the
 * prefix, else its last non-empty line. */
static void last_error(const char *err, char *message, size_t size)
{
    static const char prefix[] = "vibra: error: ";
    const char *best = NULL, *last = NULL;
    for (const char *p = err; *p;) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        if (n) last = p;
        if (strncmp(p, prefix, sizeof prefix - 1) == 0) best = p + sizeof prefix - 1;
        p += n + (e != NULL);
    }
    const char *m = best ? best : last;
    if (!m) return;
    size_t n = strcspn(m, "\n");
    if (n >= size) n = size - 1;
    memcpy(message, m, n);
    message[n] = '\0';
}

int batch_wait_status(int ws, int *code, char *message, size_t size)
{
    if (WIFSIGNALED(ws)) {
        *code = 128 + WTERMSIG(ws);
        const char *ab = sigabbrev_np(WTERMSIG(ws));
        if (ab)
            snprintf(message, size, "killed by signal SIG%s", ab);
        else
            snprintf(message, size, "killed by signal %d", WTERMSIG(ws));
    } else
        *code = WEXITSTATUS(ws);
    return 0;
}

static int spawn_wait(const char *exe, char *const argv[], int fd_out, int fd_err, int *code,
                      char *message, size_t size)
{
    posix_spawn_file_actions_t fa;
    if (posix_spawn_file_actions_init(&fa) != 0) {
        snprintf(message, size, "cannot start a task: out of memory");
        return -1;
    }
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, fd_out, 1);
    posix_spawn_file_actions_adddup2(&fa, fd_err, 2);
    pid_t pid;
    int e = posix_spawn(&pid, exe, &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (e != 0) {
        snprintf(message, size, "cannot run '%s': %s", exe, strerror(e));
        return -1;
    }
    int ws = 0;
    while (waitpid(pid, &ws, 0) < 0)
        if (errno != EINTR) {
            snprintf(message, size, "waiting for a task failed: %s", strerror(errno));
            return -1;
        }
    return batch_wait_status(ws, code, message, size);
}

/* The command argv[0] in this (forked) process, as main.c's dispatch runs it. */
static int run_in_child(int argc, char **argv)
{
    const cli_command *c = cli_find_command(argv[0]);
    argc = cli_progress_take_options(argc, argv);
    int st = c->run(argc, argv);
    if (fflush(stdout) != 0 && st == 0) st = 3;
    return st;
}

/* Fork mode: the child is a copy of this process with every library already
 * loaded and relocated, so it runs the command's function at once instead of
 * paying a new program's start (~80 ms of CPU for vibra's ~75 shared
 * libraries, against a few ms of work for a typical record). It only writes
 * to its own descriptors and leaves with _exit, so no handler of the parent
 * (MPI, atexit) runs twice. */
static int fork_wait(char *const argv[], int fd_out, int fd_err, int *code, char *message,
                     size_t size)
{
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        snprintf(message, size, "cannot start a task: %s", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        signal(SIGINT, SIG_DFL); /* the batch's handlers are not the task's */
        signal(SIGTERM, SIG_DFL);
        signal(SIGHUP, SIG_DFL);
        int dn = open("/dev/null", O_RDONLY);
        if (dn < 0 || dup2(dn, 0) < 0 || dup2(fd_out, 1) < 0 || dup2(fd_err, 2) < 0) _exit(3);
        int argc = 0;
        while (argv[argc + 1])
            argc++;
        _exit(run_in_child(argc, (char **)argv + 1));
    }
    int ws = 0;
    while (waitpid(pid, &ws, 0) < 0)
        if (errno != EINTR) {
            snprintf(message, size, "waiting for a task failed: %s", strerror(errno));
            return -1;
        }
    return batch_wait_status(ws, code, message, size);
}

/* The task's stdout into *out and its message (from stderr when it failed). */
static int collect(int fo, int fe, int code, char **out, size_t *out_len, char *message,
                   size_t size)
{
    *out = slurp(fo, out_len);
    size_t elen = 0;
    char *e = slurp(fe, &elen);
    if (!*out || !e) {
        snprintf(message, size, "out of memory reading a task's output");
        code = -1;
    } else if (code != 0 && !message[0])
        last_error(e, message, size);
    if (code != 0 && !message[0]) snprintf(message, size, "exit status %d", code);
    free(e);
    return code;
}

int batch_spawn(const char *exe, batch_worker *w, char *const argv[], char **out, size_t *out_len,
                char *message, size_t size)
{
    *out = NULL;
    *out_len = 0;
    message[0] = '\0';
    int code = -1;
    if (w && batch_worker_reusable(argv[1])) {
        if (batch_worker_run(w, argv + 1, &code, message, size) == 0)
            code = collect(w->fd_out, w->fd_err, code, out, out_len, message, size);
        return code;
    }
    int fo = batch_temp_fd(), fe = fo >= 0 ? batch_temp_fd() : -1;
    if (fo < 0 || fe < 0)
        snprintf(message, size, "cannot make a temporary file: %s", strerror(errno));
    else if ((exe ? spawn_wait(exe, argv, fo, fe, &code, message, size)
                  : fork_wait(argv, fo, fe, &code, message, size)) == 0)
        code = collect(fo, fe, code, out, out_len, message, size);
    if (fo >= 0) close(fo);
    if (fe >= 0) close(fe);
    return code;
}

/* "" unless the task cannot run; then the reason (bad input). */
static void precheck(const vb_batch_task *t, char *message, size_t size)
{
    const cli_command *c = cli_find_command(t->command);
    if (!c || strcmp(t->command, "batch") == 0) {
        snprintf(message, size, "unknown command '%s'%s", t->command,
                 c ? " (a batch cannot run batch)" : "");
        return;
    }
    if (strcmp(t->input, "-") == 0) {
        snprintf(message, size, "a task cannot read standard input");
        return;
    }
    struct stat st;
    if (t->input[0] && (stat(t->input, &st) != 0 || access(t->input, R_OK) != 0))
        snprintf(message, size, "input '%s': %s", t->input, strerror(errno));
    else if (t->input[0] && S_ISDIR(st.st_mode))
        snprintf(message, size, "input '%s' is a folder", t->input);
}

/* argv: exe, command, [input], args..., [--format json], --quiet, NULL. */
static char **make_argv(const char *exe, const vb_batch_task *t, const char *input, char **args,
                        size_t n_args, int json)
{
    char **v = vb_calloc(n_args + 8, sizeof *v);
    if (!v) return NULL;
    size_t k = 0;
    v[k++] = (char *)exe;
    v[k++] = t->command;
    if (input[0]) v[k++] = (char *)input;
    int has_format = 0;
    for (size_t i = 0; i < n_args; i++) {
        if (strcmp(args[i], "--format") == 0) has_format = 1;
        v[k++] = args[i];
    }
    if (json && !has_format) {
        v[k++] = "--format";
        v[k++] = "json";
    }
    v[k++] = "--quiet";
    v[k] = NULL;
    return v;
}

static void set_status(batch_row *r, int code)
{
    r->exit_code = code;
    r->status = code == 0 ? BATCH_OK : code == 2 ? BATCH_BAD_INPUT : BATCH_FAILED;
}

int batch_task_run(const vb_batch_manifest *m, size_t i, const char *exe, batch_worker *w,
                   batch_row *r)
{
    memset(r, 0, sizeof *r);
    r->task = i;
    const vb_batch_task *t = &m->tasks[i];
    const vb_batch_study *s = t->study >= 0 ? &m->studies[t->study] : NULL;
    char msg[1024] = "";
    double t0 = cli_now_s();
    char *model = NULL;
    precheck(t, msg, sizeof msg);
    if (msg[0])
        set_status(r, 2);
    else if (s && batch_study_write_model(m, t, &model, msg, sizeof msg) != 0)
        set_status(r, 2);
    else {
        char **argv = make_argv(exe, t, model ? model : t->input, s ? s->args : t->args,
                                s ? s->n_args : t->n_args, s != NULL);
        if (!argv) return VB_ENOMEM;
        int code = batch_spawn(exe, w, argv, &r->output, &r->output_len, msg, sizeof msg);
        free(argv);
        set_status(r, code < 0 ? 3 : code);
        if (model) unlink(model);
    }
    free(model);
    if (s) { /* the parameters always; the quantities when the command succeeded */
        int c = batch_study_collect(m, t, r->status == BATCH_OK ? r->output : NULL, r->output_len,
                                    r, msg, sizeof msg);
        if (c == -2) return VB_ENOMEM;
        if (c != 0) r->status = BATCH_BAD_INPUT;
        free(r->output);
        r->output = NULL;
        r->output_len = 0;
    }
    if (r->status == BATCH_OK) msg[0] = '\0';
    if (!r->output && !(r->output = vb_calloc(1, 1))) return VB_ENOMEM;
    if (!(r->message = vb_malloc(strlen(msg) + 1))) return VB_ENOMEM;
    strcpy(r->message, msg);
    r->seconds = cli_now_s() - t0;
    return 0;
}
