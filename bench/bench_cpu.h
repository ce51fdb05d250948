/*
 * bench_cpu.h: one line naming the machine a benchmark ran on, for every
 * bench/bench_*.c (header only; benchmarks are single files).
 *
 *   cpu: AMD EPYC (family 26, model 2) | x86-64 avx512f avx2 fma sse2 | 2 cpus
 *
 * The model is /proc/cpuinfo's "model name" with family and model (Linux
 * x86; family 25 is Zen 3/4, 26 Zen 5), or its "Model" / "CPU part" line
 * (Linux aarch64), "unknown" elsewhere; the instruction sets
 * are those the CPU reports at run time (__builtin_cpu_supports on x86-64),
 * not the ones the binary was compiled for. Scripts keep the line with
 * grep '^cpu:'.
 */
#ifndef VIBRA_BENCH_CPU_H
#define VIBRA_BENCH_CPU_H

#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* The value of the first /proc/cpuinfo line whose key is exactly key. */
static inline int bench_cpuinfo(const char *key, char *out, size_t size)
{
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[512];
    int found = 0;
    while (f && !found && fgets(line, sizeof line, f)) {
        const char *c = strchr(line, ':');
        size_t k = strcspn(line, "\t:");
        if (!c || k != strlen(key) || strncmp(line, key, k) != 0) continue;
        c += 1 + (c[1] == ' ');
        snprintf(out, size, "%.*s", (int)strcspn(c, "\n"), c);
        found = 1;
    }
    if (f) fclose(f);
    return found;
}

/* "AMD EPYC (family 26, model 2)" on x86 Linux, the part number on aarch64. */
static inline void bench_cpu_model(char *out, size_t size)
{
    char name[256], fam[32], mod[32];
    if (bench_cpuinfo("model name", name, sizeof name) &&
        bench_cpuinfo("cpu family", fam, sizeof fam) && bench_cpuinfo("model", mod, sizeof mod))
        snprintf(out, size, "%s (family %s, model %s)", name, fam, mod);
    else if (bench_cpuinfo("model name", name, sizeof name) ||
             bench_cpuinfo("Model", name, sizeof name))
        snprintf(out, size, "%s", name);
    else if (bench_cpuinfo("CPU part", name, sizeof name))
        snprintf(out, size, "CPU part %s", name);
    else
        snprintf(out, size, "unknown");
}

static inline void bench_cpu_print(FILE *out)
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
