/*
 * plot_spectra.c: response-spectrum and tripartite figures
 * (vibra/plot_spectra.h).
 *
 * Tripartite diagonals: with x the period T, constant SD = D is the line
 * PSV = 2πD/T and constant PSA = A is PSV = A·T/(2π) (with x = f: 2πfD and
 * A/(2πf)); straight on log-log axes, so two end points each. The decades
 * drawn are those whose line enters the box [x0, x1] × [y0, y1], the y range
 * being the data's rounded out to whole decades; PLplot clips the rest.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "base/util_internal.h"
#include "vibra/plot/plot_spectra.h"
#include "vibra/base/alloc.h"

#define LABEL_MAX 48
#define MAX_DIAG  40 /* diagonals per family at most */

static vb_plot_owned *new_owned(vb_error *err)
{
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) vb_error_set(err, VB_ENOMEM, "out of memory");
    return o;
}

static int fail(vb_plot_owned *o, vb_error *err, int status, const char *what)
{
    vb_figure_free(&o->fig);
    return vb_error_set(err, status, "%s", what);
}

int vb_plot_rspec_figure(const vb_rspec *rs, const char *title, int log_axes, vb_figure **fig,
                         vb_error *err)
{
    *fig = NULL;
    if (!rs || rs->n_periods < 2 || rs->n_damping < 1)
        return vb_error_set(err, VB_EINVAL, "spectrum plot: need at least 2 periods");
    if (!rs->psa_m_s2) return vb_error_set(err, VB_EINVAL, "spectrum plot: PSA was not computed");
    vb_plot_owned *o = new_owned(err);
    if (!o) return VB_ENOMEM;
    vb_series *s = vb_plot_owned_alloc(o, rs->n_damping, sizeof *s);
    char *text = vb_plot_owned_alloc(o, rs->n_damping, LABEL_MAX);
    vb_panel *p = vb_plot_owned_alloc(o, 1, sizeof *p);
    if (!s || !text || !p) return fail(o, err, VB_ENOMEM, "out of memory");
    for (size_t d = 0; d < rs->n_damping; d++) {
        snprintf(text + d * LABEL_MAX, LABEL_MAX, "ζ = %.3g %%", 100 * rs->damping[d]);
        s[d].label = text + d * LABEL_MAX;
        s[d].n = rs->n_periods;
        s[d].x = rs->period_s;
        s[d].y = rs->psa_m_s2 + d * rs->n_periods;
        s[d].color = -1;
    }
    p->x.label = "period (s)";
    p->y.label = "pseudo-acceleration PSA (m/s²)";
    p->x.scale = p->y.scale = log_axes ? VB_AXIS_LOG : VB_AXIS_LINEAR;
    p->n_series = rs->n_damping;
    p->series = s;
    p->legend = VB_LEGEND_SHOW;
    o->fig.title = title ? title : "Response spectrum";
    o->fig.n_panels = 1;
    o->fig.panels = p;
    *fig = &o->fig;
    return VB_OK;
}

static int check_tripartite(const vb_tripartite *t, double *x0, double *x1, double *y0, double *y1,
                            vb_error *err)
{
    if (!t || t->n < 2 || t->n_curves < 1 || !t->x || !t->psv)
        return vb_error_set(err, VB_EINVAL, "tripartite plot: need at least 2 points");
    *x0 = *y0 = INFINITY;
    *x1 = *y1 = 0;
    for (size_t i = 0; i < t->n; i++) {
        if (!(t->x[i] > 0) || !isfinite(t->x[i]))
            return vb_error_set(err, VB_EINVAL, "tripartite plot: x %g is not positive", t->x[i]);
        *x0 = fmin(*x0, t->x[i]), *x1 = fmax(*x1, t->x[i]);
        for (size_t c = 0; c < t->n_curves; c++) {
            double v = t->psv[c][i];
            if (!(v > 0) || !isfinite(v))
                return vb_error_set(err, VB_EINVAL,
                                    "tripartite plot: curve %zu point %zu: PSV %g is not positive "
                                    "(log axes)",
                                    c + 1, i + 1, v);
            *y0 = fmin(*y0, v), *y1 = fmax(*y1, v);
        }
    }
    if (!(*x1 > *x0)) return vb_error_set(err, VB_EINVAL, "tripartite plot: empty x range");
    *y0 = pow(10, floor(log10(*y0)));
    *y1 = pow(10, ceil(log10(*y1)));
    if (*y1 <= *y0) *y1 = 10 * *y0;
    return VB_OK;
}

/* Decade exponents [e0, e1] of constant-SD (fam 0) or constant-PSA (fam 1)
 * lines crossing the box. PSV = k·q·x^p with q the constant, p = ∓1. */
static void family(const vb_tripartite *t, int fam, double x0, double x1, double y0, double y1,
                   int *e0, int *e1)
{
    /* q = PSV / (k x^p) over the box corners */
    int per = !t->x_is_freq;
    double k = fam == 0 ? VB_TWO_PI : 1 / VB_TWO_PI;
    int p = (fam == 0) == per ? -1 : 1; /* SD with period: 2πD/T; with freq: 2πfD */
    double qa = y0 / (k * pow(x0, p)), qb = y0 / (k * pow(x1, p));
    double qc = y1 / (k * pow(x0, p)), qd = y1 / (k * pow(x1, p));
    double lo = fmin(fmin(qa, qb), fmin(qc, qd)), hi = fmax(fmax(qa, qb), fmax(qc, qd));
    *e0 = (int)ceil(log10(lo) - 1e-9);
    *e1 = (int)floor(log10(hi) + 1e-9);
    if (*e1 - *e0 >= MAX_DIAG) *e0 = *e1 - MAX_DIAG + 1;
}

static size_t add_family(const vb_tripartite *t, int fam, double x0, double x1, double y0,
                         double y1, double *xy, vb_series *s)
{
    int e0, e1, per = !t->x_is_freq;
    family(t, fam, x0, x1, y0, y1, &e0, &e1);
    double k = fam == 0 ? VB_TWO_PI : 1 / VB_TWO_PI;
    int p = (fam == 0) == per ? -1 : 1;
    size_t m = 0;
    for (int e = e0; e <= e1; e++, m++) {
        double q = pow(10, e), *x = xy + 4 * m, *y = x + 2;
        x[0] = x0, x[1] = x1;
        y[0] = k * q * pow(x0, p), y[1] = k * q * pow(x1, p);
        s[m] = (vb_series){
            .n = 2, .x = x, .y = y, .color = fam == 0 ? 7 : 5, .dashed = 1, .line_width = 0.6};
    }
    return m;
}

int vb_plot_tripartite_figure(const vb_tripartite *t, vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    int s = check_tripartite(t, &x0, &x1, &y0, &y1, err);
    if (s) return s;
    vb_plot_owned *o = new_owned(err);
    if (!o) return VB_ENOMEM;
    size_t ns = t->n_curves + 2 * MAX_DIAG;
    vb_series *ser = vb_plot_owned_alloc(o, ns, sizeof *ser);
    double *xy = vb_plot_owned_alloc(o, 2 * MAX_DIAG * 4, sizeof *xy);
    vb_panel *p = vb_plot_owned_alloc(o, 1, sizeof *p);
    if (!ser || !xy || !p) return fail(o, err, VB_ENOMEM, "out of memory");
    size_t m = add_family(t, 0, x0, x1, y0, y1, xy, ser);
    m += add_family(t, 1, x0, x1, y0, y1, xy + 4 * MAX_DIAG, ser + m);
    for (size_t c = 0; c < t->n_curves; c++)
        ser[m + c] = (vb_series){.label = t->labels ? t->labels[c] : NULL,
                                 .n = t->n,
                                 .x = t->x,
                                 .y = t->psv[c],
                                 .color = (int)(c % 5),
                                 .line_width = 1.8};
    p->x.label = t->x_is_freq ? "frequency (Hz)" : "period (s)";
    p->y.label = "pseudo-velocity PSV (m/s)";
    p->x.scale = p->y.scale = VB_AXIS_LOG;
    p->x.min = x0, p->x.max = x1, p->y.min = y0, p->y.max = y1;
    p->n_series = m + t->n_curves;
    p->series = ser;
    p->legend = VB_LEGEND_AUTO;
    p->title = "dashed: SD = 10ⁿ m (grey), PSA = 10ⁿ m/s² (blue)";
    o->fig.title = t->title ? t->title : "Tripartite spectrum";
    o->fig.n_panels = 1;
    o->fig.panels = p;
    o->fig.height_px = 700;
    *fig = &o->fig;
    return VB_OK;
}
