/*
 * fuzz_signal_csv.c: CSV and text signals as signals (fuzz_signal.h).
 */
#include "fuzz_signal.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_signal(data, size, ".csv");
}
