/*
 * matrices_yaml.c: the `matrices:` entry of a model file (matrices_yaml_impl.h):
 * K, M and optionally C read whole from Matrix Market files
 * (vibra/io/matrix_market.h), the DOFs named by a names file, and the checks
 * a mass matrix must pass before any solver sees it.
 *
 * M must be symmetric positive semi-definite with its singular part on empty
 * rows (massless DOFs): a zero diagonal entry is allowed only on a row that is
 * zero throughout (for a positive semi-definite matrix m_ii = 0 forces the
 * row to zero), and on the non-empty rows M must be positive definite,
 * checked by the 2×2 principal minors m_ij² <= m_ii m_jj (a quick necessary
 * test that names the entry) and then by a Cholesky factorisation of those
 * rows: dense (LAPACK dpotrf) when there are at most VB_MATRICES_CHOLESKY_MAX
 * of them, sparse (CHOLMOD, vibra/base/sparse.h) above.
 */
#include "io/matrices_yaml_impl.h"

#include <lapacke.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/util_internal.h"
#include "io/text_lines_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/base/sparse.h"
#include "vibra/io/matrix_market.h"

static const char *const matrices_keys[] = {"k", "m", "c", "dofs", NULL};

typedef struct mat_file {
    char *path; /* resolved */
    vb_csc *a;
    vb_mm_info info;
} mat_file;

/* Path of a file named in the model, relative to the model's folder. */
static char *resolve(const char *model_path, const char *file)
{
    const char *slash = model_path ? strrchr(model_path, '/') : NULL;
    size_t dir = slash && file[0] != '/' ? (size_t)(slash - model_path) + 1 : 0;
    char *p = vb_malloc(dir + strlen(file) + 1);
    if (!p) return NULL;
    memcpy(p, model_path ? model_path : "", dir);
    strcpy(p + dir, file);
    return p;
}

/* The resolved path of the file under node's key (absent: *path stays NULL). */
static int file_of(const vb_yaml *y, struct fy_node *node, const char *name, char **path)
{
    struct fy_node *v = vb_yaml_get(node, name);
    *path = NULL;
    if (!v) return VB_OK;
    char key[VB_ERROR_KEY_MAX], *file = NULL;
    snprintf(key, sizeof key, "matrices.%s", name);
    int s = vb_yaml_string(y, v, key, &file);
    if (s) return s;
    if (!file[0])
        s = vb_yaml_fail(y, v, key, VB_EMODEL, "empty file name");
    else if (!(*path = resolve(y->source, file)))
        s = vb_error_set(y->err, VB_ENOMEM, "out of memory");
    else if (access(*path, F_OK) != 0) /* a wrong name in the model: bad input, not I/O */
        s = vb_yaml_fail(y, v, key, VB_EMODEL, "'%s' does not exist (looked for '%s')", file,
                         *path);
    free(file);
    return s;
}

static int read_matrix(const vb_yaml *y, struct fy_node *node, const char *name, mat_file *f)
{
    int s = file_of(y, node, name, &f->path);
    if (s || !f->path) return s;
    return vb_matrix_market_read(f->path, &f->a, &f->info, y->err);
}

/* Sizes of K, M, C agree (else refused at the size line of the one that differs). */
static int check_sizes(const vb_yaml *y, const mat_file *f)
{
    for (int i = 1; i < 3; i++) {
        if (!f[i].a || f[i].a->n_rows == f[0].a->n_rows) continue;
        vb_error_set(y->err, VB_EMODEL,
                     "'%s' is %zu x %zu but the stiffness matrix '%s' is %zu x %zu", f[i].path,
                     f[i].a->n_rows, f[i].a->n_rows, f[0].path, f[0].a->n_rows, f[0].a->n_rows);
        vb_error_locate(y->err, f[i].path, f[i].info.size_line, 0, "size");
        return VB_EMODEL;
    }
    return VB_OK;
}

/* One name per line (blank lines and lines starting with # skipped), an
 * optional second column translation or rotation. Adds the DOFs with zero
 * mass; their masses come from M afterwards. */
static int read_names(const vb_yaml *y, const char *path, const mat_file *K, vb_model *model)
{
    rec_lines L;
    char *text = NULL;
    int s = rec_lines_open(&L, path, &text, y->err);
    const char *line;
    size_t n, rows = K->a->n_rows;
    while (s == VB_OK && rec_next_line(&L, &line, &n)) {
        const char *p = line, *e = line + n;
        while (p < e && (*p == ' ' || *p == '\t'))
            p++;
        if (p == e || *p == '#') continue;
        const char *q = p;
        while (q < e && *q != ' ' && *q != '\t')
            q++;
        const char *k = q;
        while (k < e && (*k == ' ' || *k == '\t'))
            k++;
        const char *ke = k;
        while (ke < e && *ke != ' ' && *ke != '\t')
            ke++;
        vb_dof_kind kind = VB_DOF_TRANSLATION;
        if (k < e && (size_t)(ke - k) == 8 && strncmp(k, "rotation", 8) == 0)
            kind = VB_DOF_ROTATION;
        else if (k < e && !((size_t)(ke - k) == 11 && strncmp(k, "translation", 11) == 0))
            s = rec_fail(&L, L.line, VB_EMODEL,
                         "'%.*s': the second column gives the DOF's kind, translation or "
                         "rotation",
                         (int)(ke - k), k);
        else if (ke < e && rec_blank(ke, (size_t)(e - ke)) == 0)
            s = rec_fail(&L, L.line, VB_EMODEL, "expected 'name [translation|rotation]'");
        if (s) break;
        if (model->n_dofs == rows) {
            s = rec_fail(&L, L.line, VB_EMODEL,
                         "more DOF names than the %zu rows of '%s' (size line %ld)", rows, K->path,
                         K->info.size_line);
            break;
        }
        char *name = vb_malloc((size_t)(q - p) + 1);
        if (!name) {
            s = vb_error_set(y->err, VB_ENOMEM, "out of memory");
            break;
        }
        memcpy(name, p, (size_t)(q - p));
        name[q - p] = '\0';
        s = vb_model_add_dof(model, name, kind, 0.0, L.line, NULL, y->err);
        free(name);
        if (s) vb_error_locate(y->err, path, L.line, 0, NULL);
    }
    if (s == VB_OK && model->n_dofs != rows)
        s = rec_fail(&L, L.line, VB_EMODEL,
                     "%zu DOF names, but '%s' (size line %ld) has %zu rows: give one name a line",
                     model->n_dofs, K->path, K->info.size_line, rows);
    free(text);
    return s;
}

static int default_names(const vb_yaml *y, size_t n, vb_model *model)
{
    for (size_t i = 0; i < n; i++) {
        char name[32];
        snprintf(name, sizeof name, "dof%zu", i + 1);
        int s = vb_model_add_dof(model, name, VB_DOF_TRANSLATION, 0.0, 0, NULL, y->err);
        if (s) return s;
    }
    return VB_OK;
}

static int mass_fail(const vb_yaml *y, struct fy_node *node, const mat_file *M, const char *fmt,
                     ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* A failure of M, located at the model's `m:` entry and naming M's file. */
static int mass_fail(const vb_yaml *y, struct fy_node *node, const mat_file *M, const char *fmt,
                     ...)
{
    char what[VB_ERROR_MESSAGE_MAX - 64];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return vb_yaml_fail(y, vb_yaml_get(node, "m"), "matrices.m", VB_EMODEL, "mass matrix '%s': %s",
                        M->path, what);
}

/* Cholesky of M on its non-empty rows (rows[0..nr)); 0 if it succeeds, else
 * the 1-based position of the failing pivot; -1 when out of memory. */
static long cholesky_rows(const vb_csc *M, const size_t *rows, size_t nr, const long *pos)
{
    double *A = vb_calloc(nr * nr, sizeof *A);
    if (!A) return -1;
    for (size_t c = 0; c < nr; c++) {
        size_t j = rows[c];
        for (int64_t k = M->colptr[j]; k < M->colptr[j + 1]; k++) {
            long r = pos[M->rowind[k]];
            if (r >= 0) VB_AT(A, nr, (size_t)r, c) = M->values[k]; /* upper: r <= c */
        }
    }
    lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'U', (lapack_int)nr, A, (lapack_int)nr);
    free(A);
    return info > 0 ? (long)info : 0;
}

/* Sparse Cholesky of M on its non-empty rows (pos[i] >= 0: position of row i
 * among them): VB_OK, VB_ENOTPOSDEF (message in *err) or another failure. */
static int sparse_cholesky_rows(const vb_csc *M, size_t nr, const long *pos, vb_error *err)
{
    int64_t *ti = vb_malloc((M->nnz ? M->nnz : 1) * sizeof *ti);
    int64_t *tj = vb_malloc((M->nnz ? M->nnz : 1) * sizeof *tj);
    double *tv = vb_malloc((M->nnz ? M->nnz : 1) * sizeof *tv);
    size_t nt = 0;
    int s = ti && tj && tv ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t j = 0; s == VB_OK && j < M->n_cols; j++)
        for (int64_t k = M->colptr[j]; k < M->colptr[j + 1]; k++) {
            long r = pos[M->rowind[k]], c = pos[j];
            if (r < 0 || c < 0) continue;
            ti[nt] = r, tj[nt] = c, tv[nt++] = M->values[k];
        }
    vb_csc *A = NULL;
    vb_sparse_factor *f = NULL;
    if (s == VB_OK) s = vb_csc_from_triplets(nr, nr, 1, nt, ti, tj, tv, &A, err);
    if (s == VB_OK) s = vb_sparse_factor_create(A, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, &f, err);
    vb_sparse_factor_free(f);
    vb_csc_free(A);
    free(ti);
    free(tj);
    free(tv);
    return s;
}

/* The checks of the file's head comment; sets each DOF's mass to M's diagonal. */
static int check_mass(const vb_yaml *y, struct fy_node *node, const mat_file *Mf, vb_model *model)
{
    const vb_csc *M = Mf->a;
    size_t n = M->n_cols, nr = 0;
    double *diag = vb_util_zeros(n);
    int *offdiag = vb_calloc(n, sizeof *offdiag);
    long *pos = vb_malloc(n * sizeof *pos);
    size_t *rows = vb_malloc(n * sizeof *rows);
    int s = VB_OK;
    if (!diag || !offdiag || !pos || !rows) {
        s = vb_error_set(y->err, VB_ENOMEM, "out of memory");
        goto done;
    }
    for (size_t j = 0; j < n; j++)
        for (int64_t k = M->colptr[j]; k < M->colptr[j + 1]; k++) {
            size_t i = (size_t)M->rowind[k];
            if (i == j)
                diag[j] = M->values[k];
            else if (M->values[k] != 0)
                offdiag[i] = offdiag[j] = 1;
        }
    for (size_t j = 0; j < n && s == VB_OK; j++) {
        const char *name = model->dofs[j].name;
        if (diag[j] < 0)
            s = mass_fail(y, node, Mf,
                          "M(%zu,%zu) = %.17g < 0 (DOF '%s'): a mass is never negative", j + 1,
                          j + 1, diag[j], name);
        else if (diag[j] == 0 && offdiag[j])
            s = mass_fail(y, node, Mf,
                          "M(%zu,%zu) = 0 (DOF '%s') but its row has off-diagonal entries: M is "
                          "indefinite",
                          j + 1, j + 1, name);
        pos[j] = diag[j] > 0 ? (long)nr : -1;
        if (diag[j] > 0) rows[nr++] = j;
    }
    if (s == VB_OK && nr == 0)
        s = mass_fail(y, node, Mf, "its diagonal is zero everywhere: the model has no mass");
    for (size_t j = 0; j < n && s == VB_OK; j++) /* 2×2 minors */
        for (int64_t k = M->colptr[j]; k < M->colptr[j + 1] && s == VB_OK; k++) {
            size_t i = (size_t)M->rowind[k];
            double v = M->values[k];
            if (i != j && v * v > diag[i] * diag[j] * (1 + 1e-12))
                s = mass_fail(y, node, Mf,
                              "M(%zu,%zu)² > M(%zu,%zu) M(%zu,%zu) (DOFs '%s', '%s'): M is "
                              "indefinite",
                              i + 1, j + 1, i + 1, i + 1, j + 1, j + 1, model->dofs[i].name,
                              model->dofs[j].name);
        }
    if (s == VB_OK && nr <= VB_MATRICES_CHOLESKY_MAX) {
        long at = cholesky_rows(M, rows, nr, pos);
        if (at < 0)
            s = vb_error_set(y->err, VB_ENOMEM, "out of memory");
        else if (at > 0)
            s = mass_fail(y, node, Mf,
                          "not positive definite on its rows with mass: the Cholesky "
                          "factorisation fails at DOF '%s' (row %zu)",
                          model->dofs[rows[at - 1]].name, rows[at - 1] + 1);
    }
    if (s == VB_OK && nr > VB_MATRICES_CHOLESKY_MAX) {
        vb_error ferr;
        vb_error_clear(&ferr);
        int fs = sparse_cholesky_rows(M, nr, pos, &ferr);
        if (fs == VB_ENOTPOSDEF)
            s = mass_fail(y, node, Mf, "not positive definite on its rows with mass (%s)",
                          ferr.message);
        else if (fs != VB_OK)
            s = vb_error_set(y->err, fs, "mass matrix '%s': %s", Mf->path, ferr.message);
    }
    for (size_t j = 0; j < n && s == VB_OK; j++)
        model->dofs[j].mass = diag[j];
done:
    free(diag);
    free(offdiag);
    free(pos);
    free(rows);
    return s;
}

static int refuse_with(const vb_yaml *y, struct fy_node *root, struct fy_node *node)
{
    static const char *const other[] = {"masses", "beam"};
    for (size_t i = 0; i < 2; i++)
        if (vb_yaml_get(root, other[i]))
            return vb_yaml_fail(y, vb_yaml_get(root, other[i]), other[i], VB_EMODEL,
                                "a model with matrices: takes its DOFs and masses from them; "
                                "'%s' cannot add DOFs (put point masses into M)",
                                other[i]);
    (void)node;
    return VB_OK;
}

int vb_matrices_yaml_read(const vb_yaml *y, struct fy_node *root, vb_model *model)
{
    struct fy_node *node = vb_yaml_get(root, "matrices");
    if (!node) return VB_OK;
    int s;
    if ((s = vb_yaml_expect_map(y, node, "matrices"))) return s;
    if ((s = vb_yaml_check_keys(y, node, matrices_keys, "matrices"))) return s;
    if ((s = refuse_with(y, root, node))) return s;
    for (size_t i = 0; i < 2; i++)
        if (!vb_yaml_get(node, matrices_keys[i]))
            return vb_yaml_fail(y, node, "matrices", VB_EMODEL, "missing key '%s' (%s matrix file)",
                                matrices_keys[i], i ? "mass" : "stiffness");
    mat_file f[3] = {{0}}; /* K, M, C */
    char *names = NULL;
    s = read_matrix(y, node, "k", &f[0]);
    if (s == VB_OK) s = read_matrix(y, node, "m", &f[1]);
    if (s == VB_OK) s = read_matrix(y, node, "c", &f[2]);
    if (s == VB_OK) s = check_sizes(y, f);
    if (s == VB_OK) s = file_of(y, node, "dofs", &names);
    if (s == VB_OK)
        s = names ? read_names(y, names, &f[0], model) : default_names(y, f[0].a->n_rows, model);
    if (s == VB_OK) s = check_mass(y, node, &f[1], model);
    if (s == VB_OK && !(model->matrices = vb_calloc(1, sizeof *model->matrices)))
        s = vb_error_set(y->err, VB_ENOMEM, "out of memory");
    if (s == VB_OK) {
        model->matrices->K = f[0].a, model->matrices->M = f[1].a, model->matrices->C = f[2].a;
        model->matrices->line = vb_yaml_line(node);
        f[0].a = f[1].a = f[2].a = NULL;
    }
    for (int i = 0; i < 3; i++) {
        vb_csc_free(f[i].a);
        free(f[i].path);
    }
    free(names);
    return s;
}
