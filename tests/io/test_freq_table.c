/*
 * test_freq_table.c: reading a magnitude over frequency (vibra/io/freq_table.h):
 * which column is the magnitude for each of vibra's writers, --channel, the
 * refusals, and every allocation failing in turn.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/io/freq_table.h"

static int read_table(const char *text, const char *channel, vb_freq_table *t, vb_error *err)
{
    char *path = write_temp(text, ".csv");
    vb_error_clear(err);
    int s = vb_freq_table_read(path, channel, t, err);
    remove(path);
    free(path);
    return s;
}

/* |H| = 5 at 2 Hz in every layout: re 3, im -4. */
static const char frf[] = "# vibra frf\nfreq_hz,re,im,abs,phase_deg\n1,1,0,1,0\n"
                          "2,3,-4,5,-53.13\n3,0.6,0.8,1,53.13\n";

Test(freq_table, frf_uses_abs_never_re)
{
    vb_freq_table t;
    vb_error err;
    cr_assert_eq(read_table(frf, NULL, &t, &err), VB_OK, "%s", err.message);
    cr_assert_eq(t.n, 3);
    check_close(t.magnitude[1], 5, 0, 0);
    cr_assert_str_eq(t.source, "abs");
    vb_freq_table_free(&t);
    cr_assert_eq(read_table(frf, "abs", &t, &err), VB_OK);
    vb_freq_table_free(&t);
    cr_assert_eq(read_table(frf, "3", &t, &err), VB_OK); /* 3rd column after freq_hz */
    check_close(t.magnitude[1], 5, 0, 0);
    vb_freq_table_free(&t);
    static const char *const refused[] = {"re", "im", "phase_deg", "1"};
    for (size_t i = 0; i < 4; i++) {
        cr_assert_eq(read_table(frf, refused[i], &t, &err), VB_EINVAL, "%s", refused[i]);
        cr_assert(strstr(err.message, "not a magnitude"), "%s", err.message);
        cr_assert_eq(err.line, 2);
    }
    cr_assert_eq(read_table(frf, "mag", &t, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "no column 'mag'"), "%s", err.message);
}

Test(freq_table, hypot_of_re_im_and_estimate_columns)
{
    vb_freq_table t;
    vb_error err;
    cr_assert_eq(read_table("freq_hz,re,im\n1,1,0\n2,3,-4\n3,0,1\n", NULL, &t, &err), VB_OK);
    check_close(t.magnitude[1], 5, 1e-15, 0);
    cr_assert_str_eq(t.source, "sqrt(re^2+im^2)");
    vb_freq_table_free(&t);
    const char *est = "freq_hz,h1_re,h1_im,h1_mag,h1_phase_deg,coherence\n1,1,0,1,0,1\n"
                      "2,3,-4,5,-53,1\n3,0,1,1,90,1\n";
    cr_assert_eq(read_table(est, NULL, &t, &err), VB_OK);
    cr_assert_str_eq(t.source, "h1_mag");
    vb_freq_table_free(&t);
    cr_assert_eq(read_table(est, "coherence", &t, &err), VB_EINVAL);
}

Test(freq_table, spectrum_columns)
{
    vb_freq_table t;
    vb_error err;
    cr_assert_eq(read_table("freq_hz,psd_m2_s4_per_hz\n1,4\n2,25\n3,9\n", NULL, &t, &err), VB_OK);
    check_close(t.magnitude[1], 5, 0, 0);
    cr_assert_str_eq(t.source, "sqrt(psd_m2_s4_per_hz)");
    vb_freq_table_free(&t);
    cr_assert_eq(read_table("freq_hz,amplitude_peak_m_s2\n1,4\n2,5\n3,9\n", NULL, &t, &err), VB_OK);
    check_close(t.magnitude[1], 5, 0, 0);
    vb_freq_table_free(&t);
}

Test(freq_table, refusals_name_file_line_and_column)
{
    vb_freq_table t;
    vb_error err;
    cr_assert_eq(read_table("freq_hz,a,b\n1,1,2\n2,2,3\n3,1,1\n", NULL, &t, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "choose one with --channel"), "%s", err.message);
    cr_assert_eq(err.line, 1);
    cr_assert_eq(read_table("t_s,x\n0,1\n1,2\n2,3\n", NULL, &t, &err), VB_EPARSE);
    cr_assert(strstr(err.message, "not a frequency"), "%s", err.message);
    cr_assert_eq(read_table("freq_hz,abs\n1,1\n2,x\n3,1\n", NULL, &t, &err), VB_EPARSE);
    cr_assert_eq(err.line, 3);
    cr_assert_eq(read_table("freq_hz,abs\n1,1\n2,2,2\n3,1\n", NULL, &t, &err), VB_EPARSE);
    cr_assert_eq(err.line, 3);
    cr_assert_eq(read_table("1,2\n3,4\n", NULL, &t, &err), VB_EPARSE);
    cr_assert(strstr(err.message, "no header row"), "%s", err.message);
    cr_assert_eq(vb_freq_table_read("/nonexistent/f.csv", NULL, &t, &err), VB_EIO);
}

Test(freq_table, detect)
{
    char *a = write_temp(frf, ".csv"), *b = write_temp("t_s,x\n0,1\n", ".csv");
    cr_assert_eq(vb_freq_table_detect(a), 1);
    cr_assert_eq(vb_freq_table_detect(b), 0);
    cr_assert_eq(vb_freq_table_detect("/nonexistent/f.csv"), 0);
    remove(a);
    remove(b);
    free(a);
    free(b);
}

Test(freq_table, every_allocation_failing)
{
    vb_freq_table t;
    vb_error err;
    char *path = write_temp(frf, ".csv");
    for (long k = 1;; k++) {
        vb_alloc_fail_at(k, 0);
        vb_error_clear(&err);
        int s = vb_freq_table_read(path, NULL, &t, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(s, VB_OK);
            vb_freq_table_free(&t);
            break;
        }
        cr_assert_eq(s, VB_ENOMEM, "allocation %ld: status %d", k, s);
    }
    remove(path);
    free(path);
}
