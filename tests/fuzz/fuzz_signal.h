/*
 * fuzz_signal.h: the body of the signal harnesses (fuzz_signal_*.c): the
 * bytes in a temporary file with the format's extension, vb_signal_read
 * (again with --fs 51200 when the file gives no sample rate), then a
 * 64-point spectrum of the first channel when it holds at least 64 and at
 * most 10^6 samples.
 */
#ifndef VIBRA_FUZZ_SIGNAL_H
#define VIBRA_FUZZ_SIGNAL_H

#include "fuzz_common.h"
#include "vibra/io/signal_io.h"
#include "vibra/signal/spectrum.h"

static inline void fuzz_spectrum_of(const vb_signal *sig)
{
    if (sig->n_samples < 64 || sig->n_samples > 1000000) return;
    if (fuzz_max_abs(vb_signal_channel(sig, 0), sig->n_samples) >= FUZZ_NEXT_STAGE_MAX) return;
    vb_spectrum_opts so = vb_spectrum_opts_default();
    so.nfft = 64;
    vb_spectrum sp;
    vb_error err;
    int s =
        vb_spectrum_compute(sig->n_samples, vb_signal_channel(sig, 0), sig->fs_hz, &so, &sp, &err);
    fuzz_check_status("vb_spectrum_compute", s);
    if (s) return;
    fuzz_check_finite("spectrum.value", sp.value, sp.n_bins);
    fuzz_check_finite("spectrum.freq_hz", sp.freq_hz, sp.n_bins);
    vb_spectrum_free(&sp);
}

static inline int fuzz_signal(const uint8_t *data, size_t size, const char *suffix)
{
    const char *path = fuzz_temp_file(data, size, suffix);
    vb_signal_read_opts o = vb_signal_read_opts_default();
    vb_signal *sig = NULL;
    vb_error err;
    int s = vb_signal_read(path, &o, &sig, &err);
    fuzz_check_status("vb_signal_read", s);
    if (s == VB_EINVAL) {
        o.fs_hz = 51200;
        s = vb_signal_read(path, &o, &sig, &err);
        fuzz_check_status("vb_signal_read --fs", s);
    }
    if (s) return 0;
    fuzz_check_finite("signal.fs_hz", &sig->fs_hz, 1);
    fuzz_check_finite("signal.data", sig->data, sig->n_samples * sig->n_channels);
    fuzz_spectrum_of(sig);
    vb_signal_free(sig);
    return 0;
}

#endif
