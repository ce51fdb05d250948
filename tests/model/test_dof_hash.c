/*
 * test_dof_hash.c: DOF names looked up by hash (vb_model_find_dof): 100 000
 * names found at their index, misses, duplicates refused with the first line,
 * and the probe counts that make a lookup O(1) (timing-free: the mean number
 * of slots looked at stays near 1 at any size, as linear probing at a load
 * below 1/2 gives, Knuth TAOCP vol. 3 §6.4: (1 + 1/(1-α))/2 <= 1.5 for a hit).
 */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model/dof_hash_internal.h"
#include "vibra/vibra.h"

#define N_BIG 100000

static vb_model *chain_names(size_t n, const char *fmt)
{
    vb_model *m = vb_model_create("hash");
    cr_assert(m);
    for (size_t i = 0; i < n; i++) {
        char name[32];
        snprintf(name, sizeof name, fmt, i);
        long index = -7;
        vb_error err;
        cr_assert_eq(vb_model_add_dof(m, name, VB_DOF_TRANSLATION, 1.5, (long)i + 3, &index, &err),
                     0, "%s", err.message);
        cr_assert_eq(index, (long)i);
    }
    return m;
}

Test(dof_hash, lookups_of_100000_names)
{
    vb_model *m = chain_names(N_BIG, "m%zu");
    double probes = 0;
    size_t worst = 0;
    for (size_t i = 0; i < N_BIG; i++) {
        char name[32];
        snprintf(name, sizeof name, "m%zu", i);
        cr_assert_eq(vb_model_find_dof(m, name), (long)i, "%s", name);
        size_t p = vb_model_dof_probes(m, name);
        probes += (double)p;
        if (p > worst) worst = p;
    }
    double mean = probes / N_BIG;
    cr_assert(mean < 2.0, "mean probes per hit %g", mean);
    cr_assert(worst < 64, "worst probes %zu", worst);
    cr_assert_eq(vb_model_find_dof(m, "m100000"), -1);
    cr_assert_eq(vb_model_find_dof(m, "m"), -1);
    cr_assert_eq(vb_model_find_dof(m, ""), -1);
    cr_assert_eq(vb_model_find_dof(m, "M1"), -1);
    vb_model_free(m);
}

/* The mean probe count does not grow with n (a linear search's would be n/2). */
Test(dof_hash, probes_independent_of_size)
{
    double mean[3];
    size_t sizes[3] = {1000, 10000, 100000};
    for (int s = 0; s < 3; s++) {
        vb_model *m = chain_names(sizes[s], "node/%zu/x");
        double total = 0;
        for (size_t i = 0; i < sizes[s]; i++) {
            char name[32];
            snprintf(name, sizeof name, "node/%zu/x", i);
            total += (double)vb_model_dof_probes(m, name);
        }
        mean[s] = total / (double)sizes[s];
        vb_model_free(m);
    }
    for (int s = 0; s < 3; s++)
        cr_assert(mean[s] >= 1.0 && mean[s] < 2.0, "n = %zu: mean probes %g", sizes[s], mean[s]);
}

Test(dof_hash, duplicates_refused)
{
    vb_model *m = chain_names(5000, "d%zu");
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_model_add_dof(m, "d4321", VB_DOF_TRANSLATION, 2.0, 9999, NULL, &err),
                 VB_EMODEL);
    cr_assert(strstr(err.message, "'d4321' is defined twice (first on line 4324)"), "%s",
              err.message);
    cr_assert_eq(m->n_dofs, 5000);
    /* a refused name leaves the table as it was */
    cr_assert_eq(vb_model_find_dof(m, "d4321"), 4321);
    cr_assert_eq(vb_model_add_dof(m, "d5000", VB_DOF_ROTATION, 0.0, 0, NULL, &err), 0);
    cr_assert_eq(vb_model_find_dof(m, "d5000"), 5000);
    vb_model_free(m);
}

/* A 100 000-DOF YAML chain read whole: names resolve to the masses' DOFs, and
 * the springs' ends to them. */
Test(dof_hash, yaml_chain_100000)
{
    size_t n = N_BIG, cap = 96 * n, len = 0;
    char *text = malloc(cap);
    len += (size_t)snprintf(text + len, cap - len, "masses:\n");
    for (size_t i = 0; i < n; i++)
        len += (size_t)snprintf(text + len, cap - len, "  - {dof: x%zu, m: 1.5}\n", i);
    len += (size_t)snprintf(text + len, cap - len, "springs:\n");
    for (size_t i = 0; i < n; i++)
        len += (size_t)snprintf(text + len, cap - len, "  - {between: [%s%zu, x%zu], k: 2.5e3}\n",
                                i ? "x" : "groun", i ? i - 1 : 0, i);
    /* "groun0" is not ground: patch the first spring to ground */
    char *g = strstr(text, "[groun0,");
    memcpy(g, "[ground,", 8);
    vb_model *m = NULL;
    vb_error err;
    cr_assert_eq(vb_model_parse_yaml(text, len, "chain.yaml", &m, &err), 0, "%s", err.message);
    cr_assert_eq(m->n_dofs, n);
    cr_assert_eq(m->n_elements, n);
    cr_assert_eq(m->elements[0].a, VB_GROUND);
    for (size_t i = 1; i < n; i += 997) {
        cr_assert_eq(m->elements[i].a, (long)i - 1);
        cr_assert_eq(m->elements[i].b, (long)i);
    }
    vb_model_free(m);
    free(text);
}
