/*
 * modes_sparse.c: the lowest modes, or those in a band, of a sparse system by
 * shift-invert Lanczos (vibra/modal/modes_sparse.h).
 *
 * ARPACK's dsaupd in mode 3 (bmat = 'G', which = 'LM') drives a reverse-
 * communication loop: ido = −1 asks for y = (K − σM)⁻¹ M x, ido = 1 for
 * y = (K − σM)⁻¹ z with z = M x supplied, ido = 2 for y = M x. dseupd then
 * maps the Ritz values ν back to λ = σ + 1/ν and forms the Ritz vectors,
 * which are M-orthonormal. References: R. B. Lehoucq, D. C. Sorensen,
 * C. Yang, "ARPACK Users' Guide", SIAM 1998, §3.2 and §4.2 (shift-invert
 * mode for the generalised problem); T. Ericsson, A. Ruhe, "The spectral
 * transformation Lanczos method", Math. Comp. 35 (1980) (semi-definite M);
 * the Sturm count by Sylvester's law of inertia (B. N. Parlett, "The
 * Symmetric Eigenvalue Problem", §3.3).
 */
#include "vibra/modal/modes_sparse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <arpack.h>

#include "base/hugepage_internal.h"
#include "vibra/base/alloc.h"
#include "vibra/base/sparse.h"

#define TWO_PI (2.0 * 3.14159265358979323846)

vb_modes_sparse_opts vb_modes_sparse_opts_default(void)
{
    vb_modes_sparse_opts o;
    memset(&o, 0, sizeof o);
    o.n_modes = 10;
    o.max_iter = 1000;
    o.tol = 1e-12;
    o.shift_rel = 1e-6;
    o.residual_tol = 1e-8;
    o.rigid_rtol = 1e-9;
    return o;
}

void vb_modes_sparse_free(vb_modes_sparse *m)
{
    if (!m) return;
    free(m->kind);
    free(m->lambda);
    free(m->omega_rad_s);
    free(m->freq_hz);
    free(m->period_s);
    free(m->shape);
    free(m->participation);
    free(m->effective_mass);
    free(m->residual);
    memset(m, 0, sizeof *m);
}

/* Row sums of |A| for symmetric upper-stored A (the full matrix's). */
static void abs_row_sums(const vb_csc *a, double *s)
{
    memset(s, 0, a->n_rows * sizeof *s);
    for (size_t j = 0; j < a->n_cols; j++)
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
            size_t i = (size_t)a->rowind[p];
            double v = fabs(a->values[p]);
            s[j] += v;
            if (i != j) s[i] += v;
        }
}

/* Scales of the problem: ‖K‖₁, ‖M‖₁ and g = max_i Σ_j|K_ij| / M_ii. */
typedef struct scales {
    double k1, m1, g;
} scales;

static int problem_scales(const vb_sparse_system *sys, scales *sc)
{
    size_t n = sys->n;
    double *sk = vb_malloc(n * sizeof *sk), *sm = vb_malloc(n * sizeof *sm);
    if (!sk || !sm) {
        free(sk), free(sm);
        return VB_ENOMEM;
    }
    abs_row_sums(sys->K, sk);
    abs_row_sums(sys->M, sm);
    sc->k1 = sc->m1 = sc->g = 0.0;
    for (size_t i = 0; i < n; i++) {
        sc->k1 = fmax(sc->k1, sk[i]);
        sc->m1 = fmax(sc->m1, sm[i]);
        double mii = vb_csc_get(sys->M, i, i);
        if (mii > 0) sc->g = fmax(sc->g, sk[i] / mii);
    }
    if (!(sc->g > 0)) sc->g = sc->m1 > 0 ? sc->k1 / sc->m1 : 1.0;
    if (!(sc->g > 0)) sc->g = 1.0;
    free(sk), free(sm);
    return VB_OK;
}

/* Lowest modes: Cholesky of K − σM with σ < 0, lowered until it succeeds. */
static int factor_lowest(const vb_sparse_system *sys, const vb_modes_sparse_opts *o,
                         const scales *sc, vb_sparse_factor **f, double *sigma, vb_error *err)
{
    double s = -o->shift_rel * sc->g;
    for (int tries = 0; tries < 12; tries++, s *= 10.0) {
        int st = vb_sparse_factor_create(sys->K, -s, sys->M, VB_SPARSE_FACTOR_CHOLESKY, f, err);
        if (st != VB_ENOTPOSDEF) {
            *sigma = s;
            return st;
        }
        if (s < -2.0 * sc->g) break;
    }
    return vb_error_set(err, VB_ENOTPOSDEF,
                        "sparse modes: K - sigma M is not positive definite for any shift down "
                        "to %.3g rad^2/s^2 (is M positive semi-definite, and every massless DOF "
                        "held by a spring?)",
                        s);
}

/* Number of eigenvalues below lam (negative pivots of K − lam M), the shift
 * moved by a relative 1e-9 when it hits an eigenvalue (zero pivot). */
static int sturm(const vb_sparse_system *sys, vb_sparse_factor **f, double lam, double dir,
                 size_t *count, vb_error *err)
{
    for (int tries = 0; tries < 4; tries++) {
        int st = *f ? vb_sparse_factor_refactor(*f, sys->K, -lam, sys->M, err)
                    : vb_sparse_factor_create(sys->K, -lam, sys->M, VB_SPARSE_FACTOR_LDL, f, err);
        if (st == VB_OK) {
            *count = vb_sparse_factor_negative_pivots(*f);
            return VB_OK;
        }
        if (st != VB_ESINGULAR) return st;
        lam += dir * 1e-9 * fmax(fabs(lam), 1e-300);
    }
    return vb_error_set(err, VB_ESINGULAR,
                        "sparse modes: K - lambda M singular at the band edge "
                        "lambda = %.6g rad^2/s^2",
                        lam);
}

/* Band: Sturm counts at both edges, then LDLᵀ at the centre. */
static int factor_band(const vb_sparse_system *sys, const vb_modes_sparse_opts *o, const scales *sc,
                       vb_sparse_factor **f, double *sigma, size_t *count, double lam[2],
                       vb_error *err)
{
    lam[0] = pow(TWO_PI * o->band_hz[0], 2);
    lam[1] = pow(TWO_PI * o->band_hz[1], 2);
    /* f_lo = 0 takes the rigid-body modes in: count from a small negative shift */
    double lo = lam[0] > 0 ? lam[0] : -o->shift_rel * sc->g;
    size_t below_lo = 0, below_hi = 0;
    int st = sturm(sys, f, lo, -1.0, &below_lo, err);
    if (!st) st = sturm(sys, f, lam[1], 1.0, &below_hi, err);
    if (st) return st;
    *count = below_hi > below_lo ? below_hi - below_lo : 0;
    double c = 0.5 * (lo + lam[1]);
    for (int tries = 0; tries < 4; tries++) {
        st = vb_sparse_factor_refactor(*f, sys->K, -c, sys->M, err);
        if (st != VB_ESINGULAR) break;
        c += 1e-7 * (lam[1] - lo);
    }
    *sigma = c;
    return st;
}

/* ARPACK workspace for n, nev, ncv. */
typedef struct lanczos {
    a_int n, nev, ncv, lworkl;
    double *resid, *v, *workd, *workl, *d, *tmp; /* the Ritz vectors overwrite v */
    a_int *select;
} lanczos;

static void lanczos_free(lanczos *w)
{
    free(w->resid), free(w->v), free(w->workd), free(w->workl);
    free(w->d), free(w->tmp), free(w->select);
}

static int lanczos_alloc(lanczos *w, size_t n, size_t nev, size_t ncv)
{
    memset(w, 0, sizeof *w);
    w->n = (a_int)n, w->nev = (a_int)nev, w->ncv = (a_int)ncv;
    w->lworkl = w->ncv * (w->ncv + 8);
    w->resid = vb_malloc(n * sizeof(double));
    w->v = vb_calloc(n * ncv, sizeof(double));
    w->workd = vb_calloc(3 * n, sizeof(double));
    w->workl = vb_calloc((size_t)w->lworkl, sizeof(double));
    w->d = vb_calloc(nev, sizeof(double));
    w->tmp = vb_malloc(n * sizeof(double));
    w->select = vb_calloc(ncv, sizeof(a_int));
    if (w->v) vb_hugepage_advise(w->v, n * ncv * sizeof(double));
    return w->resid && w->v && w->workd && w->workl && w->d && w->tmp && w->select ? VB_OK
                                                                                   : VB_ENOMEM;
}

/* y = OP x = (K − σM)⁻¹ M x. */
static int apply_op(vb_sparse_factor *f, const vb_csc *M, double *tmp, const double *x, double *y,
                    vb_error *err)
{
    vb_csc_matvec(M, x, tmp);
    return vb_sparse_factor_solve(f, 1, tmp, y, err);
}

static int arpack_status(a_int info, const a_int *iparam, size_t nev, vb_error *err)
{
    if (info == 1)
        return vb_error_set(err, VB_ENOCONV,
                            "sparse modes: ARPACK did not converge: %ld of %zu modes converged "
                            "after %ld iterations (raise --max-iter or the Lanczos vectors)",
                            (long)iparam[4], nev, (long)iparam[2]);
    if (info == 3)
        return vb_error_set(err, VB_ENOCONV,
                            "sparse modes: ARPACK could not apply shifts during a restart "
                            "(%ld of %zu modes converged; use more Lanczos vectors)",
                            (long)iparam[4], nev);
    return vb_error_set(err, VB_ELAPACK, "sparse modes: ARPACK dsaupd failed (info %ld)",
                        (long)info);
}

/* The reverse-communication loop and the Ritz pairs into w->d and w->v. */
static int lanczos_run(lanczos *w, vb_sparse_factor *f, const vb_sparse_system *sys, double sigma,
                       const vb_modes_sparse_opts *o, vb_modes_sparse *m, vb_error *err)
{
    size_t n = (size_t)w->n;
    /* a fixed pseudo-random vector (xorshift64*, uniform in [-1, 1)): as ARPACK's
     * own random start, it has weight on every eigenvector */
    unsigned long long seed = 0x9e3779b97f4a7c15ull;
    for (size_t i = 0; i < n; i++) {
        seed ^= seed >> 12, seed ^= seed << 25, seed ^= seed >> 27;
        w->resid[i] = (double)((seed * 2685821657736338717ull) >> 11) * 0x1.0p-52 - 1.0;
    }
    /* start in the range of OP (purges the infinite eigenvectors of a singular M) */
    int st = apply_op(f, sys->M, w->tmp, w->resid, w->workd, err);
    if (st) return st;
    memcpy(w->resid, w->workd, n * sizeof(double));
    a_int ido = 0, info = 1, iparam[11] = {0}, ipntr[14] = {0};
    iparam[0] = 1;
    iparam[2] = (a_int)o->max_iter;
    iparam[6] = 3;
    size_t ops = 1;
    for (;;) {
        dsaupd_c(&ido, "G", w->n, "LM", w->nev, o->tol, w->resid, w->ncv, w->v, w->n, iparam, ipntr,
                 w->workd, w->workl, w->lworkl, &info);
        double *x = w->workd + ipntr[0] - 1, *y = w->workd + ipntr[1] - 1;
        if (ido == -1) {
            st = apply_op(f, sys->M, w->tmp, x, y, err);
        } else if (ido == 1) {
            st = vb_sparse_factor_solve(f, 1, w->workd + ipntr[2] - 1, y, err);
        } else if (ido == 2) {
            vb_csc_matvec(sys->M, x, y);
            continue;
        } else {
            break;
        }
        if (st) return st;
        ops++;
        if (o->progress.fn && ops % 16 == 0) o->progress.fn(o->progress.user, (double)ops, 0.0);
    }
    m->iterations = (size_t)iparam[2];
    m->op_applications = ops;
    if (info != 0) return arpack_status(info, iparam, (size_t)w->nev, err);
    a_int rinfo = 0;
    /* Z = V is allowed (ARPACK dseupd: Z may be the first NEV columns of V) */
    dseupd_c(1, "A", w->select, w->d, w->v, w->n, sigma, "G", w->n, "LM", w->nev, o->tol, w->resid,
             w->ncv, w->v, w->n, iparam, ipntr, w->workd, w->workl, w->lworkl, &rinfo);
    if (rinfo != 0)
        return vb_error_set(err, VB_ELAPACK, "sparse modes: ARPACK dseupd failed (info %ld)",
                            (long)rinfo);
    if ((size_t)iparam[4] < (size_t)w->nev)
        return vb_error_set(err, VB_ENOCONV,
                            "sparse modes: ARPACK did not converge: %ld of %ld modes converged "
                            "after %ld iterations",
                            (long)iparam[4], (long)w->nev, (long)iparam[2]);
    return VB_OK;
}

static int alloc_result(vb_modes_sparse *m, size_t n, size_t k)
{
    m->n = n;
    m->n_modes = k;
    size_t a = k ? k : 1;
    m->kind = vb_calloc(a, sizeof *m->kind);
    m->lambda = vb_calloc(a, sizeof(double));
    m->omega_rad_s = vb_calloc(a, sizeof(double));
    m->freq_hz = vb_calloc(a, sizeof(double));
    m->period_s = vb_calloc(a, sizeof(double));
    m->shape = vb_calloc(n * a, sizeof(double));
    m->participation = vb_calloc(a, sizeof(double));
    m->effective_mass = vb_calloc(a, sizeof(double));
    m->residual = vb_calloc(a, sizeof(double));
    if (m->shape) vb_hugepage_advise(m->shape, n * a * sizeof(double));
    return m->kind && m->lambda && m->omega_rad_s && m->freq_hz && m->period_s && m->shape &&
                   m->participation && m->effective_mass && m->residual
               ? VB_OK
               : VB_ENOMEM;
}

static double dot(size_t n, const double *a, const double *b)
{
    double s = 0;
    for (size_t i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

/* Normalise, orient, classify mode j (shape in m->shape column j); work 2n. */
static void finish_mode(const vb_sparse_system *sys, const vb_modes_sparse_opts *o,
                        const scales *sc, vb_modes_sparse *m, size_t j, double lam, double *work)
{
    size_t n = sys->n;
    double *phi = m->shape + j * n, *Mp = work, *Kp = work + n;
    vb_csc_matvec(sys->M, phi, Mp);
    double s = sqrt(fabs(dot(n, phi, Mp))), big = 0;
    size_t at = 0;
    for (size_t i = 0; i < n; i++)
        if (fabs(phi[i]) > big) big = fabs(phi[i]), at = i;
    double scale = (phi[at] < 0 ? -1.0 : 1.0) / (s > 0 ? s : 1.0);
    for (size_t i = 0; i < n; i++)
        phi[i] *= scale, Mp[i] *= scale;
    vb_csc_matvec(sys->K, phi, Kp);
    double r2 = 0, p2 = dot(n, phi, phi);
    for (size_t i = 0; i < n; i++)
        r2 += (Kp[i] - lam * Mp[i]) * (Kp[i] - lam * Mp[i]);
    m->residual[j] = sqrt(r2) / ((sc->k1 + fabs(lam) * sc->m1) * sqrt(p2));
    m->lambda[j] = lam;
    m->participation[j] = dot(n, Mp, sys->r);
    m->effective_mass[j] = m->participation[j] * m->participation[j];
    if (fabs(lam) <= o->rigid_rtol * sc->g) {
        m->kind[j] = VB_MODE_RIGID;
    } else if (lam < 0) {
        m->kind[j] = VB_MODE_UNSTABLE;
        m->omega_rad_s[j] = sqrt(-lam);
    } else {
        m->kind[j] = VB_MODE_ELASTIC;
        m->omega_rad_s[j] = sqrt(lam);
        m->freq_hz[j] = m->omega_rad_s[j] / TWO_PI;
        m->period_s[j] = 1.0 / m->freq_hz[j];
    }
}

/* Copy the Ritz pairs in ascending order into m and finish each mode. */
static int collect(const lanczos *w, const vb_sparse_system *sys, const vb_modes_sparse_opts *o,
                   const scales *sc, vb_modes_sparse *m, vb_error *err)
{
    size_t n = sys->n, k = (size_t)w->nev;
    size_t *ord = vb_malloc(k * sizeof *ord);
    double *work = vb_malloc(2 * n * sizeof *work);
    if (!ord || !work) {
        free(ord), free(work);
        return vb_error_set(err, VB_ENOMEM, "sparse modes: out of memory");
    }
    for (size_t j = 0; j < k; j++)
        ord[j] = j;
    for (size_t i = 1; i < k; i++) /* insertion sort: k is small */
        for (size_t j = i; j > 0 && w->d[ord[j - 1]] > w->d[ord[j]]; j--) {
            size_t t = ord[j];
            ord[j] = ord[j - 1], ord[j - 1] = t;
        }
    for (size_t j = 0; j < k; j++) {
        memcpy(m->shape + j * n, w->v + ord[j] * n, n * sizeof(double));
        finish_mode(sys, o, sc, m, j, w->d[ord[j]], work);
    }
    free(ord), free(work);
    for (size_t j = 0; j < k; j++)
        if (!(m->residual[j] <= o->residual_tol))
            return vb_error_set(err, VB_ENOCONV,
                                "sparse modes: mode %zu has scaled residual %.3g, above %.3g",
                                j + 1, m->residual[j], o->residual_tol);
    return VB_OK;
}

/* Every mode found lies in the band (to rounding): the Sturm count's modes
 * are the ones nearest the centre, so anything else is a failure. */
static int check_band(const vb_modes_sparse *m, const double lam[2], vb_error *err)
{
    double slack = 1e-9 * (lam[1] - lam[0]);
    for (size_t j = 0; j < m->n_modes; j++)
        if ((lam[0] > 0 && m->lambda[j] < lam[0] - slack) || m->lambda[j] > lam[1] + slack)
            return vb_error_set(err, VB_ENOCONV,
                                "sparse modes: mode %zu (%.6g rad^2/s^2) lies outside the band "
                                "although the Sturm counts give %zu modes in it",
                                j + 1, m->lambda[j], m->sturm_count);
    return VB_OK;
}

static double total_mass(const vb_sparse_system *sys)
{
    const vb_csc *M = sys->M;
    double s = 0;
    for (size_t j = 0; j < M->n_cols; j++)
        for (int64_t p = M->colptr[j]; p < M->colptr[j + 1]; p++) {
            size_t i = (size_t)M->rowind[p];
            s += (i == j ? 1.0 : 2.0) * sys->r[i] * M->values[p] * sys->r[j];
        }
    return s;
}

static int check_opts(const vb_sparse_system *sys, const vb_modes_sparse_opts *o, vb_error *err)
{
    if (!sys || !sys->K || !sys->M || sys->n == 0)
        return vb_error_set(err, VB_EINVAL, "sparse modes: empty system");
    if (o->use_band) {
        const double *b = o->band_hz;
        if (!(isfinite(b[0]) && isfinite(b[1]) && b[0] >= 0 && b[1] > b[0]))
            return vb_error_set(err, VB_EINVAL,
                                "sparse modes: band %g:%g Hz must have 0 <= f_lo < f_hi", b[0],
                                b[1]);
    } else if (o->n_modes == 0) {
        return vb_error_set(err, VB_EINVAL, "sparse modes: the number of modes must be > 0");
    }
    if (!(o->shift_rel > 0) || !(o->residual_tol > 0) || !(o->tol >= 0) || o->max_iter == 0)
        return vb_error_set(err, VB_EINVAL,
                            "sparse modes: bad options (shift_rel, residual_tol "
                            "> 0, tol >= 0, max_iter >= 1)");
    return VB_OK;
}

/* nev modes need nev < n_mass (the finite eigenvalues) and ncv <= n. */
static int choose_ncv(const vb_sparse_system *sys, const vb_modes_sparse_opts *o, size_t nev,
                      size_t *ncv, vb_error *err)
{
    size_t n = sys->n, n_mass = n - sys->n_massless;
    if (nev >= n_mass)
        return vb_error_set(err, VB_EINVAL,
                            "sparse modes: %zu modes asked for but the model has only %zu DOFs "
                            "with mass; the sparse solver finds fewer than that (use the dense "
                            "path for all modes)",
                            nev, n_mass);
    size_t c = o->ncv ? o->ncv : (3 * nev > 20 ? 3 * nev : 20);
    if (c > n) c = n;
    if (c <= nev) c = nev + 1 <= n ? nev + 1 : n;
    double need = 8.0 * (double)n * (double)(c + nev + 8);
    double have = (double)vb_memory_available_bytes();
    if (need > have)
        return vb_error_set(err, VB_ENOMEM,
                            "sparse modes: %zu Lanczos vectors of %zu DOFs need about %.3g GB but "
                            "only %.3g GB of memory is available",
                            c, n, need / 1e9, have / 1e9);
    *ncv = c;
    return VB_OK;
}

int vb_modes_sparse_solve(const vb_sparse_system *sys, const vb_modes_sparse_opts *opts,
                          vb_modes_sparse *m, vb_error *err)
{
    vb_modes_sparse_opts o = opts ? *opts : vb_modes_sparse_opts_default();
    memset(m, 0, sizeof *m);
    int st = check_opts(sys, &o, err);
    if (st) return st;
    scales sc;
    if (problem_scales(sys, &sc))
        return vb_error_set(err, VB_ENOMEM, "sparse modes: out of memory");
    vb_sparse_factor *f = NULL;
    double sigma = 0, lam[2] = {0, 0};
    size_t nev = o.n_modes, ncv = 0;
    lanczos w;
    memset(&w, 0, sizeof w);
    if (o.use_band) {
        st = factor_band(sys, &o, &sc, &f, &sigma, &nev, lam, err);
        m->band = 1;
        m->band_hz[0] = o.band_hz[0], m->band_hz[1] = o.band_hz[1];
        m->sturm_count = nev;
    } else {
        st = factor_lowest(sys, &o, &sc, &f, &sigma, err);
    }
    if (st) goto done;
    m->sigma = sigma;
    m->factor_bytes = vb_sparse_factor_bytes(f);
    if (nev > 0 && (st = choose_ncv(sys, &o, nev, &ncv, err))) goto done;
    if ((st = alloc_result(m, sys->n, nev))) {
        st = vb_error_set(err, VB_ENOMEM, "sparse modes: out of memory");
        goto done;
    }
    m->ncv = ncv;
    m->total_mass = total_mass(sys);
    if (nev == 0) goto done;
    if (lanczos_alloc(&w, sys->n, nev, ncv)) {
        st = vb_error_set(err, VB_ENOMEM, "sparse modes: out of memory for %zu Lanczos vectors",
                          ncv);
        goto done;
    }
    if ((st = lanczos_run(&w, f, sys, sigma, &o, m, err))) goto done;
    vb_sparse_factor_free(f); /* not needed by collect: the shapes take its memory */
    f = NULL;
    if ((st = collect(&w, sys, &o, &sc, m, err))) goto done;
    if (o.use_band) st = check_band(m, lam, err);
done:
    lanczos_free(&w);
    vb_sparse_factor_free(f);
    if (st) vb_modes_sparse_free(m);
    return st;
}
