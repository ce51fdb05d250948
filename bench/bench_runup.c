/*
 * bench_runup.c: computed order tracking of a long run-up (issue 17): 10
 * minutes at 51.2 kHz (30 720 000 samples, a vibration channel and a tacho
 * channel, synthesised here, not stored), speed 600 -> 6000 rpm linear, 1x
 * the unbalance response of an SDOF (fn 50 Hz, zeta 0.05), 2x and 3x
 * constant, white noise. Timed: tacho edges, speed law, resampling to 128
 * samples per rev and order spectra of 8 revolutions, orders 1, 2, 3, the
 * signal pushed in blocks of 65 536 samples. Prints the CPU, the time, the
 * largest 1x amplitude error against the closed form, and the peak resident
 * memory next to the input's size (bench/bench_runup.sh also measures it
 * from outside with /usr/bin/time -v). --minutes M shortens the record.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "bench_cpu.h"
#include "vibra/signal/runup.h"

#define FS    51200.0
#define PI    3.14159265358979323846
#define F0    10.0
#define F1    100.0
#define FN    50.0
#define ZETA  0.05
#define BLOCK 65536

static double clock_s(clockid_t id)
{
    struct timespec t;
    clock_gettime(id, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double now(void)
{
    return clock_s(CLOCK_MONOTONIC);
}

static void sdof(double f, double *amp, double *phi)
{
    double q = f / FN, d = 1 - q * q, g = 2 * ZETA * q;
    *amp = q * q / sqrt(d * d + g * g);
    *phi = atan2(g, d);
}

static void synth(size_t n, double T, double *x, double *tacho)
{
    unsigned long long s = 88172645463325252ULL;
    double a = (F1 - F0) / T;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / FS, th = 2 * PI * (F0 * t + 0.5 * a * t * t), A, phi;
        sdof(F0 + a * t, &A, &phi);
        s ^= s << 13, s ^= s >> 7, s ^= s << 17;
        double u = (double)(s >> 11) * 0x1.0p-53 - 0.5;
        x[i] = A * cos(th - phi) + 0.2 * cos(2 * th - 0.7) + 0.1 * cos(3 * th + 0.4) + 0.01 * u;
        tacho[i] = fmod(th, 2 * PI) < 0.3 ? 5.0 : 0.0; /* a keyphasor notch */
    }
}

int main(int argc, char **argv)
{
    double minutes = 10;
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], "--minutes") == 0) minutes = strtod(argv[i + 1], NULL);
    bench_cpu_print(stdout);
    double T = 60 * minutes;
    size_t n = (size_t)(T * FS);
    double *x = malloc(n * sizeof *x), *tacho = malloc(n * sizeof *tacho);
    if (!x || !tacho) return 1;
    synth(n, T, x, tacho);
    vb_error err;
    double c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID), t0 = now(), *e = NULL;
    size_t ne = 0;
    vb_speed_law *law = NULL;
    vb_order_plan *p = NULL;
    double orders[3] = {1, 2, 3};
    vb_order_opts o = vb_order_opts_default();
    o.samples_per_rev = 128, o.block_revs = 8, o.orders = orders, o.n_orders = 3;
    int bad = vb_tacho_edges(n, tacho, FS, NULL, &e, &ne, &err);
    double t_edges = now() - t0;
    if (bad || vb_speed_law_from_pulses(ne, e, 1, &law, &err) ||
        vb_order_plan_create(&o, FS, law, &p, &err)) {
        fprintf(stderr, "bench_runup: %s\n", err.message);
        return 1;
    }
    for (size_t i = 0; i < n; i += BLOCK)
        if (vb_order_plan_push(p, n - i < BLOCK ? n - i : BLOCK, x + i, &err)) return 1;
    vb_order_result r;
    if (vb_order_plan_result(p, &r, &err)) return 1;
    double t1 = now(), c1 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
    double emax = 0;
    for (size_t b = 0; b < r.n_blocks; b++) {
        double A, phi;
        sdof(r.rpm[b] / 60, &A, &phi);
        emax = fmax(emax, fabs(r.amplitude[b] / A - 1));
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("samples %zu pulses %zu blocks %zu\n", n, ne, r.n_blocks);
    printf("vibra %.4f s (%.4g samples/s; tacho edges %.4f s)\n", t1 - t0, (double)n / (t1 - t0),
           t_edges);
    printf("vibra cpu %.4f s\n", c1 - c0);
    printf("vibra 1x max relative amplitude error vs closed form %.3g\n", emax);
    printf("vibra peak RSS %.1f MB, input (2 channels) %.1f MB\n", (double)ru.ru_maxrss / 1024,
           2.0 * (double)n * sizeof(double) / 1048576);
    vb_order_result_free(&r);
    vb_order_plan_free(p);
    vb_speed_law_free(law);
    free(e);
    free(x);
    free(tacho);
    return 0;
}
