/*
 * test_transient.c: time integration against closed forms and properties.
 *
 * References: x = 0.01 sin 2t for m = 5, k = 20, v0 = 0.02 (the issue);
 * free decay of m = 5, k = 10, x0 = 2 at ζ = 0.1, 1, 2 (cross-checked between
 * the analytic closed forms and the matrix-exponential method, which share no
 * code); the undamped resonant response F/(2k)(sin ωt − ωt cos ωt); the ramp
 * response (r/k)(t − sin(ωt)/ω); the impulse response p/(mωd) e^{−ζωt} sin ωd t;
 * the relative response to constant ground acceleration −A/ω² (1 − cos ωt).
 * Properties: convergence orders, energy conservation of average acceleration.
 */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "check.h"
#include "response/sdof_step_internal.h"
#include "response/transient_impl.h"
#include "base/util_internal.h"
#include "vibra/response/sdof.h"
#include "vibra/base/alloc.h"
#include "vibra/base/expm.h"
#include "vibra/response/transient.h"

typedef struct rec {
    size_t n, cap, dofs;
    double *t, *x, *v, *a; /* sample-major: x[k*dofs + i] */
    double energy_min, energy_max;
    const vb_system *sys;
} rec;

static int sink(void *u, double t, size_t n, const double *x, const double *v, const double *a)
{
    rec *r = u;
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 256;
        r->t = realloc(r->t, r->cap * sizeof(double));
        r->x = realloc(r->x, r->cap * n * sizeof(double));
        r->v = realloc(r->v, r->cap * n * sizeof(double));
        r->a = realloc(r->a, r->cap * n * sizeof(double));
    }
    r->dofs = n;
    r->t[r->n] = t;
    memcpy(r->x + r->n * n, x, n * sizeof(double));
    memcpy(r->v + r->n * n, v, n * sizeof(double));
    memcpy(r->a + r->n * n, a, n * sizeof(double));
    r->n++;
    return 0;
}

static void rec_free(rec *r)
{
    free(r->t), free(r->x), free(r->v), free(r->a);
    memset(r, 0, sizeof *r);
}

static void sdof(double m, double k, double c, vb_model **md, vb_system *s)
{
    *md = vb_model_create("sdof");
    cr_assert_eq(vb_model_add_dof(*md, "x", VB_DOF_TRANSLATION, m, 0, NULL, NULL), 0);
    cr_assert_eq(vb_model_add_element(*md, VB_ELEMENT_SPRING, NULL, VB_GROUND, 0, k, 0, 0, NULL),
                 0);
    if (c > 0)
        cr_assert_eq(
            vb_model_add_element(*md, VB_ELEMENT_DAMPER, NULL, VB_GROUND, 0, c, 0, 0, NULL), 0);
    cr_assert_eq(vb_model_assemble(*md, s, NULL), 0);
}

static rec simulate(const vb_system *s, const vb_loads *l, vb_transient_method meth, double T,
                    double dt)
{
    vb_transient_opts o = vb_transient_opts_default();
    o.method = meth, o.duration_s = T, o.dt_s = dt, o.steps_per_period = 0;
    o.rtol = 1e-11, o.atol = 1e-14;
    rec r = {0};
    vb_error e;
    int st = vb_transient_solve(s, l, &o, sink, &r, &e);
    cr_assert_eq(st, VB_OK, "%s: %s", vb_transient_method_name(meth), e.message);
    return r;
}

static void initial(vb_loads *l, double x, double v)
{
    vb_initial ic = {.dof = 0, .x = x, .v = v};
    cr_assert_eq(vb_loads_add_initial(l, &ic, NULL), 0);
}

Test(transient, expm_rotation_and_nilpotent)
{
    double w = 37.3, A[4] = {0, -w, w, 0}, E[4];
    cr_assert_eq(vb_expm(2, A, E, NULL), 0);
    check_close(E[0], cos(w), 0, 1e-13);
    check_close(E[2], sin(w), 0, 1e-13);
    check_close(E[1], -sin(w), 0, 1e-13);
    double N[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, F[9];
    cr_assert_eq(vb_expm(3, N, F, NULL), 0);
    double want[9] = {1, 0, 0, 1, 1, 0, 0.5, 1, 1};
    for (int i = 0; i < 9; i++)
        check_close(F[i], want[i], 0, 1e-15);
}

Test(transient, issue_sdof_every_method)
{
    vb_model *md;
    vb_system s;
    sdof(5, 20, 0, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    initial(&l, 0, 0.02);
    vb_transient_method ms[] = {VB_TRANSIENT_ANALYTIC, VB_TRANSIENT_EXACT, VB_TRANSIENT_RK45,
                                VB_TRANSIENT_NEWMARK};
    double tol[] = {1e-16, 1e-14, 1e-11, 2e-5}; /* Newmark: phase error ~ (ωh)²/12 ωt */
    for (int m = 0; m < 4; m++) {
        rec r = simulate(&s, &l, ms[m], 10, 0.01);
        cr_assert_eq(r.n, 1001);
        for (size_t k = 0; k < r.n; k++) {
            check_close(r.x[k], 0.01 * sin(2 * r.t[k]), 0, tol[m]);
            check_close(r.v[k], 0.02 * cos(2 * r.t[k]), 0, 2 * tol[m]);
        }
        rec_free(&r);
    }
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, free_decay_zeta_0p1_1_2)
{
    double m = 5, k = 10, wn = sqrt(2.0), zetas[] = {0.1, 1.0, 2.0};
    for (int z = 0; z < 3; z++) {
        vb_model *md;
        vb_system s;
        sdof(m, k, 2 * zetas[z] * sqrt(k * m), &md, &s);
        vb_loads l;
        vb_loads_init(&l);
        initial(&l, 2, 0);
        rec an = simulate(&s, &l, VB_TRANSIENT_ANALYTIC, 30, 0.05);
        rec ex = simulate(&s, &l, VB_TRANSIENT_EXACT, 30, 0.05);
        rec rk = simulate(&s, &l, VB_TRANSIENT_RK45, 30, 0.05);
        for (size_t i = 0; i < an.n; i++) {
            check_close(ex.x[i], an.x[i], 0, 1e-12);
            check_close(ex.v[i], an.v[i], 0, 1e-12);
            check_close(rk.x[i], an.x[i], 0, 1e-9);
        }
        if (z == 1) /* critical: x = x0 e^{−ωt}(1 + ωt) */
            for (size_t i = 0; i < an.n; i += 37)
                check_close(an.x[i], 2 * exp(-wn * an.t[i]) * (1 + wn * an.t[i]), 1e-13, 1e-300);
        rec_free(&an), rec_free(&ex), rec_free(&rk);
        vb_loads_free(&l);
        vb_system_free(&s);
        vb_model_free(md);
    }
}

Test(transient, forced_steady_state_amplitude_and_phase)
{
    double m = 1.3, k = 180, zeta = 0.1, F0 = 2.5, f = 1.9;
    vb_model *md;
    vb_system s;
    sdof(m, k, 2 * zeta * sqrt(k * m), &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    vb_load h = {.kind = VB_LOAD_HARMONIC, .dof = 0, .amplitude = F0, .freq_hz = f};
    cr_assert_eq(vb_loads_add(&l, &h, NULL), 0);
    vb_sdof_params p = vb_sdof_params_default();
    p.m_kg = m, p.k_n_m = k, p.zeta_given = 1, p.zeta = zeta, p.force_given = 1;
    p.F0_n = F0, p.freq_hz = f;
    vb_sdof_result sr;
    cr_assert_eq(vb_sdof_solve(&p, &sr, NULL), 0);
    rec an = simulate(&s, &l, VB_TRANSIENT_ANALYTIC, 60, 0.001);
    rec ex = simulate(&s, &l, VB_TRANSIENT_EXACT, 60, 0.001);
    /* after 60 s the transient is e^{−ζωn t} ~ 1e-30: x = X sin(Ωt − θ) */
    double W = 2 * VB_PI * f;
    for (size_t i = an.n - 2000; i < an.n; i++) {
        double want = sr.steady_amplitude_m * sin(W * an.t[i] - sr.phase_lag_rad);
        check_close(an.x[i], want, 0, 1e-12 * sr.steady_amplitude_m);
        check_close(ex.x[i], want, 0, 1e-12 * sr.steady_amplitude_m); /* generated exactly */
    }
    rec_free(&an), rec_free(&ex);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, undamped_resonance_grows_linearly)
{
    double m = 2, k = 8 * VB_PI * VB_PI, F = 3; /* ωn = 2π */
    vb_model *md;
    vb_system s;
    sdof(m, k, 0, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    vb_load h = {.kind = VB_LOAD_HARMONIC, .dof = 0, .amplitude = F, .freq_hz = 1.0};
    cr_assert_eq(vb_loads_add(&l, &h, NULL), 0);
    rec an = simulate(&s, &l, VB_TRANSIENT_ANALYTIC, 20, 0.01);
    rec rk = simulate(&s, &l, VB_TRANSIENT_RK45, 20, 0.01);
    double w = 2 * VB_PI;
    for (size_t i = 0; i < an.n; i++) {
        double t = an.t[i], want = F / (2 * k) * (sin(w * t) - w * t * cos(w * t));
        check_close(an.x[i], want, 0, 1e-12);
        check_close(rk.x[i], want, 0, 1e-8);
    }
    rec_free(&an), rec_free(&rk);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

/* max |x − x_ref| over the samples at the coarse grid of step H. */
static double max_err(const vb_system *s, const vb_loads *l, vb_transient_method meth,
                      const vb_transient_opts *base, double T, double h)
{
    vb_transient_opts o = *base;
    o.method = meth, o.duration_s = T, o.dt_s = h, o.steps_per_period = 0;
    rec r = {0}, ref = {0};
    cr_assert_eq(vb_transient_solve(s, l, &o, sink, &r, NULL), 0);
    o.method = VB_TRANSIENT_ANALYTIC;
    cr_assert_eq(vb_transient_solve(s, l, &o, sink, &ref, NULL), 0);
    double e = 0;
    for (size_t i = 0; i < r.n; i++)
        e = fmax(e, fabs(r.x[i] - ref.x[i]));
    rec_free(&r), rec_free(&ref);
    return e;
}

static void order(vb_transient_method meth, vb_transient_opts o, double h, double want,
                  const char *what)
{
    vb_model *md;
    vb_system s;
    sdof(1.0, 4 * VB_PI * VB_PI, 2 * 0.05 * 2 * VB_PI, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    initial(&l, 0.01, -0.03);
    vb_load hm = {.kind = VB_LOAD_HARMONIC, .dof = 0, .amplitude = 1.0, .freq_hz = 0.7};
    cr_assert_eq(vb_loads_add(&l, &hm, NULL), 0);
    double e1 = max_err(&s, &l, meth, &o, 4, h), e2 = max_err(&s, &l, meth, &o, 4, h / 2);
    double got = log2(e1 / e2);
    cr_log_info("%s: observed order %.3f (errors %.3g, %.3g)", what, got, e1, e2);
    cr_assert(fabs(got - want) < 0.25, "%s: observed order %.3f, want %g (errors %g, %g)", what,
              got, want, e1, e2);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, observed_orders_of_convergence)
{
    vb_transient_opts o = vb_transient_opts_default();
    order(VB_TRANSIENT_NEWMARK, o, 0.01, 2, "average acceleration");
    o.beta = 1.0 / 6;
    order(VB_TRANSIENT_NEWMARK, o, 0.01, 2, "linear acceleration");
    o.beta = 0.3025, o.gamma = 0.6;
    order(VB_TRANSIENT_NEWMARK, o, 0.002, 1, "Newmark gamma = 0.6");
    o = vb_transient_opts_default();
    o.alpha = -0.1;
    order(VB_TRANSIENT_HHT, o, 0.01, 2, "HHT alpha = -0.1");
    o.adaptive = 0;
    order(VB_TRANSIENT_RK45, o, 0.04, 5, "Dormand-Prince fixed step");
}

/* max |x − x_ref| at the samples of step h, reference rk45 at rtol 1e-12. */
static double err_vs_rk45(const vb_system *s, const vb_loads *l, double T, double h)
{
    vb_transient_opts o = vb_transient_opts_default();
    o.duration_s = T, o.dt_s = h, o.steps_per_period = 0;
    rec r = {0}, ref = {0};
    cr_assert_eq(vb_transient_solve(s, l, &o, sink, &r, NULL), 0);
    o.method = VB_TRANSIENT_RK45, o.rtol = 1e-12, o.atol = 1e-15;
    cr_assert_eq(vb_transient_solve(s, l, &o, sink, &ref, NULL), 0);
    double e = 0;
    for (size_t i = 0; i < r.n; i++)
        e = fmax(e, fabs(r.x[i] - ref.x[i]));
    rec_free(&r), rec_free(&ref);
    return e;
}

Test(transient, exact_for_half_sine_and_harmonic_loads)
{
    vb_model *md;
    vb_system s;
    sdof(1.0, 4 * VB_PI * VB_PI, 2 * 0.05 * 2 * VB_PI, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    /* a half-sine pulse longer than the run: generated exactly by its oscillator
     * (issue 9; it was held linearly between steps, second order) */
    vb_load p = {.kind = VB_LOAD_PULSE,
                 .dof = 0,
                 .amplitude = 1.0,
                 .duration_s = 10.0,
                 .shape = VB_PULSE_HALF_SINE};
    cr_assert_eq(vb_loads_add(&l, &p, NULL), 0);
    double e1 = err_vs_rk45(&s, &l, 4, 0.02), e2 = err_vs_rk45(&s, &l, 4, 0.01);
    cr_log_info("exact, smooth pulse: errors %.3g, %.3g against rk45 at rtol 1e-12", e1, e2);
    cr_assert(e1 < 1e-11 && e2 < 1e-11, "exact, half-sine pulse: errors %g, %g", e1, e2);
    vb_loads_free(&l);
    /* harmonic loads are generated exactly: error at rounding level even at 20 steps/period */
    vb_transient_opts o = vb_transient_opts_default();
    vb_load hm = {
        .kind = VB_LOAD_HARMONIC, .dof = 0, .amplitude = 1.0, .freq_hz = 0.7, .phase_rad = 0.4};
    cr_assert_eq(vb_loads_add(&l, &hm, NULL), 0);
    initial(&l, 0.01, -0.03);
    double e = max_err(&s, &l, VB_TRANSIENT_EXACT, &o, 20, 0.07);
    cr_assert(e < 1e-14, "exact with a harmonic load: error %g", e);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, average_acceleration_conserves_energy)
{
    double m[] = {1.0, 2.0, 1.5};
    vb_model *md = vb_model_create("c");
    const char *names[] = {"a", "b", "c"};
    for (int i = 0; i < 3; i++) {
        cr_assert_eq(vb_model_add_dof(md, names[i], VB_DOF_TRANSLATION, m[i], 0, NULL, NULL), 0);
        cr_assert_eq(vb_model_add_element(md, VB_ELEMENT_SPRING, NULL, i ? i - 1 : VB_GROUND, i,
                                          100.0 * (i + 1), 0, 0, NULL),
                     0);
    }
    vb_system s;
    cr_assert_eq(vb_model_assemble(md, &s, NULL), 0);
    vb_loads l;
    vb_loads_init(&l);
    vb_initial ic = {.dof = 2, .x = 0.1, .v = 0.3};
    cr_assert_eq(vb_loads_add_initial(&l, &ic, NULL), 0);
    rec r = simulate(&s, &l, VB_TRANSIENT_NEWMARK, 200, 0.05); /* ~2 steps per short period */
    double E0 = 0;
    for (size_t k = 0; k < r.n; k++) {
        const double *x = r.x + 3 * k, *v = r.v + 3 * k;
        double E = 0;
        for (int i = 0; i < 3; i++) {
            E += 0.5 * m[i] * v[i] * v[i];
            for (int j = 0; j < 3; j++)
                E += 0.5 * x[i] * s.K[j * 3 + i] * x[j];
        }
        if (k == 0) E0 = E;
        check_close(E, E0, 1e-12, 0);
    }
    rec_free(&r);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, exact_for_tabulated_ramp_impulse_and_ground)
{
    double m = 2, k = 50, wn = 5;
    vb_model *md;
    vb_system s;
    sdof(m, k, 0, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    double ts[] = {0, 2, 4}, fs[] = {0, 6, 12}; /* F = 3 t */
    vb_load tb = {.kind = VB_LOAD_TABLE, .dof = 0, .n_samples = 3, .t_s = ts, .value = fs};
    cr_assert_eq(vb_loads_add(&l, &tb, NULL), 0);
    rec r = simulate(&s, &l, VB_TRANSIENT_EXACT, 4, 0.1);
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i];
        check_close(r.x[i], 3.0 / k * (t - sin(wn * t) / wn), 0, 1e-13);
    }
    rec_free(&r);
    vb_loads_free(&l);
    vb_load im = {.kind = VB_LOAD_IMPULSE, .dof = 0, .amplitude = 0.7};
    cr_assert_eq(vb_loads_add(&l, &im, NULL), 0);
    r = simulate(&s, &l, VB_TRANSIENT_EXACT, 4, 0.1);
    for (size_t i = 0; i < r.n; i++)
        check_close(r.x[i], 0.7 / (m * wn) * sin(wn * r.t[i]), 0, 1e-14);
    rec_free(&r);
    vb_loads_free(&l);
    double ta[] = {0, 10}, ag[] = {1.5, 1.5};
    vb_load g = {.kind = VB_LOAD_GROUND, .dof = -1, .n_samples = 2, .t_s = ta, .value = ag};
    cr_assert_eq(vb_loads_add(&l, &g, NULL), 0);
    r = simulate(&s, &l, VB_TRANSIENT_EXACT, 4, 0.1);
    for (size_t i = 0; i < r.n; i++)
        check_close(r.x[i], -1.5 / (wn * wn) * (1 - cos(wn * r.t[i])), 0, 1e-14);
    rec_free(&r);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, bad_input)
{
    vb_model *md;
    vb_system s;
    sdof(1, 4e4, 0, &md, &s); /* fn = 31.8 Hz */
    vb_transient_opts o = vb_transient_opts_default();
    vb_error e;
    rec r = {0};
    o.duration_s = -1;
    cr_assert_eq(vb_transient_solve(&s, NULL, &o, sink, &r, &e), VB_ERANGE);
    o.duration_s = 1, o.dt_s = 0;
    cr_assert_eq(vb_transient_solve(&s, NULL, &o, sink, &r, &e), VB_ERANGE);
    o.dt_s = 2;
    cr_assert_eq(vb_transient_solve(&s, NULL, &o, sink, &r, &e), VB_ERANGE);
    o.dt_s = 0.01, o.method = VB_TRANSIENT_NEWMARK; /* 3 steps per period */
    cr_assert_eq(vb_transient_solve(&s, NULL, &o, sink, &r, &e), VB_ERANGE);
    cr_assert(strstr(e.message, "step too large"), "%s", e.message);
    o.steps_per_period = 0, o.beta = 0, o.gamma = 0.5, o.dt_s = 0.015; /* central difference:
                                                                          ωh = 3 > 2, unstable */
    cr_assert_eq(vb_transient_solve(&s, NULL, &o, sink, &r, &e), VB_ERANGE);
    cr_assert(strstr(e.message, "unstable"), "%s", e.message);
    rec_free(&r);
    vb_system_free(&s);
    vb_model_free(md);
}

/* GSL reference: y' = [v; M⁻¹(f − Cv − Kx)] integrated by gsl_odeiv2's rk8pd. */
typedef struct gsl_ctx {
    const vb_system *s;
    const vb_loads *l;
    double f[8], w[8];
} gsl_ctx;

static int gsl_rhs(double t, const double *y, double *dy, void *p)
{
    gsl_ctx *c = p;
    size_t n = c->s->n;
    vb_loads_eval(c->l, c->s, t, c->f, c->w);
    for (size_t i = 0; i < n; i++) {
        double r = c->f[i];
        for (size_t j = 0; j < n; j++)
            r -= c->s->C[j * n + i] * y[n + j] + c->s->K[j * n + i] * y[j];
        dy[i] = y[n + i];
        dy[n + i] = r / c->s->M[i * n + i]; /* lumped (diagonal) M */
    }
    return GSL_SUCCESS;
}

Test(transient, three_dof_nonproportional_against_gsl_rk8pd)
{
    double m[] = {1.3, 0.8, 2.1};
    vb_model *md = vb_model_create("c");
    const char *names[] = {"a", "b", "c"};
    for (int i = 0; i < 3; i++) {
        cr_assert_eq(vb_model_add_dof(md, names[i], VB_DOF_TRANSLATION, m[i], 0, NULL, NULL), 0);
        long a = i ? i - 1 : VB_GROUND;
        cr_assert_eq(
            vb_model_add_element(md, VB_ELEMENT_SPRING, NULL, a, i, 300.0 + 70 * i, 0, 0, NULL), 0);
    }
    cr_assert_eq(vb_model_add_element(md, VB_ELEMENT_DAMPER, NULL, 1, 2, 2.5, 0, 0, NULL), 0);
    vb_system s;
    cr_assert_eq(vb_model_assemble(md, &s, NULL), 0);
    vb_loads l;
    vb_loads_init(&l);
    vb_load h = {.kind = VB_LOAD_HARMONIC, .dof = 2, .amplitude = 4.0, .freq_hz = 1.7};
    double ts[] = {0, 0.5, 1.0, 3.0}, fs[] = {0, 3, -2, 0};
    vb_load tb = {.kind = VB_LOAD_TABLE, .dof = 0, .n_samples = 4, .t_s = ts, .value = fs};
    vb_initial ic = {.dof = 1, .x = 0.02, .v = -0.1};
    cr_assert_eq(vb_loads_add(&l, &h, NULL), 0);
    cr_assert_eq(vb_loads_add(&l, &tb, NULL), 0);
    cr_assert_eq(vb_loads_add_initial(&l, &ic, NULL), 0);
    rec ex = simulate(&s, &l, VB_TRANSIENT_EXACT, 6, 0.05);
    rec rk = simulate(&s, &l, VB_TRANSIENT_RK45, 6, 0.05);
    gsl_ctx c = {.s = &s, .l = &l};
    gsl_odeiv2_system sys = {gsl_rhs, NULL, 6, &c};
    gsl_odeiv2_driver *d =
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4, 1e-13, 1e-13);
    double y[6] = {0, 0.02, 0, 0, -0.1, 0}, t = 0;
    double worst_ex = 0, worst_rk = 0;
    for (size_t k = 1; k < ex.n; k++) {
        /* stop at each sample so the table's kinks (on the grid) are step ends */
        cr_assert_eq(gsl_odeiv2_driver_apply(d, &t, ex.t[k], y), GSL_SUCCESS);
        for (int i = 0; i < 3; i++) {
            worst_ex = fmax(worst_ex, fabs(ex.x[3 * k + i] - y[i]));
            worst_rk = fmax(worst_rk, fabs(rk.x[3 * k + i] - y[i]));
        }
    }
    gsl_odeiv2_driver_free(d);
    cr_log_info("3-DOF vs GSL rk8pd: exact %.3g, rk45 %.3g", worst_ex, worst_rk);
    cr_assert(worst_ex < 1e-10, "exact vs GSL: %g", worst_ex); /* loads linear or harmonic */
    cr_assert(worst_rk < 1e-8, "rk45 vs GSL: %g", worst_rk);
    rec_free(&ex), rec_free(&rk);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, analytic_superposition_loads_against_exact_and_rk45)
{
    double m = 2.0, k = 50.0, c = 1.3;
    vb_model *md;
    vb_system s;
    sdof(m, k, c, &md, &s);
    double ts[] = {0.2, 0.7, 1.5, 2.0}, fs[] = {0.0, 3.0, -2.0, 0.0}; /* continuous */
    double fj[] = {1.0, 3.0, -2.0, 0.5}; /* jumps where the table starts and ends */
    vb_load piecewise[] = {
        {.kind = VB_LOAD_RAMP, .dof = 0, .rate = 3.0, .t0_s = 0.3, .t1_s = 1.2},
        {.kind = VB_LOAD_PULSE,
         .dof = 0,
         .amplitude = 4.0,
         .duration_s = 1.0,
         .t0_s = 0.5,
         .shape = VB_PULSE_TRIANGULAR},
        {.kind = VB_LOAD_TABLE, .dof = 0, .n_samples = 4, .t_s = ts, .value = fs},
        {.kind = VB_LOAD_GROUND, .dof = -1, .n_samples = 4, .t_s = ts, .value = fs},
        {.kind = VB_LOAD_PULSE,
         .dof = 0,
         .amplitude = 4.0,
         .duration_s = 0.6,
         .t0_s = 0.4,
         .shape = VB_PULSE_RECTANGULAR},
        {.kind = VB_LOAD_PULSE,
         .dof = 0,
         .amplitude = 4.0,
         .duration_s = 0.6,
         .t0_s = 0.4,
         .shape = VB_PULSE_HALF_SINE},
        {.kind = VB_LOAD_TABLE, .dof = 0, .n_samples = 4, .t_s = ts, .value = fj},
    };
    for (int i = 0; i < 7; i++) {
        vb_loads l;
        vb_loads_init(&l);
        cr_assert_eq(vb_loads_add(&l, &piecewise[i], NULL), 0);
        rec an = simulate(&s, &l, VB_TRANSIENT_ANALYTIC, 4, 0.1);
        /* piecewise linear with corners on the grid: the exact method is exact;
         * with jumps or a sine: compare with adaptive rk45 at rtol 1e-11 */
        int linear = i < 4;
        rec ref = simulate(&s, &l, linear ? VB_TRANSIENT_EXACT : VB_TRANSIENT_RK45, 4, 0.1);
        for (size_t j = 0; j < an.n; j++) {
            cr_assert(check_close_ok(an.x[j], ref.x[j], 0, linear ? 1e-13 : 1e-9),
                      "load %d t %g: %.17g vs %.17g", i, an.t[j], an.x[j], ref.x[j]);
            check_close(an.v[j], ref.v[j], 0, linear ? 1e-12 : 1e-8);
        }
        rec_free(&an), rec_free(&ref);
        vb_loads_free(&l);
    }
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, exact_sdof_equals_the_nigam_jennings_recurrence)
{
    /* Two independent implementations of the same exact piecewise-linear step:
     * the matrix exponential here and the closed-form coefficients of the
     * response-spectrum module (Nigam & Jennings 1969, Chopra Table 5.2.1). */
    double m = 1.7, w = 2 * VB_PI * 1.3, zeta = 0.04, dt = 0.013;
    vb_model *md;
    vb_system s;
    sdof(m, m * w * w, 2 * zeta * m * w, &md, &s);
    double ts[] = {0, 0.3, 0.9, 1.3}, fs[] = {0, 2.0, -1.5, 0};
    for (int i = 0; i < 4; i++)
        ts[i] = dt * round(ts[i] / dt); /* corners on the grid */
    vb_loads l;
    vb_loads_init(&l);
    vb_load tb = {.kind = VB_LOAD_TABLE, .dof = 0, .n_samples = 4, .t_s = ts, .value = fs};
    cr_assert_eq(vb_loads_add(&l, &tb, NULL), 0);
    initial(&l, 0.004, -0.02);
    rec r = simulate(&s, &l, VB_TRANSIENT_EXACT, 2.6, dt);
    vb_pl_coeffs c;
    vb_sdof_pl_coeffs(w, zeta, r.t[1] - r.t[0], &c);
    double u = 0.004, v = -0.02;
    for (size_t k = 1; k < r.n; k++) {
        double f0 = vb_load_eval(&l.load[0], r.t[k - 1]) / m,
               f1 = vb_load_eval(&l.load[0], r.t[k]) / m;
        double un = c.a11 * u + c.a12 * v + c.b11 * f0 + c.b12 * f1;
        double vn = c.a21 * u + c.a22 * v + c.b21 * f0 + c.b22 * f1;
        u = un, v = vn;
        check_close(r.x[k], u, 0, 1e-13);
        check_close(r.v[k], v, 0, 1e-12);
    }
    rec_free(&r);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, hht_damps_unresolved_modes_average_acceleration_does_not)
{
    /* ω h = 10, far beyond resolution, α = −0.05: the HHT amplification matrix
     * A = L⁻¹R of its defining equations (x₁ = x + hv + h²((½−β)a + βa₁),
     * v₁ = v + h((1−γ)a + γa₁), a₁ + (1+α)ω²x₁ − αω²x = 0), applied here step by
     * step, must reproduce the integrator (spectral radius 0.913: 200 steps shrink
     * the energy to 2e-16 of its start); average acceleration keeps the energy. */
    double w2 = 1.0e4, h = 0.1, al = -0.05, be = (1 - al) * (1 - al) / 4, ga = 0.5 - al;
    vb_model *md;
    vb_system s;
    sdof(1.0, w2, 0, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    initial(&l, 0.01, 0);
    rec r = simulate(&s, &l, VB_TRANSIENT_HHT, 20.0, h);
    double L[9] = {1, 0, (1 + al) * w2, 0, 1, 0, -h * h * be, -h * ga, 1}; /* column-major */
    double A[9] = {1, 0, al * w2, h, 1, 0, h * h * (0.5 - be), h * (1 - ga), 0};
    lapack_int piv[3];
    cr_assert_eq(LAPACKE_dgesv(LAPACK_COL_MAJOR, 3, 3, L, 3, piv, A, 3), 0); /* A = L⁻¹R */
    double y[3] = {0.01, 0, -w2 * 0.01};
    for (size_t k = 1; k < r.n; k++) {
        double z[3];
        for (int i = 0; i < 3; i++)
            z[i] = A[i] * y[0] + A[3 + i] * y[1] + A[6 + i] * y[2];
        memcpy(y, z, sizeof y);
        check_close(r.x[k], y[0], 0, 1e-15);
        check_close(r.v[k], y[1], 0, 1e-13);
    }
    size_t k = r.n - 1;
    double E0 = 0.5 * w2 * 1e-4, E = 0.5 * r.v[k] * r.v[k] + 0.5 * w2 * r.x[k] * r.x[k];
    cr_assert(E < 1e-15 * E0, "HHT energy ratio %g", E / E0);
    rec_free(&r);
    r = simulate(&s, &l, VB_TRANSIENT_NEWMARK, 20.0, h);
    k = r.n - 1;
    check_close(0.5 * r.v[k] * r.v[k] + 0.5 * w2 * r.x[k] * r.x[k], E0, 1e-12, 0);
    rec_free(&r);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

Test(transient, impulses_between_samples_act_at_their_time)
{
    /* An impulse at t0 = 0.1234 s, between the 0.01 s samples, and one on a sample
     * (0.5 s): each method splits its step at t0, so the response matches the
     * closed form p/(m ωd) e^{−ζω(t−t0)} sin ωd(t − t0) (analytic method). */
    vb_model *md;
    vb_system s;
    sdof(2.0, 800.0, 3.0, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    vb_load p1 = {.kind = VB_LOAD_IMPULSE, .dof = 0, .amplitude = 0.7, .t0_s = 0.1234};
    vb_load p2 = {.kind = VB_LOAD_IMPULSE, .dof = 0, .amplitude = -0.4, .t0_s = 0.5};
    cr_assert_eq(vb_loads_add(&l, &p1, NULL), 0);
    cr_assert_eq(vb_loads_add(&l, &p2, NULL), 0);
    rec an = simulate(&s, &l, VB_TRANSIENT_ANALYTIC, 2, 0.01);
    vb_transient_method ms[] = {VB_TRANSIENT_EXACT, VB_TRANSIENT_RK45, VB_TRANSIENT_NEWMARK};
    /* Newmark at dt = 0.001 (ωh = 0.02): period error (ωh)²/12 gives a phase error of
     * 1.3e-3 rad by 2 s; an impulse misplaced to a sample would err by ω·3.4 ms = 0.07 */
    double tol[] = {1e-12, 1e-10, 3e-3}, dts[] = {0.01, 0.01, 0.001};
    for (int m = 0; m < 3; m++) {
        rec r = simulate(&s, &l, ms[m], 2, dts[m]);
        size_t stride = (size_t)llround(0.01 / dts[m]);
        double amp = 0.7 / (2.0 * 20.0); /* p/(m ω) */
        for (size_t k = 0; k < an.n; k++)
            cr_assert(check_close_ok(r.x[k * stride], an.x[k], 0, tol[m] * amp),
                      "%s t %g: %.17g vs %.17g", vb_transient_method_name(ms[m]), an.t[k],
                      r.x[k * stride], an.x[k]);
        rec_free(&r);
    }
    rec_free(&an);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

/* Issue 9: loads whose corners (jumps and kinks) fall between the output samples.
 * References: the SDOF closed forms from rest of a unit step g_s(τ), a unit ramp
 * g_r(τ) = ∫g_s and a started sine, combined by superposition (Duhamel):
 *   g_s = (1/k)[1 − e^{−ζωτ}(cos ωdτ + ζω/ωd sin ωdτ)]
 *   g_r = (1/k)[τ − 2ζ/ω + e^{−ζωτ}(2ζ/ω cos ωdτ + (2ζ² − 1)/ωd sin ωdτ)]
 *   sine: X sin(Ωτ − φ) + e^{−ζωτ}(A cos ωdτ + B sin ωdτ), X = (1/k)/√((1−r²)² + (2ζr)²),
 *         φ = atan2(2ζr, 1 − r²), A = X sin φ, B = (ζωA − XΩ cos φ)/ωd
 * A rectangular pulse is two steps, a triangle three ramps, a half sine two started
 * sines (at t0 and t0 + d), a table a step at each end plus a ramp at each sample. */
typedef struct i9_sdof {
    double m, k, c, w, z, wd;
} i9_sdof;

static const i9_sdof I9 = {1.3, 287.5, 1.66, 0, 0, 0};

static i9_sdof i9_make(void)
{
    i9_sdof s = I9;
    s.w = sqrt(s.k / s.m), s.z = s.c / (2 * sqrt(s.k * s.m)), s.wd = s.w * sqrt(1 - s.z * s.z);
    return s;
}

static double i9_step(const i9_sdof *s, double tau)
{
    if (tau <= 0) return 0;
    double e = exp(-s->z * s->w * tau);
    return (1 - e * (cos(s->wd * tau) + s->z * s->w / s->wd * sin(s->wd * tau))) / s->k;
}

static double i9_ramp(const i9_sdof *s, double tau)
{
    if (tau <= 0) return 0;
    double e = exp(-s->z * s->w * tau), z = s->z;
    return (tau - 2 * z / s->w +
            e * (2 * z / s->w * cos(s->wd * tau) + (2 * z * z - 1) / s->wd * sin(s->wd * tau))) /
           s->k;
}

static double i9_sine(const i9_sdof *s, double W, double tau)
{
    if (tau <= 0) return 0;
    double r = W / s->w, X = 1 / s->k / hypot(1 - r * r, 2 * s->z * r);
    double ph = atan2(2 * s->z * r, 1 - r * r), A = X * sin(ph);
    double B = (s->z * s->w * A - X * W * cos(ph)) / s->wd;
    return X * sin(W * tau - ph) +
           exp(-s->z * s->w * tau) * (A * cos(s->wd * tau) + B * sin(s->wd * tau));
}

/* Closed-form displacement at t of one load (ground: force −m a_g). */
static double i9_ref(const i9_sdof *s, const vb_load *l, double t)
{
    double A = l->amplitude, t0 = l->t0_s, d = l->duration_s;
    switch (l->kind) {
    case VB_LOAD_STEP:
        return A * i9_step(s, t - t0);
    case VB_LOAD_RAMP:
        return l->rate * (i9_ramp(s, t - t0) - i9_ramp(s, t - l->t1_s));
    case VB_LOAD_IMPULSE:
        return t <= t0 ? 0
                       : A / (s->m * s->wd) * exp(-s->z * s->w * (t - t0)) * sin(s->wd * (t - t0));
    case VB_LOAD_HARMONIC:
    case VB_LOAD_UNBALANCE:
        return A * i9_sine(s, VB_TWO_PI * l->freq_hz, t);
    case VB_LOAD_PULSE:
        if (l->shape == VB_PULSE_RECTANGULAR)
            return A * (i9_step(s, t - t0) - i9_step(s, t - t0 - d));
        if (l->shape == VB_PULSE_TRIANGULAR)
            return 2 * A / d *
                   (i9_ramp(s, t - t0) - 2 * i9_ramp(s, t - t0 - d / 2) + i9_ramp(s, t - t0 - d));
        return A * (i9_sine(s, VB_PI / d, t - t0) + i9_sine(s, VB_PI / d, t - t0 - d));
    case VB_LOAD_TABLE:
    case VB_LOAD_GROUND: {
        size_t n = l->n_samples;
        const double *ts = l->t_s, *v = l->value;
        double x = v[0] * i9_step(s, t - ts[0]) - v[n - 1] * i9_step(s, t - ts[n - 1]), prev = 0;
        for (size_t i = 0; i < n; i++) {
            double slope = i + 1 < n ? (v[i + 1] - v[i]) / (ts[i + 1] - ts[i]) : 0;
            x += (slope - prev) * i9_ramp(s, t - ts[i]);
            prev = slope;
        }
        return l->kind == VB_LOAD_GROUND ? -s->m * x : x;
    }
    }
    return 0;
}

static double i9_ts[] = {0.0333, 0.1717, 0.2571, 0.4141}, i9_vs[] = {0.5, 2.0, -1.0, 0.8};

/* Every load kind of vibra/load.h with its corners off the grids of 0.01 and 0.005 s. */
static const vb_load i9_loads[] = {
    {.kind = VB_LOAD_STEP, .amplitude = 2.385, .t0_s = 0.0105},
    {.kind = VB_LOAD_RAMP, .rate = 3.7, .t0_s = 0.1234, .t1_s = 0.4567},
    {.kind = VB_LOAD_IMPULSE, .amplitude = 0.0731, .t0_s = 0.1234},
    {.kind = VB_LOAD_PULSE,
     .shape = VB_PULSE_RECTANGULAR,
     .amplitude = 1.7,
     .t0_s = 0.2345,
     .duration_s = 0.3141},
    {.kind = VB_LOAD_PULSE,
     .shape = VB_PULSE_TRIANGULAR,
     .amplitude = 1.7,
     .t0_s = 0.2345,
     .duration_s = 0.3141},
    {.kind = VB_LOAD_PULSE,
     .shape = VB_PULSE_HALF_SINE,
     .amplitude = 1.7,
     .t0_s = 0.2345,
     .duration_s = 0.3141},
    {.kind = VB_LOAD_TABLE, .n_samples = 4, .t_s = i9_ts, .value = i9_vs},
    {.kind = VB_LOAD_GROUND, .dof = -1, .n_samples = 4, .t_s = i9_ts, .value = i9_vs},
    {.kind = VB_LOAD_HARMONIC, .amplitude = 1.1, .freq_hz = 3.3},
    {.kind = VB_LOAD_UNBALANCE, .amplitude = 0.9, .freq_hz = 1.9},
};
#define I9_N (sizeof i9_loads / sizeof i9_loads[0])

/* max |x − x_ref| / max |x_ref| over the samples of step h, one load. */
static double i9_err(const vb_load *ld, vb_transient_method meth, double h)
{
    i9_sdof c = i9_make();
    vb_model *md;
    vb_system s;
    sdof(c.m, c.k, c.c, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    cr_assert_eq(vb_loads_add(&l, ld, NULL), 0);
    rec r = simulate(&s, &l, meth, 1.5, h);
    double e = 0, xm = 0;
    for (size_t i = 0; i < r.n; i++) {
        double want = i9_ref(&c, ld, r.t[i]);
        e = fmax(e, fabs(r.x[i] - want)), xm = fmax(xm, fabs(want));
    }
    rec_free(&r);
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
    return e / xm;
}

static const char *i9_name(const vb_load *l)
{
    static const char *shapes[] = {"half-sine pulse", "rectangular pulse", "triangular pulse"};
    return l->kind == VB_LOAD_PULSE ? shapes[l->shape] : vb_load_kind_name(l->kind);
}

Test(transient, issue9_exact_is_exact_for_corners_between_samples)
{
    /* rtol 1e-10 of the peak: round-off of a few hundred steps of the propagator
     * (about 1e-13 each) and the closed forms' cancellation near τ = 0 */
    for (size_t k = 0; k < I9_N; k++) {
        double e = i9_err(&i9_loads[k], VB_TRANSIENT_EXACT, 0.01);
        cr_log_info("exact, %s: relative error %.3g at dt = 0.01", i9_name(&i9_loads[k]), e);
        cr_expect(e < 1e-10, "exact, %s: relative error %.3g at dt = 0.01, want < 1e-10",
                  i9_name(&i9_loads[k]), e);
    }
}

Test(transient, issue9_newmark_second_order_for_corners_between_samples)
{
    /* Average acceleration: the error must fall by 4 when dt halves (order 2 ± 0.25);
     * a jump or kink sampled at the step ends instead of at its time errs by O(dt) */
    for (size_t k = 0; k < I9_N; k++) {
        double e1 = i9_err(&i9_loads[k], VB_TRANSIENT_NEWMARK, 0.01);
        double e2 = i9_err(&i9_loads[k], VB_TRANSIENT_NEWMARK, 0.005);
        double p = log2(e1 / e2);
        cr_log_info("newmark, %s: errors %.3g, %.3g, observed order %.3f", i9_name(&i9_loads[k]),
                    e1, e2, p);
        cr_expect(fabs(p - 2) < 0.25 && e1 < 0.05,
                  "newmark, %s: errors %.3g (dt 0.01), %.3g (0.005), observed order %.3f, want 2",
                  i9_name(&i9_loads[k]), e1, e2, p);
    }
}

/* Issue 9: the split steps allocate nothing and every allocation of a run (workspaces
 * of the propagators and LU factors made in init) fails cleanly: each of them made to
 * fail in turn gives VB_ENOMEM and no leak (LeakSanitizer in the sanitizer build). */
Test(transient, issue9_every_allocation_fails_cleanly)
{
    vb_model *md;
    vb_system s;
    sdof(1.3, 287.5, 1.66, &md, &s);
    vb_loads l;
    vb_loads_init(&l);
    for (size_t k = 0; k < I9_N; k++) {
        vb_load ld = i9_loads[k];
        ld.dof = ld.kind == VB_LOAD_GROUND ? -1 : 0;
        cr_assert_eq(vb_loads_add(&l, &ld, NULL), 0);
    }
    vb_transient_method ms[] = {VB_TRANSIENT_EXACT, VB_TRANSIENT_NEWMARK, VB_TRANSIENT_HHT,
                                VB_TRANSIENT_RK45};
    for (int m = 0; m < 4; m++) {
        vb_transient_opts o = vb_transient_opts_default();
        o.method = ms[m], o.duration_s = 0.6, o.dt_s = 0.01, o.steps_per_period = 0;
        rec r = {0};
        vb_alloc_fail_at(0, 0);
        cr_assert_eq(vb_transient_solve(&s, &l, &o, sink, &r, NULL), VB_OK);
        long n = vb_alloc_count();
        rec_free(&r);
        o.duration_s = 1.2; /* twice the steps (and pieces): the same allocations */
        vb_alloc_fail_at(0, 0);
        cr_assert_eq(vb_transient_solve(&s, &l, &o, sink, &r, NULL), VB_OK);
        cr_assert_eq(vb_alloc_count(), n, "%s: %ld allocations for 1.2 s, %ld for 0.6 s",
                     vb_transient_method_name(ms[m]), vb_alloc_count(), n);
        rec_free(&r);
        o.duration_s = 0.6;
        for (long i = 1; i <= n; i++) {
            vb_alloc_fail_at(i, 0);
            vb_error e;
            int st = vb_transient_solve(&s, &l, &o, sink, &r, &e);
            vb_alloc_fail_at(0, 0);
            cr_assert(st == VB_ENOMEM, "%s: allocation %ld of %ld: status %d",
                      vb_transient_method_name(ms[m]), i, n, st);
            rec_free(&r);
        }
        cr_log_info("%s: %ld allocations per run, none in the steps",
                    vb_transient_method_name(ms[m]), n);
    }
    vb_loads_free(&l);
    vb_system_free(&s);
    vb_model_free(md);
}

/* Method names: each parses back to its method and is its integrator's own
 * name; anything else is VB_EINVAL naming the choices (issue 9: one enum
 * table instead of a hand-written lookup returning -1). */
Test(transient, issue9_method_names_round_trip)
{
    const vb_integrator *integ[] = {&vb_integrator_exact, &vb_integrator_newmark,
                                    &vb_integrator_hht, &vb_integrator_rk45,
                                    &vb_integrator_analytic};
    const vb_transient_method ms[] = {VB_TRANSIENT_EXACT, VB_TRANSIENT_NEWMARK, VB_TRANSIENT_HHT,
                                      VB_TRANSIENT_RK45, VB_TRANSIENT_ANALYTIC};
    for (int i = 0; i < 5; i++) {
        vb_transient_method m = (vb_transient_method)-1;
        cr_assert_eq(vb_transient_method_parse(vb_transient_method_name(ms[i]), &m, NULL), VB_OK);
        cr_assert_eq(m, ms[i]);
        cr_assert_str_eq(vb_transient_method_name(ms[i]), integ[i]->name);
    }
    vb_error e;
    vb_transient_method m = VB_TRANSIENT_RK45;
    cr_assert_eq(vb_transient_method_parse("newmark-beta", &m, &e), VB_EINVAL);
    cr_assert_eq(m, VB_TRANSIENT_RK45, "unchanged on error");
    cr_assert(strstr(e.message, "exact") && strstr(e.message, "analytic"), "%s", e.message);
    cr_assert_str_eq(vb_transient_method_name((vb_transient_method)99), "unknown");
}
