/*
 * bench_ema.c: the LSCF pole sweep (src/ident/ema_lscf.c) on a large FRF set,
 * and the raw BLAS cost of building its normal equations the straightforward
 * way (the bound any implementation that forms them from the data matrices
 * pays; ema_lscf.c forms them from cos/sin transforms instead).
 *
 * usage: bench_ema N_OUT N_REF N_LINES P_MAX [--dump DIR]
 *
 * The set: N_OUT responses x N_REF references, N_LINES lines from 1 Hz to
 * 1000 Hz, twelve modes between 37 and 910 Hz (damping 0.4 % to 2 %, seeded
 * shapes and participation factors scaled so that the resonance peaks are of
 * like height), complex Gaussian noise at 40 dB per FRF.
 * The sweep: orders 2, 4, .., P_MAX. Prints
 *   cpu: ...
 *   lib_s <best of 3 wall times of ema_lscf_poles over the whole sweep>
 *   blas_build_s <best of 3: per response, dsyrk of the real stacked
 *                 2 N_LINES x (P_MAX+1) N_REF equation matrix and dgemm with
 *                 the 2 N_LINES x (P_MAX+1) numerator matrix>
 *   poles <total over the sweep>
 * With --dump, writes DIR/frf.bin (n_out, n_ref, n_lines as doubles, then
 * freq, re, im in the frfset layout) and DIR/poles_lib.txt ("order s_re s_im"
 * per pole) and DIR/poles_true.txt (the twelve modes' "s_re s_im") for
 * bench/lscf_numpy.py. Single-threaded BLAS is expected
 * (bench_ema.sh sets OPENBLAS_NUM_THREADS=1).
 */
#include <cblas.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_cpu.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"

#define PI      3.14159265358979323846
#define N_MODES 12
#define REPS    3

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static unsigned long long rng = 0x9e3779b97f4a7c15ULL;

static double urand(void)
{
    rng ^= rng >> 12, rng ^= rng << 25, rng ^= rng >> 27;
    return (double)((rng * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
}

static double gauss(void)
{
    double u = fmax(urand(), 1e-300), v = urand();
    return sqrt(-2 * log(u)) * cos(2 * PI * v);
}

static double complex true_s[N_MODES];

static vb_frfset *make_set(size_t no, size_t ni, size_t nf)
{
    vb_frfset *set = NULL;
    if (vb_frfset_create(nf, no, ni, &set, NULL)) return NULL;
    set->kind = VB_FRF_KIND_RECEPTANCE;
    for (size_t k = 0; k < nf; k++)
        set->freq_hz[k] = 1.0 + 999.0 * (double)k / (double)(nf - 1);
    double complex s[N_MODES], psi[N_MODES][256], L[N_MODES][8];
    for (size_t m = 0; m < N_MODES; m++) {
        double f = 37.0 + 873.0 * (double)m / (N_MODES - 1) + 9.0 * urand();
        double z = 0.004 + 0.016 * urand(), w = 2 * PI * f;
        s[m] = true_s[m] = CMPLX(-z * w, w * sqrt(1 - z * z));
        for (size_t o = 0; o < no && o < 256; o++)
            psi[m][o] = sin(PI * (double)(m + 1) * ((double)o + 0.5) / (double)no) + 0.05 * gauss();
        for (size_t r = 0; r < ni && r < 8; r++)
            L[m][r] = CMPLX(0, -(0.5 + urand()) * z * w); /* peaks of like height */
    }
    for (size_t r = 0; r < ni; r++)
        for (size_t o = 0; o < no; o++) {
            double *re = set->re + vb_frfset_index(set, o, r),
                   *im = set->im + vb_frfset_index(set, o, r);
            double p = 0;
            for (size_t k = 0; k < nf; k++) {
                double complex iw = I * 2 * PI * set->freq_hz[k], h = 0;
                for (size_t m = 0; m < N_MODES; m++) {
                    double complex A = psi[m][o % 256] * L[m][r % 8];
                    h += A / (iw - s[m]) + conj(A) / (iw - conj(s[m]));
                }
                re[k] = creal(h), im[k] = cimag(h), p += creal(h * conj(h));
            }
            double sd = sqrt(p / (double)nf * 1e-4 / 2); /* 40 dB */
            for (size_t k = 0; k < nf; k++)
                re[k] += sd * gauss(), im[k] += sd * gauss();
        }
    return set;
}

/* The straightforward build's BLAS calls: per response, T_o = Y_o^T Y_o (dsyrk)
 * and S_o = X^T Y_o (dgemm), Y_o 2 nf x (p+1) ni, X 2 nf x (p+1). */
static double blas_build(size_t no, size_t ni, size_t nf, size_t p)
{
    size_t rows = 2 * nf, q1 = p + 1, n = q1 * ni;
    double *X = malloc(rows * q1 * sizeof(double)), *Y = malloc(rows * n * sizeof(double));
    double *T = calloc(n * n, sizeof(double)), *S = malloc(q1 * n * sizeof(double));
    for (size_t i = 0; i < rows * q1; i++)
        X[i] = urand() - 0.5;
    for (size_t i = 0; i < rows * n; i++)
        Y[i] = urand() - 0.5;
    double best = INFINITY;
    for (int rep = 0; rep < REPS; rep++) {
        double t0 = now_s();
        for (size_t o = 0; o < no; o++) {
            cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, (int)n, (int)rows, 1, Y, (int)rows,
                        1, T, (int)n);
            cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)q1, (int)n, (int)rows, 1, X,
                        (int)rows, Y, (int)rows, 0, S, (int)q1);
        }
        best = fmin(best, now_s() - t0);
    }
    free(X), free(Y), free(T), free(S);
    return best;
}

static int dump(const char *dir, const vb_frfset *set, size_t n_orders, const size_t *orders,
                const ema_order_poles *per)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/frf.bin", dir);
    FILE *f = fopen(path, "wb");
    if (!f) return 1;
    double head[3] = {(double)set->n_out, (double)set->n_ref, (double)set->n_freq};
    size_t n = set->n_out * set->n_ref * set->n_freq;
    fwrite(head, sizeof(double), 3, f);
    fwrite(set->freq_hz, sizeof(double), set->n_freq, f);
    fwrite(set->re, sizeof(double), n, f);
    fwrite(set->im, sizeof(double), n, f);
    fclose(f);
    snprintf(path, sizeof path, "%s/poles_lib.txt", dir);
    if (!(f = fopen(path, "w"))) return 1;
    for (size_t i = 0; i < n_orders; i++)
        for (size_t j = 0; j < per[i].n; j++)
            fprintf(f, "%zu %.17g %.17g\n", orders[i], per[i].s_re[j], per[i].s_im[j]);
    fclose(f);
    snprintf(path, sizeof path, "%s/poles_true.txt", dir);
    if (!(f = fopen(path, "w"))) return 1;
    for (size_t m = 0; m < N_MODES; m++)
        fprintf(f, "%.17g %.17g\n", creal(true_s[m]), cimag(true_s[m]));
    fclose(f);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: bench_ema N_OUT N_REF N_LINES P_MAX [--dump DIR]\n");
        return 2;
    }
    size_t no = strtoul(argv[1], NULL, 10), ni = strtoul(argv[2], NULL, 10);
    size_t nf = strtoul(argv[3], NULL, 10), pmax = strtoul(argv[4], NULL, 10);
    const char *dir = argc > 6 && !strcmp(argv[5], "--dump") ? argv[6] : NULL;
    bench_cpu_print(stdout);
    vb_frfset *set = make_set(no, ni, nf);
    if (!set) return 1;
    size_t orders[256], n_orders = 0;
    for (size_t p = 2; p <= pmax && n_orders < 256; p += 2)
        orders[n_orders++] = p;
    ema_order_poles *per = calloc(n_orders, sizeof *per);
    double best = INFINITY;
    vb_error err;
    for (int rep = 0; rep < REPS; rep++) {
        for (size_t i = 0; i < n_orders; i++)
            ema_order_poles_free(&per[i]);
        double t0 = now_s();
        if (ema_lscf_poles(set, 0, nf, n_orders, orders, per, &err)) {
            fprintf(stderr, "bench_ema: %s\n", err.message);
            return 1;
        }
        best = fmin(best, now_s() - t0);
    }
    size_t total = 0;
    for (size_t i = 0; i < n_orders; i++)
        total += per[i].n;
    printf("lib_s %.6f\n", best);
    printf("blas_build_s %.6f\n", blas_build(no, ni, nf, pmax));
    printf("poles %zu\n", total);
    int st = dir ? dump(dir, set, n_orders, orders, per) : 0;
    for (size_t i = 0; i < n_orders; i++)
        ema_order_poles_free(&per[i]);
    free(per);
    vb_frfset_free(set);
    return st;
}
