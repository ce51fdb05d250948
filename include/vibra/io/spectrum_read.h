/*
 * vibra/io/spectrum_read.h: reading design spectra and lists of numbers from
 * text files.
 *
 * A design spectrum is a CSV table with a header row; the '#' lines the
 * spectra writers (vibra/write/spectra_write.h) put first are skipped, so a
 * computed spectrum reads back as a design spectrum. The caller frees the
 * arrays these functions allocate.
 */
#ifndef VIBRA_SPECTRUM_READ_H
#define VIBRA_SPECTRUM_READ_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Read a design spectrum CSV with a header row naming the columns period_s
 * and psa_m_s2 (others ignored; '#' lines skipped). With a "damping" column,
 * only rows whose damping equals zeta (to 1e-9) are used; zeta < 0 accepts a
 * file with a single damping only. Rows are sorted by period. The arrays are
 * malloc'ed into *period_s and *psa_m_s2 (the caller frees both).
 * VB_EIO, VB_EPARSE (file and line), VB_EINVAL (no rows for zeta). */
int vb_design_spectrum_read(const char *path, double zeta, double **period_s, double **psa_m_s2,
                            size_t *n, vb_error *err);

/* Numbers from a text file (blank-, comma- or newline-separated; '#' lines
 * skipped) into a malloc'ed array the caller frees. VB_EPARSE names the line. */
int vb_numbers_read(const char *path, double **values, size_t *n, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
