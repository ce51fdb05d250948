/*
 * rspec_simd_impl.h: the vector types and per-lane maximum of the
 * response-spectrum kernel copies (src/spectra/rspec.c) and of the SD-only
 * limit that bench/bench_rspec.c measures them against (not installed).
 *
 * rs_vN holds N doubles, one register of the instruction set (2: SSE2, NEON
 * and the generic copy; 4: AVX2; 8: AVX-512), may_alias so that it loads
 * straight from double arrays; rs_iN is its integer twin (|x| is x with the
 * sign bit cleared). RS_MAXN(x, m) is x > m ? x : m per lane, the scalar
 * rule (a NaN x never becomes the maximum): maxpd/vmaxpd on x86-64 compute
 * exactly that; RS_MAX2_BLEND is the portable compare and blend. RS_X86 is
 * defined where the x86 copies are built (x86-64 with GCC or Clang).
 */
#ifndef VIBRA_RSPEC_SIMD_IMPL_H
#define VIBRA_RSPEC_SIMD_IMPL_H

typedef double rs_v2 __attribute__((vector_size(16), may_alias));
typedef long long rs_i2 __attribute__((vector_size(16)));
#define RS_ABS(v, i, x) ((v)((i)(x)&0x7fffffffffffffffLL))
#define RS_MAX2_BLEND(x, m)                                                                        \
    ((rs_v2)(((rs_i2)((x) > (m)) & (rs_i2)(x)) | (~(rs_i2)((x) > (m)) & (rs_i2)(m))))

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define RS_X86 1
#include <immintrin.h>
typedef double rs_v4 __attribute__((vector_size(32), may_alias));
typedef long long rs_i4 __attribute__((vector_size(32)));
typedef double rs_v8 __attribute__((vector_size(64), may_alias));
typedef long long rs_i8 __attribute__((vector_size(64)));
#define RS_MAX2(x, m) ((rs_v2)_mm_max_pd((__m128d)(x), (__m128d)(m)))
#define RS_MAX4(x, m) ((rs_v4)_mm256_max_pd((__m256d)(x), (__m256d)(m)))
#define RS_MAX8(x, m) ((rs_v8)_mm512_max_pd((__m512d)(x), (__m512d)(m)))
#endif

#endif
