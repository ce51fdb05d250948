/*
 * test_alloc.c: every allocation of a representative library call per area
 * made to fail in turn (issue 9, item 4; fault injection of vibra/base/alloc.h).
 *
 * each_alloc runs a flow with allocation 1, 2, ... failing until a run has no
 * injected failure. Each failing run must return VB_ENOMEM with a message in
 * the vb_error and free everything it made (the ASan build reports a leak at
 * exit; results are freed by the flow only on success). The last run must
 * succeed. The same for whole commands, outputs included: tests/cli/t_alloc.sh.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/vibra.h"
#include "vibra/base/alloc.h"

typedef int (*flow_fn)(vb_error *err);

/* The number of counted allocations of a successful run of flow. */
static long each_alloc(const char *name, flow_fn flow)
{
    for (long n = 1;; n++) {
        vb_error err;
        vb_error_clear(&err);
        vb_alloc_fail_at(n, 0);
        int s = flow(&err);
        long failed = vb_alloc_failed(), count = vb_alloc_count();
        vb_alloc_fail_at(0, 0);
        if (failed == 0) {
            cr_assert_eq(s, VB_OK, "%s: run without failure: %d (%s)", name, s, err.message);
            cr_assert(n > 1 || count == 0);
            return count;
        }
        cr_assert_eq(s, VB_ENOMEM, "%s: allocation %ld failed: status %d (%s), want VB_ENOMEM",
                     name, n, s, err.message);
        cr_assert(err.message[0], "%s: allocation %ld: no message", name, n);
    }
}

static const char model_yaml[] =
    "name: two storeys\n"
    "masses:\n  - {dof: f1, m: 1200}\n  - {dof: f2, m: 950}\n"
    "springs:\n  - {between: [ground, f1], k: 2.4e6}\n  - {between: [f1, f2], k: 1.7e6}\n"
    "dampers:\n  - {between: [ground, f1], c: 3100}\n"
    "loads:\n  - {dof: f2, harmonic: {amplitude: 150, freq_hz: 3.3, phase_deg: 0}}\n"
    "initial:\n  - {dof: f1, x: 0.002}\n";

typedef struct built {
    vb_model *model;
    vb_system sys;
    vb_modes modes;
    int have_sys, have_modes;
} built;

static void built_free(built *b)
{
    if (b->have_modes) vb_modes_free(&b->modes);
    if (b->have_sys) vb_system_free(&b->sys);
    vb_model_free(b->model);
}

/* model read, assembly and (damped, non-proportional) modes */
static int build(built *b, vb_error *err)
{
    memset(b, 0, sizeof *b);
    int s = vb_model_parse_yaml(model_yaml, strlen(model_yaml), "m.yaml", &b->model, err);
    if (!s && !(s = vb_model_assemble(b->model, &b->sys, err))) b->have_sys = 1;
    if (!s && !(s = vb_modal_solve(&b->sys, NULL, &b->modes, err))) b->have_modes = 1;
    if (s) built_free(b);
    return s;
}

static int f_modes(vb_error *err)
{
    built b;
    int s = build(&b, err);
    if (!s) built_free(&b);
    return s;
}

static int f_frf(vb_error *err)
{
    built b;
    int s = build(&b, err);
    if (s) return s;
    vb_frf_opts o = vb_frf_opts_default();
    o.points = 40;
    vb_frf f;
    if (!(s = vb_frf_solve(&b.sys, 1, 1, &o, &f, err))) vb_frf_free(&f);
    built_free(&b);
    return s;
}

static int sink(void *user, double t, size_t n, const double *x, const double *v, const double *a)
{
    (void)user, (void)t, (void)n, (void)x, (void)v, (void)a;
    return 0;
}

static int simulate(vb_transient_method method, vb_error *err)
{
    built b;
    int s = build(&b, err);
    if (s) return s;
    vb_loads loads;
    vb_loads_init(&loads);
    s = vb_loads_parse_yaml(model_yaml, strlen(model_yaml), "m.yaml", b.model, &loads, err);
    vb_transient_opts o = vb_transient_opts_default();
    o.method = method, o.duration_s = 0.2, o.dt_s = 0.005;
    if (!s) s = vb_transient_solve(&b.sys, &loads, &o, sink, NULL, err);
    vb_loads_free(&loads);
    built_free(&b);
    return s;
}

static int f_exact(vb_error *err)
{
    return simulate(VB_TRANSIENT_EXACT, err);
}
static int f_newmark(vb_error *err)
{
    return simulate(VB_TRANSIENT_NEWMARK, err);
}
static int f_rk45(vb_error *err)
{
    return simulate(VB_TRANSIENT_RK45, err);
}

#define N_REC 600
static double rec[N_REC];

static void fill_record(void)
{
    for (size_t i = 0; i < N_REC; i++)
        rec[i] = 2.385 * sin(0.2113 * (double)i) * exp(-0.004 * (double)i) +
                 0.31 * sin(1.377 * (double)i);
}

static int f_rspec(vb_error *err)
{
    vb_rspec_opts o = vb_rspec_opts_default();
    const double zeta[2] = {0.02, 0.05}, periods[3] = {0.1, 0.5, 2.0};
    o.n_damping = 2, o.damping = zeta, o.n_periods = 3, o.period_s = periods;
    vb_rspec rs;
    int s = vb_rspec_solve(N_REC, 0.01, rec, &o, &rs, err);
    if (!s) vb_rspec_free(&rs);
    return s;
}

static int f_gm(vb_error *err)
{
    vb_gm g;
    return vb_gm_solve(N_REC, 0.01, rec, NULL, &g, err);
}

static int f_srs(vb_error *err)
{
    const double f[3] = {2, 5, 9};
    vb_srs_opts o = vb_srs_opts_default();
    vb_srs r;
    int s = vb_srs_solve(N_REC, 100, rec, 3, f, &o, &r, err);
    if (!s) vb_srs_free(&r);
    return s;
}

static int f_rsa(vb_error *err)
{
    built b;
    int s = build(&b, err);
    if (s) return s;
    const double t[3] = {0, 0.5, 4}, a[3] = {2.5, 6.2, 0.8};
    vb_design_spectrum sp = {3, t, a};
    vb_rsa r;
    if (!(s = vb_rsa_solve(b.model, &b.sys, &b.modes, &sp, NULL, &r, err))) vb_rsa_free(&r);
    built_free(&b);
    return s;
}

static int f_spectrum(vb_error *err)
{
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = 128;
    vb_spectrum sp;
    int s = vb_spectrum_compute(N_REC, rec, 100, &o, &sp, err);
    if (s) return s;
    vb_spectrum_free(&sp);
    vb_spectrogram g;
    if (!(s = vb_spectrogram_compute(N_REC, rec, 100, &o, &g, err))) vb_spectrogram_free(&g);
    return s;
}

static int f_diagnose(vb_error *err)
{
    vb_diagnose_opts o = vb_diagnose_opts_default();
    o.shaft_hz = 3.3, o.nfft = 256, o.has_bearing = 1;
    o.bearing = (vb_bearing_orders){3.58, 5.41, 2.35, 0.39};
    o.envelope.f_lo_hz = 10, o.envelope.f_hi_hz = 30;
    vb_diagnosis d;
    int s = vb_diagnose(N_REC, rec, 100, &o, &d, err);
    if (!s) vb_diagnosis_free(&d);
    return s;
}

Test(alloc, each_allocation_fails_cleanly)
{
    fill_record();
    static const struct {
        const char *name;
        flow_fn fn;
    } flows[] = {
        {"modes", f_modes},
        {"frf", f_frf},
        {"simulate exact", f_exact},
        {"simulate newmark", f_newmark},
        {"simulate rk45", f_rk45},
        {"rspec", f_rspec},
        {"gm", f_gm},
        {"srs", f_srs},
        {"rsa", f_rsa},
        {"spectrum", f_spectrum},
        {"diagnose", f_diagnose},
    };
    for (size_t i = 0; i < sizeof flows / sizeof flows[0]; i++) {
        long n = each_alloc(flows[i].name, flows[i].fn);
        cr_log_info("%s: %ld allocations, each failed in turn", flows[i].name, n);
        cr_expect(n > 0, "%s makes no counted allocation", flows[i].name);
    }
}

Test(alloc, sticky_failure_after_the_first)
{
    /* every allocation from the n-th on fails: cleanup paths that allocate are exercised */
    fill_record();
    for (long n = 1; n < 40; n++) {
        vb_error err;
        vb_error_clear(&err);
        vb_alloc_fail_at(n, 1);
        int s = f_rsa(&err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) break;
        cr_assert_eq(s, VB_ENOMEM, "allocation %ld on: %d (%s)", n, s, err.message);
    }
}

Test(alloc, counter_and_injection)
{
    vb_alloc_fail_at(2, 0);
    void *a = vb_malloc(8), *b = vb_malloc(8), *c = vb_calloc(2, 8);
    cr_assert(a && !b && c);
    cr_assert_eq(vb_alloc_count(), 3);
    cr_assert_eq(vb_alloc_failed(), 1);
    free(a), free(c);
    vb_alloc_fail_at(0, 0);
    cr_assert_null(vb_calloc((size_t)-1, 16)); /* overflow of n * size */
    void *d = vb_realloc_array(NULL, 4, 8);
    cr_assert_not_null(d);
    cr_assert_null(vb_realloc_array(d, (size_t)-1, 8));
    free(d);
}
