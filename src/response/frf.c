/*
 * frf.c: frequency response by direct solve or modal superposition, with
 * resonance refinement and half-power peaks (see vibra/frf.h).
 *
 * Every quantity has the form H(ω) = a0 + g(ω) wᵀ Z(ω)⁻¹ u: the plan holds
 * u, w, a0 and the workspaces, made once, so evaluating a frequency
 * allocates nothing.
 */
#include "base/enum_internal.h"
#include "vibra/response/frf.h"

#include <cblas.h>
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "response/frf_impl.h"
#include "vibra/model/system.h"
#include "base/util_internal.h"
#include "vibra/modal/modal.h"
#include "vibra/base/alloc.h"

vb_frf_opts vb_frf_opts_default(void)
{
    vb_frf_opts o = {.quantity = VB_FRF_RECEPTANCE,
                     .method = VB_FRF_DIRECT,
                     .from_hz = 0,
                     .to_hz = 0,
                     .points = 1000,
                     .log_spacing = 0,
                     .refine = 1};
    return o;
}

static const vb_enum_entry quantity_names[] = {
    {"receptance", VB_FRF_RECEPTANCE},
    {"mobility", VB_FRF_MOBILITY},
    {"accelerance", VB_FRF_ACCELERANCE},
    {"transmissibility", VB_FRF_TRANSMISSIBILITY},
    {"relative-transmissibility", VB_FRF_RELATIVE_TRANSMISSIBILITY},
    {"force-transmissibility", VB_FRF_FORCE_TRANSMISSIBILITY},
};

const char *vb_frf_quantity_name(vb_frf_quantity q)
{
    return vb_enum_name(quantity_names, VB_ENUM_COUNT(quantity_names), (int)q, "unknown");
}

int vb_frf_quantity_parse(const char *s, vb_frf_quantity *q, vb_error *err)
{
    int v;
    int st = vb_enum_parse(quantity_names, VB_ENUM_COUNT(quantity_names), s, "quantity", &v, err);
    if (st == VB_OK) *q = (vb_frf_quantity)v;
    return st;
}

static const vb_enum_entry method_names[] = {{"direct", VB_FRF_DIRECT}, {"modal", VB_FRF_MODAL}};

const char *vb_frf_method_name(vb_frf_method m)
{
    return vb_enum_name(method_names, VB_ENUM_COUNT(method_names), (int)m, "unknown");
}

int vb_frf_method_parse(const char *s, vb_frf_method *m, vb_error *err)
{
    int v;
    int st = vb_enum_parse(method_names, VB_ENUM_COUNT(method_names), s, "method", &v, err);
    if (st == VB_OK) *m = (vb_frf_method)v;
    return st;
}

void vb_frf_free(vb_frf *frf)
{
    if (!frf) return;
    free(frf->freq_hz);
    free(frf->re);
    free(frf->im);
    free(frf->peaks);
    memset(frf, 0, sizeof *frf);
}

void vb_frf_plan_free(vb_frf_plan *p)
{
    free(p->u);
    free(p->w);
    free(p->Z);
    free(p->x);
    free(p->ipiv);
    free(p->lambda);
    free(p->cr);
    free(p->wphi);
    free(p->phiu);
    memset(p, 0, sizeof *p);
}

/* Half bandwidth of M, C, K (largest |i − j| with a non-zero entry). */
static size_t bandwidth(const vb_system *sys)
{
    size_t n = sys->n, kd = 0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            size_t d = i > j ? i - j : j - i;
            if (d > kd && (VB_AT(sys->M, n, i, j) != 0 || VB_AT(sys->C, n, i, j) != 0 ||
                           VB_AT(sys->K, n, i, j) != 0))
                kd = d;
        }
    return kd;
}

/* u, w and a0 of the quantity (see the file comment). */
static int set_vectors(vb_frf_plan *p, long input, long output, vb_error *err)
{
    const vb_system *s = p->sys;
    size_t n = s->n, nf = s->n_full;
    vb_frf_quantity q = p->quantity;
    int base = q == VB_FRF_TRANSMISSIBILITY || q == VB_FRF_RELATIVE_TRANSMISSIBILITY;
    if (output < 0 || (size_t)output >= nf)
        return vb_error_set(err, VB_EINVAL, "output DOF index %ld out of range", output);
    if (!base && (input < 0 || (size_t)input >= nf))
        return vb_error_set(err, VB_EINVAL, "input DOF index %ld out of range", input);
    if (q == VB_FRF_FORCE_TRANSMISSIBILITY && vb_system_influence(s, input) == 0)
        return vb_error_set(err, VB_EINVAL, "force transmissibility needs a translational input");
    double *b = vb_util_zeros(n), *c = vb_util_zeros(n);
    if (!b || !c) {
        free(b), free(c);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    if (!base) vb_system_t_row(s, input, b);
    vb_system_t_row(s, output, c);
    for (size_t i = 0; i < n; i++) {
        double mr = 0;
        for (size_t j = 0; j < n; j++)
            mr += VB_AT(s->M, n, i, j) * s->r[j];
        p->u[i] = base ? mr : b[i];
        p->w[i] = q == VB_FRF_FORCE_TRANSMISSIBILITY ? mr : c[i];
    }
    free(b), free(c);
    p->a0 = q == VB_FRF_TRANSMISSIBILITY         ? vb_system_influence(s, output)
            : q == VB_FRF_FORCE_TRANSMISSIBILITY ? 1.0
                                                 : 0.0;
    return VB_OK;
}

/* Undamped modes and the modal projections of u, w and C (ΦᵀCΦ by two dgemm). */
static int modal_setup(vb_frf_plan *p, vb_error *err)
{
    const vb_system *s = p->sys;
    size_t n = s->n;
    int nn = (int)n;
    vb_modal_opts mo = vb_modal_opts_default();
    mo.damped = 0;
    vb_modes modes;
    int st = vb_modal_solve(s, &mo, &modes, err);
    if (st) return st;
    double *CP = vb_util_zeros(n * n), *G = vb_util_zeros(n * n);
    if (!CP || !G) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (st == VB_OK) {
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nn, nn, nn, 1.0, s->C, nn,
                    modes.shape, nn, 0.0, CP, nn);
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, nn, nn, nn, 1.0, modes.shape, nn, CP,
                    nn, 0.0, G, nn);
        cblas_dgemv(CblasColMajor, CblasTrans, nn, nn, 1.0, modes.shape, nn, p->u, 1, 0.0, p->phiu,
                    1);
        cblas_dgemv(CblasColMajor, CblasTrans, nn, nn, 1.0, modes.shape, nn, p->w, 1, 0.0, p->wphi,
                    1);
        for (size_t r = 0; r < n; r++) {
            p->lambda[r] = modes.kind[r] == VB_MODE_RIGID ? 0.0 : modes.lambda[r];
            p->cr[r] = G[r * n + r];
        }
        p->modal_exact = vb_util_is_diagonal(n, G, 1e-10);
    }
    free(CP);
    free(G);
    vb_modes_free(&modes);
    return st;
}

int vb_frf_plan_init(vb_frf_plan *p, const vb_system *sys, long input, long output,
                     const vb_frf_opts *opts, vb_error *err)
{
    memset(p, 0, sizeof *p);
    size_t n = sys->n;
    p->sys = sys;
    p->quantity = opts->quantity;
    p->method = opts->method;
    p->eta = sys->loss_factor;
    if ((unsigned)p->quantity > VB_FRF_FORCE_TRANSMISSIBILITY)
        return vb_error_set(err, VB_EINVAL, "unknown FRF quantity");
    p->kd = bandwidth(sys);
    p->banded = n > 4 && 3 * p->kd + 1 < n;
    p->ldab = p->banded ? 3 * p->kd + 1 : n;
    p->u = vb_util_zeros(n), p->w = vb_util_zeros(n);
    p->Z = vb_calloc(p->ldab * n, sizeof *p->Z);
    p->x = vb_calloc(n, sizeof *p->x);
    p->ipiv = vb_calloc(n, sizeof *p->ipiv);
    p->lambda = vb_util_zeros(n), p->cr = vb_util_zeros(n);
    p->wphi = vb_util_zeros(n), p->phiu = vb_util_zeros(n);
    if (!p->u || !p->w || !p->Z || !p->x || !p->ipiv || !p->lambda || !p->cr || !p->wphi ||
        !p->phiu) {
        vb_frf_plan_free(p);
        return vb_error_set(err, VB_ENOMEM, "out of memory for %zu DOFs", n);
    }
    int s = set_vectors(p, input, output, err);
    if (s == VB_OK && p->method == VB_FRF_MODAL) s = modal_setup(p, err);
    if (s) vb_frf_plan_free(p);
    return s;
}

/* Z(ω) into the plan's dense or band storage. */
static void build_z(vb_frf_plan *p, double w)
{
    const vb_system *s = p->sys;
    size_t n = s->n, kd = p->kd;
    double complex kf = 1.0 + I * p->eta;
    for (size_t j = 0; j < n; j++) {
        size_t i0 = p->banded ? (j > kd ? j - kd : 0) : 0;
        size_t i1 = p->banded ? (j + kd < n - 1 ? j + kd : n - 1) : n - 1;
        for (size_t i = i0; i <= i1; i++) {
            double complex z = VB_AT(s->K, n, i, j) * kf + I * w * VB_AT(s->C, n, i, j) -
                               w * w * VB_AT(s->M, n, i, j);
            if (p->banded)
                p->Z[(2 * kd + i - j) + j * p->ldab] = z;
            else
                p->Z[i + j * n] = z;
        }
    }
}

/* wᵀ Z⁻¹ u by a direct solve. */
static int direct(vb_frf_plan *p, double w, double complex *h)
{
    size_t n = p->sys->n;
    build_z(p, w);
    for (size_t i = 0; i < n; i++)
        p->x[i] = p->u[i];
    lapack_int info, nn = (lapack_int)n, kd = (lapack_int)p->kd;
    if (p->banded)
        info = LAPACKE_zgbsv_work(LAPACK_COL_MAJOR, nn, kd, kd, 1, p->Z, (lapack_int)p->ldab,
                                  p->ipiv, p->x, nn);
    else
        info = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, nn, 1, p->Z, nn, p->ipiv, p->x, nn);
    if (info > 0) return VB_ESINGULAR;
    if (info < 0) return VB_ELAPACK;
    double complex acc = 0;
    for (size_t i = 0; i < n; i++)
        acc += p->w[i] * p->x[i];
    *h = acc;
    return VB_OK;
}

static int modal(vb_frf_plan *p, double w, double complex *h)
{
    double complex acc = 0, kf = 1.0 + I * p->eta;
    for (size_t r = 0; r < p->sys->n; r++) {
        double complex d = p->lambda[r] * kf - w * w + I * w * p->cr[r];
        if (d == 0) return VB_ESINGULAR;
        acc += p->wphi[r] * p->phiu[r] / d;
    }
    *h = acc;
    return VB_OK;
}

int vb_frf_plan_eval(vb_frf_plan *p, double freq_hz, double complex *h)
{
    double w = VB_TWO_PI * freq_hz;
    double complex g = 0;
    int s = p->method == VB_FRF_MODAL ? modal(p, w, &g) : direct(p, w, &g);
    if (s) return s;
    switch (p->quantity) {
    case VB_FRF_RECEPTANCE:
        *h = g;
        break;
    case VB_FRF_MOBILITY:
        *h = I * w * g;
        break;
    case VB_FRF_ACCELERANCE:
        *h = -w * w * g;
        break;
    default:
        *h = p->a0 + w * w * g;
    }
    if (!isfinite(creal(*h)) || !isfinite(cimag(*h))) return VB_ESINGULAR; /* overflow */
    return VB_OK;
}

int vb_frf_eval(const vb_system *sys, long input, long output, const vb_frf_opts *opts, size_t n,
                const double *freq_hz, double *re, double *im, vb_error *err)
{
    vb_frf_opts def = vb_frf_opts_default();
    vb_frf_plan p;
    int s = vb_frf_plan_init(&p, sys, input, output, opts ? opts : &def, err);
    for (size_t k = 0; s == VB_OK && k < n; k++) {
        double complex h;
        if ((s = vb_frf_plan_eval(&p, freq_hz[k], &h)))
            vb_error_set(err, s, "Z(w) is singular at %.17g Hz (undamped resonance)", freq_hz[k]);
        re[k] = creal(h);
        im[k] = cimag(h);
    }
    if (p.u) vb_frf_plan_free(&p);
    return s;
}
