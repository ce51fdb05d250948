/*
 * vibra/io/modes_json_io.h: reading identified modes, the JSON that
 * `vibra ema --format json` and `vibra oma --format json` write
 * (docs/oma.md, "JSON"):
 *
 *   {"method", "band_hz": [lo, hi], "dofs": ["1+Z", ...],
 *    "modes": [{"freq_hz", "zeta", "mpc", "mpd_deg",
 *               "shape": [{"dof", "re", "im"}, ...]}, ...],
 *    "stabilisation": {...}, "auto_mac": [[...]], "fit_error": [...]}
 *
 * dofs and modes are required, and each mode's freq_hz (> 0) and shape;
 * every shape entry names a DOF of the dofs list, each DOF at most once
 * (DOFs a shape leaves out are zero); im defaults to 0. zeta, mpc and
 * mpd_deg are optional (NaN when absent). stabilisation, auto_mac and
 * fit_error are accepted and not read. Any other key, or a document of
 * another shape (such as `vibra modes` JSON), is refused: VB_EMODEL naming
 * the file, line and key. The caller frees the result with
 * vb_id_modes_free.
 */
#ifndef VIBRA_MODES_JSON_IO_H
#define VIBRA_MODES_JSON_IO_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_id_mode {
    double freq_hz;
    double zeta, mpc, mpd_deg;   /* NaN when the file gives none */
    double *shape_re, *shape_im; /* n_dofs each, in the order of dofs */
} vb_id_mode;

typedef struct vb_id_modes {
    char *method;       /* NULL when the file gives none */
    double band_hz[2];  /* NaN when the file gives none */
    size_t n_dofs;
    char **dofs;
    size_t n_modes;
    vb_id_mode *mode;
} vb_id_modes;

/* VB_EIO (unreadable), VB_EPARSE (syntax), VB_EMODEL (not this shape). */
int vb_id_modes_read(const char *path, vb_id_modes *out, vb_error *err);
void vb_id_modes_free(vb_id_modes *m);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
