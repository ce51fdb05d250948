/*
 * test_model_io.c: the YAML model reader: schema, values, errors with lines,
 * and a 2000-DOF model read, assembled and solved end to end.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "base/util_internal.h"
#include "vibra/vibra.h"

static vb_model *parse(const char *text, vb_error *err)
{
    vb_model *m = NULL;
    vb_error_clear(err);
    vb_model_parse_yaml(text, strlen(text), "t.yaml", &m, err);
    return m;
}

Test(model_io, three_storey_example)
{
    vb_model *m = NULL;
    vb_error err;
    cr_assert_eq(vb_model_read_yaml(src_path("examples/three-storey.yaml"), &m, &err), 0, "%s",
                 err.message);
    cr_assert_str_eq(m->name, "three-storey shear building");
    cr_assert_eq(m->n_dofs, 3);
    check_close(m->dofs[2].mass, 1.0e5, 0, 0);
    cr_assert_eq(m->n_elements, 4);
    check_close(m->elements[1].value, 1.2e8, 0, 0);
    cr_assert_eq(m->elements[3].kind, VB_ELEMENT_DAMPER);
    cr_assert_eq(m->damping.kind, VB_DAMPING_MODAL);
    cr_assert_eq(m->damping.n_zeta, 1);
    check_close(m->damping.zeta[0], 0.05, 0, 0);
    vb_model_free(m);
}

/* kt = G π d⁴ / (32 L); stepped shafts add flexibilities; hollow: d⁴ - d_inner⁴. */
Test(model_io, shaft_stiffness)
{
    vb_error err;
    vb_model *m =
        parse("masses: [{dof: a, J: 1.5}, {dof: b, J: 2.5}, {dof: c, J: 0.5}]\n"
              "springs:\n"
              "  - {between: [a, b], shaft: {G: 79.3e9, d: 0.05, L: 0.4}}\n"
              "  - {between: [b, c], shaft: [{G: 80e9, d: 0.06, L: 0.3},\n"
              "                              {G: 80e9, d: 0.04, L: 0.2, d_inner: 0.01}]}\n",
              &err);
    cr_assert(m, "%s", err.message);
    check_close(m->elements[0].value, 79.3e9 * VB_PI * pow(0.05, 4) / (32 * 0.4), 1e-15, 0);
    double k1 = 80e9 * VB_PI * pow(0.06, 4) / (32 * 0.3);
    double k2 = 80e9 * VB_PI * (pow(0.04, 4) - pow(0.01, 4)) / (32 * 0.2);
    check_close(m->elements[1].value, 1 / (1 / k1 + 1 / k2), 1e-14, 0);
    cr_assert_eq(m->dofs[0].kind, VB_DOF_ROTATION);
    vb_model_free(m);
}

Test(model_io, rayleigh_from_zeta_and_freqs)
{
    vb_error err;
    vb_model *m = parse("masses: [{dof: a, m: 1}]\nsprings: [{between: [ground, a], k: 100}]\n"
                        "damping:\n  rayleigh: {zeta: 0.04, freqs_hz: [1.5, 9.0]}\n",
                        &err);
    cr_assert(m, "%s", err.message);
    double w1 = 2 * VB_PI * 1.5, w2 = 2 * VB_PI * 9.0;
    /* ζ(ω) = α/(2ω) + βω/2 equals 0.04 at both frequencies. */
    check_close(m->damping.alpha / (2 * w1) + m->damping.beta * w1 / 2, 0.04, 1e-14, 0);
    check_close(m->damping.alpha / (2 * w2) + m->damping.beta * w2 / 2, 0.04, 1e-14, 0);
    vb_model_free(m);
}

Test(model_io, massless_node_is_created_and_condensed)
{
    vb_error err;
    vb_model *m = parse("masses: [{dof: x, m: 2}]\n"
                        "springs:\n  - {between: [ground, mid], k: 300}\n"
                        "  - {between: [mid, x], k: 600}\n",
                        &err);
    cr_assert(m, "%s", err.message);
    cr_assert_eq(m->n_dofs, 2);
    vb_system sys;
    cr_assert_eq(vb_model_assemble(m, &sys, &err), 0, "%s", err.message);
    cr_assert_eq(sys.n, 1);
    check_close(sys.K[0], 200.0, 1e-14, 0);
    vb_system_free(&sys);
    vb_model_free(m);
}

/* A massless node hanging between two massless nodes with no path to ground
 * or mass cannot be condensed: a clear singular-matrix error. */
Test(model_io, floating_massless_nodes_singular)
{
    vb_error err;
    vb_model *m = parse("masses: [{dof: x, m: 2}]\n"
                        "springs:\n  - {between: [ground, x], k: 300}\n"
                        "  - {between: [p, q], k: 600}\n  - {between: [q, p], k: 60}\n",
                        &err);
    cr_assert(m, "%s", err.message);
    vb_system sys;
    cr_assert_eq(vb_model_assemble(m, &sys, &err), VB_ESINGULAR);
    cr_assert(strstr(err.message, "massless"), "%s", err.message);
    vb_model_free(m);
}

Test(model_io, error_locations)
{
    vb_error err;
    cr_assert_null(
        parse("masses:\n  - {dof: a, m: 1}\nsprings:\n  - {between: [ground, a], k: 1x}\n", &err));
    cr_assert_eq(err.status, VB_EMODEL);
    cr_assert_eq(err.line, 4);
    cr_assert_str_eq(err.key, "springs[1].k");
    cr_assert_str_eq(err.file, "t.yaml");

    cr_assert_null(parse("masses:\n  - {dof: a, m: 1}\n  - {dof: b, m: [2}\n", &err));
    cr_assert_eq(err.status, VB_EPARSE);
    cr_assert_eq(err.line, 3);
    cr_assert_eq(vb_status_exit_code(err.status), 2);

    cr_assert_null(parse("masses: [{dof: a, m: 1}]\nsprings:\n  - {between: [a], k: 1}\n", &err));
    cr_assert_eq(err.line, 3);
    cr_assert(strstr(err.message, "two ends"), "%s", err.message);
}

Test(model_io, unreadable_file_is_io_error)
{
    vb_model *m = NULL;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_model_read_yaml("/nonexistent/dir/x.yaml", &m, &err), VB_EIO);
    cr_assert_null(m);
    cr_assert_eq(vb_status_exit_code(err.status), 3);
}

Test(model_io, builder_rejects_bad_values)
{
    vb_model *m = vb_model_create("b");
    vb_error err;
    cr_assert_eq(vb_model_add_dof(m, "a", VB_DOF_TRANSLATION, NAN, 0, NULL, &err), VB_EMODEL);
    cr_assert_eq(vb_model_add_dof(m, "ground", VB_DOF_TRANSLATION, 1, 0, NULL, &err), VB_EMODEL);
    cr_assert_eq(vb_model_add_dof(m, "a", VB_DOF_TRANSLATION, 1, 0, NULL, &err), VB_OK);
    cr_assert_eq(vb_model_add_element(m, VB_ELEMENT_SPRING, NULL, 0, 5, 1, 0, 0, &err), VB_EINVAL);
    cr_assert_eq(
        vb_model_add_element(m, VB_ELEMENT_SPRING, NULL, 0, VB_GROUND, INFINITY, 0, 0, &err),
        VB_EMODEL);
    vb_system sys;
    vb_model *empty = vb_model_create(NULL);
    cr_assert_eq(vb_model_assemble(empty, &sys, &err), VB_EMODEL);
    vb_model_free(empty);
    vb_model_free(m);
}

/* 2000-DOF fixed-free chain written as YAML, read, assembled and solved:
 * checks the lowest and highest modes against a uniform-chain closed form
 * (all masses and springs equal). */
Test(model_io, large_model_2000_dofs, .timeout = 120)
{
    size_t n = 2000, cap = n * 160 + 100, len = 0;
    char *text = malloc(cap);
    len += (size_t)snprintf(text + len, cap - len, "name: chain2000\nmasses:\n");
    for (size_t i = 0; i < n; i++)
        len += (size_t)snprintf(text + len, cap - len, "  - {dof: x%zu, m: 2.5}\n", i);
    len += (size_t)snprintf(text + len, cap - len, "springs:\n");
    for (size_t i = 0; i < n; i++) {
        if (i == 0)
            len +=
                (size_t)snprintf(text + len, cap - len, "  - {between: [ground, x0], k: 4.0e6}\n");
        else
            len += (size_t)snprintf(text + len, cap - len,
                                    "  - {between: [x%zu, x%zu], k: 4.0e6}\n", i - 1, i);
    }
    vb_error err;
    vb_model *m = parse(text, &err);
    free(text);
    cr_assert(m, "%s", err.message);
    vb_system sys;
    vb_modes modes;
    cr_assert_eq(vb_model_assemble(m, &sys, &err), 0, "%s", err.message);
    cr_assert_eq(vb_modal_solve(&sys, NULL, &modes, &err), 0, "%s", err.message);
    /* Eigenvalues are accurate to a small multiple of ε·λmax in absolute terms
     * (backward stability of the symmetric eigensolvers), not relatively. */
    double lmax = modes.lambda[n - 1];
    for (size_t j = 1; j <= n; j += 333) {
        double w = 2 * sqrt(4.0e6 / 2.5) * sin((2.0 * j - 1) * VB_PI / (2.0 * (2 * n + 1)));
        check_close(modes.lambda[j - 1], w * w, 0, 100 * 2.2e-16 * lmax);
    }
    double sum = 0;
    for (size_t j = 0; j < n; j++)
        sum += modes.effective_mass[j];
    check_close(sum, 2.5 * n, 1e-9, 0);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(m);
}
