/*
 * bench_cpu.h: one line naming the machine a benchmark ran on, for every
 * bench/bench_*.c (header only; benchmarks are single files).
 *
 *   cpu: AMD EPYC 9R45 | x86-64 avx512f avx2 fma sse2 | 2 cpus
 *
 * The model is /proc/cpuinfo's "model name" (Linux x86) or "CPU part" /
 * "Model" line (Linux aarch64), "unknown" elsewhere; the instruction sets
 * are those the CPU reports at run time (__builtin_cpu_supports on x86-64),
 * not the ones the binary was compiled for. Scripts keep the line with
 * grep '^cpu:'.
 */
#ifndef VIBRA_BENCH_CPU_H
#define VIBRA_BENCH_CPU_H

#include <stdio.h>
#include <string.h>
#include <unistd.h>

static void bench_cpu_model(char *out, size_t size)
{
    static const char *const keys[] = {"model name", "Model", "CPU part"};
    snprintf(out, size, "unknown");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f) return;
    char line[512];
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        rewind(f);
        while (fgets(line, sizeof line, f)) {
            const char *c = strchr(line, ':');
            if (strncmp(line, keys[k], strlen(keys[k])) != 0 || !c) continue;
            c += 1 + (c[1] == ' ');
            snprintf(out, size, "%.*s", (int)strcspn(c, "\n"), c);
            fclose(f);
            return;
        }
    }
    fclose(f);
}

static void bench_cpu_print(FILE *out)
{
    char model[256];
    bench_cpu_model(model, sizeof model);
    fprintf(out, "cpu: %s |", model);
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    fprintf(out, " x86-64%s%s%s sse2", __builtin_cpu_supports("avx512f") ? " avx512f" : "",
            __builtin_cpu_supports("avx2") ? " avx2" : "",
            __builtin_cpu_supports("fma") ? " fma" : "");
#elif defined(__aarch64__)
    fprintf(out, " aarch64 neon");
#else
    fprintf(out, " other");
#endif
    fprintf(out, " | %ld cpus\n", sysconf(_SC_NPROCESSORS_ONLN));
}

#endif
