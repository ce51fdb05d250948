/*
 * bench_welch.c: Welch PSD throughput of vibra against a plain FFTW loop over
 * the same segments (the limit: window, r2c transform, |X|^2 sum, nothing
 * else). 10 000 000 samples at 51.2 kHz, nfft 8192, Hann, 50 % overlap, as
 * in issue 6. Prints one line per contender: "name seconds samples_per_s";
 * bench/welch.sh adds SciPy and the ratios. Best of --repeat runs (default 3).
 */
#define _POSIX_C_SOURCE 200809L
#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_cpu.h"
#include "vibra/signal/spectrum.h"

#define N_SAMPLES 10000000
#define NFFT      8192
#define FS        51200.0
#define PI        3.14159265358979323846

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double run_vibra(const double *x, double *check)
{
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = NFFT;
    o.measure = 1;
    vb_spectrum_plan *p;
    if (vb_spectrum_plan_create(&o, FS, &p, NULL)) exit(1);
    double t0 = now();
    vb_spectrum_plan_push(p, N_SAMPLES, x);
    vb_spectrum s;
    vb_spectrum_plan_result(p, &s, NULL);
    double t = now() - t0;
    *check = s.value[1000];
    vb_spectrum_free(&s);
    vb_spectrum_plan_free(p);
    return t;
}

static double run_fftw(const double *x, double *check)
{
    double *in = fftw_alloc_real(NFFT), *w = malloc(NFFT * sizeof *w),
           *acc = calloc(NFFT / 2 + 1, sizeof *acc);
    fftw_complex *out = fftw_alloc_complex(NFFT / 2 + 1);
    fftw_plan p = fftw_plan_dft_r2c_1d(NFFT, in, out, FFTW_MEASURE);
    for (size_t i = 0; i < NFFT; i++)
        w[i] = 0.5 - 0.5 * cos(2 * PI * (double)i / NFFT);
    double t0 = now();
    for (size_t s = 0; s + NFFT <= N_SAMPLES; s += NFFT / 2) {
        for (size_t i = 0; i < NFFT; i++)
            in[i] = x[s + i] * w[i];
        fftw_execute(p);
        for (size_t k = 0; k <= NFFT / 2; k++)
            acc[k] += out[k][0] * out[k][0] + out[k][1] * out[k][1];
    }
    double t = now() - t0;
    *check = acc[1000];
    fftw_destroy_plan(p);
    fftw_free(in);
    fftw_free(out);
    free(w);
    free(acc);
    return t;
}

int main(int argc, char **argv)
{
    int repeat = argc > 2 && strcmp(argv[1], "--repeat") == 0 ? atoi(argv[2]) : 3;
    bench_cpu_print(stdout);
    double *x = malloc(N_SAMPLES * sizeof *x);
    unsigned long long s = 88172645463325252ULL;
    for (size_t i = 0; i < N_SAMPLES; i++) {
        s ^= s << 13, s ^= s >> 7, s ^= s << 17;
        x[i] = (double)(s >> 11) * 0x1.0p-53 - 0.5 + sin(2 * PI * 1000 * (double)i / FS);
    }
    double tv = 1e30, tf = 1e30, cv = 0, cf = 0;
    for (int r = 0; r < repeat; r++) {
        tv = fmin(tv, run_vibra(x, &cv));
        tf = fmin(tf, run_fftw(x, &cf));
    }
    printf("vibra %.6f %.4g\n", tv, N_SAMPLES / tv);
    printf("fftw_loop %.6f %.4g\n", tf, N_SAMPLES / tf);
    fprintf(stderr, "check: vibra psd[1000] %.6g, fftw |X|^2 sum[1000] %.6g\n", cv, cf);
    free(x);
    return 0;
}
