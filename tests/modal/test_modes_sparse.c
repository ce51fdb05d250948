/*
 * test_modes_sparse.c: shift-invert Lanczos modes of sparse systems
 * (modal/modes_sparse.c).
 *
 * References (tests/data/README.md, "Sparse modes"):
 *  - a p×q rectangular lattice of equal masses m joined to their four
 *    neighbours by springs k, the edges held by springs to ground (fixed
 *    edges): ω² = (k/m)(4 sin²(iπ/(2(p+1))) + 4 sin²(jπ/(2(q+1)))),
 *    i = 1..p, j = 1..q (separation of variables; the 1-D fixed-fixed chain's
 *    eigenvalues summed);
 *  - a free-free uniform chain of n masses: ω_j² = 4(k/m) sin²(jπ/(2n)),
 *    j = 0..n−1 (one rigid-body mode);
 *  - the dense vb_modal_solve (LAPACK) on random models of a few hundred DOFs,
 *    massless DOFs included (the dense path condenses them; the sparse one
 *    keeps them with an empty row of M).
 * Shapes are checked by residual and M-orthogonality, never entry by entry.
 */
#define _POSIX_C_SOURCE 200809L /* setenv */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/modal/modal.h"
#include "vibra/modal/modes_sparse.h"
#include "vibra/model/system.h"

#define PI 3.14159265358979323846

/* A p×q lattice; with fixed = 1 the edges are held to ground. Random
 * k, m (spread > 0) make it irregular. */
static vb_model *lattice(size_t p, size_t q, double k, double m, int fixed, double spread,
                         unsigned long long seed)
{
    vb_model *model = vb_model_create("lattice");
    vb_error err;
    char name[32];
    unsigned long long s = seed;
    for (size_t i = 0; i < p; i++)
        for (size_t j = 0; j < q; j++) {
            snprintf(name, sizeof name, "n%zu_%zu", i, j);
            double mi = m * (1.0 + spread * test_rand(&s));
            cr_assert_eq(vb_model_add_dof(model, name, VB_DOF_TRANSLATION, mi, 0, NULL, &err),
                         VB_OK, "%s", err.message);
        }
#define ID(i, j) ((long)((i)*q + (j)))
    for (size_t i = 0; i < p; i++)
        for (size_t j = 0; j < q; j++) {
            long a = ID(i, j);
            double k1 = k * (1.0 + spread * test_rand(&s)), k2 = k * (1.0 + spread * test_rand(&s));
            long right = i + 1 < p ? ID(i + 1, j) : (fixed ? VB_GROUND : -2);
            long up = j + 1 < q ? ID(i, j + 1) : (fixed ? VB_GROUND : -2);
            if (right != -2)
                vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, a, right, k1, 0, 0, &err);
            if (up != -2)
                vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, a, up, k2, 0, 0, &err);
            if (fixed && i == 0)
                vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, a, VB_GROUND, k, 0, 0, &err);
            if (fixed && j == 0)
                vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, a, VB_GROUND, k, 0, 0, &err);
        }
#undef ID
    return model;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The closed-form lattice eigenvalues ascending (p·q of them, malloc'ed). */
static double *lattice_lambda(size_t p, size_t q, double k, double m)
{
    double *l = malloc(p * q * sizeof *l);
    for (size_t i = 1; i <= p; i++)
        for (size_t j = 1; j <= q; j++) {
            double a = sin((double)i * PI / (2.0 * (double)(p + 1)));
            double b = sin((double)j * PI / (2.0 * (double)(q + 1)));
            l[(i - 1) * q + j - 1] = (k / m) * 4.0 * (a * a + b * b);
        }
    qsort(l, p * q, sizeof *l, cmp_double);
    return l;
}

static void assemble(vb_model *model, vb_sparse_system *sys)
{
    vb_error err;
    cr_assert_eq(vb_model_assemble_sparse(model, sys, &err), VB_OK, "%s", err.message);
}

/* |ΦᵀMΦ − I| and the residuals of every mode. */
static void check_shapes(const vb_sparse_system *sys, const vb_modes_sparse *m, double orth_tol)
{
    size_t n = sys->n;
    double *Mp = malloc(n * sizeof *Mp);
    for (size_t j = 0; j < m->n_modes; j++) {
        cr_assert_lt(m->residual[j], 1e-11, "mode %zu residual %g", j + 1, m->residual[j]);
        vb_csc_matvec(sys->M, m->shape + j * n, Mp);
        for (size_t i = 0; i < m->n_modes; i++) {
            double s = 0;
            for (size_t d = 0; d < n; d++)
                s += m->shape[i * n + d] * Mp[d];
            cr_assert(fabs(s - (i == j ? 1.0 : 0.0)) < orth_tol, "phi%zu' M phi%zu = %g", i + 1,
                      j + 1, s);
        }
    }
    free(Mp);
}

Test(modes_sparse, lattice_lowest_closed_form)
{
    const size_t p = 61, q = 47;
    const double k = 2.385e3, m = 1.7;
    vb_model *model = lattice(p, q, k, m, 1, 0.0, 1);
    vb_sparse_system sys;
    assemble(model, &sys);
    vb_modes_sparse_opts o = vb_modes_sparse_opts_default();
    o.n_modes = 12;
    vb_modes_sparse r;
    vb_error err;
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_OK, "%s", err.message);
    cr_assert_eq(r.n_modes, 12);
    double *want = lattice_lambda(p, q, k, m);
    for (size_t j = 0; j < 12; j++) {
        check_close(r.lambda[j], want[j], 1e-10, 0);
        check_close(r.freq_hz[j], sqrt(want[j]) / (2 * PI), 1e-10, 0);
        cr_assert_eq(r.kind[j], VB_MODE_ELASTIC);
    }
    check_shapes(&sys, &r, 1e-10);
    cr_assert_gt(r.factor_bytes, sys.n * sizeof(double));
    check_close(r.total_mass, m * (double)(p * q), 1e-13, 0);
    double em = 0;
    for (size_t j = 0; j < 12; j++)
        em += r.effective_mass[j];
    cr_assert(em < r.total_mass && em > 0.5 * r.total_mass, "effective mass %g", em);
    free(want);
    vb_modes_sparse_free(&r);
    vb_sparse_system_free(&sys);
    vb_model_free(model);
}

Test(modes_sparse, band_holds_closed_form_count)
{
    const size_t p = 40, q = 33;
    const double k = 1.1e4, m = 0.93;
    vb_model *model = lattice(p, q, k, m, 1, 0.0, 1);
    vb_sparse_system sys;
    assemble(model, &sys);
    double *want = lattice_lambda(p, q, k, m);
    /* band edges between the 20th/21st and 45th/46th eigenvalues (Hz) */
    double f_lo = sqrt(0.5 * (want[19] + want[20])) / (2 * PI);
    double f_hi = sqrt(0.5 * (want[44] + want[45])) / (2 * PI);
    vb_modes_sparse_opts o = vb_modes_sparse_opts_default();
    o.use_band = 1;
    o.band_hz[0] = f_lo, o.band_hz[1] = f_hi;
    vb_modes_sparse r;
    vb_error err;
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_OK, "%s", err.message);
    cr_assert_eq(r.sturm_count, 25);
    cr_assert_eq(r.n_modes, 25);
    for (size_t j = 0; j < 25; j++)
        check_close(r.lambda[j], want[20 + j], 1e-10, 0);
    check_shapes(&sys, &r, 1e-9);
    vb_modes_sparse_free(&r);
    /* a band with no mode: below the first */
    o.band_hz[0] = 0.1 * sqrt(want[0]) / (2 * PI), o.band_hz[1] = 0.5 * sqrt(want[0]) / (2 * PI);
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_OK, "%s", err.message);
    cr_assert_eq(r.n_modes, 0);
    vb_modes_sparse_free(&r);
    free(want);
    vb_sparse_system_free(&sys);
    vb_model_free(model);
}

/* Sparse and dense modes of the same model: frequencies to rtol, shapes by
 * |φ_sᵀ M φ_d| = 1 (same mode up to sign; the spectra are non-degenerate). */
static void against_dense(vb_model *model, size_t nm)
{
    vb_system dsys;
    vb_modes dm;
    vb_sparse_system sys;
    vb_modes_sparse r;
    vb_error err;
    cr_assert_eq(vb_model_assemble(model, &dsys, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_modal_solve(&dsys, NULL, &dm, &err), VB_OK, "%s", err.message);
    assemble(model, &sys);
    vb_modes_sparse_opts o = vb_modes_sparse_opts_default();
    o.n_modes = nm;
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_OK, "%s", err.message);
    check_shapes(&sys, &r, 1e-10);
    size_t n = sys.n;
    double *Mp = malloc(n * sizeof *Mp);
    for (size_t j = 0; j < nm; j++) {
        cr_assert_eq(r.kind[j], dm.kind[j], "mode %zu kind", j + 1);
        if (dm.kind[j] == VB_MODE_RIGID) continue;
        check_close(r.lambda[j], dm.lambda[j], 1e-10, 0);
        vb_csc_matvec(sys.M, r.shape + j * n, Mp);
        double s = 0;
        for (size_t d = 0; d < n; d++)
            s += Mp[d] * dm.shape_full[j * dm.n_full + d];
        check_close(fabs(s), 1.0, 1e-8, 0);
        check_close(r.effective_mass[j], dm.effective_mass[j], 1e-7, 1e-9 * dm.total_mass);
    }
    check_close(r.total_mass, dm.total_mass, 1e-13, 0);
    free(Mp);
    vb_modes_sparse_free(&r);
    vb_sparse_system_free(&sys);
    vb_modes_free(&dm);
    vb_system_free(&dsys);
}

Test(modes_sparse, random_lattice_equals_dense)
{
    vb_model *model = lattice(17, 13, 3.7e3, 2.1, 1, 0.8, 0x5eed);
    against_dense(model, 9);
    vb_model_free(model);
}

Test(modes_sparse, free_chain_rigid_mode)
{
    const size_t n = 300;
    const double k = 5.3e2, m = 0.77;
    vb_model *model = vb_model_create("free chain");
    vb_error err;
    char name[16];
    for (size_t i = 0; i < n; i++) {
        snprintf(name, sizeof name, "x%zu", i);
        vb_model_add_dof(model, name, VB_DOF_TRANSLATION, m, 0, NULL, &err);
        if (i)
            vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, (long)i - 1, (long)i, k, 0, 0,
                                 &err);
    }
    vb_sparse_system sys;
    assemble(model, &sys);
    vb_modes_sparse r;
    vb_modes_sparse_opts o = vb_modes_sparse_opts_default();
    o.n_modes = 5;
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_OK, "%s", err.message);
    cr_assert_eq(r.kind[0], VB_MODE_RIGID);
    cr_assert_eq(r.freq_hz[0], 0.0);
    check_close(r.effective_mass[0], m * (double)n, 1e-10, 0); /* the rigid mode carries all */
    for (size_t j = 1; j < 5; j++) {
        double s = sin((double)j * PI / (2.0 * (double)n));
        check_close(r.lambda[j], 4.0 * k / m * s * s, 1e-9, 0);
        cr_assert_eq(r.kind[j], VB_MODE_ELASTIC);
    }
    vb_modes_sparse_free(&r);
    vb_sparse_system_free(&sys);
    vb_model_free(model);
}

Test(modes_sparse, massless_dofs_equal_dense_condensed)
{
    /* a chain of 120 masses whose springs run through massless nodes, each
     * node also held to ground, plus a random mass distribution */
    const size_t n = 120;
    vb_model *model = vb_model_create("chain with massless nodes");
    vb_error err;
    char name[16];
    unsigned long long s = 77;
    for (size_t i = 0; i < n; i++) {
        snprintf(name, sizeof name, "x%zu", i);
        vb_model_add_dof(model, name, VB_DOF_TRANSLATION, 0.5 + test_rand(&s), 0, NULL, &err);
    }
    for (size_t i = 0; i + 1 < n; i++) {
        long node;
        snprintf(name, sizeof name, "h%zu", i);
        vb_model_add_dof(model, name, VB_DOF_UNSET, 0.0, 0, &node, &err);
        vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, (long)i, node,
                             900 + 300 * test_rand(&s), 0, 0, &err);
        vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, node, (long)i + 1,
                             700 + 500 * test_rand(&s), 0, 0, &err);
        vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, node, VB_GROUND, 50 * test_rand(&s), 0,
                             0, &err);
    }
    vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, 0, VB_GROUND, 400, 0, 0, &err);
    against_dense(model, 7);
    vb_model_free(model);
}

Test(modes_sparse, negative_stiffness_unstable_mode)
{
    vb_model *model = lattice(9, 8, 1.0e3, 1.3, 1, 0.5, 0xbad);
    vb_error err;
    /* a strong negative spring to ground at the centre makes one mode unstable */
    cr_assert_eq(
        vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, 40, VB_GROUND, -2.0e3, 0, 0, &err),
        VB_OK);
    against_dense(model, 4);
    vb_model_free(model);
}

Test(modes_sparse, no_convergence_and_bad_input)
{
    vb_model *model = lattice(30, 20, 1.0e3, 1.0, 1, 0.0, 1);
    vb_sparse_system sys;
    assemble(model, &sys);
    vb_modes_sparse r;
    vb_error err;
    vb_modes_sparse_opts o = vb_modes_sparse_opts_default();
    o.n_modes = 10;
    o.max_iter = 1;
    o.ncv = 12;
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_ENOCONV);
    cr_assert(strstr(err.message, "converged"), "%s", err.message);
    cr_assert(strstr(err.message, "of 10 modes"), "%s", err.message);
    o = vb_modes_sparse_opts_default();
    o.n_modes = 0;
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_EINVAL);
    o.n_modes = 600;
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "600"), "%s", err.message);
    o.use_band = 1;
    o.band_hz[0] = 3.0, o.band_hz[1] = 2.0;
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_EINVAL);
    o = vb_modes_sparse_opts_default();
    setenv("VIBRA_MEMORY_LIMIT_BYTES", "4096", 1);
    cr_assert_eq(vb_modes_sparse_solve(&sys, &o, &r, &err), VB_ENOMEM);
    cr_assert(strstr(err.message, "GB"), "%s", err.message);
    unsetenv("VIBRA_MEMORY_LIMIT_BYTES");
    vb_sparse_system_free(&sys);
    vb_model_free(model);
}

/* Every allocation of ours made to fail in turn: VB_ENOMEM, nothing leaked. */
Test(modes_sparse, allocation_failures)
{
    vb_model *model = lattice(8, 7, 1.0e3, 1.0, 1, 0.3, 9);
    vb_sparse_system sys;
    assemble(model, &sys);
    vb_modes_sparse_opts o = vb_modes_sparse_opts_default();
    o.n_modes = 3;
    vb_error err;
    int done = 0;
    for (long k = 1; k < 400 && !done; k++) {
        vb_modes_sparse r;
        vb_alloc_fail_at(k, 0);
        int st = vb_modes_sparse_solve(&sys, &o, &r, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (st == VB_OK) {
            cr_assert_eq(r.n_modes, 3);
            vb_modes_sparse_free(&r);
            done = failed == 0;
        } else {
            cr_assert_eq(st, VB_ENOMEM, "allocation %ld: %d %s", k, st, err.message);
        }
    }
    cr_assert(done);
    vb_sparse_system_free(&sys);
    vb_model_free(model);
}
