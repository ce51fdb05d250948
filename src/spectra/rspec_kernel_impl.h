/*
 * rspec_kernel_impl.h: pass 1 of the response-spectrum kernel (src/rspec.c),
 * included there once per instruction set (not installed, not a header to
 * include anywhere else).
 *
 * The includer defines RS_KERNEL_NAME (the function's name), RS_KERNEL_ATTR
 * (its target attributes) and V_MAX(x, m) (x > m ? x : m per lane, on rs_v),
 * and has defined rs_v, rs_soa, rs_peaks, rs_mark, V_ABS, RS_NV, RS_BLOCK,
 * RS_SEG and mark_rise. The three macros are undefined at the end. Only V_MAX
 * differs between the copies: a compare and a blend in portable vector code,
 * one max instruction with AVX-512 intrinsics; both give identical results.
 */
RS_KERNEL_ATTR static void RS_KERNEL_NAME(size_t n, const double *ag, const rs_soa *cf,
                                          rs_peaks *pk, rs_mark mk[3])
{
    rs_v a11[RS_NV], a12[RS_NV], a21[RS_NV], a22[RS_NV];
    rs_v b11[RS_NV], b12[RS_NV], b21[RS_NV], b22[RS_NV], w2[RS_NV], c2[RS_NV];
    rs_v u[RS_NV], v[RS_NV], sd[RS_NV], sv[RS_NV], sa[RS_NV];
    double u0[RS_BLOCK], v0[RS_BLOCK], sd0[RS_BLOCK], sv0[RS_BLOCK], sa0[RS_BLOCK];
    double sdn[RS_BLOCK], svn[RS_BLOCK], san[RS_BLOCK];
    memcpy(a11, cf->a11, sizeof a11), memcpy(a12, cf->a12, sizeof a12);
    memcpy(a21, cf->a21, sizeof a21), memcpy(a22, cf->a22, sizeof a22);
    memcpy(b11, cf->b11, sizeof b11), memcpy(b12, cf->b12, sizeof b12);
    memcpy(b21, cf->b21, sizeof b21), memcpy(b22, cf->b22, sizeof b22);
    memcpy(w2, cf->w2, sizeof w2), memcpy(c2, cf->c2, sizeof c2);
    memset(u, 0, sizeof u), memset(v, 0, sizeof v);
    memset(sd, 0, sizeof sd), memset(sv, 0, sizeof sv), memset(sa, 0, sizeof sa);
    memset(mk, 0, 3 * sizeof *mk);
    for (size_t s = 0; s + 1 < n; s += RS_SEG) {
        size_t e = s + RS_SEG < n - 1 ? s + RS_SEG : n - 1;
        memcpy(u0, u, sizeof u0), memcpy(v0, v, sizeof v0);
        memcpy(sd0, sd, sizeof sd0), memcpy(sv0, sv, sizeof sv0), memcpy(sa0, sa, sizeof sa0);
        for (size_t i = s; i < e; i++) {
            const double f0 = -ag[i], f1 = -ag[i + 1];
            for (size_t j = 0; j < RS_NV; j++) {
                rs_v un = a11[j] * u[j] + a12[j] * v[j] + b11[j] * f0 + b12[j] * f1;
                rs_v vn = a21[j] * u[j] + a22[j] * v[j] + b21[j] * f0 + b22[j] * f1;
                u[j] = un;
                v[j] = vn;
                rs_v au = V_ABS(un), av = V_ABS(vn), aa = V_ABS(w2[j] * un + c2[j] * vn);
                sd[j] = V_MAX(au, sd[j]);
                sv[j] = V_MAX(av, sv[j]);
                sa[j] = V_MAX(aa, sa[j]);
            }
        }
        memcpy(sdn, sd, sizeof sdn), memcpy(svn, sv, sizeof svn), memcpy(san, sa, sizeof san);
        mark_rise(&mk[0], sdn, sd0, (double)s, u0, v0);
        mark_rise(&mk[1], svn, sv0, (double)s, u0, v0);
        mark_rise(&mk[2], san, sa0, (double)s, u0, v0);
    }
    memcpy(pk->sd, sd, sizeof sd), memcpy(pk->sv, sv, sizeof sv), memcpy(pk->sa, sa, sizeof sa);
}

#undef RS_KERNEL_NAME
#undef RS_KERNEL_ATTR
#undef V_MAX
