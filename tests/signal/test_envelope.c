/*
 * test_envelope.c: the envelope spectrum of an AM carrier and the
 * spectral-kurtosis band choice for an impulsive carrier.
 *
 * References (tests/data/README.md): the envelope of (1 + m cos w_m t) cos w_c t
 * is 1 + m cos w_m t.
 */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vibra/signal/envelope.h"

#define PI 3.14159265358979323846

Test(envelope, am_carrier_envelope_line)
{
    const double fs = 12800, fc = 3000, m = 0.4;
    const size_t n = 128000;
    const double fm = 95 * fs / 32768; /* on a line of the 32768-point envelope spectrum */
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        x[i] = (1 + m * cos(2 * PI * fm * t)) * cos(2 * PI * fc * t);
    }
    vb_envelope_opts o = vb_envelope_opts_default();
    o.f_lo_hz = 2000;
    o.f_hi_hz = 4000;
    vb_envelope e;
    cr_assert_eq(vb_envelope_compute(n, x, fs, &o, &e, NULL), VB_OK);
    cr_assert_eq(e.spectrum.nfft, 32768);
    double at;
    vb_window hann = {VB_WINDOW_HANN, 0};
    double a = vb_spectrum_max_near(&e.spectrum, &hann, fm, 1, &at);
    check_close(at, fm, 0, 0.01);
    check_close(a, m / sqrt(2), 1e-3, 0);  /* Hann on a line: exact but for end effects */
    cr_assert(e.spectrum.value[0] < 1e-3); /* envelope mean removed */
    vb_envelope_free(&e);
    /* spectral kurtosis finds the band of an impulsive carrier */
    o.f_lo_hz = o.f_hi_hz = 0;
    unsigned long long st = 5;
    for (size_t i = 0; i < n; i++) {
        double t = (double)(i % 128) / fs; /* 100 Hz bursts ringing at 4 kHz */
        x[i] = exp(-2000 * t) * sin(2 * PI * 4000 * t) + 1.0 * (test_rand(&st) - 0.5);
    }
    cr_assert_eq(vb_envelope_compute(n, x, fs, &o, &e, NULL), VB_OK);
    cr_assert(e.by_kurtosis);
    cr_assert(e.f_lo_hz < 4000 && e.f_hi_hz > 4000, "band %g-%g", e.f_lo_hz, e.f_hi_hz);
    vb_envelope_free(&e);
    o.f_lo_hz = 5000;
    o.f_hi_hz = 7000; /* above Nyquist */
    cr_assert_eq(vb_envelope_compute(n, x, fs, &o, &e, NULL), VB_EINVAL);
    free(x);
}
