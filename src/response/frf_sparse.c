/*
 * frf_sparse.c: frequency response of a sparse system by complex sparse LU
 * (see vibra/response/frf_sparse.h).
 *
 * Z(ω) = K(1 + iη) − ω²M + iωC is stored on the union pattern of K, M, C in
 * full (both triangles) CSC with split real and imaginary values, as UMFPACK's
 * umfpack_zl_* interface takes it: Re Z = K − ω²M, Im Z = ηK + ωC, filled by
 * vb_csc_sum_values in O(nnz). One umfpack_zl_symbolic on the pattern serves
 * every frequency; each frequency is one umfpack_zl_numeric and one
 * umfpack_zl_solve per input (with UMFPACK's default iterative refinement).
 * Z is complex symmetric, so H_oi = H_io (reciprocity) holds to the solver's
 * accuracy. Threads take frequencies in a dynamic schedule, each with its own
 * values, vectors and numeric object; the first failing frequency (lowest
 * index) is the one reported. The LU storage of one frequency is reused by
 * the next (lu_cache_internal.h): a fresh 160-MB block per frequency cost
 * more in page faults than the factorisation itself. Reference: T. A. Davis,
 * "Algorithm 832: UMFPACK V4.3, an unsymmetric-pattern multifrontal method",
 * ACM TOMS 30, 2004.
 */
#include "vibra/response/frf_sparse.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <umfpack.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "base/util_internal.h"
#include "response/csc_sum_impl.h"
#include "response/lu_cache_internal.h"
#include "vibra/base/alloc.h"
#include "vibra/base/sparse.h"
#include "vibra/modal/modes_sparse.h"

/* OpenBLAS, the BLAS libvibra links (its cblas.h is not on every include path). */
int openblas_get_num_threads(void);
void openblas_set_num_threads(int num_threads);

/* While runs with several frequency threads are under way, the BLAS that
 * UMFPACK calls runs single-threaded: its own threads would compete with the
 * frequency threads for the same cores (measured on 10 frequencies of the
 * 100 172-DOF lattice, 2 cores: 50 % more CPU time, no gain in wall time).
 * The first such run saves the BLAS thread count, the last one restores it. */
static struct {
    pthread_mutex_t mu;
    int runs, saved;
} blas = {.mu = PTHREAD_MUTEX_INITIALIZER};

static void blas_serial_begin(void)
{
    pthread_mutex_lock(&blas.mu);
    if (blas.runs++ == 0) {
        blas.saved = openblas_get_num_threads();
        if (blas.saved > 1) openblas_set_num_threads(1);
    }
    pthread_mutex_unlock(&blas.mu);
}

static void blas_serial_end(void)
{
    pthread_mutex_lock(&blas.mu);
    if (--blas.runs == 0 && blas.saved > 1) openblas_set_num_threads(blas.saved);
    pthread_mutex_unlock(&blas.mu);
}

/* Below this reciprocal condition estimate Z(0) counts as singular: a
 * rigid-body mode leaves pivots of rounding size, about 1e-16 of the others,
 * while the stiffness of a lumped model spans far fewer than 12 decades. */
#define RIGID_RCOND 1e-12

vb_frf_sparse_opts vb_frf_sparse_opts_default(void)
{
    vb_frf_sparse_opts o = {.quantity = VB_FRF_RECEPTANCE, .threads = 0, .progress = {0}};
    return o;
}

/* What every thread reads: the pattern, the symbolic analysis, u and w. */
typedef struct fs_plan {
    const vb_sparse_system *sys;
    vb_frf_quantity q;
    size_t n, n_in, n_out, n_freq;
    vb_csc_sum sum;   /* full pattern of K, M, C (terms in that order) */
    void *symbolic;   /* UMFPACK symbolic object */
    double control[UMFPACK_CONTROL];
    double *U;        /* n × n_in real right-hand sides */
    double *W;        /* n × n_out real output weights */
    double *a0;       /* n_out constant terms */
} fs_plan;

/* Per-thread workspace. */
typedef struct fs_work {
    double *ax, *az; /* values of Z */
    double *xr, *xi, *bi;
} fs_work;

static void work_free(fs_work *w)
{
    free(w->ax), free(w->az), free(w->xr), free(w->xi), free(w->bi);
}

static int work_alloc(fs_work *w, size_t nnz, size_t n)
{
    w->ax = vb_malloc((nnz ? nnz : 1) * sizeof(double));
    w->az = vb_malloc((nnz ? nnz : 1) * sizeof(double));
    w->xr = vb_util_zeros(n), w->xi = vb_util_zeros(n), w->bi = vb_util_zeros(n);
    return w->ax && w->az && w->xr && w->xi && w->bi ? VB_OK : VB_ENOMEM;
}

static void plan_free(fs_plan *p)
{
    if (p->symbolic) umfpack_zl_free_symbolic(&p->symbolic);
    vb_csc_sum_free(&p->sum);
    free(p->U), free(p->W), free(p->a0);
}

static int is_base(vb_frf_quantity q)
{
    return q == VB_FRF_TRANSMISSIBILITY || q == VB_FRF_RELATIVE_TRANSMISSIBILITY;
}

/* Kept index of model DOF d, or -1 (out of range, or not kept). */
static long kept_index(const vb_sparse_system *sys, long d)
{
    if (d < 0 || (size_t)d >= sys->n_full) return -1;
    if ((size_t)d < sys->n && sys->dof[d] == (size_t)d) return d; /* the usual identity map */
    for (size_t i = 0; i < sys->n; i++)
        if (sys->dof[i] == (size_t)d) return (long)i;
    return -1;
}

static int check_args(const vb_sparse_system *sys, size_t n_in, size_t n_out,
                      const vb_frf_sparse_opts *o, size_t n_freq, const double *freq_hz,
                      vb_error *err)
{
    if ((unsigned)o->quantity > VB_FRF_FORCE_TRANSMISSIBILITY)
        return vb_error_set(err, VB_EINVAL, "unknown FRF quantity");
    if (n_in == 0 || n_out == 0)
        return vb_error_set(err, VB_EINVAL, "give at least one input and one output DOF");
    if (is_base(o->quantity) && n_in != 1)
        return vb_error_set(err, VB_EINVAL, "base transmissibility has one input (the ground)");
    if (o->quantity == VB_FRF_FORCE_TRANSMISSIBILITY && n_out != 1)
        return vb_error_set(err, VB_EINVAL, "force transmissibility has one output (the ground)");
    if (sys->n_zeta_modal > 0)
        return vb_error_set(err, VB_EUNSUPPORTED,
                            "modal damping ratios are not a sparse damping matrix: the sparse "
                            "direct FRF needs element dampers, Rayleigh damping or a loss factor "
                            "(or the modal method)");
    if (o->threads < 0) return vb_error_set(err, VB_EINVAL, "threads must be >= 0");
    for (size_t k = 0; k < n_freq; k++)
        if (!(isfinite(freq_hz[k]) && freq_hz[k] >= 0))
            return vb_error_set(err, VB_EINVAL, "frequency %zu (%g Hz) must be finite and >= 0",
                                k + 1, freq_hz[k]);
    return VB_OK;
}

/* m = M r (n entries). */
static void mass_r(const vb_sparse_system *sys, double *m)
{
    vb_csc_matvec(sys->M, sys->r, m);
}

/* U, W and a0 of the quantity (see the header's table). */
static int set_vectors(fs_plan *p, const long *input, const long *output, vb_error *err)
{
    const vb_sparse_system *s = p->sys;
    size_t n = p->n;
    vb_frf_quantity q = p->q;
    for (size_t i = 0; i < p->n_in; i++) {
        double *u = p->U + i * n;
        if (is_base(q)) {
            mass_r(s, u);
            continue;
        }
        long k = kept_index(s, input[i]);
        if (k < 0) return vb_error_set(err, VB_EINVAL, "input DOF index %ld out of range", input[i]);
        if (q == VB_FRF_FORCE_TRANSMISSIBILITY && s->r[k] == 0)
            return vb_error_set(err, VB_EINVAL,
                                "force transmissibility needs a translational input");
        u[k] = 1.0;
    }
    for (size_t o = 0; o < p->n_out; o++) {
        double *w = p->W + o * n;
        if (q == VB_FRF_FORCE_TRANSMISSIBILITY) {
            mass_r(s, w);
            p->a0[o] = 1.0;
            continue;
        }
        long k = kept_index(s, output[o]);
        if (k < 0)
            return vb_error_set(err, VB_EINVAL, "output DOF index %ld out of range", output[o]);
        w[k] = 1.0;
        p->a0[o] = q == VB_FRF_TRANSMISSIBILITY ? s->r[k] : 0.0;
    }
    return VB_OK;
}

static int plan_init(fs_plan *p, const vb_sparse_system *sys, const vb_frf_sparse_opts *o,
                     size_t n_in, const long *input, size_t n_out, const long *output,
                     vb_error *err)
{
    memset(p, 0, sizeof *p);
    p->sys = sys, p->q = o->quantity, p->n = sys->n, p->n_in = n_in, p->n_out = n_out;
    const vb_csc *terms[3] = {sys->K, sys->M, sys->C};
    int st = vb_csc_sum_init(&p->sum, 3, terms, 1, err);
    if (st) return st;
    p->U = vb_util_zeros(p->n * n_in), p->W = vb_util_zeros(p->n * n_out);
    p->a0 = vb_util_zeros(n_out);
    if (!p->U || !p->W || !p->a0) return vb_error_set(err, VB_ENOMEM, "out of memory");
    if ((st = set_vectors(p, input, output, err))) return st;
    umfpack_zl_defaults(p->control);
    p->control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC; /* Z has a symmetric pattern */
    double info[UMFPACK_INFO];
    const vb_csc *z = p->sum.pat;
    long us = umfpack_zl_symbolic((long)p->n, (long)p->n, z->colptr, z->rowind, NULL, NULL,
                                  &p->symbolic, p->control, info);
    if (us == UMFPACK_ERROR_out_of_memory)
        return vb_error_set(err, VB_ENOMEM, "out of memory in the sparse LU analysis (%zu DOFs)",
                            p->n);
    if (us != UMFPACK_OK)
        return vb_error_set(err, VB_ELAPACK, "UMFPACK symbolic analysis failed (status %ld)", us);
    return VB_OK;
}

/* H for every pair at frequency f (Hz) into h_re/h_im[p] (pairs p = o + n_out i). */
static int eval_one(const fs_plan *p, fs_work *w, double f, double *h_re, double *h_im)
{
    const vb_csc *z = p->sum.pat;
    double om = VB_TWO_PI * f, eta = p->sys->loss_factor;
    double c_re[3] = {1.0, -om * om, 0.0}, c_im[3] = {eta, 0.0, om};
    vb_csc_sum_values(&p->sum, c_re, w->ax);
    vb_csc_sum_values(&p->sum, c_im, w->az);
    double info[UMFPACK_INFO];
    void *num = NULL;
    long us = umfpack_zl_numeric(z->colptr, z->rowind, w->ax, w->az, p->symbolic, &num,
                                 p->control, info);
    int st = us == UMFPACK_OK                      ? VB_OK
             : us == UMFPACK_WARNING_singular_matrix ? VB_ESINGULAR
             : us == UMFPACK_ERROR_out_of_memory     ? VB_ENOMEM
                                                     : VB_ELAPACK;
    /* At 0 Hz a rigid-body mode makes Z = K(1 + iη) exactly singular, but rounding
     * usually leaves a tiny pivot: UMFPACK's estimate min|u_ii|/max|u_ii| tells it. */
    if (st == VB_OK && f == 0 && !(info[UMFPACK_RCOND] > RIGID_RCOND)) st = VB_ESINGULAR;
    /* g(ω): receptance 1, mobility iω, accelerance −ω², transmissibilities ω² */
    double g_re = p->q == VB_FRF_RECEPTANCE ? 1 : p->q == VB_FRF_MOBILITY ? 0 : -om * om;
    double g_im = p->q == VB_FRF_MOBILITY ? om : 0;
    if (p->q >= VB_FRF_TRANSMISSIBILITY) g_re = om * om;
    for (size_t i = 0; st == VB_OK && i < p->n_in; i++) {
        us = umfpack_zl_solve(UMFPACK_A, z->colptr, z->rowind, w->ax, w->az, w->xr, w->xi,
                              p->U + i * p->n, w->bi, num, p->control, info);
        if (us != UMFPACK_OK) {
            st = us == UMFPACK_WARNING_singular_matrix ? VB_ESINGULAR : VB_ELAPACK;
            break;
        }
        for (size_t o = 0; o < p->n_out; o++) {
            const double *wo = p->W + o * p->n;
            double sr = 0, si = 0;
            for (size_t k = 0; k < p->n; k++)
                if (wo[k] != 0) sr += wo[k] * w->xr[k], si += wo[k] * w->xi[k];
            size_t pr = o + p->n_out * i;
            h_re[pr] = g_re * sr - g_im * si;
            h_im[pr] = g_re * si + g_im * sr;
            if (p->q >= VB_FRF_TRANSMISSIBILITY) h_re[pr] += p->a0[o];
            if (!isfinite(h_re[pr]) || !isfinite(h_im[pr])) st = VB_ESINGULAR;
        }
    }
    if (num) umfpack_zl_free_numeric(&num);
    return st;
}

static int frequency_error(int st, double f, vb_error *err)
{
    if (st == VB_ESINGULAR && f == 0)
        return vb_error_set(err, st,
                            "Z(0) is singular: the model has a rigid-body mode (or a part "
                            "with no spring to the rest), so there is no static response; "
                            "start the range above 0 Hz");
    if (st == VB_ESINGULAR)
        return vb_error_set(err, st, "Z(w) is singular at %.17g Hz (undamped resonance)", f);
    if (st == VB_ENOMEM)
        return vb_error_set(err, st, "out of memory in the sparse LU at %.17g Hz", f);
    return vb_error_set(err, st, "UMFPACK failed at %.17g Hz", f);
}

static int thread_count(const vb_frf_sparse_opts *o, size_t n_freq)
{
    int nt = 1;
#ifdef _OPENMP
    nt = o->threads > 0 ? o->threads : omp_get_max_threads();
#else
    (void)o;
#endif
    if ((size_t)nt > n_freq) nt = n_freq > 0 ? (int)n_freq : 1;
    return nt;
}

/* Every frequency, threaded; status[k] per frequency. hbuf: n_pairs per frequency. */
static int run(const fs_plan *p, const vb_frf_sparse_opts *o, const double *freq_hz, double *re,
               double *im, int *status)
{
    size_t nf = p->n_freq, np = p->n_in * p->n_out;
    int nt = thread_count(o, nf), oom = 0;
    double done = 0;
    if (nt > 1) blas_serial_begin();
    VB_OMP("omp parallel num_threads(nt)")
    {
        fs_work w = {0};
        double *hr = vb_malloc(np * sizeof(double)), *hi = vb_malloc(np * sizeof(double));
        int ok = work_alloc(&w, p->sum.pat->nnz, p->n) == VB_OK && hr && hi;
        if (!ok) {
            VB_OMP("omp atomic write")
            oom = 1;
        }
        VB_OMP("omp for schedule(dynamic)")
        for (size_t k = 0; k < nf; k++) {
            status[k] = ok ? eval_one(p, &w, freq_hz[k], hr, hi) : VB_ENOMEM;
            for (size_t q = 0; status[k] == VB_OK && q < np; q++)
                re[q * nf + k] = hr[q], im[q * nf + k] = hi[q];
            double d;
            VB_OMP("omp atomic capture")
            d = ++done;
            if (o->progress.fn) o->progress.fn(o->progress.user, d, (double)nf);
        }
        free(hr), free(hi);
        work_free(&w);
    }
    if (nt > 1) blas_serial_end();
    return oom ? VB_ENOMEM : VB_OK;
}

int vb_frf_sparse_eval(const vb_sparse_system *sys, size_t n_in, const long *input, size_t n_out,
                       const long *output, const vb_frf_sparse_opts *opts, size_t n_freq,
                       const double *freq_hz, double *re, double *im, vb_error *err)
{
    vb_frf_sparse_opts o = opts ? *opts : vb_frf_sparse_opts_default();
    int st = check_args(sys, n_in, n_out, &o, n_freq, freq_hz, err);
    if (st) return st;
    fs_plan p;
    st = plan_init(&p, sys, &o, n_in, input, n_out, output, err);
    p.n_freq = n_freq;
    int *status = st ? NULL : vb_calloc(n_freq ? n_freq : 1, sizeof *status);
    if (st == VB_OK && !status) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (st == VB_OK) {
        vb_lu_cache_begin(); /* each LU reuses the memory of the one before */
        if (run(&p, &o, freq_hz, re, im, status))
            st = vb_error_set(err, VB_ENOMEM, "out of memory for the sparse LU workspaces");
        vb_lu_cache_end();
    }
    for (size_t k = 0; st == VB_OK && k < n_freq; k++)
        if (status[k]) st = frequency_error(status[k], freq_hz[k], err);
    free(status);
    plan_free(&p);
    return st;
}

void vb_frf_sparse_unit(const vb_sparse_system *sys, vb_frf_quantity q, long input, long output,
                        char *unit, size_t size)
{
    if (q >= VB_FRF_TRANSMISSIBILITY) {
        snprintf(unit, size, "1");
        return;
    }
    long ki = kept_index(sys, input), ko = kept_index(sys, output);
    /* a rotation unless it moves with a ground translation (as vb_frf's unit) */
    int rot_out = ko < 0 || sys->r[ko] == 0, rot_in = ki < 0 || sys->r[ki] == 0;
    const char *x = rot_out ? "rad" : "m", *f = rot_in ? "(N*m)" : "N";
    const char *fmt = q == VB_FRF_RECEPTANCE ? "%s/%s"
                      : q == VB_FRF_MOBILITY ? "(%s/s)/%s"
                                             : "(%s/s^2)/%s";
    snprintf(unit, size, fmt, x, f);
}

/* Modal projections: wphi[o + n_out r] = w_oᵀφ_r, phiu[i + n_in r] = φ_rᵀu_i, c[r]. */
typedef struct fs_modal {
    double *wphi, *phiu, *c, *res; /* res: n_out × n_in residual flexibility (0 if none) */
} fs_modal;

static double dot(size_t n, const double *a, const double *b)
{
    double s = 0;
    for (size_t k = 0; k < n; k++)
        s += a[k] * b[k];
    return s;
}

/* c_r: 2ζ_r ω_r from the modal ratios, else φ_rᵀCφ_r. */
static void modal_damping(const vb_sparse_system *sys, const vb_modes_sparse *m, double *c,
                          double *tmp)
{
    for (size_t r = 0; r < m->n_modes; r++) {
        const double *phi = m->shape + r * m->n;
        if (sys->n_zeta_modal > 0) {
            double z = sys->zeta_modal[sys->n_zeta_modal == 1 ? 0
                                       : r < sys->n_zeta_modal ? r
                                                               : sys->n_zeta_modal - 1];
            c[r] = 2 * z * sqrt(fabs(m->lambda[r]));
        } else if (sys->C) {
            vb_csc_matvec(sys->C, phi, tmp);
            c[r] = dot(m->n, phi, tmp);
        } else {
            c[r] = 0;
        }
    }
}

/* R = WᵀK⁻¹U − Σ (Wᵀφ)(φᵀU)/λ over the elastic modes. */
static int residual_flex(const fs_plan *p, const vb_modes_sparse *m, fs_modal *md, vb_error *err)
{
    vb_sparse_factor *F = NULL;
    int st = vb_sparse_factor_create(p->sys->K, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, &F, err);
    if (st == VB_ENOTPOSDEF || st == VB_ESINGULAR)
        return vb_error_set(err, VB_EUNSUPPORTED,
                            "the residual flexibility needs K without rigid-body modes (K is "
                            "singular); drop the residual correction");
    if (st) return st;
    double *x = vb_util_zeros(p->n);
    if (!x) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; st == VB_OK && i < p->n_in; i++) {
        if ((st = vb_sparse_factor_solve(F, 1, p->U + i * p->n, x, err))) break;
        for (size_t o = 0; o < p->n_out; o++) {
            double r = dot(p->n, p->W + o * p->n, x);
            for (size_t k = 0; k < m->n_modes; k++)
                if (m->lambda[k] > 0)
                    r -= md->wphi[o + p->n_out * k] * md->phiu[i + p->n_in * k] / m->lambda[k];
            md->res[o + p->n_out * i] = r;
        }
    }
    free(x);
    vb_sparse_factor_free(F);
    return st;
}

static int modal_setup(const fs_plan *p, const vb_modes_sparse *m, int residual, fs_modal *md,
                       vb_error *err)
{
    size_t nm = m->n_modes ? m->n_modes : 1;
    md->wphi = vb_util_zeros(p->n_out * nm), md->phiu = vb_util_zeros(p->n_in * nm);
    md->c = vb_util_zeros(nm), md->res = vb_util_zeros(p->n_out * p->n_in);
    double *tmp = vb_util_zeros(p->n);
    int st = md->wphi && md->phiu && md->c && md->res && tmp
                 ? VB_OK
                 : vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t r = 0; st == VB_OK && r < m->n_modes; r++) {
        const double *phi = m->shape + r * m->n;
        for (size_t o = 0; o < p->n_out; o++)
            md->wphi[o + p->n_out * r] = dot(p->n, p->W + o * p->n, phi);
        for (size_t i = 0; i < p->n_in; i++)
            md->phiu[i + p->n_in * r] = dot(p->n, phi, p->U + i * p->n);
    }
    if (st == VB_OK) modal_damping(p->sys, m, md->c, tmp);
    free(tmp);
    if (st == VB_OK && residual) st = residual_flex(p, m, md, err);
    return st;
}

/* Σ_r and the residual at one frequency for pair (o, i), times g(ω), plus a0. */
static int modal_one(const fs_plan *p, const vb_modes_sparse *m, const fs_modal *md, double f,
                     size_t o, size_t i, double *hre, double *him)
{
    double om = VB_TWO_PI * f, eta = p->sys->loss_factor, sr = 0, si = 0;
    for (size_t r = 0; r < m->n_modes; r++) {
        double lam = m->lambda[r] > 0 ? m->lambda[r] : 0;
        double dr = lam - om * om, di = lam * eta + om * md->c[r], d2 = dr * dr + di * di;
        if (d2 == 0) return VB_ESINGULAR;
        double a = md->wphi[o + p->n_out * r] * md->phiu[i + p->n_in * r];
        sr += a * dr / d2, si -= a * di / d2;
    }
    double rs = md->res[o + p->n_out * i], d = 1 + eta * eta; /* R/(1 + iη) */
    sr += rs / d, si -= rs * eta / d;
    double g_re = p->q == VB_FRF_RECEPTANCE ? 1 : p->q == VB_FRF_MOBILITY ? 0 : -om * om;
    double g_im = p->q == VB_FRF_MOBILITY ? om : 0;
    if (p->q >= VB_FRF_TRANSMISSIBILITY) g_re = om * om;
    *hre = g_re * sr - g_im * si, *him = g_re * si + g_im * sr;
    if (p->q >= VB_FRF_TRANSMISSIBILITY) *hre += p->a0[o];
    return isfinite(*hre) && isfinite(*him) ? VB_OK : VB_ESINGULAR;
}

int vb_frf_sparse_modal_eval(const vb_sparse_system *sys, const vb_modes_sparse *modes,
                             int residual, size_t n_in, const long *input, size_t n_out,
                             const long *output, const vb_frf_sparse_opts *opts, size_t n_freq,
                             const double *freq_hz, double *re, double *im, vb_error *err)
{
    vb_frf_sparse_opts o = opts ? *opts : vb_frf_sparse_opts_default();
    vb_sparse_system s2 = *sys;
    s2.n_zeta_modal = 0; /* modal ratios are fine here; check the rest */
    int st = check_args(&s2, n_in, n_out, &o, n_freq, freq_hz, err);
    if (st) return st;
    if (!modes || modes->n != sys->n)
        return vb_error_set(err, VB_EINVAL, "the modes do not belong to this system");
    fs_plan p;
    memset(&p, 0, sizeof p);
    p.sys = sys, p.q = o.quantity, p.n = sys->n, p.n_in = n_in, p.n_out = n_out;
    p.U = vb_util_zeros(p.n * n_in), p.W = vb_util_zeros(p.n * n_out), p.a0 = vb_util_zeros(n_out);
    fs_modal md = {0};
    if (!p.U || !p.W || !p.a0) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (st == VB_OK) st = set_vectors(&p, input, output, err);
    if (st == VB_OK) st = modal_setup(&p, modes, residual, &md, err);
    for (size_t k = 0; st == VB_OK && k < n_freq; k++) {
        for (size_t i = 0; st == VB_OK && i < n_in; i++)
            for (size_t q = 0; st == VB_OK && q < n_out; q++) {
                size_t pr = q + n_out * i;
                st = modal_one(&p, modes, &md, freq_hz[k], q, i, re + pr * n_freq + k,
                               im + pr * n_freq + k);
            }
        if (st) frequency_error(st, freq_hz[k], err);
        if (o.progress.fn) o.progress.fn(o.progress.user, (double)(k + 1), (double)n_freq);
    }
    free(md.wphi), free(md.phiu), free(md.c), free(md.res);
    free(p.U), free(p.W), free(p.a0);
    return st;
}
