/*
 * bench_model_read.c: reading large models: a 100 000-DOF lumped YAML model
 * (a chain and a 2-D grid of masses and springs) and the Matrix Market files
 * of the same grid.
 *
 * usage: bench_model_read [N] [--dir DIR] [--yaml-only]
 * Writes into DIR (default: a temporary folder, removed afterwards unless
 * --dir is given) chain.yaml (N DOFs, springs to the next and the first to
 * ground), grid.yaml (an r×c grid with r·c >= N, springs to the right and
 * below, the first row to ground), grid-K.mtx, grid-M.mtx and grid-mtx.yaml
 * (the grid as matrices: over the same DOFs). High-entropy masses 1.3..9.7 kg
 * and stiffnesses 1.1e3..8.9e4 N/m, seed 2385. Prints, one per line, best of
 * three runs:
 *   chain_yaml_s, grid_yaml_s   vb_model_read_yaml (parse, DOF lookups, validation)
 *   mtx_s, mtx_MB_s             vb_matrix_market_read of grid-K.mtx (its size / time)
 *   grid_mtx_yaml_s             vb_model_read_yaml of grid-mtx.yaml (K and M read,
 *                               names, mass checks)
 * bench/model_read.sh runs it beside scipy.io.mmread (bench/mmread_scipy.py).
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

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

static FILE *open_in(const char *dir, const char *name, char *path, size_t n)
{
    snprintf(path, n, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    return f;
}

static void write_chain(const char *dir, size_t n)
{
    char path[1024];
    FILE *f = open_in(dir, "chain.yaml", path, sizeof path);
    unsigned long long seed = 2385;
    fprintf(f, "name: chain of %zu masses\nmasses:\n", n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "  - {dof: x%zu, m: %.6g}\n", i + 1, 1.3 + 8.4 * rnd(&seed));
    fprintf(f, "springs:\n  - {between: [ground, x1], k: 5.5e4}\n");
    for (size_t i = 1; i < n; i++)
        fprintf(f, "  - {between: [x%zu, x%zu], k: %.6g}\n", i, i + 1, 1.1e3 + 8.79e4 * rnd(&seed));
    fclose(f);
}

/* The grid's springs as (a, b, k) with a = -1 for ground, in a fixed order. */
typedef struct spring {
    long a, b;
    double k;
} spring;

static size_t grid_springs(size_t rows, size_t cols, spring *s, double *m)
{
    unsigned long long seed = 4711;
    size_t ns = 0;
    for (size_t i = 0; i < rows * cols; i++)
        m[i] = 1.3 + 8.4 * rnd(&seed);
    for (size_t r = 0; r < rows; r++)
        for (size_t c = 0; c < cols; c++) {
            long d = (long)(r * cols + c);
            if (r == 0) s[ns++] = (spring){-1, d, 5.5e4};
            if (c + 1 < cols) s[ns++] = (spring){d, d + 1, 1.1e3 + 8.79e4 * rnd(&seed)};
            if (r + 1 < rows) s[ns++] = (spring){d, d + (long)cols, 1.1e3 + 8.79e4 * rnd(&seed)};
        }
    return ns;
}

static void write_grid(const char *dir, size_t rows, size_t cols)
{
    size_t n = rows * cols;
    spring *s = malloc(3 * n * sizeof *s);
    double *m = malloc(n * sizeof *m), *kd = calloc(n, sizeof *kd);
    size_t ns = grid_springs(rows, cols, s, m);
    char path[1024];
    FILE *f = open_in(dir, "grid.yaml", path, sizeof path);
    fprintf(f, "name: %zu x %zu grid of masses\nmasses:\n", rows, cols);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "  - {dof: n%zu_%zu, m: %.17g}\n", i / cols, i % cols, m[i]);
    fprintf(f, "springs:\n");
    for (size_t i = 0; i < ns; i++) {
        if (s[i].a < 0)
            fprintf(f, "  - {between: [ground, n%zu_%zu], k: %.17g}\n", (size_t)s[i].b / cols,
                    (size_t)s[i].b % cols, s[i].k);
        else
            fprintf(f, "  - {between: [n%zu_%zu, n%zu_%zu], k: %.17g}\n", (size_t)s[i].a / cols,
                    (size_t)s[i].a % cols, (size_t)s[i].b / cols, (size_t)s[i].b % cols, s[i].k);
    }
    fclose(f);
    /* the same grid as matrices: K's lower triangle column by column */
    size_t nnz = n;
    for (size_t i = 0; i < ns; i++) {
        if (s[i].a >= 0) kd[s[i].a] += s[i].k, nnz++;
        kd[s[i].b] += s[i].k;
    }
    f = open_in(dir, "grid-K.mtx", path, sizeof path);
    fprintf(f, "%%%%MatrixMarket matrix coordinate real symmetric\n%zu %zu %zu\n", n, n, nnz);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%zu %zu %.17g\n", i + 1, i + 1, kd[i]);
    for (size_t i = 0; i < ns; i++)
        if (s[i].a >= 0) fprintf(f, "%ld %ld %.17g\n", s[i].b + 1, s[i].a + 1, -s[i].k);
    fclose(f);
    f = open_in(dir, "grid-M.mtx", path, sizeof path);
    fprintf(f, "%%%%MatrixMarket matrix coordinate real symmetric\n%zu %zu %zu\n", n, n, n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%zu %zu %.17g\n", i + 1, i + 1, m[i]);
    fclose(f);
    f = open_in(dir, "grid-names.txt", path, sizeof path);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "n%zu_%zu\n", i / cols, i % cols);
    fclose(f);
    f = open_in(dir, "grid-mtx.yaml", path, sizeof path);
    fprintf(f, "matrices: {k: grid-K.mtx, m: grid-M.mtx, dofs: grid-names.txt}\n");
    fclose(f);
    free(s);
    free(m);
    free(kd);
}

static double best_yaml(const char *dir, const char *name, size_t want)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    double best = INFINITY;
    for (int run = 0; run < 3; run++) {
        vb_model *model = NULL;
        vb_error err;
        double t0 = now_s();
        int s = vb_model_read_yaml(path, &model, &err);
        double t = now_s() - t0;
        if (s || model->n_dofs != want) {
            fprintf(stderr, "bench_model_read: %s: %s\n", path, s ? err.message : "wrong size");
            exit(1);
        }
        vb_model_free(model);
        best = fmin(best, t);
    }
    return best;
}

static double best_mtx(const char *path, size_t want)
{
    double best = INFINITY;
    for (int run = 0; run < 3; run++) {
        vb_csc *a = NULL;
        vb_error err;
        double t0 = now_s();
        int s = vb_matrix_market_read(path, &a, NULL, &err);
        double t = now_s() - t0;
        if (s || a->n_rows != want) {
            fprintf(stderr, "bench_model_read: %s: %s\n", path, s ? err.message : "wrong size");
            exit(1);
        }
        vb_csc_free(a);
        best = fmin(best, t);
    }
    return best;
}

int main(int argc, char **argv)
{
    size_t n = 100000;
    const char *dir = NULL;
    int yaml_only = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--dir") == 0 && i + 1 < argc)
            dir = argv[++i];
        else if (strcmp(argv[i], "--yaml-only") == 0)
            yaml_only = 1;
        else
            n = (size_t)strtoul(argv[i], NULL, 10);
    }
    char tmp[] = "/tmp/bench-model-read-XXXXXX";
    int own = !dir;
    if (own && !(dir = mkdtemp(tmp))) {
        perror("mkdtemp");
        return 1;
    }
    size_t rows = (size_t)floor(sqrt((double)n)), cols = (n + rows - 1) / rows;
    bench_cpu_print(stdout);
    write_chain(dir, n);
    write_grid(dir, rows, cols);
    printf("n %zu\ngrid %zu x %zu\n", n, rows, cols);
    printf("chain_yaml_s %.4f\n", best_yaml(dir, "chain.yaml", n));
    printf("grid_yaml_s %.4f\n", best_yaml(dir, "grid.yaml", rows * cols));
    if (!yaml_only) {
        char path[1024];
        snprintf(path, sizeof path, "%s/grid-K.mtx", dir);
        struct stat st;
        stat(path, &st);
        double t = best_mtx(path, rows * cols);
        printf("mtx_bytes %lld\nmtx_s %.4f\nmtx_MB_s %.1f\n", (long long)st.st_size, t,
               (double)st.st_size / t / 1e6);
        printf("grid_mtx_yaml_s %.4f\n", best_yaml(dir, "grid-mtx.yaml", rows * cols));
    }
    if (own) {
        static const char *const files[] = {"chain.yaml", "grid.yaml",      "grid-K.mtx",
                                            "grid-M.mtx", "grid-names.txt", "grid-mtx.yaml"};
        for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
            char path[1024];
            snprintf(path, sizeof path, "%s/%s", dir, files[i]);
            unlink(path);
        }
        rmdir(dir);
    }
    return 0;
}
