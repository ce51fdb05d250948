/*
 * report_response.c: the report's frequency- and time-response sections
 * (see vibra/report_response.h). Numbers are shown with 4 significant digits
 * and their unit.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/model/system.h"
#include "base/util_internal.h"
#include "vibra/response/frf.h"
#include "vibra/plot/plot_response.h"
#include "vibra/report/report_response.h"
#include "vibra/response/transient.h"
#include "vibra/base/alloc.h"

#define CELL          48
#define MAX_PLOT_PTS  4000
#define MAX_STEPS     200000
#define PERIODS_SHOWN 10.0

/* The DOF of the first force load, else the last DOF with mass. */
static long input_dof(const vb_system *sys, const vb_loads *loads)
{
    for (size_t i = 0; loads && i < loads->n; i++)
        if (loads->load[i].kind != VB_LOAD_GROUND) return loads->load[i].dof;
    return (long)sys->dof[sys->n - 1];
}

/* Add an nr × nc table of CELL-byte strings (freed here, as is the pointer array). */
static int cells_table(vb_report *rep, size_t nr, size_t nc, char (*cells)[CELL],
                       const char *const *header, const char *caption, vb_error *err)
{
    const char **ptr = vb_calloc(nr * nc, sizeof *ptr);
    int *numeric = vb_calloc(nc, sizeof *numeric);
    int s = cells && ptr && numeric ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; s == VB_OK && i < nr * nc; i++)
        ptr[i] = cells[i];
    for (size_t j = 1; s == VB_OK && j < nc; j++)
        numeric[j] = 1; /* the first column names */
    vb_report_table t = {.caption = caption,
                         .n_cols = nc,
                         .n_rows = nr,
                         .header = header,
                         .cells = ptr,
                         .numeric = numeric};
    if (s == VB_OK) s = vb_report_table_add(rep, &t, err);
    free(cells), free(ptr), free(numeric);
    return s;
}

/* Row k of the peak table: f, |H|, phase, Q, ζ. */
static void peak_row(const vb_frf *f, size_t k, char (*cell)[CELL])
{
    const vb_frf_peak *p = &f->peaks[k];
    snprintf(cell[0], CELL, "%zu", k + 1);
    snprintf(cell[1], CELL, "%.4g", p->freq_hz);
    snprintf(cell[2], CELL, "%.4g", p->amplitude);
    snprintf(cell[3], CELL, "%.1f", p->phase_deg);
    if (p->has_bandwidth) {
        snprintf(cell[4], CELL, "%.4g", p->q);
        snprintf(cell[5], CELL, "%.4g", p->zeta);
    } else {
        strcpy(cell[4], "–");
        strcpy(cell[5], "–");
    }
}

static int peak_table(vb_report *rep, const vb_frf *f, vb_error *err)
{
    if (f->n_peaks == 0) return vb_report_paragraph(rep, "No resonance peak in the range.", err);
    size_t nr = f->n_peaks, nc = 6;
    char(*cells)[CELL] = vb_calloc(nr * nc, CELL);
    for (size_t k = 0; cells && k < nr; k++)
        peak_row(f, k, cells + k * nc);
    char amp[64];
    snprintf(amp, sizeof amp, "|H| (%s)", f->unit);
    const char *header[] = {"peak", "f (Hz)", amp, "phase (°)", "Q", "ζ (half-power)"};
    return cells_table(rep, nr, nc, cells, header,
                       "Resonances of the receptance, with Q and ζ from the half-power "
                       "bandwidth.",
                       err);
}

int vb_report_frf(vb_report *rep, const vb_model *model, const vb_system *sys,
                  const vb_loads *loads, vb_error *err)
{
    long in = input_dof(sys, loads);
    vb_frf f;
    int s = vb_frf_solve(sys, in, in, NULL, &f, err);
    if (s) return s;
    const char *name = model->dofs[in].name;
    char text[512], title[160];
    snprintf(text, sizeof text,
             "Driving-point receptance at %s: displacement per unit harmonic force there, from "
             "the complex solve of K(1 + iη) + iωC − ω²M at %zu frequencies, refined around "
             "each resonance so the tabulated peak is the true maximum.",
             name, f.n);
    snprintf(title, sizeof title, "receptance at %s", name);
    vb_figure *fig = NULL;
    if (!(s = vb_report_section(rep, "Frequency response", err)) &&
        !(s = vb_report_paragraph(rep, text, err)) &&
        !(s = vb_plot_frf_figure(&f, title, 0, &fig, err)))
        s = vb_report_figure(rep, fig, "Bode plot: |H| (log) over phase, peaks marked.", err);
    vb_figure_free(fig);
    if (!s) s = peak_table(rep, &f, err);
    vb_frf_free(&f);
    return s;
}

/* ---- time response ---- */

typedef struct keep {
    const vb_system *sys;
    size_t nf, stride, k, n, cap;
    double *t, *x, *v, *a; /* DOF-major, stride cap */
    double *xf, *peak_x, *peak_v, *peak_a, *t_peak;
    int bad;
} keep;

static void track(keep *K, const double *xf, double *peak, double *t_peak, double t)
{
    for (size_t d = 0; d < K->nf; d++)
        if (fabs(xf[d]) > peak[d]) {
            peak[d] = fabs(xf[d]);
            if (t_peak) t_peak[d] = t;
        }
}

static int keep_sink(void *u, double t, size_t n, const double *x, const double *v, const double *a)
{
    keep *K = u;
    const double *q[3] = {x, v, a};
    double *dst[3] = {K->x, K->v, K->a}, *pk[3] = {K->peak_x, K->peak_v, K->peak_a};
    int store = K->k++ % K->stride == 0 && K->n < K->cap;
    for (int j = 0; j < 3; j++) {
        for (size_t i = 0; i < n; i++)
            if (!isfinite(q[j][i])) return VB_ENOCONV;
        vb_system_expand(K->sys, 1, q[j], K->xf);
        track(K, K->xf, pk[j], j == 0 ? K->t_peak : NULL, t);
        for (size_t d = 0; store && d < K->nf; d++)
            dst[j][d * K->cap + K->n] = K->xf[d];
    }
    if (store) K->t[K->n++] = t;
    return VB_OK;
}

static int keep_alloc(keep *K, const vb_system *sys, size_t samples)
{
    memset(K, 0, sizeof *K);
    K->sys = sys, K->nf = sys->n_full;
    K->stride = samples > MAX_PLOT_PTS ? (samples + MAX_PLOT_PTS - 1) / MAX_PLOT_PTS : 1;
    K->cap = (samples + K->stride - 1) / K->stride;
    size_t nf = K->nf;
    K->t = vb_malloc(K->cap * sizeof(double));
    K->x = vb_malloc(K->cap * nf * sizeof(double)), K->v = vb_malloc(K->cap * nf * sizeof(double));
    K->a = vb_malloc(K->cap * nf * sizeof(double));
    K->xf = vb_util_zeros(nf), K->peak_x = vb_util_zeros(nf), K->peak_v = vb_util_zeros(nf);
    K->peak_a = vb_util_zeros(nf), K->t_peak = vb_util_zeros(nf);
    return K->t && K->x && K->v && K->a && K->xf && K->peak_x && K->peak_v && K->peak_a && K->t_peak
               ? VB_OK
               : VB_ENOMEM;
}

/* DOF-major blocks of K->n samples (the figure's layout) instead of K->cap. */
static void keep_compact(keep *K)
{
    for (size_t d = 1; d < K->nf; d++) {
        memmove(K->x + d * K->n, K->x + d * K->cap, K->n * sizeof(double));
        memmove(K->v + d * K->n, K->v + d * K->cap, K->n * sizeof(double));
        memmove(K->a + d * K->n, K->a + d * K->cap, K->n * sizeof(double));
    }
}

static void keep_free(keep *K)
{
    free(K->t), free(K->x), free(K->v), free(K->a);
    free(K->xf), free(K->peak_x), free(K->peak_v), free(K->peak_a), free(K->t_peak);
}

/* Duration and step of the run (file comment), from the modes and the loads. */
static int choose_run(const vb_system *sys, const vb_loads *loads, double *T, double *dt,
                      vb_error *err)
{
    double *om = vb_util_zeros(sys->n), wmin = INFINITY, wmax = 0, last = 0, slow = INFINITY;
    if (!om) return vb_error_set(err, VB_ENOMEM, "out of memory");
    int s = vb_system_natural_omega(sys, om, err);
    for (size_t r = 0; s == VB_OK && r < sys->n; r++)
        if (om[r] > 0) wmin = fmin(wmin, om[r]), wmax = fmax(wmax, om[r]);
    free(om);
    if (s) return s;
    if (!isfinite(wmin)) wmin = wmax = VB_TWO_PI; /* no elastic mode: 1 s scale */
    double T1 = VB_TWO_PI / wmin;
    for (size_t i = 0; i < loads->n; i++) {
        const vb_load *l = &loads->load[i];
        double end = l->kind == VB_LOAD_RAMP    ? l->t1_s
                     : l->kind == VB_LOAD_PULSE ? l->t0_s + l->duration_s
                     : l->n_samples             ? l->t_s[l->n_samples - 1]
                                                : l->t0_s;
        last = fmax(last, end);
        if ((l->kind == VB_LOAD_HARMONIC || l->kind == VB_LOAD_UNBALANCE) && l->freq_hz > 0)
            slow = fmin(slow, l->freq_hz);
    }
    *T = fmax(PERIODS_SHOWN * T1, last + 3 * T1);
    if (isfinite(slow)) *T = fmax(*T, 5.0 / slow);
    *dt = fmin(*T / 2000, VB_TWO_PI / wmax / 20);
    if (*T / *dt > MAX_STEPS) *dt = *T / MAX_STEPS;
    return VB_OK;
}

static void fmt(char *c, double v, const char *unit)
{
    snprintf(c, CELL, "%.4g %s", v, unit);
}

static int peaks_table(vb_report *rep, const vb_model *model, const keep *K, vb_error *err)
{
    size_t nr = model->n_dofs, nc = 5;
    char(*cells)[CELL] = vb_calloc(nr * nc, CELL);
    for (size_t d = 0; cells && d < nr; d++) {
        int rot = model->dofs[d].kind == VB_DOF_ROTATION;
        snprintf(cells[d * nc], CELL, "%s", model->dofs[d].name);
        fmt(cells[d * nc + 1], K->peak_x[d], rot ? "rad" : "m");
        fmt(cells[d * nc + 2], K->t_peak[d], "s");
        fmt(cells[d * nc + 3], K->peak_v[d], rot ? "rad/s" : "m/s");
        fmt(cells[d * nc + 4], K->peak_a[d], rot ? "rad/s²" : "m/s²");
    }
    const char *header[] = {"DOF", "max |x|", "at t", "max |v|", "max |a|"};
    return cells_table(rep, nr, nc, cells, header, "Peak response of every DOF over the run.", err);
}

static int response_text(vb_report *rep, const vb_loads *loads, double T, double dt, vb_error *err)
{
    int ground = 0;
    for (size_t i = 0; i < loads->n; i++)
        ground |= loads->load[i].kind == VB_LOAD_GROUND;
    char text[512];
    snprintf(text, sizeof text,
             "Response to the model file's %zu load(s) and %zu initial condition(s) over "
             "%.4g s, by the exact discretisation of the state-space equations (first-order "
             "hold; harmonic loads exact) with dt = %.4g s.%s",
             loads->n, loads->n_initial, T, dt,
             ground ? " With ground acceleration, motion is relative to the ground." : "");
    return vb_report_paragraph(rep, text, err);
}

int vb_report_response(vb_report *rep, const vb_model *model, const vb_system *sys,
                       const vb_loads *loads, vb_error *err)
{
    if (!loads || (loads->n == 0 && loads->n_initial == 0)) return VB_OK;
    double T = 0, dt = 0;
    int s = choose_run(sys, loads, &T, &dt, err);
    if (s) return s;
    vb_transient_opts o = vb_transient_opts_default();
    o.duration_s = T, o.dt_s = dt, o.steps_per_period = 0;
    keep K;
    if (keep_alloc(&K, sys, (size_t)ceil(T / dt) + 2)) {
        keep_free(&K);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    s = vb_transient_solve(sys, loads, &o, keep_sink, &K, err);
    if (s == VB_ENOCONV) vb_error_set(err, s, "the time response diverged (unstable model?)");
    vb_figure *fig = NULL;
    if (!s) keep_compact(&K);
    if (!s && !(s = vb_report_section(rep, "Time response", err)) &&
        !(s = response_text(rep, loads, T, dt, err)) &&
        !(s = vb_plot_history_figure(model, K.n, K.t, K.x, K.v, K.a, "time response", &fig, err))) {
        s = vb_report_figure(rep, fig, "Displacement, velocity and acceleration of every DOF.",
                             err);
    }
    vb_figure_free(fig);
    if (!s) s = peaks_table(rep, model, &K, err);
    keep_free(&K);
    return s;
}
