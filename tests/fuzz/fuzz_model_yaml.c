/*
 * fuzz_model_yaml.c: the YAML model reader with its loads, initial conditions
 * and damping (vb_model_parse_yaml, vb_loads_parse_yaml), from memory; then
 * the undamped and damped modes of models of up to 12 DOFs.
 *
 * The model is named as if it sat in examples/, so a `table: {file:
 * data/ground-accel.csv}` of the seeds reads a real table.
 */
#include <stdlib.h>

#include "fuzz_common.h"
#include "vibra/io/load_io.h"
#include "vibra/io/model_io.h"
#include "vibra/modal/modal.h"

#define MAX_DOFS 12

static void modes_of(vb_model *model)
{
    vb_system sys;
    vb_error err;
    if (vb_model_assemble(model, &sys, &err)) return;
    if (sys.n > 0 && sys.n <= MAX_DOFS) {
        vb_modes m;
        int s = vb_modal_solve(&sys, NULL, &m, &err);
        fuzz_check_status("vb_modal_solve", s);
        if (s == 0) {
            fuzz_check_finite("modes.lambda", m.lambda, m.n);
            fuzz_check_finite("modes.freq_hz", m.freq_hz, m.n);
            fuzz_check_finite("modes.shape", m.shape, m.n * m.n);
            if (m.damped) fuzz_check_finite("modes.zeta", m.zeta, m.n);
            vb_modes_free(&m);
        }
    }
    vb_system_free(&sys);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *source = VIBRA_SOURCE_DIR "/examples/fuzz-input.yaml";
    vb_model *model = NULL;
    vb_error err;
    int s = vb_model_parse_yaml((const char *)data, size, source, &model, &err);
    fuzz_check_status("vb_model_parse_yaml", s);
    if (s) return 0;
    vb_loads loads;
    s = vb_loads_parse_yaml((const char *)data, size, source, model, &loads, &err);
    fuzz_check_status("vb_loads_parse_yaml", s);
    for (size_t i = 0; s == 0 && i < loads.n; i++) {
        const vb_load *l = &loads.load[i];
        double p[] = {l->amplitude, l->freq_hz, l->phase_rad, l->t0_s,
                      l->t1_s,      l->rate,    l->duration_s};
        fuzz_check_finite("load parameters", p, sizeof p / sizeof p[0]);
        fuzz_check_finite("load table t_s", l->t_s, l->n_samples);
        fuzz_check_finite("load table value", l->value, l->n_samples);
    }
    vb_loads_free(&loads);
    modes_of(model);
    vb_model_free(model);
    return 0;
}
