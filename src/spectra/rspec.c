/*
 * rspec.c: elastic response spectra by the exact piecewise-linear recurrence
 * (vibra/rspec.h).
 *
 * Work is cut into tasks of up to RS_BLOCK oscillators that share a damping
 * ratio and an interpolation factor. A task keeps its oscillators' states,
 * coefficients and running maxima in vector registers (structure of arrays)
 * and steps them together, so the work per step runs across oscillators
 * without dependencies; tasks run on OpenMP threads. Per step only the maxima
 * are updated; the step of each peak is found afterwards by replaying, for
 * that one oscillator, the RS_SEG-step segment in which the maximum last rose
 * (pass 2), with the same arithmetic, so the results are those of the plain
 * one-oscillator loop bit for bit (tests/test_rspec.c checks this).
 * Interpolated copies of the record are made once per factor before the
 * parallel loop.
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

#define RS_BLOCK       16 /* oscillators per task: two 8-wide vectors */
#define RS_SEG         64 /* steps per segment of the peak-time search */
#define RS_MAX_FACTORS 24
#define RS_MAX_FACTOR  256 /* largest interpolation factor accepted */

static const double default_damping[1] = {0.05};

vb_rspec_opts vb_rspec_opts_default(void)
{
    vb_rspec_opts o = {.n_damping = 1,
                       .damping = default_damping,
                       .n_periods = 0,
                       .period_s = NULL,
                       .max_dt_ratio = 0.1,
                       .threads = 0};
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

/* One task: oscillators idx[0..nb) of damping d, run on record ag (n samples, step dt). */
typedef struct rs_task {
    size_t d, nb, factor_slot;
    size_t idx[RS_BLOCK];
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

/* Pass 1 steps all RS_BLOCK lanes (unused lanes have zero coefficients and
 * stay at rest) and keeps only the running maxima of |u|, |v| and |a| (no
 * peak-time bookkeeping per step); every RS_SEG steps it notes, per lane and
 * quantity, whether the maximum rose in the segment (rs_mark). On x86-64
 * with GCC there are AVX-512, AVX2 and baseline copies, picked at run time
 * (rspec.c is built with -fno-trapping-math so that the compiler may
 * if-convert mark_rise). The arithmetic (order of operations; no contraction,
 * as -std=c11 implies) is that of replay. Measured by bench/bench_rspec on
 * the shared build machine (AMD EPYC, Zen 5, AVX-512), one thread: 0.53 ns per
 * oscillator-step with per-step peak times in local arrays, 0.34 ns now. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && __GNUC__ >= 12 &&           \
    defined(__linux__)
#define RS_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#define RS_X86_AVX512
#include <immintrin.h>
#else
#define RS_CLONES
#endif
typedef struct rs_soa {
    double a11[RS_BLOCK], a12[RS_BLOCK], a21[RS_BLOCK], a22[RS_BLOCK];
    double b11[RS_BLOCK], b12[RS_BLOCK], b21[RS_BLOCK], b22[RS_BLOCK];
    double w2[RS_BLOCK], c2[RS_BLOCK];
} rs_soa;

static inline void mark_rise(rs_mark *mk, const double *now, const double *before, double s,
                             const double *u0, const double *v0)
{
    VB_OMP("omp simd")
    for (size_t k = 0; k < RS_BLOCK; k++) {
        int up = now[k] > before[k];
        mk->s[k] = up ? s : mk->s[k];
        mk->u[k] = up ? u0[k] : mk->u[k];
        mk->v[k] = up ? v0[k] : mk->v[k];
        mk->m[k] = up ? before[k] : mk->m[k];
    }
}

/* GCC/Clang vector extensions: eight doubles, split by the compiler into
 * whatever the clone's registers hold. V_MAX (defined below per copy) is
 * x > m ? x : m per lane, the rule of the scalar replay (a NaN never becomes
 * the maximum); vmaxpd(x, m) is exactly that. */
typedef double rs_v __attribute__((vector_size(64)));
typedef long long rs_i __attribute__((vector_size(64)));
#define RS_VL    (64 / sizeof(double))
#define RS_NV    (RS_BLOCK / RS_VL)
#define V_ABS(x) ((rs_v)((rs_i)(x)&0x7fffffffffffffffLL))

/* Portable copy (on x86-64 with GCC: AVX2 and baseline clones picked at
 * load time) and, where GCC can target it, an AVX-512 copy whose maxima are
 * single max instructions (the portable compare-and-blend is 0.37 ns per
 * oscillator-step against 0.32 with vmaxpd, same bench); kernel() picks. */
#define RS_KERNEL_NAME kernel_vec
#define RS_KERNEL_ATTR RS_CLONES
#define V_MAX(x, m)    ((rs_v)(((rs_i)((x) > (m)) & (rs_i)(x)) | (~(rs_i)((x) > (m)) & (rs_i)(m))))
#include "spectra/rspec_kernel_impl.h"

#ifdef RS_X86_AVX512
#define RS_KERNEL_NAME kernel_avx512
#define RS_KERNEL_ATTR __attribute__((target("avx512f")))
#define V_MAX(x, m)    ((rs_v)_mm512_max_pd((__m512d)(x), (__m512d)(m)))
#include "spectra/rspec_kernel_impl.h"
#endif

static void kernel(size_t n, const double *ag, const rs_soa *cf, rs_peaks *pk, rs_mark mk[3])
{
#ifdef RS_X86_AVX512
    if (__builtin_cpu_supports("avx512f")) {
        kernel_avx512(n, ag, cf, pk, mk);
        return;
    }
#endif
    kernel_vec(n, ag, cf, pk, mk);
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

static void peak_times(size_t n, const double *ag, const rs_soa *cf, size_t nb, const rs_mark mk[3],
                       rs_peaks *pk)
{
    for (size_t k = 0; k < nb; k++) {
        double t[3] = {0, 0, 0};
        int done[3] = {!(pk->sd[k] > 0), !(pk->sv[k] > 0), !(pk->sa[k] > 0)};
        for (int q = 0; q < 3; q++)
            if (!done[q]) replay(n, ag, cf, k, q, mk, done, t);
        pk->isd[k] = t[0], pk->isv[k] = t[1], pk->isa[k] = t[2];
    }
}

static void run_task(const rs_task *t, size_t n, const double *ag, double dt, vb_rspec *rs)
{
    rs_soa cf;
    memset(&cf, 0, sizeof cf);
    double z = rs->damping[t->d];
    for (size_t k = 0; k < t->nb; k++) {
        double w = VB_TWO_PI / rs->period_s[t->idx[k]];
        vb_pl_coeffs c;
        vb_sdof_pl_coeffs(w, z, dt, &c);
        cf.a11[k] = c.a11, cf.a12[k] = c.a12, cf.a21[k] = c.a21, cf.a22[k] = c.a22;
        cf.b11[k] = c.b11, cf.b12[k] = c.b12, cf.b21[k] = c.b21, cf.b22[k] = c.b22;
        cf.w2[k] = w * w;
        cf.c2[k] = 2 * z * w;
    }
    rs_peaks pk;
    rs_mark mk[3];
    kernel(n, ag, &cf, &pk, mk);
    peak_times(n, ag, &cf, t->nb, mk, &pk);
    for (size_t k = 0; k < t->nb; k++) {
        size_t j = t->d * rs->n_periods + t->idx[k];
        double w = sqrt(cf.w2[k]);
        rs->sd_m[j] = pk.sd[k];
        rs->sv_m_s[j] = pk.sv[k];
        rs->sa_m_s2[j] = pk.sa[k];
        rs->psv_m_s[j] = w * pk.sd[k];
        rs->psa_m_s2[j] = cf.w2[k] * pk.sd[k];
        rs->t_sd_s[j] = pk.isd[k] * dt;
        rs->t_sv_s[j] = pk.isv[k] * dt;
        rs->t_sa_s[j] = pk.isa[k] * dt;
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
    double **arrays[] = {&rs->sd_m,     &rs->sv_m_s, &rs->sa_m_s2, &rs->psv_m_s,
                         &rs->psa_m_s2, &rs->t_sd_s, &rs->t_sv_s,  &rs->t_sa_s};
    int bad = !rs->damping || !rs->period_s;
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++)
        bad |= !(*arrays[i] = vb_util_zeros(m));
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

/* Group the periods by factor into tasks of at most RS_BLOCK, for each damping. */
static rs_task *make_tasks(const vb_rspec *rs, size_t *ntasks)
{
    size_t np = rs->n_periods, cap = rs->n_damping * (np + RS_MAX_FACTORS), nt = 0;
    rs_task *t = vb_malloc(cap * sizeof *t);
    if (!t) return NULL;
    for (size_t d = 0; d < rs->n_damping; d++)
        for (unsigned s = 0; s < RS_MAX_FACTORS; s++) {
            rs_task *cur = NULL;
            for (size_t p = 0; p < np; p++) {
                if (slot_of(rs->resample[p]) != s) continue;
                if (!cur || cur->nb == RS_BLOCK) {
                    cur = &t[nt++];
                    cur->d = d;
                    cur->nb = 0;
                    cur->factor_slot = s;
                }
                cur->idx[cur->nb++] = p;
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
#endif
        (void)nth;
        VB_OMP("omp parallel for schedule(dynamic, 1) num_threads(nth)")
        for (size_t i = 0; i < ntasks; i++) {
            size_t slot = tasks[i].factor_slot, f = (size_t)1 << slot;
            const double *x = slot ? rec[slot] : ag;
            run_task(&tasks[i], f * (n - 1) + 1, x, dt / (double)f, rs);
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
