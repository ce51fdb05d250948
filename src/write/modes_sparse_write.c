/*
 * modes_sparse_write.c: the modes of a sparse model as a table, CSV and JSON
 * (vibra/write/modes_sparse_write.h), in the dense writers' layout plus the
 * Lanczos run's facts (shift, Sturm count, residual per mode).
 */
#include <math.h>
#include <string.h>

#include "vibra/write/json.h"
#include "vibra/write/modes_sparse_write.h"
#include "write/finite_impl.h"

#define RPM_PER_HZ 60.0

static double cumulative_pct(const vb_modes_sparse *m, size_t upto)
{
    double s = 0;
    for (size_t j = 0; j <= upto; j++)
        s += m->effective_mass[j];
    return m->total_mass > 0 ? 100.0 * s / m->total_mass : 0.0;
}

static int finite_all(const vb_modes_sparse *m)
{
    size_t k = m->n_modes;
    if (!isfinite(m->total_mass) || !isfinite(m->sigma)) return 0;
    return vb_write_finite(k, m->omega_rad_s) && vb_write_finite(k, m->freq_hz) &&
           vb_write_finite(k, m->period_s) && vb_write_finite(k, m->participation) &&
           vb_write_finite(k, m->effective_mass) && vb_write_finite(k, m->residual) &&
           vb_write_finite(m->n * k, m->shape);
}

static void method_line(FILE *out, const vb_modes_sparse *m)
{
    fprintf(out,
            "method: shift-invert Lanczos (ARPACK) on a sparse factor (CHOLMOD), shift "
            "%.6g rad^2/s^2, %zu Lanczos vectors, %zu iterations\n",
            m->sigma, m->ncv, m->iterations);
    if (m->band)
        fprintf(out, "band %.6g to %.6g Hz: %zu modes by the Sturm counts, %zu found\n",
                m->band_hz[0], m->band_hz[1], m->sturm_count, m->n_modes);
}

static size_t count_massless(const vb_model *model)
{
    size_t c = 0;
    for (size_t d = 0; d < model->n_dofs; d++)
        c += !(model->dofs[d].mass > 0);
    return c;
}

static void table_shapes(FILE *out, const vb_model *model, const vb_modes_sparse *m)
{
    size_t width = 3;
    for (size_t d = 0; d < model->n_dofs; d++)
        if (strlen(model->dofs[d].name) > width) width = strlen(model->dofs[d].name);
    for (size_t j0 = 0; j0 < m->n_modes; j0 += 8) {
        size_t j1 = j0 + 8 < m->n_modes ? j0 + 8 : m->n_modes;
        fprintf(out, "\nmode shapes (mass-normalised, 1/sqrt(kg) or 1/sqrt(kg m^2)):\n%-*s",
                (int)width, "dof");
        for (size_t j = j0; j < j1; j++)
            fprintf(out, " %12s%zu", "mode ", j + 1);
        fputc('\n', out);
        for (size_t d = 0; d < model->n_dofs; d++) {
            fprintf(out, "%-*s", (int)width, model->dofs[d].name);
            for (size_t j = j0; j < j1; j++)
                fprintf(out, " %13.6g", m->shape[j * m->n + d]);
            fputc('\n', out);
        }
    }
}

int vb_modes_sparse_write_table(FILE *out, const vb_model *model, const vb_modes_sparse *m)
{
    if (!finite_all(m)) return VB_ERANGE;
    fprintf(out, "model: %s\n", model->name ? model->name : "(unnamed)");
    fprintf(out, "dofs: %zu (%zu massless, kept), total translational mass %.6g kg\n",
            model->n_dofs, count_massless(model), m->total_mass);
    method_line(out, m);
    fprintf(out, "\n%4s  %-9s %12s %10s %12s %11s %12s %14s %7s %10s\n", "mode", "kind", "freq_hz",
            "rpm", "omega_rad_s", "period_s", "particip.", "eff_mass_kg", "cum_%", "residual");
    for (size_t j = 0; j < m->n_modes; j++) {
        fprintf(out, "%4zu  %-9s ", j + 1, vb_mode_kind_name(m->kind[j]));
        if (m->kind[j] == VB_MODE_UNSTABLE)
            fprintf(out, "%12s %10s %12.6g ", "-", "-", m->omega_rad_s[j]);
        else
            fprintf(out, "%12.6g %10.6g %12.6g ", m->freq_hz[j], RPM_PER_HZ * m->freq_hz[j],
                    m->omega_rad_s[j]);
        if (m->kind[j] == VB_MODE_ELASTIC)
            fprintf(out, "%11.5g", m->period_s[j]);
        else
            fprintf(out, "%11s", "-");
        fprintf(out, " %12.5g %14.6g %7.2f %10.2g\n", m->participation[j], m->effective_mass[j],
                cumulative_pct(m, j), m->residual[j]);
    }
    if (model->n_dofs <= VB_MODES_SPARSE_TABLE_SHAPES_MAX)
        table_shapes(out, model, m);
    else
        fprintf(out, "\n(mode shapes at %zu DOFs: see --format csv or json)\n", model->n_dofs);
    return ferror(out) ? VB_EIO : VB_OK;
}

int vb_modes_sparse_write_csv(FILE *out, const vb_model *model, const vb_modes_sparse *m)
{
    if (!finite_all(m)) return VB_ERANGE;
    fprintf(out, "mode,kind,omega_rad_s,freq_hz,period_s,participation,effective_mass_kg,"
                 "effective_mass_cumulative_pct");
    for (size_t d = 0; d < model->n_dofs; d++)
        fprintf(out, ",shape_%s", model->dofs[d].name);
    fprintf(out, ",freq_rpm,residual\n");
    for (size_t j = 0; j < m->n_modes; j++) {
        fprintf(out, "%zu,%s,%.17g,", j + 1, vb_mode_kind_name(m->kind[j]), m->omega_rad_s[j]);
        if (m->kind[j] != VB_MODE_UNSTABLE) fprintf(out, "%.17g", m->freq_hz[j]);
        fputc(',', out);
        if (m->kind[j] == VB_MODE_ELASTIC) fprintf(out, "%.17g", m->period_s[j]);
        fprintf(out, ",%.17g,%.17g,%.17g", m->participation[j], m->effective_mass[j],
                cumulative_pct(m, j));
        for (size_t d = 0; d < model->n_dofs; d++)
            fprintf(out, ",%.17g", m->shape[j * m->n + d]);
        fputc(',', out);
        if (m->kind[j] != VB_MODE_UNSTABLE) fprintf(out, "%.17g", RPM_PER_HZ * m->freq_hz[j]);
        fprintf(out, ",%.17g\n", m->residual[j]);
    }
    return ferror(out) ? VB_EIO : VB_OK;
}

static void json_method(vb_json *js, const vb_modes_sparse *m)
{
    vb_json_object_begin(js, "method");
    vb_json_string(js, "name", "shift-invert Lanczos (ARPACK) with a sparse factor (CHOLMOD)");
    vb_json_number(js, "sigma_rad2_s2", m->sigma);
    vb_json_integer(js, "lanczos_vectors", (long long)m->ncv);
    vb_json_integer(js, "iterations", (long long)m->iterations);
    vb_json_integer(js, "operator_applications", (long long)m->op_applications);
    vb_json_integer(js, "factor_bytes", (long long)m->factor_bytes);
    if (m->band) {
        vb_json_array_begin(js, "band_hz");
        vb_json_number(js, NULL, m->band_hz[0]);
        vb_json_number(js, NULL, m->band_hz[1]);
        vb_json_array_end(js);
        vb_json_integer(js, "sturm_count", (long long)m->sturm_count);
    } else {
        vb_json_null(js, "band_hz");
        vb_json_null(js, "sturm_count");
    }
    vb_json_object_end(js);
}

static void json_mode(vb_json *js, const vb_model *model, const vb_modes_sparse *m, size_t j)
{
    vb_json_object_begin(js, NULL);
    vb_json_integer(js, "mode", (long long)(j + 1));
    vb_json_string(js, "kind", vb_mode_kind_name(m->kind[j]));
    vb_json_number(js, "omega_rad_s", m->omega_rad_s[j]);
    if (m->kind[j] == VB_MODE_UNSTABLE) {
        vb_json_null(js, "freq_hz");
        vb_json_null(js, "freq_rpm");
    } else {
        vb_json_number(js, "freq_hz", m->freq_hz[j]);
        vb_json_number(js, "freq_rpm", RPM_PER_HZ * m->freq_hz[j]);
    }
    if (m->kind[j] == VB_MODE_ELASTIC)
        vb_json_number(js, "period_s", m->period_s[j]);
    else
        vb_json_null(js, "period_s");
    vb_json_number(js, "participation", m->participation[j]);
    vb_json_number(js, "effective_mass_kg", m->effective_mass[j]);
    vb_json_number(js, "effective_mass_cumulative_pct", cumulative_pct(m, j));
    vb_json_number(js, "residual", m->residual[j]);
    vb_json_object_begin(js, "shape");
    for (size_t d = 0; d < model->n_dofs; d++)
        vb_json_number(js, model->dofs[d].name, m->shape[j * m->n + d]);
    vb_json_object_end(js);
    vb_json_object_end(js);
}

int vb_modes_sparse_write_json(FILE *out, const vb_model *model, const vb_modes_sparse *m)
{
    if (!finite_all(m)) return VB_ERANGE;
    vb_json js;
    vb_json_init(&js, out);
    vb_json_object_begin(&js, NULL);
    vb_json_string(&js, "model", model->name ? model->name : "");
    vb_json_number(&js, "total_mass_kg", m->total_mass);
    vb_json_integer(&js, "n_dofs", (long long)model->n_dofs);
    vb_json_array_begin(&js, "dofs");
    for (size_t d = 0; d < model->n_dofs; d++) {
        vb_json_object_begin(&js, NULL);
        vb_json_string(&js, "name", model->dofs[d].name);
        vb_json_string(&js, "kind",
                       vb_dof_kind_name(model->dofs[d].kind == VB_DOF_ROTATION
                                            ? VB_DOF_ROTATION
                                            : VB_DOF_TRANSLATION));
        vb_json_bool(&js, "massless", !(model->dofs[d].mass > 0));
        vb_json_object_end(&js);
    }
    vb_json_array_end(&js);
    json_method(&js, m);
    vb_json_array_begin(&js, "modes");
    for (size_t j = 0; j < m->n_modes; j++)
        json_mode(&js, model, m, j);
    vb_json_array_end(&js);
    vb_json_object_end(&js);
    vb_json_finish(&js);
    return vb_json_status(&js);
}
