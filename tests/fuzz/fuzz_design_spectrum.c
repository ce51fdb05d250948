/*
 * fuzz_design_spectrum.c: design-spectrum CSV (vb_design_spectrum_read) for a
 * single damping and for 5 %, through a temporary file.
 */
#include <stdlib.h>

#include "fuzz_common.h"
#include "vibra/io/spectrum_read.h"
#include "vibra/spectra/rsa.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_temp_file(data, size, ".csv");
    static const double zetas[] = {-1, 0.05};
    for (int i = 0; i < 2; i++) {
        double *t = NULL, *a = NULL;
        size_t n = 0;
        vb_error err;
        int s = vb_design_spectrum_read(path, zetas[i], &t, &a, &n, &err);
        fuzz_check_status("vb_design_spectrum_read", s);
        if (s == 0) {
            fuzz_check_finite("design spectrum period_s", t, n);
            fuzz_check_finite("design spectrum psa_m_s2", a, n);
        }
        free(t);
        free(a);
    }
    return 0;
}
