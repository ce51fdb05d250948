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
 * and for every kernel copy the CPU runs (generic, baseline, avx2, avx512):
 *   vibra-ISA       vb_rspec_solve forced to that copy, one thread, all
 *                   quantities (SD, SV, SA, PSV, PSA and the three times)
 *   vibra-ISA-psa   the same, quantities = VB_RSPEC_PSA only
 *   limit-ISA       the SD-only limit: a plain vector loop of the same
 *                   recurrence for the same instruction set and width that
 *                   keeps only max |u| (rspec_limit_impl.h), best over 1 to
 *                   6 or 8 vectors stepped together ("nc" says which won)
 * It also checks that every copy gives the same bits as the default one
 * (SD, SV, SA, PSA and the times) and that the limit's SD equals vibra's.
 * Each figure is the best of a few runs (the machine is shared), one-thread
 * figures in process CPU time, the two-thread one in wall time; the first
 * line names the CPU (bench_cpu.h).
 * Usage: bench_rspec [OUTDIR]; with OUTDIR it writes record.txt (the record,
 * m/s²) and sd.txt (vibra's SD, m, damping-major) for bench/rspec.py.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_cpu.h"
#include "response/sdof_step_internal.h"
#include "spectra/rspec_simd_impl.h"
#include "vibra/spectra/rspec.h"

#define NS 40000
#define NP 300
#define ND 5

/* One-thread figures are CPU time of the process (the machine is shared:
 * wall time counts the other jobs' slices too); the two-thread figure is
 * wall time. */
static double clock_s(clockid_t id)
{
    struct timespec t;
    clock_gettime(id, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double now(void)
{
    return clock_s(CLOCK_PROCESS_CPUTIME_ID);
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

/* SD-only limit: coefficients of all ND·NP oscillators, damping-major,
 * zero-padded to whole chunks. */
#define LIM_N 1600 /* ND·NP = 1500 and a chunk of 8 vectors of 8 more */
typedef struct lim_coef {
    _Alignas(64) double a11[LIM_N];
    double a12[LIM_N], a21[LIM_N], a22[LIM_N], b11[LIM_N], b12[LIM_N], b21[LIM_N], b22[LIM_N];
    double sd[LIM_N];
} lim_coef;

#define LIM_SUFFIX generic
#define LIM_ATTR
#define LIM_VEC       rs_v2
#define LIM_IVEC      rs_i2
#define LIM_MAX(x, m) RS_MAX2_BLEND(x, m)
#include "rspec_limit_impl.h"
#ifdef RS_X86
#define LIM_SUFFIX baseline
#define LIM_ATTR
#define LIM_VEC       rs_v2
#define LIM_IVEC      rs_i2
#define LIM_MAX(x, m) RS_MAX2(x, m)
#include "rspec_limit_impl.h"
#define LIM_SUFFIX    avx2
#define LIM_ATTR      __attribute__((target("avx2")))
#define LIM_VEC       rs_v4
#define LIM_IVEC      rs_i4
#define LIM_MAX(x, m) RS_MAX4(x, m)
#include "rspec_limit_impl.h"
#define LIM_SUFFIX    avx512
#define LIM_ATTR      __attribute__((target("avx512f")))
#define LIM_VEC       rs_v8
#define LIM_IVEC      rs_i8
#define LIM_MAX(x, m) RS_MAX8(x, m)
#include "rspec_limit_impl.h"
#endif

typedef void lim_fn(size_t n, const double *ag, lim_coef *c, size_t m, int nc);
static lim_fn *const limits[] = {
    [VB_RSPEC_ISA_GENERIC] = limit_generic,
#ifdef RS_X86
    [VB_RSPEC_ISA_BASELINE] = limit_baseline,
    [VB_RSPEC_ISA_AVX2] = limit_avx2,
    [VB_RSPEC_ISA_AVX512] = limit_avx512,
#endif
};

/* Best time of the SD-only limit for isa over 1..4 vectors per chunk; *nc_best
 * the winner. Checks its SD against vibra's (same bits). */
static double limit_time(vb_rspec_isa isa, const double *a, const double *T, const double *z,
                         const double *sd_ref, int *nc_best)
{
    static lim_coef c;
    memset(&c, 0, sizeof c);
    for (int d = 0; d < ND; d++)
        for (int p = 0; p < NP; p++) {
            vb_pl_coeffs k;
            vb_sdof_pl_coeffs(2 * 3.14159265358979323846 / T[p], z[d], 0.005, &k);
            int j = d * NP + p;
            c.a11[j] = k.a11, c.a12[j] = k.a12, c.a21[j] = k.a21, c.a22[j] = k.a22;
            c.b11[j] = k.b11, c.b12[j] = k.b12, c.b21[j] = k.b21, c.b22[j] = k.b22;
        }
    double best = 1e30;
    for (int nc = 1; nc <= 8; nc += nc < 6 ? 1 : 2)
        for (int r = 0; r < 3; r++) {
            double t0 = now();
            limits[isa](NS, a, &c, (ND * NP + 31) / 32 * 32, nc);
            double t = now() - t0;
            if (t < best) best = t, *nc_best = nc;
        }
    for (int j = 0; j < ND * NP; j++)
        if (c.sd[j] != sd_ref[j]) {
            printf("limit-%s: SD differs from vibra's at %d: %.17g vs %.17g\n",
                   vb_rspec_isa_name(isa), j, c.sd[j], sd_ref[j]);
            break;
        }
    return best;
}

static double run_q(const double *a, const double *T, const double *z, double ratio, int threads,
                    unsigned q, vb_rspec_isa isa, int reps, double *steps, vb_rspec *keep)
{
    vb_rspec_opts o = vb_rspec_opts_default();
    o.quantities = q;
    o.isa = isa;
    o.period_s = T;
    o.n_periods = NP;
    o.damping = z;
    o.n_damping = ND;
    o.max_dt_ratio = ratio;
    o.threads = threads;
    double best = 1e30;
    for (int r = 0; r < reps; r++) {
        vb_rspec rs;
        clockid_t id = threads == 1 ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_MONOTONIC;
        double t0 = clock_s(id);
        if (vb_rspec_solve(NS, 0.005, a, &o, &rs, NULL)) exit(1);
        double t = clock_s(id) - t0;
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

static double run(const double *a, const double *T, const double *z, double ratio, int threads,
                  int reps, double *steps, vb_rspec *keep)
{
    return run_q(a, T, z, ratio, threads, VB_RSPEC_ALL, VB_RSPEC_ISA_AUTO, reps, steps, keep);
}

static int same(const double *x, const double *y, size_t m)
{
    return (!x && !y) || (x && y && memcmp(x, y, m * sizeof *x) == 0);
}

/* Every copy against the default run: the same bits in every array. */
static int identical(const vb_rspec *r, const vb_rspec *ref)
{
    size_t m = ND * NP;
    return same(r->sd_m, ref->sd_m, m) && same(r->sv_m_s, ref->sv_m_s, m) &&
           same(r->sa_m_s2, ref->sa_m_s2, m) && same(r->psa_m_s2, ref->psa_m_s2, m) &&
           same(r->t_sd_s, ref->t_sd_s, m) && same(r->t_sv_s, ref->t_sv_s, m) &&
           same(r->t_sa_s, ref->t_sa_s, m);
}

static void paths(const double *a, const double *T, const double *z, const vb_rspec *ref)
{
    double plain = (double)NP * ND * (NS - 1), steps;
    for (int i = VB_RSPEC_ISA_GENERIC; i <= VB_RSPEC_ISA_AVX512; i++) {
        vb_rspec_isa isa = (vb_rspec_isa)i;
        const char *name = vb_rspec_isa_name(isa);
        if (!vb_rspec_isa_supported(isa)) {
            printf("vibra-%s not run (this CPU cannot)\n", name);
            continue;
        }
        vb_rspec r;
        double ta = run_q(a, T, z, 1e9, 1, VB_RSPEC_ALL, isa, 5, &steps, &r);
        int ok = identical(&r, ref);
        vb_rspec_free(&r);
        double tp = run_q(a, T, z, 1e9, 1, VB_RSPEC_PSA, isa, 5, &steps, &r);
        ok = ok && same(r.psa_m_s2, ref->psa_m_s2, ND * NP);
        vb_rspec_free(&r);
        int nc = 0;
        double tl = limit_time(isa, a, T, z, ref->sd_m, &nc);
        printf("vibra-%s %.4f ns/osc-step (all quantities; %s the default copy's bits)\n", name,
               1e9 * ta / plain, ok ? "same as" : "DIFFERENT FROM");
        printf("vibra-%s-psa %.4f ns/osc-step (PSA only)\n", name, 1e9 * tp / plain);
        printf("limit-%s %.4f ns/osc-step (SD-only vector loop, nc %d)\n", name, 1e9 * tl / plain,
               nc);
    }
}

int main(int argc, char **argv)
{
    static double a[NS];
    double T[NP], z[ND] = {0.005, 0.02, 0.05, 0.10, 0.20}, steps, sink;
    make_record(a);
    bench_cpu_print(stdout);
    vb_rspec_isa isa;
    vb_rspec_isa_auto(&isa, NULL);
    printf("default kernel copy: %s\n", vb_rspec_isa_name(isa));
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
    paths(a, T, z, &keep);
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
