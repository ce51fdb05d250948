/*
 * fuzz_frfset_uff.c: FRF sets from UFF 58 / 58b records (fuzz_frfset.h).
 */
#include "fuzz_frfset.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_frfset(data, size, ".uff");
}
