/*
 * report_modal.c: the report's model and modes sections (vibra/report.h).
 *
 * Numbers are shown with 4 significant digits, as m×10ⁿ outside
 * [10⁻³, 10⁶), each with its unit: translational DOFs in kg, N/m, N·s/m;
 * rotational ones in kg·m², N·m/rad, N·m·s/rad.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_label_internal.h"
#include "report/report_impl.h"
#include "base/util_internal.h"
#include "vibra/report/report.h"
#include "vibra/base/alloc.h"

#define CELL VB_REPORT_CELL

void vb_report_quantity(char *buf, size_t n, double v, const char *unit)
{
    double a = fabs(v);
    char num[48];
    int e = a > 0 ? (int)floor(log10(a)) : 0;
    if (a > 0) { /* round to 4 significant digits first: 9.99996 is 10.00 */
        a = round(a / pow(10.0, e - 3)) * pow(10.0, e - 3);
        e = (int)floor(log10(a) + 1e-12);
    }
    if (a == 0 || (e >= -3 && e < 4)) {
        snprintf(num, sizeof num, "%.4g", a);
    } else if (e >= 4 && e < 6) { /* 420 800: thousands apart by a narrow no-break space */
        snprintf(num, sizeof num, "%.0f\xe2\x80\xaf%03.0f", floor(a / 1000), fmod(a, 1000));
    } else {
        char p[VB_PLOT_TICK_LABEL_MAX];
        vb_plot_power_label(e, p, sizeof p);
        double m = a / pow(10.0, e);
        if (fabs(m - 1.0) < 1e-12)
            snprintf(num, sizeof num, "%s", p);
        else
            snprintf(num, sizeof num, "%.4g×%s", m, p);
    }
    snprintf(buf, n, "%s%s%s%s", v < 0 ? "−" : "", num, unit[0] ? " " : "", unit);
}

static int rotational(const vb_model *m, const vb_element *e)
{
    if (e->torsional) return 1;
    long ends[2] = {e->a, e->b};
    for (int i = 0; i < 2; i++)
        if (ends[i] != VB_GROUND && m->dofs[ends[i]].kind == VB_DOF_ROTATION) return 1;
    return 0;
}

static const char *dof_name(const vb_model *m, long i)
{
    return i == VB_GROUND ? "ground" : m->dofs[i].name;
}

int vb_report_grid_init(vb_report_grid *g, size_t rows, size_t cols)
{
    g->n_rows = rows;
    g->n_cols = cols;
    size_t n = rows * cols > 0 ? rows * cols : 1;
    g->text = vb_calloc(n, VB_REPORT_CELL);
    g->cells = vb_calloc(n, sizeof *g->cells);
    if (!g->text || !g->cells) {
        free(g->text);
        free(g->cells);
        return VB_ENOMEM;
    }
    for (size_t i = 0; i < rows * cols; i++)
        g->cells[i] = g->text + i * VB_REPORT_CELL;
    return VB_OK;
}

char *vb_report_cell(vb_report_grid *g, size_t r, size_t c)
{
    return g->text + (r * g->n_cols + c) * VB_REPORT_CELL;
}

void vb_report_grid_free(vb_report_grid *g)
{
    free(g->text);
    free(g->cells);
}

int vb_report_grid_add(vb_report *rep, vb_report_grid *g, const char *caption,
                       const char *const *header, const int *numeric, vb_error *err)
{
    vb_report_table t = {.caption = caption,
                         .n_cols = g->n_cols,
                         .n_rows = g->n_rows,
                         .header = header,
                         .cells = g->cells,
                         .numeric = numeric};
    int s = vb_report_table_add(rep, &t, err);
    vb_report_grid_free(g);
    return s;
}

static int dof_table(vb_report *rep, const vb_model *m, vb_error *err)
{
    static const char *const header[] = {"DOF", "kind", "mass or inertia"};
    static const int numeric[] = {0, 0, 1};
    vb_report_grid g;
    if (vb_report_grid_init(&g, m->n_dofs, 3)) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; i < m->n_dofs; i++) {
        const vb_dof *d = &m->dofs[i];
        int rot = d->kind == VB_DOF_ROTATION;
        snprintf(vb_report_cell(&g, i, 0), CELL, "%s", d->name);
        snprintf(vb_report_cell(&g, i, 1), CELL, "%s",
                 vb_dof_kind_name(rot ? VB_DOF_ROTATION : VB_DOF_TRANSLATION));
        if (d->mass > 0)
            vb_report_quantity(vb_report_cell(&g, i, 2), CELL, d->mass, rot ? "kg·m²" : "kg");
        else
            snprintf(vb_report_cell(&g, i, 2), CELL, "massless (condensed)");
    }
    return vb_report_grid_add(rep, &g, "Degrees of freedom", header, numeric, err);
}

static int element_table(vb_report *rep, const vb_model *m, vb_error *err)
{
    static const char *const header[] = {"element", "between", "value"};
    static const int numeric[] = {0, 0, 1};
    vb_report_grid g;
    if (vb_report_grid_init(&g, m->n_elements, 3))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; i < m->n_elements; i++) {
        const vb_element *e = &m->elements[i];
        int rot = rotational(m, e), spring = e->kind == VB_ELEMENT_SPRING;
        const char *kind = spring ? (e->torsional ? "shaft" : "spring") : "damper";
        if (e->label)
            snprintf(vb_report_cell(&g, i, 0), CELL, "%s '%s'", kind, e->label);
        else
            snprintf(vb_report_cell(&g, i, 0), CELL, "%s", kind);
        snprintf(vb_report_cell(&g, i, 1), CELL, "%s – %s", dof_name(m, e->a), dof_name(m, e->b));
        const char *unit = spring ? (rot ? "N·m/rad" : "N/m") : (rot ? "N·m·s/rad" : "N·s/m");
        vb_report_quantity(vb_report_cell(&g, i, 2), CELL, e->value, unit);
    }
    return vb_report_grid_add(rep, &g, "Elements", header, numeric, err);
}

static void damping_text(const vb_model *m, char *buf, size_t n)
{
    size_t dampers = 0;
    for (size_t i = 0; i < m->n_elements; i++)
        dampers += m->elements[i].kind == VB_ELEMENT_DAMPER;
    char extra[160] = "";
    const vb_damping *d = &m->damping;
    if (d->kind == VB_DAMPING_RAYLEIGH) {
        char a[48], b[48];
        vb_report_quantity(a, sizeof a, d->alpha, "1/s");
        vb_report_quantity(b, sizeof b, d->beta, "s");
        snprintf(extra, sizeof extra, "Rayleigh, α = %s, β = %s", a, b);
    } else if (d->kind == VB_DAMPING_MODAL && d->n_zeta == 1) {
        snprintf(extra, sizeof extra, "modal, ζ = %.3g %% in every mode", 100 * d->zeta[0]);
    } else if (d->kind == VB_DAMPING_MODAL) {
        snprintf(extra, sizeof extra, "modal, %zu ratios", d->n_zeta);
    }
    if (extra[0] && dampers)
        snprintf(buf, n, "%s, plus %zu element damper%s", extra, dampers, dampers > 1 ? "s" : "");
    else if (extra[0])
        snprintf(buf, n, "%s", extra);
    else if (dampers)
        snprintf(buf, n, "%zu element damper%s", dampers, dampers > 1 ? "s" : "");
    else
        snprintf(buf, n, "none (undamped)");
}

int vb_report_model(vb_report *rep, const vb_model *m, const vb_system *sys, vb_error *err)
{
    size_t springs = 0, dampers = 0;
    for (size_t i = 0; i < m->n_elements; i++) {
        if (m->elements[i].kind == VB_ELEMENT_SPRING)
            springs++;
        else
            dampers++;
    }
    char v[6][128];
    snprintf(v[0], sizeof v[0], "%s", m->name ? m->name : "(unnamed)");
    snprintf(v[1], sizeof v[1], "%s", m->source ? m->source : "built in code");
    snprintf(v[2], sizeof v[2], "%zu (%zu with mass, %zu massless)", m->n_dofs, sys->n,
             m->n_dofs - sys->n);
    snprintf(v[3], sizeof v[3], "%zu (%zu spring%s, %zu damper%s)", m->n_elements, springs,
             springs == 1 ? "" : "s", dampers, dampers == 1 ? "" : "s");
    double inertia = 0;
    for (size_t i = 0; i < m->n_dofs; i++)
        if (m->dofs[i].kind == VB_DOF_ROTATION) inertia += m->dofs[i].mass;
    if (inertia > 0 && vb_system_total_mass(sys) == 0)
        vb_report_quantity(v[4], sizeof v[4], inertia, "kg·m²");
    else
        vb_report_quantity(v[4], sizeof v[4], vb_system_total_mass(sys), "kg");
    damping_text(m, v[5], sizeof v[5]);
    const char *keys[6] = {"model",
                           "file",
                           "degrees of freedom",
                           "elements",
                           inertia > 0 && vb_system_total_mass(sys) == 0
                               ? "total rotational inertia"
                               : "total translational mass",
                           "damping"};
    const char *vals[6] = {v[0], v[1], v[2], v[3], v[4], v[5]};
    int s;
    if ((s = vb_report_section(rep, "Model", err)) ||
        (s = vb_report_facts(rep, 6, keys, vals, err)) || (s = dof_table(rep, m, err)) ||
        (s = element_table(rep, m, err)))
        return s;
    return VB_OK;
}

static double cumulative_pct(const vb_modes *m, size_t upto)
{
    double sum = 0;
    for (size_t j = 0; j <= upto; j++)
        sum += m->effective_mass[j];
    return m->total_mass > 0 ? 100.0 * sum / m->total_mass : 0.0;
}

/* Participation is reported only when some DOF translates (r ≠ 0). */
static int has_participation(const vb_modes *m)
{
    return m->total_mass > 0;
}

static void dash_or(char *c, int ok, double v, const char *fmt_pct)
{
    if (!ok)
        snprintf(c, CELL, "–");
    else if (fmt_pct)
        snprintf(c, CELL, fmt_pct, v);
    else
        vb_report_quantity(c, CELL, v, "");
}

static void mode_row(vb_report_grid *g, const vb_modes *m, size_t j)
{
    int el = m->kind[j] == VB_MODE_ELASTIC;
    size_t c = 0;
    const char *kind = el ? "" : m->kind[j] == VB_MODE_RIGID ? " (rigid)" : " (unstable)";
    snprintf(vb_report_cell(g, j, c++), CELL, "%zu%s", j + 1, kind);
    dash_or(vb_report_cell(g, j, c++), el, m->freq_hz[j], NULL);
    dash_or(vb_report_cell(g, j, c++), el, m->omega_rad_s[j], NULL);
    dash_or(vb_report_cell(g, j, c++), el, m->period_s[j], NULL);
    if (m->damped) {
        int osc = m->damped_kind[j] != VB_DAMPED_NOT_OSCILLATORY;
        dash_or(vb_report_cell(g, j, c++), osc, 100.0 * m->zeta[j], "%.3g");
        dash_or(vb_report_cell(g, j, c++), osc, m->damped_freq_hz[j], NULL);
    }
    if (has_participation(m)) {
        vb_report_quantity(vb_report_cell(g, j, c++), CELL, m->participation[j], "");
        vb_report_quantity(vb_report_cell(g, j, c++), CELL, m->effective_mass[j], "");
        snprintf(vb_report_cell(g, j, c), CELL, "%.1f", cumulative_pct(m, j));
    }
}

static int modes_table(vb_report *rep, const vb_modes *m, vb_error *err)
{
    static const char *const base[] = {"mode", "f (Hz)", "ω (rad/s)", "T (s)"};
    static const char *const damp[] = {"ζ (%)", "f_d (Hz)"};
    static const char *const part[] = {"Γ (√kg)", "effective mass (kg)", "cumulative (%)"};
    static const int numeric[] = {0, 1, 1, 1, 1, 1, 1, 1, 1};
    const char *header[9];
    size_t cols = 0;
    for (size_t i = 0; i < 4; i++)
        header[cols++] = base[i];
    for (size_t i = 0; m->damped && i < 2; i++)
        header[cols++] = damp[i];
    for (size_t i = 0; has_participation(m) && i < 3; i++)
        header[cols++] = part[i];
    vb_report_grid g;
    if (vb_report_grid_init(&g, m->n, cols)) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t j = 0; j < m->n; j++)
        mode_row(&g, m, j);
    return vb_report_grid_add(rep, &g,
                              has_participation(m)
                                  ? "Natural frequencies, damping and participation"
                                  : "Natural frequencies and damping",
                              header, numeric, err);
}

/* DOFs x (up to 8) elastic modes, each column scaled to a largest |value| of 1. */
#define SHAPE_COLS 8
static int shape_table(vb_report *rep, const vb_model *model, const vb_modes *m, vb_error *err)
{
    size_t idx[SHAPE_COLS], n = 0;
    for (size_t j = 0; j < m->n && n < SHAPE_COLS; j++)
        if (m->kind[j] == VB_MODE_ELASTIC) idx[n++] = j;
    if (n == 0) return VB_OK;
    char head[SHAPE_COLS + 1][CELL];
    const char *header[SHAPE_COLS + 1];
    int numeric[SHAPE_COLS + 1] = {0};
    snprintf(head[0], CELL, "DOF");
    for (size_t c = 0; c < n; c++) {
        snprintf(head[c + 1], CELL, "mode %zu", idx[c] + 1);
        numeric[c + 1] = 1;
    }
    for (size_t c = 0; c <= n; c++)
        header[c] = head[c];
    vb_report_grid g;
    if (vb_report_grid_init(&g, m->n_full, n + 1))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t c = 0; c < n; c++) {
        double big = 0;
        for (size_t d = 0; d < m->n_full; d++)
            big = fmax(big, fabs(VB_AT(m->shape_full, m->n_full, d, idx[c])));
        for (size_t d = 0; d < m->n_full; d++) {
            double v = big > 0 ? VB_AT(m->shape_full, m->n_full, d, idx[c]) / big : 0.0;
            snprintf(vb_report_cell(&g, d, c + 1), CELL, "%s%.4f", v < -5e-5 ? "−" : "", fabs(v));
        }
    }
    for (size_t d = 0; d < m->n_full; d++)
        snprintf(vb_report_cell(&g, d, 0), CELL, "%s", model->dofs[d].name);
    return vb_report_grid_add(rep, &g, "Mode shapes, each mode scaled to a largest amplitude of 1",
                              header, numeric, err);
}

static void modes_intro(const vb_modes *modes, char *text, size_t n)
{
    const char *damping = !modes->damped ? ""
                          : modes->proportional
                              ? " Damping is classical: ζ and the damped frequency f_d come "
                                "from the modal damping matrix."
                              : " Damping is non-proportional: ζ and the damped frequency f_d "
                                "come from the state-space eigenproblem.";
    const char *participation =
        has_participation(modes)
            ? " Participation Γ = φᵀ M r and effective mass Γ² are for ground motion along "
              "every translational DOF (influence vector r); the effective masses sum to the "
              "total translational mass."
            : "";
    snprintf(text, n, "Undamped modes of K φ = ω² M φ, mass-normalised (φᵀ M φ = 1).%s%s", damping,
             participation);
}

int vb_report_modes(vb_report *rep, const vb_model *model, const vb_modes *modes, vb_error *err)
{
    int s;
    if ((s = vb_report_section(rep, "Modes", err))) return s;
    char text[640];
    modes_intro(modes, text, sizeof text);
    if ((s = vb_report_paragraph(rep, text, err)) || (s = modes_table(rep, modes, err))) return s;
    vb_figure *fig = NULL;
    vb_error fig_err;
    if (vb_plot_modes_figure(model, modes, NULL, &fig, &fig_err)) {
        if (fig_err.status == VB_ENOMEM) return vb_error_set(err, VB_ENOMEM, "out of memory");
        /* no elastic mode: the table says why; no figure */
        return vb_report_paragraph(rep, "No elastic mode to draw.", err);
    }
    s = vb_report_figure(rep, fig,
                         "Mode shapes, each scaled to a largest amplitude of 1, DOFs in model "
                         "order.",
                         err);
    vb_figure_free(fig);
    return s ? s : shape_table(rep, model, modes, err);
}
