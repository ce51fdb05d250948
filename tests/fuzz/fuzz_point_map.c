/*
 * fuzz_point_map.c: the correlation point map (vibra/io/point_map.h) through a
 * temporary file, against a fixed three-mass model. It must refuse or accept
 * without a crash, a leak or an undocumented status; a map it accepts keeps
 * the header's promises: at least one entry, each with a measured DOF name, a
 * model DOF index inside the model, a sign of +1 or -1, and no measured or
 * model DOF twice.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "vibra/io/model_io.h"
#include "vibra/io/point_map.h"

static const char MODEL[] = "name: chain\n"
                            "masses:\n"
                            "  - {dof: m1, m: 2}\n"
                            "  - {dof: m2, m: 1.5}\n"
                            "  - {dof: m3, m: 1}\n"
                            "springs:\n"
                            "  - {between: [ground, m1], k: 9e3}\n"
                            "  - {between: [m1, m2], k: 7e3}\n"
                            "  - {between: [m2, m3], k: 5e3}\n";

static void bug(const char *what)
{
    fprintf(stderr, "fuzz: point map accepted with %s\n", what);
    abort();
}

static vb_model *model(void)
{
    static vb_model *m;
    vb_error err;
    if (!m && vb_model_parse_yaml(MODEL, sizeof MODEL - 1, "chain.yaml", &m, &err)) {
        fprintf(stderr, "fuzz: the fixed model does not parse: %s\n", err.message);
        abort();
    }
    return m;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const vb_model *mdl = model();
    const char *path = fuzz_temp_file(data, size, ".yaml");
    vb_point_map map;
    vb_error err;
    int s = vb_point_map_read(path, mdl, &map, &err);
    fuzz_check_status("vb_point_map_read", s);
    if (s) {
        if (s != VB_EIO && s != VB_EPARSE && s != VB_EMODEL && s != VB_ENOMEM)
            bug("an undocumented status");
        return 0;
    }
    if (map.n == 0) bug("no entry");
    for (size_t i = 0; i < map.n; i++) {
        const vb_point_map_entry *e = &map.entry[i];
        if (!e->dof || !e->dof[0]) bug("an empty measured DOF");
        if (e->model_dof >= 3) bug("a model DOF outside the model");
        if (e->sign != 1.0 && e->sign != -1.0) bug("a sign other than +-1");
        for (size_t j = 0; j < i; j++)
            if (strcmp(e->dof, map.entry[j].dof) == 0 || e->model_dof == map.entry[j].model_dof)
                bug("a DOF twice");
    }
    vb_point_map_free(&map);
    return 0;
}
