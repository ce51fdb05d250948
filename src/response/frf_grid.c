/*
 * frf_grid.c: vb_frf_solve: the frequency grid, resonance refinement and
 * half-power peaks (see vibra/frf.h).
 *
 * Refinement works on |H| of the requested quantity. A local maximum on the
 * grid brackets a peak between its neighbours, where golden-section search
 * converges to it (|H| is unimodal there for the well-separated peaks a grid
 * resolves; the natural frequencies and a sub-grid around each are added to
 * the grid first so a sharp peak between two samples is not missed). Undamped systems have infinite
 * peaks and are not refined.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "response/frf_impl.h"
#include "vibra/model/system.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

/* Golden section stops at this relative bracket width: amplitude errors are
 * second order in it, far below the 0.1 % the peak must meet. */
#define PEAK_FREQ_RTOL 1e-10
/* Around each natural frequency f_r the grid gets f_r(1 ± 0.05·2^-j), j < 12:
 * a peak of a mode whose participation is small (its maximum below samples
 * elsewhere between resonances) is still a local maximum of the grid, for
 * damping ratios down to about 1e-5. */
#define SUBGRID_WIDTH  0.05
#define SUBGRID_LEVELS 12

typedef struct flist {
    double *f;
    size_t n, cap;
} flist;

static int push(flist *l, double f)
{
    void *p = l->f;
    if (vb_util_grow(&p, &l->cap, l->n + 1, sizeof(double))) return VB_ENOMEM;
    l->f = p;
    l->f[l->n++] = f;
    return VB_OK;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void sort_unique(flist *l)
{
    qsort(l->f, l->n, sizeof(double), cmp_double);
    size_t m = 0;
    for (size_t i = 0; i < l->n; i++)
        if (m == 0 || l->f[i] > l->f[m - 1]) l->f[m++] = l->f[i];
    l->n = m;
}

static int check_opts(const vb_frf_opts *o, vb_error *err)
{
    if (o->points < 2) return vb_error_set(err, VB_ERANGE, "need at least 2 frequency points");
    if (!(isfinite(o->from_hz) && isfinite(o->to_hz)) || o->from_hz < 0)
        return vb_error_set(err, VB_ERANGE, "the start frequency must be finite and >= 0");
    if (!(o->from_hz < o->to_hz))
        return vb_error_set(err, VB_ERANGE, "the frequency range needs from < to (got %g .. %g Hz)",
                            o->from_hz, o->to_hz);
    if (o->log_spacing && !(o->from_hz > 0))
        return vb_error_set(err, VB_ERANGE, "a log grid needs a start frequency > 0");
    return VB_OK;
}

/* Natural frequencies (Hz) of the elastic modes into nat (n entries, 0 for others). */
static int natural_hz(const vb_system *sys, double *nat, vb_error *err)
{
    int s = vb_system_natural_omega(sys, nat, err);
    for (size_t r = 0; s == VB_OK && r < sys->n; r++)
        nat[r] /= VB_TWO_PI;
    return s;
}

/* 1 if some mode has no natural frequency (rigid-body or unstable): then Z(0) = K is
 * singular or indefinite and 0 Hz has no meaningful response. */
static int has_zero_mode(const double *nat, size_t n)
{
    for (size_t r = 0; r < n; r++)
        if (nat[r] == 0) return 1;
    return 0;
}

static int base_grid(const vb_frf_opts *o, const double *nat, size_t n_nat, int refine, flist *g)
{
    int skip_zero = has_zero_mode(nat, n_nat);
    for (size_t k = 0; k < o->points; k++) {
        double t = (double)k / (double)(o->points - 1), f;
        if (o->log_spacing)
            f = o->from_hz * pow(o->to_hz / o->from_hz, t);
        else
            f = o->from_hz + (o->to_hz - o->from_hz) * t;
        if (k == o->points - 1) f = o->to_hz;
        if (f == 0 && skip_zero) continue; /* a free-floating model has no static response */
        if (push(g, f)) return VB_ENOMEM;
    }
    for (size_t r = 0; refine && r < n_nat; r++) {
        if (!(nat[r] > o->from_hz && nat[r] < o->to_hz)) continue;
        if (push(g, nat[r])) return VB_ENOMEM;
        for (int j = 0; j < SUBGRID_LEVELS; j++) { /* geometric sub-grid either side */
            double d = SUBGRID_WIDTH * ldexp(1.0, -j), lo = nat[r] * (1 - d), hi = nat[r] * (1 + d);
            if (lo > o->from_hz && push(g, lo)) return VB_ENOMEM;
            if (hi < o->to_hz && push(g, hi)) return VB_ENOMEM;
        }
    }
    sort_unique(g);
    return VB_OK;
}

static int amp(vb_frf_plan *p, double f, double *a)
{
    double complex h;
    int s = vb_frf_plan_eval(p, f, &h);
    *a = cabs(h);
    return s;
}

/* Maximiser of |H| in [a, b] by golden section. */
static int golden(vb_frf_plan *p, double a, double b, double *fmax)
{
    const double g = 0.6180339887498949;
    double x1 = b - g * (b - a), x2 = a + g * (b - a), y1, y2;
    int s = amp(p, x1, &y1);
    if (s == VB_OK) s = amp(p, x2, &y2);
    while (s == VB_OK && b - a > PEAK_FREQ_RTOL * b) {
        if (y1 > y2) {
            b = x2, x2 = x1, y2 = y1, x1 = b - g * (b - a);
            s = amp(p, x1, &y1);
        } else {
            a = x1, x1 = x2, y1 = y2, x2 = a + g * (b - a);
            s = amp(p, x2, &y2);
        }
    }
    *fmax = 0.5 * (a + b);
    return s;
}

/* Frequency between lo (|H| < target) and hi (|H| >= target) where |H| = target. */
static int bisect(vb_frf_plan *p, double lo, double hi, double target, double *f)
{
    int s = VB_OK;
    for (int it = 0; s == VB_OK && it < 200 && fabs(hi - lo) > PEAK_FREQ_RTOL * fabs(hi); it++) {
        double mid = 0.5 * (lo + hi), a;
        s = amp(p, mid, &a);
        if (a < target)
            lo = mid;
        else
            hi = mid;
    }
    *f = 0.5 * (lo + hi);
    return s;
}

/* Half-power point on one side (dir = -1 left, +1 right) of the peak at grid index i:
 * walk the grid while |H| falls, then bisect the last interval. None when |H|
 * rises again first (overlapping peaks) or the range ends. */
static int half_power(vb_frf_plan *p, const flist *g, const double *a, size_t i, int dir,
                      double fpk, double target, double *f, int *found)
{
    *found = 0;
    for (long j = (long)i + dir; j >= 0 && j < (long)g->n; j += dir) {
        if (a[j] < target) {
            *found = 1;
            return bisect(p, g->f[j], g->f[j - dir] == g->f[i] ? fpk : g->f[j - dir], target, f);
        }
        if (a[j] > a[j - dir]) return VB_OK; /* rising again: the next peak overlaps */
    }
    return VB_OK;
}

static int add_peak(vb_frf *frf, const vb_frf_peak *pk)
{
    for (size_t k = 0; k < frf->n_peaks; k++)
        if (fabs(frf->peaks[k].freq_hz - pk->freq_hz) <= 1e3 * PEAK_FREQ_RTOL * pk->freq_hz)
            return VB_OK;
    vb_frf_peak *np = vb_realloc(frf->peaks, (frf->n_peaks + 1) * sizeof *np);
    if (!np) return VB_ENOMEM;
    frf->peaks = np;
    frf->peaks[frf->n_peaks++] = *pk;
    return VB_OK;
}

/* Locate the peak bracketed by grid index i, record it, add points around it. */
static int refine_peak(vb_frf_plan *p, const flist *g, const double *a, size_t i, vb_frf *frf,
                       flist *extra)
{
    vb_frf_peak pk;
    memset(&pk, 0, sizeof pk);
    double a0 = g->f[i - 1], b0 = g->f[i + 1];
    int s = golden(p, a0, b0, &pk.freq_hz);
    double complex h;
    if (s) return s;
    if (pk.freq_hz - a0 < 1e3 * PEAK_FREQ_RTOL * b0 || b0 - pk.freq_hz < 1e3 * PEAK_FREQ_RTOL * b0)
        return VB_OK; /* ran to the bracket's end: no interior maximum there */
    if ((s = vb_frf_plan_eval(p, pk.freq_hz, &h))) return s;
    pk.amplitude = cabs(h);
    pk.phase_deg = carg(h) * 180.0 / VB_PI;
    double target = pk.amplitude / sqrt(2.0);
    int f1ok, f2ok;
    if ((s = half_power(p, g, a, i, -1, pk.freq_hz, target, &pk.f1_hz, &f1ok))) return s;
    if ((s = half_power(p, g, a, i, +1, pk.freq_hz, target, &pk.f2_hz, &f2ok))) return s;
    pk.has_bandwidth = f1ok && f2ok;
    if (pk.has_bandwidth) {
        double bw = pk.f2_hz - pk.f1_hz;
        pk.q = pk.freq_hz / bw;
        pk.zeta = bw / (2.0 * pk.freq_hz);
        for (int k = 0; k <= 8; k++)
            if (push(extra, pk.f1_hz + bw * k / 8.0)) return VB_ENOMEM;
    } else {
        pk.f1_hz = pk.f2_hz = pk.q = pk.zeta = NAN;
    }
    if (push(extra, pk.freq_hz) || add_peak(frf, &pk)) return VB_ENOMEM;
    return VB_OK;
}

static int find_peaks(vb_frf_plan *p, flist *g, vb_frf *frf)
{
    double *a = vb_malloc(g->n * sizeof *a);
    flist extra = {0};
    int s = a ? VB_OK : VB_ENOMEM;
    for (size_t k = 0; s == VB_OK && k < g->n; k++)
        s = amp(p, g->f[k], &a[k]);
    for (size_t i = 1; s == VB_OK && i + 1 < g->n; i++)
        if (a[i] > a[i - 1] && a[i] >= a[i + 1]) s = refine_peak(p, g, a, i, frf, &extra);
    for (size_t k = 0; s == VB_OK && k < extra.n; k++)
        s = push(g, extra.f[k]);
    sort_unique(g);
    free(a);
    free(extra.f);
    return s;
}

static void set_unit(vb_frf *frf, const vb_system *sys, long input, long output)
{
    vb_frf_quantity q = frf->quantity;
    if (q >= VB_FRF_TRANSMISSIBILITY) {
        strcpy(frf->unit, "1");
        return;
    }
    /* a rotation unless it moves with a ground translation */
    int rot_out = vb_system_influence(sys, output) == 0;
    int rot_in = vb_system_influence(sys, input) == 0;
    const char *x = rot_out ? "rad" : "m", *f = rot_in ? "(N*m)" : "N";
    const char *fmt = q == VB_FRF_RECEPTANCE ? "%s/%s"
                      : q == VB_FRF_MOBILITY ? "(%s/s)/%s"
                                             : "(%s/s^2)/%s";
    snprintf(frf->unit, sizeof frf->unit, fmt, x, f);
}

static int fill(vb_frf_plan *p, const flist *g, vb_frf *frf, vb_error *err)
{
    frf->n = g->n;
    frf->freq_hz = vb_malloc(g->n * sizeof(double));
    frf->re = vb_malloc(g->n * sizeof(double));
    frf->im = vb_malloc(g->n * sizeof(double));
    if (!frf->freq_hz || !frf->re || !frf->im) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t k = 0; k < g->n; k++) {
        double complex h;
        int s = vb_frf_plan_eval(p, g->f[k], &h);
        if (s)
            return vb_error_set(err, s, "Z(w) is singular at %.17g Hz (undamped resonance)",
                                g->f[k]);
        frf->freq_hz[k] = g->f[k];
        frf->re[k] = creal(h);
        frf->im[k] = cimag(h);
    }
    return VB_OK;
}

/* For the direct method on a classically damped system, a modal plan gives the
 * same H (to rounding) at O(n) per frequency instead of a complex LU: the golden
 * sections and bisections, hundreds of evaluations per peak, use it. *pm is left
 * empty (pm->u NULL) when the direct plan must be used; VB_ENOMEM is the only error. */
static int modal_search_plan(const vb_system *sys, long input, long output, const vb_frf_opts *o,
                             vb_frf_plan *pm)
{
    if (o->method == VB_FRF_MODAL) return VB_OK;
    vb_frf_opts mo = *o;
    mo.method = VB_FRF_MODAL;
    vb_error e;
    int s = vb_frf_plan_init(pm, sys, input, output, &mo, &e);
    if (s == VB_OK && !pm->modal_exact) vb_frf_plan_free(pm);
    return s == VB_ENOMEM ? s : VB_OK;
}

/* Default upper frequency: twice the highest natural frequency. */
static double default_to_hz(const double *nat, size_t n)
{
    double fmax = 0;
    for (size_t r = 0; r < n; r++)
        fmax = fmax > nat[r] ? fmax : nat[r];
    return fmax > 0 ? 2.0 * fmax : 1.0;
}

int vb_frf_solve(const vb_system *sys, long input, long output, const vb_frf_opts *opts,
                 vb_frf *frf, vb_error *err)
{
    memset(frf, 0, sizeof *frf);
    vb_frf_opts o = opts ? *opts : vb_frf_opts_default();
    double *nat = vb_util_zeros(sys->n);
    if (!nat) return vb_error_set(err, VB_ENOMEM, "out of memory");
    int s = natural_hz(sys, nat, err);
    if (s == VB_OK && o.to_hz == 0) o.to_hz = default_to_hz(nat, sys->n);
    if (s == VB_OK) s = check_opts(&o, err);
    vb_frf_plan p;
    memset(&p, 0, sizeof p);
    if (s == VB_OK) s = vb_frf_plan_init(&p, sys, input, output, &o, err);
    frf->quantity = o.quantity;
    int refine = o.refine && (sys->has_damping || sys->loss_factor > 0);
    flist g = {0};
    if (s == VB_OK && base_grid(&o, nat, sys->n, refine, &g))
        s = vb_error_set(err, VB_ENOMEM, "out of memory");
    vb_frf_plan pm; /* the plan the resonances are searched with */
    memset(&pm, 0, sizeof pm);
    if (s == VB_OK && refine && modal_search_plan(sys, input, output, &o, &pm))
        s = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (s == VB_OK && refine && (s = find_peaks(pm.u ? &pm : &p, &g, frf)))
        vb_error_set(err, s, "refining the resonances failed (%s)", vb_strerror(s));
    if (s == VB_OK) s = fill(&p, &g, frf, err);
    if (s == VB_OK) set_unit(frf, sys, input, output), frf->modal_exact = p.modal_exact;
    if (p.u) vb_frf_plan_free(&p);
    if (pm.u) vb_frf_plan_free(&pm);
    free(g.f);
    free(nat);
    if (s) vb_frf_free(frf);
    return s;
}
