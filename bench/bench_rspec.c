/*
 * bench_rspec.c: response-spectrum timing (issue 5's benchmark).
 *
 * A 40 000-sample record at dt = 0.005 s (seeded random, band-limited by a
 * moving average), 300 log-spaced periods from 0.01 to 10 s, five dampings
 * (0.5, 2, 5, 10, 20 %). Times, in ns per oscillator-step:
 *   vibra        vb_rspec_solve, one thread, no interpolation (the same work
 *                as the SciPy peers, which do not interpolate)
 *   vibra-interp vb_rspec_solve, one thread, default interpolation where
 *                dt > T/10 (steps counted on the interpolated grid)
 *   vibra-2t     as vibra, two threads
 *   c-loop       a plain scalar C loop of the same recurrence, one
 *                oscillator at a time, same three peaks and times
 * Each figure is the best of a few runs (the machine is shared).
 * Usage: bench_rspec [OUTDIR]; with OUTDIR it writes record.txt (the record,
 * m/s²) and sd.txt (vibra's SD, m, damping-major) for bench/rspec.py.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "response/sdof_step_internal.h"
#include "vibra/spectra/rspec.h"

#define NS 40000
#define NP 300
#define ND 5

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void make_record(double *a)
{
    unsigned long long s = 2385;
    double raw[NS + 8];
    for (int i = 0; i < NS + 8; i++) {
        s ^= s >> 12, s ^= s << 25, s ^= s >> 27;
        raw[i] = (double)((s * 2685821657736338717ULL) >> 11) * 0x1.0p-53 - 0.5;
    }
    for (int i = 0; i < NS; i++) {
        double m = 0;
        for (int k = 0; k < 8; k++)
            m += raw[i + k];
        a[i] = 3.0 * m * sin(3.14159265358979 * i / NS);
    }
}

/* The limit: one oscillator at a time, scalar, same recurrence and peaks. */
static double c_loop(const double *a, const double *T, const double *z, double *sink)
{
    double t0 = now(), acc = 0;
    for (int d = 0; d < ND; d++)
        for (int p = 0; p < NP; p++) {
            vb_pl_coeffs c;
            double w = 2 * 3.14159265358979 / T[p];
            vb_sdof_pl_coeffs(w, z[d], 0.005, &c);
            double u = 0, v = 0, su = 0, sv = 0, sa = 0, w2 = w * w, c2 = 2 * z[d] * w;
            int iu = 0, iv = 0, ia = 0;
            for (int i = 0; i + 1 < NS; i++) {
                double un = c.a11 * u + c.a12 * v - c.b11 * a[i] - c.b12 * a[i + 1];
                v = c.a21 * u + c.a22 * v - c.b21 * a[i] - c.b22 * a[i + 1];
                u = un;
                double au = fabs(u), av = fabs(v), aa = fabs(w2 * u + c2 * v);
                if (au > su) su = au, iu = i;
                if (av > sv) sv = av, iv = i;
                if (aa > sa) sa = aa, ia = i;
            }
            acc += su + sv + sa + iu + iv + ia;
        }
    *sink = acc;
    return now() - t0;
}

static double run(const double *a, const double *T, const double *z, double ratio, int threads,
                  int reps, double *steps, vb_rspec *keep)
{
    vb_rspec_opts o = vb_rspec_opts_default();
    o.period_s = T;
    o.n_periods = NP;
    o.damping = z;
    o.n_damping = ND;
    o.max_dt_ratio = ratio;
    o.threads = threads;
    double best = 1e30;
    for (int r = 0; r < reps; r++) {
        vb_rspec rs;
        double t0 = now();
        if (vb_rspec_solve(NS, 0.005, a, &o, &rs, NULL)) exit(1);
        double t = now() - t0;
        if (t < best) best = t;
        *steps = 0;
        for (int p = 0; p < NP; p++)
            *steps += ND * (double)rs.resample[p] * (NS - 1);
        if (keep && r == 0)
            *keep = rs;
        else
            vb_rspec_free(&rs);
    }
    return best;
}

int main(int argc, char **argv)
{
    static double a[NS];
    double T[NP], z[ND] = {0.005, 0.02, 0.05, 0.10, 0.20}, steps, sink;
    make_record(a);
    vb_rspec_periods_log(0.01, 10, NP, T, NULL);
    double plain = (double)NP * ND * (NS - 1);
    vb_rspec keep;
    double t1 = run(a, T, z, 1e9, 1, 5, &steps, &keep);
    printf("vibra %.4f ns/osc-step (%.4f s, %.3g steps)\n", 1e9 * t1 / steps, t1, steps);
    double ti = run(a, T, z, 0.1, 1, 2, &steps, NULL);
    printf("vibra-interp %.4f ns/osc-step (%.4f s, %.3g steps)\n", 1e9 * ti / steps, ti, steps);
    double t2 = run(a, T, z, 1e9, 2, 5, &steps, NULL);
    printf("vibra-2t %.4f ns/osc-step (%.4f s, %.3g steps)\n", 1e9 * t2 / steps, t2, steps);
    double tc = 1e30;
    for (int r = 0; r < 3; r++) /* best of 3, as for vibra */
        tc = fmin(tc, c_loop(a, T, z, &sink));
    printf("c-loop %.4f ns/osc-step (%.4f s, %.3g steps; checksum %.6g)\n", 1e9 * tc / plain, tc,
           plain, sink);
    if (argc > 1) {
        char path[4096];
        snprintf(path, sizeof path, "%s/record.txt", argv[1]);
        FILE *f = fopen(path, "w");
        for (int i = 0; f && i < NS; i++)
            fprintf(f, "%.17g\n", a[i]);
        if (f) fclose(f);
        snprintf(path, sizeof path, "%s/sd.txt", argv[1]);
        f = fopen(path, "w");
        for (int i = 0; f && i < NP * ND; i++)
            fprintf(f, "%.17g\n", keep.sd_m[i]);
        if (f) fclose(f);
    }
    vb_rspec_free(&keep);
    return 0;
}
