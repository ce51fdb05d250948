/*
 * fuzz_record_esm.c: ground-motion records read as ESM (fuzz_record.h).
 */
#include "fuzz_record.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_record(data, size, VB_RECORD_ESM);
}
