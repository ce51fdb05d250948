/*
 * fuzz_frfset_csv.c: one FRF from the CSV of vibra frf / frf-estimate (fuzz_frfset.h).
 */
#include "fuzz_frfset.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_frfset(data, size, ".csv");
}
