/*
 * test_plot_ema.c: the EMA figures (vibra/plot/plot_ema.h) as data: the MAC
 * map holds vb_mac of the shapes, the undeformed frame is the geometry and
 * the first deformed frame moves each point by the normalised shape along
 * its DOF's axis (scale stated in the header), the FRF figure's synthesised
 * curve is |vb_ema_synthesise|; refusals; every figure renders as SVG.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ident/ema_fixture.h"
#include "vibra/ident/mac.h"
#include "vibra/plot/plot_ema.h"

static const double F[2] = {13.7, 37.9}, Z[2] = {0.015, 0.022};
static const double PSI[6] = {0.5, 1.0, 0.8, 1.0, -0.3, -0.9};
static const double L[2] = {1e-2, 0.7e-2};

static void identify(vb_frfset **s, vb_ema_result *res)
{
    synth_model m = {2, 3, 1, F, Z, PSI, NULL, L, NULL, 0, 0, 0, 0, VB_FRF_KIND_RECEPTANCE};
    *s = synth_set(&m, 1001, 0, 0.06, 0, 3);
    vb_ema_opts o = vb_ema_opts_default();
    o.method = VB_EMA_CIRCLE;
    vb_error err;
    cr_assert_eq(vb_ema_identify(*s, &o, res, &err), VB_OK, "%s", err.message);
    cr_assert_eq(res->n_modes, 2);
}

static void renders(const vb_figure *fig)
{
    char *svg = NULL;
    size_t len = 0;
    vb_error err;
    cr_assert_eq(vb_plot_svg(fig, &svg, &len, &err), VB_OK, "%s", err.message);
    cr_assert(len > 100 && strstr(svg, "<svg"));
    free(svg);
}

Test(plot_ema, mac_map_holds_the_mac)
{
    vb_frfset *s;
    vb_ema_result r;
    identify(&s, &r);
    vb_figure *fig = NULL;
    vb_error err;
    cr_assert_eq(vb_plot_ema_mac_figure(&r, &fig, &err), VB_OK, "%s", err.message);
    const vb_colormap *map = fig->panels[0].map;
    cr_assert_not_null(map);
    size_t sub = map->nx / 2;
    double m01 =
        vb_mac(3, r.mode[0].shape_re, r.mode[0].shape_im, r.mode[1].shape_re, r.mode[1].shape_im);
    check_close(map->z[0], 1, 1e-12, 0);
    check_close(map->z[sub + map->nx * 0], m01, 1e-12, 0); /* cell (mode 2, mode 1) */
    check_close(map->z[map->nx * map->ny - 1], 1, 1e-12, 0);
    renders(fig);
    vb_figure_free(fig);
    r.n_modes = 1; /* one mode: no matrix to draw */
    cr_assert_eq(vb_plot_ema_mac_figure(&r, &fig, &err), VB_EINVAL);
    r.n_modes = 2;
    vb_ema_result_free(&r);
    vb_frfset_free(s);
}

Test(plot_ema, shapes_frames_on_the_geometry)
{
    vb_frfset *s;
    vb_ema_result r;
    identify(&s, &r);
    vb_geometry g = {0};
    char names[3][VB_DOF_NAME_MAX] = {"1", "2", "3"};
    double xyz[9] = {0, 0, 0, 1.5, 0, 0, 3.0, 0, 0.2};
    size_t lines[4] = {0, 1, 1, 2};
    g.n_points = 3, g.name = names, g.xyz = xyz, g.n_lines = 2, g.line = lines;
    vb_ema_shape_plot_opts o = {0, 2, 0.1};
    vb_figure *fig = NULL;
    vb_error err;
    /* the responses move along Z (dir 3): the plane is x-z */
    cr_assert_eq(vb_plot_ema_shapes_figure(s, &r, &g, &o, &fig, &err), VB_OK, "%s", err.message);
    cr_assert_eq(fig->n_panels, 2);
    const vb_panel *p = &fig->panels[0];
    cr_assert_eq(p->n_series, 3 * 2); /* (undeformed + 2 frames) x 2 lines */
    check_close(p->series[0].x[1], 1.5, 0, 0);
    check_close(p->series[0].y[1], 0, 0, 0);
    /* frame 1 (theta 0) at point 2: z + 0.1 * extent(3.0) * Re(shape) / max |shape| */
    double dmax = 0;
    for (int i = 0; i < 3; i++)
        dmax = fmax(dmax, hypot(r.mode[0].shape_re[i], r.mode[0].shape_im[i]));
    check_close(p->series[2].y[1], 0.3 * r.mode[0].shape_re[1] / dmax, 1e-12, 1e-15);
    renders(fig);
    vb_figure_free(fig);
    cr_assert_eq(vb_plot_ema_shapes_figure(s, &r, NULL, NULL, &fig, &err), VB_OK);
    renders(fig);
    vb_figure_free(fig);
    g.n_points = 2; /* point 3 missing */
    cr_assert_eq(vb_plot_ema_shapes_figure(s, &r, &g, &o, &fig, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "'3'"), "%s", err.message);
    vb_ema_result_free(&r);
    vb_frfset_free(s);
}

Test(plot_ema, frf_synthesised_curve)
{
    vb_frfset *s;
    vb_ema_result r;
    identify(&s, &r);
    vb_figure *fig = NULL;
    vb_error err;
    cr_assert_eq(vb_plot_ema_frf_figure(s, &r, 2, 0, &fig, &err), VB_OK, "%s", err.message);
    size_t nk = r.k_hi - r.k_lo;
    double *re = malloc(3 * nk * sizeof *re), *im = malloc(3 * nk * sizeof *im);
    cr_assert_eq(vb_ema_synthesise(s, &r, re, im, &err), VB_OK);
    const vb_series *syn = &fig->panels[0].series[1];
    /* line 0 is 0 Hz (receptance: |H| > 0, kept) */
    for (size_t k = 0; k < syn->n; k += 97)
        check_close(syn->y[k], hypot(re[2 * nk + k], im[2 * nk + k]), 1e-12, 0);
    renders(fig);
    vb_figure_free(fig);
    free(re);
    free(im);
    cr_assert_eq(vb_plot_ema_frf_figure(s, &r, 3, 0, &fig, &err), VB_EINVAL);
    cr_assert_eq(vb_plot_ema_stab_figure(s, &r, &fig, &err), VB_EINVAL); /* circle: no diagram */
    vb_ema_result_free(&r);
    vb_frfset_free(s);
}
