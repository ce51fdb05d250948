/*
 * fuzz_signal_mat.c: MATLAB .mat files (libmatio) as signals (fuzz_signal.h).
 */
#include "fuzz_signal.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_signal(data, size, ".mat");
}
