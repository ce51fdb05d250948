/*
 * correlate_write.c: a test-analysis correlation as a table and as JSON
 * (vibra/write/correlate_write.h).
 */
#include <math.h>

#include "write/finite_impl.h"
#include "vibra/write/correlate_write.h"
#include "vibra/write/json.h"

static int all_finite(const vb_correlate_labels *l, const vb_correlation *c)
{
    return vb_write_finite(c->n_test * c->n_model, c->mac) &&
           vb_write_finite(c->n_test, c->freq_diff_pct) && vb_write_finite(c->n_dofs, c->comac) &&
           vb_write_finite(c->n_test, l->test_freq_hz) &&
           vb_write_finite(c->n_model, l->model_freq_hz);
}

int vb_correlate_write_table(FILE *out, const vb_correlate_labels *l, const vb_correlation *c)
{
    if (!all_finite(l, c)) return VB_ERANGE;
    fprintf(out, "# %s against %s: %zu test modes, %zu model modes, %zu DOFs\n", l->test,
            l->model, c->n_test, c->n_model, c->n_dofs);
    fprintf(out, "%4s %12s %6s %12s %10s %8s\n", "test", "test_hz", "model", "model_hz",
            "diff_%", "mac");
    for (size_t i = 0; i < c->n_test; i++) {
        size_t j = c->pair[i];
        fprintf(out, "%4zu %12.6g %6zu %12.6g %+10.3f %8.4f%s\n", i + 1, l->test_freq_hz[i],
                l->model_mode[j], l->model_freq_hz[j], c->freq_diff_pct[i], c->pair_mac[i],
                c->shared[i] ? "  shared" : "");
    }
    fprintf(out, "\nMAC (test rows, model columns)\n%4s", "");
    for (size_t j = 0; j < c->n_model; j++)
        fprintf(out, " %7zu", l->model_mode[j]);
    fprintf(out, "\n");
    for (size_t i = 0; i < c->n_test; i++) {
        fprintf(out, "%4zu", i + 1);
        for (size_t j = 0; j < c->n_model; j++)
            fprintf(out, " %7.4f", c->mac[i * c->n_model + j]);
        fprintf(out, "\n");
    }
    fprintf(out, "\nCOMAC over %zu pairs\n%-16s %-16s %5s %8s\n", c->n_comac_pairs, "dof",
            "model_dof", "sign", "comac");
    for (size_t k = 0; k < c->n_dofs; k++)
        fprintf(out, "%-16s %-16s %+5.0f %8.4f\n", l->dof[k], l->model_dof[k], l->sign[k],
                c->comac[k]);
    return ferror(out) ? VB_EIO : VB_OK;
}

int vb_correlate_write_json(FILE *out, const vb_correlate_labels *l, const vb_correlation *c)
{
    if (!all_finite(l, c)) return VB_ERANGE;
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "model", l->model);
    vb_json_string(&j, "test", l->test);
    vb_json_array_begin(&j, "dofs");
    for (size_t k = 0; k < c->n_dofs; k++) {
        vb_json_object_begin(&j, NULL);
        vb_json_string(&j, "dof", l->dof[k]);
        vb_json_string(&j, "model_dof", l->model_dof[k]);
        vb_json_integer(&j, "sign", l->sign[k] < 0 ? -1 : 1);
        vb_json_number(&j, "comac", c->comac[k]);
        vb_json_object_end(&j);
    }
    vb_json_array_end(&j);
    vb_json_array_begin(&j, "model_modes");
    for (size_t m = 0; m < c->n_model; m++) {
        vb_json_object_begin(&j, NULL);
        vb_json_integer(&j, "mode", (long long)l->model_mode[m]);
        vb_json_number(&j, "freq_hz", l->model_freq_hz[m]);
        vb_json_object_end(&j);
    }
    vb_json_array_end(&j);
    vb_json_array_begin(&j, "pairs");
    for (size_t i = 0; i < c->n_test; i++) {
        size_t m = c->pair[i];
        vb_json_object_begin(&j, NULL);
        vb_json_integer(&j, "test_mode", (long long)i + 1);
        vb_json_integer(&j, "model_mode", (long long)l->model_mode[m]);
        vb_json_number(&j, "test_freq_hz", l->test_freq_hz[i]);
        vb_json_number(&j, "model_freq_hz", l->model_freq_hz[m]);
        vb_json_number(&j, "freq_diff_pct", c->freq_diff_pct[i]);
        vb_json_number(&j, "mac", c->pair_mac[i]);
        vb_json_bool(&j, "shared", c->shared[i]);
        vb_json_object_end(&j);
    }
    vb_json_array_end(&j);
    vb_json_array_begin(&j, "mac");
    for (size_t i = 0; i < c->n_test; i++) {
        vb_json_array_begin(&j, NULL);
        for (size_t m = 0; m < c->n_model; m++)
            vb_json_number(&j, NULL, c->mac[i * c->n_model + m]);
        vb_json_array_end(&j);
    }
    vb_json_array_end(&j);
    vb_json_integer(&j, "comac_pairs", (long long)c->n_comac_pairs);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}
