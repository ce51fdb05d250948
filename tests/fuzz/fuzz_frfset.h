/*
 * fuzz_frfset.h: the body of the FRF-set harnesses (fuzz_frfset_*.c): the
 * bytes in a temporary file with the format's extension, vb_frfset_read,
 * then, for a set of at most 20000 lines and 64 FRFs whose values are below
 * FUZZ_NEXT_STAGE_MAX, peak picking (vb_ema_identify) with every number it
 * returns checked finite.
 */
#ifndef VIBRA_FUZZ_FRFSET_H
#define VIBRA_FUZZ_FRFSET_H

#include "fuzz_common.h"
#include "vibra/ident/ema.h"
#include "vibra/io/frfset_io.h"

static inline void fuzz_ema_of(const vb_frfset *s)
{
    size_t nf = s->n_out * s->n_ref, n = nf * s->n_freq;
    if (s->n_freq > 20000 || nf > 64) return;
    if (fuzz_max_abs(s->re, n) >= FUZZ_NEXT_STAGE_MAX ||
        fuzz_max_abs(s->im, n) >= FUZZ_NEXT_STAGE_MAX)
        return;
    vb_ema_opts o = vb_ema_opts_default();
    o.method = VB_EMA_PEAK;
    o.lsfd = 1;
    vb_ema_result r;
    vb_error err;
    int st = vb_ema_identify(s, &o, &r, &err);
    fuzz_check_status("vb_ema_identify", st);
    if (st) return;
    for (size_t m = 0; m < r.n_modes; m++) {
        fuzz_check_finite("mode.freq_hz", &r.mode[m].freq_hz, 1);
        fuzz_check_finite("mode.zeta", &r.mode[m].zeta, 1);
        fuzz_check_finite("mode.shape_re", r.mode[m].shape_re, s->n_out);
    }
    vb_ema_result_free(&r);
}

static inline int fuzz_frfset(const uint8_t *data, size_t size, const char *suffix)
{
    const char *path = fuzz_temp_file(data, size, suffix);
    vb_frfset_read_opts o = vb_frfset_read_opts_default();
    vb_frfset *s = NULL;
    vb_error err;
    int st = vb_frfset_read(path, &o, &s, NULL, &err);
    fuzz_check_status("vb_frfset_read", st);
    if (st) return 0;
    size_t n = s->n_out * s->n_ref * s->n_freq;
    fuzz_check_finite("frfset.freq_hz", s->freq_hz, s->n_freq);
    fuzz_check_finite("frfset.re", s->re, n);
    fuzz_check_finite("frfset.im", s->im, n);
    fuzz_ema_of(s);
    vb_frfset_free(s);
    return 0;
}

#endif
