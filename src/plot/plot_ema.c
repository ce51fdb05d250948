/*
 * plot_ema.c: the EMA figures (vibra/plot/plot_ema.h): auto-MAC colour map,
 * mode shapes on the geometry with overlaid frames, measured against
 * synthesised FRF.
 *
 * Frames: the displacement of a complex shape psi at phase theta is
 * Re(psi e^{i theta}); frames at theta = k pi / n_frames, k = 0..n-1, cover
 * half a period (the other half mirrors them), the first in the palette's
 * first colour, the rest lighter through the palette.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/mac.h"
#include "vibra/plot/plot_ema.h"
#include "vibra/plot/plot_stab.h"

#define PI_  3.1415926535897932384626433832795
#define LAB  48
#define GREY 7

static vb_plot_owned *owned_new(const char *title)
{
    vb_plot_owned *o = vb_calloc(1, sizeof *o);
    if (!o) return NULL;
    size_t n = strlen(title) + 1;
    char *t = vb_plot_owned_alloc(o, n, 1);
    if (!t) {
        vb_figure_free(&o->fig);
        return NULL;
    }
    memcpy(t, title, n);
    o->fig.title = t;
    return o;
}

static int finish(vb_plot_owned *o, int st, vb_figure **fig, vb_error *err)
{
    if (st == VB_OK) {
        *fig = &o->fig;
        return VB_OK;
    }
    vb_figure_free(&o->fig);
    return st == VB_ENOMEM ? vb_error_set(err, VB_ENOMEM, "out of memory for the figure") : st;
}

/* ---- MAC ---- */

/* Sub-cells per MAC cell: the map is drawn on a grid sub times finer, each
 * cell repeated, so every mode's cell is a clear square whatever way the
 * renderer places the first and last cells; sub = max(4, 48 / n) keeps the
 * grid near 48 x 48 cells (a small SVG). */
static size_t sub_cells(size_t n)
{
    return n >= 12 ? 4 : 48 / n;
}

static int mac_build(vb_plot_owned *o, const vb_ema_result *r)
{
    size_t n = r->n_modes, no = r->n_out, sub = sub_cells(n), ng = n * sub;
    double *ax = vb_plot_owned_alloc(o, n, sizeof(double));
    double *gx = vb_plot_owned_alloc(o, ng, sizeof(double));
    double *z = vb_plot_owned_alloc(o, ng * ng, sizeof(double));
    double *sh = vb_plot_owned_alloc(o, 2 * n * no, sizeof(double));
    char *lab = vb_plot_owned_alloc(o, n, LAB);
    const char **labp = vb_plot_owned_alloc(o, n, sizeof(char *));
    vb_colormap *map = vb_plot_owned_alloc(o, 1, sizeof *map);
    vb_panel *p = vb_plot_owned_alloc(o, 1, sizeof *p);
    if (!ax || !gx || !z || !sh || !lab || !labp || !map || !p) return VB_ENOMEM;
    for (size_t k = 0; k < ng; k++)
        gx[k] = 0.5 + ((double)k + 0.5) / (double)sub;
    for (size_t m = 0; m < n; m++) {
        ax[m] = (double)(m + 1);
        memcpy(sh + m * no, r->mode[m].shape_re, no * sizeof(double));
        memcpy(sh + (n + m) * no, r->mode[m].shape_im, no * sizeof(double));
        snprintf(lab + m * LAB, LAB, "%.4g", r->mode[m].freq_hz);
        labp[m] = lab + m * LAB;
    }
    double *mac = vb_malloc(n * n * sizeof *mac);
    if (!mac) return VB_ENOMEM;
    vb_mac_matrix(no, n, sh, sh + n * no, no, n, sh, sh + n * no, no, mac);
    for (size_t i = 0; i < ng; i++)
        for (size_t j = 0; j < ng; j++)
            z[i + ng * j] = mac[(i / sub) * n + j / sub];
    free(mac);
    *map = (vb_colormap){
        .nx = ng, .ny = ng, .x = gx, .y = gx, .z = z, .label = "MAC", .zmin = 0, .zmax = 1};
    vb_axis a = {.label = "mode (Hz)",
                 .min = 0.5,
                 .max = (double)n + 0.5,
                 .n_ticks = n,
                 .tick_at = ax,
                 .tick_labels = labp};
    *p = (vb_panel){.x = a, .y = a, .map = map, .legend = VB_LEGEND_NONE};
    o->fig.n_panels = 1, o->fig.panels = p, o->fig.width_px = 640, o->fig.height_px = 560;
    return VB_OK;
}

int vb_plot_ema_mac_figure(const vb_ema_result *res, vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    if (res->n_modes < 2)
        return vb_error_set(err, VB_EINVAL, "MAC plot: needs at least 2 modes, the result has %zu",
                            res->n_modes);
    vb_plot_owned *o = owned_new("auto-MAC of the identified modes");
    if (!o) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    return finish(o, mac_build(o, res), fig, err);
}

/* ---- FRF ---- */

static int frf_build(vb_plot_owned *o, const vb_frfset *set, const vb_ema_result *r, size_t oi,
                     size_t ri, vb_error *err)
{
    size_t nk = r->k_hi - r->k_lo, nf = set->n_out * set->n_ref, j = ri * set->n_out + oi;
    double *sre = vb_malloc(nf * nk * sizeof *sre), *sim = vb_malloc(nf * nk * sizeof *sim);
    double *f = vb_plot_owned_alloc(o, nk, sizeof(double));
    double *y = vb_plot_owned_alloc(o, 4 * nk, sizeof(double));
    vb_series *s = vb_plot_owned_alloc(o, 4, sizeof *s);
    vb_panel *p = vb_plot_owned_alloc(o, 2, sizeof *p);
    int st = sre && sim && f && y && s && p ? VB_OK : VB_ENOMEM;
    if (!st) st = vb_ema_synthesise(set, r, sre, sim, err);
    size_t n = 0; /* lines drawn: both magnitudes > 0 (log axis; accelerance is 0 at 0 Hz) */
    for (size_t k = 0; !st && k < nk; k++) {
        double hr = set->re[j * set->n_freq + r->k_lo + k],
               hi = set->im[j * set->n_freq + r->k_lo + k];
        double gr = sre[j * nk + k], gi = sim[j * nk + k];
        if (!(hypot(hr, hi) > 0) || !(hypot(gr, gi) > 0)) continue;
        f[n] = set->freq_hz[r->k_lo + k];
        y[n] = hypot(hr, hi);
        y[nk + n] = hypot(gr, gi);
        y[2 * nk + n] = atan2(hi, hr) * 180 / PI_;
        y[3 * nk + n] = atan2(gi, gr) * 180 / PI_;
        n++;
    }
    free(sre);
    free(sim);
    if (!st && n < 2)
        st = vb_error_set(err, VB_EINVAL, "FRF plot: fewer than 2 lines with a magnitude above 0");
    if (st) return st;
    s[0] = (vb_series){.label = "measured", .n = n, .x = f, .y = y, .color = 0};
    s[1] =
        (vb_series){.label = "synthesised", .n = n, .x = f, .y = y + nk, .color = 1, .dashed = 1};
    s[2] = (vb_series){.label = "measured", .n = n, .x = f, .y = y + 2 * nk, .color = 0};
    s[3] = (vb_series){
        .label = "synthesised", .n = n, .x = f, .y = y + 3 * nk, .color = 1, .dashed = 1};
    p[0] = (vb_panel){.x = {.label = "frequency (Hz)"},
                      .y = {.label = set->unit[0] ? set->unit : "|H|", .scale = VB_AXIS_LOG},
                      .n_series = 2,
                      .series = s,
                      .legend = VB_LEGEND_SHOW};
    p[1] = (vb_panel){.x = {.label = "frequency (Hz)"},
                      .y = {.label = "phase (deg)", .min = -180, .max = 180},
                      .n_series = 2,
                      .series = s + 2,
                      .legend = VB_LEGEND_NONE};
    o->fig.n_panels = 2, o->fig.panels = p, o->fig.share_x = 1, o->fig.height_px = 700;
    return VB_OK;
}

int vb_plot_ema_frf_figure(const vb_frfset *set, const vb_ema_result *res, size_t o, size_t r,
                           vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    if (o >= set->n_out || r >= set->n_ref)
        return vb_error_set(err, VB_EINVAL, "FRF plot: FRF (%zu, %zu) is not in the %zu x %zu set",
                            o + 1, r + 1, set->n_out, set->n_ref);
    char a[VB_DOF_NAME_MAX + 8], b[VB_DOF_NAME_MAX + 8], t[160];
    vb_dof_label_format(&set->out[o], a, sizeof a);
    vb_dof_label_format(&set->ref[r], b, sizeof b);
    snprintf(t, sizeof t, "FRF %s / %s, %s fit error %.2g", a, b, vb_ema_method_name(res->method),
             res->fit_error ? res->fit_error[r * set->n_out + o] : 0);
    vb_plot_owned *ow = owned_new(t);
    if (!ow) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    return finish(ow, frf_build(ow, set, res, o, r, err), fig, err);
}

/* ---- shapes ---- */

typedef struct shape_ctx {
    const vb_frfset *set;
    const vb_ema_result *res;
    const vb_geometry *g;
    size_t nm, nfr;
    double scale;
    int ax, ay; /* plane axes */
} shape_ctx;

/* The drawing plane: the two axes with the largest score, the score being
 * the geometry's extent along the axis plus, for an axis some response
 * DOF moves along, half the largest extent (a shear building on a line
 * still shows its sway). */
static void plane(const vb_geometry *g, const vb_frfset *set, int *ax, int *ay, double *extent)
{
    double e[3], emax = 0, sc[3];
    for (int c = 0; c < 3; c++) {
        double lo = g->xyz[c], hi = g->xyz[c];
        for (size_t i = 1; i < g->n_points; i++) {
            lo = fmin(lo, g->xyz[3 * i + c]);
            hi = fmax(hi, g->xyz[3 * i + c]);
        }
        e[c] = hi - lo;
        emax = fmax(emax, e[c]);
    }
    if (!(emax > 0)) emax = 1;
    for (int c = 0; c < 3; c++) {
        int used = 0;
        for (size_t o = 0; o < set->n_out; o++)
            used |= abs(set->out[o].dir) == c + 1;
        sc[c] = e[c] + (used ? 0.5 * emax : 0) + 1e-9 * (3 - c); /* ties: x before y before z */
    }
    int lo = sc[0] <= sc[1] && sc[0] <= sc[2] ? 0 : sc[1] <= sc[2] ? 1 : 2;
    *ax = lo == 0 ? 1 : 0;
    *ay = lo == 2 ? 1 : 2;
    *extent = emax;
}

/* Complex displacement (3 per point) of mode m: d[6 p + 2 c + {0, 1}]. */
static void displacement(const shape_ctx *c, size_t m, double *d, double *dmax)
{
    const vb_geometry *g = c->g;
    memset(d, 0, 6 * g->n_points * sizeof *d);
    for (size_t o = 0; o < c->set->n_out; o++) {
        int dir = c->set->out[o].dir, a = dir < 0 ? -dir : dir;
        if (a < 1 || a > 3) continue;
        size_t p = vb_geometry_find(g, c->set->out[o].point);
        double sg = dir < 0 ? -1 : 1;
        d[6 * p + 2 * (a - 1)] += sg * c->res->mode[m].shape_re[o];
        d[6 * p + 2 * (a - 1) + 1] += sg * c->res->mode[m].shape_im[o];
    }
    *dmax = 0;
    for (size_t i = 0; i < 6 * g->n_points; i += 2)
        *dmax = fmax(*dmax, hypot(d[i], d[i + 1]));
}

static int shapes_geom(vb_plot_owned *o, const shape_ctx *c)
{
    const vb_geometry *g = c->g;
    int lines = g->n_lines > 0;
    size_t per = lines ? g->n_lines : 1, npts = lines ? 2 : g->n_points;
    size_t nser = c->nm * (c->nfr + 1) * per;
    vb_series *s = vb_plot_owned_alloc(o, nser, sizeof *s);
    double *xy = vb_plot_owned_alloc(o, 2 * nser * npts, sizeof(double));
    vb_panel *p = vb_plot_owned_alloc(o, c->nm, sizeof *p);
    char *lab = vb_plot_owned_alloc(o, c->nm, LAB);
    double *d = vb_malloc(6 * g->n_points * sizeof *d),
           *pos = vb_malloc(2 * g->n_points * sizeof *pos);
    int st = s && xy && p && lab && d && pos ? VB_OK : VB_ENOMEM;
    double extent;
    int ax, ay;
    plane(g, c->set, &ax, &ay, &extent);
    size_t k = 0;
    for (size_t m = 0; !st && m < c->nm; m++) {
        double dmax;
        displacement(c, m, d, &dmax);
        double amp = dmax > 0 ? c->scale * extent / dmax : 0;
        size_t first = k;
        for (size_t fr = 0; fr <= c->nfr; fr++) { /* fr = 0: undeformed */
            double th = fr ? (double)(fr - 1) * PI_ / (double)c->nfr : 0, w = fr ? amp : 0;
            double cs = cos(th), sn = sin(th);
            for (size_t q = 0; q < g->n_points; q++) {
                pos[2 * q] =
                    g->xyz[3 * q + ax] + w * (d[6 * q + 2 * ax] * cs - d[6 * q + 2 * ax + 1] * sn);
                pos[2 * q + 1] =
                    g->xyz[3 * q + ay] + w * (d[6 * q + 2 * ay] * cs - d[6 * q + 2 * ay + 1] * sn);
            }
            for (size_t l = 0; l < per; l++, k++) {
                double *x = xy + 2 * k * npts, *y = x + npts;
                for (size_t i = 0; i < npts; i++) {
                    size_t q = lines ? g->line[2 * l + i] : i;
                    x[i] = pos[2 * q], y[i] = pos[2 * q + 1];
                }
                s[k] = (vb_series){.label = l    ? NULL
                                            : fr ? (fr == 1 ? "deformed" : NULL)
                                                 : "undeformed",
                                   .n = npts,
                                   .x = x,
                                   .y = y,
                                   .style = lines ? VB_SERIES_LINE_POINTS : VB_SERIES_SCATTER,
                                   .color = fr ? (int)((fr - 1) % 6) : GREY,
                                   .dashed = fr == 0,
                                   .line_width = fr == 1 ? 1.8 : 1.0};
            }
        }
        snprintf(lab + m * LAB, LAB, "mode %zu: %.4g Hz, %.2f %%", m + 1, c->res->mode[m].freq_hz,
                 100 * c->res->mode[m].zeta);
        static const char *const AX[] = {"x", "y", "z"};
        p[m] = (vb_panel){.title = lab + m * LAB,
                          .x = {.label = AX[ax]},
                          .y = {.label = AX[ay]},
                          .n_series = k - first,
                          .series = s + first,
                          .legend = VB_LEGEND_NONE};
    }
    free(d);
    free(pos);
    if (st) return st;
    o->fig.n_panels = c->nm, o->fig.panels = p;
    o->fig.n_cols = c->nm < 3 ? c->nm : 3;
    o->fig.height_px = (int)(340 * ((c->nm + 2) / 3));
    o->fig.width_px = 1000;
    return VB_OK;
}

/* Without geometry: the shape components (real, imaginary) against the response index. */
static int shapes_index(vb_plot_owned *o, const shape_ctx *c)
{
    size_t no = c->set->n_out;
    vb_series *s = vb_plot_owned_alloc(o, 2 * c->nm, sizeof *s);
    double *v = vb_plot_owned_alloc(o, (2 * c->nm + 1) * no, sizeof(double));
    vb_panel *p = vb_plot_owned_alloc(o, c->nm, sizeof *p);
    char *lab = vb_plot_owned_alloc(o, c->nm, LAB);
    if (!s || !v || !p || !lab) return VB_ENOMEM;
    for (size_t i = 0; i < no; i++)
        v[i] = (double)(i + 1);
    for (size_t m = 0; m < c->nm; m++) {
        double *re = v + (2 * m + 1) * no, *im = re + no;
        memcpy(re, c->res->mode[m].shape_re, no * sizeof(double));
        memcpy(im, c->res->mode[m].shape_im, no * sizeof(double));
        s[2 * m] = (vb_series){
            .label = "real", .n = no, .x = v, .y = re, .style = VB_SERIES_LINE_POINTS, .color = 0};
        s[2 * m + 1] = (vb_series){.label = "imaginary",
                                   .n = no,
                                   .x = v,
                                   .y = im,
                                   .style = VB_SERIES_LINE_POINTS,
                                   .color = 1,
                                   .dashed = 1};
        snprintf(lab + m * LAB, LAB, "mode %zu: %.4g Hz", m + 1, c->res->mode[m].freq_hz);
        p[m] = (vb_panel){.title = lab + m * LAB,
                          .x = {.label = "response"},
                          .y = {.label = "shape", .min = -1.1, .max = 1.1},
                          .n_series = 2,
                          .series = s + 2 * m,
                          .legend = m == 0 ? VB_LEGEND_SHOW : VB_LEGEND_NONE};
    }
    o->fig.n_panels = c->nm, o->fig.panels = p, o->fig.n_cols = c->nm < 3 ? c->nm : 3;
    o->fig.share_y = 1, o->fig.width_px = 1000, o->fig.height_px = (int)(320 * ((c->nm + 2) / 3));
    return VB_OK;
}

int vb_plot_ema_shapes_figure(const vb_frfset *set, const vb_ema_result *res,
                              const vb_geometry *geom, const vb_ema_shape_plot_opts *opts,
                              vb_figure **fig, vb_error *err)
{
    *fig = NULL;
    vb_ema_shape_plot_opts d = {0, 0, 0};
    if (!opts) opts = &d;
    if (res->n_modes == 0) return vb_error_set(err, VB_EINVAL, "shape plot: no mode to draw");
    shape_ctx c = {set,
                   res,
                   geom,
                   res->n_modes,
                   opts->n_frames ? opts->n_frames : 4,
                   opts->scale > 0 ? opts->scale : 0.15,
                   0,
                   1};
    size_t mx = opts->max_modes ? opts->max_modes : 6;
    if (c.nm > mx) c.nm = mx;
    if (c.nfr > 12) c.nfr = 12;
    for (size_t o = 0; geom && o < set->n_out; o++)
        if (vb_geometry_find(geom, set->out[o].point) == (size_t)-1)
            return vb_error_set(err, VB_EINVAL,
                                "shape plot: response point '%s' is not a point of the geometry",
                                set->out[o].point);
    vb_plot_owned *o = owned_new(geom ? "mode shapes on the test geometry (undeformed grey, "
                                        "deformed over half a period)"
                                      : "mode shapes (normalised, largest component 1)");
    if (!o) return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    return finish(o, geom ? shapes_geom(o, &c) : shapes_index(o, &c), fig, err);
}

/* ---- stabilisation ---- */

int vb_plot_ema_stab_figure(const vb_frfset *set, const vb_ema_result *res, vb_figure **fig,
                            vb_error *err)
{
    *fig = NULL;
    if (res->stab.n_orders == 0)
        return vb_error_set(err, VB_EINVAL,
                            "stabilisation plot: method %s makes no diagram "
                            "(lsce and lscf do)",
                            vb_ema_method_name(res->method));
    size_t nk = res->k_hi - res->k_lo, ns = 0;
    double *P = vb_malloc(set->n_freq * sizeof *P);
    size_t *sel = vb_malloc((res->n_modes + 1) * sizeof *sel);
    if (!P || !sel) {
        free(P);
        free(sel);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the figure");
    }
    vb_frfset_power_sum(set, P);
    for (size_t m = 0; m < res->n_modes; m++)
        if (res->mode[m].stab_index < res->stab.n_poles) sel[ns++] = res->mode[m].stab_index;
    char title[96];
    snprintf(title, sizeof title, "stabilisation diagram (%s), %zu modes selected",
             vb_ema_method_name(res->method), ns);
    int st = vb_plot_stab_figure(&res->stab, nk, set->freq_hz + res->k_lo, P + res->k_lo, sel, ns,
                                 title, fig, err);
    free(P);
    free(sel);
    return st;
}
