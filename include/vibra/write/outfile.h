/*
 * vibra/write/outfile.h: output files that appear whole or not at all.
 *
 * vb_outfile_open creates a temporary file beside path; everything is written
 * there, and vb_outfile_commit flushes, closes and renames it over path. On
 * any failure, or after vb_outfile_abort, the temporary file is removed and
 * path is untouched, so no reader ever sees a half-written result. The path
 * "-" means standard output (written directly; commit only flushes); a path
 * naming a device or pipe (/dev/null, a FIFO) is also written directly.
 */
#ifndef VIBRA_OUTFILE_H
#define VIBRA_OUTFILE_H

#include <stdio.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_outfile {
    FILE *f;        /* write here */
    char *path;     /* final name */
    char *tmp_path; /* temporary name, NULL for stdout */
} vb_outfile;

/* VB_EIO naming path when the temporary file cannot be created. */
int vb_outfile_open(vb_outfile *o, const char *path, vb_error *err);
/* VB_EIO naming path if writing, closing or renaming failed (then nothing is left). */
int vb_outfile_commit(vb_outfile *o, vb_error *err);
void vb_outfile_abort(vb_outfile *o);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
