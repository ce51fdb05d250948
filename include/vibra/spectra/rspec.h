/*
 * vibra/spectra/rspec.h: elastic response spectra of a ground-acceleration record.
 *
 * For each damping ratio ζ and period T, the linear oscillator
 *     u'' + 2 ζ ω u' + ω² u = -a_g(t),   ω = 2π/T,
 * starts at rest and is integrated over the record with the exact recurrence
 * for a piecewise-linear a_g (Nigam & Jennings 1969). The spectrum holds
 *     SD  = max |u|            (m)        relative displacement
 *     SV  = max |u'|           (m/s)      relative velocity
 *     SA  = max |u'' + a_g|    (m/s²)     absolute acceleration
 *     PSV = ω SD (m/s),  PSA = ω² SD (m/s²)
 * and the time of each peak (s from the first sample). Peaks are taken at the
 * samples of the record, over its duration (no free-vibration tail).
 *
 * When dt exceeds max_dt_ratio · T (default T/10), the record is first
 * interpolated band-limitedly (FFT zero padding) by the power of two that
 * brings the step under the limit, so that the peak of a short-period
 * oscillator is not missed between samples (at most 256: a shorter period is
 * VB_EINVAL). Oscillators are run in blocks
 * (the inner loop runs across oscillators in vector registers: 2 doubles
 * SSE2 and generic, 4 AVX2, 8 AVX-512, the copy chosen at run time, see
 * vb_rspec_isa); blocks are spread over OpenMP threads. Only the quantities
 * asked for are computed (vb_rspec_opts.quantities).
 *
 * The caller owns the vb_rspec and frees it with vb_rspec_free. When
 * interpolation is needed the call plans FFTW transforms, which is not
 * thread-safe: do not run two such calls at once from different threads.
 *
 * Validated (tests/test_rspec.c): Chopra's El Centro peak deformations
 * (Dynamics of Structures §6.4) within 0.5 %; harmonic ground motion after
 * the transient has decayed against the SDOF steady-state amplitude; a
 * finely stepped Newmark average-acceleration integration; the recurrence
 * against the closed-form ramp response; resampled against unresampled
 * spectra on a finely sampled record; every kernel copy against the
 * straightforward scalar recurrence and each other, bit for bit, for all
 * quantities and peak times.
 */
#ifndef VIBRA_RSPEC_H
#define VIBRA_RSPEC_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* What to compute (vb_rspec_opts.quantities, a set of these bits); arrays of
 * quantities not asked for are NULL in the result. Asking less costs less:
 * PSA alone needs only max |u| and no peak times. */
enum {
    VB_RSPEC_SD = 1u << 0,   /* sd_m */
    VB_RSPEC_SV = 1u << 1,   /* sv_m_s */
    VB_RSPEC_SA = 1u << 2,   /* sa_m_s2 */
    VB_RSPEC_PSV = 1u << 3,  /* psv_m_s */
    VB_RSPEC_PSA = 1u << 4,  /* psa_m_s2 */
    VB_RSPEC_T_SD = 1u << 5, /* t_sd_s (also the time of the PSV and PSA peaks) */
    VB_RSPEC_T_SV = 1u << 6, /* t_sv_s */
    VB_RSPEC_T_SA = 1u << 7, /* t_sa_s */
    VB_RSPEC_ALL = 0xffu
};

/* The copies of the kernel, one per instruction set. Every copy gives the
 * same results bit for bit (same operations in the same order, none fused);
 * they differ only in speed.
 *   AUTO      VIBRA_ISA if it is set and runnable, else the fastest the CPU runs
 *   GENERIC   portable vector code, 2 doubles wide (every target; NEON on aarch64)
 *   BASELINE  x86-64 SSE2, 2 doubles
 *   AVX2      x86-64 AVX2, 4 doubles
 *   AVX512    x86-64 AVX-512F, 8 doubles */
typedef enum vb_rspec_isa {
    VB_RSPEC_ISA_AUTO,
    VB_RSPEC_ISA_GENERIC,
    VB_RSPEC_ISA_BASELINE,
    VB_RSPEC_ISA_AVX2,
    VB_RSPEC_ISA_AVX512
} vb_rspec_isa;

typedef struct vb_rspec_opts {
    size_t n_damping;
    const double *damping; /* ratios, 0 <= ζ < 1; default one value, 0.05 */
    size_t n_periods;
    const double *period_s; /* periods > 0; default NULL: 200 log-spaced, 0.01..10 s */
    double max_dt_ratio;    /* resample when dt > ratio·T; default 0.1; > 0 */
    int threads;            /* OpenMP threads; 0 = the OpenMP default (one for small work) */
    unsigned quantities;    /* VB_RSPEC_* bits, not empty; default VB_RSPEC_ALL */
    vb_rspec_isa isa;       /* kernel copy; default AUTO. One the CPU cannot run is VB_EINVAL */
} vb_rspec_opts;

vb_rspec_opts vb_rspec_opts_default(void);

typedef struct vb_rspec {
    size_t n_damping, n_periods;
    double *damping;  /* n_damping */
    double *period_s; /* n_periods */
    /* n_damping × n_periods, entry [d·n_periods + p]; NULL if not asked for */
    double *sd_m, *sv_m_s, *sa_m_s2, *psv_m_s, *psa_m_s2;
    double *t_sd_s, *t_sv_s, *t_sa_s; /* time of each peak, s */
    unsigned *resample;               /* n_periods: interpolation factor used (1 = none) */
    unsigned quantities;              /* VB_RSPEC_* bits: the arrays present */
    vb_rspec_isa isa;                 /* the kernel copy that ran (never AUTO) */
} vb_rspec;

/* Response spectra of n >= 2 samples of ground acceleration (m/s²) at step
 * dt_s > 0. opts may be NULL. VB_EINVAL names a bad damping or period,
 * VB_ENOMEM. */
int vb_rspec_solve(size_t n, double dt_s, const double *accel_m_s2, const vb_rspec_opts *opts,
                   vb_rspec *out, vb_error *err);
void vb_rspec_free(vb_rspec *rs);

/* The kernel copies: the name of each ("auto", "generic", "baseline", "avx2",
 * "avx512"); whether this CPU and build can run one (1) or not (0); the
 * fastest it can run. */
const char *vb_rspec_isa_name(vb_rspec_isa isa);
int vb_rspec_isa_supported(vb_rspec_isa isa);
vb_rspec_isa vb_rspec_isa_best(void);

/* The copy AUTO runs: the one the environment variable VIBRA_ISA names
 * (generic, baseline, avx2, avx512; unset, empty or "auto": the fastest).
 * If VIBRA_ISA names no copy, or one this CPU cannot run, *isa is the
 * fastest copy and the call returns VB_EINVAL saying so (vb_rspec_solve
 * then runs that copy: a bad VIBRA_ISA never stops a computation; the CLI
 * prints the message as a warning). */
int vb_rspec_isa_auto(vb_rspec_isa *isa, vb_error *err);

/* n log-spaced values from t0 to t1 (both > 0, n >= 2) into out. */
int vb_rspec_periods_log(double t0_s, double t1_s, size_t n, double *out, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
