/*
 * fuzz_matrix_market.c: the Matrix Market reader (vb_matrix_market_parse),
 * from memory; on success the CSC's invariants (column pointers ascending,
 * rows ascending within a column and in the upper triangle, finite values)
 * and, for up to 64 rows, y = A x finite for a finite x. Then the same bytes
 * as the K of a `matrices:` model with a unit diagonal M, read and, for up to
 * 12 DOFs, assembled (the dense path with its checks).
 */
#include <stdio.h>
#include <stdlib.h>

#include "fuzz_common.h"
#include "vibra/io/matrix_market.h"
#include "vibra/io/model_io.h"
#include "vibra/model/system.h"

#define MAX_MATVEC 64

static void check_csc(const vb_csc *a)
{
    if (!a->symmetric || a->n_rows != a->n_cols || a->colptr[0] != 0 ||
        (size_t)a->colptr[a->n_cols] != a->nnz) {
        fprintf(stderr, "fuzz: matrix market: bad CSC shape\n");
        abort();
    }
    for (size_t j = 0; j < a->n_cols; j++)
        for (int64_t k = a->colptr[j]; k < a->colptr[j + 1]; k++)
            if (a->rowind[k] < 0 || (size_t)a->rowind[k] > j ||
                (k > a->colptr[j] && a->rowind[k] <= a->rowind[k - 1])) {
                fprintf(stderr, "fuzz: matrix market: rows out of order in column %zu\n", j);
                abort();
            }
    fuzz_check_finite("matrix market values", a->values, a->nnz);
    if (a->n_rows <= MAX_MATVEC && fuzz_max_abs(a->values, a->nnz) < FUZZ_NEXT_STAGE_MAX) {
        double x[MAX_MATVEC], y[MAX_MATVEC];
        for (size_t i = 0; i < a->n_rows; i++)
            x[i] = 0.5 + 0.01 * (double)i;
        vb_csc_matvec(a, x, y);
        fuzz_check_finite("A x", y, a->n_rows);
    }
}

/* The input as K of a model whose M is the identity of the same size. */
static void as_model(const uint8_t *data, size_t size, size_t n)
{
    const char *kpath = fuzz_temp_file(data, size, "-K.mtx");
    char mtext[64 + 32 * 12];
    int len = snprintf(mtext, sizeof mtext,
                       "%%%%MatrixMarket matrix coordinate real symmetric\n"
                       "%zu %zu %zu\n",
                       n, n, n);
    for (size_t i = 0; i < n; i++)
        len += snprintf(mtext + len, sizeof mtext - (size_t)len, "%zu %zu 1.5\n", i + 1, i + 1);
    const char *mpath = fuzz_temp_file((const uint8_t *)mtext, (size_t)len, "-M.mtx");
    char yaml[1200];
    int ylen = snprintf(yaml, sizeof yaml, "matrices: {k: %s, m: %s}\n", kpath, mpath);
    vb_model *model = NULL;
    vb_error err;
    int s = vb_model_parse_yaml(yaml, (size_t)ylen, "fuzz.yaml", &model, &err);
    fuzz_check_status("vb_model_parse_yaml (matrices)", s);
    if (s) return;
    vb_system sys;
    if (vb_model_assemble(model, &sys, &err) == VB_OK) {
        fuzz_check_finite("assembled K", sys.K, sys.n * sys.n);
        vb_system_free(&sys);
    }
    vb_model_free(model);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    vb_csc *a = NULL;
    vb_mm_info info;
    vb_error err;
    int s = vb_matrix_market_parse((const char *)data, size, "fuzz.mtx", &a, &info, &err);
    fuzz_check_status("vb_matrix_market_parse", s);
    if (s) return 0;
    check_csc(a);
    size_t n = a->n_rows;
    vb_csc_free(a);
    if (n <= 12) as_model(data, size, n);
    return 0;
}
