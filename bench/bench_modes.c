/*
 * bench_modes.c: modal analysis of fixed-free chains, libvibra vs raw LAPACK.
 *
 * usage: bench_modes N [--yaml FILE] [--raw FILE]
 * Builds a fixed-free chain of N DOFs with random masses (1..10 kg) and
 * stiffnesses (1e3..1e5 N/m), seed 2385. Prints, one per line,
 *   lib_s <best of runs: vb_model_assemble + vb_modal_solve>
 *   dsygvd_s <best of runs: LAPACKE_dsygvd on the same dense K, M>
 *   dstevd_s <best of runs: LAPACKE_dstevd on the scaled tridiagonal (the raw call
 *            vibra's chain path makes)>
 * --yaml writes the model as a vibra YAML file; --raw writes "n" then the
 * diagonal masses and the K diagonal/off-diagonal for the SciPy script.
 */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_cpu.h"
#include "vibra/vibra.h"

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double rnd(unsigned long long *s)
{
    *s ^= *s >> 12, *s ^= *s << 25, *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
}

static vb_model *make_chain(size_t n, double *m, double *k)
{
    unsigned long long seed = 2385;
    vb_model *model = vb_model_create("bench chain");
    char name[32];
    for (size_t i = 0; i < n; i++) {
        m[i] = 1 + 9 * rnd(&seed);
        k[i] = 1e3 * (1 + 99 * rnd(&seed));
        snprintf(name, sizeof name, "x%zu", i + 1);
        vb_model_add_dof(model, name, VB_DOF_TRANSLATION, m[i], 0, NULL, NULL);
        vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, i ? (long)i - 1 : VB_GROUND, (long)i,
                             k[i], 0, 0, NULL);
    }
    return model;
}

static double time_lib(vb_model *model, int runs)
{
    double best = 1e300;
    for (int r = 0; r < runs; r++) {
        vb_system sys;
        vb_modes modes;
        double t0 = now_s();
        if (vb_model_assemble(model, &sys, NULL) || vb_modal_solve(&sys, NULL, &modes, NULL))
            exit(1);
        best = fmin(best, now_s() - t0);
        vb_modes_free(&modes);
        vb_system_free(&sys);
    }
    return best;
}

static double time_dsygvd(size_t n, const double *m, const double *k, int runs)
{
    double *A = calloc(n * n, sizeof *A), *B = calloc(n * n, sizeof *B), *w = malloc(n * sizeof *w);
    double best = 1e300;
    for (int r = 0; r < runs; r++) {
        memset(A, 0, n * n * sizeof *A);
        memset(B, 0, n * n * sizeof *B);
        for (size_t i = 0; i < n; i++) {
            B[i * n + i] = m[i];
            A[i * n + i] = k[i] + (i + 1 < n ? k[i + 1] : 0);
            if (i + 1 < n) A[i * n + i + 1] = A[(i + 1) * n + i] = -k[i + 1];
        }
        double t0 = now_s();
        if (LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'L', (lapack_int)n, A, (lapack_int)n, B,
                           (lapack_int)n, w))
            exit(1);
        best = fmin(best, now_s() - t0);
    }
    free(A), free(B), free(w);
    return best;
}

static double time_dstevd(size_t n, const double *m, const double *k, int runs)
{
    double *d = malloc(n * sizeof *d), *e = malloc(n * sizeof *e), *Z = malloc(n * n * sizeof *Z);
    double best = 1e300;
    for (int r = 0; r < runs; r++) {
        for (size_t i = 0; i < n; i++) {
            d[i] = (k[i] + (i + 1 < n ? k[i + 1] : 0)) / m[i];
            if (i + 1 < n) e[i] = -k[i + 1] / sqrt(m[i] * m[i + 1]);
        }
        double t0 = now_s();
        if (LAPACKE_dstevd(LAPACK_COL_MAJOR, 'V', (lapack_int)n, d, e, Z, (lapack_int)n)) exit(1);
        best = fmin(best, now_s() - t0);
    }
    free(d), free(e), free(Z);
    return best;
}

static void write_yaml(const char *path, size_t n, const double *m, const double *k)
{
    FILE *f = fopen(path, "w");
    fprintf(f, "name: bench chain %zu\nmasses:\n", n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "  - {dof: x%zu, m: %.17g}\n", i + 1, m[i]);
    fprintf(f, "springs:\n");
    for (size_t i = 0; i < n; i++) {
        if (i == 0)
            fprintf(f, "  - {between: [ground, x1], k: %.17g}\n", k[0]);
        else
            fprintf(f, "  - {between: [x%zu, x%zu], k: %.17g}\n", i, i + 1, k[i]);
    }
    fclose(f);
}

static void write_raw(const char *path, size_t n, const double *m, const double *k)
{
    FILE *f = fopen(path, "w");
    fprintf(f, "%zu\n", n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%.17g %.17g\n", m[i], k[i]);
    fclose(f);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_modes N [--yaml FILE] [--raw FILE]\n");
        return 2;
    }
    size_t n = (size_t)strtoul(argv[1], NULL, 10);
    bench_cpu_print(stdout);
    double *m = malloc(n * sizeof *m), *k = malloc(n * sizeof *k);
    vb_model *model = make_chain(n, m, k);
    for (int i = 2; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--yaml") == 0) write_yaml(argv[i + 1], n, m, k);
        if (strcmp(argv[i], "--raw") == 0) write_raw(argv[i + 1], n, m, k);
    }
    int runs = n <= 500 ? 10 : 3;
    printf("lib_s %.6f\n", time_lib(model, runs));
    printf("dsygvd_s %.6f\n", time_dsygvd(n, m, k, runs));
    printf("dstevd_s %.6f\n", time_dstevd(n, m, k, runs));
    vb_model_free(model);
    free(m), free(k);
    return 0;
}
