/*
 * test_plot_oma.c: the OMA figure (vibra/plot/plot_oma.h) as data: the
 * singular-value series are the result's (zeros raised to the stated floor),
 * one marker per mode at its frequency; the SSI figure is the stabilisation
 * diagram with the selected poles marked; it renders as SVG; refusals.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "ident/oma_sim.h"
#include "vibra/vibra.h"

static vb_signal *two_tones(void)
{
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_create(16384, 3, 128.0, &sig, &err), 0);
    unsigned long long st = 321;
    for (size_t t = 0; t < 16384; t++) {
        double tt = (double)t / 128.0, a = sin(6.283185307 * 9.37 * tt),
               b = sin(6.283185307 * 23.1 * tt + 0.4);
        sig->data[t] = a + 0.5 * b + 0.05 * (test_rand(&st) - 0.5);
        sig->data[16384 + t] = 0.6 * a - b + 0.05 * (test_rand(&st) - 0.5);
        sig->data[32768 + t] = -0.8 * a + 0.3 * b + 0.05 * (test_rand(&st) - 0.5);
    }
    return sig;
}

Test(plot_oma, fdd_series_and_markers)
{
    vb_signal *sig = two_tones();
    vb_oma_opts o = vb_oma_opts_default();
    o.method = VB_OMA_FDD;
    o.nfft = 1024;
    vb_oma_result r;
    vb_error err;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), 0, "%s", err.message);
    cr_assert_eq(r.n_modes, 2);
    vb_figure *fig = NULL;
    cr_assert_eq(vb_plot_oma_figure(&r, &fig, &err), 0, "%s", err.message);
    cr_assert_eq(fig->n_panels, 1);
    const vb_panel *p = &fig->panels[0];
    cr_assert_eq(p->n_series, 3);
    cr_assert_eq(p->y.scale, VB_AXIS_LOG);
    double top = 0;
    for (size_t q = 0; q < r.n_freq; q++)
        top = fmax(top, r.sv[q]);
    for (size_t j = 0; j < 3; j++) {
        cr_assert_eq(p->series[j].n, r.n_freq);
        for (size_t q = 0; q < r.n_freq; q++)
            check_close(p->series[j].y[q], fmax(r.sv[j * r.n_freq + q], 1e-12 * top), 0, 0);
    }
    cr_assert_eq(p->n_markers, 2);
    for (size_t k = 0; k < 2; k++)
        check_close(p->markers[k].x, r.mode[k].freq_hz, 0, 0);
    check_close(r.mode[0].freq_hz, 9.37, 0.01, 0);
    check_close(r.mode[1].freq_hz, 23.1, 0.01, 0);
#ifdef VIBRA_HAVE_PLOT
    char *svg = NULL;
    size_t len = 0;
    cr_assert_eq(vb_plot_svg(fig, &svg, &len, &err), 0, "%s", err.message);
    cr_assert(len > 100 && strstr(svg, "<svg"));
    free(svg);
#endif
    vb_figure_free(fig);
    /* a result without spectra is refused */
    vb_oma_result bare = r;
    bare.n_freq = 0;
    bare.sv = NULL;
    cr_assert_eq(vb_plot_oma_figure(&bare, &fig, &err), VB_EINVAL);
    cr_assert_null(fig);
    vb_oma_result_free(&r);
    vb_signal_free(sig);
}

Test(plot_oma, ssi_diagram_marks_the_selected_poles)
{
    sim_ref ref;
    vb_signal *sig = sim_record(100.0, 600.0, 0.02, 777, &ref); /* the 3-DOF chain */
    vb_oma_opts o = vb_oma_opts_default();
    o.method = VB_OMA_SSI_COV;
    o.band_lo_hz = 1;
    o.band_hi_hz = 30;
    vb_oma_result r;
    vb_error err;
    int s = vb_oma_identify(sig, &o, &r, &err);
    cr_assert_eq(s, 0, "%s", err.message);
    cr_assert_eq(r.n_modes, SIM_N);
    cr_assert(r.n_freq > 0, "SSI results carry the s1 backdrop");
    vb_figure *fig = NULL;
    cr_assert_eq(vb_plot_oma_figure(&r, &fig, &err), 0, "%s", err.message);
    const vb_panel *p = &fig->panels[0];
    cr_assert_eq(p->n_markers, r.n_modes);
    for (size_t k = 0; k < r.n_modes; k++)
        check_close(p->markers[k].x, r.stab.pole[r.mode[k].stab_index].freq_hz, 0, 0);
    vb_figure_free(fig);
    vb_oma_result_free(&r);
    vb_signal_free(sig);
}
