/*
 * test_levels.c: statistics, band RMS after integration, ISO 10816-3 zones
 * (octave bands: test_octave.c).
 *
 * References (tests/data/README.md): moments of a sine (rms A/sqrt2, crest
 * sqrt2, kurtosis 3/2) and of a uniform variable (kurtosis 9/5); ISO
 * 10816-3:2009 Annex A zone boundaries.
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/signal/levels.h"

#define PI 3.14159265358979323846

Test(stats, sine_and_uniform_moments_with_offset)
{
    const size_t n = 100000;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = 2.385 * sin(2 * PI * 50.0 * (double)i / 10000.0);
    vb_stats st;
    vb_stats_result r;
    vb_stats_init(&st);
    vb_stats_push(&st, n / 3, x);
    vb_stats_push(&st, n - n / 3, x + n / 3);
    cr_assert_eq(vb_stats_result_get(&st, &r, NULL), VB_OK);
    check_close(r.rms, 2.385 / sqrt(2), 1e-12, 0);
    check_close(r.crest, sqrt(2), 1e-9, 0);
    check_close(r.kurtosis, 1.5, 1e-9, 0);
    check_close(r.skewness, 0, 0, 1e-9);
    check_close(r.peak_to_peak, 2 * 2.385, 1e-9, 0);
    unsigned long long s = 7;
    for (size_t i = 0; i < n; i++)
        x[i] = 1e6 + test_rand(&s); /* large offset */
    vb_stats_init(&st);
    vb_stats_push(&st, n, x);
    cr_assert_eq(vb_stats_result_get(&st, &r, NULL), VB_OK);
    /* sampling spread of the kurtosis of 1e5 uniforms ~ 0.003 */
    check_close(r.kurtosis, 1.8, 0.01, 0);
    check_close(r.std, sqrt(1.0 / 12), 0.01, 0);
    check_close(r.mean, 1e6 + 0.5, 1e-8, 0);
    double c[4] = {1, 1, 1, 1};
    vb_stats_init(&st);
    vb_stats_push(&st, 4, c);
    cr_assert_eq(vb_stats_result_get(&st, &r, NULL), VB_EINVAL);
    free(x);
}

/* acceleration A sin(2 pi f t): velocity RMS A / (2 pi f sqrt 2) from the PSD;
 * Hann leakage spreads over +-2 bins where 1/f^2 varies: rtol 1e-3. */
Test(levels, velocity_rms_from_acceleration_psd)
{
    const double fs = 5120, A = 3.3, f = 49.7;
    const size_t n = 5120 * 20;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = A * sin(2 * PI * f * (double)i / fs);
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = 4096;
    vb_spectrum psd;
    cr_assert_eq(vb_spectrum_compute(n, x, fs, &o, &psd, NULL), VB_OK);
    double v, a;
    cr_assert_eq(vb_levels_band_rms(&psd, 10, 1000, 1, &v, NULL), VB_OK);
    check_close(v, A / (2 * PI * f) / sqrt(2), 1e-3, 0);
    cr_assert_eq(vb_levels_band_rms(&psd, 2, 1000, 0, &a, NULL), VB_OK);
    check_close(a, A / sqrt(2), 1e-3, 0);
    cr_assert_eq(vb_levels_band_rms(&psd, 100, 1000, 1, &v, NULL), VB_OK);
    cr_assert(v < 1e-3 * A / (2 * PI * f)); /* tone outside the band */
    cr_assert_eq(vb_levels_band_rms(&psd, 10, 3000, 1, &v, NULL), VB_EINVAL); /* > Nyquist */
    cr_assert_eq(vb_levels_band_rms(&psd, 0, 1000, 1, &v, NULL), VB_EINVAL);
    vb_spectrum_free(&psd);
    free(x);
}

Test(levels, iso10816_zones)
{
    vb_iso_zone z;
    cr_assert_eq(vb_iso10816_zone(2.0, VB_ISO_GROUP2, VB_ISO_RIGID, &z, NULL), VB_OK);
    cr_assert_eq(z.zone, 'B');
    check_close(z.cd_mm_s, 4.5, 0, 0);
    vb_iso10816_zone(4.5, VB_ISO_GROUP2, VB_ISO_RIGID, &z, NULL);
    cr_assert_eq(z.zone, 'D'); /* on a boundary: the higher zone */
    vb_iso10816_zone(0.5, VB_ISO_GROUP1, VB_ISO_FLEXIBLE, &z, NULL);
    cr_assert_eq(z.zone, 'A');
    vb_iso10816_zone(10.9, VB_ISO_GROUP1, VB_ISO_FLEXIBLE, &z, NULL);
    cr_assert_eq(z.zone, 'C');
    vb_iso10816_zone(4.0, VB_ISO_GROUP1, VB_ISO_RIGID, &z, NULL);
    cr_assert_eq(z.zone, 'B');
    cr_assert_eq(vb_iso10816_zone(1, 3, VB_ISO_RIGID, &z, NULL), VB_EINVAL);
    cr_assert_eq(vb_iso10816_zone(-1, VB_ISO_GROUP1, VB_ISO_RIGID, &z, NULL), VB_EINVAL);
}

/* IEC 61260-1:2014: f_m = 1000 G^(x/b), G = 10^0.3; edges f_m G^(-+1/2b). */
