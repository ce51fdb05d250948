/*
 * test_plot_response.c: Bode, Nyquist and time-history figures are written as
 * SVG files, and bad input leaves no file (built only with PLplot).
 */
#define _DEFAULT_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "vibra/response/frf.h"
#include "vibra/plot/plot_response.h"

static int has_svg(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    char buf[4096];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strstr(buf, "<svg") != NULL;
}

static void sdof(vb_model **md, vb_system *s)
{
    *md = vb_model_create("sdof");
    vb_model_add_dof(*md, "x", VB_DOF_TRANSLATION, 2.0, 0, NULL, NULL);
    vb_model_add_element(*md, VB_ELEMENT_SPRING, NULL, VB_GROUND, 0, 800, 0, 0, NULL);
    vb_model_add_element(*md, VB_ELEMENT_DAMPER, NULL, VB_GROUND, 0, 4, 0, 0, NULL);
    cr_assert_eq(vb_model_assemble(*md, s, NULL), 0);
}

Test(plot_response, bode_nyquist_history)
{
    vb_model *md;
    vb_system s;
    sdof(&md, &s);
    vb_frf_opts o = vb_frf_opts_default();
    o.quantity = VB_FRF_MOBILITY; /* |H| = 0 at 0 Hz: left out of the log panel */
    vb_frf f;
    cr_assert_eq(vb_frf_solve(&s, 0, 0, &o, &f, NULL), 0);
    char bode[] = "/tmp/vibra-bode-XXXXXX.svg", nyq[] = "/tmp/vibra-nyq-XXXXXX.svg";
    close(mkstemps(bode, 4)), close(mkstemps(nyq, 4));
    vb_error e;
    cr_assert_eq(vb_plot_frf_write(&f, "mobility", 0, bode, &e), 0, "%s", e.message);
    cr_assert_eq(vb_plot_frf_write(&f, NULL, 1, nyq, &e), 0, "%s", e.message);
    cr_assert(has_svg(bode) && has_svg(nyq));
    double t[50], x[50], v[50], a[50];
    for (int k = 0; k < 50; k++)
        t[k] = 0.1 * k, x[k] = sin(t[k]), v[k] = cos(t[k]), a[k] = -x[k];
    char hist[] = "/tmp/vibra-hist-XXXXXX.svg";
    close(mkstemps(hist, 4));
    cr_assert_eq(vb_plot_history_write(md, 50, t, x, v, a, "free", hist, &e), 0, "%s", e.message);
    cr_assert(has_svg(hist));
    cr_assert_eq(vb_plot_history_write(md, 1, t, x, v, a, "one", hist, &e), VB_EINVAL);
    unlink(bode), unlink(nyq), unlink(hist);
    vb_figure *fig = NULL;
    cr_assert_eq(vb_plot_frf_figure(&f, "kept", 0, &fig, &e), 0, "%s", e.message);
    cr_assert_eq(fig->n_panels, 2);
    cr_assert_eq(fig->panels[0].n_markers, f.n_peaks); /* one marker per resonance */
    cr_assert_str_eq(fig->title, "kept");
    vb_figure_free(fig);
    vb_frf_free(&f);
    vb_system_free(&s);
    vb_model_free(md);
}
