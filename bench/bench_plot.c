/*
 * bench_plot.c: time to draw a figure with vb_plot_write vs raw PLplot calls.
 *
 * usage: bench_plot N EXT    (N points per series, EXT svg|png|pdf)
 * Three series of N points on log-log axes, 800 x 500. Prints, one per line,
 *   vibra_s <best of 5: vb_plot_write (checks, theme, ticks, legend, temp file)>
 *   raw_s   <best of 5: plsdev/plinit/plenv/plline x3/plend1, the same device>
 * The raw case is the limit: the same polylines with PLplot's default axes.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_cpu.h"
#include "vibra/vibra.h"

#ifdef VIBRA_HAVE_PLOT
#include <plplot/plplot.h>

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static const char *device(const char *ext)
{
    return strcmp(ext, "png") == 0 ? "pngcairo" : strcmp(ext, "pdf") == 0 ? "pdfcairo" : "svgcairo";
}

static void raw(size_t n, double *lx, double *const ly[3], const char *ext, const char *path)
{
    plsdev(device(ext));
    plsfnam(path);
    plspage(0, 0, 800, 500, 0, 0);
    plinit();
    plenv(lx[0], lx[n - 1], -8, 2, 0, 30);
    for (int k = 0; k < 3; k++) {
        plcol0(k + 1);
        plline((PLINT)n, lx, ly[k]);
    }
    plend1();
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: bench_plot N svg|png|pdf\n");
        return 2;
    }
    size_t n = strtoul(argv[1], NULL, 10);
    const char *ext = argv[2];
    bench_cpu_print(stdout);
    double *x = malloc(n * sizeof *x), *lx = malloc(n * sizeof *lx), *y[3], *ly[3];
    for (int k = 0; k < 3; k++) {
        y[k] = malloc(n * sizeof *y[k]);
        ly[k] = malloc(n * sizeof *ly[k]);
    }
    for (size_t i = 0; i < n; i++) {
        x[i] = pow(10.0, 3.0 * (double)i / (double)(n - 1));
        lx[i] = log10(x[i]);
        for (int k = 0; k < 3; k++) {
            double r = x[i] / (20.0 * (k + 1)), z = 0.02 * (k + 1);
            y[k][i] = 1e-4 / sqrt((1 - r * r) * (1 - r * r) + 4 * z * z * r * r);
            ly[k][i] = log10(y[k][i]);
        }
    }
    vb_series s[3] = {{.label = "a", .n = n, .x = x, .y = y[0], .color = -1},
                      {.label = "b", .n = n, .x = x, .y = y[1], .color = -1},
                      {.label = "c", .n = n, .x = x, .y = y[2], .color = -1}};
    vb_panel p = {.x = {.label = "f (Hz)", .scale = VB_AXIS_LOG},
                  .y = {.label = "H (m/N)", .scale = VB_AXIS_LOG},
                  .n_series = 3,
                  .series = s};
    vb_figure fig = {.title = "bench", .n_panels = 1, .panels = &p};
    char path[64];
    snprintf(path, sizeof path, "/tmp/vibra-bench-plot.%s", ext);
    double best_v = INFINITY, best_r = INFINITY;
    for (int rep = 0; rep < 5; rep++) {
        double t0 = now_s();
        if (vb_plot_write(&fig, path, NULL)) return 1;
        double t1 = now_s();
        raw(n, lx, ly, ext, path);
        double t2 = now_s();
        best_v = fmin(best_v, t1 - t0);
        best_r = fmin(best_r, t2 - t1);
    }
    remove(path);
    printf("vibra_s %.6f\nraw_s %.6f\n", best_v, best_r);
    for (int k = 0; k < 3; k++) {
        free(y[k]);
        free(ly[k]);
    }
    free(x);
    free(lx);
    return 0;
}
#else
int main(void)
{
    fprintf(stderr, "bench_plot: vibra was built without PLplot\n");
    return 0;
}
#endif
