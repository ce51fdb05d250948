/*
 * report_rsa.c: the report's response-spectrum section
 * (vibra/report_rsa.h): vb_rsa_solve's results as facts, tables and the
 * design-spectrum figure with the modal periods marked. Numbers are shown
 * with 4 significant digits and their unit (vb_report_quantity).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/report_impl.h"
#include "vibra/report/report_rsa.h"

#define MAX_MARKED 6 /* modal periods marked in the figure */
#define LABEL      32

static const char *rule_text(vb_rsa_combine c)
{
    return c == VB_RSA_CQC    ? "CQC (Der Kiureghian correlation)"
           : c == VB_RSA_SRSS ? "SRSS (square root of the sum of squares)"
                              : "ABS (sum of absolute values, an upper bound)";
}

static int facts(vb_report *rep, const vb_rsa *r, const char *source, double zeta, vb_error *err)
{
    char v[6][VB_REPORT_CELL], m[VB_REPORT_CELL];
    snprintf(v[0], sizeof v[0], "%s", source ? source : "(given)");
    snprintf(v[1], sizeof v[1], "%.4g %%", 100 * zeta);
    snprintf(v[2], sizeof v[2], "%s", rule_text(r->combine));
    snprintf(v[3], sizeof v[3], "%zu", r->n_modes);
    vb_report_quantity(m, sizeof m, r->total_mass_kg, "kg");
    snprintf(v[4], sizeof v[4], "%.1f %% of %s", r->mass_pct_included, m);
    vb_report_quantity(v[5], sizeof v[5], r->base_shear_n, "N");
    const char *keys[] = {"spectrum",       "damping ratio",      "combination",
                          "modes included", "mass participation", "base shear"};
    const char *vals[] = {v[0], v[1], v[2], v[3], v[4], v[5]};
    return vb_report_facts(rep, 6, keys, vals, err);
}

static int mode_table(vb_report *rep, const vb_rsa *r, vb_error *err)
{
    static const char *const header[] = {"mode",     "T (s)",      "Γ",      "m_eff (kg)",
                                         "cum. (%)", "PSA (m/s²)", "SD (m)", "V (N)"};
    static const int numeric[] = {1, 1, 1, 1, 1, 1, 1, 1};
    vb_report_grid g;
    if (vb_report_grid_init(&g, r->n_modes, 8))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t j = 0; j < r->n_modes; j++) {
        snprintf(vb_report_cell(&g, j, 0), VB_REPORT_CELL, "%zu", j + 1);
        vb_report_quantity(vb_report_cell(&g, j, 1), VB_REPORT_CELL, r->period_s[j], "");
        vb_report_quantity(vb_report_cell(&g, j, 2), VB_REPORT_CELL, r->participation[j], "");
        vb_report_quantity(vb_report_cell(&g, j, 3), VB_REPORT_CELL, r->effective_mass_kg[j], "");
        snprintf(vb_report_cell(&g, j, 4), VB_REPORT_CELL, "%.1f", r->cumulative_mass_pct[j]);
        vb_report_quantity(vb_report_cell(&g, j, 5), VB_REPORT_CELL, r->psa_m_s2[j], "");
        vb_report_quantity(vb_report_cell(&g, j, 6), VB_REPORT_CELL, r->sd_m[j], "");
        vb_report_quantity(vb_report_cell(&g, j, 7), VB_REPORT_CELL, r->modal_base_shear_n[j], "");
    }
    return vb_report_grid_add(rep, &g,
                              "Per mode: period, participation factor, effective mass and its "
                              "cumulative share, spectral ordinates and modal base shear.",
                              header, numeric, err);
}

static int dof_table(vb_report *rep, const vb_model *model, const vb_rsa *r, vb_error *err)
{
    static const char *const header[] = {"DOF", "peak displacement (m)"};
    static const int numeric[] = {0, 1};
    vb_report_grid g;
    if (vb_report_grid_init(&g, r->n_dofs, 2)) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t d = 0; d < r->n_dofs; d++) {
        snprintf(vb_report_cell(&g, d, 0), VB_REPORT_CELL, "%s", model->dofs[d].name);
        vb_report_quantity(vb_report_cell(&g, d, 1), VB_REPORT_CELL, r->floor_displacement_m[d],
                           "");
    }
    return vb_report_grid_add(rep, &g, "Combined peak displacement of every DOF.", header, numeric,
                              err);
}

static int spring_table(vb_report *rep, const vb_model *model, const vb_rsa *r, vb_error *err)
{
    if (r->n_springs == 0) return VB_OK;
    static const char *const header[] = {"spring", "drift (m)", "storey shear (N)"};
    static const int numeric[] = {0, 1, 1};
    vb_report_grid g;
    if (vb_report_grid_init(&g, r->n_springs, 3))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t k = 0; k < r->n_springs; k++) {
        char name[VB_REPORT_CELL];
        snprintf(vb_report_cell(&g, k, 0), VB_REPORT_CELL, "%s",
                 vb_rsa_spring_name(model, r->spring[k], name, sizeof name));
        vb_report_quantity(vb_report_cell(&g, k, 1), VB_REPORT_CELL, r->drift_m[k], "");
        vb_report_quantity(vb_report_cell(&g, k, 2), VB_REPORT_CELL, r->storey_shear_n[k], "");
    }
    return vb_report_grid_add(rep, &g,
                              "Combined peak deformation (inter-storey drift) and force (storey "
                              "shear) of every spring.",
                              header, numeric, err);
}

static int figure(vb_report *rep, const vb_design_spectrum *sp, const vb_rsa *r, vb_error *err)
{
    size_t nm = r->n_modes < MAX_MARKED ? r->n_modes : MAX_MARKED;
    char text[MAX_MARKED][LABEL];
    vb_marker mk[MAX_MARKED];
    for (size_t j = 0; j < nm; j++) {
        snprintf(text[j], LABEL, "T%zu = %.3g s", j + 1, r->period_s[j]);
        mk[j] = (vb_marker){r->period_s[j], text[j]};
    }
    double top = 0;
    for (size_t i = 0; i < sp->n; i++)
        top = sp->psa_m_s2[i] > top ? sp->psa_m_s2[i] : top;
    vb_series s = {
        .label = "design spectrum", .n = sp->n, .x = sp->period_s, .y = sp->psa_m_s2, .color = -1};
    vb_panel p = {
        .x = {.label = "period (s)", .scale = sp->period_s[0] > 0 ? VB_AXIS_LOG : VB_AXIS_LINEAR},
        .y = {.label = "pseudo-acceleration PSA (m/s²)", .min = 0, .max = top > 0 ? 1.1 * top : 1},
        .n_series = 1,
        .series = &s,
        .n_markers = nm,
        .markers = mk};
    vb_figure fig = {.title = "Design spectrum", .n_panels = 1, .panels = &p};
    return vb_report_figure(rep, &fig, "Design spectrum PSA(T) with the modal periods marked.",
                            err);
}

static int section(vb_report *rep, const vb_model *model, const vb_design_spectrum *sp,
                   const char *source, const vb_rsa_opts *o, const vb_rsa *r, vb_error *err)
{
    char warn[256];
    snprintf(warn, sizeof warn,
             "Warning: the %zu modes included carry %.1f %% of the mass, less than %.4g %%; "
             "the combined results miss the rest.",
             r->n_modes, r->mass_pct_included, o->mass_target_pct);
    int s = vb_report_section(rep, "Response-spectrum analysis", err);
    if (!s)
        s = vb_report_paragraph(rep,
                                "Ground motion along every translational DOF. Each mode's peak "
                                "responses come from PSA at its period (linear interpolation in "
                                "T, SD = PSA/ω²) and are combined over the included modes.",
                                err);
    if (!s) s = facts(rep, r, source, o->zeta, err);
    if (!s && r->mass_warning) s = vb_report_paragraph(rep, warn, err);
    if (!s) s = mode_table(rep, r, err);
    if (!s) s = dof_table(rep, model, r, err);
    if (!s) s = spring_table(rep, model, r, err);
    return s ? s : figure(rep, sp, r, err);
}

int vb_report_rsa(vb_report *rep, const vb_model *model, const vb_system *sys,
                  const vb_modes *modes, const vb_design_spectrum *sp, const char *source,
                  const vb_rsa_opts *opts, vb_error *err)
{
    vb_rsa_opts o = opts ? *opts : vb_rsa_opts_default();
    vb_rsa r;
    int s = vb_rsa_solve(model, sys, modes, sp, &o, &r, err);
    if (s) return s;
    s = section(rep, model, sp, source, &o, &r, err);
    vb_rsa_free(&r);
    return s;
}
