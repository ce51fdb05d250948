/*
 * rspec_kernel_impl.h: pass 1 of the response-spectrum kernel (src/spectra/rspec.c),
 * included there once per instruction set (not installed, not a header to
 * include anywhere else).
 *
 * The includer defines
 *   RS_SUFFIX      the suffix of the two functions' names (kernel_<suffix>)
 *   RS_ATTR        their target attribute (empty for the generic copy)
 *   RS_VEC         a vector type of RS_VL doubles, exactly one register of the
 *                  instruction set (may_alias), and RS_IVEC its integer twin
 *   RS_NC_SD       vectors stepped together when only |u| is tracked
 *   RS_NC_ALL      vectors stepped together otherwise
 *   V_MAX(x, m)    x > m ? x : m per lane (maxpd on x86; a compare and a
 *                  blend in the generic copy: the same result, NaN included)
 * and has defined rs_soa, rs_peaks, rs_mark, mark_rise, RS_SEG, RS_TRACK_*
 * and included rspec_simd_impl.h.
 * Those macros are undefined at the end.
 *
 * A chunk of RS_NC vectors (RS_NC · RS_VL oscillators) is stepped over the
 * whole record with its states and maxima in registers, coefficients read
 * from the task's aligned arrays (memory operands). The width of a vector is
 * that of the instruction set's registers, so nothing is split or spilled
 * (2 doubles SSE2 and generic, 4 AVX2, 8 AVX-512). Each lane performs the
 * operations of replay() in rspec.c in the same order, never fused (the
 * file is built with -ffp-contract=off), so every copy gives the same bits.
 */
#define RS_CAT_(a, b) a##b
#define RS_CAT(a, b)  RS_CAT_(a, b)
#define RS_FN(x)      RS_CAT(x, RS_SUFFIX)
#define RS_VL         (sizeof(RS_VEC) / sizeof(double))
#define RS_CF(name)   (*(const RS_VEC *)&cf->name[off + j * RS_VL])
#define V_ABS(x)      RS_ABS(RS_VEC, RS_IVEC, x)

_Static_assert(RS_NC_SD <= RS_NC_MAX && RS_NC_ALL <= RS_NC_MAX, "chunk of more than RS_NC_MAX");
_Static_assert(RS_BLOCK % (RS_NC_SD * RS_VL) == 0 && RS_BLOCK % (RS_NC_ALL * RS_VL) == 0,
               "a chunk must divide the task (RS_BLOCK)");

RS_ATTR static inline __attribute__((always_inline)) void
RS_FN(chunk_)(size_t n, const double *ag, const rs_soa *cf, size_t off, const unsigned track,
              const size_t nc, unsigned marks, rs_peaks *pk, rs_mark mk[3])
{
    RS_VEC u[RS_NC_MAX], v[RS_NC_MAX], sd[RS_NC_MAX], sv[RS_NC_MAX], sa[RS_NC_MAX];
    double u0[RS_BLOCK], v0[RS_BLOCK], before[3][RS_BLOCK], now[3][RS_BLOCK];
    const size_t w = nc * RS_VL;
    for (size_t j = 0; j < nc; j++) {
        RS_VEC zero = {0};
        u[j] = v[j] = sd[j] = sv[j] = sa[j] = zero;
    }
    for (size_t s = 0; s + 1 < n; s += RS_SEG) {
        size_t e = s + RS_SEG < n - 1 ? s + RS_SEG : n - 1;
        if (marks) {
            memcpy(u0, u, w * sizeof(double)), memcpy(v0, v, w * sizeof(double));
            memcpy(before[0], sd, w * sizeof(double)), memcpy(before[1], sv, w * sizeof(double));
            memcpy(before[2], sa, w * sizeof(double));
        }
        double f1 = -ag[s];
        for (size_t i = s; i < e; i++) {
            const double f0 = f1;
            f1 = -ag[i + 1];
            RS_UNROLL
            for (size_t j = 0; j < nc; j++) {
                RS_VEC un =
                    RS_CF(a11) * u[j] + RS_CF(a12) * v[j] + RS_CF(b11) * f0 + RS_CF(b12) * f1;
                RS_VEC vn =
                    RS_CF(a21) * u[j] + RS_CF(a22) * v[j] + RS_CF(b21) * f0 + RS_CF(b22) * f1;
                u[j] = un;
                v[j] = vn;
                if (track & RS_TRACK_U) sd[j] = V_MAX(V_ABS(un), sd[j]);
                if (track & RS_TRACK_V) sv[j] = V_MAX(V_ABS(vn), sv[j]);
                if (track & RS_TRACK_A)
                    sa[j] = V_MAX(V_ABS(RS_CF(w2) * un + RS_CF(c2) * vn), sa[j]);
            }
        }
        if (marks) {
            memcpy(now[0], sd, w * sizeof(double)), memcpy(now[1], sv, w * sizeof(double));
            memcpy(now[2], sa, w * sizeof(double));
            for (int q = 0; q < 3; q++)
                if (marks & (1u << q)) mark_rise(&mk[q], off, w, now[q], before[q], s, u0, v0);
        }
    }
    memcpy(pk->sd + off, sd, w * sizeof(double)), memcpy(pk->sv + off, sv, w * sizeof(double));
    memcpy(pk->sa + off, sa, w * sizeof(double));
}

/* Pass 1 on lanes [0, nb) of a task: track is the set of maxima kept
 * (RS_TRACK_U | RS_TRACK_V | RS_TRACK_A, not empty), marks the subset whose
 * peak times are wanted. One specialised loop per set. */
RS_ATTR static void RS_FN(kernel_)(size_t n, const double *ag, const rs_soa *cf, size_t nb,
                                   unsigned track, unsigned marks, rs_peaks *pk, rs_mark mk[3])
{
    const size_t nc = track == RS_TRACK_U ? RS_NC_SD : RS_NC_ALL;
    for (size_t off = 0; off < nb; off += nc * RS_VL)
        switch (track) {
        case RS_TRACK_U:
            RS_FN(chunk_)(n, ag, cf, off, RS_TRACK_U, RS_NC_SD, marks, pk, mk);
            break;
        case RS_TRACK_V:
            RS_FN(chunk_)(n, ag, cf, off, RS_TRACK_V, RS_NC_ALL, marks, pk, mk);
            break;
        case RS_TRACK_A:
            RS_FN(chunk_)(n, ag, cf, off, RS_TRACK_A, RS_NC_ALL, marks, pk, mk);
            break;
        case RS_TRACK_U | RS_TRACK_V:
            RS_FN(chunk_)(n, ag, cf, off, RS_TRACK_U | RS_TRACK_V, RS_NC_ALL, marks, pk, mk);
            break;
        case RS_TRACK_U | RS_TRACK_A:
            RS_FN(chunk_)(n, ag, cf, off, RS_TRACK_U | RS_TRACK_A, RS_NC_ALL, marks, pk, mk);
            break;
        case RS_TRACK_V | RS_TRACK_A:
            RS_FN(chunk_)(n, ag, cf, off, RS_TRACK_V | RS_TRACK_A, RS_NC_ALL, marks, pk, mk);
            break;
        default:
            RS_FN(chunk_)(n, ag, cf, off, RS_TRACK_ALL, RS_NC_ALL, marks, pk, mk);
            break;
        }
}

#undef RS_CAT_
#undef RS_CAT
#undef RS_FN
#undef RS_VL
#undef RS_CF
#undef V_ABS
#undef RS_SUFFIX
#undef RS_ATTR
#undef RS_VEC
#undef RS_IVEC
#undef RS_NC_SD
#undef RS_NC_ALL
#undef V_MAX
