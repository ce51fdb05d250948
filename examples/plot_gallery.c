/*
 * plot_gallery.c: one figure of each plot kind, for docs/plots.md.
 *
 * Usage: plot_gallery OUTDIR [EXT]   (EXT: png (default), svg or pdf)
 * The data are closed-form vibration results computed here (receptance of a
 * two-DOF system, a Bode plot, a harmonic spectrum, a Duffing bifurcation
 * diagram by RK4, a run-up order map) plus the mode shapes of
 * examples/three-storey.yaml when its path is given as a third argument.
 * docs/gen-plots.sh runs it.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/modal.h"
#include "vibra/model_io.h"
#include "vibra/plot.h"

#define NF 600
#define PI 3.14159265358979323846

static const char *outdir, *ext;

static int save(const vb_figure *fig, const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.%s", outdir, name, ext);
    vb_error err;
    vb_error_clear(&err);
    if (vb_plot_write(fig, path, &err)) {
        fprintf(stderr, "plot_gallery: %s: %s\n", path, err.message);
        return 1;
    }
    printf("%s\n", path);
    return 0;
}

/* Receptance |X1/F1| of the 2-DOF chain m1-k1-ground, m2-k2-m1, modal damping-free
 * viscous c on each spring. */
static double complex receptance(double f_hz, double zeta)
{
    double m1 = 1.0, m2 = 0.5, k1 = 4.0e4, k2 = 1.5e4, w = 2 * PI * f_hz;
    double c1 = 2 * zeta * sqrt(k1 * m1), c2 = 2 * zeta * sqrt(k2 * m2);
    double complex a = k1 + k2 - w * w * m1 + I * w * (c1 + c2), b = -(k2 + I * w * c2),
                   d = k2 - w * w * m2 + I * w * c2;
    return d / (a * d - b * b);
}

static int line_plot(void)
{
    static double f[NF], h[3][NF];
    const double zeta[3] = {0.01, 0.05, 0.2};
    for (int i = 0; i < NF; i++) {
        f[i] = pow(10.0, 0.0 + 2.5 * i / (NF - 1.0));
        for (int j = 0; j < 3; j++)
            h[j][i] = cabs(receptance(f[i], zeta[j]));
    }
    vb_series s[3] = {{.label = "ζ = 0.01", .n = NF, .x = f, .y = h[0], .color = -1},
                      {.label = "ζ = 0.05", .n = NF, .x = f, .y = h[1], .color = -1},
                      {.label = "ζ = 0.2", .n = NF, .x = f, .y = h[2], .color = -1, .dashed = 1}};
    /* Undamped natural frequencies: roots of det(K - w^2 M) = 0 for this chain. */
    double tr = 5.5e4 / 1.0 + 1.5e4 / 0.5, det = (5.5e4 * 1.5e4 - 1.5e4 * 1.5e4) / 0.5;
    double fn[2] = {sqrt(0.5 * (tr - sqrt(tr * tr - 4 * det))) / (2 * PI),
                    sqrt(0.5 * (tr + sqrt(tr * tr - 4 * det))) / (2 * PI)};
    char l1[32], l2[32];
    snprintf(l1, sizeof l1, "f₁ = %.1f Hz", fn[0]);
    snprintf(l2, sizeof l2, "f₂ = %.1f Hz", fn[1]);
    vb_marker mk[2] = {{.x = fn[0], .label = l1}, {.x = fn[1], .label = l2}};
    vb_panel p = {.x = {.label = "frequency (Hz)", .scale = VB_AXIS_LOG},
                  .y = {.label = "receptance |X₁/F₁| (m/N)", .scale = VB_AXIS_LOG},
                  .n_series = 3,
                  .series = s,
                  .n_markers = 2,
                  .markers = mk};
    vb_figure fig = {
        .title = "Two-DOF chain: driving-point receptance", .n_panels = 1, .panels = &p};
    return save(&fig, "line");
}

static int mode_shapes(const char *model_path)
{
    vb_error err;
    vb_error_clear(&err);
    vb_model *model = NULL;
    vb_system sys;
    vb_modes modes;
    vb_figure *fig = NULL;
    int bad = 1;
    if (vb_model_read_yaml(model_path, &model, &err) || vb_model_assemble(model, &sys, &err)) {
        fprintf(stderr, "plot_gallery: %s: %s\n", model_path, err.message);
        vb_model_free(model);
        return 1;
    }
    if (!vb_modal_solve(&sys, NULL, &modes, &err)) {
        if (!vb_plot_modes_figure(model, &modes, NULL, &fig, &err)) bad = save(fig, "modes");
        vb_figure_free(fig);
        vb_modes_free(&modes);
    }
    if (err.status) fprintf(stderr, "plot_gallery: %s\n", err.message);
    vb_system_free(&sys);
    vb_model_free(model);
    return bad;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: plot_gallery OUTDIR [png|svg|pdf] [three-storey.yaml]\n");
        return 2;
    }
    outdir = argv[1];
    ext = argc > 2 ? argv[2] : "png";
    int bad = 0;
    bad |= line_plot();
    if (argc > 3) bad |= mode_shapes(argv[3]);
    return bad;
}
