/*
 * test_octave.c: IEC 61260 band edges, IEC 61672 A-weighting, octave band
 * levels of tones, in one call and block by block.
 *
 * References (tests/data/README.md): IEC 61260-1:2014 eq. (1)-(3) band edges;
 * IEC 61672-1:2013 Table 3 A-weighting values.
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/signal/octave.h"

#define PI 3.14159265358979323846

Test(octave, iec61260_band_edges)
{
    double c, lo, hi;
    vb_octave_band(0, 3, &c, &lo, &hi);
    check_close(c, 1000, 1e-15, 0);
    check_close(lo, 891.2509381, 1e-9, 0);
    check_close(hi, 1122.018454, 1e-9, 0);
    vb_octave_band(0, 1, &c, &lo, &hi);
    check_close(lo, 707.9457844, 1e-9, 0);
    check_close(hi, 1412.537545, 1e-9, 0);
    vb_octave_band(-20, 3, &c, &lo, &hi);
    check_close(c, 10, 1e-13, 0);
    vb_octave_band(-5, 1, &c, &lo, &hi);
    check_close(c, 31.6227766, 1e-9, 0);
    check_close(hi / lo, 1.995262315, 1e-9, 0); /* G = 10^0.3 */
}

/* IEC 61672-1:2013 Table 3, class 1 design goals, A-weighting in dB at the
 * nominal frequencies (computed at the exact base-10 midbands, rounded to
 * 0.1 dB): atol 0.05 dB plus rounding slack. */
Test(octave, a_weighting_iec61672_table)
{
    static const double nom[] = {10,   12.5, 16,   20,    25,    31.5,  40,   50,   63,
                                 80,   100,  125,  160,   200,   250,   315,  400,  500,
                                 630,  800,  1000, 1250,  1600,  2000,  2500, 3150, 4000,
                                 5000, 6300, 8000, 10000, 12500, 16000, 20000};
    static const double a_db[] = {-70.4, -63.4, -56.7, -50.5, -44.7, -39.4, -34.6, -30.2, -26.2,
                                  -22.5, -19.1, -16.1, -13.4, -10.9, -8.6,  -6.6,  -4.8,  -3.2,
                                  -1.9,  -0.8,  0.0,   0.6,   1.0,   1.2,   1.3,   1.2,   1.0,
                                  0.5,   -0.1,  -1.1,  -2.5,  -4.3,  -6.6,  -9.3};
    for (int i = 0; i < 34; i++) {
        double f = 1000 * pow(10, 0.1 * (i - 20)); /* exact midband */
        (void)nom;
        check_close(vb_a_weight_db(f), a_db[i], 0, 0.051);
    }
    check_close(vb_a_weight_db(1000), 0, 0, 1e-3);
}

/* A tone at a band centre reads its RMS in that band (unit gain at the
 * centre by design, 0.02 dB after settling) and at least 15 dB less in the
 * neighbours (3rd-order Butterworth: -18.2 dB at the adjacent centre). The
 * lowest band (10 Hz at fs 51.2 kHz, f/fs = 2e-4) is included. */
Test(octave, tones_at_band_centres)
{
    const double fs = 51200, A = 0.7;
    const size_t n = 51200 * 8;
    double *x = malloc(n * sizeof *x);
    const int xs[] = {-20, -10, 0, 10};
    for (int t = 0; t < 4; t++) {
        double fm, lo, hi;
        vb_octave_band(xs[t], 3, &fm, &lo, &hi);
        for (size_t i = 0; i < n; i++)
            x[i] = A * sin(2 * PI * fm * (double)i / fs);
        vb_octave_opts o = vb_octave_opts_default();
        o.f_min_hz = fm / 1.6;
        o.f_max_hz = fm * 1.6;
        o.ref = 1;
        vb_octave b;
        cr_assert_eq(vb_octave_compute(n, x, fs, &o, &b, NULL), VB_OK);
        cr_assert_eq(b.n_bands, 5);
        check_close(b.centre_hz[2], fm, 1e-12, 0);
        check_close(b.level_db[2], 20 * log10(A / sqrt(2)), 0, 0.02);
        cr_assert(b.level_db[1] < b.level_db[2] - 15 && b.level_db[3] < b.level_db[2] - 15,
                  "neighbours %g %g vs %g", b.level_db[1], b.level_db[3], b.level_db[2]);
        vb_octave_free(&b);
    }
    vb_octave_opts o = vb_octave_opts_default();
    o.f_max_hz = 30000; /* above Nyquist */
    vb_octave b;
    cr_assert_eq(vb_octave_compute(n, x, fs, &o, &b, NULL), VB_EINVAL);
    free(x);
}

Test(octave, a_weighted_octaves_and_nominal_labels)
{
    const double fs = 8000;
    const size_t n = 8000 * 4;
    double *x = malloc(n * sizeof *x), fm, lo, hi;
    vb_octave_band(-3, 1, &fm, &lo, &hi); /* 125 Hz octave */
    for (size_t i = 0; i < n; i++)
        x[i] = sin(2 * PI * fm * (double)i / fs);
    vb_octave_opts o = vb_octave_opts_default();
    o.fraction = 1;
    o.f_min_hz = 31.5;
    o.a_weight = 1;
    o.ref = 1;
    vb_octave b;
    cr_assert_eq(vb_octave_compute(n, x, fs, &o, &b, NULL), VB_OK);
    check_close(b.nominal_hz[0], 31.5, 0, 0);
    check_close(b.nominal_hz[2], 125, 0, 0);
    check_close(b.upper_hz[b.n_bands - 1] <= 0.45 * fs, 1, 0, 0);
    check_close(b.level_db[2], 20 * log10(1 / sqrt(2)) + vb_a_weight_db(fm), 0, 0.02);
    vb_octave_free(&b);
    free(x);
}

/* The bank pushed in uneven blocks gives the one-call levels (same n_hint). */
Test(octave, bank_blocks_equal_one_call)
{
    const double fs = 4096;
    const size_t n = 4096 * 6;
    double *x = malloc(n * sizeof *x);
    unsigned long long st = 21;
    for (size_t i = 0; i < n; i++)
        x[i] = test_rand(&st) - 0.5;
    vb_octave one, blk;
    cr_assert_eq(vb_octave_compute(n, x, fs, NULL, &one, NULL), VB_OK);
    vb_octave_bank *k;
    cr_assert_eq(vb_octave_bank_create(NULL, fs, n, &k, NULL), VB_OK);
    for (size_t i = 0; i < n;) {
        size_t m = 1 + (size_t)(test_rand(&st) * 3000);
        if (m > n - i) m = n - i;
        vb_octave_bank_push(k, m, x + i);
        i += m;
    }
    cr_assert_eq(vb_octave_bank_result(k, &blk, NULL), VB_OK);
    cr_assert_eq(blk.n_bands, one.n_bands);
    for (size_t b = 0; b < one.n_bands; b++)
        check_close(blk.level_db[b], one.level_db[b], 0, 1e-9);
    vb_octave_bank_free(k);
    vb_octave_free(&one);
    vb_octave_free(&blk);
    free(x);
}

/* Issue 9: the overall of a pure tone at 120.00 dB re 1e-6 m/s² (rms 1 m/s², with a
 * 0.37 m/s² offset) in 1/3-octave bands. The bands' filter skirts overlap, so their
 * energy sum counts the tone about 3 % more (120.13 dB, what "total" printed); the
 * overall comes from the broadband signal: 120.00 dB to rounding (the tone is
 * sampled over whole cycles). */
Test(octave, issue9_overall_is_broadband_not_band_sum)
{
    const double fs = 12800, f = 1000;
    const size_t n = 64000;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = 0.37 + sqrt(2) * sin(2 * PI * f * (double)i / fs + 0.3);
    vb_octave_opts o = vb_octave_opts_default();
    vb_octave b;
    cr_assert_eq(vb_octave_compute(n, x, fs, &o, &b, NULL), VB_OK);
    cr_log_info("overall %.4f dB, band sum %.4f dB", b.overall_db, b.band_sum_db);
    check_close(b.overall_rms, 1.0, 1e-9, 0);
    check_close(b.overall_db, 120.0, 0, 1e-6);
    cr_assert(b.band_sum_db > b.overall_db + 0.05, "band sum %.4f dB should exceed the overall",
              b.band_sum_db);
    vb_octave_free(&b);
    o.a_weight = 1; /* no A-weighted broadband level: not a number, not the band sum */
    cr_assert_eq(vb_octave_compute(n, x, fs, &o, &b, NULL), VB_OK);
    cr_assert(isnan(b.overall_db));
    check_close(b.overall_rms, 1.0, 1e-9, 0);
    vb_octave_free(&b);
    free(x);
}
