/*
 * test_transient_sparse.c: sparse Newmark and HHT
 * (vibra/response/transient_sparse.h) against the dense integrators of
 * vibra/response/transient.h, a closed form (second-order convergence) and
 * the energy conservation of undamped average-acceleration Newmark.
 *
 * Dense vs sparse: the same recursion on the same matrices, solved by LU
 * (dense) and Cholesky (sparse): equal to 1e-10 of the largest response
 * (the recursion is stable, so rounding differences do not grow beyond a
 * small multiple of the steps' rounding). Models with massless DOFs are
 * assembled by vb_model_assemble_sparse (kept) and vb_model_assemble
 * (condensed): their DOFs with mass must still agree, and the massless DOF
 * must follow x_m = R x_r.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "check.h"
#include "vibra/io/load_io.h"
#include "vibra/io/model_io.h"
#include "vibra/response/transient.h"
#include "vibra/response/transient_sparse.h"
#include "vibra/write/response_write.h"

/* Samples of every model DOF: x, v, a at each output time (n_full per sample). */
typedef struct rec {
    size_t nf, cap, count;
    double *x, *v, *a;
    const vb_system *dense;          /* expand from the retained DOFs, or */
    const vb_sparse_system *sparse;  /* scatter from the kept ones */
} rec;

static int rec_sink(void *user, double t, size_t n, const double *x, const double *v,
                    const double *a)
{
    (void)t;
    rec *r = user;
    cr_assert(r->count < r->cap);
    double *X = r->x + r->count * r->nf, *V = r->v + r->count * r->nf,
           *A = r->a + r->count * r->nf;
    if (r->dense) {
        vb_system_expand(r->dense, 1, x, X);
        vb_system_expand(r->dense, 1, v, V);
        vb_system_expand(r->dense, 1, a, A);
    } else {
        cr_assert_eq(n, r->sparse->n);
        for (size_t i = 0; i < n; i++) {
            size_t d = r->sparse->dof[i];
            X[d] = x[i], V[d] = v[i], A[d] = a[i];
        }
    }
    r->count++;
    return 0;
}

static void rec_init(rec *r, size_t nf, size_t cap)
{
    memset(r, 0, sizeof *r);
    r->nf = nf, r->cap = cap;
    r->x = calloc(nf * cap, sizeof(double));
    r->v = calloc(nf * cap, sizeof(double));
    r->a = calloc(nf * cap, sizeof(double));
}

static void rec_free(rec *r)
{
    free(r->x), free(r->v), free(r->a);
}

/* max |p − q| <= rtol max |q| over a whole record. */
static void same(const double *p, const double *q, size_t n, double rtol, const char *what)
{
    double qmax = 0, e = 0;
    for (size_t i = 0; i < n; i++)
        qmax = fmax(qmax, fabs(q[i])), e = fmax(e, fabs(p[i] - q[i]));
    cr_assert(e <= rtol * qmax, "%s: max difference %g of max %g", what, e, qmax);
}

/* Run the model file (text or path) dense and sparse with method m; compare. */
static void compare(const char *path, vb_transient_method m, double duration, double dt)
{
    vb_error e;
    vb_model *model;
    cr_assert_eq(vb_model_read_yaml(path, &model, &e), 0, "%s", e.message);
    vb_loads loads;
    vb_loads_init(&loads);
    cr_assert_eq(vb_loads_read_yaml(path, model, &loads, &e), 0, "%s", e.message);
    vb_system d;
    vb_sparse_system s;
    cr_assert_eq(vb_model_assemble(model, &d, &e), 0, "%s", e.message);
    cr_assert_eq(vb_model_assemble_sparse(model, &s, &e), 0, "%s", e.message);
    size_t steps = (size_t)ceil(duration / dt * (1 - 1e-12)) + 1;
    rec rd, rs;
    rec_init(&rd, model->n_dofs, steps), rec_init(&rs, model->n_dofs, steps);
    rd.dense = &d, rs.sparse = &s;
    vb_transient_opts o = vb_transient_opts_default();
    o.method = m, o.duration_s = duration, o.dt_s = dt, o.steps_per_period = 0;
    vb_transient_sparse_opts so = vb_transient_sparse_opts_default();
    so.method = m, so.duration_s = duration, so.dt_s = dt, so.steps_per_period = 0;
    cr_assert_eq(vb_transient_solve(&d, &loads, &o, rec_sink, &rd, &e), 0, "%s", e.message);
    cr_assert_eq(vb_transient_sparse_solve(&s, &loads, &so, rec_sink, &rs, &e), 0, "%s",
                 e.message);
    cr_assert_eq(rd.count, rs.count);
    size_t nv = rd.count * model->n_dofs;
    same(rs.x, rd.x, nv, 1e-10, "displacement");
    same(rs.v, rd.v, nv, 1e-10, "velocity");
    same(rs.a, rd.a, nv, 1e-10, "acceleration");
    rec_free(&rd), rec_free(&rs);
    vb_sparse_system_free(&s);
    vb_system_free(&d);
    vb_loads_free(&loads);
    vb_model_free(model);
}

Test(transient_sparse, equals_dense_on_example_models)
{
    compare(src_path("examples/sdof-forced.yaml"), VB_TRANSIENT_NEWMARK, 12.0, 0.01);
    compare(src_path("examples/sdof-forced.yaml"), VB_TRANSIENT_HHT, 12.0, 0.01);
    compare(src_path("examples/sdof-ground.yaml"), VB_TRANSIENT_NEWMARK, 3.0, 0.005);
}

/* Every load kind, corners between samples, Rayleigh damping, a massless
 * undamped spring node (m3 hangs on it through two springs in series). */
static const char *loads_model =
    "masses:\n  - {dof: m1, m: 2.3}\n  - {dof: m2, m: 1.7}\n  - {dof: m3, m: 0.9}\n"
    "springs:\n  - {between: [ground, m1], k: 5100}\n  - {between: [m1, m2], k: 3300}\n"
    "  - {between: [m2, p], k: 2900}\n  - {between: [p, m3], k: 4100}\n"
    "  - {between: [m1, m3], k: 700}\n"
    "dampers:\n  - {between: [ground, m1], c: 3.1}\n  - {between: [m2, m3], c: 1.3}\n"
    "damping:\n  rayleigh: {alpha: 0.21, beta: 1.3e-4}\n"
    "loads:\n"
    "  - {dof: m1, harmonic: {amplitude: 13.0, freq_hz: 2.7, phase_deg: 30}}\n"
    "  - {dof: m2, step: {amplitude: 7.0, t0: 0.1234}}\n"
    "  - {dof: m3, ramp: {rate: 40.0, t0: 0.2071, t1: 0.5113}}\n"
    "  - {dof: m2, impulse: {magnitude: 0.37, t0: 0.3319}}\n"
    "  - {dof: m1, pulse: {shape: triangular, amplitude: 9.0, duration: 0.0917, t0: 0.6}}\n"
    "  - {dof: m3, pulse: {shape: half-sine, amplitude: 5.0, duration: 0.0733, t0: 0.7777}}\n"
    "initial:\n  - {dof: m1, x: 0.002, v: -0.03}\n";

Test(transient_sparse, every_load_kind_and_a_massless_node)
{
    char *path = write_temp(loads_model, ".yaml");
    compare(path, VB_TRANSIENT_NEWMARK, 1.5, 0.004);
    compare(path, VB_TRANSIENT_HHT, 1.5, 0.004);
    remove(path);
    free(path);
}

static const char *ground_model =
    "masses:\n  - {dof: a, m: 1200}\n  - {dof: b, m: 800}\n"
    "springs:\n  - {between: [ground, a], k: 2.1e6}\n  - {between: [a, b], k: 9.7e5}\n"
    "dampers:\n  - {between: [ground, a], c: 3300}\n"
    "loads:\n  - {ground_acceleration: {file: %s, scale: 9.81}}\n";

Test(transient_sparse, ground_acceleration_table)
{
    char *csv = write_temp("t_s,acc_g\n0,0\n0.0513,0.25\n0.1177,-0.17\n0.2,0.09\n0.31,0\n", ".csv");
    char text[1024];
    snprintf(text, sizeof text, ground_model, csv);
    char *path = write_temp(text, ".yaml");
    compare(path, VB_TRANSIENT_NEWMARK, 1.0, 0.003);
    compare(path, VB_TRANSIENT_HHT, 1.0, 0.003);
    remove(path), remove(csv);
    free(path), free(csv);
}

/* Undamped SDOF from x0: x = x0 cos ωt. Newmark's error at t = T is O(dt²):
 * halving dt divides it by 4 (observed order within 0.05 of 2). */
static double sdof_error(vb_transient_method m, double dt)
{
    double mass = 2.3, k = 917.0, x0 = 0.0123, T = 1.7;
    vb_sparse_system s;
    memset(&s, 0, sizeof s);
    int64_t z = 0;
    cr_assert_eq(vb_csc_from_triplets(1, 1, 1, 1, &z, &z, &k, &s.K, NULL), 0);
    cr_assert_eq(vb_csc_from_triplets(1, 1, 1, 1, &z, &z, &mass, &s.M, NULL), 0);
    size_t dof = 0;
    vb_dof_kind kind = VB_DOF_TRANSLATION;
    double r = 1;
    s.n = s.n_full = 1, s.dof = &dof, s.kind = &kind, s.r = &r;
    vb_loads loads;
    vb_loads_init(&loads);
    vb_initial ic = {.dof = 0, .x = x0, .v = 0, .line = 0};
    cr_assert_eq(vb_loads_add_initial(&loads, &ic, NULL), 0);
    size_t steps = (size_t)llround(T / dt) + 1;
    rec rs;
    rec_init(&rs, 1, steps);
    rs.sparse = &s;
    vb_transient_sparse_opts o = vb_transient_sparse_opts_default();
    o.method = m, o.duration_s = T, o.dt_s = dt;
    vb_error e;
    cr_assert_eq(vb_transient_sparse_solve(&s, &loads, &o, rec_sink, &rs, &e), 0, "%s",
                 e.message);
    double w = sqrt(k / mass), err = 0;
    for (size_t i = 0; i < rs.count; i++)
        err = fmax(err, fabs(rs.x[i] - x0 * cos(w * T * (double)i / (double)(rs.count - 1))));
    rec_free(&rs);
    vb_loads_free(&loads);
    vb_csc_free(s.K), vb_csc_free(s.M);
    return err / x0;
}

Test(transient_sparse, second_order_convergence)
{
    for (int m = VB_TRANSIENT_NEWMARK; m <= VB_TRANSIENT_HHT; m++) {
        double e1 = sdof_error((vb_transient_method)m, 1.7e-3), e2 = sdof_error(m, 0.85e-3);
        double order = log2(e1 / e2);
        cr_assert(fabs(order - 2) < 0.05, "method %d: observed order %g (errors %g, %g)", m, order,
                  e1, e2);
        cr_assert(e1 < 1e-2);
    }
}

/* Energy ½vᵀMv + ½xᵀKx of an undamped 2-D grid (free, from an initial
 * velocity field): average acceleration conserves it to rounding. */
typedef struct energy {
    const vb_sparse_system *s;
    double *q, e0, emax_dev;
    size_t count;
} energy;

static double quad(const vb_csc *A, const double *x, double *q, size_t n)
{
    vb_csc_matvec(A, x, q);
    double s = 0;
    for (size_t i = 0; i < n; i++)
        s += x[i] * q[i];
    return s;
}

static int energy_sink(void *user, double t, size_t n, const double *x, const double *v,
                       const double *a)
{
    (void)t, (void)a;
    energy *E = user;
    double e = 0.5 * quad(E->s->M, v, E->q, n) + 0.5 * quad(E->s->K, x, E->q, n);
    if (E->count++ == 0) E->e0 = e;
    E->emax_dev = fmax(E->emax_dev, fabs(e - E->e0) / E->e0);
    return 0;
}

Test(transient_sparse, energy_conservation_on_a_grid)
{
    size_t nx = 14, ny = 11, n = nx * ny, nt = 0;
    int64_t *r = malloc(8 * n * sizeof *r), *c = malloc(8 * n * sizeof *c);
    double *v = malloc(8 * n * sizeof *v);
    unsigned long long seed = 2385;
    for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
            size_t a = i + nx * j, nb[2] = {i + 1 < nx ? a + 1 : a, j + 1 < ny ? a + nx : a};
            for (int q = 0; q < 2; q++) {
                if (nb[q] == a) continue;
                double k = 1e4 * (1 + test_rand(&seed));
                r[nt] = c[nt] = (int64_t)a, v[nt++] = k;
                r[nt] = c[nt] = (int64_t)nb[q], v[nt++] = k;
                r[nt] = (int64_t)a, c[nt] = (int64_t)nb[q], v[nt++] = -k;
            }
            if (i == 0) r[nt] = c[nt] = (int64_t)a, v[nt++] = 3e4;
        }
    vb_sparse_system s;
    memset(&s, 0, sizeof s);
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, nt, r, c, v, &s.K, NULL), 0);
    for (size_t a = 0; a < n; a++)
        r[a] = c[a] = (int64_t)a, v[a] = 0.5 + test_rand(&seed);
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, n, r, c, v, &s.M, NULL), 0);
    size_t *dof = malloc(n * sizeof *dof);
    vb_dof_kind *kind = malloc(n * sizeof *kind);
    double *rr = malloc(n * sizeof *rr);
    for (size_t i = 0; i < n; i++)
        dof[i] = i, kind[i] = VB_DOF_TRANSLATION, rr[i] = 1;
    s.n = s.n_full = n, s.dof = dof, s.kind = kind, s.r = rr;
    vb_loads loads;
    vb_loads_init(&loads);
    for (size_t i = 0; i < n; i += 7) {
        vb_initial ic = {.dof = (long)i, .x = 0, .v = test_rand(&seed) - 0.5, .line = 0};
        cr_assert_eq(vb_loads_add_initial(&loads, &ic, NULL), 0);
    }
    energy E = {.s = &s, .q = malloc(n * sizeof(double))};
    vb_transient_sparse_opts o = vb_transient_sparse_opts_default();
    o.duration_s = 2.0, o.dt_s = 0.01; /* far above the shortest periods: still conserved */
    vb_error e;
    cr_assert_eq(vb_transient_sparse_solve(&s, &loads, &o, energy_sink, &E, &e), 0, "%s",
                 e.message);
    cr_assert_eq(E.count, 201);
    cr_assert(E.emax_dev < 1e-12, "energy drift %g", E.emax_dev);
    free(E.q), free(r), free(c), free(v), free(dof), free(kind), free(rr);
    vb_loads_free(&loads);
    vb_csc_free(s.K), vb_csc_free(s.M);
}

static int count_sink(void *user, double t, size_t n, const double *x, const double *v,
                      const double *a)
{
    (void)t, (void)x, (void)v, (void)a;
    size_t *c = user;
    cr_assert_eq(n, 2);
    (*c)++;
    return 0;
}

Test(transient_sparse, selected_outputs_and_errors)
{
    char *path = write_temp(loads_model, ".yaml");
    vb_error e;
    vb_model *model;
    cr_assert_eq(vb_model_read_yaml(path, &model, &e), 0, "%s", e.message);
    vb_sparse_system s;
    cr_assert_eq(vb_model_assemble_sparse(model, &s, &e), 0, "%s", e.message);
    long out[2] = {2, 0}, bad = 99;
    size_t count = 0;
    vb_transient_sparse_opts o = vb_transient_sparse_opts_default();
    o.duration_s = 0.1, o.dt_s = 0.01, o.n_out = 2, o.out_dofs = out;
    cr_assert_eq(vb_transient_sparse_solve(&s, NULL, &o, count_sink, &count, &e), 0, "%s",
                 e.message);
    cr_assert_eq(count, 11);
    o.out_dofs = &bad, o.n_out = 1;
    cr_assert_eq(vb_transient_sparse_solve(&s, NULL, &o, count_sink, &count, &e), VB_EINVAL);
    o.n_out = 0;
    o.method = VB_TRANSIENT_EXACT;
    cr_assert_eq(vb_transient_sparse_solve(&s, NULL, &o, count_sink, &count, &e),
                 VB_EUNSUPPORTED);
    o.method = VB_TRANSIENT_NEWMARK, o.beta = 1.0 / 6;
    cr_assert_eq(vb_transient_sparse_solve(&s, NULL, &o, count_sink, &count, &e),
                 VB_EUNSUPPORTED);
    o.beta = 0.25, o.dt_s = 0;
    cr_assert_eq(vb_transient_sparse_solve(&s, NULL, &o, count_sink, &count, &e), VB_ERANGE);
    o.dt_s = 0.01, o.method = VB_TRANSIENT_HHT, o.alpha = -0.5;
    cr_assert_eq(vb_transient_sparse_solve(&s, NULL, &o, count_sink, &count, &e), VB_ERANGE);
    vb_loads loads;
    vb_loads_init(&loads);
    long p = -1;
    for (size_t d = 0; d < model->n_dofs; d++)
        if (strcmp(model->dofs[d].name, "p") == 0) p = (long)d;
    cr_assert(p >= 0);
    vb_initial ic = {.dof = p, .x = 0.1, .v = 0, .line = 17};
    cr_assert_eq(vb_loads_add_initial(&loads, &ic, NULL), 0);
    o.method = VB_TRANSIENT_NEWMARK;
    cr_assert_eq(vb_transient_sparse_solve(&s, &loads, &o, count_sink, &count, &e), VB_EMODEL);
    cr_assert_eq(e.line, 17);
    vb_load h = {.kind = VB_LOAD_HARMONIC, .dof = 0, .amplitude = 1, .freq_hz = 50};
    vb_loads_free(&loads);
    vb_loads_init(&loads);
    cr_assert_eq(vb_loads_add(&loads, &h, NULL), 0);
    o.steps_per_period = 10; /* 50 Hz needs dt <= 2 ms */
    cr_assert_eq(vb_transient_sparse_solve(&s, &loads, &o, count_sink, &count, &e), VB_ERANGE);
    vb_loads_free(&loads);
    vb_sparse_system_free(&s);
    vb_model_free(model);
    remove(path);
    free(path);
}

/* Modal damping ratios have no sparse damping matrix: refused, never integrated
 * as if undamped (examples/three-storey.yaml has damping: {modal: ...}). */
Test(transient_sparse, modal_damping_refused)
{
    vb_error e;
    vb_model *model;
    cr_assert_eq(vb_model_read_yaml(src_path("examples/three-storey.yaml"), &model, &e), 0, "%s",
                 e.message);
    vb_sparse_system s;
    cr_assert_eq(vb_model_assemble_sparse(model, &s, &e), 0, "%s", e.message);
    cr_assert_gt(s.n_zeta_modal, 0);
    size_t count = 0;
    vb_transient_sparse_opts o = vb_transient_sparse_opts_default();
    o.duration_s = 0.1, o.dt_s = 0.01;
    cr_assert_eq(vb_transient_sparse_solve(&s, NULL, &o, count_sink, &count, &e), VB_EUNSUPPORTED);
    cr_assert(strstr(e.message, "modal damping"), "%s", e.message);
    cr_assert_eq(count, 0);
    vb_sparse_system_free(&s);
    vb_model_free(model);
}
