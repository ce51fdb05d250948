/*
 * fuzz_common.h: what the libFuzzer harnesses of tests/fuzz/ share.
 *
 * Each fuzz_<target>.c defines LLVMFuzzerTestOneInput: it hands the bytes to
 * one library reader (from memory where the reader has a memory entry point,
 * else through a temporary file with the extension the reader expects), and on
 * a small successful result runs the next stage (modes of a model, a response
 * spectrum of a record, a spectrum of a signal). A reader or stage that
 * reports success with a NaN or an infinity in its result is a bug: the
 * harness prints what and aborts, so libFuzzer (or tests/fuzz/replay.c)
 * reports the input.
 */
#ifndef VIBRA_FUZZ_COMMON_H
#define VIBRA_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Write data to this process's temporary file ending in suffix (one file per
 * suffix, in $TMPDIR, else /dev/shm, else /tmp; rewritten for every input,
 * removed at exit) and return its path.
 * Aborts if the file cannot be written: the harness could test nothing. */
const char *fuzz_temp_file(const uint8_t *data, size_t size, const char *suffix);

/* Largest |x[i]| of x[0..n) (0 for n = 0). */
double fuzz_max_abs(const double *x, size_t n);

/* The next stages (response spectra, spectra) square their inputs: above this
 * magnitude a finite input can overflow them. That is the analysis' own
 * concern (see docs/fuzzing.md, known findings), not the readers', so the
 * harnesses run a next stage only on inputs below it. */
#define FUZZ_NEXT_STAGE_MAX 1e150

/* Abort with a message naming what unless x[0..n) are all finite. */
void fuzz_check_finite(const char *what, const double *x, size_t n);

/* Abort with a message when a reader returned VB_OK but left an error message
 * or returned a status outside the vb_status list. */
void fuzz_check_status(const char *what, int status);

#endif
