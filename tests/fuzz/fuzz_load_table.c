/*
 * fuzz_load_table.c: two-column load tables (vb_table_read_csv) through a
 * temporary file; times must come back finite and strictly increasing.
 */
#include <stdio.h>
#include <stdlib.h>

#include "fuzz_common.h"
#include "vibra/io/load_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_temp_file(data, size, ".csv");
    double *t = NULL, *v = NULL;
    size_t n = 0;
    vb_error err;
    int s = vb_table_read_csv(path, &t, &v, &n, &err);
    fuzz_check_status("vb_table_read_csv", s);
    if (s == 0) {
        fuzz_check_finite("table t_s", t, n);
        fuzz_check_finite("table value", v, n);
        for (size_t i = 1; i < n; i++)
            if (!(t[i] > t[i - 1])) {
                fprintf(stderr, "fuzz: table time %zu does not increase\n", i + 1);
                abort();
            }
    }
    free(t);
    free(v);
    return 0;
}
