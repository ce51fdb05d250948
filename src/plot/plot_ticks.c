/*
 * plot_ticks.c: tick positions and labels for linear and log10 axes.
 *
 * Pure functions of the axis range (no PLplot), so the renderer and the tests
 * share them. Linear ticks step by 1, 2 or 5 x 10ⁿ; log ticks sit on decades,
 * labelled with Unicode superscripts ("10⁻²"), which the cairo driver draws
 * as ordinary text.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot/plot_impl.h"
#include "vibra/plot/plot.h"

/* Relative slack when deciding whether a tick lies inside [lo, hi]. */
#define TICK_SLACK 1e-9

static const char *const superscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

void vb_plot_power_label(int exponent, char *buf, size_t n)
{
    char digits[16];
    snprintf(digits, sizeof digits, "%d", exponent < 0 ? -exponent : exponent);
    snprintf(buf, n, "10%s", exponent < 0 ? "⁻" : "");
    for (const char *d = digits; *d; d++) {
        size_t len = strlen(buf);
        snprintf(buf + len, n - len, "%s", superscript[*d - '0']);
    }
}

void vb_plot_number_label(double v, int decimals, char *buf, size_t n)
{
    double a = fabs(v);
    const char *sign = v < 0 && a >= 1e-12 ? "−" : ""; /* typeset minus (U+2212), no "-0" */
    if (a != 0.0 && (a < 1e-3 || a >= 1e5)) {
        int e = (int)floor(log10(a) + TICK_SLACK);
        int dm = e + decimals < 0 ? 0 : e + decimals > 15 ? 15 : e + decimals;
        double m = a / pow(10.0, e);
        char p[VB_PLOT_TICK_LABEL_MAX];
        vb_plot_power_label(e, p, sizeof p);
        if (dm == 0 && fabs(m - 1.0) < 1e-9)
            snprintf(buf, n, "%s%s", sign, p);
        else
            snprintf(buf, n, "%s%.*f×%s", sign, dm, m, p);
        return;
    }
    snprintf(buf, n, "%s%.*f", sign, decimals < 0 ? 0 : decimals, a);
}

static int push(vb_tick *t, size_t max, size_t *n, double v, int labelled)
{
    if (*n >= max) return 0;
    t[*n].value = v;
    t[*n].labelled = labelled;
    t[*n].label[0] = '\0';
    (*n)++;
    return 1;
}

/* The step of 1, 2 or 5 x 10ⁿ whose tick count over [lo, hi] is nearest target. */
static double nice_step(double lo, double hi, size_t target)
{
    double best = hi - lo, best_miss = INFINITY;
    double p0 = pow(10.0, floor(log10((hi - lo) / (double)target)) - 1.0);
    for (int e = 0; e < 4; e++)
        for (int m = 0; m < 3; m++) {
            double step = p0 * pow(10.0, e) * (m == 0 ? 1.0 : m == 1 ? 2.0 : 5.0);
            double count = floor(hi / step + TICK_SLACK) - ceil(lo / step - TICK_SLACK) + 1.0;
            double miss = fabs(count - (double)target) + (count < 2 ? 100.0 : 0.0);
            if (miss < best_miss) {
                best_miss = miss;
                best = step;
            }
        }
    return best;
}

/* Labels lo and hi only, with enough digits to tell them apart: for a span
 * that is tiny beside the values (1e9 .. 1e9 + 1), where stepped ticks would
 * all read the same. */
static void ends_only(double lo, double hi, vb_tick *ticks, size_t max, size_t *n)
{
    int digits = 3 + (int)ceil(log10(fmax(fabs(lo), fabs(hi)) / (hi - lo)));
    if (digits > 17) digits = 17;
    double v[2] = {lo, hi};
    for (int i = 0; i < 2; i++)
        if (push(ticks, max, n, v[i], 1))
            snprintf(ticks[*n - 1].label, VB_PLOT_TICK_LABEL_MAX, "%.*g", digits, v[i]);
}

int vb_plot_linear_ticks(double lo, double hi, size_t target, vb_tick *ticks, size_t max, size_t *n,
                         vb_error *err)
{
    *n = 0;
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || target < 2)
        return vb_error_set(err, VB_EINVAL, "linear ticks need finite lo < hi, not [%g, %g]", lo,
                            hi);
    double step = nice_step(lo, hi, target);
    double mant = step / pow(10.0, floor(log10(step) + TICK_SLACK));
    double minor = step / (fabs(mant - 2.0) < 0.01 ? 4.0 : 5.0);
    double slack = TICK_SLACK * (hi - lo);
    int decimals = (int)ceil(-log10(step) - TICK_SLACK);
    if (fmax(fabs(lo), fabs(hi)) / minor > 1e12) { /* span tiny beside the values */
        ends_only(lo, hi, ticks, max, n);
        return VB_OK;
    }
    long k0 = (long)ceil((lo - slack) / minor), k1 = (long)floor((hi + slack) / minor);
    long per = (long)floor(step / minor + 0.5);
    for (long k = k0; k <= k1; k++) {
        long r = k % per;
        int labelled = r == 0;
        if (!push(ticks, max, n, (double)k * minor, labelled)) break;
        if (labelled)
            vb_plot_number_label((double)k * minor, decimals, ticks[*n - 1].label,
                                 VB_PLOT_TICK_LABEL_MAX);
    }
    return VB_OK;
}

/* Range spanning under two decades: 1, 2, 5 x 10ⁿ labelled, the rest minor. */
static void short_log_ticks(double lo, double hi, vb_tick *ticks, size_t max, size_t *n)
{
    int e0 = (int)floor(log10(lo)), e1 = (int)ceil(log10(hi));
    for (int e = e0; e <= e1; e++) {
        double p = pow(10.0, e);
        for (int m = 1; m <= 9; m++) {
            double v = m * p;
            if (v < lo * (1 - TICK_SLACK) || v > hi * (1 + TICK_SLACK)) continue;
            int labelled = m == 1 || m == 2 || m == 5;
            if (!push(ticks, max, n, v, labelled)) return;
            if (labelled) vb_plot_number_label(v, -e, ticks[*n - 1].label, VB_PLOT_TICK_LABEL_MAX);
        }
    }
}

static void decade_ticks(double lo, double hi, vb_tick *ticks, size_t max, size_t *n)
{
    double llo = log10(lo), lhi = log10(hi);
    int e0 = (int)floor(llo + TICK_SLACK), e1 = (int)floor(lhi + TICK_SLACK);
    int first = (int)ceil(llo - TICK_SLACK);
    int decades = e1 - first + 1, every = decades > 10 ? (decades + 9) / 10 : 1;
    int minors = lhi - llo <= 6.0 + TICK_SLACK;
    int all_decades = decades <= (int)VB_PLOT_MAX_TICKS / 2; /* else labelled ones only */
    for (int e = e0; e <= e1; e++) {
        double p = pow(10.0, e);
        if (e >= first) {
            int labelled = (e - first) % every == 0;
            if (!labelled && !all_decades) continue;
            if (!push(ticks, max, n, p, labelled)) return;
            if (labelled) vb_plot_power_label(e, ticks[*n - 1].label, VB_PLOT_TICK_LABEL_MAX);
        }
        for (int m = 2; minors && m <= 9; m++) {
            double v = m * p;
            if (v >= lo * (1 - TICK_SLACK) && v <= hi * (1 + TICK_SLACK))
                if (!push(ticks, max, n, v, 0)) return;
        }
    }
}

int vb_plot_log_ticks(double lo, double hi, vb_tick *ticks, size_t max, size_t *n, vb_error *err)
{
    *n = 0;
    if (!isfinite(lo) || !isfinite(hi) || !(lo > 0) || !(lo < hi))
        return vb_error_set(err, VB_EINVAL, "log ticks need finite 0 < lo < hi, not [%g, %g]", lo,
                            hi);
    if (log10(hi / lo) < 2.0 - TICK_SLACK) {
        short_log_ticks(lo, hi, ticks, max, n);
        size_t labels = 0;
        for (size_t i = 0; i < *n; i++)
            labels += (size_t)ticks[i].labelled;
        if (labels >= 2) return VB_OK;
        return vb_plot_linear_ticks(lo, hi, 5, ticks, max, n, err);
    }
    decade_ticks(lo, hi, ticks, max, n);
    return VB_OK;
}
