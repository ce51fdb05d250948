/*
 * plot_modes.c: the mode-shape figure of a lumped model (vb_plot_modes_figure).
 *
 * Each elastic mode's amplitudes at every model DOF (shape_full), scaled so
 * the largest |amplitude| is 1, are joined in DOF order, starting from a
 * ground point of zero amplitude when the model is grounded. Vertical layout
 * (buildings, chains): DOFs are levels up the y axis, labelled with their
 * names, one panel per mode side by side titled "mode j · f Hz", sharing y;
 * the undeformed position is a dashed line at zero. Horizontal layout (the
 * default for shafts, where every DOF is a rotation): DOFs along x, all modes
 * in one panel with a legend.
 *
 * The figure and its arrays live in one vb_plot_owned, freed by vb_figure_free.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

#define DEFAULT_MAX_MODES 6
#define LABEL_MAX         64
#define MAX_NAMED         24 /* DOF names on the axis; longer chains name every k-th */

vb_modeshape_opts vb_modeshape_opts_default(void)
{
    vb_modeshape_opts o = {.max_modes = 0, .vertical = -1, .ground = 1};
    return o;
}

void *vb_plot_owned_alloc(vb_plot_owned *o, size_t n, size_t size)
{
    if (o->n_blocks >= VB_PLOT_OWNED_BLOCKS) return NULL;
    void *p = vb_calloc(n ? n : 1, size);
    if (p) o->blocks[o->n_blocks++] = p;
    return p;
}

void vb_figure_free(vb_figure *fig)
{
    if (!fig) return;
    vb_plot_owned *o = (vb_plot_owned *)fig; /* fig is the first member */
    for (size_t i = 0; i < o->n_blocks; i++)
        free(o->blocks[i]);
    free(o);
}

static int grounded(const vb_model *model)
{
    for (size_t e = 0; e < model->n_elements; e++)
        if (model->elements[e].a == VB_GROUND || model->elements[e].b == VB_GROUND) return 1;
    return 0;
}

/* Indices of the modes drawn: the elastic ones, in order, at most max. */
static size_t pick_modes(const vb_modes *modes, size_t max, size_t *idx)
{
    size_t n = 0;
    for (size_t j = 0; j < modes->n && n < max; j++)
        if (modes->kind[j] == VB_MODE_ELASTIC) idx[n++] = j;
    return n;
}

/* What the figure's arrays need. */
typedef struct plan {
    size_t n_modes, n_pts, g; /* modes drawn, points per shape, 1 if a ground point */
    size_t *idx;
    double *amp, *pos, *tick_at;
    const char **tick_labels;
    size_t n_ticks; /* DOF names shown: every one, or every k-th on long chains */
    char *text;     /* n_modes labels of LABEL_MAX */
    vb_series *series;
    vb_panel *panels;
    vb_marker *zero;
} plan;

static int alloc_plan(vb_plot_owned *o, const vb_model *model, const vb_modes *modes, size_t max,
                      int vertical, plan *P)
{
    P->idx = vb_plot_owned_alloc(o, modes->n, sizeof *P->idx);
    if (!P->idx) return VB_ENOMEM;
    P->n_modes = pick_modes(modes, max, P->idx);
    if (P->n_modes == 0) return VB_EINVAL;
    P->n_pts = model->n_dofs + P->g;
    P->amp = vb_plot_owned_alloc(o, P->n_modes * P->n_pts, sizeof *P->amp);
    P->pos = vb_plot_owned_alloc(o, P->n_pts, sizeof *P->pos);
    P->tick_at = vb_plot_owned_alloc(o, P->n_pts, sizeof *P->tick_at);
    P->tick_labels = vb_plot_owned_alloc(o, P->n_pts, sizeof *P->tick_labels);
    P->text = vb_plot_owned_alloc(o, P->n_modes, LABEL_MAX);
    P->series = vb_plot_owned_alloc(o, P->n_modes, sizeof *P->series);
    P->panels = vb_plot_owned_alloc(o, vertical ? P->n_modes : 1, sizeof *P->panels);
    P->zero = vb_plot_owned_alloc(o, 1, sizeof *P->zero);
    return P->amp && P->pos && P->tick_at && P->tick_labels && P->text && P->series && P->panels &&
                   P->zero
               ? VB_OK
               : VB_ENOMEM;
}

/* Scaled shape of mode j into amp (n_pts), ground point first when g. */
static void fill_shape(const vb_modes *modes, size_t j, size_t g, double *amp)
{
    double big = 0;
    for (size_t d = 0; d < modes->n_full; d++) {
        double v = fabs(VB_AT(modes->shape_full, modes->n_full, d, j));
        if (v > big) big = v;
    }
    if (g) amp[0] = 0.0;
    for (size_t d = 0; d < modes->n_full; d++)
        amp[d + g] = big > 0 ? VB_AT(modes->shape_full, modes->n_full, d, j) / big : 0.0;
}

static void fill_series(const vb_model *model, const vb_modes *modes, int vertical, plan *P)
{
    for (size_t i = 0; i < P->n_pts; i++)
        P->pos[i] = (double)i;
    size_t every = (P->n_pts + MAX_NAMED - 1) / MAX_NAMED;
    for (size_t i = 0; i < P->n_pts; i += every) {
        P->tick_at[P->n_ticks] = (double)i;
        P->tick_labels[P->n_ticks++] = (P->g && i == 0) ? "ground" : model->dofs[i - P->g].name;
    }
    for (size_t m = 0; m < P->n_modes; m++) {
        size_t j = P->idx[m];
        double *amp = P->amp + m * P->n_pts;
        char *label = P->text + m * LABEL_MAX;
        fill_shape(modes, j, P->g, amp);
        if (modes->kind[j] == VB_MODE_UNSTABLE) /* no frequency: a growth rate */
            snprintf(label, LABEL_MAX, "mode %zu · unstable", j + 1);
        else
            snprintf(label, LABEL_MAX, "mode %zu · %.4g Hz", j + 1, modes->freq_hz[j]);
        vb_series *s = &P->series[m];
        s->label = label;
        s->n = P->n_pts;
        s->x = vertical ? amp : P->pos;
        s->y = vertical ? P->pos : amp;
        s->style = VB_SERIES_LINE_POINTS;
        s->color = vertical ? 0 : -1;
    }
}

static void vertical_panels(plan *P)
{
    P->zero->x = 0.0;
    for (size_t m = 0; m < P->n_modes; m++) {
        vb_panel *pn = &P->panels[m];
        pn->title = P->series[m].label;
        pn->x.label = "normalised amplitude";
        pn->x.min = -1.25;
        pn->x.max = 1.25;
        pn->y.min = -0.3;
        pn->y.max = (double)P->n_pts - 0.7;
        pn->y.n_ticks = P->n_ticks;
        pn->y.tick_at = P->tick_at;
        pn->y.tick_labels = P->tick_labels;
        pn->n_series = 1;
        pn->series = &P->series[m];
        pn->n_markers = 1;
        pn->markers = P->zero;
        pn->legend = VB_LEGEND_NONE;
    }
}

static void horizontal_panel(plan *P)
{
    vb_panel *pn = &P->panels[0];
    pn->x.min = -0.3;
    pn->x.max = (double)P->n_pts - 0.7;
    pn->x.n_ticks = P->n_ticks;
    pn->x.tick_at = P->tick_at;
    pn->x.tick_labels = P->tick_labels;
    pn->y.label = "normalised amplitude";
    pn->y.min = -1.25;
    pn->y.max = 1.25;
    pn->n_series = P->n_modes;
    pn->series = P->series;
    pn->legend = VB_LEGEND_SHOW;
}

static int all_rotations(const vb_model *model)
{
    for (size_t d = 0; d < model->n_dofs; d++)
        if (model->dofs[d].kind != VB_DOF_ROTATION) return 0;
    return 1;
}

static int build(vb_plot_owned *o, const vb_model *model, const vb_modes *modes,
                 vb_modeshape_opts *opt, vb_error *err)
{
    if (opt->vertical < 0) opt->vertical = !all_rotations(model);
    plan P;
    memset(&P, 0, sizeof P);
    P.g = opt->ground && grounded(model);
    size_t max = opt->max_modes ? opt->max_modes : DEFAULT_MAX_MODES;
    int s = alloc_plan(o, model, modes, max, opt->vertical, &P);
    if (s == VB_EINVAL) return vb_error_set(err, s, "the model has no elastic mode to draw");
    if (s) return vb_error_set(err, s, "out of memory");
    fill_series(model, modes, opt->vertical, &P);
    if (opt->vertical)
        vertical_panels(&P);
    else
        horizontal_panel(&P);
    char *title = vb_plot_owned_alloc(o, 1, 256);
    if (!title) return vb_error_set(err, VB_ENOMEM, "out of memory");
    snprintf(title, 256, "Mode shapes%s%s", model->name ? ": " : "",
             model->name ? model->name : "");
    vb_figure *fig = &o->fig;
    fig->title = title;
    fig->panels = P.panels;
    fig->n_panels = opt->vertical ? P.n_modes : 1;
    fig->n_cols = fig->n_panels;
    fig->share_y = 1;
    fig->width_px = fig->n_panels > 3 ? (int)(250 * fig->n_panels) : 0;
    return VB_OK;
}

int vb_plot_modes_figure(const vb_model *model, const vb_modes *modes,
                         const vb_modeshape_opts *opts, vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    vb_modeshape_opts opt = opts ? *opts : vb_modeshape_opts_default();
    if (!model || !modes || modes->n_full != model->n_dofs || !modes->shape_full)
        return vb_error_set(err, VB_EINVAL, "mode shapes do not match the model's DOFs");
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) return vb_error_set(err, VB_ENOMEM, "out of memory");
    int s = build(o, model, modes, &opt, err);
    if (s) {
        vb_figure_free(&o->fig);
        return s;
    }
    *fig = &o->fig;
    return VB_OK;
}
