/*
 * history_write.c: streaming time-history output (layout in vibra/transient_io.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/model/system.h"
#include "base/util_internal.h"
#include "vibra/write/response_write.h"

int vb_history_writer_init(vb_history_writer *w, FILE *out, const vb_model *model,
                           const vb_system *sys, const vb_history_opts *opts, vb_error *err)
{
    memset(w, 0, sizeof *w);
    w->out = out, w->model = model, w->sys = sys, w->opts = *opts;
    size_t nf = sys->n_full;
    w->xf = vb_util_zeros(nf), w->vf = vb_util_zeros(nf), w->af = vb_util_zeros(nf);
    if (!w->xf || !w->vf || !w->af) {
        vb_history_writer_free(w);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return VB_OK;
}

void vb_history_writer_free(vb_history_writer *w)
{
    free(w->xf);
    free(w->vf);
    free(w->af);
    w->xf = w->vf = w->af = NULL;
}

static void spring_name(const vb_model *m, size_t e, size_t count, char *buf, size_t n)
{
    if (m->elements[e].label)
        snprintf(buf, n, "%s", m->elements[e].label);
    else
        snprintf(buf, n, "spring%zu", count);
}

static void csv_header(vb_history_writer *w)
{
    const vb_model *m = w->model;
    fprintf(w->out, "# simulate, method %s, dt_s %.17g%s\n", w->opts.method ? w->opts.method : "",
            w->opts.dt_s, w->opts.relative ? ", motion relative to the ground" : "");
    fprintf(w->out, "# SI units, named in each column (rotations in rad, torques in N*m)\n");
    fprintf(w->out, "t_s");
    for (size_t d = 0; d < m->n_dofs; d++) {
        const char *nm = m->dofs[d].name;
        if (m->dofs[d].kind == VB_DOF_ROTATION)
            fprintf(w->out, ",%s_disp_rad,%s_vel_rad_s,%s_acc_rad_s2", nm, nm, nm);
        else
            fprintf(w->out, ",%s_disp_m,%s_vel_m_s,%s_acc_m_s2", nm, nm, nm);
    }
    size_t count = 0;
    for (size_t e = 0; w->opts.spring_forces && e < m->n_elements; e++) {
        const vb_element *el = &m->elements[e];
        if (el->kind != VB_ELEMENT_SPRING) continue;
        char name[160];
        spring_name(m, e, ++count, name, sizeof name);
        long d = el->a == VB_GROUND ? el->b : el->a;
        int torque = d != VB_GROUND && m->dofs[d].kind == VB_DOF_ROTATION;
        fprintf(w->out, ",%s_force_%s", name, torque ? "n_m" : "n");
    }
    if (w->opts.reaction) fprintf(w->out, ",ground_reaction_n");
    fputc('\n', w->out);
}

static void json_header(vb_history_writer *w)
{
    vb_json_init(&w->j, w->out);
    vb_json_object_begin(&w->j, NULL);
    vb_json_string(&w->j, "method", w->opts.method);
    vb_json_number(&w->j, "dt_s", w->opts.dt_s);
    vb_json_bool(&w->j, "relative_to_ground", w->opts.relative);
    vb_json_array_begin(&w->j, "dofs");
    for (size_t d = 0; d < w->model->n_dofs; d++)
        vb_json_string(&w->j, NULL, w->model->dofs[d].name);
    vb_json_array_end(&w->j);
    vb_json_array_begin(&w->j, "samples");
}

static double end_value(const double *xf, long i)
{
    return i == VB_GROUND ? 0.0 : xf[i];
}

static double spring_force(const vb_history_writer *w, const vb_element *e)
{
    return e->value * (end_value(w->xf, e->b) - end_value(w->xf, e->a));
}

static double reaction(const vb_history_writer *w)
{
    double r = 0;
    for (size_t k = 0; k < w->model->n_elements; k++) {
        const vb_element *e = &w->model->elements[k];
        if ((e->a == VB_GROUND) == (e->b == VB_GROUND)) continue;
        long d = e->a == VB_GROUND ? e->b : e->a;
        if (w->model->dofs[d].kind == VB_DOF_ROTATION) continue;
        r += e->value * (e->kind == VB_ELEMENT_SPRING ? w->xf[d] : w->vf[d]);
    }
    return r;
}

static void csv_row(vb_history_writer *w, double t)
{
    const vb_model *m = w->model;
    fprintf(w->out, "%.17g", t);
    for (size_t d = 0; d < m->n_dofs; d++)
        fprintf(w->out, ",%.17g,%.17g,%.17g", w->xf[d], w->vf[d], w->af[d]);
    for (size_t e = 0; w->opts.spring_forces && e < m->n_elements; e++)
        if (m->elements[e].kind == VB_ELEMENT_SPRING)
            fprintf(w->out, ",%.17g", spring_force(w, &m->elements[e]));
    if (w->opts.reaction) fprintf(w->out, ",%.17g", reaction(w));
    fputc('\n', w->out);
}

static void json_array(vb_json *j, const char *key, const double *x, size_t n)
{
    vb_json_array_begin(j, key);
    for (size_t i = 0; i < n; i++)
        vb_json_number(j, NULL, x[i]);
    vb_json_array_end(j);
}

static void json_row(vb_history_writer *w, double t)
{
    const vb_model *m = w->model;
    vb_json_object_begin(&w->j, NULL);
    vb_json_number(&w->j, "t_s", t);
    json_array(&w->j, "x", w->xf, m->n_dofs);
    json_array(&w->j, "v", w->vf, m->n_dofs);
    json_array(&w->j, "a", w->af, m->n_dofs);
    if (w->opts.spring_forces) {
        vb_json_array_begin(&w->j, "spring_force");
        for (size_t e = 0; e < m->n_elements; e++)
            if (m->elements[e].kind == VB_ELEMENT_SPRING)
                vb_json_number(&w->j, NULL, spring_force(w, &m->elements[e]));
        vb_json_array_end(&w->j);
    }
    if (w->opts.reaction) vb_json_number(&w->j, "ground_reaction", reaction(w));
    vb_json_object_end(&w->j);
}

int vb_history_sink(void *user, double t, size_t n, const double *x, const double *v,
                    const double *a)
{
    vb_history_writer *w = user;
    if (w->count++ == 0) {
        if (w->opts.json)
            json_header(w);
        else
            csv_header(w);
    }
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]) || !isfinite(v[i]) || !isfinite(a[i])) {
            w->diverged_t_s = t;
            return VB_ENOCONV; /* never print NaN or Inf */
        }
    vb_system_expand(w->sys, 1, x, w->xf);
    vb_system_expand(w->sys, 1, v, w->vf);
    vb_system_expand(w->sys, 1, a, w->af);
    if (w->opts.json)
        json_row(w, t);
    else
        csv_row(w, t);
    return ferror(w->out) ? VB_EIO : VB_OK;
}

int vb_history_writer_finish(vb_history_writer *w)
{
    if (w->opts.json && w->count > 0) {
        vb_json_array_end(&w->j);
        vb_json_object_end(&w->j);
        vb_json_finish(&w->j);
    }
    return ferror(w->out) ? VB_EIO : VB_OK;
}
