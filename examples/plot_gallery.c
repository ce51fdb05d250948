/*
 * plot_gallery.c: one figure of each plot kind, for docs/plots.md.
 *
 * Usage: plot_gallery OUTDIR [EXT [MODEL.yaml]]   (EXT: png (default), svg or pdf)
 * The data are computed here: the receptance of a two-DOF chain in closed form
 * (line and Bode plots), a synthetic harmonic spectrum (amplitudes falling as
 * k^-1.6), a Duffing bifurcation diagram (RK4), a synthetic run-up order map
 * (orders 1-3 amplified by a resonance at 45 Hz), and the effective modal
 * masses and mode shapes of a model (third argument, default
 * examples/three-storey.yaml) from the modal solver.
 * docs/gen-plots.sh runs it.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/modal/modal.h"
#include "vibra/io/model_io.h"
#include "vibra/plot/plot.h"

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

static int bode_plot(void)
{
    static double f[NF], mag[2][NF], ph[2][NF];
    const double zeta[2] = {0.02, 0.1};
    for (int i = 0; i < NF; i++) {
        f[i] = pow(10.0, 0.5 + 1.7 * i / (NF - 1.0));
        for (int j = 0; j < 2; j++) {
            double complex h = receptance(f[i], zeta[j]) * 4.0e4; /* dynamic compliance x k1 */
            mag[j][i] = cabs(h);
            ph[j][i] = carg(h) * 180.0 / PI;
        }
    }
    vb_series sm[2] = {{.label = "ζ = 0.02", .n = NF, .x = f, .y = mag[0], .color = -1},
                       {.label = "ζ = 0.1", .n = NF, .x = f, .y = mag[1], .color = -1}};
    vb_series sp[2] = {{.label = "ζ = 0.02", .n = NF, .x = f, .y = ph[0], .color = -1},
                       {.label = "ζ = 0.1", .n = NF, .x = f, .y = ph[1], .color = -1}};
    static const double ph_at[3] = {-180, -90, 0};
    static const char *const ph_labels[3] = {"−180", "−90", "0"};
    vb_panel p[2] = {{.x = {.scale = VB_AXIS_LOG},
                      .y = {.label = "|k₁ X₁/F₁| (dB)", .scale = VB_AXIS_DB},
                      .n_series = 2,
                      .series = sm},
                     {.x = {.label = "frequency (Hz)", .scale = VB_AXIS_LOG},
                      .y = {.label = "phase (°)",
                            .min = -195,
                            .max = 15,
                            .n_ticks = 3,
                            .tick_at = ph_at,
                            .tick_labels = ph_labels},
                      .n_series = 2,
                      .series = sp,
                      .legend = VB_LEGEND_NONE}};
    vb_figure fig = {.title = "Bode plot: magnitude over phase",
                     .n_panels = 2,
                     .panels = p,
                     .share_x = 1,
                     .height_px = 600};
    return save(&fig, "bode");
}

/* Amplitude spectrum of a machine with 1x unbalance and its harmonics, as
 * stems, and the effective modal masses of the three-storey example as bars. */
static int stems_bars(const vb_modes *modes)
{
    static double f[12], a[12], mode[3] = {1, 2, 3}, pct[3];
    for (size_t j = 0; j < 3 && j < modes->n; j++)
        pct[j] = 100.0 * modes->effective_mass[j] / modes->total_mass;
    for (int k = 0; k < 12; k++) {
        f[k] = 24.75 * (k + 1);
        a[k] = 4.0 / pow(k + 1.0, 1.6) * (k == 1 ? 1.8 : 1.0);
    }
    vb_series ss = {
        .label = "harmonics of 1x", .n = 12, .x = f, .y = a, .style = VB_SERIES_STEM, .color = -1};
    vb_series sb = {.label = "effective mass",
                    .n = modes->n < 3 ? modes->n : 3,
                    .x = mode,
                    .y = pct,
                    .style = VB_SERIES_BAR,
                    .color = 2};
    static const char *mode_names[3] = {"mode 1", "mode 2", "mode 3"};
    vb_marker mk = {.x = 50.0, .label = "line 50 Hz"};
    vb_panel p[2] = {{.title = "vibration spectrum",
                      .x = {.label = "frequency (Hz)", .min = 0, .max = 310},
                      .y = {.label = "velocity amplitude (mm/s, peak)"},
                      .n_series = 1,
                      .series = &ss,
                      .n_markers = 1,
                      .markers = &mk},
                     {.title = "effective modal mass",
                      .x = {.label = "mode",
                            .min = 0.4,
                            .max = 3.6,
                            .n_ticks = 3,
                            .tick_at = mode,
                            .tick_labels = mode_names},
                      .y = {.label = "share of total mass (%)", .min = 0, .max = 100},
                      .n_series = 1,
                      .series = &sb}};
    vb_figure fig = {.title = "Stems and bars", .n_panels = 2, .panels = p, .n_cols = 2};
    return save(&fig, "stems-bars");
}

/* Bifurcation diagram of the forced Duffing oscillator
 * x'' + 0.3 x' - x + x^3 = F cos(1.2 t): Poincaré samples of x once per
 * forcing period after the transient, for F in [0.2, 0.5] (RK4, 200 steps/period). */
static double duffing_rhs(double t, double x, double v, double force)
{
    return -0.3 * v + x - x * x * x + force * cos(1.2 * t);
}

static void rk4_period(double *t, double *x, double *v, double force, int steps)
{
    double h = 2 * PI / 1.2 / steps;
    for (int i = 0; i < steps; i++) {
        double k1x = *v, k1v = duffing_rhs(*t, *x, *v, force);
        double k2x = *v + 0.5 * h * k1v,
               k2v = duffing_rhs(*t + 0.5 * h, *x + 0.5 * h * k1x, *v + 0.5 * h * k1v, force);
        double k3x = *v + 0.5 * h * k2v,
               k3v = duffing_rhs(*t + 0.5 * h, *x + 0.5 * h * k2x, *v + 0.5 * h * k2v, force);
        double k4x = *v + h * k3v, k4v = duffing_rhs(*t + h, *x + h * k3x, *v + h * k3v, force);
        *x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        *v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        *t += h;
    }
}

static int scatter_plot(void)
{
    enum { NFORCE = 240, KEEP = 60, SKIP = 150 };
    static double fx[NFORCE * KEEP], xs[NFORCE * KEEP];
    size_t n = 0;
    double x = 1.0, v = 0.0;
    for (int i = 0; i < NFORCE; i++) {
        double force = 0.20 + 0.30 * i / (NFORCE - 1.0), t = 0.0;
        for (int p = 0; p < SKIP + KEEP; p++) {
            rk4_period(&t, &x, &v, force, 200);
            if (p >= SKIP) {
                fx[n] = force;
                xs[n++] = x;
            }
        }
    }
    vb_series s = {.label = "x at t = 2πk/ω",
                   .n = n,
                   .x = fx,
                   .y = xs,
                   .style = VB_SERIES_SCATTER,
                   .color = 0};
    vb_panel p = {.x = {.label = "forcing amplitude F (N/kg)"},
                  .y = {.label = "Poincaré section x (m)"},
                  .n_series = 1,
                  .series = &s};
    vb_figure fig = {
        .title = "Duffing oscillator: bifurcation diagram", .n_panels = 1, .panels = &p};
    return save(&fig, "scatter");
}

/* Run-up order map: amplitude (dB) of orders 1, 2, 3 of a machine running
 * from 600 to 3600 rpm, passing a structural resonance at 45 Hz. */
static int color_map(void)
{
    enum { NX = 160, NY = 200 };
    static double rpm[NX], fr[NY], z[NX * NY];
    for (int i = 0; i < NX; i++)
        rpm[i] = 600 + 3000.0 * i / (NX - 1);
    for (int j = 0; j < NY; j++)
        fr[j] = 200.0 * j / (NY - 1);
    for (int i = 0; i < NX; i++)
        for (int j = 0; j < NY; j++) {
            double a = 1e-3;
            for (int k = 1; k <= 3; k++) {
                double fo = k * rpm[i] / 60.0, r = fo / 45.0;
                double h = 1.0 / sqrt((1 - r * r) * (1 - r * r) + 0.01 * r * r);
                a += h / k * exp(-0.5 * pow((fr[j] - fo) / 1.5, 2));
            }
            double rr = fr[j] / 45.0;
            a += 0.02 / sqrt((1 - rr * rr) * (1 - rr * rr) + 0.01 * rr * rr);
            z[i + NX * j] = 20 * log10(a);
        }
    vb_colormap m = {.nx = NX,
                     .ny = NY,
                     .x = rpm,
                     .y = fr,
                     .z = z,
                     .label = "amplitude (dB re 1 mm/s)",
                     .zmin = -40,
                     .zmax = 20};
    vb_panel p = {.x = {.label = "shaft speed (rpm)"}, .y = {.label = "frequency (Hz)"}, .map = &m};
    vb_figure fig = {.title = "Run-up: order map", .n_panels = 1, .panels = &p};
    return save(&fig, "colormap");
}

/* Mode shapes and effective masses of the model at model_path. */
static int modal_plots(const char *model_path)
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
        bad = stems_bars(&modes);
        if (!vb_plot_modes_figure(model, &modes, NULL, &fig, &err)) bad |= save(fig, "modes");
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
        fprintf(stderr, "usage: plot_gallery OUTDIR [png|svg|pdf] [MODEL.yaml]\n");
        return 2;
    }
    outdir = argv[1];
    ext = argc > 2 ? argv[2] : "png";
    int bad = 0;
    bad |= line_plot();
    bad |= bode_plot();
    bad |= scatter_plot();
    bad |= color_map();
    bad |= modal_plots(argc > 3 ? argv[3] : "examples/three-storey.yaml");
    return bad;
}
