/*
 * test_assemble_sparse.c: sparse assembly (model/assemble_sparse.c) against the
 * dense vb_model_assemble, entry by entry.
 *
 * Models without massless DOFs or rigid gears: M, K (and C unless the damping
 * is modal, which the sparse system keeps as ratios) equal the dense matrices
 * to rounding. Models with massless DOFs: the dense assembly condenses them
 * (Guyan), so the sparse K is condensed here independently (dense LAPACK
 * solve K_mm X = K_mr) and compared with the dense one. Covered stamps:
 * springs, dampers, a stiffness block (beam models), a flexible gear mesh,
 * Rayleigh damping.
 */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/io/model_io.h"
#include "vibra/model/system.h"

static void compare_matrix(const char *what, size_t n, const double *dense, const vb_csc *s)
{
    double *S = calloc(n * n, sizeof *S), scale = 0;
    if (s) vb_csc_to_dense(s, S);
    for (size_t i = 0; i < n * n; i++)
        scale = fmax(scale, fabs(dense[i]));
    for (size_t i = 0; i < n * n; i++)
        cr_assert(fabs(S[i] - dense[i]) <= 1e-14 * scale, "%s(%zu,%zu) = %.17g, dense %.17g", what,
                  i % n, i / n, S[i], dense[i]);
    free(S);
}

/* Guyan of the sparse K (model order) onto the DOFs of sys; compare with sys->K. */
static void compare_condensed(const vb_sparse_system *sp, const vb_system *sys)
{
    size_t nf = sp->n, nr = sys->n, nm = sys->n_massless;
    double *Kf = malloc(nf * nf * sizeof *Kf), *Kmm = malloc(nm * nm * sizeof *Kmm);
    double *X = malloc(nm * nr * sizeof *X), *Kc = malloc(nr * nr * sizeof *Kc);
    lapack_int *ipiv = malloc(nm * sizeof *ipiv);
    vb_csc_to_dense(sp->K, Kf);
#define F(i, j) Kf[(j)*nf + (i)]
    for (size_t j = 0; j < nm; j++)
        for (size_t i = 0; i < nm; i++)
            Kmm[j * nm + i] = F(sys->massless[i], sys->massless[j]);
    for (size_t j = 0; j < nr; j++)
        for (size_t i = 0; i < nm; i++)
            X[j * nm + i] = F(sys->massless[i], sys->dof[j]);
    cr_assert_eq(LAPACKE_dgesv(LAPACK_COL_MAJOR, nm, nr, Kmm, nm, ipiv, X, nm), 0);
    for (size_t j = 0; j < nr; j++)
        for (size_t i = 0; i < nr; i++) {
            double v = F(sys->dof[i], sys->dof[j]);
            for (size_t k = 0; k < nm; k++)
                v -= F(sys->dof[i], sys->massless[k]) * X[j * nm + k];
            Kc[j * nr + i] = v;
        }
#undef F
    double scale = 0;
    for (size_t i = 0; i < nr * nr; i++)
        scale = fmax(scale, fabs(sys->K[i]));
    for (size_t i = 0; i < nr * nr; i++)
        cr_assert(fabs(Kc[i] - sys->K[i]) <= 1e-11 * scale, "condensed K(%zu,%zu) %.17g vs %.17g",
                  i % nr, i / nr, Kc[i], sys->K[i]);
    free(Kf), free(Kmm), free(X), free(Kc), free(ipiv);
}

/* Assemble both ways and compare; returns 1 if compared. */
static int compare_model(vb_model *model)
{
    vb_system sys;
    vb_sparse_system sp;
    vb_error err;
    int dense_st = vb_model_assemble(model, &sys, &err);
    if (dense_st) return 0;
    int st = vb_model_assemble_sparse(model, &sp, &err);
    if (sys.n_geared) {
        cr_assert_eq(st, VB_EUNSUPPORTED, "rigid gears: %s", err.message);
        vb_system_free(&sys);
        return 0;
    }
    cr_assert_eq(st, VB_OK, "%s", err.message);
    cr_assert_eq(sp.n, model->n_dofs);
    cr_assert_eq(sp.n_massless, sys.n_massless);
    if (sys.n_massless == 0) {
        compare_matrix("M", sp.n, sys.M, sp.M);
        compare_matrix("K", sp.n, sys.K, sp.K);
        if (!sys.damping_model_modal) {
            compare_matrix("C", sp.n, sys.C, sp.C);
            cr_assert_eq(sp.has_damping, sys.has_damping);
        }
        for (size_t i = 0; i < sp.n; i++)
            cr_assert_eq(sp.r[i], sys.r[i]);
    } else {
        compare_condensed(&sp, &sys);
        for (size_t i = 0; i < sys.n_massless; i++)
            cr_assert_eq(vb_csc_get(sp.M, sys.massless[i], sys.massless[i]), 0.0);
    }
    cr_assert_eq(sp.n_zeta_modal,
                 model->damping.kind == VB_DAMPING_MODAL ? model->damping.n_zeta : 0);
    vb_sparse_system_free(&sp);
    vb_system_free(&sys);
    return 1;
}

static int compare_path(const char *path)
{
    vb_model *model = NULL;
    vb_error err;
    if (vb_model_read_yaml(path, &model, &err)) return 0;
    int done = compare_model(model);
    vb_model_free(model);
    return done;
}

static int compare_file(const char *rel)
{
    return compare_path(src_path(rel));
}

Test(assemble_sparse, examples_equal_dense)
{
    const char *files[] = {
        "examples/three-storey.yaml",
        "examples/two-dof.yaml",
        "examples/sdof.yaml",
        "examples/sdof-ground.yaml",
        "examples/three-storey-loads.yaml",
        "examples/torsional-three-rotor.yaml",
        "examples/cantilever-masses.yaml",
        "examples/pulley-shaft.yaml",
        "examples/three-pulley-shaft.yaml",
        "examples/absorber-floor.yaml",
        "examples/tuning-fork.yaml",
        "examples/branched-marine-drive.yaml",
        "examples/engine-propeller.yaml",
        "examples/sdof-forced.yaml",
        "tests/data/friswell-geared-motor.yaml",
    };
    int compared = 0;
    for (size_t i = 0; i < sizeof files / sizeof *files; i++)
        compared += compare_file(files[i]);
    cr_assert_geq(compared, 6, "only %d example models compared", compared);
}

static int compare_text(const char *yaml)
{
    char *path = write_temp(yaml, ".yaml");
    int done = compare_path(path);
    remove(path);
    free(path);
    return done;
}

Test(assemble_sparse, rayleigh_flexible_mesh_and_massless)
{
    /* Rayleigh damping, dampers between masses and to ground */
    cr_assert(
        compare_text("masses:\n  - {dof: a, m: 2.385}\n  - {dof: b, m: 1.7}\n"
                     "  - {dof: c, m: 0.93}\n"
                     "springs:\n  - {between: [ground, a], k: 1.1e4}\n"
                     "  - {between: [a, b], k: 7.3e3}\n  - {between: [b, c], k: 5.9e3}\n"
                     "  - {between: [a, c], k: 2.2e3}\n"
                     "dampers:\n  - {between: [a, b], c: 3.7}\n  - {between: [ground, c], c: 1.9}\n"
                     "damping:\n  rayleigh: {alpha: 0.37, beta: 2.1e-4}\n"));
    /* flexible gear mesh */
    cr_assert(compare_text(
        "masses:\n  - {dof: p, J: 0.013}\n  - {dof: g, J: 0.21}\n"
        "  - {dof: m, J: 0.05}\n"
        "springs:\n  - {between: [m, p], k: 4.4e3}\n  - {between: [g, ground], k: 9.1e3}\n"
        "gears:\n  - {between: [p, g], teeth: [20, 50], mesh_stiffness: 3.1e8,"
        " base_radii: [0.02, 0.05]}\n"));
    /* massless nodes in series and a massless T junction */
    cr_assert(
        compare_text("masses:\n  - {dof: a, m: 2.0}\n  - {dof: b, m: 3.1}\n"
                     "springs:\n  - {between: [ground, n1], k: 1.3e4}\n"
                     "  - {between: [n1, a], k: 2.6e4}\n  - {between: [a, n2], k: 8.0e3}\n"
                     "  - {between: [n2, b], k: 5.5e3}\n  - {between: [n2, ground], k: 1.0e3}\n"));
}

Test(assemble_sparse, rigid_gear_unsupported_and_whole_matrices)
{
    vb_model *model = NULL;
    vb_error err;
    cr_assert_eq(vb_model_read_yaml(src_path("examples/branched-marine-drive.yaml"), &model, &err),
                 VB_OK, "%s", err.message);
    vb_sparse_system sp;
    cr_assert_eq(vb_model_assemble_sparse(model, &sp, &err), VB_EUNSUPPORTED);
    cr_assert(strstr(err.message, "rigid"), "%s", err.message);
    vb_model_free(model);

    /* Whole matrices in code: K, M of a 3-DOF chain plus one spring element. */
    model = vb_model_create("whole");
    cr_assert_eq(vb_model_add_dof(model, "x1", VB_DOF_TRANSLATION, 1.5, 0, NULL, &err), VB_OK);
    cr_assert_eq(vb_model_add_dof(model, "x2", VB_DOF_TRANSLATION, 2.5, 0, NULL, &err), VB_OK);
    cr_assert_eq(vb_model_add_dof(model, "x3", VB_DOF_TRANSLATION, 0.5, 0, NULL, &err), VB_OK);
    cr_assert_eq(vb_model_add_element(model, VB_ELEMENT_SPRING, NULL, 0, 2, 10.0, 0, 0, &err),
                 VB_OK);
    int64_t kr[5] = {0, 0, 1, 1, 2}, kc[5] = {0, 1, 1, 2, 2}, md[3] = {0, 1, 2};
    double kv[5] = {300, -100, 200, -100, 100}, mv[3] = {1.5, 2.5, 0.5};
    model->matrices = vb_calloc(1, sizeof *model->matrices);
    cr_assert_eq(vb_csc_from_triplets(3, 3, 1, 5, kr, kc, kv, &model->matrices->K, &err), VB_OK);
    cr_assert_eq(vb_csc_from_triplets(3, 3, 1, 3, md, md, mv, &model->matrices->M, &err), VB_OK);
    cr_assert_eq(vb_model_assemble_sparse(model, &sp, &err), VB_OK, "%s", err.message);
    check_close(vb_csc_get(sp.K, 0, 0), 310, 1e-15, 0);
    check_close(vb_csc_get(sp.K, 0, 2), -10, 1e-15, 0);
    check_close(vb_csc_get(sp.K, 2, 2), 110, 1e-15, 0);
    check_close(vb_csc_get(sp.K, 1, 2), -100, 1e-15, 0);
    check_close(vb_csc_get(sp.M, 1, 1), 2.5, 1e-15, 0); /* not doubled by the DOF masses */
    cr_assert_null(sp.C);
    vb_sparse_system_free(&sp);
    /* a matrix of the wrong size */
    vb_csc_free(model->matrices->M);
    cr_assert_eq(vb_csc_from_triplets(2, 2, 1, 2, md, md, mv, &model->matrices->M, &err), VB_OK);
    cr_assert_eq(vb_model_assemble_sparse(model, &sp, &err), VB_EMODEL);
    cr_assert(strstr(err.message, "matrix M") && strstr(err.message, "3 x 3"), "%s", err.message);
    vb_model_free(model);
}

Test(assemble_sparse, allocation_failures)
{
    vb_model *model = NULL;
    vb_error err;
    cr_assert_eq(vb_model_read_yaml(src_path("examples/three-storey.yaml"), &model, &err), VB_OK);
    int done = 0;
    for (long k = 1; k < 200 && !done; k++) {
        vb_sparse_system sp;
        vb_alloc_fail_at(k, 0);
        int st = vb_model_assemble_sparse(model, &sp, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (st == VB_OK) {
            vb_sparse_system_free(&sp);
            done = failed == 0;
        } else {
            cr_assert_eq(st, VB_ENOMEM, "allocation %ld: %s", k, err.message);
        }
    }
    cr_assert(done);
    vb_model_free(model);
}
