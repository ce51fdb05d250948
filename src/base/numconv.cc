/*
 * numconv.cc: the C-callable shim over fast_float (parsing) and {fmt}'s
 * Dragonbox (shortest formatting) behind vibra/base/numconv.h; both
 * header-only, so libvibra gains no run-time dependency.
 *
 * Parsing. The text after the white space and the sign goes to
 * fast_float::from_chars (Eisel-Lemire, exact for any number of digits,
 * round to nearest, ties to even) when it starts like a decimal number
 * (a digit, or '.' and a digit) and is not hexadecimal ("0x"). The span
 * handed to it is bounded by a scan over the characters a decimal number
 * may hold ([0-9.eE+-]), so no strlen runs over a long line. What the fast
 * path does not decide exactly as strtod would goes to the C library's
 * strtod on the original text: a result that is infinite (overflow: ERANGE),
 * subnormal (glibc sets ERANGE), or zero from digits that are not all zero
 * (underflow: ERANGE), and every non-decimal form (inf, nan, hex, no digits).
 * fast_float never sets errno, and strtod leaves errno alone on success, so
 * errno agrees too.
 *
 * Formatting. Dragonbox (fmt::detail::dragonbox::to_decimal, fmt 9) gives
 * the shortest significand s and exponent e with s * 10^e reading back to
 * the same double (the closest such when several have as few digits, which
 * is what makes it exact: proven in Jeon's paper). layout() writes them in
 * %g's layout: positional for exponents -4 <= X < 17, else exponential with
 * a sign and at least two digits, as %.17g chooses, so the text is never
 * longer than %.17g's. {fmt} is compiled header-only into this file
 * (FMT_HEADER_ONLY), hidden like the rest.
 *
 * Compiled without exceptions or RTTI; only vb_numconv_* is exported (the
 * area is built with hidden visibility, inline C++ included).
 */
#include "vibra/base/numconv.h"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <fast_float/fast_float.h>
#define FMT_HEADER_ONLY
#include <fmt/format.h>

namespace {

bool is_digit(char c)
{
    return c >= '0' && c <= '9';
}

/* isspace in the C locale. */
bool is_space(char c)
{
    return c == ' ' || (c >= '\t' && c <= '\r');
}

/* 1 for the characters a decimal number's text may hold: 0-9 . e E + -. */
struct number_chars {
    unsigned char in[256];
    number_chars() : in()
    {
        for (const char *c = "0123456789.eE+-"; *c; c++)
            in[static_cast<unsigned char>(*c)] = 1;
    }
};
const number_chars number_char;

bool is_number_char(char c)
{
    return number_char.in[static_cast<unsigned char>(c)] != 0;
}

/* 1 when [p, e) has a non-zero digit before its exponent. */
bool nonzero_mantissa(const char *p, const char *e)
{
    for (; p < e && *p != 'e' && *p != 'E'; p++)
        if (*p >= '1' && *p <= '9') return true;
    return false;
}

const char digit_pairs[] = "00010203040506070809101112131415161718192021222324252627282930313233"
                          "34353637383940414243444546474849505152535455565758596061626364656667"
                          "6869707172737475767778798081828384858687888990919293949596979899";

/* The n-digit decimal of u < 10^n (1 <= n <= 9) at out, two digits at a time. */
void put_small(char *out, uint32_t u, int n)
{
    int i = n;
    while (i >= 2) {
        uint32_t r = u % 100;
        u /= 100;
        i -= 2;
        std::memcpy(out + i, digit_pairs + 2 * r, 2);
    }
    if (i == 1) out[0] = static_cast<char>('0' + u);
}

/* The n-digit decimal of u (1 <= n <= 17, the most a double's shortest form
 * has) at out: the low 8 digits and the rest each in 32-bit arithmetic,
 * which keeps the chain of divisions short. */
void put_digits(char *out, uint64_t u, int n)
{
    if (n <= 8) {
        put_small(out, static_cast<uint32_t>(u), n);
        return;
    }
    put_small(out, static_cast<uint32_t>(u / 100000000u), n - 8);
    put_small(out + n - 8, static_cast<uint32_t>(u % 100000000u), 8);
}

/* Decimal digits of u >= 1: from its bit length (log10 2 ~ 1233 / 4096), then
 * one comparison with a power of ten. */
int count_digits(uint64_t u)
{
    static const uint64_t pow10[20] = {1ull,
                                       10ull,
                                       100ull,
                                       1000ull,
                                       10000ull,
                                       100000ull,
                                       1000000ull,
                                       10000000ull,
                                       100000000ull,
                                       1000000000ull,
                                       10000000000ull,
                                       100000000000ull,
                                       1000000000000ull,
                                       10000000000000ull,
                                       100000000000000ull,
                                       1000000000000000ull,
                                       10000000000000000ull,
                                       100000000000000000ull,
                                       1000000000000000000ull,
                                       10000000000000000000ull};
    int t = ((64 - __builtin_clzll(u)) * 1233) >> 12;
    return t - (u < pow10[t]) + 1;
}

/* significand * 10^exponent (significand > 0, no trailing zeros) in %g's
 * layout with at most 17 digits: positional for -4 <= X < 17, X the
 * scientific exponent, else d.ddde±XX. Returns the length written. */
size_t layout(char *buf, uint64_t sig, int e)
{
    int n = count_digits(sig), x = n - 1 + e;
    size_t un = static_cast<size_t>(n);
    if (x >= -4 && x < 17) {
        if (x < 0) { /* 0.000ddd: "0." and -x - 1 zeros, then the digits */
            size_t k = static_cast<size_t>(1 - x);
            std::memcpy(buf, "0.0000", 6);
            put_digits(buf + k, sig, n);
            return k + un;
        }
        size_t before = static_cast<size_t>(x) + 1; /* digits before the point */
        if (un <= before) {                         /* an integer: ddd000 */
            put_digits(buf, sig, n);
            std::memset(buf + un, '0', before - un);
            return before;
        }
        put_digits(buf + 1, sig, n); /* ddd.ddd: the digits, the integer part moved left */
        std::memmove(buf, buf + 1, before);
        buf[before] = '.';
        return un + 1;
    }
    put_digits(buf + 1, sig, n); /* d.ddde±XX */
    buf[0] = buf[1];
    size_t k = 1;
    if (n > 1) {
        buf[1] = '.';
        k = un + 1;
    }
    buf[k++] = 'e';
    buf[k++] = x < 0 ? '-' : '+';
    int ax = x < 0 ? -x : x;
    if (ax >= 100) buf[k++] = static_cast<char>('0' + ax / 100);
    buf[k++] = static_cast<char>('0' + ax / 10 % 10);
    buf[k++] = static_cast<char>('0' + ax % 10);
    return k;
}

} // namespace

extern "C" double vb_numconv_strtod(const char *s, char **end)
{
    const char *p = s;
    while (is_space(*p))
        p++;
    bool neg = *p == '-';
    if (*p == '-' || *p == '+') p++;
    bool decimal = is_digit(*p) || (*p == '.' && is_digit(p[1]));
    if (!decimal || (p[0] == '0' && (p[1] == 'x' || p[1] == 'X'))) return std::strtod(s, end);
    const char *last = p;
    while (is_number_char(*last))
        last++;
    double v = 0.0;
    fast_float::from_chars_result r = fast_float::from_chars(p, last, v);
    if (r.ec != std::errc() || r.ptr == p || !std::isfinite(v) ||
        (v != 0.0 && std::fabs(v) <= DBL_MIN) || (v == 0.0 && nonzero_mantissa(p, r.ptr)))
        return std::strtod(s, end);
    if (end) *end = const_cast<char *>(r.ptr);
    return neg ? -v : v;
}

extern "C" size_t vb_numconv_parse(const char *s, size_t n, double *v)
{
    const char *p = s, *e = s + n;
    while (p < e && is_space(*p))
        p++;
    bool neg = p < e && *p == '-';
    if (p < e && (*p == '-' || *p == '+')) p++;
    bool decimal = p < e && (is_digit(*p) || (*p == '.' && p + 1 < e && is_digit(p[1])));
    bool hex = decimal && p[0] == '0' && p + 1 < e && (p[1] == 'x' || p[1] == 'X');
    if (decimal && !hex) { /* from_chars stops at the first character not its */
        double x = 0.0;
        fast_float::from_chars_result r = fast_float::from_chars(p, e, x);
        if (r.ec == std::errc() && r.ptr != p && std::isfinite(x) &&
            !(x != 0.0 && std::fabs(x) <= DBL_MIN) && !(x == 0.0 && nonzero_mantissa(p, r.ptr))) {
            *v = neg ? -x : x;
            return static_cast<size_t>(r.ptr - s);
        }
    }
    /* the C library's strtod needs a NUL: a copy, on the heap only when long */
    char small[1024];
    char *buf = n < sizeof small ? small : static_cast<char *>(std::malloc(n + 1));
    size_t k = n;
    if (!buf) buf = small, k = sizeof small - 1;
    std::memcpy(buf, s, k);
    buf[k] = '\0';
    char *end = nullptr;
    *v = std::strtod(buf, &end);
    size_t used = static_cast<size_t>(end - buf);
    if (buf != small) std::free(buf);
    return used;
}

extern "C" size_t vb_numconv_format(double v, char *buf)
{
    size_t k = 0;
    if (std::signbit(v) && !std::isnan(v)) buf[k++] = '-';
    if (std::isnan(v)) {
        std::memcpy(buf, "nan", 4);
        return 3;
    }
    if (std::isinf(v)) {
        std::memcpy(buf + k, "inf", 4);
        return k + 3;
    }
    if (v == 0.0) {
        buf[k++] = '0';
    } else {
        fmt::detail::dragonbox::decimal_fp<double> dec =
            fmt::detail::dragonbox::to_decimal(std::fabs(v));
        k += layout(buf + k, dec.significand, dec.exponent);
    }
    buf[k] = '\0';
    return k;
}
