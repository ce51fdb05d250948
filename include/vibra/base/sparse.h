/*
 * vibra/base/sparse.h: compressed sparse column (CSC) matrices and their direct
 * factorisations, for models too large for dense n×n storage.
 *
 * A vb_csc holds an n_rows×n_cols matrix in CSC form with 64-bit indices
 * (SuiteSparse_long, so CHOLMOD's and UMFPACK's "l" interfaces take it without
 * copying): the row indices of column j are rowind[colptr[j] .. colptr[j+1]-1],
 * sorted ascending and without duplicates, with their values in values[].
 * A symmetric matrix is stored by its upper triangle only (symmetric = 1:
 * entries with row <= column), as CHOLMOD's stype = 1; every function here
 * reads such a matrix as the full symmetric one. Memory is O(nnz + n).
 * The caller owns every vb_csc it is given and frees it with vb_csc_free.
 *
 * vb_sparse_factor is an opaque factorisation of A + beta·B (A, B symmetric
 * CSC of the same size; B may be NULL): Cholesky (supernodal, for positive
 * definite matrices) or LDLᵀ (for indefinite ones, e.g. K − σM with a shift σ
 * inside the spectrum), made by CHOLMOD; the symbolic analysis (fill-reducing
 * ordering) is kept, so a refactorisation with other numbers on the same
 * pattern costs only the numeric phase. The caller frees it with
 * vb_sparse_factor_free.
 */
#ifndef VIBRA_BASE_SPARSE_H
#define VIBRA_BASE_SPARSE_H

#include <stddef.h>
#include <stdint.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_csc {
    size_t n_rows, n_cols;
    size_t nnz;      /* stored entries (the upper triangle's when symmetric) */
    int symmetric;   /* 1: only entries with row <= column are stored */
    int64_t *colptr; /* n_cols + 1 entries, colptr[0] = 0, colptr[n_cols] = nnz */
    int64_t *rowind; /* nnz row indices, ascending within a column */
    double *values;  /* nnz values */
} vb_csc;

/* A CSC matrix from nt triplets (row[k], col[k], val[k]); duplicates are summed.
 * With symmetric = 1 each triplet may name either triangle: (i, j) and (j, i)
 * both land on the stored upper entry (min, max), so give each off-diagonal
 * pair once. Indices must lie in range (VB_EINVAL naming the triplet);
 * values must be finite. Explicit zeros after summing are kept (the pattern is
 * the union of the triplets'). *out is allocated; free with vb_csc_free. */
int vb_csc_from_triplets(size_t n_rows, size_t n_cols, int symmetric, size_t nt,
                         const int64_t *row, const int64_t *col, const double *val,
                         vb_csc **out, vb_error *err);

/* A deep copy of a (VB_ENOMEM). */
int vb_csc_copy(const vb_csc *a, vb_csc **out, vb_error *err);

void vb_csc_free(vb_csc *a);

/* y = A x (n_rows entries) for x of n_cols entries, a symmetric A read in full.
 * y and x must not overlap. Allocates nothing. */
void vb_csc_matvec(const vb_csc *a, const double *x, double *y);

/* Entry (i, j), 0 when not stored (binary search in column j; O(log nnz_j)). */
double vb_csc_get(const vb_csc *a, size_t i, size_t j);

/* Bytes the matrix occupies: index and value arrays plus the struct. */
size_t vb_csc_bytes(const vb_csc *a);

/* Dense column-major n_rows×n_cols copy into caller memory D (the full
 * symmetric matrix when a is symmetric). */
void vb_csc_to_dense(const vb_csc *a, double *D);

typedef enum vb_sparse_factor_kind {
    VB_SPARSE_FACTOR_CHOLESKY, /* LLᵀ: fails with VB_ENOTPOSDEF if not positive definite */
    VB_SPARSE_FACTOR_LDL       /* LDLᵀ without pivoting: indefinite allowed; VB_ESINGULAR on a zero pivot */
} vb_sparse_factor_kind;

typedef struct vb_sparse_factor vb_sparse_factor;

/* Factor A + beta·B (B may be NULL: A alone). A and B symmetric, square, same
 * size. Fails with VB_EINVAL for mismatched or unsymmetric input, VB_ENOMEM,
 * VB_ENOTPOSDEF (Cholesky, naming the column where it failed) or VB_ESINGULAR. */
int vb_sparse_factor_create(const vb_csc *a, double beta, const vb_csc *b,
                            vb_sparse_factor_kind kind, vb_sparse_factor **out, vb_error *err);

/* New numbers A + beta·B on the pattern of the first factorisation (the
 * symbolic analysis is reused). Same failures as vb_sparse_factor_create. */
int vb_sparse_factor_refactor(vb_sparse_factor *f, const vb_csc *a, double beta,
                              const vb_csc *b, vb_error *err);

/* X = (A + beta B)⁻¹ Bm for nrhs right-hand sides, column-major n×nrhs;
 * rhs and x may be the same array. */
int vb_sparse_factor_solve(vb_sparse_factor *f, size_t nrhs, const double *rhs, double *x,
                           vb_error *err);

/* Number of negative pivots of an LDLᵀ factorisation (the Sturm count: for
 * K − σM with M positive definite, the number of eigenvalues below σ); for a
 * Cholesky factorisation 0. */
size_t vb_sparse_factor_negative_pivots(const vb_sparse_factor *f);

/* Bytes held by the factor (CHOLMOD's L plus workspace). */
size_t vb_sparse_factor_bytes(const vb_sparse_factor *f);

size_t vb_sparse_factor_n(const vb_sparse_factor *f);

void vb_sparse_factor_free(vb_sparse_factor *f);

/* Bytes of memory the machine has available now (/proc/meminfo MemAvailable,
 * else sysconf(_SC_AVPHYS_PAGES) · page size), capped by the environment
 * variable VIBRA_MEMORY_LIMIT_BYTES when it is set to a smaller number;
 * SIZE_MAX if unknown. vb_sparse_factor_create refuses (VB_ENOMEM, with its
 * estimate) a factor whose symbolic size estimate exceeds it. */
size_t vb_memory_available_bytes(void);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
