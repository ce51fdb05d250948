/*
 * numconv.cc: the C-callable shim over fast_float (parsing) and
 * double-conversion (shortest formatting) behind vibra/base/numconv.h.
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
 * Formatting. double-conversion's ToShortest (Grisu3, with a bignum fallback
 * when Grisu3 cannot decide) gives the fewest digits that read back to the
 * same double; the converter's layout is set to %g's: positional for
 * exponents -4 <= X < 17, else exponential with a sign and at least two
 * digits.
 *
 * Compiled without exceptions or RTTI; only vb_numconv_* is exported (the
 * area is built with hidden visibility, inline C++ included).
 */
#include "vibra/base/numconv.h"

#include <cfloat>
#include <cmath>
#include <cstdlib>

#include <double-conversion/double-conversion.h>
#include <fast_float/fast_float.h>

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

const double_conversion::DoubleToStringConverter shortest(
    double_conversion::DoubleToStringConverter::EMIT_POSITIVE_EXPONENT_SIGN, "inf", "nan", 'e',
    -4, 17, 0, 0, 2);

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

extern "C" size_t vb_numconv_format(double v, char *buf)
{
    double_conversion::StringBuilder sb(buf, VB_NUMCONV_BUF);
    shortest.ToShortest(v, &sb);
    size_t n = static_cast<size_t>(sb.position());
    sb.Finalize();
    return n;
}
