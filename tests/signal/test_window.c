/*
 * test_window.c: the data windows against closed forms.
 *
 * References (tests/data/README.md): coherent gain of a cosine-sum window is
 * a_0 and its ENBW (a_0^2 + sum_{j>0} a_j^2 / 2) / a_0^2 bins (Harris 1978,
 * exact for the periodic window since the cosines sum to zero over a period).
 */
#include <stdlib.h>

#include "check.h"
#include "vibra/signal/window.h"

static void window_sums(const char *name, size_t n, double *cg, double *enbw)
{
    vb_window w;
    cr_assert_eq(vb_window_parse(name, &w, NULL), VB_OK);
    double *v = malloc(n * sizeof *v), s1 = 0, s2 = 0;
    vb_window_fill(&w, n, v);
    for (size_t i = 0; i < n; i++)
        s1 += v[i], s2 += v[i] * v[i];
    *cg = s1 / (double)n;
    *enbw = (double)n * s2 / (s1 * s1);
    free(v);
}

static void check_cosine_sum(const char *name, const double *a, size_t m)
{
    double cg, enbw, sq = 0;
    window_sums(name, 1024, &cg, &enbw);
    for (size_t j = 1; j < m; j++)
        sq += a[j] * a[j] / 2;
    /* exact up to rounding in a 1024-term sum */
    check_close(cg, a[0], 1e-13, 0);
    check_close(enbw, (a[0] * a[0] + sq) / (a[0] * a[0]), 1e-12, 0);
}

Test(window, coherent_gain_and_enbw_closed_forms)
{
    const double hann[] = {0.5, 0.5}, hamming[] = {0.54, 0.46},
                 ft[] = {0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368},
                 bh[] = {0.35875, 0.48829, 0.14128, 0.01168}, rect[] = {1};
    check_cosine_sum("hann", hann, 2);
    check_cosine_sum("hamming", hamming, 2);
    check_cosine_sum("flattop", ft, 5);
    check_cosine_sum("blackman-harris", bh, 4);
    check_cosine_sum("rect", rect, 1);
    double cg, enbw;
    window_sums("hann", 1024, &cg, &enbw);
    check_close(enbw, 1.5, 1e-13, 0);         /* the textbook Hann value */
    window_sums("kaiser:0", 512, &cg, &enbw); /* I0(0) = 1: rectangular */
    check_close(cg, 1, 1e-15, 0);
}

Test(window, periodic_form_and_bad_names)
{
    vb_window w;
    double v[8];
    vb_window_parse("hann", &w, NULL);
    vb_window_fill(&w, 8, v);
    check_close(v[0], 0, 0, 1e-16);
    check_close(v[4], 1, 1e-15, 0); /* DFT-even: peak at n/2, no zero at the end */
    check_close(v[1], v[7], 1e-15, 0);
    vb_window_parse("kaiser:8.6", &w, NULL);
    vb_window_fill(&w, 8, v);
    check_close(v[4], 1, 1e-15, 0);
    check_close(v[2], v[6], 1e-14, 0);
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_window_parse("hanning", &w, &err), VB_EINVAL);
    cr_assert_eq(vb_window_parse("kaiser:-1", &w, NULL), VB_EINVAL);
    cr_assert_eq(vb_window_parse("kaiser:", &w, NULL), VB_EINVAL);
}
