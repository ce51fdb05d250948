/*
 * test_matrix_market.c: the Matrix Market reader against dense references
 * written by the test (a seeded family of random symmetric matrices in each
 * of the accepted layouts, read back exactly), and one case per error.
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/vibra.h"

static vb_csc *parse(const char *text, vb_error *err)
{
    vb_csc *a = NULL;
    vb_error_clear(err);
    vb_matrix_market_parse(text, strlen(text), "K.mtx", &a, NULL, err);
    return a;
}

/* The matrix read from text must equal the dense n×n reference D exactly. */
static void expect_dense(const char *text, size_t n, const double *D)
{
    vb_error err;
    vb_csc *a = parse(text, &err);
    cr_assert(a, "%s (line %ld)", err.message, err.line);
    cr_assert_eq(a->n_rows, n);
    cr_assert(a->symmetric);
    double *got = calloc(n * n, sizeof *got);
    vb_csc_to_dense(a, got);
    for (size_t k = 0; k < n * n; k++)
        check_close(got[k], D[k], 0, 0);
    free(got);
    vb_csc_free(a);
}

static const double D3[9] = {4.5, -1.25, 0, -1.25, 3.75, 0.5, 0, 0.5, 2.125};

Test(matrix_market, symmetric_lower_coordinate)
{
    expect_dense("%%MatrixMarket matrix coordinate real symmetric\n"
                 "% a comment\n"
                 "\n"
                 "3 3 5\n"
                 "1 1 4.5\n2 1 -1.25\n2 2 3.75\n3 2 0.5\n3 3 2.125\n",
                 3, D3);
}

Test(matrix_market, symmetric_upper_coordinate_crlf)
{
    expect_dense("%%MatrixMarket matrix coordinate real symmetric\r\n"
                 "3 3 5\r\n"
                 "1 1 4.5\r\n1 2 -1.25\r\n2 2 3.75\r\n2 3 5e-1\r\n3 3 2.125",
                 3, D3);
}

Test(matrix_market, general_symmetric_and_integer)
{
    expect_dense("%%MatrixMarket matrix coordinate real general\n"
                 "3 3 7\n"
                 "1 1 4.5\n2 1 -1.25\n1 2 -1.25\n2 2 3.75\n3 2 0.5\n2 3 0.5\n3 3 2.125\n",
                 3, D3);
    const double I2[4] = {2, -1, -1, 3};
    expect_dense("%%MatrixMarket matrix coordinate integer symmetric\n2 2 3\n1 1 2\n2 1 -1\n"
                 "2 2 3\n",
                 2, I2);
}

Test(matrix_market, duplicates_summed)
{
    const double D[4] = {3, -1, -1, 1.5};
    expect_dense("%%MatrixMarket matrix coordinate real symmetric\n2 2 4\n"
                 "1 1 1\n1 1 2\n2 1 -1\n2 2 1.5\n",
                 2, D);
}

Test(matrix_market, array_formats)
{
    expect_dense("%%MatrixMarket matrix array real symmetric\n3 3\n"
                 "4.5\n-1.25\n0\n3.75\n0.5\n2.125\n",
                 3, D3);
    expect_dense("%%MatrixMarket matrix array real general\n3 3\n"
                 "4.5 -1.25 0\n-1.25 3.75 0.5\n0 0.5 2.125\n",
                 3, D3);
}

Test(matrix_market, info)
{
    vb_csc *a = NULL;
    vb_mm_info info;
    vb_error err;
    const char *t = "%%MatrixMarket matrix coordinate real symmetric\n%c\n2 2 2\n1 1 1\n2 2 2\n";
    cr_assert_eq(vb_matrix_market_parse(t, strlen(t), "M.mtx", &a, &info, &err), 0);
    cr_assert_eq(info.size_line, 3);
    cr_assert_eq(info.entries, 2);
    cr_assert_eq(info.symmetric, 1);
    cr_assert_eq(info.array, 0);
    vb_csc_free(a);
}

/* A seeded family: random symmetric matrices (density ~ 0.2, high-entropy
 * values, subnormals and huge values included) written with %.17g in four
 * layouts, each read back exactly; also through a file. */
static void write_coordinate(FILE *f, size_t n, const double *D, int general, int upper)
{
    size_t nnz = 0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            if (D[j * n + i] != 0 && (general || (upper ? i <= j : i >= j))) nnz++;
    fprintf(f, "%%%%MatrixMarket matrix coordinate real %s\n%zu %zu %zu\n",
            general ? "general" : "symmetric", n, n, nnz);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            if (D[j * n + i] != 0 && (general || (upper ? i <= j : i >= j)))
                fprintf(f, "%zu %zu %.17g\n", i + 1, j + 1, D[j * n + i]);
}

static void write_array_sym(FILE *f, size_t n, const double *D)
{
    fprintf(f, "%%%%MatrixMarket matrix array real symmetric\n%zu %zu\n", n, n);
    for (size_t j = 0; j < n; j++)
        for (size_t i = j; i < n; i++)
            fprintf(f, "%.17g\n", D[j * n + i]);
}

Test(matrix_market, random_family)
{
    unsigned long long seed = 0x9e3779b97f4a7c15ULL;
    for (int trial = 0; trial < 20; trial++) {
        size_t n = 1 + (size_t)(test_rand(&seed) * 40);
        double *D = calloc(n * n, sizeof *D);
        for (size_t j = 0; j < n; j++)
            for (size_t i = j; i < n; i++) {
                double u = test_rand(&seed);
                if (i != j && u > 0.2) continue;
                double v = (test_rand(&seed) - 0.5) * pow(10, 8 * test_rand(&seed) - 4);
                if (trial == 3 && i == j) v = 4.9406564584124654e-324 * (double)(i + 1);
                if (trial == 4 && i == j) v = 1.7e308 / (double)(i + 1);
                D[j * n + i] = D[i * n + j] = v;
            }
        for (int layout = 0; layout < 4; layout++) {
            char *buf = NULL;
            size_t len = 0;
            FILE *f = open_memstream(&buf, &len);
            if (layout == 3)
                write_array_sym(f, n, D);
            else
                write_coordinate(f, n, D, layout == 2, layout == 1);
            fclose(f);
            expect_dense(buf, n, D);
            if (trial == 0) { /* the file path too */
                char *path = write_temp(buf, ".mtx");
                vb_csc *a = NULL;
                vb_error err;
                cr_assert_eq(vb_matrix_market_read(path, &a, NULL, &err), 0, "%s", err.message);
                cr_assert_eq(a->n_rows, n);
                vb_csc_free(a);
                remove(path);
                free(path);
            }
            free(buf);
        }
        free(D);
    }
}

/* Each bad file: its status, line and field. */
typedef struct bad_case {
    const char *text;
    int status;
    long line;
    const char *field;
    const char *says; /* a piece of the message */
} bad_case;

static const bad_case bad[] = {
    {"", VB_EPARSE, 1, "banner", "empty"},
    {"3 3 1\n1 1 1\n", VB_EPARSE, 1, "banner", "%%MatrixMarket"},
    {"%%MatrixMarket matrix coordinate pattern symmetric\n2 2 1\n1 1\n", VB_EUNSUPPORTED, 1,
     "banner", "pattern"},
    {"%%MatrixMarket matrix coordinate complex symmetric\n2 2 1\n1 1 1 0\n", VB_EUNSUPPORTED, 1,
     "banner", "complex"},
    {"%%MatrixMarket matrix coordinate real skew-symmetric\n2 2 1\n2 1 1\n", VB_EUNSUPPORTED, 1,
     "banner", "skew"},
    {"%%MatrixMarket matrix coordinate real\n2 2 1\n1 1 1\n", VB_EPARSE, 1, "banner", "expected"},
    {"%%MatrixMarket matrix sparse real general\n2 2 1\n1 1 1\n", VB_EPARSE, 1, "banner", "sparse"},
    {"%%MatrixMarket vector coordinate real general\n2 2 1\n1 1 1\n", VB_EUNSUPPORTED, 1, "banner",
     "vector"},
    {"%%MatrixMarket matrix coordinate real general\n", VB_EPARSE, 1, "size", "no size line"},
    {"%%MatrixMarket matrix coordinate real general\n2 3 1\n1 1 1\n", VB_EMODEL, 2, "size",
     "square"},
    {"%%MatrixMarket matrix coordinate real general\n2 2\n1 1 1\n", VB_EPARSE, 2, "size",
     "rows columns entries"},
    {"%%MatrixMarket matrix coordinate real general\n0 0 0\n", VB_EPARSE, 2, "size", "rows"},
    {"%%MatrixMarket matrix coordinate real general\n2 2 1000000\n1 1 1\n", VB_EPARSE, 2, "size",
     "promises"},
    {"%%MatrixMarket matrix coordinate real symmetric\n%\n2 2 3\n1 1 1\n2 2 1\n", VB_EPARSE, 3,
     "size", "holds 2"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 1 1\n2 2 1\n", VB_EPARSE, 4, "size",
     "more entries"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1\n3 1 1\n", VB_EPARSE, 4, "row",
     "outside 1..2"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1\n1 0 1\n", VB_EPARSE, 4,
     "column", "outside 1..2"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n-1 1 1\n", VB_EPARSE, 3, "row",
     "whole number"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 1.5 1\n", VB_EPARSE, 3, "column",
     "whole number"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 1 1x\n", VB_EPARSE, 3, "value",
     "1x"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 1 nan\n", VB_EPARSE, 3, "value",
     "finite"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 1 1e400\n", VB_EPARSE, 3, "value",
     "finite"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 1\n", VB_EPARSE, 3, "value",
     "finite"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 1 1 2\n", VB_EPARSE, 3, "value",
     "after the value"},
    {"%%MatrixMarket matrix coordinate real symmetric\n3 3 2\n2 1 1\n1 3 1\n", VB_EPARSE, 4, "row",
     "one triangle"},
    {"%%MatrixMarket matrix coordinate real general\n2 2 3\n1 1 1\n2 1 0.5\n1 2 0.5000001\n",
     VB_EMODEL, 4, "value", "not symmetric"},
    {"%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1\n2 1 0.5\n", VB_EMODEL, 4,
     "value", "(2, 1) = 0.5"},
    {"%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 1e308\n2 2 1\n1 1 1e308\n",
     VB_EPARSE, 5, "value", "sum beyond"},
    {"%%MatrixMarket matrix array real symmetric\n2 2\n1\n2\n3\n4\n", VB_EPARSE, 6, "value",
     "more values"},
    {"%%MatrixMarket matrix array real general\n2 2\n1 2\n3\n", VB_EPARSE, 2, "size", "holds 3"},
};

Test(matrix_market, bad_input)
{
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        vb_error err;
        vb_csc *a = parse(bad[k].text, &err);
        cr_assert_null(a, "case %zu accepted", k);
        cr_assert_eq(err.status, bad[k].status, "case %zu: status %d (%s)", k, err.status,
                     err.message);
        cr_assert_eq(err.line, bad[k].line, "case %zu: line %ld (%s)", k, err.line, err.message);
        cr_assert_str_eq(err.key, bad[k].field, "case %zu: field '%s' (%s)", k, err.key,
                         err.message);
        cr_assert(strstr(err.message, bad[k].says), "case %zu: '%s' lacks '%s'", k, err.message,
                  bad[k].says);
        cr_assert_str_eq(err.file, "K.mtx");
    }
}

Test(matrix_market, missing_file)
{
    vb_csc *a = (vb_csc *)1;
    vb_error err;
    cr_assert_eq(vb_matrix_market_read("/nonexistent/K.mtx", &a, NULL, &err), VB_EIO);
    cr_assert_null(a);
    cr_assert(strstr(err.message, "K.mtx") || strstr(err.file, "K.mtx"), "%s", err.message);
}

/* Every allocation made to fail in turn: a clean VB_ENOMEM (or another error),
 * never a crash or a leak (the sanitizer build checks the leaks). */
Test(matrix_market, allocation_failures_fail_cleanly)
{
    const char *t = "%%MatrixMarket matrix coordinate real general\n3 3 7\n1 1 4.5\n2 1 -1.25\n"
                    "1 2 -1.25\n2 2 3.75\n3 2 0.5\n2 3 0.5\n3 3 2.125\n";
    int ok = 0;
    for (long n = 1; n < 200 && !ok; n++) {
        vb_alloc_fail_at(n, 0);
        vb_csc *a = NULL;
        vb_error err;
        int s = vb_matrix_market_parse(t, strlen(t), "K.mtx", &a, NULL, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(s, VB_OK);
            ok = 1;
        } else {
            cr_assert_eq(s, VB_ENOMEM, "allocation %ld: status %d (%s)", n, s, err.message);
            cr_assert_null(a);
        }
        vb_csc_free(a);
    }
    cr_assert(ok, "never succeeded");
}

/* The same for a matrices: model read through the model reader. */
Test(matrix_market, matrices_model_allocation_failures)
{
    const char *model = src_path("examples/matrices/model.yaml");
    int ok = 0;
    for (long n = 1; n < 5000 && !ok; n++) {
        vb_alloc_fail_at(n, 0);
        vb_model *m = NULL;
        vb_error err;
        int s = vb_model_read_yaml(model, &m, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(s, VB_OK, "%s", err.message);
            cr_assert_eq(m->n_dofs, 6);
            cr_assert(m->matrices && m->matrices->K && m->matrices->M && !m->matrices->C);
            check_close(m->dofs[5].mass, 41.7, 0, 0);
            cr_assert_str_eq(m->dofs[5].name, "tip");
            ok = 1;
        } else {
            cr_assert_neq(s, VB_OK, "allocation %ld failed but the reader succeeded", n);
            cr_assert_null(m);
        }
        vb_model_free(m);
    }
    cr_assert(ok, "never succeeded");
}

/* Dense assembly stamps the whole matrices and the model's own elements:
 * K = K.mtx + 1.0e4 e_tip e_tipᵀ, M = M.mtx, exactly. */
Test(matrix_market, dense_assembly_of_matrices_and_elements)
{
    char source[1024];
    snprintf(source, sizeof source, "%s", src_path("examples/matrices/extra.yaml"));
    const char *text = "matrices: {k: K.mtx, m: M.mtx, dofs: names.txt}\n"
                       "springs: [{between: [tip, ground], k: 1.0e4}]\n";
    vb_model *m = NULL;
    vb_error err;
    cr_assert_eq(vb_model_parse_yaml(text, strlen(text), source, &m, &err), 0, "%s", err.message);
    vb_csc *K = NULL, *M = NULL;
    cr_assert_eq(vb_matrix_market_read(src_path("examples/matrices/K.mtx"), &K, NULL, &err), 0);
    cr_assert_eq(vb_matrix_market_read(src_path("examples/matrices/M.mtx"), &M, NULL, &err), 0);
    double Kd[36], Md[36];
    vb_csc_to_dense(K, Kd);
    vb_csc_to_dense(M, Md);
    Kd[5 * 6 + 5] += 1.0e4;
    vb_system sys;
    cr_assert_eq(vb_model_assemble(m, &sys, &err), 0, "%s", err.message);
    cr_assert_eq(sys.n, 6);
    for (size_t k = 0; k < 36; k++) {
        check_close(sys.K[k], Kd[k], 0, 0);
        check_close(sys.M[k], Md[k], 0, 0);
    }
    vb_system_free(&sys);
    vb_csc_free(K);
    vb_csc_free(M);
    vb_model_free(m);
}
