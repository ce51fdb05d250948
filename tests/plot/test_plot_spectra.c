/*
 * test_plot_spectra.c: the response-spectrum and tripartite figures: the
 * diagonals are lines of constant SD = PSV/ω and PSA = ω·PSV at whole
 * decades, and the figures render.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/plot/plot_spectra.h"

#define PI 3.14159265358979323846

static int is_decade(double q)
{
    double e = log10(q);
    return fabs(e - round(e)) < 1e-12;
}

static void check_diagonals(const vb_figure *fig, int x_is_freq)
{
    const vb_panel *p = &fig->panels[0];
    size_t sd = 0, sa = 0;
    for (size_t i = 0; i < p->n_series; i++) {
        const vb_series *s = &p->series[i];
        if (!s->dashed) continue;
        for (size_t k = 0; k < s->n; k++) {
            double w = x_is_freq ? 2 * PI * s->x[k] : 2 * PI / s->x[k];
            double q = s->color == 7 ? s->y[k] / w : s->y[k] * w;
            cr_assert(is_decade(q), "series %zu point %zu: %g is not a decade", i, k, q);
        }
        sd += s->color == 7;
        sa += s->color == 5;
    }
    cr_assert(sd >= 2 && sa >= 2, "SD lines %zu, PSA lines %zu", sd, sa);
}

Test(plot_spectra, tripartite_diagonals_and_render)
{
    double x[50], y[50];
    for (int i = 0; i < 50; i++) {
        x[i] = 0.02 * pow(10, 2.5 * i / 49.0);
        y[i] = 0.3 * sin(0.1 * i) + 0.5;
    }
    const double *curves[1] = {y};
    for (int f = 0; f < 2; f++) {
        vb_tripartite t = {NULL, 50, x, f, 1, curves, NULL};
        vb_figure *fig = NULL;
        cr_assert_eq(vb_plot_tripartite_figure(&t, &fig, NULL), VB_OK);
        check_diagonals(fig, f);
        char *svg = NULL;
        size_t len = 0;
        cr_assert_eq(vb_plot_svg(fig, &svg, &len, NULL), VB_OK);
        cr_assert(len > 1000);
        free(svg);
        vb_figure_free(fig);
    }
    y[3] = 0;
    vb_tripartite bad = {NULL, 50, x, 0, 1, curves, NULL};
    vb_figure *fig = NULL;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_plot_tripartite_figure(&bad, &fig, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "point 4"), "%s", err.message);
}

Test(plot_spectra, psa_figure_has_a_line_per_damping)
{
    double T[3] = {0.1, 1, 2}, z[2] = {0.02, 0.05}, zero[6] = {0};
    double psa[6] = {1, 2, 3, 0.5, 1, 1.5};
    vb_rspec rs = {
        .n_damping = 2, .n_periods = 3, .damping = z, .period_s = T, .psa_m_s2 = psa, .sd_m = zero};
    vb_figure *fig = NULL;
    cr_assert_eq(vb_plot_rspec_figure(&rs, NULL, 1, &fig, NULL), VB_OK);
    cr_assert_eq(fig->panels[0].n_series, 2);
    cr_assert_eq(fig->panels[0].series[1].y, psa + 3);
    char *svg = NULL;
    size_t len = 0;
    cr_assert_eq(vb_plot_svg(fig, &svg, &len, NULL), VB_OK);
    free(svg);
    vb_figure_free(fig);
}
