/*
 * vibra/io/frfset_io.h: reading measured FRF sets (vibra/ident/frfset.h)
 * from files. Formats (docs/ema.md, "FRF-set files"):
 *
 *   CSV       one FRF, as `vibra frf-estimate` writes it (columns freq_hz,
 *             h1_re, h1_im, h1_mag, h1_phase_deg, coherence, or h2_*) or as
 *             `vibra frf --no-refine` writes it (freq_hz, re, im, abs,
 *             phase_deg). `vibra frf`'s refined grid is not uniform and is
 *             refused at the first line off the grid, suggesting
 *             --no-refine. The DOF labels come from opts (response,
 *             reference), else from `vibra frf`'s header comment ("input A,
 *             output B"), else "1"/"1". The kind from the header comment
 *             (receptance, mobility, accelerance; or the unit m/N,
 *             (m/s)/N, (m/s^2)/N).
 *   UFF       dataset 58 / 58b records of function type 4 (FRF), even
 *             abscissa, complex ordinates (types 5 and 6); labels from
 *             record 6 (response node and direction, reference node and
 *             direction), the kind from records 9-10 (numerator
 *             displacement 8 / velocity 11 / acceleration 12 over force 13
 *             or 9). Records of other function types are skipped and
 *             counted (info); none that is an FRF is an error saying what
 *             the file holds.
 *   manifest  YAML: `quantity:` (optional: receptance, mobility,
 *             accelerance) and `frfs: [{file, point, direction, reference,
 *             reference_direction}]`, file paths relative to the manifest;
 *             each file holds one FRF (CSV or UFF); all on the same grid
 *             (else the error names both files and the first line that
 *             differs); the set rectangular (else the error lists the
 *             missing pairs).
 * The format is chosen by the extension: .yaml/.yml manifest, .uff/.unv
 * UFF, anything else CSV.
 *
 * Errors: VB_EPARSE / VB_EINVAL / VB_EMODEL with file, line and key
 * (vb_error_locate), VB_EIO for unreadable files, VB_ENOMEM. The caller
 * frees the set with vb_frfset_free.
 *
 * Validated (tests/io/test_frfset_read.c) on files written by the test and
 * by vibra itself, and on the real UFF samples of ../shared/refdata/pyuff.
 */
#ifndef VIBRA_FRFSET_IO_H
#define VIBRA_FRFSET_IO_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/ident/frfset.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_frfset_read_opts {
    const char *response;  /* single-FRF CSV: response DOF ("12+Z"); NULL: from the file */
    const char *reference; /* single-FRF CSV: reference DOF; NULL: from the file */
    vb_frf_kind kind;      /* VB_FRF_KIND_UNKNOWN: from the file */
} vb_frfset_read_opts;

vb_frfset_read_opts vb_frfset_read_opts_default(void);

/* What a reader passed over (for the caller's notes). */
typedef struct vb_frfset_read_info {
    size_t n_skipped; /* UFF records that are not FRFs */
    int skipped_type; /* function type of the first skipped record */
} vb_frfset_read_info;

/* Read path by its extension (above). info may be NULL. */
int vb_frfset_read(const char *path, const vb_frfset_read_opts *opts, vb_frfset **out,
                   vb_frfset_read_info *info, vb_error *err);
int vb_frfset_read_csv(const char *path, const vb_frfset_read_opts *opts, vb_frfset **out,
                       vb_error *err);
int vb_frfset_read_uff(const char *path, const vb_frfset_read_opts *opts, vb_frfset **out,
                       vb_frfset_read_info *info, vb_error *err);
int vb_frfset_read_manifest(const char *path, const vb_frfset_read_opts *opts, vb_frfset **out,
                            vb_error *err);

/* "12+Z", "tip-RX", "3" (scalar) into d: the point is the text before the
 * last sign that starts a direction; VB_EINVAL for an empty point or a name
 * longer than VB_DOF_NAME_MAX - 1. */
int vb_dof_label_parse(const char *s, vb_dof_label *d, vb_error *err);

/* The kind named by a unit text ("m/N", "(m/s)/N", "(m/s^2)/N", "g/N" ...)
 * or a quantity word; VB_FRF_KIND_UNKNOWN when it names none. */
vb_frf_kind vb_frf_kind_from_text(const char *s);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
