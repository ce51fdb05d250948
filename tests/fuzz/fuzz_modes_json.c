/*
 * fuzz_modes_json.c: the identified-modes JSON reader (vibra/io/modes_json_io.h)
 * through a temporary file. It must refuse or accept without a crash, a leak or
 * an undocumented status; modes it accepts keep the header's promises: at
 * least one DOF, every DOF named, every frequency finite and > 0, every shape
 * component finite.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz_common.h"
#include "vibra/io/modes_json_io.h"

static void bug(const char *what)
{
    fprintf(stderr, "fuzz: modes JSON accepted with %s\n", what);
    abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_temp_file(data, size, ".json");
    vb_id_modes m;
    vb_error err;
    int s = vb_id_modes_read(path, &m, &err);
    fuzz_check_status("vb_id_modes_read", s);
    if (s) {
        if (s != VB_EIO && s != VB_EPARSE && s != VB_EMODEL && s != VB_ENOMEM)
            bug("an undocumented status");
        return 0;
    }
    if (m.n_dofs == 0) bug("no DOF");
    for (size_t d = 0; d < m.n_dofs; d++)
        if (!m.dofs[d]) bug("a DOF without a name");
    for (size_t i = 0; i < m.n_modes; i++) {
        if (!(m.mode[i].freq_hz > 0) || !isfinite(m.mode[i].freq_hz)) bug("a bad frequency");
        fuzz_check_finite("shape re", m.mode[i].shape_re, m.n_dofs);
        fuzz_check_finite("shape im", m.mode[i].shape_im, m.n_dofs);
    }
    vb_id_modes_free(&m);
    return 0;
}
