/*
 * test_json_write.c: the JSON writer's numbers (vibra/write/json.h) read back
 * with the C library's strtod to the same bits, in arrays and as members, at
 * several depths; never longer than %.17g; non-finite values written as null
 * and reported; the document's layout (separators, indent) is unchanged.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/error.h"
#include "vibra/write/json.h"

static uint64_t bits_of(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

/* Random finite doubles: raw bit patterns (all exponents, subnormals) and
 * ordinary magnitudes. */
static double random_finite(unsigned long long *s, long i)
{
    for (;;) {
        *s ^= *s >> 12;
        *s ^= *s << 25;
        *s ^= *s >> 27;
        uint64_t u = *s * 2685821657736338717ull;
        double x;
        memcpy(&x, &u, sizeof x);
        if (i % 2) x = (double)(int64_t)u * 1e-19 * 2.385;
        if (isfinite(x)) return x;
    }
}

Test(json_write, numbers_round_trip)
{
    enum { N = 200000 };
    double *x = malloc(N * sizeof *x);
    unsigned long long s = 0x2385;
    for (long i = 0; i < N; i++)
        x[i] = random_finite(&s, i);
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    vb_json j;
    vb_json_init(&j, f);
    vb_json_object_begin(&j, NULL);
    vb_json_array_begin(&j, "a");
    for (long i = 0; i < N / 2; i++)
        vb_json_number(&j, NULL, x[i]);
    vb_json_array_end(&j);
    vb_json_array_begin(&j, "b");
    for (long i = N / 2; i < N; i++) {
        vb_json_object_begin(&j, NULL);
        vb_json_number(&j, "v", x[i]);
        vb_json_object_end(&j);
    }
    vb_json_array_end(&j);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    cr_assert(vb_json_status(&j) == VB_OK);
    fclose(f);
    /* Every number in the text, in order, reads back to the value given. */
    const char *p = text;
    for (long i = 0; i < N; i++) {
        p += strcspn(p, "-0123456789");
        char *end = NULL;
        double back = strtod(p, &end);
        char ref[64];
        int m = snprintf(ref, sizeof ref, "%.17g", x[i]);
        cr_assert(bits_of(back) == bits_of(x[i]), "value %ld: %.*s reads back as %.17g, not %s",
                  i, (int)(end - p), p, back, ref);
        cr_assert(end - p <= m, "value %ld: %.*s is longer than %s", i, (int)(end - p), p, ref);
        p = end;
    }
    free(text);
    free(x);
}

Test(json_write, layout_and_nonfinite)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    vb_json j;
    vb_json_init(&j, f);
    vb_json_object_begin(&j, NULL);
    vb_json_number(&j, "x", 0.1);
    vb_json_array_begin(&j, "v");
    vb_json_number(&j, NULL, 2.385);
    vb_json_number(&j, NULL, -0.0);
    vb_json_number(&j, NULL, 1e-300);
    vb_json_array_end(&j);
    vb_json_optional(&j, "none", NAN);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    cr_assert(vb_json_status(&j) == VB_OK);
    fclose(f);
    cr_assert_str_eq(text, "{\n  \"x\": 0.1,\n  \"v\": [\n    2.385,\n    -0,\n    1e-300\n  ],\n"
                           "  \"none\": null\n}\n");
    free(text);

    f = open_memstream(&text, &len);
    vb_json_init(&j, f);
    vb_json_array_begin(&j, NULL);
    vb_json_number(&j, NULL, INFINITY);
    vb_json_number(&j, NULL, NAN);
    vb_json_array_end(&j);
    vb_json_finish(&j);
    cr_assert(vb_json_status(&j) == VB_ERANGE);
    fclose(f);
    cr_assert_str_eq(text, "[\n  null,\n  null\n]\n");
    free(text);
}

/* Keys and strings that need escaping, or are longer than the writer's
 * item buffer, take the general path and come out the same as plain ones
 * would: every character escaped as before, nothing lost or reordered. */
Test(json_write, keys_escaped_long_and_deep)
{
    char longkey[601];
    for (int i = 0; i < 600; i++)
        longkey[i] = (char)('a' + i % 26);
    longkey[600] = '\0';
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    vb_json j;
    vb_json_init(&j, f);
    vb_json_object_begin(&j, NULL);
    vb_json_number(&j, "q\"b\\s", 2.385);
    vb_json_number(&j, "tab\tnl\n\x01", -1.5e-7);
    vb_json_number(&j, longkey, 7.0);
    vb_json_string(&j, "k\r", "v\"\x1f");
    vb_json_string(&j, "n", NULL);
    vb_json_integer(&j, "i", -42);
    vb_json_bool(&j, "b", 0);
    vb_json_array_begin(&j, "e");
    vb_json_array_end(&j);
    for (int d = 0; d < VB_JSON_MAX_DEPTH + 2; d++) /* past the depth limit: indent stays bounded */
        vb_json_array_begin(&j, NULL);
    vb_json_number(&j, NULL, 0.1);
    for (int d = 0; d < VB_JSON_MAX_DEPTH + 2; d++)
        vb_json_array_end(&j);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    cr_assert(vb_json_status(&j) == VB_OK);
    fclose(f);
    char want[8192];
    int n = snprintf(want, sizeof want,
                     "{\n  \"q\\\"b\\\\s\": 2.385,\n  \"tab\\tnl\\n\\u0001\": -1.5e-07,\n"
                     "  \"%s\": 7,\n  \"k\\r\": \"v\\\"\\u001f\",\n  \"n\": null,\n"
                     "  \"i\": -42,\n  \"b\": false,\n  \"e\": [],\n",
                     longkey);
    cr_assert(strncmp(text, want, (size_t)n) == 0, "got:\n%.*s\nwant:\n%s", n, text, want);
    /* the deepest number is indented by 2 * (VB_JSON_MAX_DEPTH - 1) spaces */
    const char *deep = strstr(text, "0.1");
    cr_assert(deep != NULL);
    size_t spaces = 0;
    while (deep - (ptrdiff_t)spaces - 1 >= text && deep[-(ptrdiff_t)spaces - 1] == ' ')
        spaces++;
    cr_assert(spaces == 2 * (VB_JSON_MAX_DEPTH - 1), "%zu spaces", spaces);
    free(text);
}
