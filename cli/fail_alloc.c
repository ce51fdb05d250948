/*
 * fail_alloc.c: VIBRA_FAIL_ALLOC, a testing aid for the out-of-memory paths.
 *
 * Not for users: tests/cli/t_alloc.sh sets it to check that every allocation
 * of a command can fail cleanly (vibra/base/alloc.h has the injection).
 *
 *   VIBRA_FAIL_ALLOC=N     run the command once with its N-th counted
 *                          allocation failing (N = 0: none fails);
 *   VIBRA_FAIL_ALLOC=each  run it in this process again and again, failing
 *                          allocation 1, 2, ... until a run has no injected
 *                          failure (one process, so the loop stays fast under
 *                          AddressSanitizer, whose leak report at exit covers
 *                          every run);
 *   VIBRA_FAIL_ALLOC=each-sticky  the same, but every allocation after the
 *                          N-th fails too (vb_alloc_fail_at(N, 1)), so that
 *                          cleanup and error paths that allocate are tried.
 *
 * After each run one line goes to stderr: "vibra: alloc: run N: A
 * allocations, F failed, exit S". `each` runs in an empty working directory
 * (it refuses any other): after a run with an injected failure, every file
 * it left there is renamed NAME.run-N, so that the test can check that none
 * is a temporary file and each is whole, equal to the NAME of the final run.
 */
#define _POSIX_C_SOURCE 200809L
#include "fail_alloc.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/base/alloc.h"

/* Rename each entry NAME of the working directory that is not already a
 * NAME.run-K to NAME.run-N; with run = 0 only count the entries. */
static int set_aside(long run)
{
    DIR *d = opendir(".");
    if (!d) return -1;
    int count = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        count++;
        if (run == 0 || strstr(e->d_name, ".run-")) continue;
        char to[1024];
        snprintf(to, sizeof to, "%s.run-%ld", e->d_name, run);
        if (rename(e->d_name, to) != 0) count = -1;
    }
    closedir(d);
    return count;
}

static int run_once(int (*dispatch)(int, char **), int argc, char **argv, long n, int sticky)
{
    vb_alloc_fail_at(n, sticky);
    int s = dispatch(argc, argv);
    fflush(stdout);
    fprintf(stderr, "vibra: alloc: run %ld: %ld allocations, %ld failed, exit %d\n", n,
            vb_alloc_count(), vb_alloc_failed(), s);
    return s;
}

int cli_fail_alloc_run(int (*dispatch)(int, char **), int argc, char **argv)
{
    const char *v = getenv("VIBRA_FAIL_ALLOC");
    if (!v || !*v) return dispatch(argc, argv);
    int sticky = strcmp(v, "each-sticky") == 0;
    if (strcmp(v, "each") != 0 && !sticky) {
        char *end = NULL;
        errno = 0;
        long n = strtol(v, &end, 10);
        if (end == v || *end || errno || n < 0) {
            fprintf(stderr, "vibra: error: VIBRA_FAIL_ALLOC must be a count >= 0, 'each' or "
                            "'each-sticky'\n");
            return 2;
        }
        return run_once(dispatch, argc, argv, n, 0);
    }
    if (set_aside(0) != 0) {
        fprintf(stderr, "vibra: error: VIBRA_FAIL_ALLOC=each needs an empty working directory\n");
        return 2;
    }
    for (long n = 1;; n++) {
        int s = run_once(dispatch, argc, argv, n, sticky);
        if (vb_alloc_failed() == 0) return s;
        set_aside(n);
    }
}
