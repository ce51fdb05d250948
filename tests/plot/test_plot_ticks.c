/*
 * test_plot_ticks.c: tick positions and labels of linear and log axes.
 *
 * Reference: the decades and 1-2-5 sequences written out by hand for ranges
 * spanning 1, 3 and 8 decades (and a ragged 3.9-decade range and a 20-decade
 * one); labels must read 10ⁿ with Unicode superscripts.
 */
#include <math.h>
#include <string.h>

#include "check.h"
#include "vibra/plot/plot.h"

static size_t labelled(const vb_tick *t, size_t n, const char **labels, double *values)
{
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (t[i].labelled) {
            labels[m] = t[i].label;
            values[m++] = t[i].value;
        }
    return m;
}

static void expect_labels(double lo, double hi, size_t nwant, const char *const *want,
                          const double *want_v, size_t minors_want)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_log_ticks(lo, hi, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    cr_assert_eq(m, nwant, "[%g, %g]: %zu labels, want %zu", lo, hi, m, nwant);
    for (size_t i = 0; i < m; i++) {
        cr_assert_str_eq(got[i], want[i], "[%g, %g] label %zu", lo, hi, i);
        check_close(v[i], want_v[i], 1e-12, 0);
    }
    cr_assert_eq(n - m, minors_want, "[%g, %g]: %zu minor ticks, want %zu", lo, hi, n - m,
                 minors_want);
    for (size_t i = 1; i < n; i++)
        cr_assert(t[i].value > t[i - 1].value, "ascending");
}

Test(plot_ticks, one_decade_labels_1_2_5)
{
    const char *want[] = {"1", "2", "5", "10"};
    const double v[] = {1, 2, 5, 10};
    /* 1..10: 1, 2, 5, 10 labelled; 3, 4, 6, 7, 8, 9 minor */
    expect_labels(1.0, 10.0, 4, want, v, 6);
}

Test(plot_ticks, one_decade_below_one)
{
    const char *want[] = {"0.02", "0.05", "0.1", "0.2"};
    const double v[] = {0.02, 0.05, 0.1, 0.2};
    /* 0.015..0.25: minors 0.03, 0.04, 0.06..0.09 */
    expect_labels(0.015, 0.25, 4, want, v, 6);
}

Test(plot_ticks, three_decades)
{
    const char *want[] = {"10⁻²", "10⁻¹", "10⁰", "10¹"};
    const double v[] = {0.01, 0.1, 1, 10};
    /* 2..9 in each of the three decades below 10 */
    expect_labels(0.01, 10.0, 4, want, v, 24);
}

Test(plot_ticks, ragged_range_labels_decades_inside)
{
    const char *want[] = {"10⁻¹", "10⁰", "10¹", "10²"};
    const double v[] = {0.1, 1, 10, 100};
    /* 0.03..250: minors 0.03..0.09 (7), 0.2..0.9, 2..9, 20..90 (8 each), 200 (1) */
    expect_labels(0.03, 250.0, 4, want, v, 32);
}

Test(plot_ticks, eight_decades_no_minor_ticks)
{
    const char *want[] = {"10⁻⁴", "10⁻³", "10⁻²", "10⁻¹", "10⁰", "10¹", "10²", "10³", "10⁴"};
    const double v[] = {1e-4, 1e-3, 1e-2, 1e-1, 1, 10, 100, 1e3, 1e4};
    expect_labels(1e-4, 1e4, 9, want, v, 0);
}

Test(plot_ticks, twenty_decades_thinned_to_ten_labels)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_log_ticks(1e-10, 1e10, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    cr_assert(m >= 2 && m <= 10, "%zu labels", m);
    cr_assert_str_eq(got[0], "10⁻¹⁰");
    cr_assert_eq(n, 21, "every decade keeps a tick");
}

Test(plot_ticks, six_hundred_decades_fit_in_the_tick_array)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_log_ticks(1e-300, 1e300, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    /* 601 decades, every 61st labelled: 10^-300, 10^-239, ..., 10^249 */
    cr_assert_eq(m, 10, "%zu labels", m);
    cr_assert_str_eq(got[0], "10⁻³⁰⁰");
    cr_assert_str_eq(got[9], "10²⁴⁹");
}

Test(plot_ticks, bad_log_range_is_einval)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 7;
    vb_error err;
    cr_assert_eq(vb_plot_log_ticks(0.0, 10.0, t, VB_PLOT_MAX_TICKS, &n, &err), VB_EINVAL);
    cr_assert_eq(n, 0);
    cr_assert_eq(vb_plot_log_ticks(10.0, 1.0, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_EINVAL);
    cr_assert_eq(vb_plot_log_ticks(1.0, INFINITY, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_EINVAL);
}

Test(plot_ticks, narrow_log_range_falls_back_to_linear)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_log_ticks(3.1, 3.9, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    cr_assert(m >= 2, "%zu labels", m);
    for (size_t i = 0; i < m; i++)
        cr_assert(v[i] >= 3.1 && v[i] <= 3.9);
}

Test(plot_ticks, linear_steps_and_labels)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_linear_ticks(0.0, 310.0, 4, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    const char *want[] = {"0", "100", "200", "300"};
    cr_assert_eq(m, 4);
    for (size_t i = 0; i < m; i++) {
        cr_assert_str_eq(got[i], want[i]);
        check_close(v[i], 100.0 * (double)i, 0, 1e-12);
    }
}

Test(plot_ticks, linear_negative_and_decimal_labels)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_linear_ticks(-1.3, 1.3, 5, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    /* step 0.5: -1.0 -0.5 0.0 0.5 1.0, minus sign U+2212, never "-0" */
    const char *want[] = {"−1.0", "−0.5", "0.0", "0.5", "1.0"};
    cr_assert_eq(m, 5, "%zu labels", m);
    for (size_t i = 0; i < m; i++)
        cr_assert_str_eq(got[i], want[i]);
}

Test(plot_ticks, linear_large_values_use_powers)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_linear_ticks(0.0, 4e5, 5, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    cr_assert(m >= 3);
    cr_assert_str_eq(got[m - 1], "4×10⁵", "last label %s", got[m - 1]);
}

Test(plot_ticks, tiny_span_beside_large_values_labels_the_ends)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_linear_ticks(1e15, 1e15 + 2.0, 5, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    cr_assert_eq(n, 2);
    cr_assert(strcmp(t[0].label, t[1].label) != 0, "labels '%s' and '%s' differ", t[0].label,
              t[1].label);
}

Test(plot_ticks, large_values_keep_the_digits_that_differ)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_linear_ticks(1e9, 1e9 + 1e6, 5, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    cr_assert(m >= 3);
    for (size_t i = 1; i < m; i++)
        cr_assert(strcmp(got[i], got[i - 1]) != 0, "labels %zu and %zu both '%s'", i - 1, i,
                  got[i]);
    cr_assert_str_eq(got[0], "1.0000×10⁹", "first label %s", got[0]);
}

Test(plot_ticks, short_log_range_of_large_values)
{
    vb_tick t[VB_PLOT_MAX_TICKS];
    size_t n = 0;
    cr_assert_eq(vb_plot_log_ticks(1e5, 1e6, t, VB_PLOT_MAX_TICKS, &n, NULL), VB_OK);
    const char *got[VB_PLOT_MAX_TICKS];
    double v[VB_PLOT_MAX_TICKS];
    size_t m = labelled(t, n, got, v);
    const char *want[] = {"10⁵", "2×10⁵", "5×10⁵", "10⁶"};
    cr_assert_eq(m, 4);
    for (size_t i = 0; i < m; i++)
        cr_assert_str_eq(got[i], want[i]);
}
