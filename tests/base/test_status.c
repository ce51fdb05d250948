/*
 * test_status.c: every status code of VB_STATUS_LIST, triggered by a real
 * library call (issue 9: a status no test triggers is a status nobody checked).
 *
 * The table below holds one trigger per status; the test walks the X-macro list
 * itself, so a code added to vibra/base/error.h without a trigger here fails.
 * Each trigger must return its status, record it in the vb_error, and (except
 * VB_OK) leave a message. CLI cases of the same conditions, with exit statuses:
 * tests/cli/t_nonfinite.sh, t_io_errors.sh, t_alloc.sh, t_bad_input.sh.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "base/eig_sym_internal.h"
#include "vibra/vibra.h"
#include "vibra/base/alloc.h"
#include "vibra/write/outfile.h"

typedef int (*trigger_fn)(vb_error *err);

static const char sdof_yaml[] = "masses:\n  - {dof: x, m: 2.5}\n"
                                "springs:\n  - {between: [ground, x], k: 385.0}\n";

static int parse(const char *text, vb_model **m, vb_error *err)
{
    return vb_model_parse_yaml(text, strlen(text), "test.yaml", m, err);
}

static int t_ok(vb_error *err)
{
    vb_model *m = NULL;
    int s = parse(sdof_yaml, &m, err);
    vb_model_free(m);
    return s;
}

/* nfft below 8 */
static int t_einval(vb_error *err)
{
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = 4;
    vb_spectrum_plan *p = NULL;
    return vb_spectrum_plan_create(&o, 1000, &p, err);
}

/* the first allocation fails */
static int t_enomem(vb_error *err)
{
    vb_spectrum_plan *p = NULL;
    vb_alloc_fail_at(1, 0);
    int s = vb_spectrum_plan_create(NULL, 1000, &p, err);
    vb_alloc_fail_at(0, 0);
    vb_spectrum_plan_free(p);
    return s;
}

/* an output file in a directory that does not exist */
static int t_eio(vb_error *err)
{
    vb_outfile o;
    int s = vb_outfile_open(&o, "/nonexistent-vibra-dir/out.csv", err);
    if (s == VB_OK) vb_outfile_abort(&o);
    return s;
}

static int t_eparse(vb_error *err)
{
    vb_model *m = NULL;
    int s = parse("masses: [ {dof: x, m: 1\n", &m, err);
    vb_model_free(m);
    return s;
}

static int t_emodel(vb_error *err)
{
    vb_model *m = NULL;
    int s = parse("masses:\n  - {dof: x, m: -2.5}\n", &m, err);
    vb_model_free(m);
    return s;
}

/* an indefinite full mass matrix: dsygvd's Cholesky factorisation fails */
static int t_enotposdef(vb_error *err)
{
    const double M[4] = {1, 2, 2, 1}, K[4] = {3, -1, -1, 2};
    double lambda[2], phi[4];
    return vb_eig_sym_solve(2, M, K, lambda, phi, err);
}

static vb_model *chain2(double k, double c)
{
    vb_model *m = vb_model_create("two");
    vb_model_add_dof(m, "a", VB_DOF_TRANSLATION, 1.0, 0, NULL, NULL);
    vb_model_add_dof(m, "b", VB_DOF_TRANSLATION, 1.0, 0, NULL, NULL);
    vb_model_add_element(m, VB_ELEMENT_SPRING, NULL, VB_GROUND, 0, k, 0, 0, NULL);
    vb_model_add_element(m, VB_ELEMENT_SPRING, NULL, VB_GROUND, 1, k, 0, 0, NULL);
    if (c > 0) vb_model_add_element(m, VB_ELEMENT_DAMPER, NULL, 0, 1, c, 0, 0, NULL);
    return m;
}

/* an undamped system driven exactly at its natural frequency */
static int t_esingular(vb_error *err)
{
    vb_model *m = chain2(400, 0);
    vb_system sys;
    int s = vb_model_assemble(m, &sys, err);
    double f = sqrt(400.0) / (2 * 3.14159265358979323846), re, im;
    if (!s) s = vb_frf_eval(&sys, 0, 0, NULL, 1, &f, &re, &im, err);
    vb_system_free(&sys);
    vb_model_free(m);
    return s;
}

static int sink(void *user, double t, size_t n, const double *x, const double *v, const double *a)
{
    (void)user, (void)t, (void)n, (void)x, (void)v, (void)a;
    return 0;
}

/* rk45 on a two-DOF model with initial displacement; opts adjusted by the caller */
static int rk45(vb_transient_opts *o, vb_transient_method method, vb_error *err)
{
    vb_model *m = chain2(400, 3);
    vb_system sys;
    vb_loads loads;
    vb_loads_init(&loads);
    int s = vb_model_assemble(m, &sys, err);
    vb_initial ic = {.dof = 0, .x = 0.01};
    if (!s) s = vb_loads_add_initial(&loads, &ic, err);
    o->method = method;
    if (!s) s = vb_transient_solve(&sys, &loads, o, sink, NULL, err);
    vb_loads_free(&loads);
    vb_system_free(&sys);
    vb_model_free(m);
    return s;
}

/* a growing oscillation: the decay fit finds no decaying pole */
static int t_enoconv(vb_error *err)
{
    double x[400];
    for (size_t i = 0; i < 400; i++)
        x[i] = exp(0.01 * (double)i) * sin(0.2113 * (double)i);
    vb_decay_fit fit;
    return vb_damping_fit(400, x, 100, &fit, err);
}

static int t_emaxsteps(vb_error *err)
{
    vb_transient_opts o = vb_transient_opts_default();
    o.duration_s = 10, o.dt_s = 0.01, o.max_steps = 5;
    return rk45(&o, VB_TRANSIENT_RK45, err);
}

/* k = c = 1e308: finite input, but dgeev's scaling overflows to an infinite root */
static int t_elapack(vb_error *err)
{
    vb_model *m = chain2(1e308, 1e308);
    vb_system sys;
    vb_modes modes;
    int s = vb_model_assemble(m, &sys, err);
    if (!s) s = vb_modal_solve(&sys, NULL, &modes, err);
    if (!s) vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(m);
    return s;
}

/* the closed-form method on two DOFs */
static int t_eunsupported(vb_error *err)
{
    vb_transient_opts o = vb_transient_opts_default();
    o.duration_s = 1, o.dt_s = 0.01;
    return rk45(&o, VB_TRANSIENT_ANALYTIC, err);
}

/* a record of 1e300 m/s²: the Arias intensity overflows */
static int t_erange(vb_error *err)
{
    double a[256];
    for (size_t i = 0; i < 256; i++)
        a[i] = 1e300 * sin(0.37 * (double)i);
    vb_gm g;
    return vb_gm_solve(256, 0.01, a, NULL, &g, err);
}

static const struct {
    int status;
    trigger_fn fn;
} triggers[] = {
    {VB_OK, t_ok},
    {VB_EINVAL, t_einval},
    {VB_ENOMEM, t_enomem},
    {VB_EIO, t_eio},
    {VB_EPARSE, t_eparse},
    {VB_EMODEL, t_emodel},
    {VB_ENOTPOSDEF, t_enotposdef},
    {VB_ESINGULAR, t_esingular},
    {VB_ENOCONV, t_enoconv},
    {VB_EMAXSTEPS, t_emaxsteps},
    {VB_ELAPACK, t_elapack},
    {VB_EUNSUPPORTED, t_eunsupported},
    {VB_ERANGE, t_erange},
};

static const struct {
    int status;
    const char *name;
} all[] = {
#define VB_STATUS_ROW(name, value, exit_code, message) {name, #name},
    VB_STATUS_LIST(VB_STATUS_ROW)
#undef VB_STATUS_ROW
};

Test(status, every_code_is_triggered_by_a_library_call)
{
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
        size_t t = 0;
        while (t < sizeof triggers / sizeof triggers[0] && triggers[t].status != all[i].status)
            t++;
        cr_assert(t < sizeof triggers / sizeof triggers[0], "no trigger for %s", all[i].name);
        vb_error err;
        vb_error_clear(&err);
        int s = triggers[t].fn(&err);
        cr_expect_eq(s, all[i].status, "%s: got %d (%s: %s)", all[i].name, s, vb_strerror(s),
                     err.message);
        if (all[i].status == VB_OK) continue;
        cr_expect_eq(err.status, all[i].status, "%s: vb_error holds %d", all[i].name, err.status);
        cr_expect(err.message[0] != '\0', "%s: no message", all[i].name);
    }
}

Test(status, exit_codes_follow_the_convention)
{
    /* 1 numerical failure, 2 bad input (overflow of the input's range too), 3 I/O */
    cr_assert_eq(vb_status_exit_code(VB_ENOMEM), 1);
    cr_assert_eq(vb_status_exit_code(VB_ELAPACK), 1);
    cr_assert_eq(vb_status_exit_code(VB_ERANGE), 2);
    cr_assert_eq(vb_status_exit_code(VB_EUNSUPPORTED), 2);
    cr_assert_eq(vb_status_exit_code(VB_EIO), 3);
}
