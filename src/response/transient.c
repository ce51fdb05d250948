/*
 * transient.c: the time-response driver (see vibra/transient.h).
 *
 * It checks the options, builds the problem shared by the integrators
 * (M⁻¹, M⁻¹K, M⁻¹C, force workspaces), takes the initial state from the
 * loads, and runs the chosen integrator step by step, splitting each output
 * step at the corners of the loads (jumps, kinks, impulses), applying impulses
 * and handing each output sample to the sink.
 */
#include <cblas.h>
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/model/system.h"
#include "response/transient_impl.h"
#include "base/enum_internal.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

static const vb_integrator *const integrators[] = {[VB_TRANSIENT_EXACT] = &vb_integrator_exact,
                                                   [VB_TRANSIENT_NEWMARK] = &vb_integrator_newmark,
                                                   [VB_TRANSIENT_HHT] = &vb_integrator_hht,
                                                   [VB_TRANSIENT_RK45] = &vb_integrator_rk45,
                                                   [VB_TRANSIENT_ANALYTIC] =
                                                       &vb_integrator_analytic};
#define N_INTEGRATORS (sizeof integrators / sizeof integrators[0])

/* The names users type; each is its integrator's name (checked in test_transient.c). */
static const vb_enum_entry method_names[] = {{"exact", VB_TRANSIENT_EXACT},
                                             {"newmark", VB_TRANSIENT_NEWMARK},
                                             {"hht", VB_TRANSIENT_HHT},
                                             {"rk45", VB_TRANSIENT_RK45},
                                             {"analytic", VB_TRANSIENT_ANALYTIC}};

vb_transient_opts vb_transient_opts_default(void)
{
    vb_transient_opts o = {.method = VB_TRANSIENT_EXACT,
                           .duration_s = 1.0,
                           .dt_s = 1e-3,
                           .beta = 0.25,
                           .gamma = 0.5,
                           .alpha = -0.05,
                           .rtol = 1e-8,
                           .atol = 1e-12,
                           .adaptive = 1,
                           .max_steps = 100000000,
                           .steps_per_period = 10};
    return o;
}

const char *vb_transient_method_name(vb_transient_method m)
{
    return vb_enum_name(method_names, VB_ENUM_COUNT(method_names), (int)m, "unknown");
}

int vb_transient_method_parse(const char *s, vb_transient_method *m, vb_error *err)
{
    int v;
    int st = vb_enum_parse(method_names, VB_ENUM_COUNT(method_names), s, "method", &v, err);
    if (st == VB_OK) *m = (vb_transient_method)v;
    return st;
}

int vb_tr_same_h(const vb_tr_problem *pb, double h1, double h2)
{
    return fabs(h1 - h2) <= 16 * DBL_EPSILON * pb->opts->duration_s;
}

void vb_tr_matvec(size_t n, const double *A, const double *x, double *y)
{
    if (n == 1) {
        y[0] = A[0] * x[0];
        return;
    }
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, (int)n, 1.0, A, (int)n, x, 1, 0.0, y, 1);
}

void vb_tr_force(vb_tr_problem *pb, double t)
{
    vb_loads_eval_piece(pb->loads, pb->sys, t, pb->t_piece, pb->f, pb->fwork);
}

void vb_tr_accel(vb_tr_problem *pb, double t, const double *x, const double *v, double *a)
{
    vb_tr_force(pb, t);
    vb_tr_accel_f(pb, pb->f, x, v, a);
}

void vb_tr_accel_f(vb_tr_problem *pb, const double *f, const double *x, const double *v, double *a)
{
    size_t n = pb->n;
    vb_tr_matvec(n, pb->Minv, f, a);
    vb_tr_matvec(n, pb->MinvK, x, pb->tmp);
    for (size_t i = 0; i < n; i++)
        a[i] -= pb->tmp[i];
    vb_tr_matvec(n, pb->MinvC, v, pb->tmp);
    for (size_t i = 0; i < n; i++)
        a[i] -= pb->tmp[i];
}

static void problem_free(vb_tr_problem *pb)
{
    free(pb->Minv);
    free(pb->MinvK);
    free(pb->MinvC);
    free(pb->f);
    free(pb->fwork);
    free(pb->tmp);
}

static int problem_init(vb_tr_problem *pb, const vb_system *sys, const vb_loads *loads,
                        const vb_transient_opts *o, vb_error *err)
{
    size_t n = sys->n;
    memset(pb, 0, sizeof *pb);
    pb->sys = sys, pb->loads = loads, pb->opts = o, pb->n = n;
    pb->t_piece = NAN, pb->t_break = o->duration_s;
    pb->Minv = vb_malloc(n * n * sizeof(double));
    pb->MinvK = vb_malloc(n * n * sizeof(double));
    pb->MinvC = vb_malloc(n * n * sizeof(double));
    pb->f = vb_util_zeros(n), pb->tmp = vb_util_zeros(n), pb->fwork = vb_util_zeros(sys->n_full);
    if (!pb->Minv || !pb->MinvK || !pb->MinvC || !pb->f || !pb->tmp || !pb->fwork)
        return vb_error_set(err, VB_ENOMEM, "out of memory for %zu DOFs", n);
    memcpy(pb->Minv, sys->M, n * n * sizeof(double));
    lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', (lapack_int)n, pb->Minv, (lapack_int)n);
    if (info == 0)
        info = LAPACKE_dpotri(LAPACK_COL_MAJOR, 'L', (lapack_int)n, pb->Minv, (lapack_int)n);
    if (info != 0)
        return vb_error_set(err, VB_ENOTPOSDEF, "the mass matrix is not positive definite");
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < j; i++)
            VB_AT(pb->Minv, n, i, j) = VB_AT(pb->Minv, n, j, i);
    int nn = (int)n;
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nn, nn, nn, 1.0, pb->Minv, nn, sys->K,
                nn, 0.0, pb->MinvK, nn);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nn, nn, nn, 1.0, pb->Minv, nn, sys->C,
                nn, 0.0, pb->MinvC, nn);
    return VB_OK;
}

/* Highest natural frequency of sys, rad/s. */
static int omega_max(const vb_system *sys, double *w, vb_error *err)
{
    double *om = vb_util_zeros(sys->n);
    if (!om) return vb_error_set(err, VB_ENOMEM, "out of memory");
    int s = vb_system_natural_omega(sys, om, err);
    *w = 0;
    for (size_t r = 0; s == VB_OK && r < sys->n; r++)
        *w = om[r] > *w ? om[r] : *w;
    free(om);
    return s;
}

static int check_params(const vb_transient_opts *o, vb_error *err)
{
    if (!(isfinite(o->duration_s) && o->duration_s > 0))
        return vb_error_set(err, VB_ERANGE, "the duration must be > 0 s");
    if (!(isfinite(o->dt_s) && o->dt_s > 0))
        return vb_error_set(err, VB_ERANGE, "the time step must be > 0 s");
    if (o->dt_s > o->duration_s)
        return vb_error_set(err, VB_ERANGE, "the time step %g s exceeds the duration %g s", o->dt_s,
                            o->duration_s);
    if ((unsigned)o->method >= N_INTEGRATORS)
        return vb_error_set(err, VB_EINVAL, "unknown integration method");
    if (o->method == VB_TRANSIENT_NEWMARK && !(o->gamma >= 0.5 && o->beta >= 0 && o->beta <= 0.5))
        return vb_error_set(err, VB_ERANGE, "Newmark needs gamma >= 1/2 and 0 <= beta <= 1/2");
    if (o->method == VB_TRANSIENT_HHT && !(o->alpha >= -1.0 / 3.0 && o->alpha <= 0))
        return vb_error_set(err, VB_ERANGE, "HHT needs -1/3 <= alpha <= 0");
    if (o->method == VB_TRANSIENT_RK45 && !(o->rtol > 0 && o->atol > 0))
        return vb_error_set(err, VB_ERANGE, "rk45 needs rtol > 0 and atol > 0");
    return VB_OK;
}

/* The step-size rules of vb_transient_opts.steps_per_period and Newmark stability. */
static int check_step(const vb_system *sys, const vb_loads *loads, const vb_transient_opts *o,
                      double h, vb_error *err)
{
    int fixed = o->method == VB_TRANSIENT_NEWMARK || o->method == VB_TRANSIENT_HHT;
    /* exact generates harmonic loads exactly; adaptive rk45 and analytic need no rule */
    int sampled = fixed || (o->method == VB_TRANSIENT_RK45 && !o->adaptive);
    double spp = o->steps_per_period, wmax = 0;
    for (size_t k = 0; sampled && spp > 0 && k < loads->n; k++) {
        const vb_load *l = &loads->load[k];
        if ((l->kind == VB_LOAD_HARMONIC || l->kind == VB_LOAD_UNBALANCE) &&
            l->freq_hz * h * spp > 1.0)
            return vb_error_set(err, VB_ERANGE,
                                "step too large for the requested accuracy: a %g Hz load needs "
                                "dt <= %g s (%g steps per period)",
                                l->freq_hz, 1.0 / (l->freq_hz * spp), spp);
    }
    int newmark_cond = o->method == VB_TRANSIENT_NEWMARK && o->beta < o->gamma / 2;
    if (!((fixed && spp > 0) || newmark_cond)) return VB_OK;
    int s = omega_max(sys, &wmax, err);
    if (s) return s;
    if (newmark_cond && wmax * h > 1.0 / sqrt(o->gamma / 2 - o->beta))
        return vb_error_set(err, VB_ERANGE,
                            "step too large: Newmark with beta = %g is unstable for dt > %g s "
                            "(highest mode %g Hz)",
                            o->beta, 1.0 / sqrt(o->gamma / 2 - o->beta) / wmax, wmax / VB_TWO_PI);
    if (fixed && spp > 0 && wmax * h * spp > VB_TWO_PI)
        return vb_error_set(err, VB_ERANGE,
                            "step too large for the requested accuracy: the highest mode "
                            "(%g Hz) needs dt <= %g s (%g steps per period; lower "
                            "steps_per_period, --steps-per-period, to accept)",
                            wmax / VB_TWO_PI, VB_TWO_PI / (wmax * spp), spp);
    return VB_OK;
}

/* A corner or impulse within this fraction of a step of a sample time is taken there. */
#define ON_SAMPLE_RTOL 1e-9

/* Velocity jumps of the impulses with t0 in [ta, tb). */
static void apply_impulses(vb_tr_problem *pb, double ta, double tb, double *v)
{
    if (!vb_loads_impulses(pb->loads, pb->sys, ta, tb, pb->f, pb->fwork)) return;
    vb_tr_matvec(pb->n, pb->Minv, pb->f, pb->tmp);
    for (size_t i = 0; i < pb->n; i++)
        v[i] += pb->tmp[i];
}

/* The end of the piece that starts at ta: the next corner in (ta, tb), else tb
 * (corners within eps of either end count as at that end). */
static double piece_end(const vb_tr_problem *pb, double ta, double tb)
{
    double eps = ON_SAMPLE_RTOL * pb->h, te = vb_loads_next_corner(pb->loads, ta + eps, tb - eps);
    return te < tb - eps ? te : tb;
}

/* The loads are smooth on [ta, tb]: t_piece its midpoint, t_break the next corner
 * at or after tb (or the end of the run). */
static void set_piece(vb_tr_problem *pb, double ta, double tb)
{
    double end = pb->opts->duration_s;
    pb->t_piece = 0.5 * (ta + tb);
    pb->t_break = fmax(tb, piece_end(pb, ta, end));
}

/* At a corner tc: impulses there, the acceleration from the force of the next
 * piece (a(tc⁺)), and the integrator told that its state or force changed. */
static void corner(const vb_integrator *ig, void *state, vb_tr_problem *pb, double tc, double *x,
                   double *v, double *a)
{
    double eps = ON_SAMPLE_RTOL * pb->h;
    apply_impulses(pb, tc - eps, tc + eps, v);
    set_piece(pb, tc, piece_end(pb, tc, tc + pb->h));
    vb_tr_accel(pb, tc, x, v, a);
    pb->at_corner = 1;
    if (ig->restart) ig->restart(state, pb, tc, x, v);
}

static int is_corner(const vb_tr_problem *pb, double t)
{
    double eps = ON_SAMPLE_RTOL * pb->h;
    return vb_loads_next_corner(pb->loads, t - eps, t + eps) < t + eps;
}

/* The output step t → t + h in pieces between the corners of the loads inside
 * it, so every method sees loads that are smooth over each of its steps and
 * impulses act at their t0 (split as in GSL's evolve at a discontinuity). */
static int one_step(const vb_integrator *ig, void *state, vb_tr_problem *pb, double t, double *x,
                    double *v, double *a, vb_error *err)
{
    double t1 = t + pb->h, tc = t;
    if (ig->handles_loads) return ig->step(state, pb, t, pb->h, x, v, a, err);
    for (;;) {
        double te = piece_end(pb, tc, t1);
        set_piece(pb, tc, te);
        int s = ig->step(state, pb, tc, tc == t && te == t1 ? pb->h : te - tc, x, v, a, err);
        pb->at_corner = 0;
        if (s) return s;
        if (te == t1) break;
        corner(ig, state, pb, te, x, v, a);
        tc = te;
    }
    if (is_corner(pb, t1)) corner(ig, state, pb, t1, x, v, a);
    return VB_OK;
}

/* Report k of steps done to pr every steps/100 steps (and at the end). */
static void report(const vb_progress *pr, size_t k, size_t steps)
{
    size_t every = steps / 100 ? steps / 100 : 1;
    if (pr->fn && (k % every == 0 || k == steps)) pr->fn(pr->user, (double)k, (double)steps);
}

static int run(const vb_integrator *ig, vb_tr_problem *pb, size_t steps, double *x, double *v,
               double *a, const vb_progress *pr, vb_transient_sink sink, void *user,
               vb_error *err)
{
    void *state = NULL;
    double h = pb->h, eps = ON_SAMPLE_RTOL * h;
    if (!ig->handles_loads) {
        apply_impulses(pb, -eps, eps, v);
        set_piece(pb, 0, piece_end(pb, 0, h));
        pb->at_corner = 1;
    }
    int s = ig->init(&state, pb, x, v, err);
    if (s) return s;
    vb_tr_accel(pb, 0, x, v, a);
    s = sink(user, 0.0, pb->n, x, v, a);
    for (size_t k = 1; s == VB_OK && k <= steps; k++) {
        double t = (double)(k - 1) * h, t1 = (double)k * h;
        if ((s = one_step(ig, state, pb, t, x, v, a, err))) break;
        s = sink(user, t1, pb->n, x, v, a);
        report(pr, k, steps);
    }
    ig->free(state);
    return s;
}

int vb_transient_solve(const vb_system *sys, const vb_loads *loads, const vb_transient_opts *opts,
                       vb_transient_sink sink, void *user, vb_error *err)
{
    vb_transient_opts o = opts ? *opts : vb_transient_opts_default();
    vb_loads none;
    vb_loads_init(&none);
    if (!loads) loads = &none;
    int s = check_params(&o, err);
    if (s) return s;
    size_t steps = (size_t)ceil(o.duration_s / o.dt_s * (1 - 1e-12));
    double h = o.duration_s / (double)steps;
    if ((s = check_step(sys, loads, &o, h, err))) return s;
    vb_tr_problem pb;
    double *x = vb_util_zeros(sys->n), *v = vb_util_zeros(sys->n), *a = vb_util_zeros(sys->n);
    s = problem_init(&pb, sys, loads, &o, err);
    if (s == VB_OK && (!x || !v || !a)) s = vb_error_set(err, VB_ENOMEM, "out of memory");
    pb.h = h;
    if (s == VB_OK) s = vb_loads_initial_state(loads, sys, x, v, err);
    if (s == VB_OK) s = run(integrators[o.method], &pb, steps, x, v, a, &o.progress, sink, user, err);
    problem_free(&pb);
    free(x);
    free(v);
    free(a);
    return s;
}
