/*
 * fuzz_signal_wav.c: WAV files (libsndfile) as signals (fuzz_signal.h).
 */
#include "fuzz_signal.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_signal(data, size, ".wav");
}
