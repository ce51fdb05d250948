/*
 * oma.c: operational modal analysis, the dispatcher (vibra/ident/oma.h).
 *
 * Checks the record and the options, runs the method's back end
 * (oma_fdd.c for FDD and EFDD, oma_ssi.c for SSI-cov), then for every mode
 * scales the shape so that its largest component is 1 + 0i
 * (vb_shape_normalise), computes MPC and MPD (vb_mpc_mpd) and orders the
 * modes by increasing frequency.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/enum_internal.h"
#include "ident/oma_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/mac.h"

static const vb_enum_entry method_names[] = {
    {"fdd", VB_OMA_FDD}, {"efdd", VB_OMA_EFDD}, {"ssi-cov", VB_OMA_SSI_COV}, {"ssi", VB_OMA_SSI_COV}};

vb_oma_opts vb_oma_opts_default(void)
{
    vb_oma_opts o;
    o.method = VB_OMA_EFDD;
    o.nfft = 2048;
    o.overlap = 0.5;
    o.band_lo_hz = 0;
    o.band_hi_hz = 0;
    o.n_modes_max = 0;
    o.peak_prominence = 2;
    o.bell_mac = 0.8;
    o.block_rows = 0;
    o.order_min = 2;
    o.order_max = 40;
    o.order_step = 2;
    o.tol = vb_stab_tol_default();
    return o;
}

const char *vb_oma_method_name(vb_oma_method m)
{
    return vb_enum_name(method_names, VB_ENUM_COUNT(method_names), (int)m, "unknown");
}

int vb_oma_method_parse(const char *s, vb_oma_method *m, vb_error *err)
{
    int v = 0;
    int st = vb_enum_parse(method_names, VB_ENUM_COUNT(method_names), s ? s : "", "OMA method",
                           &v, err);
    if (st == VB_OK) *m = (vb_oma_method)v;
    return st;
}

double oma_band_hi(const vb_signal *sig, const vb_oma_opts *o)
{
    return o->band_hi_hz > 0 ? o->band_hi_hz : 0.5 * sig->fs_hz;
}

int oma_modes_alloc(vb_oma_result *out, size_t n, size_t n_ch, vb_error *err)
{
    out->n_modes = 0;
    out->mode = n ? vb_calloc(n, sizeof *out->mode) : NULL;
    if (n && !out->mode) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t j = 0; j < n; j++) {
        out->mode[j].shape_re = vb_calloc(n_ch, sizeof(double));
        out->mode[j].shape_im = vb_calloc(n_ch, sizeof(double));
        out->mode[j].stab_index = (size_t)-1;
        out->mode[j].zeta = NAN;
        out->n_modes = j + 1;
        if (!out->mode[j].shape_re || !out->mode[j].shape_im)
            return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return VB_OK;
}

static int check_opts_fdd(const vb_signal *sig, const vb_oma_opts *o, vb_error *err);

static int check_opts(const vb_signal *sig, const vb_oma_opts *o, vb_error *err)
{
    if ((unsigned)o->method > VB_OMA_SSI_COV)
        return vb_error_set(err, VB_EINVAL, "unknown OMA method %d", (int)o->method);
    if (sig->n_channels < 2)
        return vb_error_set(err, VB_EINVAL,
                            "operational modal analysis needs at least 2 channels, the record "
                            "has %zu",
                            sig->n_channels);
    double nyq = 0.5 * sig->fs_hz, hi = oma_band_hi(sig, o);
    if (!(o->band_lo_hz >= 0) || !(hi > o->band_lo_hz) || !(hi <= nyq * (1 + 1e-12)))
        return vb_error_set(err, VB_EINVAL,
                            "band %g:%g Hz must satisfy 0 <= lo < hi <= Nyquist %g Hz",
                            o->band_lo_hz, o->band_hi_hz, nyq);
    if (o->method == VB_OMA_SSI_COV) {
        if (o->order_min < 2 || o->order_step < 1 || o->order_max < o->order_min)
            return vb_error_set(err, VB_EINVAL,
                                "orders %zu:%zu step %zu: need 2 <= order_min <= order_max, step >= 1",
                                o->order_min, o->order_max, o->order_step);
        return VB_OK;
    }
    return check_opts_fdd(sig, o, err);
}

/* The FDD / EFDD options against the record (also the SSI backdrop's). */
static int check_opts_fdd(const vb_signal *sig, const vb_oma_opts *o, vb_error *err)
{
    double hi = oma_band_hi(sig, o);
    if (o->nfft < 16 || o->nfft > sig->n_samples)
        return vb_error_set(err, VB_EINVAL, "nfft %zu must be in [16, record length %zu]",
                            o->nfft, sig->n_samples);
    if (!(o->overlap >= 0 && o->overlap <= 0.95))
        return vb_error_set(err, VB_EINVAL, "overlap %g must be in [0, 0.95]", o->overlap);
    if (!(o->peak_prominence >= 1) || !isfinite(o->peak_prominence))
        return vb_error_set(err, VB_EINVAL, "peak prominence %g must be >= 1", o->peak_prominence);
    if (!(o->bell_mac > 0 && o->bell_mac < 1))
        return vb_error_set(err, VB_EINVAL, "bell MAC %g must be in (0, 1)", o->bell_mac);
    size_t k_lo = (size_t)ceil(o->band_lo_hz * (double)o->nfft / sig->fs_hz - 1e-9);
    size_t k_hi = (size_t)floor(hi * (double)o->nfft / sig->fs_hz + 1e-9);
    if (k_hi < k_lo + 2)
        return vb_error_set(err, VB_EINVAL,
                            "band %g:%g Hz holds %zu spectral lines at %g Hz spacing: need 3",
                            o->band_lo_hz, hi, k_hi >= k_lo ? k_hi - k_lo + 1 : 0,
                            sig->fs_hz / (double)o->nfft);
    return VB_OK;
}

static int by_freq(const void *a, const void *b)
{
    double fa = ((const vb_oma_mode *)a)->freq_hz, fb = ((const vb_oma_mode *)b)->freq_hz;
    return (fa > fb) - (fa < fb);
}

int vb_oma_identify(const vb_signal *sig, const vb_oma_opts *opts, vb_oma_result *out,
                    vb_error *err)
{
    if (!out) return vb_error_set(err, VB_EINVAL, "no result to fill");
    memset(out, 0, sizeof *out);
    if (!sig) return vb_error_set(err, VB_EINVAL, "no signal");
    vb_oma_opts o = opts ? *opts : vb_oma_opts_default();
    int s = vb_signal_check(sig, err);
    if (!s) s = check_opts(sig, &o, err);
    if (s) return s;
    out->method = o.method;
    out->n_channels = sig->n_channels;
    if (o.method == VB_OMA_SSI_COV) {
        s = oma_ssi_run(sig, &o, out, err);
        /* the first singular value under the diagram, when nfft fits */
        vb_oma_opts b = o;
        while (b.nfft > sig->n_samples)
            b.nfft /= 2;
        if (!s && b.nfft >= 16 && check_opts_fdd(sig, &b, NULL) == VB_OK)
            s = oma_fdd_spectra(sig, &b, out, err);
    } else {
        s = oma_fdd_run(sig, &o, out, err);
    }
    if (s) {
        vb_oma_result_free(out);
        return s;
    }
    for (size_t j = 0; j < out->n_modes; j++) {
        vb_oma_mode *m = &out->mode[j];
        vb_shape_normalise(sig->n_channels, m->shape_re, m->shape_im);
        vb_mpc_mpd(sig->n_channels, m->shape_re, m->shape_im, &m->mpc, &m->mpd_deg);
    }
    if (out->n_modes > 1) qsort(out->mode, out->n_modes, sizeof *out->mode, by_freq);
    return VB_OK;
}

void vb_oma_result_free(vb_oma_result *res)
{
    if (!res) return;
    for (size_t j = 0; j < res->n_modes; j++) {
        free(res->mode[j].shape_re);
        free(res->mode[j].shape_im);
    }
    free(res->mode);
    free(res->freq_hz);
    free(res->sv);
    vb_stab_diagram_free(&res->stab);
    memset(res, 0, sizeof *res);
}

void vb_oma_auto_mac(const vb_oma_result *res, double *mac)
{
    size_t n = res->n_modes, l = res->n_channels;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            mac[i * n + j] = vb_mac(l, res->mode[i].shape_re, res->mode[i].shape_im,
                                    res->mode[j].shape_re, res->mode[j].shape_im);
}
