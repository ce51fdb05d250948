/*
 * fuzz_geometry.c: test geometry from UFF datasets 15 / 2411 / 82 and, when
 * the input's first byte is not a space or '-', from YAML
 * (vibra/io/geometry_io.h); every coordinate checked finite and every line
 * index inside the point list.
 */
#include <stdlib.h>

#include "fuzz_common.h"
#include "vibra/io/geometry_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int uff = size == 0 || data[0] == ' ' || data[0] == '-';
    const char *path = fuzz_temp_file(data, size, uff ? ".uff" : ".yaml");
    vb_geometry *g = NULL;
    vb_error err;
    int st = vb_geometry_read(path, &g, &err);
    fuzz_check_status("vb_geometry_read", st);
    if (st) return 0;
    fuzz_check_finite("geometry.xyz", g->xyz, 3 * g->n_points);
    for (size_t l = 0; l < 2 * g->n_lines; l++)
        if (g->line[l] >= g->n_points) abort();
    vb_geometry_free(g);
    return 0;
}
