/*
 * signal_write_impl.h: column names of the signal writers (signal_write.c;
 * not installed).
 */
#ifndef VIBRA_SIGNAL_WRITE_IMPL_H
#define VIBRA_SIGNAL_WRITE_IMPL_H

#include <stddef.h>

#include "vibra/signal/spectrum.h"

/* "m/s^2" with power 1 -> "m_s2", power 2 -> "m2_s4"; "" -> "u" (no unit). */
char *vb_unit_token(const char *unit, int power, char *buf, size_t n);
/* Column name of a spectrum's values: "amplitude_peak_m_s2", "psd_m2_s4_per_hz". */
char *vb_spectrum_column(const vb_spectrum *s, const char *unit, char *buf, size_t n);

#endif
