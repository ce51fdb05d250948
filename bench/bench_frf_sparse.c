/*
 * bench_frf_sparse.c: the FRF of a large 2-D lattice of masses and springs at
 * many frequencies, one method per process (so that its peak memory is its
 * own): vibra's sparse direct path (vb_frf_sparse_eval, T threads), the raw
 * UMFPACK loop written directly (one umfpack_zl_symbolic, then
 * umfpack_zl_numeric + umfpack_zl_solve per frequency on a pattern built
 * once, one thread: what a caller of UMFPACK writes), or the sparse Newmark
 * step time (vb_transient_sparse_solve).
 *
 * The model (the same in frf_sparse_scipy.py): a P×Q lattice, m = 2 kg,
 * k = 1e4 N/m springs to the four neighbours, the edges held to ground
 * (K = kron(T_P, I) + kron(I, T_Q), T = k·tridiag(−1, 2, −1)), Rayleigh damping
 * C = 0.05 M + 1e-4 K; the force at DOF (P/3, Q/3) (index i·Q + j), the
 * response there. Frequencies: point s·STRIDE (s = 0, 1, ...) of the NF-point
 * grid linear in [0.1, 5] Hz (STRIDE 1: all NF).
 *
 * usage: bench_frf_sparse P Q NF lib|raw|newmark [--threads T] [--stride S] [--h FILE]
 *   (FILE: "f re im" per line, the H computed)
 * prints the cpu line, then "key value" lines: n, nnz_upper, frequencies,
 * method, threads, wall_s, cpu_s (process CPU time, all threads), per_freq_s,
 * maxrss_bytes (getrusage), load1 (the 1-minute load average at the start);
 * newmark: newmark_first20_s, newmark_step_s.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <suitesparse/umfpack.h>

#include "bench_cpu.h"
#include "vibra/vibra.h"

static double clock_s(clockid_t id)
{
    struct timespec t;
    clock_gettime(id, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double now_s(void)
{
    return clock_s(CLOCK_MONOTONIC);
}

static double load1(void)
{
    double l = -1;
    FILE *f = fopen("/proc/loadavg", "r");
    if (f && fscanf(f, "%lf", &l) != 1) l = -1;
    if (f) fclose(f);
    return l;
}

/* K (upper triangle, or full with full = 1) of the lattice. */
static vb_csc *lattice_k(size_t p, size_t q, double k, int full)
{
    size_t n = p * q, nt = 0;
    int64_t *r = malloc(5 * n * sizeof *r), *c = malloc(5 * n * sizeof *c);
    double *v = malloc(5 * n * sizeof *v);
    for (size_t i = 0; i < p; i++)
        for (size_t j = 0; j < q; j++) {
            int64_t a = (int64_t)(i * q + j);
            r[nt] = c[nt] = a, v[nt++] = 4 * k;
            if (j + 1 < q) r[nt] = a, c[nt] = a + 1, v[nt++] = -k;
            if (i + 1 < p) r[nt] = a, c[nt] = a + (int64_t)q, v[nt++] = -k;
        }
    size_t nu = nt;
    if (full) {
        r = realloc(r, 2 * nt * sizeof *r), c = realloc(c, 2 * nt * sizeof *c);
        v = realloc(v, 2 * nt * sizeof *v);
        for (size_t t = 0; t < nu; t++)
            if (r[t] != c[t]) r[nt] = c[t], c[nt] = r[t], v[nt++] = v[t];
    }
    vb_csc *out = NULL;
    if (vb_csc_from_triplets(n, n, !full, nt, r, c, v, &out, NULL)) exit(1);
    free(r), free(c), free(v);
    return out;
}

static vb_csc *diag(size_t n, double m)
{
    int64_t *r = malloc(n * sizeof *r);
    double *v = malloc(n * sizeof *v);
    for (size_t i = 0; i < n; i++)
        r[i] = (int64_t)i, v[i] = m;
    vb_csc *out = NULL;
    if (vb_csc_from_triplets(n, n, 1, n, r, r, v, &out, NULL)) exit(1);
    free(r), free(v);
    return out;
}

/* The raw loop: Z on K's full pattern (M diagonal, inside it), values per frequency. */
static void raw_loop(const vb_csc *Kf, double m, double a, double b, size_t nf, const double *f,
                     size_t in, double *hre, double *him)
{
    size_t n = Kf->n_cols, nnz = Kf->nnz;
    double *ax = malloc(nnz * sizeof *ax), *az = malloc(nnz * sizeof *az);
    double *br = calloc(n, sizeof *br), *bi = calloc(n, sizeof *bi);
    double *xr = malloc(n * sizeof *xr), *xi = malloc(n * sizeof *xi);
    br[in] = 1;
    double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
    umfpack_zl_defaults(control);
    control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    void *sym = NULL, *num = NULL;
    umfpack_zl_symbolic((long)n, (long)n, Kf->colptr, Kf->rowind, NULL, NULL, &sym, control, info);
    for (size_t k = 0; k < nf; k++) {
        double w = 2 * 3.14159265358979323846 * f[k];
        for (size_t j = 0; j < n; j++)
            for (int64_t p = Kf->colptr[j]; p < Kf->colptr[j + 1]; p++) {
                double kv = Kf->values[p], mv = Kf->rowind[p] == (int64_t)j ? m : 0;
                ax[p] = kv - w * w * mv;
                az[p] = w * (a * mv + b * kv);
            }
        umfpack_zl_numeric(Kf->colptr, Kf->rowind, ax, az, sym, &num, control, info);
        umfpack_zl_solve(UMFPACK_A, Kf->colptr, Kf->rowind, ax, az, xr, xi, br, bi, num, control,
                         info);
        umfpack_zl_free_numeric(&num);
        hre[k] = xr[in], him[k] = xi[in];
    }
    umfpack_zl_free_symbolic(&sym);
    free(ax), free(az), free(br), free(bi), free(xr), free(xi);
}

static int count_sink(void *user, double t, size_t n, const double *x, const double *v,
                      const double *acc)
{
    (void)t, (void)n, (void)x, (void)v, (void)acc;
    ++*(size_t *)user;
    return 0;
}

/* Wall time of a sparse Newmark run of `steps` steps (harmonic force at in). */
static double newmark(const vb_sparse_system *s, size_t in, size_t steps)
{
    vb_loads loads;
    vb_loads_init(&loads);
    vb_load l = {.kind = VB_LOAD_HARMONIC, .dof = (long)in, .amplitude = 1, .freq_hz = 2};
    vb_loads_add(&loads, &l, NULL);
    vb_transient_sparse_opts o = vb_transient_sparse_opts_default();
    long out = (long)in;
    o.dt_s = 0.01, o.duration_s = 0.01 * (double)steps, o.n_out = 1, o.out_dofs = &out;
    size_t count = 0;
    vb_error e;
    double t0 = now_s();
    if (vb_transient_sparse_solve(s, &loads, &o, count_sink, &count, &e)) {
        fprintf(stderr, "newmark: %s\n", e.message);
        exit(1);
    }
    double t = now_s() - t0;
    vb_loads_free(&loads);
    return t;
}

/* The lattice's K, M, C (upper triangles) as a vb_sparse_system. */
static void lattice(size_t p, size_t q, double k, double m, double ra, double rb,
                    vb_sparse_system *s)
{
    size_t n = p * q;
    memset(s, 0, sizeof *s);
    s->K = lattice_k(p, q, k, 0), s->M = diag(n, m);
    /* C = ra M + rb K on K's pattern (M is diagonal, inside it) */
    s->C = lattice_k(p, q, rb * k, 0);
    for (size_t j = 0; j < n; j++)
        for (int64_t t = s->C->colptr[j]; t < s->C->colptr[j + 1]; t++)
            if (s->C->rowind[t] == (int64_t)j) s->C->values[t] += ra * m;
    s->n = s->n_full = n, s->has_damping = 1;
    s->dof = malloc(n * sizeof *s->dof), s->kind = malloc(n * sizeof *s->kind);
    s->r = malloc(n * sizeof *s->r);
    for (size_t i = 0; i < n; i++)
        s->dof[i] = i, s->kind[i] = VB_DOF_TRANSLATION, s->r[i] = 1;
}

static const char *arg(int argc, char **argv, const char *key)
{
    for (int i = 5; i + 1 < argc; i++)
        if (strcmp(argv[i], key) == 0) return argv[i + 1];
    return NULL;
}

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: bench_frf_sparse P Q NF lib|raw|newmark [--threads T] "
                        "[--stride S] [--h FILE]\n");
        return 2;
    }
    double l1 = load1();
    size_t p = strtoul(argv[1], NULL, 10), q = strtoul(argv[2], NULL, 10);
    size_t ng = strtoul(argv[3], NULL, 10), n = p * q, in = (p / 3) * q + q / 3;
    const char *method = argv[4], *hfile = arg(argc, argv, "--h");
    const char *ts = arg(argc, argv, "--threads"), *ss = arg(argc, argv, "--stride");
    int threads = ts ? atoi(ts) : 1;
    size_t stride = ss ? strtoul(ss, NULL, 10) : 1;
    if (stride == 0) stride = 1;
    double k = 1e4, m = 2.0, ra = 0.05, rb = 1e-4;
    bench_cpu_print(stdout);
    vb_sparse_system s;
    lattice(p, q, k, m, ra, rb, &s);
    size_t nf = (ng + stride - 1) / stride;
    double *f = malloc(nf * sizeof *f), *re = malloc(nf * sizeof *re),
           *im = malloc(nf * sizeof *im);
    for (size_t i = 0; i < nf; i++)
        f[i] = 0.1 + (5.0 - 0.1) * (double)(i * stride) / (double)(ng > 1 ? ng - 1 : 1);
    printf("n %zu\nnnz_upper %zu\nfrequencies %zu\nmethod %s\nthreads %d\nload1 %.2f\n", n,
           (size_t)s.K->nnz, nf, method, strcmp(method, "lib") == 0 ? threads : 1, l1);
    double t0 = now_s(), c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
    if (strcmp(method, "lib") == 0) {
        long li = (long)in;
        vb_frf_sparse_opts o = vb_frf_sparse_opts_default();
        o.threads = threads;
        vb_error e;
        if (vb_frf_sparse_eval(&s, 1, &li, 1, &li, &o, nf, f, re, im, &e)) {
            fprintf(stderr, "frf: %s\n", e.message);
            return 1;
        }
    } else if (strcmp(method, "raw") == 0) {
        vb_csc *Kf = lattice_k(p, q, k, 1);
        t0 = now_s(), c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
        raw_loop(Kf, m, ra, rb, nf, f, in, re, im);
        vb_csc_free(Kf);
    } else if (strcmp(method, "newmark") == 0) {
        double t20 = newmark(&s, in, 20), t220 = newmark(&s, in, 220);
        printf("newmark_first20_s %.4f\nnewmark_step_s %.6f\n", t20, (t220 - t20) / 200);
        nf = 0;
    } else {
        fprintf(stderr, "unknown method '%s'\n", method);
        return 2;
    }
    double wall = now_s() - t0, cpu = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    if (nf) printf("wall_s %.4f\ncpu_s %.4f\nper_freq_s %.4f\n", wall, cpu, wall / (double)nf);
    printf("maxrss_bytes %.0f\n", 1024.0 * (double)ru.ru_maxrss);
    if (hfile && nf) {
        FILE *h = fopen(hfile, "w");
        for (size_t i = 0; h && i < nf; i++)
            fprintf(h, "%.17g %.17g %.17g\n", f[i], re[i], im[i]);
        if (h) fclose(h);
    }
    vb_csc_free(s.K), vb_csc_free(s.M), vb_csc_free(s.C);
    free(s.dof), free(s.kind), free(s.r), free(f), free(re), free(im);
    return 0;
}
