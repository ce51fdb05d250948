/*
 * bench_store.c: the cost of keeping measurements in the store against
 * writing the same results to one JSON file each, in-process (no CSV parsing,
 * no process start): N synthetic one-second records (fs 5120 Hz, m/s^2: a 1x
 * line, noise, a bearing burst train; seeded), each analysed with
 * vb_measure_analyze for pump-3 / DE-H of a small route, then
 *
 *   analysis only          the analysis and nothing kept
 *   store                  + vb_store_add (one transaction per measurement,
 *                          WAL, synchronous=FULL: one fsync per commit)
 *   json files             + one JSON file per measurement (values, findings,
 *                          the velocity spectrum), fclose only
 *   json files + fsync     + fsync of each file, the durability the store gives
 *
 * usage: bench_store [N (default 10000)] [DIR (default a new temporary folder)]
 * Prints the CPU line, one line per contender (seconds, ms per measurement,
 * the best of three interleaved rounds after a warm-up) and the ratios. bench/bench_store.sh adds
 * the end-to-end CLI comparison.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench_cpu.h"
#include "vibra/vibra.h"

#define FS 5120.0
#define PI 3.14159265358979323846

static const char route_text[] =
    "machines:\n"
    "  - name: pump-3\n"
    "    rpm: 1480\n"
    "    iso_group: 2\n"
    "    foundation: rigid\n"
    "    bearings:\n"
    "      DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}\n"
    "    points:\n"
    "      - {name: DE-H, bearing: DE, direction: horizontal, units: m/s2, sensitivity: 1.0}\n";

static double clock_s(clockid_t c)
{
    struct timespec t;
    clock_gettime(c, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
static double now(void)
{
    return clock_s(CLOCK_MONOTONIC);
}

static unsigned long long rng = 2385;
static double uniform(void)
{
    rng ^= rng >> 12, rng ^= rng << 25, rng ^= rng >> 27;
    return (double)((rng * 2685821657736338717ull) >> 11) / 9007199254740992.0;
}

/* Record i: 1x at 24.67 Hz, noise, bursts at 3.585x growing with i. */
static void synth(vb_signal *s, long i)
{
    double f1 = 1480 / 60.0;
    for (size_t k = 0; k < s->n_samples; k++) {
        double t = (double)k / FS;
        double burst = sin(2 * PI * 3.585 * f1 * t) > 0.95 ? 1 : 0;
        s->data[k] = 2.0 * sin(2 * PI * f1 * t) + 0.3 * (uniform() + uniform() - 1) * 2.449 +
                     (0.05 + 1e-4 * (double)i) * burst * sin(2 * PI * 3000 * t);
    }
}

static int write_json(const char *path, const vb_measure *r, int do_fsync)
{
    FILE *f = fopen(path, "w");
    if (!f) return 1;
    vb_json j;
    vb_json_init(&j, f);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "machine", "pump-3");
    vb_json_string(&j, "point", "DE-H");
    vb_json_number(&j, "fs_hz", r->fs_hz);
    vb_json_object_begin(&j, "values");
    for (size_t i = 0; i < r->n_values; i++)
        vb_json_number(&j, r->values[i].name, r->values[i].value);
    vb_json_object_end(&j);
    vb_json_array_begin(&j, "findings");
    for (size_t i = 0; i < r->n_findings; i++) {
        vb_json_object_begin(&j, NULL);
        vb_json_string(&j, "fault", r->findings[i].fault);
        vb_json_string(&j, "evidence", r->findings[i].evidence);
        vb_json_number(&j, "freq_hz", r->findings[i].freq_hz);
        vb_json_number(&j, "amplitude", r->findings[i].amplitude);
        vb_json_object_end(&j);
    }
    vb_json_array_end(&j);
    vb_json_number(&j, "df_hz", r->velocity.df_hz);
    vb_json_array_begin(&j, "velocity_mm_s");
    for (size_t i = 0; i < r->velocity.n_bins; i++)
        vb_json_number(&j, NULL, (float)r->velocity.value[i]);
    vb_json_array_end(&j);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    int bad = vb_json_status(&j) != VB_OK;
    if (do_fsync) bad |= fflush(f) != 0 || fsync(fileno(f)) != 0;
    return fclose(f) != 0 || bad;
}

enum { ANALYSIS, STORE, JSON, JSON_FSYNC, N_MODES };
static const char *const mode_names[N_MODES] = {"analysis only", "store (sqlite)", "json files",
                                                "json files + fsync"};

static double run(int mode, long n, const char *dir, const vb_route *route, double *cpu)
{
    const vb_route_machine *m = vb_route_find_machine(route, "pump-3");
    const vb_route_point *p = vb_route_find_point(m, "DE-H");
    vb_signal *s;
    vb_error err;
    if (vb_signal_create((size_t)FS, 1, FS, &s, &err)) exit(1);
    snprintf(s->unit, sizeof s->unit, "m/s^2");
    char path[512];
    vb_store *st = NULL;
    if (mode == STORE) {
        snprintf(path, sizeof path, "%s/bench.db", dir);
        unlink(path);
        if (vb_store_create(path, route_text, sizeof route_text - 1, "bench-route", &err) ||
            vb_store_open(path, 0, &st, &err)) {
            fprintf(stderr, "bench_store: %s\n", err.message);
            exit(1);
        }
    }
    rng = 2385;
    double t0 = now(), c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
    for (long i = 0; i < n; i++) {
        synth(s, i);
        vb_measure r;
        if (vb_measure_analyze(s, 0, m, p, 0, &r, &err)) {
            fprintf(stderr, "bench_store: %s\n", err.message);
            exit(1);
        }
        int bad = 0;
        if (mode == STORE) {
            char taken[20], label[32];
            vb_time_format(1767600000LL + 3600LL * i, taken);
            vb_store_entry e = {"pump-3", "DE-H", taken, 0, "synthetic", "", 0, NULL, &r};
            snprintf(label, sizeof label, "record %ld", i);
            vb_sha256_hex(label, strlen(label), e.sha256);
            int stored;
            long long id;
            bad = vb_store_add(st, &e, &stored, &id, &err) != VB_OK || !stored;
            if (bad) fprintf(stderr, "bench_store: %s\n", err.message);
        } else if (mode == JSON || mode == JSON_FSYNC) {
            snprintf(path, sizeof path, "%s/m%06ld.json", dir, i);
            bad = write_json(path, &r, mode == JSON_FSYNC);
        }
        vb_measure_free(&r);
        if (bad) exit(1);
    }
    double t = now() - t0;
    *cpu = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
    vb_store_close(st);
    vb_signal_free(s);
    return t;
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? strtol(argv[1], NULL, 10) : 10000;
    char tmpl[] = "/tmp/vibra_bench_store_XXXXXX";
    const char *dir = argc > 2 ? argv[2] : mkdtemp(tmpl);
    if (n <= 0 || !dir) return 2;
    bench_cpu_print(stdout);
    vb_route *route;
    vb_error err;
    if (vb_route_parse(route_text, sizeof route_text - 1, "bench-route", &route, &err)) {
        fprintf(stderr, "bench_store: %s\n", err.message);
        return 1;
    }
    /* a warm-up (FFTW plans, page faults), then the best of three rounds, the
     * modes interleaved so that a change of load hits them alike */
    double t[N_MODES], c[N_MODES], ck;
    run(ANALYSIS, n < 50 ? n : 50, dir, route, &ck);
    for (int round = 0; round < 3; round++)
        for (int k = 0; k < N_MODES; k++) {
            double tk = run(k, n, dir, route, &ck);
            if (round == 0 || tk < t[k]) t[k] = tk, c[k] = ck;
        }
    for (int k = 0; k < N_MODES; k++)
        printf("%-22s %8.3f s %8.3f ms/measurement wall, %8.3f CPU (best of 3)\n", mode_names[k],
               t[k], 1e3 * t[k] / n, 1e3 * c[k] / n);
    printf("ratio store / json files:          %.3f\n", t[STORE] / t[JSON]);
    printf("ratio store / json files + fsync:  %.3f\n", t[STORE] / t[JSON_FSYNC]);
    printf("storage alone, ms/measurement: store %.3f, json %.3f, json + fsync %.3f\n",
           1e3 * (t[STORE] - t[ANALYSIS]) / n, 1e3 * (t[JSON] - t[ANALYSIS]) / n,
           1e3 * (t[JSON_FSYNC] - t[ANALYSIS]) / n);
    vb_route_free(route);
    if (argc <= 2) {
        char cmd[600];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        if (system(cmd) != 0) return 1;
    }
    return 0;
}
