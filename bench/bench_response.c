/*
 * bench_response.c: timings of vibra's linear-response kernels for
 * bench/response.py, which runs the SciPy peers in the same session and
 * prints the ratios.
 *
 * (a) SDOF m = 1 kg, k = (2π)² N/m, ζ = 0.05, F = sin(2π·0.9 t) N from rest,
 *     0 .. 1000 s: the exact, Newmark and RK45 integrators, each timed with a
 *     sink that only keeps the error against the closed form (the analytic
 *     method, run once beforehand and not timed). Output interval 0.01 s.
 * (b) receptance x1 -> x200 of a 200-DOF chain (m = 1 kg, k = 1e4 N/m,
 *     c = 2 N·s/m per link) at 2000 frequencies 0.01 .. 40 Hz: direct and modal.
 *
 * Prints one line per case: "name seconds max_abs_error_or_checksum", the best
 * of three runs.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_cpu.h"
#include "base/util_internal.h"
#include "vibra/response/frf.h"
#include "vibra/response/transient.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct cmp {
    double *ref;
    size_t k, n;
    double err;
} cmp;

static int keep(void *u, double t, size_t n, const double *x, const double *v, const double *a)
{
    (void)t, (void)n, (void)v, (void)a;
    cmp *c = u;
    c->ref[c->k++] = x[0];
    return 0;
}

static int compare(void *u, double t, size_t n, const double *x, const double *v, const double *a)
{
    (void)n, (void)v, (void)a;
    cmp *c = u;
    double q = t / 0.01; /* compare at the reference's 0.01 s samples */
    size_t i = (size_t)llround(q);
    if (fabs(q - (double)i) > 1e-6 || i >= 100001) return 0;
    double e = fabs(x[0] - c->ref[i]);
    if (e > c->err) c->err = e;
    return 0;
}

static void sdof_case(const vb_system *s, const vb_loads *l, cmp *c, vb_transient_method m,
                      double dt, double rtol, const char *name)
{
    vb_transient_opts o = vb_transient_opts_default();
    o.method = m, o.duration_s = 1000, o.dt_s = dt, o.rtol = rtol, o.atol = rtol * 1e-3;
    o.steps_per_period = 0;
    double best = INFINITY;
    for (int rep = 0; rep < 3; rep++) { /* best of 3: the machine is shared */
        c->k = 0, c->err = 0;
        double t0 = now();
        int st = vb_transient_solve(s, l, &o, compare, c, NULL);
        double t1 = now();
        if (st) fprintf(stderr, "%s failed: %d\n", name, st);
        best = fmin(best, t1 - t0);
    }
    printf("%s %.6g %.3g\n", name, best, c->err);
}

static void bench_sdof(void)
{
    vb_model *md = vb_model_create("sdof");
    vb_model_add_dof(md, "x", VB_DOF_TRANSLATION, 1.0, 0, NULL, NULL);
    vb_model_add_element(md, VB_ELEMENT_SPRING, NULL, VB_GROUND, 0, 4 * VB_PI * VB_PI, 0, 0, NULL);
    vb_model_add_element(md, VB_ELEMENT_DAMPER, NULL, VB_GROUND, 0, 2 * 0.05 * 2 * VB_PI, 0, 0,
                         NULL);
    vb_system s;
    vb_model_assemble(md, &s, NULL);
    vb_loads l;
    vb_loads_init(&l);
    vb_load h = {.kind = VB_LOAD_HARMONIC, .dof = 0, .amplitude = 1.0, .freq_hz = 0.9};
    vb_loads_add(&l, &h, NULL);
    cmp c = {.ref = malloc(100001 * sizeof(double))};
    vb_transient_opts o = vb_transient_opts_default();
    o.method = VB_TRANSIENT_ANALYTIC, o.duration_s = 1000, o.dt_s = 0.01;
    vb_transient_solve(&s, &l, &o, keep, &c, NULL);
    sdof_case(&s, &l, &c, VB_TRANSIENT_EXACT, 0.01, 0, "sdof_exact_dt0.01");
    sdof_case(&s, &l, &c, VB_TRANSIENT_NEWMARK, 0.01, 0, "sdof_newmark_dt0.01");
    sdof_case(&s, &l, &c, VB_TRANSIENT_NEWMARK, 0.001, 0, "sdof_newmark_dt0.001");
    sdof_case(&s, &l, &c, VB_TRANSIENT_RK45, 0.01, 1e-5, "sdof_rk45_rtol1e-5");
    sdof_case(&s, &l, &c, VB_TRANSIENT_RK45, 0.01, 1e-6, "sdof_rk45_rtol1e-6");
    sdof_case(&s, &l, &c, VB_TRANSIENT_RK45, 0.01, 1e-9, "sdof_rk45_rtol1e-9");
    free(c.ref);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

static void frf_case(const vb_system *s, vb_frf_method m, const char *name)
{
    size_t nf = 2000;
    double *f = malloc(nf * sizeof *f), *re = malloc(nf * sizeof *re),
           *im = malloc(nf * sizeof *im);
    for (size_t k = 0; k < nf; k++)
        f[k] = 0.01 + (40.0 - 0.01) * (double)k / (double)(nf - 1);
    vb_frf_opts o = vb_frf_opts_default();
    o.method = m;
    double best = INFINITY, sum = 0;
    int st = 0;
    for (int rep = 0; rep < 3; rep++) { /* best of 3 */
        double t0 = now();
        st = vb_frf_eval(s, 0, 199, &o, nf, f, re, im, NULL);
        best = fmin(best, now() - t0);
    }
    for (size_t k = 0; k < nf; k++)
        sum += hypot(re[k], im[k]);
    if (st) fprintf(stderr, "%s failed: %d\n", name, st);
    printf("%s %.6g %.17g\n", name, best, sum);
    free(f), free(re), free(im);
}

static void bench_frf(void)
{
    vb_model *md = vb_model_create("chain");
    char name[16];
    for (long i = 0; i < 200; i++) {
        snprintf(name, sizeof name, "x%ld", i + 1);
        vb_model_add_dof(md, name, VB_DOF_TRANSLATION, 1.0, 0, NULL, NULL);
        long a = i == 0 ? VB_GROUND : i - 1;
        vb_model_add_element(md, VB_ELEMENT_SPRING, NULL, a, i, 1e4, 0, 0, NULL);
        vb_model_add_element(md, VB_ELEMENT_DAMPER, NULL, a, i, 2.0, 0, 0, NULL);
    }
    vb_system s;
    vb_model_assemble(md, &s, NULL);
    frf_case(&s, VB_FRF_DIRECT, "frf200_direct");
    frf_case(&s, VB_FRF_MODAL, "frf200_modal");
    vb_system_free(&s);
    vb_model_free(md);
}

int main(int argc, char **argv)
{
    int all = argc < 2;
    bench_cpu_print(stdout);
    if (all || strcmp(argv[1], "sdof") == 0) bench_sdof();
    if (all || strcmp(argv[1], "frf") == 0) bench_frf();
    return 0;
}
