/*
 * rsa.c: modal response-spectrum analysis (vibra/rsa.h).
 *
 * Peak modal responses from the mass-normalised modes at every model DOF
 * (shape_full), then one combination per response quantity.
 */
#include "base/enum_internal.h"
#include "vibra/spectra/rsa.h"
#include "vibra/base/alloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"

vb_rsa_opts vb_rsa_opts_default(void)
{
    vb_rsa_opts o = {.combine = VB_RSA_CQC, .zeta = 0.05, .n_modes = 0, .mass_target_pct = 90};
    return o;
}

double vb_rsa_cqc_rho(double wi, double wj, double zi, double zj)
{
    if (wi == wj) return 1.0;
    double b = wj / wi, b2 = b * b;
    double num = 8 * sqrt(zi * zj) * (zi + b * zj) * b * sqrt(b);
    double den = (1 - b2) * (1 - b2) + 4 * zi * zj * b * (1 + b2) + 4 * (zi * zi + zj * zj) * b2;
    return num / den;
}

double vb_rsa_combine_values(vb_rsa_combine rule, size_t n, const double *r, size_t stride,
                             const double *omega, double zeta)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) {
        double ri = r[i * stride];
        if (rule == VB_RSA_ABS) {
            s += fabs(ri);
        } else if (rule == VB_RSA_SRSS) {
            s += ri * ri;
        } else {
            for (size_t j = 0; j < n; j++)
                s += vb_rsa_cqc_rho(omega[i], omega[j], zeta, zeta) * ri * r[j * stride];
        }
    }
    return rule == VB_RSA_ABS ? s : sqrt(fmax(s, 0.0));
}

int vb_design_spectrum_eval(const vb_design_spectrum *sp, double T, double *psa, vb_error *err)
{
    const double *t = sp->period_s;
    size_t n = sp->n;
    if (!(T >= t[0] && T <= t[n - 1]))
        return vb_error_set(err, VB_ERANGE, "period %.6g s is outside the spectrum (%g to %g s)", T,
                            t[0], t[n - 1]);
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (t[mid] <= T)
            lo = mid;
        else
            hi = mid;
    }
    double w = (T - t[lo]) / (t[hi] - t[lo]);
    *psa = (1 - w) * sp->psa_m_s2[lo] + w * sp->psa_m_s2[hi];
    return VB_OK;
}

static int check_spectrum(const vb_design_spectrum *sp, vb_error *err)
{
    if (!sp || sp->n < 2) return vb_error_set(err, VB_EINVAL, "spectrum: need at least 2 points");
    for (size_t i = 0; i < sp->n; i++) {
        if (!isfinite(sp->psa_m_s2[i]) || sp->psa_m_s2[i] < 0 || !(sp->period_s[i] >= 0))
            return vb_error_set(err, VB_EINVAL,
                                "spectrum: point %zu is not a period >= 0 and a "
                                "PSA >= 0",
                                i + 1);
        if (i > 0 && !(sp->period_s[i] > sp->period_s[i - 1]))
            return vb_error_set(err, VB_EINVAL, "spectrum: periods must increase (point %zu)",
                                i + 1);
    }
    return VB_OK;
}

static int alloc(vb_rsa *r, size_t nm, size_t nd, size_t ns)
{
    r->n_modes = nm;
    r->n_dofs = nd;
    r->n_springs = ns;
    double **per_mode[] = {
        &r->period_s, &r->participation, &r->effective_mass_kg, &r->cumulative_mass_pct,
        &r->psa_m_s2, &r->sd_m,          &r->modal_base_shear_n};
    int bad = 0;
    for (size_t i = 0; i < sizeof per_mode / sizeof per_mode[0]; i++)
        bad |= !(*per_mode[i] = vb_util_zeros(nm));
    bad |= !(r->modal_disp_m = vb_util_zeros(nd * nm));
    bad |= !(r->floor_displacement_m = vb_util_zeros(nd));
    if (ns) {
        bad |= !(r->modal_drift_m = vb_util_zeros(ns * nm));
        bad |= !(r->modal_force_n = vb_util_zeros(ns * nm));
        bad |= !(r->drift_m = vb_util_zeros(ns));
        bad |= !(r->storey_shear_n = vb_util_zeros(ns));
        bad |= !(r->spring = vb_calloc(ns, sizeof *r->spring));
    }
    return bad ? VB_ENOMEM : VB_OK;
}

static size_t count_springs(const vb_model *model)
{
    size_t ns = 0;
    for (size_t e = 0; e < model->n_elements; e++)
        ns += model->elements[e].kind == VB_ELEMENT_SPRING;
    return ns;
}

/* Per-mode period, Γ, effective mass, PSA and modal displacements. */
static int modal_peaks(const vb_modes *m, const vb_design_spectrum *sp, vb_rsa *r, vb_error *err)
{
    double cum = 0;
    for (size_t j = 0; j < r->n_modes; j++) {
        if (m->kind[j] != VB_MODE_ELASTIC)
            return vb_error_set(err, VB_EMODEL,
                                "mode %zu is %s: response-spectrum analysis needs a model tied "
                                "to the ground",
                                j + 1, vb_mode_kind_name(m->kind[j]));
        double w = m->omega_rad_s[j], psa;
        int s = vb_design_spectrum_eval(sp, m->period_s[j], &psa, err);
        if (s) {
            char msg[VB_ERROR_MESSAGE_MAX];
            snprintf(msg, sizeof msg, "mode %zu: %s", j + 1, err ? err->message : "");
            return vb_error_set(err, s, "%s", msg);
        }
        r->period_s[j] = m->period_s[j];
        r->participation[j] = m->participation[j];
        r->effective_mass_kg[j] = m->effective_mass[j];
        cum += m->effective_mass[j];
        r->cumulative_mass_pct[j] = m->total_mass > 0 ? 100 * cum / m->total_mass : 0;
        r->psa_m_s2[j] = psa;
        r->sd_m[j] = psa / (w * w);
        r->modal_base_shear_n[j] = m->effective_mass[j] * psa;
        for (size_t d = 0; d < r->n_dofs; d++)
            VB_AT(r->modal_disp_m, r->n_dofs, d, j) =
                m->participation[j] * VB_AT(m->shape_full, m->n_full, d, j) * r->sd_m[j];
    }
    r->total_mass_kg = m->total_mass;
    r->mass_pct_included = r->n_modes ? r->cumulative_mass_pct[r->n_modes - 1] : 0;
    return VB_OK;
}

static void spring_peaks(const vb_model *model, vb_rsa *r)
{
    size_t k = 0;
    for (size_t e = 0; e < model->n_elements; e++) {
        const vb_element *el = &model->elements[e];
        if (el->kind != VB_ELEMENT_SPRING) continue;
        r->spring[k] = e;
        for (size_t j = 0; j < r->n_modes; j++) {
            double ua = el->a == VB_GROUND ? 0 : VB_AT(r->modal_disp_m, r->n_dofs, el->a, j);
            double ub = el->b == VB_GROUND ? 0 : VB_AT(r->modal_disp_m, r->n_dofs, el->b, j);
            VB_AT(r->modal_drift_m, r->n_springs, k, j) = ua - ub;
            VB_AT(r->modal_force_n, r->n_springs, k, j) = el->value * (ua - ub);
        }
        k++;
    }
}

static void combine(const vb_modes *m, const vb_rsa_opts *o, vb_rsa *r)
{
    size_t nm = r->n_modes;
    const double *w = m->omega_rad_s;
    for (size_t d = 0; d < r->n_dofs; d++)
        r->floor_displacement_m[d] =
            vb_rsa_combine_values(o->combine, nm, r->modal_disp_m + d, r->n_dofs, w, o->zeta);
    for (size_t k = 0; k < r->n_springs; k++) {
        r->drift_m[k] =
            vb_rsa_combine_values(o->combine, nm, r->modal_drift_m + k, r->n_springs, w, o->zeta);
        r->storey_shear_n[k] =
            vb_rsa_combine_values(o->combine, nm, r->modal_force_n + k, r->n_springs, w, o->zeta);
    }
    r->base_shear_n = vb_rsa_combine_values(o->combine, nm, r->modal_base_shear_n, 1, w, o->zeta);
}

/* VB_ERANGE naming the first result that overflowed: a PSA near the double
 * range gives Inf displacements (sd = PSA/ω² times Γ φ) and Inf·0 = NaN in
 * the combinations. */
static int check_finite(const vb_model *model, const vb_rsa *r, vb_error *err)
{
    const struct {
        const char *name;
        size_t n;
        const double *v;
    } m[] = {{"spectral displacement", r->n_modes, r->sd_m},
             {"modal base shear", r->n_modes, r->modal_base_shear_n},
             {"modal displacement", r->n_dofs * r->n_modes, r->modal_disp_m},
             {"modal storey shear", r->n_springs * r->n_modes, r->modal_force_n},
             {"floor displacement", r->n_dofs, r->floor_displacement_m},
             {"inter-storey drift", r->n_springs, r->drift_m},
             {"storey shear", r->n_springs, r->storey_shear_n},
             {"base shear", 1, &r->base_shear_n}};
    for (size_t i = 0; i < sizeof m / sizeof m[0]; i++)
        for (size_t k = 0; k < m[i].n; k++) {
            if (isfinite(m[i].v[k])) continue;
            const char *dof = m[i].v == r->floor_displacement_m ? model->dofs[k].name : NULL;
            return vb_error_set(err, VB_ERANGE,
                                "%s%s%s is not finite: the spectrum's PSA values are too large "
                                "for the double range (overflow)",
                                m[i].name, dof ? " at " : "", dof ? dof : "");
        }
    return VB_OK;
}

int vb_rsa_solve(const vb_model *model, const vb_system *sys, const vb_modes *modes,
                 const vb_design_spectrum *sp, const vb_rsa_opts *opts, vb_rsa *r, vb_error *err)
{
    vb_rsa_opts o = opts ? *opts : vb_rsa_opts_default();
    memset(r, 0, sizeof *r);
    int s = check_spectrum(sp, err);
    if (s) return s;
    if (!(o.zeta >= 0 && o.zeta < 1))
        return vb_error_set(err, VB_EINVAL, "damping: ratio %g is not in [0, 1)", o.zeta);
    if (modes->n_full != model->n_dofs || sys->n != modes->n)
        return vb_error_set(err, VB_EINVAL, "modes do not belong to this model");
    size_t nm = o.n_modes && o.n_modes < modes->n ? o.n_modes : modes->n;
    if (alloc(r, nm, model->n_dofs, count_springs(model))) {
        vb_rsa_free(r);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the RSA results");
    }
    r->combine = o.combine;
    if ((s = modal_peaks(modes, sp, r, err))) {
        vb_rsa_free(r);
        return s;
    }
    spring_peaks(model, r);
    combine(modes, &o, r);
    r->mass_warning = r->mass_pct_included < o.mass_target_pct;
    if ((s = check_finite(model, r, err))) vb_rsa_free(r);
    return s;
}

void vb_rsa_free(vb_rsa *r)
{
    if (!r) return;
    double *arrays[] = {
        r->period_s,      r->participation, r->effective_mass_kg,    r->cumulative_mass_pct,
        r->psa_m_s2,      r->sd_m,          r->modal_base_shear_n,   r->modal_disp_m,
        r->modal_drift_m, r->modal_force_n, r->floor_displacement_m, r->drift_m,
        r->storey_shear_n};
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++)
        free(arrays[i]);
    free(r->spring);
    memset(r, 0, sizeof *r);
}

static const vb_enum_entry combine_names[] = {
    {"srss", VB_RSA_SRSS}, {"cqc", VB_RSA_CQC}, {"abs", VB_RSA_ABS}};

const char *vb_rsa_combine_name(vb_rsa_combine rule)
{
    return vb_enum_name(combine_names, VB_ENUM_COUNT(combine_names), (int)rule, "unknown");
}

int vb_rsa_combine_parse(const char *s, vb_rsa_combine *rule, vb_error *err)
{
    int v;
    int st = vb_enum_parse(combine_names, VB_ENUM_COUNT(combine_names), s, "combination", &v, err);
    if (st == VB_OK) *rule = (vb_rsa_combine)v;
    return st;
}
