/*
 * fuzz_record_text.c: ground-motion records read as text, with format
 * detection (VB_RECORD_AUTO) (fuzz_record.h).
 */
#include "fuzz_record.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_record(data, size, VB_RECORD_AUTO);
}
