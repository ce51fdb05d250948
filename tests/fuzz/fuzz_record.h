/*
 * fuzz_record.h: the body of the four record harnesses (fuzz_record_*.c):
 * vb_record_parse on the bytes as they are (not NUL-terminated, so a read
 * past the end is caught), in the format the harness names, then response
 * spectra at 6 periods of records of up to 20000 samples.
 */
#ifndef VIBRA_FUZZ_RECORD_H
#define VIBRA_FUZZ_RECORD_H

#include "fuzz_common.h"
#include "vibra/io/record_read.h"
#include "vibra/spectra/rspec.h"

static inline int fuzz_record(const uint8_t *data, size_t size, vb_record_format format)
{
    vb_record_opts o = vb_record_opts_default();
    o.format = format;
    vb_record rec;
    vb_error err;
    int s = vb_record_parse((const char *)data, size, "fuzz-input", &o, &rec, &err);
    fuzz_check_status("vb_record_parse", s);
    if (s) return 0;
    fuzz_check_finite("record.dt_s", &rec.dt_s, 1);
    fuzz_check_finite("record.accel_m_s2", rec.accel_m_s2, rec.n);
    if (rec.n <= 20000 && fuzz_max_abs(rec.accel_m_s2, rec.n) < FUZZ_NEXT_STAGE_MAX) {
        static const double periods[] = {0.02, 0.1, 0.3, 1.0, 3.0, 10.0};
        vb_rspec_opts ro = vb_rspec_opts_default();
        ro.n_periods = 6;
        ro.period_s = periods;
        ro.threads = 1;
        vb_rspec rs;
        s = vb_rspec_solve(rec.n, rec.dt_s, rec.accel_m_s2, &ro, &rs, &err);
        fuzz_check_status("vb_rspec_solve", s);
        if (s == 0) {
            fuzz_check_finite("rspec.sd_m", rs.sd_m, rs.n_damping * rs.n_periods);
            fuzz_check_finite("rspec.psa_m_s2", rs.psa_m_s2, rs.n_damping * rs.n_periods);
            vb_rspec_free(&rs);
        }
    }
    vb_record_free(&rec);
    return 0;
}

#endif
