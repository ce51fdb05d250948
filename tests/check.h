/*
 * check.h: helpers shared by the Criterion tests.
 */
#ifndef VIBRA_TESTS_CHECK_H
#define VIBRA_TESTS_CHECK_H

#include <criterion/criterion.h>
#include <stddef.h>

#include "vibra/modal/modal.h"
#include "vibra/model/system.h"

/* 1 if |got - want| <= atol + rtol |want| (NaN never matches; equal infinities do). */
int check_close_ok(double got, double want, double rtol, double atol);

/* Criterion assertion with got vs want in the message. */
#define check_close(got, want, rtol, atol)                                                         \
    do {                                                                                           \
        double g_ = (got), w_ = (want);                                                            \
        cr_assert(check_close_ok(g_, w_, (rtol), (atol)),                                          \
                  "%s = %.17g, want %.17g (rtol %g, atol %g)", #got, g_, w_, (double)(rtol),       \
                  (double)(atol));                                                                 \
    } while (0)

/* Path of a file under the source tree (static buffer, one call at a time). */
const char *src_path(const char *rel);

/* Write text to a new temporary file; returns its malloc'ed path. */
char *write_temp(const char *text, const char *suffix);

/* The whole file as a malloc'ed NUL-terminated string (asserts it is readable);
 * *len gets its size when len is not NULL. */
char *read_text(const char *path, size_t *len);

/* Read, assemble and solve the model at src_path(rel) with default options,
 * asserting each step succeeds. The caller frees all three. */
void load_modes(const char *rel, vb_model **model, vb_system *sys, vb_modes *modes);

/* Deterministic uniform numbers in [0, 1) (xorshift64*), for seeded random tests. */
double test_rand(unsigned long long *state);

#endif
