/*
 * sweep.c: brute-force bifurcation diagrams by time integration
 * (vibra/nonlinear/sweep.h): runs over a parameter grid, each a DOPRI5
 * integration of settle + record forcing periods, with stroboscopic samples
 * and the largest |x| between dense-output samples.
 *
 * Each run owns a context: a shallow copy of the system whose forcing arrays
 * (f_cos, f_sin, f_static) point into the context's own buffer, so changing
 * the parameter touches nothing shared, and a flow made for that copy. A
 * continuation sweep keeps one context per direction (the flow's step size
 * carries over from value to value, deterministically); a fixed-start sweep
 * makes a fresh context per value, so no run depends on which thread ran
 * which value before it: the bits are the same for any thread count.
 *
 * The maximum between samples: on [t_k, t_k + h] the cubic Hermite
 * interpolant p(s) of (x_k, v_k, x_k+1, v_k+1), s = (t − t_k)/h, has
 * p'(s) = a s² + b s + c with a = 6(x_k − x_k+1) + 3h(v_k + v_k+1),
 * b = 6(x_k+1 − x_k) − h(4v_k + 2v_k+1), c = h v_k; |p| is largest at an end
 * or at a root of p' in (0, 1). Interpolation error <= h⁴/384 max|x''''|.
 */
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "base/enum_internal.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"
#include "vibra/nonlinear/sweep.h"

static const vb_enum_entry param_names[] = {{"omega", VB_SWEEP_OMEGA},
                                            {"amplitude", VB_SWEEP_AMPLITUDE},
                                            {"static_load", VB_SWEEP_STATIC_LOAD}};
static const vb_enum_entry direction_names[] = {
    {"up", VB_SWEEP_UP}, {"down", VB_SWEEP_DOWN}, {"both", VB_SWEEP_BOTH}};
static const vb_enum_entry start_names[] = {{"continue", VB_SWEEP_CONTINUE},
                                            {"fixed", VB_SWEEP_FIXED}};

const char *vb_sweep_param_name(vb_sweep_param p)
{
    return vb_enum_name(param_names, VB_ENUM_COUNT(param_names), (int)p, "unknown");
}

const char *vb_sweep_direction_name(vb_sweep_direction d)
{
    return vb_enum_name(direction_names, VB_ENUM_COUNT(direction_names), (int)d, "unknown");
}

int vb_sweep_param_parse(const char *name, vb_sweep_param *p)
{
    int v = 0,
        s = vb_enum_parse(param_names, VB_ENUM_COUNT(param_names), name, "--param", &v, NULL);
    if (!s) *p = (vb_sweep_param)v;
    return s;
}

int vb_sweep_direction_parse(const char *name, vb_sweep_direction *d)
{
    int v = 0, s = vb_enum_parse(direction_names, VB_ENUM_COUNT(direction_names), name,
                                 "--direction", &v, NULL);
    if (!s) *d = (vb_sweep_direction)v;
    return s;
}

int vb_sweep_start_parse(const char *name, vb_sweep_start *st)
{
    int v = 0,
        s = vb_enum_parse(start_names, VB_ENUM_COUNT(start_names), name, "--start", &v, NULL);
    if (!s) *st = (vb_sweep_start)v;
    return s;
}

vb_sweep_opts vb_sweep_opts_default(void)
{
    return (vb_sweep_opts){.param = VB_SWEEP_OMEGA,
                           .n_points = 100,
                           .direction = VB_SWEEP_UP,
                           .start = VB_SWEEP_CONTINUE,
                           .settle_periods = 200,
                           .record_periods = 20,
                           .samples_per_period = 64,
                           .dof = -1,
                           .n_threads = 0,
                           .flow = vb_nl_flow_opts_default()};
}

void vb_sweep_free(vb_sweep *s)
{
    if (!s) return;
    free(s->value);
    free(s->direction);
    free(s->omega);
    free(s->poincare);
    free(s->max_abs);
    memset(s, 0, sizeof *s);
}

/* ---- what every run shares (read only while the runs go) ---- */

typedef struct plan {
    const vb_nl_system *nls;
    const vb_sweep_opts *o;
    size_t n;
    double a_model; /* harmonic amplitude of the model (AMPLITUDE) */
    long dof;       /* STATIC_LOAD: retained DOF */
    double *y0;     /* 2n: the model's initial state */
    vb_sweep *out;
    atomic_size_t *done; /* runs finished, for o->progress */
} plan;

/* One more run finished: report runs done of all runs. */
static void report(const plan *p)
{
    size_t k = atomic_fetch_add(p->done, 1) + 1;
    if (p->o->progress.fn) p->o->progress.fn(p->o->progress.user, (double)k, (double)p->out->n_runs);
}

/* Largest harmonic force amplitude over the DOFs, and the DOF holding it
 * (*n_dofs: how many DOFs carry a harmonic force). */
static double harmonic_amplitude(const vb_nl_system *nls, long *dof, size_t *n_dofs)
{
    double a = 0;
    *dof = -1, *n_dofs = 0;
    for (size_t i = 0; i < nls->n; i++) {
        double ai = hypot(nls->f_cos[i], nls->f_sin[i]);
        if (ai > 0) (*n_dofs)++;
        if (ai > a) a = ai, *dof = (long)i;
    }
    return a;
}

static int has_unbalance(const vb_nl_system *nls)
{
    for (size_t i = 0; i < nls->n; i++)
        if (nls->u_cos[i] != 0 || nls->u_sin[i] != 0) return 1;
    return 0;
}

static int check_opts(const vb_sweep_opts *o, vb_error *err)
{
    if (!(isfinite(o->from) && isfinite(o->to) && o->from < o->to))
        return vb_error_set(err, VB_EINVAL, "--range A:B must have finite A < B (got %g:%g)",
                            o->from, o->to);
    if (o->param == VB_SWEEP_OMEGA && !(o->from > 0))
        return vb_error_set(err, VB_EINVAL, "--range: omega must be > 0 rad/s (got %g)", o->from);
    if (o->param == VB_SWEEP_AMPLITUDE && !(o->from >= 0))
        return vb_error_set(err, VB_EINVAL, "--range: amplitude must be >= 0 (got %g)", o->from);
    if (o->n_points < 2) return vb_error_set(err, VB_EINVAL, "--points must be >= 2");
    if (o->record_periods < 1) return vb_error_set(err, VB_EINVAL, "--record-periods must be >= 1");
    if (o->samples_per_period < 8)
        return vb_error_set(err, VB_EINVAL, "samples per period must be >= 8");
    if ((unsigned)o->param > VB_SWEEP_STATIC_LOAD || (unsigned)o->direction > VB_SWEEP_BOTH ||
        (unsigned)o->start > VB_SWEEP_FIXED)
        return vb_error_set(err, VB_EINVAL, "sweep: unknown parameter, direction or start");
    return VB_OK;
}

/* The forcing the parameter needs is there; the swept DOF and the reference amplitude. */
static int check_system(plan *p, vb_error *err)
{
    const vb_nl_system *nls = p->nls;
    const vb_sweep_opts *o = p->o;
    if (!nls->periodic)
        return vb_error_set(err, VB_EINVAL,
                            "sweep needs periodic forcing: static, harmonic and unbalance loads "
                            "of one frequency");
    for (size_t e = 0; nls->has_exact_friction && e < nls->n_el; e++)
        if (nls->el[e].kind == VB_NL_FRICTION && nls->el[e].regularisation == 0) {
            vb_error_set(err, VB_EUNSUPPORTED,
                         "exact Coulomb friction: the sweep's integrator needs a "
                         "regularisation > 0 (tanh smoothing)");
            vb_error_locate(err, nls->model->source, nls->el[e].line, 0, "friction.regularisation");
            return VB_EUNSUPPORTED;
        }
    size_t n_harm = 0;
    long hdof = -1;
    p->a_model = harmonic_amplitude(nls, &hdof, &n_harm);
    p->dof = -1;
    if (o->param != VB_SWEEP_OMEGA && !(nls->omega > 0))
        return vb_error_set(err, VB_EINVAL,
                            "--param %s needs a harmonic load (its frequency "
                            "sets the period)",
                            vb_sweep_param_name(o->param));
    if (o->param == VB_SWEEP_OMEGA && n_harm == 0 && !has_unbalance(nls))
        return vb_error_set(err, VB_EINVAL, "--param omega needs a harmonic or unbalance load");
    if (o->param == VB_SWEEP_AMPLITUDE && !(p->a_model > 0))
        return vb_error_set(err, VB_EINVAL, "--param amplitude needs a harmonic force load");
    if (o->param == VB_SWEEP_STATIC_LOAD) {
        if (o->dof >= (long)nls->n)
            return vb_error_set(err, VB_EINVAL, "--dof: retained DOF %ld out of range", o->dof);
        if (o->dof < 0 && n_harm != 1)
            return vb_error_set(err, VB_EINVAL,
                                "--param static_load: give --dof (the harmonic load is on %zu "
                                "DOFs, not one)",
                                n_harm);
        p->dof = o->dof >= 0 ? o->dof : hdof;
    }
    return VB_OK;
}

/* The model's initial conditions on the retained DOFs (zero without loads). */
static int initial_state(const vb_nl_system *nls, double *y0, vb_error *err)
{
    memset(y0, 0, 2 * nls->n * sizeof *y0);
    return nls->loads ? vb_loads_initial_state(nls->loads, &nls->sys, y0, y0 + nls->n, err) : VB_OK;
}

/* ---- one context: a copy of the system, its flow and the sink's state ---- */

typedef struct run_ctx {
    const plan *p;
    vb_nl_system sys; /* shallow copy; forcing arrays in buf */
    double *buf;      /* f_cos, f_sin, f_static (3n), y (2n), prev (2n), t_out */
    double *y, *prev, *t_out;
    vb_nl_flow *flow;
    /* sink state of the current run */
    size_t j;   /* samples received */
    double h;   /* sample spacing, s */
    double *pc; /* this run's Poincaré rows */
    double *mx; /* this run's maxima (n) */
} run_ctx;

static int ctx_init(run_ctx *c, const plan *p, vb_error *err)
{
    size_t n = p->n, nt = p->o->record_periods * p->o->samples_per_period + 1;
    memset(c, 0, sizeof *c);
    c->p = p;
    c->sys = *p->nls;
    if (!(c->buf = vb_malloc((7 * n + nt) * sizeof *c->buf)))
        return vb_error_set(err, VB_ENOMEM, "out of memory for the sweep");
    c->sys.f_cos = c->buf, c->sys.f_sin = c->buf + n, c->sys.f_static = c->buf + 2 * n;
    memcpy(c->sys.f_cos, p->nls->f_cos, n * sizeof *c->buf);
    memcpy(c->sys.f_sin, p->nls->f_sin, n * sizeof *c->buf);
    memcpy(c->sys.f_static, p->nls->f_static, n * sizeof *c->buf);
    c->y = c->buf + 3 * n, c->prev = c->buf + 5 * n, c->t_out = c->buf + 7 * n;
    memcpy(c->y, p->y0, 2 * n * sizeof *c->buf);
    return vb_nl_flow_create(&c->sys, &p->o->flow, &c->flow, err);
}

static void ctx_free(run_ctx *c)
{
    vb_nl_flow_free(c->flow);
    free(c->buf);
    memset(c, 0, sizeof *c);
}

static void set_param(run_ctx *c, double value)
{
    const plan *p = c->p;
    switch (p->o->param) {
    case VB_SWEEP_OMEGA:
        c->sys.omega = value;
        break;
    case VB_SWEEP_AMPLITUDE:
        for (size_t i = 0; i < p->n; i++) {
            c->sys.f_cos[i] = p->nls->f_cos[i] * (value / p->a_model);
            c->sys.f_sin[i] = p->nls->f_sin[i] * (value / p->a_model);
        }
        break;
    case VB_SWEEP_STATIC_LOAD:
        c->sys.f_static[p->dof] = value;
        break;
    }
}

/* Largest |p(s)| of the cubic Hermite interpolant on one sample interval. */
static double hermite_max(double x0, double v0, double x1, double v1, double h)
{
    double m = fmax(fabs(x0), fabs(x1));
    double a = 6 * (x0 - x1) + 3 * h * (v0 + v1), b = 6 * (x1 - x0) - h * (4 * v0 + 2 * v1),
           c = h * v0;
    double c2 = -3 * x0 - 2 * h * v0 + 3 * x1 - h * v1, c3 = 2 * x0 + h * v0 - 2 * x1 + h * v1;
    double r[2];
    int nr = 0;
    if (fabs(a) <= 1e-14 * (fabs(b) + fabs(c))) {
        if (b != 0) r[nr++] = -c / b;
    } else {
        double d = b * b - 4 * a * c;
        if (d >= 0) {
            double q = -0.5 * (b + copysign(sqrt(d), b));
            if (q != 0) r[nr++] = c / q;
            r[nr++] = q / a;
        }
    }
    for (int k = 0; k < nr; k++)
        if (r[k] > 0 && r[k] < 1) {
            double s = r[k];
            m = fmax(m, fabs(x0 + s * (h * v0 + s * (c2 + s * c3))));
        }
    return m;
}

/* Output sink: maxima over each sample interval, Poincaré rows at whole periods. */
static int sink(void *user, double t, const double *y, const double *Phi)
{
    (void)t, (void)Phi;
    run_ctx *c = user;
    size_t n = c->p->n, N = c->p->o->samples_per_period, j = c->j++;
    if (j > 0)
        for (size_t i = 0; i < n; i++) {
            double m = hermite_max(c->prev[i], c->prev[n + i], y[i], y[n + i], c->h);
            if (m > c->mx[i]) c->mx[i] = m;
        }
    if (j > 0 && j % N == 0) memcpy(c->pc + (j / N - 1) * 2 * n, y, 2 * n * sizeof *y);
    memcpy(c->prev, y, 2 * n * sizeof *y);
    return 0;
}

/* Run r of the output at parameter value: from c->y on, which it leaves at the end state. */
static int run_one(run_ctx *c, size_t r, double value, vb_error *err)
{
    const plan *p = c->p;
    const vb_sweep_opts *o = p->o;
    size_t n = p->n, N = o->samples_per_period, Q = o->record_periods, P = o->settle_periods;
    set_param(c, value);
    double T = VB_TWO_PI / c->sys.omega;
    vb_sweep *s = p->out;
    s->value[r] = value, s->omega[r] = c->sys.omega;
    c->pc = s->poincare + r * Q * 2 * n, c->mx = s->max_abs + r * n;
    memset(c->mx, 0, n * sizeof *c->mx);
    c->h = T / (double)N;
    c->j = 0;
    size_t nt = Q * N + (P > 0), j0 = P > 0 ? 0 : 1;
    for (size_t k = 0; k < nt; k++)
        c->t_out[k] = ((double)(P * N + j0 + k) / (double)N) * T;
    if (P == 0) sink(c, 0, c->y, NULL); /* the start is the first sample */
    double t1 = (double)(P + Q) * T;
    c->t_out[nt - 1] = t1;
    return vb_nl_flow_run(c->flow, 0, t1, c->y, NULL, c->t_out, nt, sink, c, err);
}

/* The j-th grid value (j = 0 .. n_points − 1), ascending. */
static double grid(const vb_sweep_opts *o, size_t j)
{
    if (j + 1 == o->n_points) return o->to;
    return o->from + (o->to - o->from) * ((double)j / (double)(o->n_points - 1));
}

/* Grid value of run r and its direction. */
static double run_value(const plan *p, size_t r, int *dir)
{
    const vb_sweep_opts *o = p->o;
    size_t np = o->n_points, j = r % np;
    int down = o->direction == VB_SWEEP_DOWN || (o->direction == VB_SWEEP_BOTH && r >= np);
    *dir = down ? VB_SWEEP_DOWN : VB_SWEEP_UP;
    return grid(o, down ? np - 1 - j : j);
}

/* Add where the run failed to its error message. */
static int locate(const plan *p, size_t r, int status, vb_error *err)
{
    if (!err) return status;
    char msg[VB_ERROR_MESSAGE_MAX];
    snprintf(msg, sizeof msg, "%s", err->message);
    int dir;
    double v = run_value(p, r, &dir);
    const char *unit = p->o->param == VB_SWEEP_OMEGA ? " rad/s" : "";
    return vb_error_set(err, status, "sweep at %s = %.9g%s (%s): %s",
                        vb_sweep_param_name(p->o->param), v, unit,
                        vb_sweep_direction_name((vb_sweep_direction)dir), msg);
}

/* Runs r0 .. r0 + cnt − 1 in order, each from the previous one's end. */
static int run_continued(const plan *p, size_t r0, size_t cnt, vb_error *err)
{
    run_ctx c;
    int s = ctx_init(&c, p, err);
    for (size_t r = r0; !s && r < r0 + cnt; r++) {
        int dir;
        double v = run_value(p, r, &dir);
        p->out->direction[r] = dir;
        if ((s = run_one(&c, r, v, err))) s = locate(p, r, s, err);
        report(p);
    }
    ctx_free(&c);
    return s;
}

static int run_fixed(const plan *p, size_t r, vb_error *err)
{
    run_ctx c;
    int dir, s = ctx_init(&c, p, err);
    double v = run_value(p, r, &dir);
    p->out->direction[r] = dir;
    if (!s && (s = run_one(&c, r, v, err))) s = locate(p, r, s, err);
    report(p);
    ctx_free(&c);
    return s;
}

/* Jobs: one per direction (CONTINUE) or per run (FIXED); on n_threads threads. */
static int run_all(const plan *p, int nth, vb_error *err)
{
    const vb_sweep_opts *o = p->o;
    size_t np = o->n_points, nr = p->out->n_runs;
    size_t jobs = o->start == VB_SWEEP_FIXED ? nr : nr / np;
    int *st = vb_calloc(jobs, sizeof *st);
    vb_error *errs = vb_calloc(jobs, sizeof *errs);
    if (!st || !errs) {
        free(st), free(errs);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the sweep");
    }
    for (size_t k = 0; k < jobs; k++)
        vb_error_clear(&errs[k]);
    if (jobs < (size_t)nth) nth = (int)jobs;
    (void)nth;
    VB_OMP("omp parallel for schedule(dynamic, 1) num_threads(nth)")
    for (size_t k = 0; k < jobs; k++)
        st[k] = o->start == VB_SWEEP_FIXED ? run_fixed(p, k, &errs[k])
                                           : run_continued(p, k * np, np, &errs[k]);
    int s = VB_OK;
    for (size_t k = 0; k < jobs && !s; k++)
        if ((s = st[k]) && err) *err = errs[k];
    free(st), free(errs);
    return s;
}

static int alloc_out(vb_sweep *s, const plan *p)
{
    size_t nr = s->n_runs, n = p->n, Q = p->o->record_periods;
    s->value = vb_calloc(nr, sizeof *s->value);
    s->direction = vb_calloc(nr, sizeof *s->direction);
    s->omega = vb_calloc(nr, sizeof *s->omega);
    s->poincare = vb_calloc(nr * Q * 2 * n, sizeof *s->poincare);
    s->max_abs = vb_calloc(nr * n, sizeof *s->max_abs);
    return s->value && s->direction && s->omega && s->poincare && s->max_abs ? VB_OK : VB_ENOMEM;
}

int vb_sweep_solve(const vb_nl_system *nls, const vb_sweep_opts *opts, vb_sweep *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    vb_sweep_opts o = opts ? *opts : vb_sweep_opts_default();
    atomic_size_t done = 0;
    plan p = {.nls = nls, .o = &o, .n = nls->n, .out = out, .done = &done};
    int s = check_opts(&o, err);
    if (!s) s = check_system(&p, err);
    if (s) return s;
    int nth = 1;
#ifdef _OPENMP
    nth = o.n_threads > 0 ? o.n_threads : omp_get_max_threads();
#endif
    *out = (vb_sweep){.param = o.param,
                      .n_runs = o.n_points * (o.direction == VB_SWEEP_BOTH ? 2 : 1),
                      .n = nls->n,
                      .n_record = o.record_periods,
                      .dof = p.dof};
    if (!(p.y0 = vb_malloc(2 * p.n * sizeof *p.y0)) || alloc_out(out, &p)) {
        free(p.y0);
        vb_sweep_free(out);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the sweep");
    }
    s = initial_state(nls, p.y0, err);
    if (!s) s = run_all(&p, nth, err);
    free(p.y0);
    if (s) vb_sweep_free(out);
    return s;
}

size_t vb_sweep_period(const vb_sweep *s, size_t r, double tol)
{
    size_t Q = s->n_record, m = 2 * s->n;
    const double *y = s->poincare + r * Q * m;
    double big = 0;
    for (size_t k = 0; k < Q * m; k++)
        big = fmax(big, fabs(y[k]));
    double lim = tol * (1 + big);
    for (size_t per = 1; per <= Q / 2; per++) {
        int ok = 1;
        for (size_t k = 0; ok && k + per < Q; k++)
            for (size_t i = 0; ok && i < m; i++)
                ok = fabs(y[(k + per) * m + i] - y[k * m + i]) <= lim;
        if (ok) return per;
    }
    return 0;
}
