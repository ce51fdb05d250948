/*
 * gm.c: ground-motion intensity measures (vibra/gm.h). Arias intensity, CAV
 * and the Husid curve by sample sums (default) or exactly on the linear
 * interpolant; PGV and PGD by exact integration of the linear interpolant.
 */
#include "vibra/spectra/gm.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "vibra/spectra/record.h"
#include "vibra/spectra/rspec.h"
#include "vibra/base/alloc.h"

vb_gm_opts vb_gm_opts_default(void)
{
    vb_gm_opts o = {.baseline_order = 2,
                    .integration = VB_GM_SAMPLES,
                    .tp_zeta = 0.05,
                    .tp_min_s = 0.02,
                    .tp_max_s = 4.0};
    return o;
}

static const char *const rule_names[] = {[VB_GM_SAMPLES] = "samples", [VB_GM_LINEAR] = "linear"};

const char *vb_gm_integration_name(vb_gm_integration rule)
{
    return (unsigned)rule < sizeof rule_names / sizeof rule_names[0] ? rule_names[rule] : "unknown";
}

int vb_gm_integration_from_name(const char *name)
{
    for (size_t i = 0; i < sizeof rule_names / sizeof rule_names[0]; i++)
        if (strcmp(rule_names[i], name) == 0) return (int)i;
    return -1;
}

/* Exact integrals of a piecewise-linear acceleration from rest. */
static void integrate(size_t n, double dt, const double *a, double *v, double *d)
{
    v[0] = d[0] = 0;
    for (size_t i = 1; i < n; i++) {
        v[i] = v[i - 1] + 0.5 * dt * (a[i - 1] + a[i]);
        d[i] = d[i - 1] + dt * v[i - 1] + dt * dt * (2 * a[i - 1] + a[i]) / 6;
    }
}

/* Least-squares c in v ≈ Σ_k c_k (t/T)^k, k = 1..p, T the duration. */
static int fit_baseline(size_t n, double dt, const double *v, int p, double *c, vb_error *err)
{
    double T = dt * (double)(n - 1);
    double *A = vb_malloc(n * (size_t)p * sizeof *A), *b = vb_malloc(n * sizeof *b);
    if (!A || !b) {
        free(A);
        free(b);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the baseline fit");
    }
    for (size_t i = 0; i < n; i++) {
        double x = dt * (double)i / T, xk = x;
        for (int k = 0; k < p; k++, xk *= x)
            VB_AT(A, n, i, k) = xk;
        b[i] = v[i];
    }
    lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)n, p, 1, A, (lapack_int)n, b,
                                    (lapack_int)n);
    for (int k = 0; k < p; k++)
        c[k] = b[k];
    free(A);
    free(b);
    return info ? vb_error_set(err, VB_ELAPACK, "baseline fit: dgels info %d", (int)info) : VB_OK;
}

int vb_gm_integrate(size_t n, double dt, const double *a, int p, double *v, double *d,
                    vb_error *err)
{
    if (n < 2 || !(dt > 0)) return vb_error_set(err, VB_EINVAL, "record: need n >= 2 and dt > 0");
    if (p < 0 || p > 3 || (size_t)p >= n)
        return vb_error_set(err, VB_EINVAL, "baseline order must be 0 to 3, not %d", p);
    integrate(n, dt, a, v, d);
    if (p == 0) return VB_OK;
    double c[3];
    int s = fit_baseline(n, dt, v, p, c, err);
    if (s) return s;
    double T = dt * (double)(n - 1);
    for (size_t i = 0; i < n; i++) {
        double x = dt * (double)i / T, xk = x, dv = 0, dd = 0;
        for (int k = 0; k < p; k++, xk *= x) {
            dv += c[k] * xk;
            dd += c[k] * xk * x * T / (k + 2); /* ∫ (t/T)^(k+1) dt */
        }
        v[i] -= dv;
        d[i] -= dd;
    }
    return VB_OK;
}

static double peak(size_t n, const double *x, double dt, double *t)
{
    double m = 0;
    size_t im = 0;
    for (size_t i = 0; i < n; i++)
        if (fabs(x[i]) > m) m = fabs(x[i]), im = i;
    *t = dt * (double)im;
    return m;
}

/* ∫|a| over one linear step from a0 to a1. */
static double abs_step(double a0, double a1, double dt)
{
    if ((a0 >= 0) == (a1 >= 0)) return 0.5 * dt * fabs(a0 + a1);
    return 0.5 * dt * (a0 * a0 + a1 * a1) / (fabs(a0) + fabs(a1));
}

/* Time at which the Husid curve h (cumulative ∫a² at the samples) reaches
 * frac of its end, linear between samples (0 if h[0] already does). */
static double husid_time(size_t n, const double *h, double dt, double frac)
{
    double target = frac * h[n - 1];
    for (size_t i = 1; i < n; i++)
        if (h[i] >= target) {
            double w = h[i] > h[i - 1] ? (target - h[i - 1]) / (h[i] - h[i - 1]) : 0;
            return dt * ((double)(i - 1) + w);
        }
    return dt * (double)(n - 1);
}

/* Husid curve h (cumulative ∫a²) and ∫|a| by the rule of vibra/gm.h. */
static double energy_integrals(size_t n, double dt, const double *a, vb_gm_integration rule,
                               double *h)
{
    double cav = 0;
    if (rule == VB_GM_SAMPLES) {
        h[0] = dt * a[0] * a[0], cav = dt * fabs(a[0]);
        for (size_t i = 1; i < n; i++) {
            h[i] = h[i - 1] + dt * a[i] * a[i];
            cav += dt * fabs(a[i]);
        }
        return cav;
    }
    h[0] = 0;
    for (size_t i = 1; i < n; i++) {
        double a0 = a[i - 1], a1 = a[i];
        h[i] = h[i - 1] + dt * (a0 * a0 + a0 * a1 + a1 * a1) / 3; /* exact for linear a */
        cav += abs_step(a0, a1, dt);
    }
    return cav;
}

static void energy_measures(size_t n, double dt, const double *a, vb_gm_integration rule, double *h,
                            vb_gm *g)
{
    g->integration = rule;
    g->cav_m_s = energy_integrals(n, dt, a, rule, h);
    g->arias_m_s = VB_PI / (2 * VB_G_STANDARD) * h[n - 1];
    g->t5_s = husid_time(n, h, dt, 0.05);
    g->t95_s = husid_time(n, h, dt, 0.95);
    g->d5_95_s = g->t95_s - g->t5_s;
}

static int predominant_period(size_t n, double dt, const double *a, const vb_gm_opts *o, vb_gm *g,
                              vb_error *err)
{
    double periods[200];
    int s = vb_rspec_periods_log(o->tp_min_s, o->tp_max_s, 200, periods, err);
    if (s) return s;
    vb_rspec_opts ro = vb_rspec_opts_default();
    ro.damping = &o->tp_zeta;
    ro.period_s = periods;
    ro.n_periods = 200;
    ro.quantities = VB_RSPEC_PSA;
    vb_rspec rs;
    if ((s = vb_rspec_solve(n, dt, a, &ro, &rs, err))) return s;
    size_t best = 0;
    for (size_t p = 1; p < 200; p++)
        if (rs.psa_m_s2[p] > rs.psa_m_s2[best]) best = p;
    g->predominant_period_s = periods[best];
    vb_rspec_free(&rs);
    return VB_OK;
}

/* VB_ERANGE naming the first measure that overflowed (accelerations near the
 * double range square to Inf in the Arias and Husid integrals). */
static int check_finite(const vb_gm *g, vb_error *err)
{
    const struct {
        const char *name;
        double v;
    } m[] = {{"PGA", g->pga_m_s2},
             {"PGV", g->pgv_m_s},
             {"PGD", g->pgd_m},
             {"Arias intensity", g->arias_m_s},
             {"cumulative absolute velocity", g->cav_m_s},
             {"significant duration", g->d5_95_s},
             {"predominant period", g->predominant_period_s}};
    for (size_t i = 0; i < sizeof m / sizeof m[0]; i++)
        if (!isfinite(m[i].v))
            return vb_error_set(err, VB_ERANGE,
                                "%s is not finite: the accelerations are too large for the "
                                "double range (overflow)",
                                m[i].name);
    return VB_OK;
}

int vb_gm_solve(size_t n, double dt, const double *a, const vb_gm_opts *opts, vb_gm *g,
                vb_error *err)
{
    vb_gm_opts o = opts ? *opts : vb_gm_opts_default();
    memset(g, 0, sizeof *g);
    double *v = vb_util_zeros(n), *d = vb_util_zeros(n), *h = vb_util_zeros(n);
    int s = (!v || !d || !h) ? vb_error_set(err, VB_ENOMEM, "out of memory") : VB_OK;
    if (!s && (unsigned)o.integration > VB_GM_LINEAR)
        s = vb_error_set(err, VB_EINVAL, "unknown integration rule %d", (int)o.integration);
    if (!s) s = vb_gm_integrate(n, dt, a, o.baseline_order, v, d, err);
    if (!s) {
        g->baseline_order = o.baseline_order;
        g->pga_m_s2 = peak(n, a, dt, &g->t_pga_s);
        g->pgv_m_s = peak(n, v, dt, &g->t_pgv_s);
        g->pgd_m = peak(n, d, dt, &g->t_pgd_s);
        energy_measures(n, dt, a, o.integration, h, g);
        s = predominant_period(n, dt, a, &o, g, err);
    }
    if (!s) s = check_finite(g, err);
    free(v);
    free(d);
    free(h);
    return s;
}
