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
