/*
 * fuzz_record_at2.c: ground-motion records read as AT2 (fuzz_record.h).
 */
#include "fuzz_record.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_record(data, size, VB_RECORD_AT2);
}
