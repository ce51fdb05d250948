/*
 * bench_json_output.c: where the time of `vibra modes MODEL --format json`
 * goes, phase by phase (issue 15, item 5: JSON output at 3x).
 *
 *   bench_json_output MODEL OUT [--repeat R]
 *
 * Runs the phases of the command as the CLI does (read the YAML model,
 * assemble, vb_modal_solve, vb_modes_write_json into the file OUT: fopen,
 * write, fclose, the "output phase"), then, as the bound the command cannot
 * beat, the dense eigensolver alone on the same matrices: the LAPACK routine
 * vibra picks for them (dstevd for a tridiagonal mass-scaled K, dsyevd for
 * another one with a diagonal M, dsygvd for a full M), and dsygvd and
 * dsyevr on the same pair for comparison. Each phase prints
 *
 *   phase NAME wall_s cpu_s
 *
 * best of R runs (default 3) of wall (CLOCK_MONOTONIC) and process CPU
 * seconds (CLOCK_PROCESS_CPUTIME_ID: all threads, the kernel's share
 * included, so it stays meaningful on a shared machine). Uses only the
 * public API that existed before issue 15 so that bench/json_output.sh can
 * build this very file against the library of an older commit.
 */
#define _POSIX_C_SOURCE 200809L
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_cpu.h"
#include "vibra/io/model_io.h"
#include "vibra/modal/modal.h"
#include "vibra/model/system.h"
#include "vibra/write/modal_write.h"

typedef struct stamp {
    double wall, cpu;
} stamp;

static stamp now(void)
{
    struct timespec w, c;
    clock_gettime(CLOCK_MONOTONIC, &w);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c);
    stamp s = {(double)w.tv_sec + 1e-9 * (double)w.tv_nsec,
               (double)c.tv_sec + 1e-9 * (double)c.tv_nsec};
    return s;
}

typedef struct best {
    double wall, cpu;
} best;

static void keep(best *b, stamp t0)
{
    stamp t1 = now();
    if (t1.wall - t0.wall < b->wall) b->wall = t1.wall - t0.wall;
    if (t1.cpu - t0.cpu < b->cpu) b->cpu = t1.cpu - t0.cpu;
}

static void report(const char *name, const best *b)
{
    printf("phase %s %.4f %.4f\n", name, b->wall, b->cpu);
}

static int is_diagonal(size_t n, const double *A)
{
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            if (i != j && A[j * n + i] != 0.0) return 0;
    return 1;
}

static int is_tridiagonal(size_t n, const double *A)
{
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            if ((i > j + 1 || j > i + 1) && A[j * n + i] != 0.0) return 0;
    return 1;
}

/* The LAPACK routines alone on (K, M): the one vibra picks, and the general ones. */
static int eig_alone(const vb_system *sys, int repeat)
{
    size_t n = sys->n;
    int N = (int)n, diag = is_diagonal(n, sys->M);
    double *A = malloc(n * n * sizeof *A), *B = malloc(n * n * sizeof *B);
    double *Z = malloc(n * n * sizeof *Z), *w = malloc(n * sizeof *w);
    double *e = malloc(n * sizeof *e), *s = malloc(n * sizeof *s);
    lapack_int *isuppz = malloc(2 * n * sizeof *isuppz), m = 0;
    if (!A || !B || !Z || !w || !e || !s || !isuppz) return 1;
    if (diag)
        for (size_t i = 0; i < n; i++)
            s[i] = 1.0 / sqrt(sys->M[i * n + i]);
    int tri = diag && is_tridiagonal(n, sys->K);
    best picked = {1e30, 1e30}, gv = {1e30, 1e30}, evr = {1e30, 1e30};
    int info = 0;
    for (int r = 0; r < repeat && !info; r++) {
        stamp t0 = now();
        if (tri) {
            for (size_t i = 0; i < n; i++)
                w[i] = s[i] * sys->K[i * n + i] * s[i];
            for (size_t i = 0; i + 1 < n; i++)
                e[i] = s[i + 1] * sys->K[i * n + i + 1] * s[i];
            info = LAPACKE_dstevd(LAPACK_COL_MAJOR, 'V', N, w, e, Z, N);
        } else if (diag) {
            for (size_t j = 0; j < n; j++)
                for (size_t i = 0; i < n; i++)
                    Z[j * n + i] = s[i] * sys->K[j * n + i] * s[j];
            info = LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'V', 'L', N, Z, N, w);
        } else {
            memcpy(Z, sys->K, n * n * sizeof *Z);
            memcpy(B, sys->M, n * n * sizeof *B);
            info = LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'L', N, Z, N, B, N, w);
        }
        keep(&picked, t0);
        t0 = now();
        memcpy(Z, sys->K, n * n * sizeof *Z);
        memcpy(B, sys->M, n * n * sizeof *B);
        info |= LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'L', N, Z, N, B, N, w);
        keep(&gv, t0);
        t0 = now();
        memcpy(A, sys->K, n * n * sizeof *A);
        memcpy(B, sys->M, n * n * sizeof *B);
        /* dsyevr has no generalised form: Cholesky-reduce as dsygv does, then solve */
        info |= LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', N, B, N);
        info |= LAPACKE_dsygst(LAPACK_COL_MAJOR, 1, 'L', N, A, N, B, N);
        info |= LAPACKE_dsyevr(LAPACK_COL_MAJOR, 'V', 'A', 'L', N, A, N, 0, 0, 0, 0, 0, &m, w, Z,
                               N, isuppz);
        keep(&evr, t0);
    }
    printf("eig_picked %s\n", tri ? "dstevd" : diag ? "dsyevd" : "dsygvd");
    report("eig_picked", &picked);
    report("eig_dsygvd", &gv);
    report("eig_dsyevr", &evr);
    free(A), free(B), free(Z), free(w), free(e), free(s), free(isuppz);
    if (info) fprintf(stderr, "bench_json_output: LAPACK info %d\n", (int)info);
    return info != 0;
}

int main(int argc, char **argv)
{
    bench_cpu_print(stdout);
    if (argc < 3) {
        fprintf(stderr, "usage: bench_json_output MODEL OUT [--repeat R]\n");
        return 2;
    }
    int repeat = argc > 4 && strcmp(argv[3], "--repeat") == 0 ? atoi(argv[4]) : 3;
    if (repeat < 1) repeat = 1;
    best rd = {1e30, 1e30}, as = {1e30, 1e30}, mo = {1e30, 1e30}, js = {1e30, 1e30};
    int status = 0;
    vb_system keep_sys;
    int kept = 0;
    for (int r = 0; r < repeat && !status; r++) {
        vb_error err;
        vb_error_clear(&err);
        vb_model *model = NULL;
        vb_system sys;
        vb_modes modes;
        stamp t0 = now();
        if (vb_model_read_yaml(argv[1], &model, &err)) goto fail;
        keep(&rd, t0);
        t0 = now();
        if (vb_model_assemble(model, &sys, &err)) goto fail;
        keep(&as, t0);
        t0 = now();
        vb_modal_opts mo_opts = vb_modal_opts_default();
        if (vb_modal_solve(&sys, &mo_opts, &modes, &err)) goto fail;
        keep(&mo, t0);
        t0 = now();
        FILE *f = fopen(argv[2], "w");
        if (!f) goto fail;
        int ws = vb_modes_write_json(f, model, &modes);
        if (fclose(f) || ws) {
            fprintf(stderr, "bench_json_output: writing '%s' failed (%d)\n", argv[2], ws);
            status = 1;
        }
        keep(&js, t0);
        vb_modes_free(&modes);
        if (!kept)
            keep_sys = sys, kept = 1;
        else
            vb_system_free(&sys);
        vb_model_free(model);
        continue;
    fail:
        fprintf(stderr, "bench_json_output: %s\n", err.message);
        vb_model_free(model);
        status = 1;
    }
    if (status) return 1;
    printf("n %zu\n", keep_sys.n);
    report("read_yaml", &rd);
    report("assemble", &as);
    report("modal_solve", &mo);
    report("write_json", &js);
    status = eig_alone(&keep_sys, repeat);
    vb_system_free(&keep_sys);
    return status;
}
