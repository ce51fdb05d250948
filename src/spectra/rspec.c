/*
 * rspec.c: elastic response spectra by the exact piecewise-linear recurrence
 * (vibra/rspec.h).
 *
 * Work is cut into tasks of up to RS_BLOCK oscillators (any damping) that
 * share an interpolation factor. A task steps its oscillators together in
 * chunks of whole vector registers (structure of arrays: states and running
 * maxima in registers, coefficients as memory operands), so the work per step
 * runs across oscillators without dependencies; tasks run on OpenMP threads.
 * Per step only the maxima asked for (vb_rspec_opts.quantities) are updated;
 * the step of each peak, when wanted, is found afterwards by replaying, for
 * that one oscillator, the RS_SEG-step segment in which the maximum last rose
 * (pass 2), with the same arithmetic, so the results are those of the plain
 * one-oscillator loop bit for bit (tests/spectra/test_rspec.c checks this for
 * every kernel copy). Interpolated copies of the record are made once per
 * factor before the parallel loop.
 *
 * Kernel copies: one per instruction set, each with vectors exactly as wide as
 * its registers (a wider vector type is split by the compiler into register
 * pairs and, with 16 registers, spilled to the stack: the x86-64-v3 clone of
 * 64-byte vectors ran at 8.7 ns per oscillator-step on Zen 3, slower than a
 * scalar loop). They are chosen per call (opts.isa, else VIBRA_ISA, else the
 * fastest the CPU runs, by __builtin_cpu_supports); x86 code and target
 * attributes are only compiled on x86-64. The whole build uses
 * -ffp-contract=off, so no copy fuses a multiply and an add.
 */
#include "vibra/spectra/rspec.h"
#include "vibra/base/alloc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "response/sdof_step_internal.h"
#include "base/util_internal.h"
#include "spectra/rspec_simd_impl.h"

#define RS_BLOCK       32 /* oscillators per task; every chunk width divides it */
#define RS_NC_MAX      4  /* at most this many vectors per chunk */
#define RS_SEG         64 /* steps per segment of the peak-time search */
#define RS_MAX_FACTORS 24
#define RS_MAX_FACTOR  256 /* largest interpolation factor accepted */
/* Below this many oscillator steps (samples x oscillators, ~0.5 ms of the
 * vector kernel) one thread is faster: starting and parking a team costs
 * more than it saves, and batches run many small records side by side. */
#define RS_PARALLEL_MIN_STEPS (1u << 22)

static const double default_damping[1] = {0.05};

vb_rspec_opts vb_rspec_opts_default(void)
{
    vb_rspec_opts o = {.n_damping = 1,
                       .damping = default_damping,
                       .n_periods = 0,
                       .period_s = NULL,
                       .max_dt_ratio = 0.1,
                       .threads = 0,
                       .quantities = VB_RSPEC_ALL,
                       .isa = VB_RSPEC_ISA_AUTO};
    return o;
}

int vb_rspec_periods_log(double t0, double t1, size_t n, double *out, vb_error *err)
{
    if (!(t0 > 0) || !(t1 > t0) || !isfinite(t1) || n < 2)
        return vb_error_set(err, VB_EINVAL, "periods: need 0 < first < last and n >= 2");
    double r = log(t1 / t0) / (double)(n - 1);
    for (size_t i = 0; i < n; i++)
        out[i] = t0 * exp(r * (double)i);
    out[n - 1] = t1;
    return VB_OK;
}

/* One task: oscillators j[0..nb) (entries d·n_periods + p of the result, any
 * damping) that share the interpolation factor 2^factor_slot. */
typedef struct rs_task {
    size_t nb, factor_slot;
    size_t j[RS_BLOCK];
} rs_task;

typedef struct rs_peaks {
    double sd[RS_BLOCK], sv[RS_BLOCK], sa[RS_BLOCK];
    double isd[RS_BLOCK], isv[RS_BLOCK], isa[RS_BLOCK];
} rs_peaks;

/* Where the running maximum of one response quantity last rose: the first
 * step s of that segment, the state (u, v) at step s and the maximum before
 * the segment, per lane. Replaying the segment from there gives the step of
 * the peak exactly, as the recurrence is deterministic. */
typedef struct rs_mark {
    double s[RS_BLOCK], u[RS_BLOCK], v[RS_BLOCK], m[RS_BLOCK];
} rs_mark;

/* A task's coefficients, structure of arrays; lanes past the task's
 * oscillators are zero (they stay at rest). Aligned for whole-register loads. */
typedef struct rs_soa {
    _Alignas(64) double a11[RS_BLOCK];
    double a12[RS_BLOCK], a21[RS_BLOCK], a22[RS_BLOCK];
    double b11[RS_BLOCK], b12[RS_BLOCK], b21[RS_BLOCK], b22[RS_BLOCK];
    double w2[RS_BLOCK], c2[RS_BLOCK];
} rs_soa;

/* The maxima pass 1 keeps (a bit per quantity: |u|, |v|, |a|). */
#define RS_TRACK_U   1u
#define RS_TRACK_V   2u
#define RS_TRACK_A   4u
#define RS_TRACK_ALL 7u

static inline void mark_rise(rs_mark *mk, size_t off, size_t w, const double *now,
                             const double *before, size_t s, const double *u0, const double *v0)
{
    double *ms = mk->s + off, *mu = mk->u + off, *mv = mk->v + off, *mm = mk->m + off;
    VB_OMP("omp simd")
    for (size_t k = 0; k < w; k++) { /* branch-free: rises are unpredictable */
        int up = now[k] > before[k];
        ms[k] = up ? (double)s : ms[k];
        mu[k] = up ? u0[k] : mu[k];
        mv[k] = up ? v0[k] : mv[k];
        mm[k] = up ? before[k] : mm[k];
    }
}

typedef void rs_kernel(size_t n, const double *ag, const rs_soa *cf, size_t nb, unsigned track,
                       unsigned marks, rs_peaks *pk, rs_mark mk[3]);

#if defined(__GNUC__) && !defined(__clang__)
#define RS_UNROLL _Pragma("GCC unroll 8")
#else
#define RS_UNROLL
#endif

/* Pass 1 steps the lanes of a task in chunks of whole vectors and keeps
 * only the running maxima asked for (no peak-time bookkeeping per step);
 * every RS_SEG steps it notes, per lane and quantity whose time is wanted,
 * whether the maximum rose in the segment (rs_mark). One copy per
 * instruction set, each with vectors of its own register width:
 *   generic   GCC/Clang vector extensions, 2 doubles (NEON on aarch64;
 *             SSE2 on x86-64), maxima by compare and blend; every target
 *   baseline  x86-64 SSE2, 2 doubles, maxpd
 *   avx2      x86-64 AVX2, 4 doubles, vmaxpd
 *   avx512    x86-64 AVX-512F, 8 doubles, vmaxpd
 * picked at run time (vb_rspec_opts.isa, VIBRA_ISA, the CPU). Chunks are
 * RS_NC_* vectors: enough independent ones to hide the dependency chain of
 * a step (a multiply and three adds, ~9-12 cycles, against ~5 cycles of
 * issue per vector), few enough that nothing of the state spills. With all
 * quantities a vector holds five values (u, v and three maxima): two vectors
 * in the 16 registers of SSE2 and AVX2, four in the 32 of AVX-512, and the
 * inner loops of the baseline, AVX2 and AVX-512 copies then store nothing
 * to the stack (checked in the object code; four vectors on 16 registers keep
 * some maxima in L1 and measured the same on Zen 5). The generic copy has
 * four, for the 32 registers of aarch64; its blends need temporaries and keep
 * a few in L1 on x86-64 with two or four (four measured a little faster),
 * where it only runs when forced. With |u| alone (three values) four vectors everywhere, as the
 * SD-only limit of bench/bench_rspec measures best. A chunk width divides
 * RS_BLOCK, so only a task's idle lanes are wasted. Measured with
 * bench/bench_rspec on AMD EPYC (Zen 5); docs/rspec.md has the figures. */
#define RS_SUFFIX generic
#define RS_ATTR
#define RS_VEC      rs_v2
#define RS_IVEC     rs_i2
#define RS_NC_SD    4
#define RS_NC_ALL   4
#define V_MAX(x, m) RS_MAX2_BLEND(x, m)
#include "spectra/rspec_kernel_impl.h"

#ifdef RS_X86
#define RS_SUFFIX baseline
#define RS_ATTR
#define RS_VEC      rs_v2
#define RS_IVEC     rs_i2
#define RS_NC_SD    4
#define RS_NC_ALL   2
#define V_MAX(x, m) RS_MAX2(x, m)
#include "spectra/rspec_kernel_impl.h"

#define RS_SUFFIX   avx2
#define RS_ATTR     __attribute__((target("avx2")))
#define RS_VEC      rs_v4
#define RS_IVEC     rs_i4
#define RS_NC_SD    4
#define RS_NC_ALL   2
#define V_MAX(x, m) RS_MAX4(x, m)
#include "spectra/rspec_kernel_impl.h"

#define RS_SUFFIX   avx512
#define RS_ATTR     __attribute__((target("avx512f")))
#define RS_VEC      rs_v8
#define RS_IVEC     rs_i8
#define RS_NC_SD    4
#define RS_NC_ALL   4
#define V_MAX(x, m) RS_MAX8(x, m)
#include "spectra/rspec_kernel_impl.h"
#endif

static rs_kernel *const kernels[] = {
    [VB_RSPEC_ISA_GENERIC] = kernel_generic,
#ifdef RS_X86
    [VB_RSPEC_ISA_BASELINE] = kernel_baseline,
    [VB_RSPEC_ISA_AVX2] = kernel_avx2,
    [VB_RSPEC_ISA_AVX512] = kernel_avx512,
#endif
};

static const char *const isa_names[] = {[VB_RSPEC_ISA_AUTO] = "auto",
                                        [VB_RSPEC_ISA_GENERIC] = "generic",
                                        [VB_RSPEC_ISA_BASELINE] = "baseline",
                                        [VB_RSPEC_ISA_AVX2] = "avx2",
                                        [VB_RSPEC_ISA_AVX512] = "avx512"};
#define RS_N_ISA (sizeof isa_names / sizeof isa_names[0])

const char *vb_rspec_isa_name(vb_rspec_isa isa)
{
    return (unsigned)isa < RS_N_ISA ? isa_names[isa] : "?";
}

int vb_rspec_isa_supported(vb_rspec_isa isa)
{
    switch (isa) {
    case VB_RSPEC_ISA_GENERIC:
        return 1;
#ifdef RS_X86
    case VB_RSPEC_ISA_BASELINE:
        return 1;
    case VB_RSPEC_ISA_AVX2:
        return __builtin_cpu_supports("avx2") != 0;
    case VB_RSPEC_ISA_AVX512:
        return __builtin_cpu_supports("avx512f") != 0;
#endif
    default:
        return 0;
    }
}

vb_rspec_isa vb_rspec_isa_best(void)
{
    vb_rspec_isa best = VB_RSPEC_ISA_GENERIC;
    for (unsigned i = VB_RSPEC_ISA_BASELINE; i < RS_N_ISA; i++)
        if (vb_rspec_isa_supported((vb_rspec_isa)i)) best = (vb_rspec_isa)i;
    return best;
}

int vb_rspec_isa_auto(vb_rspec_isa *isa, vb_error *err)
{
    const char *e = getenv("VIBRA_ISA");
    *isa = vb_rspec_isa_best();
    if (!e || !*e || strcmp(e, "auto") == 0) return VB_OK;
    for (unsigned i = VB_RSPEC_ISA_GENERIC; i < RS_N_ISA; i++)
        if (strcmp(e, isa_names[i]) == 0) {
            if (!vb_rspec_isa_supported((vb_rspec_isa)i))
                return vb_error_set(err, VB_EINVAL,
                                    "VIBRA_ISA=%s: this CPU or build cannot run it; using %s", e,
                                    isa_names[*isa]);
            *isa = (vb_rspec_isa)i;
            return VB_OK;
        }
    return vb_error_set(err, VB_EINVAL,
                        "VIBRA_ISA=%s: not one of auto, generic, baseline, avx2, avx512; using %s",
                        e, isa_names[*isa]);
}

/* Pass 2 for lane k: re-run the segment marked for quantity q (0 |u|, 1 |v|,
 * 2 |a|) with the same arithmetic and the original rule (strictly greater
 * than the running maximum), and set the step of the peak, t[r], of q and of
 * every later quantity r marked in the same segment (one run serves them). */
static void replay(size_t n, const double *ag, const rs_soa *cf, size_t k, int q,
                   const rs_mark mk[3], int done[3], double t[3])
{
    size_t s = (size_t)mk[q].s[k], e = s + RS_SEG < n - 1 ? s + RS_SEG : n - 1;
    double u = mk[q].u[k], v = mk[q].v[k], m[3];
    int on[3] = {0};
    for (int r = q; r < 3; r++)
        if (!done[r] && mk[r].s[k] == mk[q].s[k]) on[r] = done[r] = 1, m[r] = mk[r].m[k], t[r] = 0;
    for (size_t i = s; i < e; i++) {
        const double f0 = -ag[i], f1 = -ag[i + 1];
        double un = cf->a11[k] * u + cf->a12[k] * v + cf->b11[k] * f0 + cf->b12[k] * f1;
        double vn = cf->a21[k] * u + cf->a22[k] * v + cf->b21[k] * f0 + cf->b22[k] * f1;
        u = un, v = vn;
        double x[3] = {fabs(un), fabs(vn), fabs(cf->w2[k] * un + cf->c2[k] * vn)};
        for (int r = q; r < 3; r++)
            if (on[r] && x[r] > m[r]) m[r] = x[r], t[r] = (double)(i + 1);
    }
}

static void peak_times(size_t n, const double *ag, const rs_soa *cf, size_t nb, unsigned marks,
                       const rs_mark mk[3], rs_peaks *pk)
{
    for (size_t k = 0; k < nb; k++) {
        double t[3] = {0, 0, 0};
        int done[3] = {!(marks & RS_TRACK_U) || !(pk->sd[k] > 0),
                       !(marks & RS_TRACK_V) || !(pk->sv[k] > 0),
                       !(marks & RS_TRACK_A) || !(pk->sa[k] > 0)};
        for (int q = 0; q < 3; q++)
            if (!done[q]) replay(n, ag, cf, k, q, mk, done, t);
        pk->isd[k] = t[0], pk->isv[k] = t[1], pk->isa[k] = t[2];
    }
}

/* The maxima pass 1 must keep, and those whose peak times are wanted. */
static unsigned track_of(unsigned q)
{
    return ((q & (VB_RSPEC_SD | VB_RSPEC_PSV | VB_RSPEC_PSA | VB_RSPEC_T_SD)) ? RS_TRACK_U : 0) |
           ((q & (VB_RSPEC_SV | VB_RSPEC_T_SV)) ? RS_TRACK_V : 0) |
           ((q & (VB_RSPEC_SA | VB_RSPEC_T_SA)) ? RS_TRACK_A : 0);
}

static unsigned marks_of(unsigned q)
{
    return ((q & VB_RSPEC_T_SD) ? RS_TRACK_U : 0) | ((q & VB_RSPEC_T_SV) ? RS_TRACK_V : 0) |
           ((q & VB_RSPEC_T_SA) ? RS_TRACK_A : 0);
}

static void put(double *out, size_t j, double x)
{
    if (out) out[j] = x;
}

static void run_task(const rs_task *t, size_t n, const double *ag, double dt, rs_kernel *kernel,
                     vb_rspec *rs)
{
    rs_soa cf;
    memset(&cf, 0, sizeof cf);
    for (size_t k = 0; k < t->nb; k++) {
        double z = rs->damping[t->j[k] / rs->n_periods];
        double w = VB_TWO_PI / rs->period_s[t->j[k] % rs->n_periods];
        vb_pl_coeffs c;
        vb_sdof_pl_coeffs(w, z, dt, &c);
        cf.a11[k] = c.a11, cf.a12[k] = c.a12, cf.a21[k] = c.a21, cf.a22[k] = c.a22;
        cf.b11[k] = c.b11, cf.b12[k] = c.b12, cf.b21[k] = c.b21, cf.b22[k] = c.b22;
        cf.w2[k] = w * w;
        cf.c2[k] = 2 * z * w;
    }
    rs_peaks pk;
    rs_mark mk[3];
    unsigned track = track_of(rs->quantities), marks = marks_of(rs->quantities);
    memset(mk, 0, sizeof mk);
    kernel(n, ag, &cf, t->nb, track, marks, &pk, mk);
    if (marks) peak_times(n, ag, &cf, t->nb, marks, mk, &pk);
    for (size_t k = 0; k < t->nb; k++) {
        size_t j = t->j[k];
        put(rs->sd_m, j, pk.sd[k]);
        put(rs->sv_m_s, j, pk.sv[k]);
        put(rs->sa_m_s2, j, pk.sa[k]);
        put(rs->psv_m_s, j, sqrt(cf.w2[k]) * pk.sd[k]);
        put(rs->psa_m_s2, j, cf.w2[k] * pk.sd[k]);
        put(rs->t_sd_s, j, pk.isd[k] * dt);
        put(rs->t_sv_s, j, pk.isv[k] * dt);
        put(rs->t_sa_s, j, pk.isa[k] * dt);
    }
}

static int check_opts(const vb_rspec_opts *o, size_t n, double dt, vb_error *err)
{
    if (n < 2 || !(dt > 0) || !isfinite(dt))
        return vb_error_set(err, VB_EINVAL, "record: need n >= 2 samples and dt > 0");
    if (o->n_damping < 1 || !o->damping)
        return vb_error_set(err, VB_EINVAL, "damping: give at least one ratio");
    for (size_t i = 0; i < o->n_damping; i++)
        if (!(o->damping[i] >= 0 && o->damping[i] < 1))
            return vb_error_set(err, VB_EINVAL, "damping: ratio %g is not in [0, 1)",
                                o->damping[i]);
    for (size_t i = 0; o->period_s && i < o->n_periods; i++)
        if (!(o->period_s[i] > 0) || !isfinite(o->period_s[i]))
            return vb_error_set(err, VB_EINVAL, "periods: %g is not a positive period",
                                o->period_s[i]);
    if (!(o->max_dt_ratio > 0))
        return vb_error_set(err, VB_EINVAL, "max_dt_ratio must be positive");
    if (!o->quantities || (o->quantities & ~(unsigned)VB_RSPEC_ALL))
        return vb_error_set(err, VB_EINVAL, "quantities: give a non-empty set of VB_RSPEC_* bits");
    if ((unsigned)o->isa >= RS_N_ISA)
        return vb_error_set(err, VB_EINVAL, "isa: %d is not a vb_rspec_isa", (int)o->isa);
    if (o->isa != VB_RSPEC_ISA_AUTO && !vb_rspec_isa_supported(o->isa))
        return vb_error_set(err, VB_EINVAL, "isa: this CPU or build cannot run the %s path",
                            vb_rspec_isa_name(o->isa));
    return VB_OK;
}

static int alloc(vb_rspec *rs, const vb_rspec_opts *o, vb_error *err)
{
    size_t nd = o->n_damping, np = o->period_s ? o->n_periods : 200, m = nd * np;
    memset(rs, 0, sizeof *rs);
    rs->n_damping = nd;
    rs->n_periods = np;
    rs->damping = vb_util_zeros(nd);
    rs->period_s = vb_util_zeros(np);
    rs->quantities = o->quantities;
    /* in the order of the VB_RSPEC_* bits */
    double **arrays[] = {&rs->sd_m,     &rs->sv_m_s, &rs->sa_m_s2, &rs->psv_m_s,
                         &rs->psa_m_s2, &rs->t_sd_s, &rs->t_sv_s,  &rs->t_sa_s};
    int bad = !rs->damping || !rs->period_s;
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++)
        if (o->quantities & (1u << i)) bad |= !(*arrays[i] = vb_util_zeros(m));
    rs->resample = vb_calloc(np, sizeof *rs->resample);
    if (bad || !rs->resample) {
        vb_rspec_free(rs);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the spectrum");
    }
    memcpy(rs->damping, o->damping, nd * sizeof(double));
    if (o->period_s)
        memcpy(rs->period_s, o->period_s, np * sizeof(double));
    else
        vb_rspec_periods_log(0.01, 10.0, np, rs->period_s, NULL);
    return VB_OK;
}

/* Power-of-two factor that brings dt under ratio·T. */
static unsigned factor_for(double dt, double period, double ratio)
{
    unsigned f = 1;
    while (dt / f > ratio * period && f < (1u << (RS_MAX_FACTORS - 1)))
        f *= 2;
    return f;
}

static unsigned slot_of(unsigned f)
{
    unsigned s = 0;
    while ((1u << s) < f)
        s++;
    return s;
}

/* Interpolated records, one per factor in use (slot s holds factor 2^s).
 * One FFT interpolation at the largest factor F; a smaller factor f takes
 * every (F/f)-th sample of it, which is the same band-limited signal. */
static int make_records(size_t n, const double *ag, const vb_rspec *rs, double **rec, vb_error *err)
{
    unsigned top = 0;
    for (size_t p = 0; p < rs->n_periods; p++)
        if (slot_of(rs->resample[p]) > top) top = slot_of(rs->resample[p]);
    if (top == 0) return VB_OK;
    size_t F = (size_t)1 << top;
    if (!(rec[top] = vb_malloc(sizeof(double) * (F * (n - 1) + 1))) ||
        vb_resample_up(n, ag, F, rec[top]))
        return vb_error_set(err, VB_ENOMEM, "out of memory interpolating the record");
    for (size_t p = 0; p < rs->n_periods; p++) {
        unsigned s = slot_of(rs->resample[p]);
        if (s == 0 || rec[s]) continue;
        size_t f = (size_t)1 << s, step = F / f, m = f * (n - 1) + 1;
        if (!(rec[s] = vb_malloc(sizeof(double) * m)))
            return vb_error_set(err, VB_ENOMEM, "out of memory interpolating the record");
        for (size_t i = 0; i < m; i++)
            rec[s][i] = rec[top][i * step];
    }
    return VB_OK;
}

/* Group the oscillators (all dampings) by factor into tasks of at most
 * RS_BLOCK, so that only the last task of each factor has idle lanes. */
static rs_task *make_tasks(const vb_rspec *rs, size_t *ntasks)
{
    size_t np = rs->n_periods, m = rs->n_damping * np, cap = m / RS_BLOCK + RS_MAX_FACTORS, nt = 0;
    rs_task *t = vb_malloc(cap * sizeof *t);
    if (!t) return NULL;
    for (unsigned s = 0; s < RS_MAX_FACTORS; s++) {
        rs_task *cur = NULL;
        for (size_t j = 0; j < m; j++) {
            if (slot_of(rs->resample[j % np]) != s) continue;
            if (!cur || cur->nb == RS_BLOCK) {
                cur = &t[nt++];
                cur->nb = 0;
                cur->factor_slot = s;
            }
            cur->j[cur->nb++] = j;
        }
    }
    *ntasks = nt;
    return t;
}

int vb_rspec_solve(size_t n, double dt, const double *ag, const vb_rspec_opts *opts, vb_rspec *rs,
                   vb_error *err)
{
    vb_rspec_opts o = opts ? *opts : vb_rspec_opts_default();
    memset(rs, 0, sizeof *rs);
    int s = check_opts(&o, n, dt, err);
    if (s || (s = alloc(rs, &o, err))) return s;
    rs->isa = o.isa;
    if (rs->isa == VB_RSPEC_ISA_AUTO) vb_rspec_isa_auto(&rs->isa, NULL); /* falls back */
    rs_kernel *kernel = kernels[rs->isa];
    for (size_t p = 0; p < rs->n_periods; p++) {
        rs->resample[p] = factor_for(dt, rs->period_s[p], o.max_dt_ratio);
        if (rs->resample[p] > RS_MAX_FACTOR) {
            double T = rs->period_s[p];
            vb_rspec_free(rs);
            return vb_error_set(err, VB_EINVAL,
                                "periods: %g s is too short for dt = %g s (interpolation by more "
                                "than %d); raise max_dt_ratio or drop the period",
                                T, dt, RS_MAX_FACTOR);
        }
    }
    double *rec[RS_MAX_FACTORS] = {0}; /* owned interpolated copies, slot 0 unused */
    size_t ntasks = 0;
    rs_task *tasks = NULL;
    s = make_records(n, ag, rs, rec, err);
    if (!s && !(tasks = make_tasks(rs, &ntasks)))
        s = vb_error_set(err, VB_ENOMEM, "out of memory for the tasks");
    if (!s) {
        int nth = 1;
#ifdef _OPENMP
        nth = o.threads > 0 ? o.threads : omp_get_max_threads();
        size_t steps = 0;
        for (size_t i = 0; i < ntasks; i++)
            steps += (((size_t)1 << tasks[i].factor_slot) * (n - 1) + 1) * RS_BLOCK;
        if (o.threads <= 0 && steps < RS_PARALLEL_MIN_STEPS) nth = 1;
#endif
        (void)nth;
        VB_OMP("omp parallel for schedule(dynamic, 1) num_threads(nth)")
        for (size_t i = 0; i < ntasks; i++) {
            size_t slot = tasks[i].factor_slot, f = (size_t)1 << slot;
            const double *x = slot ? rec[slot] : ag;
            run_task(&tasks[i], f * (n - 1) + 1, x, dt / (double)f, kernel, rs);
        }
    }
    for (unsigned k = 1; k < RS_MAX_FACTORS; k++)
        free(rec[k]);
    free(tasks);
    if (s) vb_rspec_free(rs);
    return s;
}

void vb_rspec_free(vb_rspec *rs)
{
    if (!rs) return;
    free(rs->damping);
    free(rs->period_s);
    free(rs->sd_m);
    free(rs->sv_m_s);
    free(rs->sa_m_s2);
    free(rs->psv_m_s);
    free(rs->psa_m_s2);
    free(rs->t_sd_s);
    free(rs->t_sv_s);
    free(rs->t_sa_s);
    free(rs->resample);
    memset(rs, 0, sizeof *rs);
}
