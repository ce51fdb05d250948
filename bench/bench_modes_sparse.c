/*
 * bench_modes_sparse.c: the lowest 10 modes of a large 2-D lattice of masses
 * and springs, libvibra's sparse path against a raw ARPACK + CHOLMOD loop.
 *
 * usage: bench_modes_sparse P Q vibra|raw [RUNS]
 * The model: a P×Q lattice, masses m = 2 kg, springs k = 1e4 N/m to the four
 * neighbours, the edges held to ground (closed form ω² = (k/m)(4 sin²(iπ/(2(P+1)))
 * + 4 sin²(jπ/(2(Q+1))))). One method per process, so the peak memory is that
 * method's. Prints, one per line:
 *   n <DOFs>, nnz_K <stored entries>, sigma <shift>
 *   assemble_s <vb_model_assemble_sparse>            (vibra only)
 *   solve_s <best of RUNS: the 10 modes from the assembled matrices>
 *   solve_cpu_s <processor time of that best run, all threads>
 *   factor_bytes <the factor of K − σM>
 *   max_rel_err <largest |f − f_exact| / f_exact over the 10>
 *   rss_before_bytes <resident memory before the solves (model and matrices)>
 *   maxrss_bytes <peak resident memory of the process>
 *   lambda_1 .. lambda_10 <the eigenvalues, rad²/s², as computed (%.17g)>
 * The raw loop is what vibra's path reduces to, written directly: one
 * cholmod_l_analyze + cholmod_l_factorize (supernodal LLᵀ) of K − σM, then
 * dsaupd/dseupd (mode 3, ncv 30 and tol 1e-12 as vibra's defaults) with cholmod_l_solve2 and the
 * CSC product by M; σ the same as vibra's, and the same start vector (vibra's fixed
 * pseudo-random vector through OP, start_vector below), so both do the same
 * iterations: ARPACK's own random start would converge in a different number of
 * restarts by luck (46 against 57 solves on the 316 x 317 lattice) and the ratio
 * would measure that, not the overhead.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include <arpack/arpack.h>
#include <suitesparse/cholmod.h>

#include "bench_cpu.h"
#include "vibra/vibra.h"

#define NEV 10
#define NCV 30 /* vibra's default for 10 modes, max(3N, 20) */
#define PI  3.14159265358979323846
#define TOL 1e-12 /* vibra's default ARPACK tolerance */

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Processor time of the process (all threads), s. */
static double cpu_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Resident bytes now (/proc/self/statm), 0 if unknown. */
static long rss_now(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    long size = 0, res = 0;
    if (f && fscanf(f, "%ld %ld", &size, &res) != 2) res = 0;
    if (f) fclose(f);
    return res * sysconf(_SC_PAGESIZE);
}

static vb_model *lattice(size_t p, size_t q, double k, double m)
{
    vb_model *model = vb_model_create("bench lattice");
    char name[32];
    for (size_t i = 0; i < p; i++)
        for (size_t j = 0; j < q; j++) {
            snprintf(name, sizeof name, "n%zu_%zu", i, j);
            if (vb_model_add_dof(model, name, VB_DOF_TRANSLATION, m, 0, NULL, NULL)) exit(1);
        }
    for (size_t i = 0; i < p; i++)
        for (size_t j = 0; j < q; j++) {
            long a = (long)(i * q + j);
            long r = i + 1 < p ? (long)((i + 1) * q + j) : VB_GROUND;
            long u = j + 1 < q ? a + 1 : VB_GROUND;
            vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, a, r, k, 0, 0, NULL);
            vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, a, u, k, 0, 0, NULL);
            if (i == 0)
                vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, a, VB_GROUND, k, 0, 0, NULL);
            if (j == 0)
                vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, a, VB_GROUND, k, 0, 0, NULL);
        }
    return model;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Largest relative error of the lowest NEV frequencies (from λ) against the closed form. */
static double max_rel_err(size_t p, size_t q, double k, double m, const double *lambda)
{
    double *l = malloc(p * q * sizeof *l), e = 0;
    for (size_t i = 1; i <= p; i++)
        for (size_t j = 1; j <= q; j++) {
            double a = sin((double)i * PI / (2.0 * (double)(p + 1)));
            double b = sin((double)j * PI / (2.0 * (double)(q + 1)));
            l[(i - 1) * q + j - 1] = k / m * 4 * (a * a + b * b);
        }
    qsort(l, p * q, sizeof *l, cmp);
    double s[NEV];
    memcpy(s, lambda, sizeof s);
    qsort(s, NEV, sizeof *s, cmp);
    for (int j = 0; j < NEV; j++)
        e = fmax(e, fabs(sqrt(s[j]) - sqrt(l[j])) / sqrt(l[j]));
    free(l);
    return e;
}

static cholmod_sparse view(const vb_csc *a)
{
    cholmod_sparse s;
    memset(&s, 0, sizeof s);
    s.nrow = a->n_rows, s.ncol = a->n_cols, s.nzmax = a->nnz;
    s.p = a->colptr, s.i = a->rowind, s.x = a->values;
    s.stype = 1, s.itype = CHOLMOD_LONG, s.xtype = CHOLMOD_REAL, s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1, s.packed = 1;
    return s;
}

/* vibra's start vector before OP (src/modal/modes_sparse.c, lanczos_run): xorshift64*
 * from a fixed seed, uniform in [-1, 1). */
static void start_vector(size_t n, double *r)
{
    unsigned long long seed = 0x9e3779b97f4a7c15ull;
    for (size_t i = 0; i < n; i++) {
        seed ^= seed >> 12, seed ^= seed << 25, seed ^= seed >> 27;
        r[i] = (double)((seed * 2685821657736338717ull) >> 11) * 0x1.0p-52 - 1.0;
    }
}

/* The raw loop: returns the time; lambda gets the NEV eigenvalues. */
static double raw_modes(const vb_sparse_system *sys, double sigma, double *lambda, size_t *fbytes)
{
    double t0 = now_s();
    cholmod_common c;
    cholmod_l_start(&c);
    c.supernodal = CHOLMOD_SUPERNODAL;
    cholmod_sparse K = view(sys->K), M = view(sys->M);
    double one[2] = {1, 0}, ms[2] = {-sigma, 0};
    cholmod_sparse *A = cholmod_l_add(&K, &M, one, ms, 1, 1, &c);
    cholmod_factor *L = cholmod_l_analyze(A, &c);
    cholmod_l_factorize(A, L, &c);
    if (c.status != CHOLMOD_OK) exit(2);
    *fbytes = 8 * (L->xsize + L->ssize);
    double t_factor = now_s() - t0;
    long ops = 0;
    a_int n = (a_int)sys->n, ido = 0, info = 1, iparam[11] = {0}, ipntr[14] = {0};
    a_int lworkl = NCV * (NCV + 8), select[NCV];
    double *resid = calloc((size_t)n, 8), *v = calloc((size_t)n * NCV, 8);
    double *workd = calloc(3 * (size_t)n, 8), *workl = calloc((size_t)lworkl, 8);
    double *z = calloc((size_t)n * NEV, 8), *tmp = calloc((size_t)n, 8);
    iparam[0] = 1, iparam[2] = 1000, iparam[6] = 3;
    cholmod_dense *X = NULL, *Y = NULL, *E = NULL, B;
    memset(&B, 0, sizeof B);
    B.nrow = (size_t)n, B.ncol = 1, B.nzmax = (size_t)n, B.d = (size_t)n;
    B.xtype = CHOLMOD_REAL, B.dtype = CHOLMOD_DOUBLE;
    start_vector(sys->n, resid); /* resid = OP r, as vibra */
    vb_csc_matvec(sys->M, resid, tmp);
    B.x = tmp;
    cholmod_l_solve2(CHOLMOD_A, L, &B, NULL, &X, NULL, &Y, &E, &c);
    memcpy(resid, X->x, (size_t)n * 8);
    ops++;
    for (;;) {
        dsaupd_c(&ido, "G", n, "LM", NEV, TOL, resid, NCV, v, n, iparam, ipntr, workd, workl,
                 lworkl, &info);
        double *x = workd + ipntr[0] - 1, *y = workd + ipntr[1] - 1;
        if (ido == -1 || ido == 1) {
            if (ido == -1) vb_csc_matvec(sys->M, x, tmp);
            B.x = ido == -1 ? tmp : workd + ipntr[2] - 1;
            cholmod_l_solve2(CHOLMOD_A, L, &B, NULL, &X, NULL, &Y, &E, &c);
            ops++;
            memcpy(y, X->x, (size_t)n * 8);
        } else if (ido == 2) {
            vb_csc_matvec(sys->M, x, y);
        } else {
            break;
        }
    }
    if (info != 0) exit(3);
    dseupd_c(1, "A", select, lambda, z, n, sigma, "G", n, "LM", NEV, TOL, resid, NCV, v, n, iparam,
             ipntr, workd, workl, lworkl, &info);
    if (info != 0) exit(4);
    double t = now_s() - t0;
    fprintf(stderr, "raw: factor %.3f s, %ld solves, %ld restarts, total %.3f s\n", t_factor, ops,
            (long)iparam[2], t);
    cholmod_l_free_dense(&X, &c), cholmod_l_free_dense(&Y, &c), cholmod_l_free_dense(&E, &c);
    cholmod_l_free_factor(&L, &c), cholmod_l_free_sparse(&A, &c), cholmod_l_finish(&c);
    free(resid), free(v), free(workd), free(workl), free(z), free(tmp);
    return t;
}

int main(int argc, char **argv)
{
    bench_cpu_print(stdout);
    if (argc < 4) {
        fprintf(stderr, "usage: bench_modes_sparse P Q vibra|raw [RUNS]\n");
        return 2;
    }
    size_t p = (size_t)atol(argv[1]), q = (size_t)atol(argv[2]);
    int raw = strcmp(argv[3], "raw") == 0, runs = argc > 4 ? atoi(argv[4]) : 3;
    const double k = 1e4, m = 2.0;
    vb_model *model = lattice(p, q, k, m);
    vb_sparse_system sys;
    vb_error err;
    double t0 = now_s();
    if (vb_model_assemble_sparse(model, &sys, &err)) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    double t_asm = now_s() - t0;
    vb_modes_sparse_opts o = vb_modes_sparse_opts_default();
    o.n_modes = NEV;
    double best = 1e300, best_cpu = 0, lambda[NEV], sigma = 0;
    long rss0 = rss_now(); /* model and matrices built: the solve's memory comes on top */
    size_t fbytes = 0;
    for (int r = 0; r < runs && !raw; r++) {
        vb_modes_sparse res;
        double c0 = cpu_s();
        t0 = now_s();
        if (vb_modes_sparse_solve(&sys, &o, &res, &err)) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
        double t = now_s() - t0, c = cpu_s() - c0;
        if (t < best) best = t, best_cpu = c;
        fprintf(stderr, "vibra: %zu solves, %zu restarts, %.3f s\n", res.op_applications,
                res.iterations, now_s() - t0);
        sigma = res.sigma;
        memcpy(lambda, res.lambda, sizeof lambda);
        fbytes = res.factor_bytes;
        vb_modes_sparse_free(&res);
    }
    if (raw) {
        /* vibra's shift: -shift_rel times the Gershgorin bound 8k/m of this lattice */
        sigma = -vb_modes_sparse_opts_default().shift_rel * 8.0 * k / m;
        for (int r = 0; r < runs; r++) {
            double c0 = cpu_s(), t = raw_modes(&sys, sigma, lambda, &fbytes);
            if (t < best) best = t, best_cpu = cpu_s() - c0;
        }
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("n %zu\nnnz_K %zu\nsigma %.17g\nrss_before_bytes %ld\n", sys.n, sys.K->nnz, sigma, rss0);
    if (!raw) printf("assemble_s %.6f\n", t_asm);
    printf("solve_s %.6f\nsolve_cpu_s %.6f\nfactor_bytes %zu\nmax_rel_err %.3g\nmaxrss_bytes %ld\n",
           best, best_cpu, fbytes, max_rel_err(p, q, k, m, lambda), ru.ru_maxrss * 1024L);
    for (int j = 0; j < NEV; j++)
        printf("lambda_%d %.17g\n", j + 1, lambda[j]);
    vb_sparse_system_free(&sys);
    vb_model_free(model);
    return 0;
}
