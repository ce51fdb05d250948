/*
 * bench_python_overhead.c: the C side of the Python interface's overhead
 * benchmark (bench/python_overhead.py).
 *
 * The same calls bench/python_overhead.py makes through the vibra package,
 * made directly in C, N times each, and their time per call in µs:
 *   levels  what vibra.levels does on 8 samples: vb_stats_*, vb_spectrum_compute
 *           (nfft 8, Hann, PSD), vb_levels_band_rms (10-40 Hz): little work, so
 *           mostly the cost of the calls themselves
 *   rspec   vb_rspec_solve of a 400-sample record, one damping, 5 periods,
 *           one thread, then vb_rspec_free
 *   modes   vb_modal_solve of the 3-DOF three-storey building (assembled once),
 *           then vb_modes_free
 *   frf     vb_frf_eval of the same model at 8 frequencies
 * The inputs are built by the same formulas as in the Python script. Each
 * figure is the best of 5 runs in process CPU time (the machine is shared).
 * Output: the cpu: line (bench_cpu.h), then "name us_per_call" lines.
 * Usage: bench_python_overhead [N] (default 10000).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_cpu.h"
#include "vibra/vibra.h"

#define NREC 400

static const char MODEL[] = "name: three-storey\n"
                            "masses:\n"
                            "  - {dof: floor1, m: 2.0e5}\n"
                            "  - {dof: floor2, m: 2.0e5}\n"
                            "  - {dof: floor3, m: 1.0e5}\n"
                            "springs:\n"
                            "  - {between: [ground, floor1], k: 1.8e8}\n"
                            "  - {between: [floor1, floor2], k: 1.2e8}\n"
                            "  - {between: [floor2, floor3], k: 0.6e8}\n"
                            "dampers:\n"
                            "  - {between: [ground, floor1], c: 1.0e5}\n";

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct ctx {
    double rec[NREC], periods[5], zeta[1], freq[8], re[8], im[8];
    vb_system sys;
} ctx;

/* What vibra.levels does: statistics, a Hann PSD, the velocity RMS in a band. */
static int call_levels(ctx *c)
{
    vb_stats st;
    vb_stats_result r;
    vb_error err;
    vb_spectrum sp;
    double rms;
    vb_stats_init(&st);
    vb_stats_push(&st, 8, c->rec);
    int s = vb_stats_result_get(&st, &r, &err);
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = 8;
    if (s == VB_OK) s = vb_spectrum_compute(8, c->rec, 100.0, &o, &sp, &err);
    if (s == VB_OK) {
        s = vb_levels_band_rms(&sp, 10.0, 40.0, 1, &rms, &err);
        vb_spectrum_free(&sp);
    }
    return s;
}

static int call_rspec(ctx *c)
{
    vb_rspec_opts o = vb_rspec_opts_default();
    vb_rspec r;
    vb_error err;
    o.n_damping = 1, o.damping = c->zeta, o.n_periods = 5, o.period_s = c->periods;
    o.threads = 1;
    int s = vb_rspec_solve(NREC, 0.01, c->rec, &o, &r, &err);
    if (s == VB_OK) vb_rspec_free(&r);
    return s;
}

static int call_modes(ctx *c)
{
    vb_modes m;
    vb_error err;
    int s = vb_modal_solve(&c->sys, NULL, &m, &err);
    if (s == VB_OK) vb_modes_free(&m);
    return s;
}

static int call_frf(ctx *c)
{
    vb_error err;
    vb_frf_opts o = vb_frf_opts_default();
    return vb_frf_eval(&c->sys, 0, 2, &o, 8, c->freq, c->re, c->im, &err);
}

static double best_us(int (*fn)(ctx *), ctx *c, long n)
{
    double best = INFINITY;
    for (int run = 0; run < 5; run++) {
        double t0 = now();
        for (long i = 0; i < n; i++)
            if (fn(c)) return NAN;
        double t = (now() - t0) / (double)n * 1e6;
        if (t < best) best = t;
    }
    return best;
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? strtol(argv[1], NULL, 10) : 10000;
    if (n < 1) n = 10000;
    static ctx c;
    for (int i = 0; i < NREC; i++) c.rec[i] = sin(0.37 * i) * exp(-0.01 * i);
    for (int i = 0; i < 5; i++) c.periods[i] = 0.1 * (i + 1);
    for (int i = 0; i < 8; i++) c.freq[i] = 0.5 + i;
    c.zeta[0] = 0.05;
    vb_model *model = NULL;
    vb_error err;
    vb_error_clear(&err);
    if (vb_model_parse_yaml(MODEL, sizeof MODEL - 1, "bench", &model, &err) ||
        vb_model_assemble(model, &c.sys, &err)) {
        fprintf(stderr, "bench_python_overhead: %s\n", err.message);
        return 1;
    }
    bench_cpu_print(stdout);
    printf("levels %.4f\n", best_us(call_levels, &c, n));
    printf("rspec %.4f\n", best_us(call_rspec, &c, n));
    printf("modes %.4f\n", best_us(call_modes, &c, n));
    printf("frf %.4f\n", best_us(call_frf, &c, n));
    vb_system_free(&c.sys);
    vb_model_free(model);
    return 0;
}
