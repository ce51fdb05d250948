/*
 * modal.c: undamped and damped modes, participation factors.
 *
 * Undamped: vb_eig_sym_solve (base/eig_sym.c), then classification, sign
 * normalisation, participation and recovery at massless DOFs.
 *
 * Damped: in modal coordinates q (x = Φ q) the free motion is
 * q'' + C̃ q' + Λ q = 0 with C̃ = Φᵀ C Φ. If C̃ is diagonal (classical damping)
 * each mode has ζ_j = C̃_jj / (2 ω_j) exactly. Otherwise the 2n×2n state
 * matrix [0 I; -Λ -C̃] is solved with dgeev, and each root is assigned to the
 * undamped mode that dominates its eigenvector. A complex root s gives
 * ω_n = |s|, ζ = -Re s/|s|, ω_d = Im s; two real roots s1, s2 of one mode give
 * ω_n = sqrt(s1 s2), ζ = -(s1 + s2)/(2 ω_n) (overdamped).
 */
#include <cblas.h>
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/enum_internal.h"
#include "base/eig_sym_internal.h"
#include "base/util_internal.h"
#include "vibra/modal/modal.h"
#include "vibra/base/alloc.h"

vb_modal_opts vb_modal_opts_default(void)
{
    vb_modal_opts o = {.rigid_rtol = VB_EIG_RIGID_RTOL, .damped = 1};
    return o;
}

static const vb_enum_entry mode_kind_names[] = {
    {"elastic", VB_MODE_ELASTIC}, {"rigid", VB_MODE_RIGID}, {"unstable", VB_MODE_UNSTABLE}};

const char *vb_mode_kind_name(vb_mode_kind kind)
{
    return vb_enum_name(mode_kind_names, VB_ENUM_COUNT(mode_kind_names), (int)kind, "?");
}

static const vb_enum_entry damped_kind_names[] = {{"none", VB_DAMPED_NONE},
                                                   {"underdamped", VB_DAMPED_UNDERDAMPED},
                                                   {"overdamped", VB_DAMPED_OVERDAMPED},
                                                   {"not oscillatory", VB_DAMPED_NOT_OSCILLATORY}};

const char *vb_damped_kind_name(vb_damped_kind kind)
{
    return vb_enum_name(damped_kind_names, VB_ENUM_COUNT(damped_kind_names), (int)kind, "?");
}

void vb_modes_free(vb_modes *m)
{
    if (!m) return;
    free(m->kind);
    free(m->lambda);
    free(m->omega_rad_s);
    free(m->freq_hz);
    free(m->period_s);
    if (m->shape_full != m->shape) free(m->shape_full);
    free(m->shape);
    free(m->participation);
    free(m->effective_mass);
    free(m->damped_kind);
    free(m->zeta);
    free(m->damped_omega_n_rad_s);
    free(m->damped_freq_hz);
    memset(m, 0, sizeof *m);
}

static int alloc_modes(vb_modes *m, size_t n, size_t nf)
{
    m->n = n;
    m->n_full = nf;
    m->kind = vb_calloc(n, sizeof *m->kind);
    m->lambda = vb_util_zeros(n);
    m->omega_rad_s = vb_util_zeros(n);
    m->freq_hz = vb_util_zeros(n);
    m->period_s = vb_util_zeros(n);
    m->shape = vb_malloc(n * n * sizeof *m->shape);
    m->shape_full = nf == n ? m->shape : vb_malloc(nf * n * sizeof *m->shape_full);
    m->participation = vb_util_zeros(n);
    m->effective_mass = vb_util_zeros(n);
    return m->kind && m->lambda && m->omega_rad_s && m->freq_hz && m->period_s && m->shape &&
                   m->shape_full && m->participation && m->effective_mass
               ? VB_OK
               : VB_ENOMEM;
}

/* Rigid, unstable or elastic, and the frequencies that go with each. */
static void classify(vb_modes *m, const vb_modal_opts *o)
{
    size_t n = m->n;
    double tol = vb_eig_sym_zero_tol(n, m->lambda, o->rigid_rtol);
    for (size_t j = 0; j < n; j++) {
        double l = m->lambda[j];
        if (fabs(l) <= tol) {
            m->kind[j] = VB_MODE_RIGID;
        } else if (l < 0) {
            m->kind[j] = VB_MODE_UNSTABLE;
            m->omega_rad_s[j] = sqrt(-l);
        } else {
            m->kind[j] = VB_MODE_ELASTIC;
            m->omega_rad_s[j] = sqrt(l);
            m->freq_hz[j] = m->omega_rad_s[j] / VB_TWO_PI;
            m->period_s[j] = 1.0 / m->freq_hz[j];
        }
    }
}

/* Make the entry of largest magnitude of each mode positive. */
static void normalise_signs(double *phi, size_t n)
{
    for (size_t j = 0; j < n; j++) {
        size_t imax = 0;
        for (size_t i = 1; i < n; i++)
            if (fabs(VB_AT(phi, n, i, j)) > fabs(VB_AT(phi, n, imax, j))) imax = i;
        if (VB_AT(phi, n, imax, j) < 0)
            for (size_t i = 0; i < n; i++)
                VB_AT(phi, n, i, j) = -VB_AT(phi, n, i, j);
    }
}

/* Γ_j = φ_jᵀ M r / φ_jᵀ M φ_j and m_eff = (φ_jᵀ M r)² / φ_jᵀ M φ_j, in O(n²)
 * for a diagonal M (lumped masses) and with one product M Φ otherwise. */
static int participation(const vb_system *sys, vb_modes *m, vb_error *err)
{
    size_t n = sys->n;
    int N = (int)n, diag = vb_util_is_diagonal(n, sys->M, 0);
    double *Mr = vb_malloc(n * sizeof *Mr), *MP = diag ? NULL : vb_malloc(n * n * sizeof *MP);
    if (!Mr || (!diag && !MP)) {
        free(Mr);
        free(MP);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    cblas_dgemv(CblasColMajor, CblasNoTrans, N, N, 1.0, sys->M, N, sys->r, 1, 0.0, Mr, 1);
    if (!diag)
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, sys->M, N, m->shape, N,
                    0.0, MP, N);
    for (size_t j = 0; j < n; j++) {
        const double *phi = &m->shape[j * n];
        double mj = 0;
        if (diag)
            for (size_t i = 0; i < n; i++)
                mj += phi[i] * VB_AT(sys->M, n, i, i) * phi[i];
        else
            mj = cblas_ddot(N, phi, 1, &MP[j * n], 1);
        double Lj = cblas_ddot(N, phi, 1, Mr, 1);
        m->participation[j] = Lj / mj;
        m->effective_mass[j] = Lj * Lj / mj;
    }
    m->total_mass = vb_system_total_mass(sys);
    free(Mr);
    free(MP);
    return VB_OK;
}

/* C̃ = Φᵀ C Φ (n×n) into out. */
static int modal_damping_of(const vb_system *sys, const double *phi, double *out, vb_error *err)
{
    int N = (int)sys->n;
    double *W = vb_malloc(sys->n * sys->n * sizeof *W);
    if (!W) return vb_error_set(err, VB_ENOMEM, "out of memory");
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, N, N, N, 1.0, sys->C, N, phi, N, 0.0, W,
                N);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, N, N, N, 1.0, phi, N, W, N, 0.0, out, N);
    free(W);
    return VB_OK;
}

static int is_classical(const double *Ct, size_t n)
{
    return vb_util_is_diagonal(n, Ct, 1e-10);
}

/* Fill mode j's damped values from its real or complex roots. */
static void set_damped(vb_modes *m, size_t j, double re, double im)
{
    double wn = hypot(re, im);
    m->damped_omega_n_rad_s[j] = wn;
    m->zeta[j] = wn > 0 ? -re / wn : 0;
    m->damped_freq_hz[j] = fabs(im) / VB_TWO_PI;
    m->damped_kind[j] = VB_DAMPED_UNDERDAMPED;
}

static void set_overdamped(vb_modes *m, size_t j, double s1, double s2)
{
    double wn = sqrt(s1 * s2);
    m->damped_omega_n_rad_s[j] = wn;
    m->zeta[j] = wn > 0 ? -(s1 + s2) / (2 * wn) : 0;
    m->damped_freq_hz[j] = 0;
    m->damped_kind[j] = VB_DAMPED_OVERDAMPED;
}

static void damped_classical(vb_modes *m, const double *Ct)
{
    size_t n = m->n;
    for (size_t j = 0; j < n; j++) {
        if (m->kind[j] != VB_MODE_ELASTIC) continue;
        double w = m->omega_rad_s[j], c = VB_AT(Ct, n, j, j);
        double z = c / (2 * w);
        if (z < 1)
            set_damped(m, j, -z * w, w * sqrt(1 - z * z));
        else
            set_overdamped(m, j, -w * (z - sqrt(z * z - 1)), -w * (z + sqrt(z * z - 1)));
    }
}

/* A candidate assignment of state-space root `root` to undamped mode `mode`,
 * weighted by the mode's share of the root's displacement part. */
typedef struct root_match {
    double weight;
    size_t root, mode;
} root_match;

#define VB_MATCHES_PER_ROOT 8

static int by_weight_desc(const void *a, const void *b)
{
    double wa = ((const root_match *)a)->weight, wb = ((const root_match *)b)->weight;
    return (wa < wb) - (wa > wb);
}

/* The VB_MATCHES_PER_ROOT elastic modes with the largest share of root k's
 * displacement part |v_i|² (columns k, k+1 hold Re and Im of a complex pair). */
static size_t root_candidates(const vb_modes *m, const double *V, size_t k, int pair,
                              root_match *out)
{
    size_t n = m->n, n2 = 2 * n, count = 0;
    double total = 0;
    for (size_t i = 0; i < n; i++) {
        double re = VB_AT(V, n2, i, k), im = pair ? VB_AT(V, n2, i, k + 1) : 0;
        total += re * re + im * im;
    }
    for (size_t i = 0; i < n; i++) {
        if (m->kind[i] != VB_MODE_ELASTIC) continue;
        double re = VB_AT(V, n2, i, k), im = pair ? VB_AT(V, n2, i, k + 1) : 0;
        root_match c = {total > 0 ? (re * re + im * im) / total : 0, k, i};
        size_t at = count < VB_MATCHES_PER_ROOT ? count++ : VB_MATCHES_PER_ROOT;
        if (at == VB_MATCHES_PER_ROOT && c.weight <= out[at - 1].weight) continue;
        if (at == VB_MATCHES_PER_ROOT) at--;
        while (at > 0 && out[at - 1].weight < c.weight)
            out[at] = out[at - 1], at--;
        out[at] = c;
    }
    return count;
}

/* How well dgeev resolves a root: its backward error makes each root uncertain
 * by about tol = 2 n eps |A|_1. A damping matrix many orders of magnitude above
 * the stiffness (a 1e20 N s/m damper beside 1e5 N/m) leaves the slow roots
 * below that: zero, or of the wrong sign, and ζ would be noise. */
typedef struct root_tol {
    double tol;
    int damping_dominates; /* |C̃|_1 > max λ: the noise in Re s comes from the damping */
} root_tol;

/* 1 when an elastic mode's root (re; a complex pair when pair) is resolved:
 * a real root clearly negative; a pair not growing beyond the noise, and
 * with Re s in the noise only when the noise is not the damping's. */
static int root_resolved(double re, int pair, const root_tol *t)
{
    if (!pair) return re < -t->tol;
    if (fabs(re) <= t->tol) return !t->damping_dominates;
    return re < 0;
}

/* Assign state-space roots (wr, wi; vectors V) to undamped elastic modes:
 * greedily, complex pairs before real roots and strongest share first, a
 * complex pair filling a mode, two real roots filling an overdamped one.
 * Modes of heavily non-proportional systems can share their dominant
 * component; the greedy matching still gives each root a distinct mode.
 * Roots of rigid and unstable modes stay unassigned. A root of an elastic
 * mode that is not resolved (root_resolved) is VB_ERANGE. */
static int assign_roots(vb_modes *m, const double *wr, const double *wi, const double *V,
                        const root_tol *rt, vb_error *err)
{
    size_t n = m->n, n2 = 2 * n, nc = 0;
    root_match *cand = vb_malloc(n2 * VB_MATCHES_PER_ROOT * sizeof *cand);
    int *slots = vb_malloc(n * sizeof *slots), *taken = vb_calloc(n2, sizeof *taken);
    double *first = vb_util_zeros(n);
    int status = VB_OK;
    if (!cand || !slots || !taken || !first) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory assigning damped modes");
        goto done;
    }
    for (size_t k = 0; k < n2; k++) {
        int pair = wi[k] != 0;
        nc += root_candidates(m, V, k, pair, cand + nc);
        if (pair) k++;
    }
    qsort(cand, nc, sizeof *cand, by_weight_desc);
    for (size_t j = 0; j < n; j++)
        slots[j] = 2;
    /* Pairs first: a real root taking half of a mode first would leave that
     * mode's complex pair, and so its oscillation, unassigned. */
    for (size_t c = 0; c < 2 * nc; c++) {
        size_t k = cand[c % nc].root, j = cand[c % nc].mode;
        int pair = wi[k] != 0;
        if (pair != (c < nc) || taken[k] || slots[j] < (pair ? 2 : 1)) continue;
        taken[k] = 1;
        if (!root_resolved(wr[k], pair, rt)) {
            status = vb_error_set(err, VB_ERANGE,
                                  "damped mode %zu is not resolved in double precision (root "
                                  "%g%+gi, uncertainty %g): the damping is too large beside the "
                                  "stiffness",
                                  j + 1, wr[k], pair ? wi[k] : 0.0, rt->tol);
            goto done;
        }
        if (pair) {
            slots[j] = 0;
            set_damped(m, j, wr[k], wi[k]);
        } else if (slots[j]-- == 2) {
            first[j] = wr[k];
        } else {
            set_overdamped(m, j, first[j], wr[k]);
        }
    }
done:
    free(cand);
    free(slots);
    free(taken);
    free(first);
    return status;
}

static int damped_state_space(vb_modes *m, const double *Ct, vb_error *err)
{
    size_t n = m->n, n2 = 2 * n;
    double *A = vb_util_zeros(n2 * n2), *V = vb_util_zeros(n2 * n2);
    double *wr = vb_util_zeros(n2), *wi = vb_util_zeros(n2);
    int status = VB_OK;
    if (!A || !V || !wr || !wi) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory for the %zu-state eigenproblem", n2);
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        VB_AT(A, n2, i, n + i) = 1.0;
        VB_AT(A, n2, n + i, i) = -m->lambda[i];
        for (size_t j = 0; j < n; j++)
            VB_AT(A, n2, n + i, n + j) = -VB_AT(Ct, n, i, j);
    }
    root_tol rt = {2.0 * (double)n2 * DBL_EPSILON *
                       LAPACKE_dlange(LAPACK_COL_MAJOR, '1', (lapack_int)n2, (lapack_int)n2, A,
                                      (lapack_int)n2),
                   0};
    double lmax = 0, cnorm = LAPACKE_dlange(LAPACK_COL_MAJOR, '1', (lapack_int)n, (lapack_int)n, Ct,
                                            (lapack_int)n);
    for (size_t i = 0; i < n; i++)
        lmax = fmax(lmax, fabs(m->lambda[i]));
    rt.damping_dominates = cnorm > lmax;
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', (lapack_int)n2, A, (lapack_int)n2,
                                    wr, wi, NULL, 1, V, (lapack_int)n2);
    if (info) {
        status =
            vb_error_set(err, VB_ELAPACK, "dgeev failed for the damped modes (info %d)", (int)info);
        goto done;
    }
    for (size_t k = 0; k < n2; k++)
        if (!isfinite(wr[k]) || !isfinite(wi[k])) {
            status = vb_error_set(err, VB_ELAPACK,
                                  "dgeev returned a non-finite root (%zu of %zu) for the damped "
                                  "modes",
                                  k + 1, n2);
            goto done;
        }
    for (size_t k = 0; k < n2 * n2; k++)
        if (!isfinite(V[k])) {
            status = vb_error_set(err, VB_ELAPACK,
                                  "dgeev returned a non-finite eigenvector for the damped modes");
            goto done;
        }
    status = assign_roots(m, wr, wi, V, &rt, err);
done:
    free(A);
    free(V);
    free(wr);
    free(wi);
    return status;
}

static int damped_modes(const vb_system *sys, vb_modes *m, vb_error *err)
{
    size_t n = m->n;
    m->damped_kind = vb_calloc(n, sizeof *m->damped_kind);
    m->zeta = vb_util_zeros(n);
    m->damped_omega_n_rad_s = vb_util_zeros(n);
    m->damped_freq_hz = vb_util_zeros(n);
    double *Ct = vb_util_zeros(n * n);
    int status = VB_OK;
    if (!m->damped_kind || !m->zeta || !m->damped_omega_n_rad_s || !m->damped_freq_hz || !Ct) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory");
        goto done;
    }
    m->damped = 1;
    for (size_t j = 0; j < n; j++)
        m->damped_kind[j] = VB_DAMPED_NOT_OSCILLATORY;
    if ((status = modal_damping_of(sys, m->shape, Ct, err))) goto done;
    m->proportional = is_classical(Ct, n);
    if (m->proportional)
        damped_classical(m, Ct);
    else
        status = damped_state_space(m, Ct, err);
done:
    free(Ct);
    return status;
}

int vb_modal_solve(const vb_system *sys, const vb_modal_opts *opts, vb_modes *modes, vb_error *err)
{
    vb_modal_opts o = opts ? *opts : vb_modal_opts_default();
    if (!sys || !modes || sys->n == 0)
        return vb_error_set(err, VB_EINVAL, "modal solve needs an assembled system");
    memset(modes, 0, sizeof *modes);
    size_t n = sys->n, nf = sys->n_full;
    int status = VB_OK;
    if (alloc_modes(modes, n, nf)) {
        status = vb_error_set(err, VB_ENOMEM, "out of memory for %zu modes", n);
        goto done;
    }
    if ((status = vb_eig_sym_solve(n, sys->M, sys->K, modes->lambda, modes->shape, err))) goto done;
    classify(modes, &o);
    normalise_signs(modes->shape, n);
    if (modes->shape_full != modes->shape)
        vb_system_expand(sys, n, modes->shape, modes->shape_full);
    if ((status = participation(sys, modes, err))) goto done;
    if (o.damped && sys->has_damping) status = damped_modes(sys, modes, err);
done:
    if (status) vb_modes_free(modes);
    return status;
}
