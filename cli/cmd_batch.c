/*
 * cmd_batch.c: `vibra batch MANIFEST`: run the tasks of a manifest (other
 * vibra commands on their inputs, parameter studies) with --jobs tasks at a
 * time, or across MPI ranks under mpirun, into one results table
 * (docs/batch.md).
 *
 * The manifest is read (vibra/io/batch_manifest.h), the output opened (with
 * --resume: the tasks it already holds are skipped), and the remaining tasks
 * handed out one at a time to threads that each run a child vibra process
 * (batch_run.c) and write its row atomically (batch_out.c). A task's bad
 * input or failure is its row's status, never the batch's: the batch exits 0
 * when every task ran, 2 for a bad manifest or a refused output, 3 when a
 * row could not be written.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "batch_out.h"
#include "batch_pool.h"
#include "cli.h"
#include "commands.h"
#include "progress_line.h"
#include "vibra/base/alloc.h"

static struct {
    double jobs;
    const char *out;
    const char *format;
    int resume, force, exec, fresh;
    const char *exe;
} opt;

static const cli_option options[] = {
    {"jobs", CLI_DOUBLE, &opt.jobs, "N", NULL,
     "tasks run at once on this machine or rank (default: the number of cores)"},
    {"out", CLI_STRING, &opt.out, "RESULTS", NULL,
     "results table (default: CSV on standard output, without --resume)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|jsonl|sqlite",
     "results format (default from the extension of --out: .csv, .jsonl, .db/.sqlite)"},
    {"resume", CLI_FLAG, &opt.resume, NULL, NULL,
     "go on with an existing RESULTS: skip the tasks it holds, cut an incomplete last row"},
    {"force", CLI_FLAG, &opt.force, NULL, NULL,
     "replace an existing RESULTS (without it, one is refused)"},
    {"fresh", CLI_FLAG, &opt.fresh, NULL, NULL,
     "run every task in a process of its own (default: the commands that keep no state, such as "
     "rspec, spectrum, modes, run one after another in long-lived worker processes)"},
    {"exec", CLI_FLAG, &opt.exec, NULL, NULL,
     "run every task as a new vibra program (implies --fresh; default for a task of its own: a "
     "fork of this process, without the start-up cost)"},
    {"vibra", CLI_STRING, &opt.exe, "PATH", NULL,
     "testing: the vibra executable of the workers and of --exec tasks (default this one)"},
};

/* Tasks running side by side share the cores: unless the user chose, each
 * task's OpenMP and BLAS threads are cores / jobs (at least 1). Set before
 * any thread starts; the workers and spawned tasks inherit it. */
static void share_threads(int jobs)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    long each = cores > jobs ? cores / jobs : 1;
    char v[32];
    snprintf(v, sizeof v, "%ld", each);
    setenv("OMP_NUM_THREADS", v, 0);
    setenv("OPENBLAS_NUM_THREADS", v, 0);
}

/* The checked options; -1 to go on, else an exit status. */
static int check_options(int *jobs, batch_format *fmt)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    if (isnan(opt.jobs))
        *jobs = cores > 0 ? (int)cores : 1;
    else if (opt.jobs < 1 || opt.jobs > 4096 || opt.jobs != floor(opt.jobs))
        return cli_fail(2, "batch: --jobs must be a whole number from 1 to 4096");
    else
        *jobs = (int)opt.jobs;
    const char *names[] = {"csv", "jsonl", "sqlite"};
    int f = -1;
    for (int i = 0; opt.format && i < 3; i++)
        if (strcmp(opt.format, names[i]) == 0) f = i;
    if (f < 0 && opt.out && (f = batch_format_of(opt.out)) < 0)
        return cli_fail(2,
                        "batch: --out '%s': give the format with --format csv|jsonl|sqlite "
                        "(or name the file .csv, .jsonl, .db)",
                        opt.out);
    if (f < 0) f = BATCH_CSV;
    if (!opt.out && (opt.resume || f == BATCH_SQLITE))
        return cli_fail(2, "batch: %s needs --out RESULTS",
                        opt.resume ? "--resume" : "sqlite output");
    if (opt.resume && opt.force) return cli_fail(2, "batch: give --resume or --force, not both");
    *fmt = (batch_format)f;
    return -1;
}

static int read_manifest(const char *path, vb_batch_manifest *m, int report)
{
    vb_error err;
    vb_error_clear(&err);
    if (vb_batch_manifest_read(path, m, &err) == VB_OK) return 0;
    return report ? cli_report(&err) : vb_status_exit_code(err.status);
}

/* Open the output and list the tasks it does not hold. */
static int setup(batch_ctx *c, batch_format fmt)
{
    char msg[1024];
    unsigned char *done = vb_calloc(c->m->n_tasks + 1, 1);
    if (!done) return cli_fail(1, "batch: out of memory");
    size_t n_done = 0;
    int s = batch_out_open(&c->out, opt.out ? opt.out : "-", fmt, c->m, opt.resume, opt.force, done,
                           &n_done, msg, sizeof msg);
    if (!s && !(c->todo = vb_malloc((c->m->n_tasks + 1) * sizeof *c->todo))) {
        snprintf(msg, sizeof msg, "out of memory");
        s = 1;
    }
    for (size_t i = 0; !s && i < c->m->n_tasks; i++)
        if (!done[i]) c->todo[c->n_todo++] = i;
    free(done);
    if (s) return cli_fail(s, "batch: %s", msg);
    c->n_total = c->m->n_tasks;
    return 0;
}

static void summary(const batch_ctx *c, double seconds)
{
    size_t skipped = c->n_total - c->n_todo;
    fprintf(stderr,
            "vibra: batch: %zu of %zu tasks run in %.1f s: %zu ok, %zu bad_input, %zu failed",
            c->n_done, c->n_todo, seconds, c->counts[BATCH_OK], c->counts[BATCH_BAD_INPUT],
            c->counts[BATCH_FAILED]);
    if (skipped) fprintf(stderr, " (%zu already in the results, skipped)", skipped);
    fputc('\n', stderr);
}

static void on_signal(int sig)
{
    (void)sig;
    batch_interrupted = 1;
}

/* SIGINT, SIGTERM, SIGHUP stop the batch cleanly (batch_pool.h). */
static void catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
}

static int run_all(batch_ctx *c, int jobs, int mpi)
{
    double t0 = cli_now_s();
    catch_signals();
    cli_progress_begin(&c->progress, "batch", (double)c->n_todo, "tasks");
    int s = mpi ? batch_mpi_run(c, jobs) : batch_pool_run(c, jobs);
    cli_progress_end(&c->progress);
    if (c->write_status) return cli_fail(c->write_status, "batch: %s", c->write_msg);
    summary(c, cli_now_s() - t0);
    if (batch_interrupted)
        return cli_fail(130, "batch: interrupted; %zu tasks not run ('--resume' runs them)",
                        c->n_todo - c->n_done);
    if (s) return cli_fail(1, "batch: could not run every task (out of memory or threads)");
    return c->n_done == c->n_todo ? 0 : 1;
}

/* 1 when a forked task could deadlock: AddressSanitizer's allocator (GCC 12)
 * does not take its locks around fork(), so a child forked while another
 * thread (a task thread, an MPI progress thread) held one of them blocks on
 * its first allocation. Glibc's malloc resets its locks in the child. Under
 * ASan every task is therefore spawned (--exec). */
static int fork_unsafe(void)
{
#if defined(__SANITIZE_ADDRESS__)
    return 1;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    return 1;
#else
    return 0;
#endif
#else
    return 0;
#endif
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.jobs = NAN;
    opt.exe = NULL;
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_batch, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "batch: give one MANIFEST (see 'vibra batch --help')");
    int jobs = 1;
    batch_format fmt = BATCH_CSV;
    if ((s = check_options(&jobs, &fmt)) >= 0) return s;
    vb_batch_manifest m;
    batch_ctx c;
    memset(&c, 0, sizeof c);
    pthread_mutex_init(&c.lock, NULL);
    c.m = &m;
    const char *self = opt.exe ? opt.exe : "/proc/self/exe";
    c.exe = opt.exec || fork_unsafe() ? self : NULL;
    c.worker_exe = opt.exec || opt.fresh ? NULL : self;
    share_threads(jobs);
    c.exchange = batch_local_exchange;
    int mpi = batch_mpi_launched(), rank = 0, size = 1;
    char msg[512];
    if (mpi && (s = batch_mpi_init(&rank, &size, msg, sizeof msg)))
        return cli_fail(s, "batch: %s", msg);
    c.rank = rank;
    s = read_manifest(pos[0], &m, rank == 0);
    int have_m = s == 0;
    if (!s && rank == 0) s = setup(&c, fmt);
    if (mpi) s = batch_mpi_agree(s);
    if (!s) s = rank == 0 ? run_all(&c, jobs, mpi) : batch_mpi_run(&c, jobs);
    if (batch_out_close(c.out) != 0 && !s) /* before the manifest it points into */
        s = cli_fail(3, "batch: writing '%s' failed at the end: %s", opt.out ? opt.out : "-",
                     strerror(errno));
    if (have_m) vb_batch_manifest_free(&m);
    free(c.todo);
    pthread_mutex_destroy(&c.lock);
    if (mpi) batch_mpi_finalize();
    return s;
}

const cli_command cmd_batch = {
    .name = "batch",
    .run = run,
    .summary = "run many tasks (commands on inputs, parameter studies) into one results table",
    .usage = "MANIFEST [--jobs N] [--out RESULTS] [--format csv|jsonl|sqlite] [--resume | --force]",
    .details = "MANIFEST: CSV with the header id,command,input,options, or YAML with\n"
               "tasks: [{id, command, input, options}] and/or study: {id, command, template,\n"
               "parameters, sampling: grid|lhs|monte-carlo, samples, seed, collect}. Each task\n"
               "runs as its own vibra process; its row (id, command, input, status ok |\n"
               "bad_input | failed, exit_code, message, seconds, study columns, output) is\n"
               "written atomically when it ends, so --resume after an interruption runs only\n"
               "the tasks missing. Under mpirun the ranks share the tasks (rank 0 writes).\n"
               "See docs/batch.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
