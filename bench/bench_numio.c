/*
 * bench_numio.c: number text at disk speed (issue 15, item 5).
 *
 *   bench_numio gen-csv FILE N   write N samples "%.5f" (normal, sd 0.5) under
 *                                a header acc_m_s2: the 127 MB / 15 M test file
 *   bench_numio csv FILE         vibra's signal reader alone over FILE (open,
 *                                read every frame, close): seconds and MB/s
 *   bench_numio rates            raw calls: strtod vs vb_numconv_strtod,
 *                                snprintf %.17g vs vb_numconv_format (ns per
 *                                number), and the JSON writer over 4 M numbers
 *                                (a 2000-DOF mode-shape array) with %.17g (the
 *                                writer before) vs now, into /dev/null; and
 *                                the same numbers as object members keyed
 *                                m1..m2000 (the "shape" objects of `modes
 *                                --format json`), the writer before (one
 *                                stdio call per piece, %.17g) vs now
 *
 * Prints "name seconds rate" lines (best of --repeat R runs, default 3) and
 * the CPU line; bench/numio.sh adds `vibra levels`, pandas and the ratios.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "bench_cpu.h"
#include "vibra/base/numconv.h"
#include "vibra/io/signal_io.h"
#include "vibra/write/json.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static unsigned long long rng = 0x2385;
static double uniform(void)
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return (double)((rng * 2685821657736338717ull) >> 11) * 0x1p-53;
}

static double normal(void)
{
    double u = uniform(), v = uniform();
    return sqrt(-2.0 * log(u + 1e-300)) * cos(6.283185307179586 * v);
}

static int gen_csv(const char *path, long n)
{
    FILE *f = fopen(path, "w");
    if (!f) return 1;
    fputs("acc_m_s2\n", f);
    for (long i = 0; i < n; i++)
        fprintf(f, "%.5f\n", 0.5 * normal());
    return fclose(f) != 0;
}

static int read_csv(const char *path, int repeat)
{
    struct stat st;
    if (stat(path, &st)) return 1;
    double best = 1e30, sum = 0;
    size_t total = 0;
    double *frames = malloc(65536 * sizeof *frames);
    for (int r = 0; r < repeat; r++) {
        double t0 = now();
        vb_signal_read_opts o = vb_signal_read_opts_default();
        o.fs_hz = 1000.0;
        vb_signal_reader *rd = NULL;
        vb_error err;
        vb_error_clear(&err);
        if (vb_signal_reader_open(path, &o, &rd, &err)) {
            fprintf(stderr, "bench_numio: %s\n", err.message);
            return 1;
        }
        size_t got = 0;
        total = 0;
        sum = 0;
        do {
            if (vb_signal_reader_read(rd, 65536, frames, &got, &err)) {
                fprintf(stderr, "bench_numio: %s\n", err.message);
                return 1;
            }
            for (size_t i = 0; i < got; i++)
                sum += frames[i];
            total += got;
        } while (got > 0);
        vb_signal_reader_close(rd);
        double t = now() - t0;
        if (t < best) best = t;
    }
    free(frames);
    printf("vibra_reader %.4f %.1f MB/s (%zu samples, %.1f MB, check %.6g)\n", best,
           (double)st.st_size / best / 1e6, total, (double)st.st_size / 1e6, sum);
    return 0;
}

static char keys[2000][8]; /* m1..m2000, the members' keys */

/* The JSON writer before: the same layout with fprintf("%.17g") per number;
 * keyed, each object member's separator, indent, quoted key and ": " in its
 * own stdio call, as the old item_start + write_string did. */
static void json_17g(FILE *f, size_t n, const double *x, int keyed)
{
    fputs(keyed ? "{\n  \"shape\": {" : "{\n  \"shape\": [", f);
    for (size_t i = 0; i < n; i++) {
        if (i) fputc(',', f);
        fwrite("\n    ", 1, 5, f);
        if (keyed) {
            const char *key = keys[i % 2000];
            fputc('"', f);
            fwrite(key, 1, strcspn(key, "\"\\\n"), f);
            fputc('"', f);
            fwrite(": ", 1, 2, f);
        }
        fprintf(f, "%.17g", x[i]);
    }
    fputs(keyed ? "\n  }\n}\n" : "\n  ]\n}\n", f);
}

/* The same documents through vibra's writer. */
static void json_now(FILE *f, size_t n, const double *x, int keyed)
{
    vb_json j;
    vb_json_init(&j, f);
    vb_json_object_begin(&j, NULL);
    if (keyed)
        vb_json_object_begin(&j, "shape");
    else
        vb_json_array_begin(&j, "shape");
    for (size_t i = 0; i < n; i++)
        vb_json_number(&j, keyed ? keys[i % 2000] : NULL, x[i]);
    if (keyed)
        vb_json_object_end(&j);
    else
        vb_json_array_end(&j);
    vb_json_object_end(&j);
    vb_json_finish(&j);
}

static int rates(int repeat)
{
    enum { N = 2000000, NJ = 4000000 };
    double *x = malloc(NJ * sizeof *x);
    char *text = malloc((size_t)N * 32);
    char **at = malloc(N * sizeof *at);
    for (size_t i = 0; i < NJ; i++) /* mode-shape-like values: mixed magnitudes */
        x[i] = normal() * pow(10.0, floor(6 * uniform()) - 4);
    for (int k = 0; k < 2000; k++)
        snprintf(keys[k], sizeof keys[k], "m%d", k + 1);
    char *p = text;
    for (size_t i = 0; i < N; i++) {
        at[i] = p;
        p += snprintf(p, 32, "%.17g", x[i]) + 1;
    }
    double best[8] = {1e30, 1e30, 1e30, 1e30, 1e30, 1e30, 1e30, 1e30}, sink = 0;
    char buf[64];
    FILE *null = fopen("/dev/null", "w");
    for (int r = 0; r < repeat; r++) {
        double t0 = now();
        for (size_t i = 0; i < N; i++)
            sink += strtod(at[i], NULL);
        double t1 = now();
        for (size_t i = 0; i < N; i++)
            sink += vb_numconv_strtod(at[i], NULL);
        double t2 = now();
        for (size_t i = 0; i < N; i++)
            sink += snprintf(buf, sizeof buf, "%.17g", x[i]);
        double t3 = now();
        for (size_t i = 0; i < N; i++)
            sink += (double)vb_numconv_format(x[i], buf);
        double t4 = now();
        json_17g(null, NJ, x, 0);
        fflush(null);
        double t5 = now();
        json_now(null, NJ, x, 0);
        fflush(null);
        double t6 = now();
        json_17g(null, NJ, x, 1);
        fflush(null);
        double t7 = now();
        json_now(null, NJ, x, 1);
        fflush(null);
        double t8 = now();
        double t[8] = {t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4, t6 - t5, t7 - t6, t8 - t7};
        for (int k = 0; k < 8; k++)
            if (t[k] < best[k]) best[k] = t[k];
    }
    printf("parse_strtod %.4f %.1f ns/number\n", best[0], 1e9 * best[0] / N);
    printf("parse_numconv %.4f %.1f ns/number\n", best[1], 1e9 * best[1] / N);
    printf("format_printf17g %.4f %.1f ns/number\n", best[2], 1e9 * best[2] / N);
    printf("format_numconv %.4f %.1f ns/number\n", best[3], 1e9 * best[3] / N);
    printf("json_17g %.4f %.1f ns/number (4 M numbers)\n", best[4], 1e9 * best[4] / NJ);
    printf("json_numconv %.4f %.1f ns/number (4 M numbers)\n", best[5], 1e9 * best[5] / NJ);
    printf("json_members_17g %.4f %.1f ns/member (4 M keyed numbers)\n", best[6], 1e9 * best[6] / NJ);
    printf("json_members_now %.4f %.1f ns/member (4 M keyed numbers)\n", best[7], 1e9 * best[7] / NJ);
    printf("ratio parse strtod/numconv %.2f, format printf/numconv %.2f, json before/now %.2f, "
           "json members before/now %.2f (aim >= 3)\n",
           best[0] / best[1], best[2] / best[3], best[4] / best[5], best[6] / best[7]);
    fprintf(null, "%g", sink);
    fclose(null);
    free(x), free(text), free(at);
    return 0;
}

int main(int argc, char **argv)
{
    int repeat = 3;
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], "--repeat") == 0) repeat = atoi(argv[i + 1]);
    if (repeat < 1) repeat = 1;
    bench_cpu_print(stdout);
    if (argc >= 4 && strcmp(argv[1], "gen-csv") == 0) return gen_csv(argv[2], atol(argv[3]));
    if (argc >= 3 && strcmp(argv[1], "csv") == 0) return read_csv(argv[2], repeat);
    if (argc >= 2 && strcmp(argv[1], "rates") == 0) return rates(repeat);
    fprintf(stderr, "usage: bench_numio gen-csv FILE N | csv FILE | rates [--repeat R]\n");
    return 2;
}
