/*
 * fuzz_common.c: temporary files and result checks for the fuzz harnesses
 * (fuzz_common.h).
 */
#define _GNU_SOURCE
#include "fuzz_common.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "vibra/base/error.h"

#define MAX_SUFFIXES 4

static struct {
    char suffix[16];
    char path[512];
} temps[MAX_SUFFIXES];
static int n_temps;

static void remove_temps(void)
{
    for (int i = 0; i < n_temps; i++)
        unlink(temps[i].path);
}

static const char *temp_path(const char *suffix)
{
    for (int i = 0; i < n_temps; i++)
        if (strcmp(temps[i].suffix, suffix) == 0) return temps[i].path;
    if (n_temps == MAX_SUFFIXES) abort();
    const char *dir = getenv("TMPDIR");
    if (!dir || !*dir) dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp"; /* in memory */
    snprintf(temps[n_temps].path, sizeof temps[n_temps].path, "%s/vibra-fuzz-XXXXXX%s", dir,
             suffix);
    int fd = mkstemps(temps[n_temps].path, (int)strlen(suffix));
    if (fd < 0) {
        perror("fuzz: mkstemps");
        abort();
    }
    close(fd);
    snprintf(temps[n_temps].suffix, sizeof temps[n_temps].suffix, "%s", suffix);
    if (n_temps++ == 0) atexit(remove_temps);
    return temps[n_temps - 1].path;
}

const char *fuzz_temp_file(const uint8_t *data, size_t size, const char *suffix)
{
    const char *path = temp_path(suffix);
    FILE *f = fopen(path, "wb");
    if (!f || (size && fwrite(data, 1, size, f) != size) || fclose(f)) {
        perror("fuzz: writing the temporary file");
        abort();
    }
    return path;
}

double fuzz_max_abs(const double *x, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        if (fabs(x[i]) > m) m = fabs(x[i]);
    return m;
}

void fuzz_check_finite(const char *what, const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i])) {
            fprintf(stderr, "fuzz: %s[%zu] = %g reported as success\n", what, i, x[i]);
            abort();
        }
}

void fuzz_check_status(const char *what, int status)
{
    if (status > 0 || status < VB_ERANGE) {
        fprintf(stderr, "fuzz: %s returned status %d, not a vb_status\n", what, status);
        abort();
    }
}
