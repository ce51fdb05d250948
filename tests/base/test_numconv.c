/*
 * test_numconv.c: vb_numconv_strtod against the C library's strtod and
 * vb_numconv_format against printf's %.17g (vibra/base/numconv.h);
 * vb_numconv_parse (bounded, no NUL) against strtod of the same text.
 *
 * The references are glibc's strtod (correctly rounded for any number of
 * digits) and printf (exact decimal expansion at any precision). Parsing must
 * agree bit for bit, with the same end pointer and the same errno (ERANGE);
 * formatting must read back to the same bits, be no longer than %.17g, and be
 * shortest: one significant digit fewer (%.{k-1}g) no longer reads back.
 * Inputs: random 64-bit patterns (every exponent, subnormals, inf and nan
 * included) written in several layouts, powers of two and ten, the exact
 * decimal halfway points between adjacent doubles (printed from long double,
 * which holds them exactly) and their neighbours one unit in the last of 60
 * digits away, long digit strings, exponent extremes, and a table of odd
 * syntax. Release builds run 2 M random doubles (the shortest check on every
 * 8th, the other layouts on every 64th); debug and sanitizer builds 200 000.
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/numconv.h"

#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG)
#define N_RANDOM 200000
#define N_TIES 2000
#else
#define N_RANDOM 2000000
#define N_TIES 20000
#endif

static uint64_t bits_of(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static double from_bits(uint64_t u)
{
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}

static uint64_t next_u64(unsigned long long *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (uint64_t)(*s * 2685821657736338717ull);
}

/* Parse s both ways: same bits, same end, same errno. */
static void check_parse(const char *s)
{
    char *e1 = NULL, *e2 = NULL;
    errno = 0;
    double want = strtod(s, &e1);
    int err1 = errno;
    errno = 0;
    double got = vb_numconv_strtod(s, &e2);
    int err2 = errno;
    cr_assert(bits_of(got) == bits_of(want),
              "'%.80s': vb_numconv_strtod %.17g (0x%016llx), strtod %.17g (0x%016llx)", s, got,
              (unsigned long long)bits_of(got), want, (unsigned long long)bits_of(want));
    cr_assert(e1 == e2, "'%.80s': end at %td, strtod's at %td", s, e2 - s, e1 - s);
    cr_assert(err1 == err2, "'%.80s': errno %d, strtod's %d", s, err2, err1);
    /* vb_numconv_parse over the same bytes with no NUL after them: a digit
     * follows, which it must not read */
    char buf[1100];
    size_t n = strlen(s);
    if (n + 2 > sizeof buf) return;
    memcpy(buf, s, n);
    buf[n] = '7';
    buf[n + 1] = '\0';
    double got3;
    errno = 0;
    size_t used = vb_numconv_parse(buf, n, &got3);
    int err3 = errno;
    cr_assert(bits_of(got3) == bits_of(want) && used == (size_t)(e1 - s) && err3 == err1,
              "'%.80s': vb_numconv_parse %.17g, %zu bytes, errno %d; strtod %.17g, %td, %d", s,
              got3, used, err3, want, e1 - s, err1);
}

/* Significant digits of a formatted number (before any exponent). */
static int sig_digits(const char *s)
{
    int n = 0, started = 0;
    int trailing_zeros = 0;
    for (; *s && *s != 'e'; s++) {
        if (*s < '0' || *s > '9') continue;
        if (*s != '0') started = 1;
        if (!started) continue;
        n++;
        trailing_zeros = *s == '0' ? trailing_zeros + 1 : 0;
    }
    return n - trailing_zeros;
}

/* Format x: reads back to x, no longer than %.17g, and (when asked) shortest. */
static void check_format_opt(double x, int shortest)
{
    char got[VB_NUMCONV_BUF], ref[64];
    size_t n = vb_numconv_format(x, got);
    int m = snprintf(ref, sizeof ref, "%.17g", x);
    cr_assert(n == strlen(got), "%s: length %zu returned, %zu written", got, n, strlen(got));
    if (!isfinite(x)) {
        cr_assert(strcmp(got, isnan(x) ? "nan" : signbit(x) ? "-inf" : "inf") == 0, "%s", got);
        return;
    }
    cr_assert(n <= (size_t)m, "%s is longer than %%.17g's %s", got, ref);
    char *end = NULL;
    double back = strtod(got, &end);
    cr_assert(*end == '\0' && bits_of(back) == bits_of(x), "%s reads back as %.17g, not %.17g",
              got, back, x);
    int k = sig_digits(got);
    if (shortest && k > 1) {
        char fewer[64];
        snprintf(fewer, sizeof fewer, "%.*g", k - 1, x);
        cr_assert(strtod(fewer, NULL) != x, "%s is not shortest: %s (%d digits) reads back too",
                  got, fewer, k - 1);
    }
}

static void check_format(double x)
{
    check_format_opt(x, 1);
}

/* A random double in several layouts, each parsed both ways, then formatted. */
static void check_random(double x, unsigned long long *s)
{
    char buf[512];
    static const char *const fmts[] = {"%.17g", "%.16g", "%.15g", "%.3g", "%.25e", "%.1e"};
    for (size_t i = 0; i < sizeof fmts / sizeof fmts[0]; i++) {
        snprintf(buf, sizeof buf, fmts[i], x);
        check_parse(buf);
    }
    int prec = (int)(next_u64(s) % 30);
    snprintf(buf, sizeof buf, "%.*e", prec, x);
    check_parse(buf);
    if (fabs(x) < 1e30 && fabs(x) > 1e-30) {
        snprintf(buf, sizeof buf, "%.*f", prec, x);
        check_parse(buf);
    }
    check_format(x);
}

Test(numconv, random_bit_patterns)
{
    unsigned long long s = 0x2385ull * 0x9e3779b97f4a7c15ull;
    for (long i = 0; i < N_RANDOM; i++) {
        uint64_t u = next_u64(&s);
        double x = from_bits(u);
        char buf[64];
        snprintf(buf, sizeof buf, "%.17g", x);
        check_parse(buf);
        check_format_opt(x, i % 8 == 0);
        if (i % 64 == 0) check_random(x, &s);
    }
}

Test(numconv, random_subnormals_and_small_integers)
{
    unsigned long long s = 0x51ull;
    for (long i = 0; i < N_RANDOM / 40; i++) {
        uint64_t u = next_u64(&s);
        double sub = from_bits(u & 0x800fffffffffffffull); /* subnormal (or ±0) */
        check_random(sub, &s);
        double k = (double)(int64_t)(u >> (u & 63)); /* integers of every size */
        check_random(k, &s);
    }
}

Test(numconv, powers_of_two_and_ten)
{
    char buf[64];
    unsigned long long s = 7;
    for (int e = -1074; e <= 1023; e++)
        check_random(ldexp(1.0, e), &s);
    for (int e = -330; e <= 310; e++) {
        snprintf(buf, sizeof buf, "1e%d", e);
        check_parse(buf);
        snprintf(buf, sizeof buf, "-9.999999999999999e%d", e);
        check_parse(buf);
        check_format(strtod(buf, NULL));
    }
}

/* The exact decimal midpoint between x and the next double up, and strings
 * just above and below it (60 significant digits, last one moved). */
static void check_ties_of(double x)
{
    double up = nextafter(x, INFINITY);
    if (!isfinite(up)) return;
    long double mid = ((long double)x + (long double)up) / 2.0L; /* exact: 54 bits */
    char buf[1200];
    snprintf(buf, sizeof buf, "%.800Le", mid); /* glibc prints the exact expansion */
    char *e = strchr(buf, 'e');
    char *last = e - 1;
    while (*last == '0')
        last--;
    char exact[1200];
    snprintf(exact, sizeof exact, "%.*s%s", (int)(last - buf + 1), buf, e);
    check_parse(exact);
    char near[128];
    snprintf(near, sizeof near, "%.60Le", mid);
    check_parse(near);
    snprintf(near, sizeof near, "%.17Le", mid);
    check_parse(near);
    snprintf(near, sizeof near, "%.20Le", mid);
    check_parse(near);
}

Test(numconv, halfway_points)
{
    unsigned long long s = 0x1234567ull;
    for (long i = 0; i < N_TIES; i++) {
        uint64_t u = next_u64(&s);
        double x = from_bits(u & 0x7fffffffffffffffull);
        if (isfinite(x)) check_ties_of(x);
        if (i % 4 == 0) check_ties_of(from_bits(u & 0x000fffffffffffffull)); /* subnormal */
        if (i % 4 == 1) check_ties_of((double)(u >> 10) + 0.5);
    }
}

Test(numconv, known_hard_cases)
{
    static const char *const cases[] = {
        "9007199254740993", "9007199254740992.5", "9007199254740993.0000000001",
        "2.2250738585072011e-308", "2.2250738585072012e-308", "2.2250738585072014e-308",
        "2.225073858507201136057409796709131975934819546351645648e-308",
        "4.9406564584124654e-324", "2.4703282292062327e-324", "2.4703282292062328e-324",
        "2.47032822920623272e-324", "1e-324", "1e-400", "-1e-400", "5e-324", "3e-324",
        "1.7976931348623157e308", "1.7976931348623158e308", "1.7976931348623159e308",
        "1e308", "1e309", "-1e309", "1e400", "1e99999999999999999999", "1e-99999999999999999999",
        "0e999999999", "0.000e-999999", "1.00000000000000011102230246251565404236316680908203125",
        "1.00000000000000011102230246251565404236316680908203124",
        "1.00000000000000011102230246251565404236316680908203126", "7.3177701707893310e+15",
        "123456789012345678901234567890", "0.1", "0.2", "0.3", "1.5e-9", "8.5", "-0", "+0",
        "-0.0e5", "00000000000000000000000000000000001.5", "4503599627370496.5",
        "4503599627370497.5", "1448997445238699", "89255.0e-22", "3.4e38", "1e23", "8.3e-309",
        "179769313486231580793728971405303415079934132710037826936173778980444968292764750946"
        "649017977587207096330286416692887910946555547851940402630657488671505820681908902000708"
        "383676273854845817711531764475730270069855571366959622842914819860834936475292719074168"
        "444365510704342711559699508093042880177904174497791.9999999999999999999999999999999999",
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        check_parse(cases[i]);
        check_format(strtod(cases[i], NULL));
    }
}

Test(numconv, long_digit_strings)
{
    char buf[4200];
    unsigned long long s = 99;
    for (int rep = 0; rep < 300; rep++) {
        size_t nd = 20 + next_u64(&s) % 4000, k = 0;
        if (rep % 3 == 0) buf[k++] = '-';
        if (rep % 2 == 0) {
            buf[k++] = '0';
            buf[k++] = '.';
        }
        for (size_t i = 0; i < nd && k < sizeof buf - 16; i++)
            buf[k++] = (char)('0' + next_u64(&s) % 10);
        snprintf(buf + k, sizeof buf - k, "e%d", (int)(next_u64(&s) % 700) - 350);
        check_parse(buf);
        buf[k] = '\0';
        check_parse(buf);
    }
    /* 0.000...0001 with a thousand zeros, and a thousand nines */
    memset(buf, '0', 1002);
    buf[1] = '.';
    buf[1002] = '1';
    buf[1003] = '\0';
    check_parse(buf);
    memset(buf, '9', 1000);
    buf[1000] = '\0';
    check_parse(buf);
}

Test(numconv, syntax_and_end_pointer)
{
    static const char *const cases[] = {
        "", " ", "+", "-", ".", "+.", "-.", ".5", "5.", "-.5e3", "+.5E-3", "1e", "1e+", "1e-",
        "1e-x", "1ee5", "1.5.3", "1,5", "  12abc", "\t\n\v\f\r 1.5", "+-1", "-+1", "--1", "++1",
        "0x1p3", "0X1.8P+1", "-0x1.fffffffffffffp1023", "0x", "0xg", "0x.8", "inf", "-Infinity",
        "INFx", "infinit", "+inf", "nan", "NaN", "nan(123)", "-nan", "nan(", "nanq", "e5", ".e5",
        "00012", "1E5", "1e0005", "1e+0", "-0e0", "0.", "0", "5 ", "5\n", "5,6", "5;6", "1_000",
        "١", "1.5\xc2\xa0", "12345678901234567890e-20", "0.000000000000000000000000000001",
        "1d5", "1.5f", "1e+308x", "0.0000", "0e1", "-0.000e-0",
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        check_parse(cases[i]);
    char *end = (char *)"x";
    cr_assert(vb_numconv_strtod("2.385", NULL) == 2.385); /* end may be NULL */
    (void)end;
}

Test(numconv, format_layout)
{
    static const struct {
        double x;
        const char *want;
    } cases[] = {
        {0.1, "0.1"},         {1.0, "1"},         {-0.0, "-0"},       {0.0, "0"},
        {1e-5, "1e-05"},      {1e-4, "0.0001"},   {1e16, "10000000000000000"},
        {1e17, "1e+17"},      {2.385, "2.385"},   {5e-324, "5e-324"}, {123.456, "123.456"},
        {1.7976931348623157e308, "1.7976931348623157e+308"},    {1.0 / 3.0, "0.3333333333333333"},
        {-2.5e-300, "-2.5e-300"}, {INFINITY, "inf"}, {-INFINITY, "-inf"}, {NAN, "nan"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char buf[VB_NUMCONV_BUF];
        vb_numconv_format(cases[i].x, buf);
        cr_assert_str_eq(buf, cases[i].want, "%.17g: got %s, want %s", cases[i].x, buf,
                         cases[i].want);
    }
}
