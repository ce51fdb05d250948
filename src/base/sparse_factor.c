/*
 * sparse_factor.c: direct factorisations of sparse symmetric matrices
 * A + beta·B (vibra/base/sparse.h) over CHOLMOD's long-index interface.
 *
 * The vb_csc arrays are handed to CHOLMOD as a cholmod_sparse without copying
 * (stype = 1: upper triangle, CHOLMOD_LONG, sorted, packed); A + beta·B is
 * formed by cholmod_l_add. cholmod_l_analyze runs once (fill-reducing
 * ordering, AMD/METIS as CHOLMOD chooses) and its symbolic factor is kept, so
 * vb_sparse_factor_refactor costs only cholmod_l_factorize.
 *   Cholesky: supernodal LLᵀ; CHOLMOD_NOT_POSDEF becomes VB_ENOTPOSDEF naming
 *             the column (L->minor, 1-based) where the pivot was not positive.
 *   LDLᵀ:     simplicial LDLᵀ (Common->supernodal = CHOLMOD_SIMPLICIAL,
 *             final_ll = 0), no pivoting beyond the fill-reducing permutation;
 *             a zero pivot is VB_ESINGULAR. The number of negative entries of D
 *             is the inertia's negative count (Sylvester's law of inertia), so
 *             for K − σM with M positive semi-definite it is the number of
 *             eigenvalues below σ (the Sturm count).
 * Between the symbolic and numeric phases the factor's size is estimated from
 * the analysis (supernodal: xsize values + ssize indices; simplicial: Lnz
 * values and indices) and a factorisation that would not fit in the machine's
 * available memory (vb_memory_available_bytes) is refused with VB_ENOMEM and
 * the estimate, instead of swapping.
 * After the first factorisation CHOLMOD's workspace is freed and the heap
 * trimmed (release_transients), so the resident memory is the factor's: on
 * the 100 172-DOF lattice the analysis left 20 MB beside the 48 MB factor.
 * Each factor has its own cholmod_common, so factors may be used from
 * different threads. CHOLMOD never prints (print = 0, no error handler,
 * SuiteSparse_config.printf_func NULL, set once). CHOLMOD's own allocations
 * stay on the C library's malloc, not vb_malloc: routing them through
 * vb_malloc made the fault-injection test find a crash inside CHOLMOD 3.0
 * (cholmod_l_solve2 dereferences a workspace whose allocation failed), which
 * a test cannot be allowed to provoke; our allocations still go through
 * vb_malloc, and a factor too large for memory is refused by the estimate.
 * Validated in tests/base/test_sparse_factor.c against dense LAPACK solves
 * and the dense symmetric eigensolver (Sturm counts).
 */
#include "vibra/base/sparse.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cholmod.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#ifdef _OPENMP
#include <omp.h>
#endif

#include "hugepage_internal.h"
#include "vibra/base/alloc.h"

struct vb_sparse_factor {
    cholmod_common c;
    cholmod_factor *L;
    cholmod_dense *X, *Y, *E; /* cholmod_l_solve2 workspaces, kept between solves */
    size_t n;
    vb_sparse_factor_kind kind;
    size_t negative;
};

static pthread_once_t quiet_once = PTHREAD_ONCE_INIT;

static void set_quiet(void)
{
    SuiteSparse_config.printf_func = NULL;
}

/* Bytes from /proc/meminfo's MemAvailable, 0 if unknown. */
static size_t meminfo_available(void)
{
    FILE *fp = fopen("/proc/meminfo", "r");
    if (!fp) return 0;
    char line[256];
    size_t bytes = 0;
    while (fgets(line, sizeof line, fp)) {
        if (strncmp(line, "MemAvailable:", 13) != 0) continue;
        char *end = NULL;
        errno = 0;
        unsigned long long kb = strtoull(line + 13, &end, 10);
        if (errno == 0 && end != line + 13) bytes = (size_t)kb * 1024u;
        break;
    }
    fclose(fp);
    return bytes;
}

size_t vb_memory_available_bytes(void)
{
    size_t bytes = meminfo_available();
    if (bytes == 0) {
        long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
        if (pages > 0 && page > 0) bytes = (size_t)pages * (size_t)page;
    }
    const char *cap = getenv("VIBRA_MEMORY_LIMIT_BYTES");
    if (cap && *cap) {
        char *end = NULL;
        errno = 0;
        unsigned long long v = strtoull(cap, &end, 10);
        while (end && isspace((unsigned char)*end))
            end++;
        if (errno == 0 && end && *end == '\0' && (bytes == 0 || v < bytes)) bytes = (size_t)v;
    }
    return bytes ? bytes : SIZE_MAX;
}

/* A cholmod_sparse view of a (no copy). */
static cholmod_sparse view(const vb_csc *a)
{
    cholmod_sparse s;
    memset(&s, 0, sizeof s);
    s.nrow = a->n_rows;
    s.ncol = a->n_cols;
    s.nzmax = a->nnz;
    s.p = a->colptr;
    s.i = a->rowind;
    s.x = a->values;
    s.stype = 1;
    s.itype = CHOLMOD_LONG;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
}

static int check_input(const vb_csc *a, double beta, const vb_csc *b, vb_error *err)
{
    if (!a) return vb_error_set(err, VB_EINVAL, "sparse factor: no matrix given");
    if (a->n_rows != a->n_cols)
        return vb_error_set(err, VB_EINVAL, "sparse factor: matrix is %zu x %zu, not square",
                            a->n_rows, a->n_cols);
    if (!a->symmetric)
        return vb_error_set(err, VB_EINVAL,
                            "sparse factor: matrix is not stored as symmetric (upper triangle)");
    if (a->n_rows == 0) return vb_error_set(err, VB_EINVAL, "sparse factor: empty matrix");
    if (!isfinite(beta)) return vb_error_set(err, VB_EINVAL, "sparse factor: beta not finite");
    if (b) {
        if (b->n_rows != a->n_rows || b->n_cols != a->n_cols)
            return vb_error_set(err, VB_EINVAL, "sparse factor: B is %zu x %zu but A is %zu x %zu",
                                b->n_rows, b->n_cols, a->n_rows, a->n_cols);
        if (!b->symmetric)
            return vb_error_set(err, VB_EINVAL,
                                "sparse factor: B is not stored as symmetric (upper triangle)");
    }
    return VB_OK;
}

static int cholmod_fail(const cholmod_common *c, const char *what, vb_error *err)
{
    if (c->status == CHOLMOD_OUT_OF_MEMORY || c->status == CHOLMOD_TOO_LARGE)
        return vb_error_set(err, VB_ENOMEM, "sparse factor: out of memory in %s", what);
    return vb_error_set(err, VB_EINVAL, "sparse factor: CHOLMOD %s failed (status %d)", what,
                        c->status);
}

/* A + beta B as a CHOLMOD matrix: *sum is a view of A when B is NULL or beta
 * is 0, else *owned holds the sum (free with cholmod_l_free_sparse). */
static int form_sum(vb_sparse_factor *f, const vb_csc *a, double beta, const vb_csc *b,
                    cholmod_sparse *av, cholmod_sparse **sum, cholmod_sparse **owned, vb_error *err)
{
    *av = view(a);
    *owned = NULL;
    *sum = av;
    if (!b || beta == 0.0) return VB_OK;
    cholmod_sparse bv = view(b);
    double one[2] = {1.0, 0.0}, bb[2] = {beta, 0.0};
    *owned = cholmod_l_add(av, &bv, one, bb, 1, 1, &f->c);
    if (!*owned) return cholmod_fail(&f->c, "A + beta B", err);
    *sum = *owned;
    return VB_OK;
}

static size_t count_negative(const cholmod_factor *L)
{
    if (L->is_ll || L->is_super) return 0;
    const SuiteSparse_long *p = L->p;
    const double *x = L->x;
    size_t neg = 0;
    for (size_t j = 0; j < L->n; j++)
        if (x[p[j]] < 0.0) neg++;
    return neg;
}

/* Estimated bytes of the numeric factor from the symbolic analysis. */
static double estimate_bytes(const vb_sparse_factor *f)
{
    const cholmod_factor *L = f->L;
    double n = (double)L->n;
    if (L->is_super) return 8.0 * ((double)L->xsize + (double)L->ssize) + 48.0 * n;
    return 16.0 * f->c.lnz + 56.0 * n;
}

/* Allocate a supernodal symbolic factor's values (what cholmod_l_factorize
 * does first, by the same call) and advise them onto huge pages. */
static int allocate_super(vb_sparse_factor *f, vb_error *err)
{
    cholmod_factor *L = f->L;
    if (!L->is_super || L->xtype != CHOLMOD_PATTERN) return VB_OK;
    if (!cholmod_l_change_factor(CHOLMOD_REAL, 1, 1, 1, 1, L, &f->c) || L->xtype != CHOLMOD_REAL) {
        if (f->c.status >= CHOLMOD_OK) f->c.status = CHOLMOD_OUT_OF_MEMORY;
        return cholmod_fail(&f->c, "factor allocation", err);
    }
    vb_hugepage_advise(L->x, L->xsize * sizeof(double));
    return VB_OK;
}

static int numeric(vb_sparse_factor *f, cholmod_sparse *s, vb_error *err)
{
    int st = allocate_super(f, err);
    if (st) return st;
#ifdef _OPENMP
    int dynamic = omp_get_dynamic();
    omp_set_dynamic(1);
#endif
    int ok = cholmod_l_factorize(s, f->L, &f->c);
#ifdef _OPENMP
    omp_set_dynamic(dynamic);
#endif
    if (!ok || f->c.status < CHOLMOD_OK || f->L->xtype == CHOLMOD_PATTERN) {
        if (f->c.status >= CHOLMOD_OK) f->c.status = CHOLMOD_OUT_OF_MEMORY;
        return cholmod_fail(&f->c, "factorisation", err);
    }
    if (f->c.status == CHOLMOD_NOT_POSDEF || f->L->minor < f->n) {
        size_t col = f->L->minor + 1;
        if (f->kind == VB_SPARSE_FACTOR_CHOLESKY)
            return vb_error_set(err, VB_ENOTPOSDEF,
                                "sparse Cholesky: matrix is not positive definite (pivot %zu of "
                                "%zu, in the fill-reducing order, is not positive)",
                                col, f->n);
        return vb_error_set(err, VB_ESINGULAR,
                            "sparse LDL': zero pivot at %zu of %zu (matrix singular)", col, f->n);
    }
    f->negative = count_negative(f->L);
    return VB_OK;
}

/* After a factorisation: free CHOLMOD's workspace (Flag, Head, Iwork, Xwork;
 * cholmod_l_factorize makes it again when it needs it) and hand the heap
 * memory that the analysis and the sum A + beta·B left free back to the
 * system (glibc malloc_trim), so that what stays resident is the factor. */
static void release_transients(vb_sparse_factor *f)
{
    cholmod_l_free_work(&f->c);
#ifdef __GLIBC__
    malloc_trim(0);
#endif
}

int vb_sparse_factor_create(const vb_csc *a, double beta, const vb_csc *b,
                            vb_sparse_factor_kind kind, vb_sparse_factor **out, vb_error *err)
{
    *out = NULL;
    int st = check_input(a, beta, b, err);
    if (st) return st;
    pthread_once(&quiet_once, set_quiet);
    vb_sparse_factor *f = vb_calloc(1, sizeof *f);
    if (!f) return vb_error_set(err, VB_ENOMEM, "sparse factor: out of memory");
    cholmod_l_start(&f->c);
    f->c.print = 0;
    f->c.error_handler = NULL;
    f->c.final_ll = 0;
    f->c.supernodal = kind == VB_SPARSE_FACTOR_LDL ? CHOLMOD_SIMPLICIAL : CHOLMOD_SUPERNODAL;
    f->n = a->n_rows;
    f->kind = kind;
    cholmod_sparse av, *s = NULL, *owned = NULL;
    st = form_sum(f, a, beta, b, &av, &s, &owned, err);
    if (st) goto fail;
    f->L = cholmod_l_analyze(s, &f->c);
    if (!f->L) {
        st = cholmod_fail(&f->c, "analysis", err);
        goto fail;
    }
    double need = estimate_bytes(f), avail = (double)vb_memory_available_bytes();
    if (need > avail) {
        st = vb_error_set(err, VB_ENOMEM,
                          "sparse factor of %zu unknowns needs about %.3g GB but only %.3g GB of "
                          "memory is available",
                          f->n, need / 1e9, avail / 1e9);
        goto fail;
    }
    st = numeric(f, s, err);
    if (st) goto fail;
    cholmod_l_free_sparse(&owned, &f->c);
    release_transients(f);
    *out = f;
    return VB_OK;
fail:
    cholmod_l_free_sparse(&owned, &f->c);
    vb_sparse_factor_free(f);
    return st;
}

int vb_sparse_factor_refactor(vb_sparse_factor *f, const vb_csc *a, double beta, const vb_csc *b,
                              vb_error *err)
{
    int st = check_input(a, beta, b, err);
    if (st) return st;
    if (a->n_rows != f->n)
        return vb_error_set(err, VB_EINVAL, "sparse refactor: matrix is %zu x %zu, factor is %zu",
                            a->n_rows, a->n_cols, f->n);
    cholmod_sparse av, *s = NULL, *owned = NULL;
    st = form_sum(f, a, beta, b, &av, &s, &owned, err);
    if (!st) st = numeric(f, s, err);
    cholmod_l_free_sparse(&owned, &f->c);
    return st;
}

int vb_sparse_factor_solve(vb_sparse_factor *f, size_t nrhs, const double *rhs, double *x,
                           vb_error *err)
{
    if (nrhs == 0) return VB_OK;
    cholmod_dense bv;
    memset(&bv, 0, sizeof bv);
    bv.nrow = f->n;
    bv.ncol = nrhs;
    bv.nzmax = f->n * nrhs;
    bv.d = f->n;
    bv.x = (void *)rhs;
    bv.xtype = CHOLMOD_REAL;
    bv.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_l_solve2(CHOLMOD_A, f->L, &bv, NULL, &f->X, NULL, &f->Y, &f->E, &f->c))
        return cholmod_fail(&f->c, "solve", err);
    memmove(x, f->X->x, f->n * nrhs * sizeof *x);
    return VB_OK;
}

size_t vb_sparse_factor_negative_pivots(const vb_sparse_factor *f)
{
    return f->negative;
}

size_t vb_sparse_factor_bytes(const vb_sparse_factor *f)
{
    const cholmod_factor *L = f->L;
    size_t n = L->n, bytes = sizeof *f + sizeof *L;
    bytes += n * (sizeof(SuiteSparse_long) * 2); /* Perm, ColCount */
    if (L->is_super)
        bytes += L->xsize * sizeof(double) + L->ssize * sizeof(SuiteSparse_long) +
                 (L->nsuper + 1) * 3 * sizeof(SuiteSparse_long);
    else
        bytes += L->nzmax * (sizeof(double) + sizeof(SuiteSparse_long)) +
                 n * 4 * sizeof(SuiteSparse_long);
    const cholmod_dense *w[3] = {f->X, f->Y, f->E};
    for (int k = 0; k < 3; k++)
        if (w[k]) bytes += w[k]->nzmax * sizeof(double);
    return bytes;
}

size_t vb_sparse_factor_n(const vb_sparse_factor *f)
{
    return f->n;
}

void vb_sparse_factor_free(vb_sparse_factor *f)
{
    if (!f) return;
    cholmod_l_free_factor(&f->L, &f->c);
    cholmod_l_free_dense(&f->X, &f->c);
    cholmod_l_free_dense(&f->Y, &f->c);
    cholmod_l_free_dense(&f->E, &f->c);
    cholmod_l_finish(&f->c);
    free(f);
}
