/*
 * load.c: excitation functions and their mapping to the retained DOFs
 * (see vibra/load.h for the formulas).
 */
#include "base/enum_internal.h"
#include "vibra/model/load.h"
#include "vibra/base/alloc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/model/system.h"
#include "base/util_internal.h"

void vb_loads_init(vb_loads *loads)
{
    memset(loads, 0, sizeof *loads);
}

void vb_loads_free(vb_loads *loads)
{
    if (!loads) return;
    for (size_t i = 0; i < loads->n; i++) {
        free(loads->load[i].t_s);
        free(loads->load[i].value);
    }
    free(loads->load);
    free(loads->initial);
    vb_loads_init(loads);
}

static const vb_enum_entry load_kind_names[] = {
    {"harmonic", VB_LOAD_HARMONIC}, {"step", VB_LOAD_STEP},
    {"ramp", VB_LOAD_RAMP},         {"impulse", VB_LOAD_IMPULSE},
    {"pulse", VB_LOAD_PULSE},       {"table", VB_LOAD_TABLE},
    {"unbalance", VB_LOAD_UNBALANCE}, {"ground_acceleration", VB_LOAD_GROUND},
};

const char *vb_load_kind_name(vb_load_kind kind)
{
    return vb_enum_name(load_kind_names, VB_ENUM_COUNT(load_kind_names), (int)kind, "unknown");
}

static int all_finite(const vb_load *l)
{
    return isfinite(l->amplitude) && isfinite(l->freq_hz) && isfinite(l->phase_rad) &&
           isfinite(l->t0_s) && isfinite(l->t1_s) && isfinite(l->rate) && isfinite(l->duration_s);
}

static int check_table(const vb_load *l, vb_error *err)
{
    if (l->n_samples < 1 || !l->t_s || !l->value)
        return vb_error_set(err, VB_EINVAL, "a table needs at least one sample");
    for (size_t i = 0; i < l->n_samples; i++) {
        if (!isfinite(l->t_s[i]) || !isfinite(l->value[i]))
            return vb_error_set(err, VB_EINVAL, "sample %zu is not finite", i + 1);
        if (i > 0 && !(l->t_s[i] > l->t_s[i - 1]))
            return vb_error_set(err, VB_EINVAL, "time must increase (sample %zu)", i + 1);
    }
    return VB_OK;
}

static int check_load(const vb_load *l, vb_error *err)
{
    if (!all_finite(l)) return vb_error_set(err, VB_EINVAL, "load parameters must be finite");
    if (l->kind == VB_LOAD_RAMP && !(l->t1_s > l->t0_s))
        return vb_error_set(err, VB_EINVAL, "ramp needs t1 > t0");
    if (l->kind == VB_LOAD_PULSE && !(l->duration_s > 0))
        return vb_error_set(err, VB_EINVAL, "pulse duration must be > 0");
    if ((l->kind == VB_LOAD_HARMONIC || l->kind == VB_LOAD_UNBALANCE) && l->freq_hz < 0)
        return vb_error_set(err, VB_EINVAL, "frequency must be >= 0");
    if (l->kind == VB_LOAD_TABLE || l->kind == VB_LOAD_GROUND) return check_table(l, err);
    return VB_OK;
}

static double *copy_doubles(const double *x, size_t n)
{
    double *y = vb_malloc(n * sizeof *y);
    if (y) memcpy(y, x, n * sizeof *y);
    return y;
}

int vb_loads_add(vb_loads *loads, const vb_load *load, vb_error *err)
{
    int s = check_load(load, err);
    if (s) return s;
    void *p = loads->load;
    if (vb_util_grow(&p, &loads->cap, loads->n + 1, sizeof *loads->load))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    loads->load = p;
    vb_load *l = &loads->load[loads->n];
    *l = *load;
    l->t_s = l->value = NULL;
    if (load->kind == VB_LOAD_TABLE || load->kind == VB_LOAD_GROUND) {
        l->t_s = copy_doubles(load->t_s, load->n_samples);
        l->value = copy_doubles(load->value, load->n_samples);
        if (!l->t_s || !l->value) {
            free(l->t_s);
            free(l->value);
            return vb_error_set(err, VB_ENOMEM, "out of memory");
        }
    }
    loads->n++;
    return VB_OK;
}

int vb_loads_add_initial(vb_loads *loads, const vb_initial *ic, vb_error *err)
{
    if (!isfinite(ic->x) || !isfinite(ic->v))
        return vb_error_set(err, VB_EINVAL, "initial x and v must be finite");
    void *p = loads->initial;
    if (vb_util_grow(&p, &loads->cap_initial, loads->n_initial + 1, sizeof *loads->initial))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    loads->initial = p;
    loads->initial[loads->n_initial++] = *ic;
    return VB_OK;
}

/* Index of the table interval [t_lo, t_lo+1) holding t (t inside the table). */
static size_t table_interval(const vb_load *l, double t)
{
    size_t lo = 0, hi = l->n_samples - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (l->t_s[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* Linear interpolation in a strictly increasing table, 0 outside [t_0, t_last]. */
static double table_eval(const vb_load *l, double t)
{
    size_t n = l->n_samples;
    if (t < l->t_s[0] || t > l->t_s[n - 1]) return 0.0;
    size_t lo = table_interval(l, t);
    if (n == 1 || t == l->t_s[lo]) return l->value[lo];
    double w = (t - l->t_s[lo]) / (l->t_s[lo + 1] - l->t_s[lo]);
    return (1.0 - w) * l->value[lo] + w * l->value[lo + 1];
}

/* The pulse formula at t on the side of tp (the triangle's rising or falling edge),
 * without its bounds. */
static double pulse_shape(const vb_load *l, double t, double tp)
{
    double d = l->duration_s, tau = t - l->t0_s;
    switch (l->shape) {
    case VB_PULSE_HALF_SINE:
        return l->amplitude * sin(VB_PI * tau / d);
    case VB_PULSE_RECTANGULAR:
        return l->amplitude;
    case VB_PULSE_TRIANGULAR:
        return l->amplitude * 2.0 * (tp - l->t0_s < d / 2 ? tau / d : 1.0 - tau / d);
    }
    return 0.0;
}

static double pulse_eval(const vb_load *l, double t)
{
    double tau = t - l->t0_s;
    return tau < 0 || tau > l->duration_s ? 0.0 : pulse_shape(l, t, t);
}

double vb_load_eval(const vb_load *l, double t)
{
    switch (l->kind) {
    case VB_LOAD_HARMONIC:
    case VB_LOAD_UNBALANCE:
        return l->amplitude * sin(VB_TWO_PI * l->freq_hz * t + l->phase_rad);
    case VB_LOAD_STEP:
        return t >= l->t0_s ? l->amplitude : 0.0;
    case VB_LOAD_RAMP:
        if (t <= l->t0_s) return 0.0;
        return l->rate * ((t < l->t1_s ? t : l->t1_s) - l->t0_s);
    case VB_LOAD_IMPULSE:
        return 0.0;
    case VB_LOAD_PULSE:
        return pulse_eval(l, t);
    case VB_LOAD_TABLE:
    case VB_LOAD_GROUND:
        return table_eval(l, t);
    }
    return 0.0;
}

static double table_piece(const vb_load *l, double t, double tp)
{
    size_t n = l->n_samples;
    if (n < 2 || !(tp > l->t_s[0] && tp < l->t_s[n - 1])) return 0.0;
    size_t lo = table_interval(l, tp);
    double w = (t - l->t_s[lo]) / (l->t_s[lo + 1] - l->t_s[lo]);
    return (1.0 - w) * l->value[lo] + w * l->value[lo + 1];
}

static double pulse_piece(const vb_load *l, double t, double tp)
{
    return tp > l->t0_s && tp < l->t0_s + l->duration_s ? pulse_shape(l, t, tp) : 0.0;
}

double vb_load_eval_piece(const vb_load *l, double t, double tp)
{
    switch (l->kind) {
    case VB_LOAD_STEP:
        return tp > l->t0_s ? l->amplitude : 0.0;
    case VB_LOAD_RAMP:
        if (!(tp > l->t0_s)) return 0.0;
        return l->rate * ((tp < l->t1_s ? t : l->t1_s) - l->t0_s);
    case VB_LOAD_PULSE:
        return pulse_piece(l, t, tp);
    case VB_LOAD_TABLE:
    case VB_LOAD_GROUND:
        return table_piece(l, t, tp);
    default:
        return vb_load_eval(l, t); /* smooth everywhere, or impulse (0) */
    }
}

/* Earliest of the candidates c[0..n) in (ta, tb), else tb. */
static double earliest(const double *c, size_t n, double ta, double tb)
{
    for (size_t i = 0; i < n; i++)
        if (c[i] > ta && c[i] < tb) tb = c[i];
    return tb;
}

double vb_load_next_corner(const vb_load *l, double ta, double tb)
{
    double t0 = l->t0_s, d = l->duration_s;
    switch (l->kind) {
    case VB_LOAD_STEP:
    case VB_LOAD_IMPULSE:
        return earliest(&l->t0_s, 1, ta, tb);
    case VB_LOAD_RAMP: {
        double c[] = {t0, l->t1_s};
        return earliest(c, 2, ta, tb);
    }
    case VB_LOAD_PULSE: {
        double c[] = {t0, t0 + d, t0 + d / 2};
        return earliest(c, l->shape == VB_PULSE_TRIANGULAR ? 3 : 2, ta, tb);
    }
    case VB_LOAD_TABLE:
    case VB_LOAD_GROUND: {
        size_t n = l->n_samples;
        if (!(ta < l->t_s[n - 1])) return tb;
        size_t i = ta < l->t_s[0] ? 0 : table_interval(l, ta) + 1; /* first sample > ta */
        while (i < n && !(l->t_s[i] > ta))
            i++;
        return i < n && l->t_s[i] < tb ? l->t_s[i] : tb;
    }
    default:
        return tb;
    }
}

double vb_loads_next_corner(const vb_loads *loads, double ta, double tb)
{
    for (size_t k = 0; k < loads->n; k++)
        tb = vb_load_next_corner(&loads->load[k], ta, tb);
    return tb;
}

/* f = Tᵀ f_model − M r a_g, each load at t on its piece through tp (NAN: at t itself). */
static void eval_all(const vb_loads *loads, const vb_system *sys, double t, double tp, double *f,
                     double *work)
{
    double ag = 0;
    memset(work, 0, sys->n_full * sizeof *work);
    for (size_t k = 0; k < loads->n; k++) {
        const vb_load *l = &loads->load[k];
        double y = isnan(tp) ? vb_load_eval(l, t) : vb_load_eval_piece(l, t, tp);
        if (l->kind == VB_LOAD_GROUND)
            ag += y;
        else if (l->kind != VB_LOAD_IMPULSE)
            work[l->dof] += y;
    }
    vb_system_t_apply_transpose(sys, work, f);
    if (ag == 0) return;
    for (size_t i = 0; i < sys->n; i++)
        for (size_t j = 0; j < sys->n; j++)
            f[i] -= VB_AT(sys->M, sys->n, i, j) * sys->r[j] * ag;
}

void vb_loads_eval(const vb_loads *loads, const vb_system *sys, double t, double *f, double *work)
{
    eval_all(loads, sys, t, NAN, f, work);
}

void vb_loads_eval_piece(const vb_loads *loads, const vb_system *sys, double t, double t_piece,
                         double *f, double *work)
{
    eval_all(loads, sys, t, t_piece, f, work);
}

size_t vb_loads_impulses(const vb_loads *loads, const vb_system *sys, double t_a, double t_b,
                         double *p, double *work)
{
    size_t count = 0;
    memset(work, 0, sys->n_full * sizeof *work);
    for (size_t k = 0; k < loads->n; k++) {
        const vb_load *l = &loads->load[k];
        if (l->kind != VB_LOAD_IMPULSE || l->t0_s < t_a || l->t0_s >= t_b) continue;
        work[l->dof] += l->amplitude;
        count++;
    }
    vb_system_t_apply_transpose(sys, work, p);
    return count;
}

/* Retained index of model DOF d, or -1 when it carries no mass. */
static long retained_index(const vb_system *sys, long d)
{
    for (size_t i = 0; i < sys->n; i++)
        if ((long)sys->dof[i] == d) return (long)i;
    return -1;
}

int vb_loads_initial_state(const vb_loads *loads, const vb_system *sys, double *x0, double *v0,
                           vb_error *err)
{
    memset(x0, 0, sys->n * sizeof *x0);
    memset(v0, 0, sys->n * sizeof *v0);
    for (size_t k = 0; k < loads->n_initial; k++) {
        const vb_initial *ic = &loads->initial[k];
        long i = retained_index(sys, ic->dof);
        if (i < 0) {
            vb_error_set(err, VB_EMODEL,
                         "initial conditions need a DOF with mass (a massless DOF follows "
                         "its neighbours)");
            vb_error_locate(err, NULL, ic->line, 0, "initial");
            return VB_EMODEL;
        }
        x0[i] += ic->x;
        v0[i] += ic->v;
    }
    return VB_OK;
}
