/*
 * test_frfset.c: the FRF-set container (frfset.h): layout, grid and label
 * checks, bands, reciprocity, labels. References: the layout and rules the
 * header states.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "vibra/ident/frfset.h"

static vb_frfset *make(size_t nf, size_t no, size_t nr)
{
    vb_frfset *s;
    vb_error err;
    cr_assert_eq(vb_frfset_create(nf, no, nr, &s, &err), VB_OK);
    for (size_t k = 0; k < nf; k++) s->freq_hz[k] = 2.0 + 0.5 * (double)k;
    for (size_t o = 0; o < no; o++) snprintf(s->out[o].point, VB_DOF_NAME_MAX, "%zu", o + 1);
    for (size_t r = 0; r < nr; r++) snprintf(s->ref[r].point, VB_DOF_NAME_MAX, "%zu", r + 1);
    for (size_t i = 0; i < no * nr * nf; i++) {
        s->re[i] = (double)i;
        s->im[i] = -(double)i;
    }
    return s;
}

Test(frfset, check_accepts_a_uniform_grid_and_refuses_the_rest)
{
    vb_frfset *s = make(10, 3, 2);
    vb_error err;
    cr_assert_eq(vb_frfset_check(s, &err), VB_OK, "%s", err.message);
    s->freq_hz[4] += 1e-3;
    cr_assert_eq(vb_frfset_check(s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "not uniform at line 5"), "%s", err.message);
    s->freq_hz[4] -= 1e-3;
    s->im[vb_frfset_index(s, 2, 1) + 3] = NAN;
    cr_assert_eq(vb_frfset_check(s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "FRF 3/2 is not finite at 3.5 Hz"), "%s", err.message);
    s->im[vb_frfset_index(s, 2, 1) + 3] = 0;
    strcpy(s->out[2].point, "1");
    cr_assert_eq(vb_frfset_check(s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "response DOF 1 appears twice"), "%s", err.message);
    s->out[2].dir = 3;
    cr_assert_eq(vb_frfset_check(s, &err), VB_OK, "%s", err.message);
    vb_frfset_free(s);
}

Test(frfset, band_selects_lines_and_refuses_an_empty_one)
{
    vb_frfset *s = make(10, 1, 1); /* 2.0 .. 6.5 Hz */
    size_t a, b;
    vb_error err;
    cr_assert_eq(vb_frfset_band(s, 3.0, 4.0, 1, &a, &b, &err), VB_OK);
    cr_assert_eq(a, 2);
    cr_assert_eq(b, 5);
    cr_assert_eq(vb_frfset_band(s, 0, 0, 1, &a, &b, &err), VB_OK);
    cr_assert(a == 0 && b == 10);
    cr_assert_eq(vb_frfset_band(s, 7, 9, 1, &a, &b, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "band 7:9 Hz holds 0 lines"), "%s", err.message);
    cr_assert_eq(vb_frfset_band(s, 3.0, 4.0, 4, &a, &b, &err), VB_EINVAL);
    vb_frfset_free(s);
}

Test(frfset, transpose_exchanges_responses_and_references)
{
    vb_frfset *s = make(4, 3, 2), *t;
    s->out[1].dir = -2;
    vb_error err;
    cr_assert_eq(vb_frfset_transpose(s, &t, &err), VB_OK);
    cr_assert(t->n_out == 2 && t->n_ref == 3);
    for (size_t o = 0; o < 3; o++)
        for (size_t r = 0; r < 2; r++)
            for (size_t k = 0; k < 4; k++) {
                cr_assert_eq(t->re[vb_frfset_index(t, r, o) + k], s->re[vb_frfset_index(s, o, r) + k]);
                cr_assert_eq(t->im[vb_frfset_index(t, r, o) + k], s->im[vb_frfset_index(s, o, r) + k]);
            }
    cr_assert_eq(t->ref[1].dir, -2);
    vb_frfset_free(s);
    vb_frfset_free(t);
}

Test(frfset, labels_format_and_directions_parse)
{
    vb_dof_label d = {"12", 3};
    char buf[64];
    vb_dof_label_format(&d, buf, sizeof buf);
    cr_assert_str_eq(buf, "12+Z");
    d.dir = -4;
    vb_dof_label_format(&d, buf, sizeof buf);
    cr_assert_str_eq(buf, "12-RX");
    d.dir = 0;
    vb_dof_label_format(&d, buf, sizeof buf);
    cr_assert_str_eq(buf, "12");
    const char *in[] = {"+X", "x", "-Z", "RZ", "+ry", "5", "-3", ""};
    const int want[] = {1, 1, -3, 6, 5, 5, -3, 0};
    vb_error err;
    for (int i = 0; i < 8; i++) {
        int dir = 99;
        cr_assert_eq(vb_dof_dir_parse(in[i], &dir, &err), VB_OK, "%s", in[i]);
        cr_assert_eq(dir, want[i], "%s", in[i]);
    }
    int dir;
    cr_assert_eq(vb_dof_dir_parse("W", &dir, &err), VB_EINVAL);
    cr_assert_eq(vb_dof_dir_parse("+", &dir, &err), VB_EINVAL);
}

Test(frfset, power_sum_adds_squared_magnitudes)
{
    vb_frfset *s = make(3, 2, 1);
    double p[3];
    vb_frfset_power_sum(s, p);
    /* line k of FRF j holds (j*3+k)(1 - i) */
    for (size_t k = 0; k < 3; k++) {
        double a = (double)k, b = (double)(3 + k);
        check_close(p[k], 2 * a * a + 2 * b * b, 1e-15, 0);
    }
    vb_frfset_free(s);
}
