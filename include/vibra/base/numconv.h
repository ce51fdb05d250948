/*
 * vibra/base/numconv.h: numbers to and from text, exactly and fast.
 *
 * Every reader and writer of vibra turns text into doubles and back; for a
 * file of 15 M samples or a JSON result of 4 M numbers this conversion is most
 * of the time spent. These functions do it at memory speed without giving
 * up exactness:
 *
 *   vb_numconv_strtod   strtod's contract, bit for bit: the same value, the
 *                       same end pointer, errno = ERANGE in the same cases
 *                       (overflow to ±HUGE_VAL, underflow to a subnormal or
 *                       zero), leading white space skipped, an optional sign,
 *                       decimal digits with an optional point and exponent,
 *                       "inf", "infinity", "nan", "nan(...)" in any case and
 *                       hexadecimal floats ("0x1.8p3"). The decimal point is
 *                       '.' whatever the locale (the C locale's strtod, which
 *                       is what vibra has always run in). Decimal input is
 *                       rounded to nearest, ties to even, for any number of
 *                       digits (Eisel-Lemire with a big-integer fallback,
 *                       fast_float); the rest goes to the C library's strtod.
 *
 *   vb_numconv_format   the shortest decimal string that reads back (with
 *                       strtod or vb_numconv_strtod) to the same double, in
 *                       %g's layout: positional for decimal exponents -4..16,
 *                       else d.ddde±XX with at least two exponent digits, as
 *                       %.17g chooses, so it is never longer than %.17g
 *                       (0.1 is "0.1" where %.17g writes
 *                       "0.10000000000000001"). -0 is "-0"; a non-finite
 *                       value is written "inf", "-inf" or "nan" as printf
 *                       does (writers refuse those before they get here).
 *                       Dragonbox (J. Jeon, "Dragonbox: a new floating-point
 *                       binary-to-decimal conversion algorithm", 2020; the
 *                       implementation of {fmt}, header-only).
 *
 * All are thread-safe and allocate nothing (but see vb_numconv_parse).
 *
 * Validated (tests/base/test_numconv.c) against the C library's strtod and
 * printf("%.17g") on millions of random bit patterns (subnormals included),
 * powers of two and ten, the decimal halfway points between adjacent doubles,
 * long digit strings and exponent extremes: parse equal to strtod bit for bit
 * with the same end pointer and ERANGE; format then parse returns the same bits
 * and is never longer than %.17g.
 */
#ifndef VIBRA_BASE_NUMCONV_H
#define VIBRA_BASE_NUMCONV_H

#include <stddef.h>

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Bytes a vb_numconv_format buffer needs (the longest output, NUL included). */
#define VB_NUMCONV_BUF 32

/* strtod(s, end) exactly (see above); end may be NULL. */
double vb_numconv_strtod(const char *s, char **end);

/* The number at the start of s[0..n) (no NUL needed): what strtod would
 * read if s[n] were '\0' (same value, same errno), into *v; returns the bytes
 * it took, 0 when s holds no number (then *v = 0). Decimal text of any length
 * is exact. The forms strtod alone decides (inf, nan, hex, over- and
 * underflow) go to it through a copy, on the heap when longer than 1023
 * bytes (if that allocation fails, only the first 1023 are read). */
size_t vb_numconv_parse(const char *s, size_t n, double *v);

/* Shortest round-trip text of v into buf[VB_NUMCONV_BUF], NUL-terminated;
 * returns its length (at most 24). */
size_t vb_numconv_format(double v, char *buf);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
