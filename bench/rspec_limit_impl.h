/*
 * rspec_limit_impl.h: the SD-only limit of bench_rspec.c, included there
 * once per instruction set. The plainest vector loop of the recurrence that
 * keeps max |u| only (no SV, SA, peak times or segments): NC vectors of
 * oscillators stepped together over the whole record, coefficients from
 * aligned arrays, same operation order as the library. The includer defines
 * LIM_SUFFIX, LIM_ATTR, LIM_VEC (a may_alias vector of doubles, one
 * register wide), LIM_IVEC and LIM_MAX(x, m) (from src/spectra/rspec_simd_impl.h);
 * they are undefined at the end.
 */
#define LIM_CAT_(a, b) a##b
#define LIM_CAT(a, b)  LIM_CAT_(a, b)
#define LIM_FN(x)      LIM_CAT(x, LIM_SUFFIX)
#define LIM_VL         (sizeof(LIM_VEC) / sizeof(double))
#define LIM_C(name, k) (*(const LIM_VEC *)&c->name[k])

LIM_ATTR static inline __attribute__((always_inline)) void
LIM_FN(lim_chunk_)(size_t n, const double *ag, const lim_coef *c, size_t k0, const size_t nc)
{
    LIM_VEC u[8], v[8], sd[8];
    for (size_t j = 0; j < nc; j++) {
        LIM_VEC zero = {0};
        u[j] = v[j] = sd[j] = zero;
    }
    for (size_t i = 0; i + 1 < n; i++) {
        const double f0 = -ag[i], f1 = -ag[i + 1];
        for (size_t j = 0; j < nc; j++) {
            size_t k = k0 + j * LIM_VL;
            LIM_VEC un = LIM_C(a11, k) * u[j] + LIM_C(a12, k) * v[j] + LIM_C(b11, k) * f0 +
                         LIM_C(b12, k) * f1;
            LIM_VEC vn = LIM_C(a21, k) * u[j] + LIM_C(a22, k) * v[j] + LIM_C(b21, k) * f0 +
                         LIM_C(b22, k) * f1;
            u[j] = un, v[j] = vn;
            sd[j] = LIM_MAX(RS_ABS(LIM_VEC, LIM_IVEC, un), sd[j]);
        }
    }
    memcpy((double *)c->sd + k0, sd, nc * sizeof(LIM_VEC));
}

/* max |u| of oscillators [0, m) into c->sd (nc 1 to 6 or 8; the arrays are
 * zero-padded past m to a whole chunk). */
LIM_ATTR static void LIM_FN(limit_)(size_t n, const double *ag, lim_coef *c, size_t m, int nc)
{
    for (size_t k = 0; k < m; k += (size_t)nc * LIM_VL)
        switch (nc) {
        case 1:
            LIM_FN(lim_chunk_)(n, ag, c, k, 1);
            break;
        case 2:
            LIM_FN(lim_chunk_)(n, ag, c, k, 2);
            break;
        case 3:
            LIM_FN(lim_chunk_)(n, ag, c, k, 3);
            break;
        case 4:
            LIM_FN(lim_chunk_)(n, ag, c, k, 4);
            break;
        case 5:
            LIM_FN(lim_chunk_)(n, ag, c, k, 5);
            break;
        case 6:
            LIM_FN(lim_chunk_)(n, ag, c, k, 6);
            break;
        default:
            LIM_FN(lim_chunk_)(n, ag, c, k, 8);
            break;
        }
}

#undef LIM_CAT_
#undef LIM_CAT
#undef LIM_FN
#undef LIM_VL
#undef LIM_C
#undef LIM_SUFFIX
#undef LIM_ATTR
#undef LIM_VEC
#undef LIM_IVEC
#undef LIM_MAX
