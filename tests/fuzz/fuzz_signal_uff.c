/*
 * fuzz_signal_uff.c: Universal File Format 58 and 58b as signals (fuzz_signal.h).
 */
#include "fuzz_signal.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_signal(data, size, ".uff");
}
