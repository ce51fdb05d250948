/*
 * test_frf_sparse.c: the sparse direct FRF (vibra/response/frf_sparse.h)
 * against the dense FRF, a closed form with a massless node, reciprocity and
 * thread-count independence.
 *
 * Sparse systems are built here from triplets (sparse_of_dense: the dense
 * vb_system's M, C, K entry by entry), independently of the sparse assembly,
 * so a disagreement points at the solver. Tolerance: 1e-10 of max |H| over
 * the grid (both sides are backward-stable LU solves of the same Z; the
 * condition number of Z near a resonance with 1-5 % damping is < 1e4).
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/io/model_io.h"
#include "vibra/response/frf.h"
#include "vibra/response/frf_sparse.h"
#include "vibra/modal/modes_sparse.h"

/* Symmetric CSC (upper triangle) of the dense n×n column-major A; NULL if A is zero. */
static vb_csc *csc_of_dense(size_t n, const double *A)
{
    int64_t *r = malloc(n * n * sizeof *r), *c = malloc(n * n * sizeof *c);
    double *v = malloc(n * n * sizeof *v);
    size_t nt = 0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i <= j; i++)
            if (A[i + j * n] != 0) r[nt] = (int64_t)i, c[nt] = (int64_t)j, v[nt++] = A[i + j * n];
    vb_csc *out = NULL;
    if (nt) cr_assert_eq(vb_csc_from_triplets(n, n, 1, nt, r, c, v, &out, NULL), 0);
    free(r), free(c), free(v);
    return out;
}

/* An empty n×n symmetric CSC matrix (no entries). */
static vb_csc *csc_empty(size_t n)
{
    vb_csc *out = NULL;
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, 0, NULL, NULL, NULL, &out, NULL), 0);
    return out;
}

static void sparse_of_dense(const vb_system *d, vb_sparse_system *s)
{
    memset(s, 0, sizeof *s);
    size_t n = d->n;
    cr_assert_eq(d->n_massless, 0);
    s->n = n, s->n_full = d->n_full;
    s->dof = malloc(n * sizeof *s->dof), s->kind = malloc(n * sizeof *s->kind);
    s->r = malloc(n * sizeof *s->r);
    memcpy(s->dof, d->dof, n * sizeof *s->dof);
    memcpy(s->kind, d->kind, n * sizeof *s->kind);
    memcpy(s->r, d->r, n * sizeof *s->r);
    s->M = csc_of_dense(n, d->M), s->K = csc_of_dense(n, d->K), s->C = csc_of_dense(n, d->C);
    if (!s->K) s->K = csc_empty(n);
    s->has_damping = s->C != NULL;
    s->loss_factor = d->loss_factor;
}

static void sparse_free(vb_sparse_system *s)
{
    vb_csc_free(s->M), vb_csc_free(s->K), vb_csc_free(s->C);
    free(s->dof), free(s->kind), free(s->r);
}

static void load_dense(const char *rel, vb_model **m, vb_system *sys)
{
    vb_error e;
    cr_assert_eq(vb_model_read_yaml(src_path(rel), m, &e), 0, "%s", e.message);
    cr_assert_eq(vb_model_assemble(*m, sys, &e), 0, "%s", e.message);
}

/* Max over the grid of |dense − sparse| <= rtol max |dense|, for every quantity. */
static void compare_model(const char *rel, long in, long out, double f_max)
{
    vb_model *m;
    vb_system d;
    vb_sparse_system s;
    load_dense(rel, &m, &d);
    sparse_of_dense(&d, &s);
    enum { NF = 41 };
    double f[NF], dre[NF], dim[NF], sre[NF], sim[NF];
    for (int k = 0; k < NF; k++)
        f[k] = f_max * (0.013 + 0.987 * k / (NF - 1.0)); /* avoids 0 (rigid modes) */
    for (int q = VB_FRF_RECEPTANCE; q <= VB_FRF_FORCE_TRANSMISSIBILITY; q++) {
        if (q == VB_FRF_FORCE_TRANSMISSIBILITY && d.r[in] == 0) continue;
        vb_frf_opts o = vb_frf_opts_default();
        o.quantity = (vb_frf_quantity)q;
        vb_frf_sparse_opts so = vb_frf_sparse_opts_default();
        so.quantity = (vb_frf_quantity)q;
        vb_error e;
        cr_assert_eq(vb_frf_eval(&d, in, out, &o, NF, f, dre, dim, &e), 0, "%s", e.message);
        cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, &so, NF, f, sre, sim, &e), 0, "%s",
                     e.message);
        double hmax = 0, emax = 0;
        for (int k = 0; k < NF; k++) {
            hmax = fmax(hmax, hypot(dre[k], dim[k]));
            emax = fmax(emax, hypot(dre[k] - sre[k], dim[k] - sim[k]));
        }
        cr_assert(emax <= 1e-10 * hmax, "%s, %s: max error %g of max |H| %g", rel,
                  vb_frf_quantity_name((vb_frf_quantity)q), emax, hmax);
    }
    sparse_free(&s);
    vb_system_free(&d);
    vb_model_free(m);
}

Test(frf_sparse, equals_dense_on_example_models)
{
    compare_model("examples/absorber-floor.yaml", 2, 0, 60.0);
    compare_model("examples/absorber-floor.yaml", 0, 2, 60.0);
    compare_model("examples/sdof-forced.yaml", 0, 0, 1.0);
    compare_model("examples/torsional-three-rotor.yaml", 0, 2, 400.0);
    compare_model("examples/two-dof.yaml", 0, 1, 4.0);
}

/* A loss factor and Rayleigh damping (both in the dense path's Z too). */
Test(frf_sparse, equals_dense_with_loss_factor)
{
    vb_model *m;
    vb_system d;
    char *path = write_temp("masses:\n  - {dof: a, m: 2.3}\n  - {dof: b, m: 1.7}\n"
                            "  - {dof: c, m: 0.9}\nsprings:\n"
                            "  - {between: [ground, a], k: 5100}\n  - {between: [a, b], k: 3300}\n"
                            "  - {between: [b, c], k: 2900}\n  - {between: [a, c], k: 700}\n"
                            "damping:\n  loss_factor: 0.031\n",
                            ".yaml");
    vb_error e;
    cr_assert_eq(vb_model_read_yaml(path, &m, &e), 0, "%s", e.message);
    cr_assert_eq(vb_model_assemble(m, &d, &e), 0, "%s", e.message);
    vb_sparse_system s;
    sparse_of_dense(&d, &s);
    cr_assert_eq(s.C, NULL);
    double f[3] = {0.0, 7.77, 13.1}, dre[3], dim[3], sre[3], sim[3];
    long in = 2, out = 0;
    cr_assert_eq(vb_frf_eval(&d, in, out, NULL, 3, f, dre, dim, &e), 0);
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, NULL, 3, f, sre, sim, &e), 0);
    for (int k = 0; k < 3; k++) {
        check_close(sre[k], dre[k], 1e-11, 0);
        check_close(sim[k], dim[k], 1e-11, 1e-20);
    }
    sparse_free(&s);
    vb_system_free(&d);
    vb_model_free(m);
    remove(path);
    free(path);
}

/* ground -k1- m1 -k2- p -k3- m2 with p massless and a damper c1 on m1.
 * Closed form: p is k2 and k3 in series, k23 = k2 k3/(k2 + k3); with
 * Z = [[k1 + k23 − ω²m1 + iωc1, −k23], [−k23, k23 − ω²m2]],
 * H(m2 ← m1) = k23/det Z and H(p ← m1) = (k2 x1 + k3 x2)/(k2 + k3). */
static void chain_massless(vb_sparse_system *s, double m1, double m2, double k1, double k2,
                           double k3, double c1)
{
    memset(s, 0, sizeof *s);
    s->n = s->n_full = 3; /* 0: m1, 1: p, 2: m2 */
    s->dof = malloc(3 * sizeof *s->dof), s->kind = malloc(3 * sizeof *s->kind);
    s->r = malloc(3 * sizeof *s->r);
    for (size_t i = 0; i < 3; i++)
        s->dof[i] = i, s->kind[i] = VB_DOF_TRANSLATION, s->r[i] = 1;
    int64_t kr[] = {0, 0, 1, 1, 2, 1}, kc[] = {0, 1, 1, 2, 2, 1};
    double kv[] = {k1 + k2, -k2, k2, -k3, k3, k3};
    cr_assert_eq(vb_csc_from_triplets(3, 3, 1, 6, kr, kc, kv, &s->K, NULL), 0);
    int64_t mr[] = {0, 2}, mc[] = {0, 2};
    double mv[] = {m1, m2};
    cr_assert_eq(vb_csc_from_triplets(3, 3, 1, 2, mr, mc, mv, &s->M, NULL), 0);
    int64_t cr_[] = {0}, cc[] = {0};
    double cv[] = {c1};
    cr_assert_eq(vb_csc_from_triplets(3, 3, 1, 1, cr_, cc, cv, &s->C, NULL), 0);
    s->has_damping = 1, s->n_massless = 1;
}

Test(frf_sparse, massless_node_closed_form)
{
    double m1 = 3.7, m2 = 1.3, k1 = 4.1e4, k2 = 2.3e4, k3 = 1.1e4, c1 = 23.0;
    vb_sparse_system s;
    chain_massless(&s, m1, m2, k1, k2, k3, c1);
    double k23 = k2 * k3 / (k2 + k3);
    double f[4] = {0.0, 5.3, 17.9, 41.0}, re[3 * 4], im[3 * 4];
    long in = 0, out[3] = {0, 1, 2};
    vb_error e;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 3, out, NULL, 4, f, re, im, &e), 0, "%s",
                 e.message);
    for (int k = 0; k < 4; k++) {
        double w = VB_TWO_PI * f[k];
        double complex z11 = k1 + k23 - w * w * m1 + I * w * c1, z22 = k23 - w * w * m2;
        double complex det = z11 * z22 - k23 * k23;
        double complex x1 = z22 / det, x2 = k23 / det, xp = (k2 * x1 + k3 * x2) / (k2 + k3);
        double complex want[3] = {x1, xp, x2};
        for (int o = 0; o < 3; o++) {
            double complex got = re[o * 4 + k] + I * im[o * 4 + k];
            cr_assert(cabs(got - want[o]) <= 1e-12 * cabs(want[o]), "f %g out %d: %g%+gi vs %g%+gi",
                      f[k], o, creal(got), cimag(got), creal(want[o]), cimag(want[o]));
        }
    }
    sparse_free(&s);
}

/* A seeded random 2-D grid of masses and springs (nx × ny, springs to the
 * right and upward neighbours, some to ground), Rayleigh-like damping. */
static void grid(size_t nx, size_t ny, unsigned long long seed, vb_sparse_system *s)
{
    memset(s, 0, sizeof *s);
    size_t n = nx * ny, cap = 8 * n, nt = 0;
    int64_t *r = malloc(cap * sizeof *r), *c = malloc(cap * sizeof *c);
    double *v = malloc(cap * sizeof *v);
    for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
            size_t a = i + nx * j;
            size_t nb[2] = {i + 1 < nx ? a + 1 : a, j + 1 < ny ? a + nx : a};
            for (int q = 0; q < 2; q++) {
                if (nb[q] == a) continue;
                double k = 1e3 * (1 + test_rand(&seed));
                r[nt] = (int64_t)a, c[nt] = (int64_t)a, v[nt++] = k;
                r[nt] = (int64_t)nb[q], c[nt] = (int64_t)nb[q], v[nt++] = k;
                r[nt] = (int64_t)a, c[nt] = (int64_t)nb[q], v[nt++] = -k;
            }
            if (i == 0 || test_rand(&seed) < 0.05) r[nt] = c[nt] = (int64_t)a, v[nt++] = 2e3;
        }
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, nt, r, c, v, &s->K, NULL), 0);
    nt = 0;
    for (size_t a = 0; a < n; a++)
        r[nt] = c[nt] = (int64_t)a, v[nt++] = 0.5 + test_rand(&seed);
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, nt, r, c, v, &s->M, NULL), 0);
    nt = 0;
    for (size_t a = 0; a + 1 < n; a += 3)
        r[nt] = (int64_t)a, c[nt] = (int64_t)(a + 1), v[nt++] = -0.7,
        r[nt] = c[nt] = (int64_t)a, v[nt++] = 0.7, r[nt] = c[nt] = (int64_t)(a + 1), v[nt++] = 0.7;
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, nt, r, c, v, &s->C, NULL), 0);
    free(r), free(c), free(v);
    s->n = s->n_full = n, s->has_damping = 1;
    s->dof = malloc(n * sizeof *s->dof), s->kind = malloc(n * sizeof *s->kind);
    s->r = malloc(n * sizeof *s->r);
    for (size_t i = 0; i < n; i++)
        s->dof[i] = i, s->kind[i] = VB_DOF_TRANSLATION, s->r[i] = 1;
}

Test(frf_sparse, reciprocity_on_a_random_grid)
{
    vb_sparse_system s;
    grid(17, 13, 2385, &s);
    long dofs[3] = {4, 97, 200};
    enum { NF = 7 };
    double f[NF] = {0.3, 1.1, 2.9, 3.3, 4.7, 6.1, 9.9}, re[9 * NF], im[9 * NF];
    vb_error e;
    cr_assert_eq(vb_frf_sparse_eval(&s, 3, dofs, 3, dofs, NULL, NF, f, re, im, &e), 0, "%s",
                 e.message);
    for (int i = 0; i < 3; i++)
        for (int o = 0; o < i; o++)
            for (int k = 0; k < NF; k++) {
                size_t p = (size_t)(o + 3 * i) * NF + k, q = (size_t)(i + 3 * o) * NF + k;
                double a = hypot(re[p], im[p]);
                cr_assert(hypot(re[p] - re[q], im[p] - im[q]) <= 1e-10 * a, "H_%d%d != H_%d%d", o,
                          i, i, o);
            }
    sparse_free(&s);
}

Test(frf_sparse, threads_give_identical_results)
{
    vb_sparse_system s;
    grid(20, 9, 99, &s);
    enum { NF = 23 };
    double f[NF], r1[NF], i1[NF], r3[NF], i3[NF];
    for (int k = 0; k < NF; k++)
        f[k] = 0.37 * k;
    long in = 31, out = 150;
    vb_frf_sparse_opts o = vb_frf_sparse_opts_default();
    o.quantity = VB_FRF_ACCELERANCE;
    o.threads = 1;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, &o, NF, f, r1, i1, NULL), 0);
    o.threads = 3;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, &o, NF, f, r3, i3, NULL), 0);
    cr_assert_eq(memcmp(r1, r3, sizeof r1), 0);
    cr_assert_eq(memcmp(i1, i3, sizeof i1), 0);
    sparse_free(&s);
}

static void count(void *user, double done, double total)
{
    (void)total;
    double *c = user;
    if (done > *c) *c = done;
}

Test(frf_sparse, progress_reaches_the_total)
{
    vb_sparse_system s;
    grid(5, 5, 7, &s);
    double f[6] = {1, 2, 3, 4, 5, 6}, re[6], im[6], done = 0;
    long in = 3, out = 20;
    vb_frf_sparse_opts o = vb_frf_sparse_opts_default();
    o.threads = 1;
    o.progress.fn = count, o.progress.user = &done;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, &o, 6, f, re, im, NULL), 0);
    cr_assert_eq(done, 6.0);
    sparse_free(&s);
}

Test(frf_sparse, errors)
{
    vb_sparse_system s;
    chain_massless(&s, 1.0, 2.0, 0.0, 3.0, 4.0, 0.0); /* no spring to ground: rigid body */
    double f0 = 0.0, f1 = 1.3, re[1], im[1];
    long in = 0, out = 2, bad = 7;
    vb_error e;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, NULL, 1, &f0, re, im, &e), VB_ESINGULAR);
    cr_assert(strstr(e.message, "rigid-body"), "%s", e.message);
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, NULL, 1, &f1, re, im, &e), VB_OK);
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &bad, 1, &out, NULL, 1, &f1, re, im, &e), VB_EINVAL);
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &bad, NULL, 1, &f1, re, im, &e), VB_EINVAL);
    double fn = -1;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, NULL, 1, &fn, re, im, &e), VB_EINVAL);
    double zeta[1] = {0.05};
    s.zeta_modal = zeta, s.n_zeta_modal = 1;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, NULL, 1, &f1, re, im, &e),
                 VB_EUNSUPPORTED);
    s.n_zeta_modal = 0;
    sparse_free(&s);
    vb_model *m; /* a free-free torsional model: rounding leaves Z(0) a tiny pivot */
    vb_system d;
    load_dense("examples/torsional-three-rotor.yaml", &m, &d);
    sparse_of_dense(&d, &s);
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, NULL, 1, &f0, re, im, &e), VB_ESINGULAR);
    cr_assert(strstr(e.message, "rigid-body"), "%s", e.message);
    vb_system_free(&d);
    vb_model_free(m);
    vb_frf_sparse_opts o = vb_frf_sparse_opts_default();
    o.quantity = VB_FRF_TRANSMISSIBILITY;
    long two[2] = {0, 2};
    cr_assert_eq(vb_frf_sparse_eval(&s, 2, two, 1, &out, &o, 1, &f1, re, im, &e), VB_EINVAL);
    sparse_free(&s);
}

/* Modal superposition over the lowest modes against the direct solve on a
 * grid with Rayleigh damping C = 0.05 M + 1e-4 K (classical, so the modal sum
 * over all modes is exact): the error at a frequency below the first mode
 * falls as modes are added, and the residual flexibility makes it much smaller. */
Test(frf_sparse, modal_with_residual_flexibility)
{
    vb_sparse_system s;
    grid(9, 7, 11, &s);
    vb_csc_free(s.C);
    const vb_csc *t[2] = {s.M, s.K};
    (void)t;
    size_t n = s.n, nt = 0;
    int64_t *r = malloc(2 * s.K->nnz * sizeof *r), *c = malloc(2 * s.K->nnz * sizeof *c);
    double *v = malloc(2 * s.K->nnz * sizeof *v);
    for (size_t j = 0; j < n; j++) {
        for (int64_t p = s.K->colptr[j]; p < s.K->colptr[j + 1]; p++)
            r[nt] = s.K->rowind[p], c[nt] = (int64_t)j, v[nt++] = 1e-4 * s.K->values[p];
        r[nt] = c[nt] = (int64_t)j, v[nt++] = 0.05 * vb_csc_get(s.M, j, j);
    }
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, nt, r, c, v, &s.C, NULL), 0);
    free(r), free(c), free(v);
    long in = 10, out = 40;
    double f[2] = {0.05, 2.0}, dre[2], dim[2];
    vb_error e;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, NULL, 2, f, dre, dim, &e), 0);
    double err_plain[2], err_res[2];
    size_t nm[2] = {4, 16};
    for (int k = 0; k < 2; k++) {
        vb_modes_sparse_opts mo = vb_modes_sparse_opts_default();
        mo.n_modes = nm[k];
        vb_modes_sparse m;
        cr_assert_eq(vb_modes_sparse_solve(&s, &mo, &m, &e), 0, "%s", e.message);
        double re[2], im[2];
        cr_assert_eq(vb_frf_sparse_modal_eval(&s, &m, 0, 1, &in, 1, &out, NULL, 2, f, re, im, &e),
                     0, "%s", e.message);
        err_plain[k] = hypot(re[0] - dre[0], im[0] - dim[0]) / hypot(dre[0], dim[0]);
        cr_assert_eq(vb_frf_sparse_modal_eval(&s, &m, 1, 1, &in, 1, &out, NULL, 2, f, re, im, &e),
                     0, "%s", e.message);
        err_res[k] = hypot(re[0] - dre[0], im[0] - dim[0]) / hypot(dre[0], dim[0]);
        vb_modes_sparse_free(&m);
    }
    cr_log_info("modal error at 0.05 Hz: %zu modes %g, %zu modes %g; with residual %g, %g", nm[0],
                err_plain[0], nm[1], err_plain[1], err_res[0], err_res[1]);
    cr_assert(err_plain[1] < err_plain[0], "plain: %g then %g", err_plain[0], err_plain[1]);
    cr_assert(err_res[1] < err_res[0], "residual: %g then %g", err_res[0], err_res[1]);
    cr_assert(err_res[0] < 0.1 * err_plain[0], "residual %g vs plain %g", err_res[0], err_plain[0]);
    sparse_free(&s);
}
