/*
 * test_plot_stab.c: the stabilisation-diagram figure (vibra/plot/plot_stab.h):
 * one series per status holding exactly the diagram's poles of that status,
 * the backdrop mapped onto the order axis as the header states, markers at
 * the selected poles, an SVG that renders, and bad arguments refused.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/plot/plot_stab.h"

#define NP 9

/* Three orders (4, 6, 8) with three poles each, statuses of every kind. */
static vb_stab_pole poles[NP] = {
    {12.5, 0.02, 4, VB_STAB_NEW},    {31.7, 0.015, 4, VB_STAB_NEW},
    {55.0, 0.3, 4, VB_STAB_NEW},     {12.51, 0.021, 6, VB_STAB_DAMP},
    {31.69, 0.015, 6, VB_STAB_VEC},  {47.3, 0.05, 6, VB_STAB_NEW},
    {12.5, 0.02, 8, VB_STAB_STABLE}, {31.7, 0.0151, 8, VB_STAB_STABLE},
    {47.9, 0.04, 8, VB_STAB_FREQ},
};
static size_t orders[3] = {4, 6, 8}, first[4] = {0, 3, 6, 9};

static vb_stab_diagram diagram(void)
{
    return (vb_stab_diagram){
        .n_orders = 3, .order = orders, .first = first, .n_poles = NP, .pole = poles};
}

static const vb_series *find(const vb_panel *p, const char *label)
{
    for (size_t i = 0; i < p->n_series; i++)
        if (p->series[i].label && strstr(p->series[i].label, label)) return &p->series[i];
    return NULL;
}

Test(plot_stab, series_hold_the_poles_by_status)
{
    vb_stab_diagram d = diagram();
    double f[64], b[64];
    for (int k = 0; k < 64; k++) {
        f[k] = 5 + k * 1.0;
        b[k] = 1e-6 / (1 + 0.01 * (f[k] - 12.5) * (f[k] - 12.5)) + 3.7e-9;
    }
    size_t sel[2] = {6, 7};
    vb_figure *fig = NULL;
    cr_assert_eq(vb_plot_stab_figure(&d, 64, f, b, sel, 2, NULL, &fig, NULL), VB_OK);
    const vb_panel *p = &fig->panels[0];
    const char *names[] = {"o new", "f frequency", "frequency, damping", "vector", "stable"};
    size_t want[] = {4, 1, 1, 1, 2};
    vb_stab_status st[] = {VB_STAB_NEW, VB_STAB_FREQ, VB_STAB_DAMP, VB_STAB_VEC, VB_STAB_STABLE};
    for (int i = 0; i < 5; i++) {
        const vb_series *s = find(p, names[i]);
        cr_assert(s, "no series %s", names[i]);
        cr_assert_eq(s->n, want[i], "%s: %zu poles", names[i], s->n);
        for (size_t k = 0; k < s->n; k++) {
            int hit = 0;
            for (int q = 0; q < NP; q++)
                hit |= poles[q].status == st[i] && poles[q].freq_hz == s->x[k] &&
                       (double)poles[q].order == s->y[k];
            cr_assert(hit, "%s point %zu (%g, %g) is no such pole", names[i], k, s->x[k], s->y[k]);
        }
    }
    /* the backdrop: largest value at the top order, the rest log-scaled */
    const vb_series *bk = find(p, "mode indicator");
    cr_assert(bk && bk->n == 64);
    double hi = 0, lo = 1;
    for (int k = 0; k < 64; k++)
        hi = fmax(hi, b[k]), lo = fmin(lo, b[k]);
    for (int k = 0; k < 64; k++)
        check_close(bk->y[k], 8 * (log10(b[k]) - log10(lo)) / (log10(hi) - log10(lo)), 1e-12,
                    1e-12);
    cr_assert_eq(p->n_markers, 2);
    check_close(p->markers[0].x, 12.5, 0, 0);
    check_close(p->markers[1].x, 31.7, 0, 0);
    cr_assert_str_eq(fig->title, "stabilisation diagram");
    char *svg = NULL;
    size_t len = 0;
    cr_assert_eq(vb_plot_svg(fig, &svg, &len, NULL), VB_OK);
    cr_assert(len > 1000);
    free(svg);
    vb_figure_free(fig);
}

Test(plot_stab, poles_only_and_title_copied)
{
    vb_stab_diagram d = diagram();
    char title[32] = "SSI-cov";
    vb_figure *fig = NULL;
    cr_assert_eq(vb_plot_stab_figure(&d, 0, NULL, NULL, NULL, 0, title, &fig, NULL), VB_OK);
    title[0] = 'X';
    cr_assert_str_eq(fig->title, "SSI-cov");
    const vb_panel *p = &fig->panels[0];
    cr_assert(!find(p, "mode indicator"));
    size_t n = 0;
    for (size_t i = 0; i < p->n_series; i++)
        n += p->series[i].n;
    cr_assert_eq(n, NP);
    check_close(p->x.min, 12.5, 0, 0);
    check_close(p->x.max, 55.0, 0, 0);
    char *svg = NULL;
    size_t len = 0;
    cr_assert_eq(vb_plot_svg(fig, &svg, &len, NULL), VB_OK);
    free(svg);
    vb_figure_free(fig);
}

Test(plot_stab, bad_arguments)
{
    vb_stab_diagram d = diagram(), empty = {0};
    vb_figure *fig = NULL;
    vb_error err;
    size_t sel = 9;
    vb_error_clear(&err);
    cr_assert_eq(vb_plot_stab_figure(&empty, 0, NULL, NULL, NULL, 0, NULL, &fig, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "no pole"), "%s", err.message);
    cr_assert_eq(vb_plot_stab_figure(&d, 0, NULL, NULL, &sel, 1, NULL, &fig, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "selected pole 9"), "%s", err.message);
    double f[3] = {1, 3, 2}, b[3] = {1, 2, 3};
    cr_assert_eq(vb_plot_stab_figure(&d, 3, f, b, NULL, 0, NULL, &fig, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "not increasing"), "%s", err.message);
    f[2] = 4, b[1] = NAN;
    cr_assert_eq(vb_plot_stab_figure(&d, 3, f, b, NULL, 0, NULL, &fig, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "line 2"), "%s", err.message);
    cr_assert_null(fig);
}

Test(plot_stab, out_of_memory_at_every_allocation)
{
    vb_stab_diagram d = diagram();
    size_t sel[1] = {6};
    double f[4] = {10, 20, 30, 40}, b[4] = {1, 0, 3, 2};
    for (long n = 1;; n++) {
        vb_figure *fig = NULL;
        vb_alloc_fail_at(n, 0);
        int st = vb_plot_stab_figure(&d, 4, f, b, sel, 1, "t", &fig, NULL);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(st, VB_OK);
            vb_figure_free(fig);
            break;
        }
        cr_assert_eq(st, VB_ENOMEM, "allocation %ld: status %d", n, st);
        cr_assert_null(fig);
    }
}
