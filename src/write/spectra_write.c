/*
 * spectra_write.c: response spectra, ground-motion measures, shock spectra
 * and RSA results as CSV, JSON and tables (vibra/spectra_io.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "write/finite_impl.h"
#include "vibra/base/numconv.h"
#include "vibra/write/json.h"
#include "vibra/write/spectra_write.h"

static int done(FILE *out)
{
    return ferror(out) ? VB_EIO : VB_OK;
}

/* v with the fewest digits that read back as v (numconv.h). */
static void num(FILE *out, double v, char sep)
{
    char buf[VB_NUMCONV_BUF + 1];
    size_t n = vb_numconv_format(v, buf);
    buf[n] = sep;
    fwrite(buf, 1, n + 1, out);
}

/* The numbers each writer prints, all finite (finite_impl.h). */
static int rspec_finite(const vb_rspec *rs)
{
    size_t n = rs->n_damping * rs->n_periods;
    const double *v[] = {rs->sd_m,     rs->sv_m_s, rs->sa_m_s2, rs->psv_m_s,
                         rs->psa_m_s2, rs->t_sd_s, rs->t_sv_s,  rs->t_sa_s};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!vb_write_finite(n, v[i])) return 0;
    return vb_write_finite(rs->n_periods, rs->period_s);
}

static int gm_finite(const vb_gm *g)
{
    const double v[] = {g->pga_m_s2, g->t_pga_s, g->pgv_m_s,   g->t_pgv_s,
                        g->pgd_m,    g->t_pgd_s, g->arias_m_s, g->cav_m_s,
                        g->d5_95_s,  g->t5_s,    g->t95_s,     g->predominant_period_s};
    return vb_write_finite(sizeof v / sizeof v[0], v);
}

static int srs_finite(const vb_srs *s)
{
    return vb_write_finite(s->n, s->primary_pos) && vb_write_finite(s->n, s->primary_neg) &&
           vb_write_finite(s->n, s->residual_pos) && vb_write_finite(s->n, s->residual_neg);
}

static int rsa_finite(const vb_rsa *r)
{
    size_t m = r->n_modes, ns = r->n_springs;
    const double *per_mode[] = {
        r->period_s, r->participation, r->effective_mass_kg, r->cumulative_mass_pct,
        r->psa_m_s2, r->sd_m,          r->modal_base_shear_n};
    for (size_t i = 0; i < sizeof per_mode / sizeof per_mode[0]; i++)
        if (!vb_write_finite(m, per_mode[i])) return 0;
    return vb_write_finite(r->n_dofs * m, r->modal_disp_m) &&
           vb_write_finite(ns * m, r->modal_force_n) &&
           vb_write_finite(r->n_dofs, r->floor_displacement_m) && vb_write_finite(ns, r->drift_m) &&
           vb_write_finite(ns, r->storey_shear_n) && isfinite(r->base_shear_n);
}

static void csv_comment(FILE *out, const vb_record_info *in)
{
    fprintf(out,
            "# record '%s' (%s, %zu samples, dt %.9g s), units in file %s, converted to "
            "m/s2; values in SI units\n",
            in->source, vb_record_format_name(in->record->format), in->record->n, in->record->dt_s,
            vb_units_name(in->record->file_units));
}

static void json_record(vb_json *js, const vb_record_info *in)
{
    vb_json_string(js, "record", in->source);
    vb_json_string(js, "record_format", vb_record_format_name(in->record->format));
    vb_json_string(js, "units_in_file", vb_units_name(in->record->file_units));
    vb_json_string(js, "units", "m/s2");
    vb_json_integer(js, "n_samples", (long long)in->record->n);
    vb_json_number(js, "dt_s", in->record->dt_s);
}

/* The result's quantity columns in output order; absent (NULL) ones are skipped. */
static size_t rspec_columns(const vb_rspec *rs, const char **name, const double **col)
{
    const char *names[] = {"sd_m",     "sv_m_s", "sa_m_s2", "psv_m_s",
                           "psa_m_s2", "t_sd_s", "t_sv_s",  "t_sa_s"};
    const double *cols[] = {rs->sd_m,     rs->sv_m_s, rs->sa_m_s2, rs->psv_m_s,
                            rs->psa_m_s2, rs->t_sd_s, rs->t_sv_s,  rs->t_sa_s};
    size_t k = 0;
    for (size_t c = 0; c < 8; c++)
        if (cols[c]) name[k] = names[c], col[k++] = cols[c];
    return k;
}

int vb_rspec_write_csv(FILE *out, const vb_record_info *in, const vb_rspec *rs)
{
    if (!rspec_finite(rs)) return VB_ERANGE;
    const char *name[8];
    const double *col[8];
    size_t nc = rspec_columns(rs, name, col);
    csv_comment(out, in);
    fprintf(out, "damping,period_s,freq_hz");
    for (size_t c = 0; c < nc; c++)
        fprintf(out, ",%s", name[c]);
    fprintf(out, "\n");
    for (size_t d = 0; d < rs->n_damping; d++)
        for (size_t p = 0; p < rs->n_periods; p++) {
            size_t j = d * rs->n_periods + p;
            num(out, rs->damping[d], ',');
            num(out, rs->period_s[p], ',');
            num(out, 1 / rs->period_s[p], nc ? ',' : '\n');
            for (size_t c = 0; c < nc; c++)
                num(out, col[c][j], c + 1 < nc ? ',' : '\n');
        }
    return done(out);
}

static void json_array(vb_json *js, const char *key, size_t n, const double *v)
{
    vb_json_array_begin(js, key);
    for (size_t i = 0; i < n; i++)
        vb_json_number(js, NULL, v[i]);
    vb_json_array_end(js);
}

int vb_rspec_write_json(FILE *out, const vb_record_info *in, const vb_rspec *rs)
{
    if (!rspec_finite(rs)) return VB_ERANGE;
    vb_json js;
    vb_json_init(&js, out);
    vb_json_object_begin(&js, NULL);
    json_record(&js, in);
    vb_json_string(&js, "method", "exact piecewise-linear recurrence (Nigam-Jennings)");
    json_array(&js, "period_s", rs->n_periods, rs->period_s);
    vb_json_array_begin(&js, "resample_factor");
    for (size_t p = 0; p < rs->n_periods; p++)
        vb_json_integer(&js, NULL, rs->resample[p]);
    vb_json_array_end(&js);
    vb_json_array_begin(&js, "spectra");
    size_t np = rs->n_periods;
    const char *name[8];
    const double *col[8];
    size_t nc = rspec_columns(rs, name, col);
    for (size_t d = 0; d < rs->n_damping; d++) {
        size_t o = d * np;
        vb_json_object_begin(&js, NULL);
        vb_json_number(&js, "damping", rs->damping[d]);
        for (size_t c = 0; c < nc; c++)
            json_array(&js, name[c], np, col[c] + o);
        vb_json_object_end(&js);
    }
    vb_json_array_end(&js);
    vb_json_object_end(&js);
    vb_json_finish(&js);
    return vb_json_status(&js);
}

static const char *baseline_text(int p)
{
    static const char *t[] = {"none", "linear velocity baseline removed (least squares)",
                              "quadratic velocity baseline removed (least squares)",
                              "cubic velocity baseline removed (least squares)"};
    return p >= 0 && p <= 3 ? t[p] : "?";
}

static const char *integration_text(vb_gm_integration rule)
{
    return rule == VB_GM_LINEAR ? "linear (exact on the linear interpolant)"
                                : "samples (rectangle rule dt*sum)";
}

int vb_gm_write_table(FILE *out, const vb_record_info *in, const vb_gm *g)
{
    if (!gm_finite(g)) return VB_ERANGE;
    fprintf(out, "record: %s (%s, %zu samples, dt %.6g s, units in file %s)\n", in->source,
            vb_record_format_name(in->record->format), in->record->n, in->record->dt_s,
            vb_units_name(in->record->file_units));
    fprintf(out, "%-34s %14.6g m/s2  (%.4g g) at %.4g s\n", "PGA", g->pga_m_s2,
            g->pga_m_s2 / VB_G_STANDARD, g->t_pga_s);
    fprintf(out, "%-34s %14.6g m/s   at %.4g s\n", "PGV", g->pgv_m_s, g->t_pgv_s);
    fprintf(out, "%-34s %14.6g m     at %.4g s\n", "PGD", g->pgd_m, g->t_pgd_s);
    fprintf(out, "%-34s %s\n", "baseline (PGV, PGD)", baseline_text(g->baseline_order));
    fprintf(out, "%-34s %s\n", "integration (Arias, CAV, D5-95)", integration_text(g->integration));
    fprintf(out, "%-34s %14.6g m/s\n", "Arias intensity", g->arias_m_s);
    fprintf(out, "%-34s %14.6g m/s\n", "cumulative absolute velocity", g->cav_m_s);
    fprintf(out, "%-34s %14.6g s     (%.4g to %.4g s)\n", "significant duration D5-95", g->d5_95_s,
            g->t5_s, g->t95_s);
    fprintf(out, "%-34s %14.6g s     (5 %% damped PSA peak)\n", "predominant period",
            g->predominant_period_s);
    return done(out);
}

int vb_gm_write_json(FILE *out, const vb_record_info *in, const vb_gm *g)
{
    if (!gm_finite(g)) return VB_ERANGE;
    vb_json js;
    vb_json_init(&js, out);
    vb_json_object_begin(&js, NULL);
    json_record(&js, in);
    vb_json_number(&js, "pga_m_s2", g->pga_m_s2);
    vb_json_number(&js, "pga_g", g->pga_m_s2 / VB_G_STANDARD);
    vb_json_number(&js, "t_pga_s", g->t_pga_s);
    vb_json_number(&js, "pgv_m_s", g->pgv_m_s);
    vb_json_number(&js, "t_pgv_s", g->t_pgv_s);
    vb_json_number(&js, "pgd_m", g->pgd_m);
    vb_json_number(&js, "t_pgd_s", g->t_pgd_s);
    vb_json_integer(&js, "baseline_order", g->baseline_order);
    vb_json_string(&js, "baseline", baseline_text(g->baseline_order));
    vb_json_string(&js, "integration", vb_gm_integration_name(g->integration));
    vb_json_number(&js, "arias_intensity_m_s", g->arias_m_s);
    vb_json_number(&js, "cav_m_s", g->cav_m_s);
    vb_json_number(&js, "d5_95_s", g->d5_95_s);
    vb_json_number(&js, "t5_s", g->t5_s);
    vb_json_number(&js, "t95_s", g->t95_s);
    vb_json_number(&js, "predominant_period_s", g->predominant_period_s);
    vb_json_object_end(&js);
    vb_json_finish(&js);
    return vb_json_status(&js);
}

static const char *srs_unit(vb_srs_quantity q)
{
    return q == VB_SRS_ABS_ACCEL    ? "abs_accel_m_s2"
           : q == VB_SRS_PSEUDO_VEL ? "pseudo_vel_m_s"
                                    : "rel_disp_m";
}

int vb_srs_write_csv(FILE *out, const vb_record_info *in, const vb_srs *s, vb_srs_peak peak)
{
    if (!srs_finite(s)) return VB_ERANGE;
    csv_comment(out, in);
    fprintf(out, "freq_hz,%s_%s\n", vb_srs_peak_name(peak), srs_unit(s->quantity));
    for (size_t i = 0; i < s->n; i++)
        num(out, s->freq_hz[i], ','), num(out, vb_srs_value(s, peak, i), '\n');
    return done(out);
}

int vb_srs_write_json(FILE *out, const vb_record_info *in, const vb_srs *s, vb_srs_peak peak)
{
    if (!srs_finite(s)) return VB_ERANGE;
    vb_json js;
    vb_json_init(&js, out);
    vb_json_object_begin(&js, NULL);
    json_record(&js, in);
    vb_json_string(&js, "method", "ramp-invariant filter (Smallwood, ISO 18431-4)");
    vb_json_string(&js, "quantity", vb_srs_quantity_name(s->quantity));
    vb_json_string(&js, "unit",
                   s->quantity == VB_SRS_ABS_ACCEL    ? "m/s2"
                   : s->quantity == VB_SRS_PSEUDO_VEL ? "m/s"
                                                      : "m");
    vb_json_number(&js, "damping", s->zeta);
    vb_json_string(&js, "peak", vb_srs_peak_name(peak));
    json_array(&js, "freq_hz", s->n, s->freq_hz);
    vb_json_array_begin(&js, "value");
    for (size_t i = 0; i < s->n; i++)
        vb_json_number(&js, NULL, vb_srs_value(s, peak, i));
    vb_json_array_end(&js);
    json_array(&js, "primary_positive", s->n, s->primary_pos);
    json_array(&js, "primary_negative", s->n, s->primary_neg);
    json_array(&js, "residual_positive", s->n, s->residual_pos);
    json_array(&js, "residual_negative", s->n, s->residual_neg);
    vb_json_object_end(&js);
    vb_json_finish(&js);
    return vb_json_status(&js);
}

const char *vb_rsa_spring_name(const vb_model *m, size_t e, char *buf, size_t n)
{
    const vb_element *el = &m->elements[e];
    if (el->label) return el->label;
    size_t same = 0;
    for (size_t i = 0; i < e; i++) {
        const vb_element *o = &m->elements[i];
        same += o->kind == VB_ELEMENT_SPRING && !o->label && o->a == el->a && o->b == el->b;
    }
    int len = snprintf(buf, n, "%s-%s", el->a == VB_GROUND ? "ground" : m->dofs[el->a].name,
                       el->b == VB_GROUND ? "ground" : m->dofs[el->b].name);
    if (same && len > 0 && (size_t)len < n) snprintf(buf + len, n - (size_t)len, "#%zu", same + 1);
    return buf;
}

int vb_rsa_write_table(FILE *out, const vb_model *model, const vb_rsa *r)
{
    if (!rsa_finite(r)) return VB_ERANGE;
    fprintf(out, "model: %s\nmodal combination: %s, %zu modes, %.2f %% of the mass %.6g kg\n\n",
            model->name ? model->name : "(unnamed)", vb_rsa_combine_name(r->combine), r->n_modes,
            r->mass_pct_included, r->total_mass_kg);
    fprintf(out, "%4s %11s %12s %14s %7s %12s %12s %14s\n", "mode", "period_s", "particip.",
            "eff_mass_kg", "cum_%", "psa_m_s2", "sd_m", "base_shear_n");
    for (size_t j = 0; j < r->n_modes; j++)
        fprintf(out, "%4zu %11.5g %12.5g %14.6g %7.2f %12.5g %12.5g %14.6g\n", j + 1,
                r->period_s[j], r->participation[j], r->effective_mass_kg[j],
                r->cumulative_mass_pct[j], r->psa_m_s2[j], r->sd_m[j], r->modal_base_shear_n[j]);
    fprintf(out, "\npeak floor displacements (combined):\n");
    for (size_t d = 0; d < r->n_dofs; d++)
        fprintf(out, "  %-20s %14.6g m\n", model->dofs[d].name, r->floor_displacement_m[d]);
    fprintf(out, "\nsprings: inter-storey drift and storey shear (combined):\n");
    char buf[128];
    for (size_t k = 0; k < r->n_springs; k++)
        fprintf(out, "  %-20s %14.6g m %14.6g N\n",
                vb_rsa_spring_name(model, r->spring[k], buf, 128), r->drift_m[k],
                r->storey_shear_n[k]);
    fprintf(out, "\nbase shear: %.6g N\n", r->base_shear_n);
    return done(out);
}

static void json_mode(vb_json *js, const vb_model *model, const vb_rsa *r, size_t j)
{
    vb_json_object_begin(js, NULL);
    vb_json_integer(js, "mode", (long long)(j + 1));
    vb_json_number(js, "period_s", r->period_s[j]);
    vb_json_number(js, "participation", r->participation[j]);
    vb_json_number(js, "effective_mass_kg", r->effective_mass_kg[j]);
    vb_json_number(js, "effective_mass_cumulative_pct", r->cumulative_mass_pct[j]);
    vb_json_number(js, "psa_m_s2", r->psa_m_s2[j]);
    vb_json_number(js, "sd_m", r->sd_m[j]);
    vb_json_number(js, "base_shear_n", r->modal_base_shear_n[j]);
    vb_json_object_begin(js, "displacement_m");
    for (size_t d = 0; d < r->n_dofs; d++)
        vb_json_number(js, model->dofs[d].name, VB_AT(r->modal_disp_m, r->n_dofs, d, j));
    vb_json_object_end(js);
    char buf[128];
    vb_json_object_begin(js, "storey_shear_n");
    for (size_t k = 0; k < r->n_springs; k++)
        vb_json_number(js, vb_rsa_spring_name(model, r->spring[k], buf, 128),
                       VB_AT(r->modal_force_n, r->n_springs, k, j));
    vb_json_object_end(js);
    vb_json_object_end(js);
}

static void json_springs(vb_json *js, const vb_model *model, const vb_rsa *r, const char *key,
                         const double *v)
{
    char buf[128];
    vb_json_object_begin(js, key);
    for (size_t k = 0; k < r->n_springs; k++)
        vb_json_number(js, vb_rsa_spring_name(model, r->spring[k], buf, 128), v[k]);
    vb_json_object_end(js);
}

int vb_rsa_write_json(FILE *out, const vb_model *model, const vb_rsa *r)
{
    if (!rsa_finite(r)) return VB_ERANGE;
    vb_json js;
    vb_json_init(&js, out);
    vb_json_object_begin(&js, NULL);
    vb_json_string(&js, "model", model->name ? model->name : "");
    vb_json_string(&js, "combination", vb_rsa_combine_name(r->combine));
    vb_json_integer(&js, "n_modes", (long long)r->n_modes);
    vb_json_number(&js, "total_mass_kg", r->total_mass_kg);
    vb_json_number(&js, "mass_included_pct", r->mass_pct_included);
    vb_json_bool(&js, "mass_warning", r->mass_warning);
    vb_json_number(&js, "base_shear_n", r->base_shear_n);
    vb_json_object_begin(&js, "floor_displacement_m");
    for (size_t d = 0; d < r->n_dofs; d++)
        vb_json_number(&js, model->dofs[d].name, r->floor_displacement_m[d]);
    vb_json_object_end(&js);
    json_springs(&js, model, r, "drift_m", r->drift_m);
    json_springs(&js, model, r, "storey_shear_n", r->storey_shear_n);
    vb_json_array_begin(&js, "modes");
    for (size_t j = 0; j < r->n_modes; j++)
        json_mode(&js, model, r, j);
    vb_json_array_end(&js);
    vb_json_object_end(&js);
    vb_json_finish(&js);
    return vb_json_status(&js);
}
