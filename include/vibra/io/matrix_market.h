/*
 * vibra/io/matrix_market.h: square real symmetric matrices from Matrix Market
 * files (the stiffness, mass and damping matrices of a large model).
 *
 * The format (NIST, https://math.nist.gov/MatrixMarket/formats.html) is a
 * banner line `%%MatrixMarket matrix FORMAT FIELD SYMMETRY`, comment lines
 * starting with `%`, a size line, then the entries:
 *   coordinate: size line `rows cols entries`, then `i j value` per entry
 *               (1-based indices; duplicates are summed);
 *   array:      size line `rows cols`, then the values column by column
 *               (a symmetric array gives the lower triangle, column by column).
 * FIELD is real or integer (pattern and complex are refused: K and M need real
 * values). SYMMETRY is symmetric (one triangle given: lower, as the standard
 * says, or upper, but not a mix) or general (accepted only when the matrix is
 * symmetric: |a_ij − a_ji| <= 1e-12 · max|a|, else refused naming the first
 * asymmetric entry in file order); skew-symmetric and hermitian are refused.
 * The matrix must be square, with at most VB_MM_MAX_DIM rows.
 *
 * The result is a symmetric vb_csc (upper triangle stored, explicit zeros
 * kept). Errors name the file, the 1-based line and the field at fault
 * ("banner", "size", "row", "column", "value"): VB_EPARSE for a malformed
 * file, a size line that disagrees with the entries or an index out of range;
 * VB_EUNSUPPORTED for a field or symmetry that cannot give a real symmetric
 * matrix; VB_EMODEL for a non-square or non-symmetric matrix; VB_EIO if the
 * file cannot be read; VB_ENOMEM. The whole file is read into memory and
 * parsed in one pass (memory: the text plus 32 bytes per entry while
 * parsing, then the CSC). On success the caller frees *out with vb_csc_free;
 * on failure *out is NULL.
 *
 * Validated (tests/io/test_matrix_market.c) against dense references written
 * by the test, every error path, and a seeded family of random symmetric
 * matrices written in each format.
 */
#ifndef VIBRA_IO_MATRIX_MARKET_H
#define VIBRA_IO_MATRIX_MARKET_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/base/sparse.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Largest dimension read (rows = columns): 10⁸. */
#define VB_MM_MAX_DIM ((size_t)100000000)

/* What the file said, for callers that report against it. */
typedef struct vb_mm_info {
    long size_line; /* 1-based line of the size line */
    size_t entries; /* entries in the file (the size line's count) */
    int symmetric;  /* 1 if the banner says symmetric, 0 for general */
    int array;      /* 1 for the array format, 0 for coordinate */
} vb_mm_info;

/* Read the file at path ("-": standard input). info may be NULL. */
int vb_matrix_market_read(const char *path, vb_csc **out, vb_mm_info *info, vb_error *err);

/* The same from len bytes of text in memory; source names it in messages. */
int vb_matrix_market_parse(const char *text, size_t len, const char *source, vb_csc **out,
                           vb_mm_info *info, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
