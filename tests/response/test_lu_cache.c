/*
 * test_lu_cache.c: the SuiteSparse block cache (src/response/lu_cache.c):
 * reuse inside a session, zeroing by calloc, shrinking in place, nothing kept
 * after the session, small and unrecorded blocks passed through; and the
 * sparse FRF computed on reused (stale) memory equal bit for bit to the FRF
 * computed on fresh memory.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <suitesparse/SuiteSparse_config.h>

#include "check.h"
#include "response/lu_cache_internal.h"
#include "vibra/response/frf_sparse.h"

#define MB ((size_t)1 << 20)

Test(lu_cache, reuses_blocks_inside_a_session)
{
    vb_lu_cache_begin();
    int ok = 0;
    unsigned char *p = SuiteSparse_malloc(5 * MB, 1);
    cr_assert_not_null(p);
    memset(p, 0xab, 5 * MB);
    SuiteSparse_free(p);
    cr_assert_geq(vb_lu_cache_kept_bytes(), 5 * MB);
    /* 4.5 MB fits the 5 MB block; calloc clears what it hands back */
    unsigned char *q = SuiteSparse_calloc(9 * MB / 2, 1);
    cr_assert_eq(q, p);
    for (size_t i = 0; i < 9 * MB / 2; i += 4093)
        cr_assert_eq(q[i], 0);
    cr_assert_eq(vb_lu_cache_kept_bytes(), 0);
    /* shrinking keeps the block where it is */
    unsigned char *r = SuiteSparse_realloc(3 * MB, 9 * MB / 2, 1, q, &ok);
    cr_assert(ok);
    cr_assert_eq(r, q);
    SuiteSparse_free(r);
    /* a request over twice the kept block's size does not take it */
    unsigned char *big = SuiteSparse_malloc(11 * MB, 1);
    cr_assert_not_null(big);
    cr_assert_neq(big, p);
    cr_assert_geq(vb_lu_cache_kept_bytes(), 5 * MB);
    /* growing a recorded block moves it to a block of the new size */
    big = SuiteSparse_realloc(13 * MB, 11 * MB, 1, big, &ok);
    cr_assert(ok);
    big[13 * MB - 1] = 1;
    SuiteSparse_free(big);
    cr_assert_geq(vb_lu_cache_kept_bytes(), 18 * MB);
    /* small blocks are never kept */
    void *s = SuiteSparse_malloc(MB, 1);
    size_t before = vb_lu_cache_kept_bytes();
    SuiteSparse_free(s);
    cr_assert_eq(vb_lu_cache_kept_bytes(), before);
    vb_lu_cache_end();
    cr_assert_eq(vb_lu_cache_kept_bytes(), 0);
}

Test(lu_cache, sessions_nest_and_pass_through_when_closed)
{
    vb_lu_cache_begin();
    vb_lu_cache_begin();
    void *p = SuiteSparse_malloc(6 * MB, 1);
    SuiteSparse_free(p);
    vb_lu_cache_end();
    cr_assert_geq(vb_lu_cache_kept_bytes(), 6 * MB, "the outer session still keeps it");
    vb_lu_cache_end();
    cr_assert_eq(vb_lu_cache_kept_bytes(), 0);
    /* closed: a block allocated in a session and freed after it goes back at once */
    vb_lu_cache_begin();
    void *q = SuiteSparse_malloc(6 * MB, 1);
    vb_lu_cache_end();
    SuiteSparse_free(q);
    cr_assert_eq(vb_lu_cache_kept_bytes(), 0);
    void *r = SuiteSparse_malloc(6 * MB, 1); /* no session: not recorded */
    SuiteSparse_free(r);
    cr_assert_eq(vb_lu_cache_kept_bytes(), 0);
    vb_lu_cache_end(); /* an unmatched end is harmless */
    cr_assert_eq(vb_lu_cache_kept_bytes(), 0);
}

/* An nx × ny lattice (springs k to the four neighbours, edges to ground), unit
 * masses, C = 0.02 M + 1e-4 K: large enough (7 200 DOFs) that UMFPACK's LU
 * storage is over VB_LU_CACHE_MIN. */
static void lattice(size_t nx, size_t ny, vb_sparse_system *s)
{
    memset(s, 0, sizeof *s);
    size_t n = nx * ny, nt = 0;
    int64_t *r = malloc(3 * n * sizeof *r), *c = malloc(3 * n * sizeof *c);
    double *v = malloc(3 * n * sizeof *v), *w = malloc(3 * n * sizeof *w);
    for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
            int64_t a = (int64_t)(i + nx * j);
            r[nt] = c[nt] = a, v[nt] = 4e3, w[nt++] = 0.4 + 0.02;
            if (i + 1 < nx) r[nt] = a, c[nt] = a + 1, v[nt] = -1e3, w[nt++] = -0.1;
            if (j + 1 < ny) r[nt] = a, c[nt] = a + (int64_t)nx, v[nt] = -1e3, w[nt++] = -0.1;
        }
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, nt, r, c, v, &s->K, NULL), 0);
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, nt, r, c, w, &s->C, NULL), 0);
    for (size_t a = 0; a < n; a++)
        r[a] = (int64_t)a, v[a] = 1.0;
    cr_assert_eq(vb_csc_from_triplets(n, n, 1, n, r, r, v, &s->M, NULL), 0);
    free(r), free(c), free(v), free(w);
    s->n = s->n_full = n, s->has_damping = 1;
    s->dof = malloc(n * sizeof *s->dof), s->kind = malloc(n * sizeof *s->kind);
    s->r = malloc(n * sizeof *s->r);
    for (size_t i = 0; i < n; i++)
        s->dof[i] = i, s->kind[i] = VB_DOF_TRANSLATION, s->r[i] = 1;
}

Test(lu_cache, frf_on_reused_memory_equals_fresh_memory, .timeout = 120)
{
    vb_sparse_system s;
    lattice(90, 80, &s);
    enum { NF = 5 };
    double f[NF] = {0.23, 1.37, 2.95, 4.11, 6.02}, fr[NF], fi[NF], rr[NF], ri[NF];
    long in = 1234, out = 5678;
    vb_frf_sparse_opts o = vb_frf_sparse_opts_default();
    o.threads = 1;
    vb_error e;
    /* fresh: one call per frequency, so no LU reuses another's memory */
    for (int k = 0; k < NF; k++)
        cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, &o, 1, f + k, fr + k, fi + k, &e), 0,
                     "%s", e.message);
    cr_assert_eq(vb_lu_cache_kept_bytes(), 0);
    /* reused: an outer session keeps the blocks of a first run (stale LU
     * values of other frequencies), which the second run takes */
    vb_lu_cache_begin();
    double g[NF] = {9.1, 7.7, 0.05, 3.3, 5.5}, gr[NF], gi[NF];
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &out, 1, &in, &o, NF, g, gr, gi, &e), 0, "%s",
                 e.message);
    cr_assert_gt(vb_lu_cache_kept_bytes(), VB_LU_CACHE_MIN, "the LU storage was kept");
    o.threads = 2;
    cr_assert_eq(vb_frf_sparse_eval(&s, 1, &in, 1, &out, &o, NF, f, rr, ri, &e), 0, "%s",
                 e.message);
    vb_lu_cache_end();
    cr_assert_eq(vb_lu_cache_kept_bytes(), 0);
    cr_assert_eq(memcmp(fr, rr, sizeof fr), 0);
    cr_assert_eq(memcmp(fi, ri, sizeof fi), 0);
    for (int k = 0; k < NF; k++)
        cr_assert(isfinite(fr[k]) && hypot(fr[k], fi[k]) > 0);
    vb_csc_free(s.M), vb_csc_free(s.K), vb_csc_free(s.C);
    free(s.dof), free(s.kind), free(s.r);
}
