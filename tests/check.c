/*
 * check.c: helpers shared by the Criterion tests.
 */
#define _POSIX_C_SOURCE 200809L
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "vibra/io/model_io.h"

int check_close_ok(double got, double want, double rtol, double atol)
{
    if (isnan(got) || isnan(want)) return 0;
    if (isinf(got) || isinf(want)) return got == want;
    return fabs(got - want) <= atol + rtol * fabs(want);
}

const char *src_path(const char *rel)
{
    static char buf[4096];
    snprintf(buf, sizeof buf, "%s/%s", VIBRA_SOURCE_DIR, rel);
    return buf;
}

char *write_temp(const char *text, const char *suffix)
{
    char tmpl[] = "/tmp/vibra-test-XXXXXX";
    int fd = mkstemp(tmpl);
    if (fd < 0) return NULL;
    close(fd);
    size_t n = strlen(tmpl) + strlen(suffix) + 1;
    char *path = malloc(n);
    snprintf(path, n, "%s%s", tmpl, suffix);
    rename(tmpl, path);
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    return path;
}

char *read_text(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    cr_assert(f, "cannot open %s", path);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    cr_assert(buf && fread(buf, 1, (size_t)n, f) == (size_t)n, "cannot read %s", path);
    buf[n] = '\0';
    fclose(f);
    if (len) *len = (size_t)n;
    return buf;
}

void load_modes(const char *rel, vb_model **model, vb_system *sys, vb_modes *modes)
{
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_model_read_yaml(src_path(rel), model, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_model_assemble(*model, sys, &err), VB_OK, "%s", err.message);
    cr_assert_eq(vb_modal_solve(sys, NULL, modes, &err), VB_OK, "%s", err.message);
}

double test_rand(unsigned long long *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
}
