/*
 * ema.c: vb_ema_identify (ema.h): the band, the method dispatch, the
 * stabilisation diagram and its selection for the parametric methods, the
 * LSFD fit of shapes and residuals with the poles fixed, MPC/MPD; and
 * vb_ema_synthesise, the FRFs of the identified model.
 *
 * A pole from a frequency f (Hz) and a damping ratio zeta:
 *   s = -zeta w + i w sqrt(1 - zeta^2),  w = 2 pi f,
 * and back f = |s| / 2 pi, zeta = -Re s / |s|.
 *
 * The residuals' lower term -LR / w^2 has no value at w = 0, so whenever
 * residuals are fitted a line at 0 Hz is left out of the band (k_lo moves
 * past it).
 */
#include "vibra/ident/ema.h"
#include "ident/ema_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/mac.h"
#include "base/enum_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559


static const vb_enum_entry METHODS[] = {
    {"peak", VB_EMA_PEAK}, {"circle", VB_EMA_CIRCLE}, {"lsce", VB_EMA_LSCE},
    {"lscf", VB_EMA_LSCF}, {"polymax", VB_EMA_LSCF},
};

const char *vb_ema_method_name(vb_ema_method m)
{
    return vb_enum_name(METHODS, VB_ENUM_COUNT(METHODS), (int)m, "unknown");
}

int vb_ema_method_parse(const char *s, vb_ema_method *m, vb_error *err)
{
    int v = 0;
    int rc = vb_enum_parse(METHODS, VB_ENUM_COUNT(METHODS), s, "EMA method", &v, err);
    if (!rc) *m = (vb_ema_method)v;
    return rc;
}

vb_ema_opts vb_ema_opts_default(void)
{
    vb_ema_opts o;
    memset(&o, 0, sizeof o);
    o.method = VB_EMA_LSCF;
    o.order_min = 2;
    o.order_max = 40;
    o.order_step = 2;
    o.tol = vb_stab_tol_default();
    o.n_modes_max = 0;
    o.peak_prominence = 2;
    o.residuals = 1;
    o.lsfd = 0;
    return o;
}

static void mode_free(vb_ema_mode *m)
{
    free(m->shape_re);
    free(m->shape_im);
    free(m->resid_re);
    free(m->resid_im);
}

void vb_ema_result_free(vb_ema_result *res)
{
    if (!res) return;
    for (size_t m = 0; m < res->n_modes; m++)
        mode_free(&res->mode[m]);
    free(res->mode);
    vb_stab_diagram_free(&res->stab);
    free(res->ur_re);
    free(res->ur_im);
    free(res->lr_re);
    free(res->lr_im);
    free(res->fit_error);
    memset(res, 0, sizeof *res);
}

int ema_modes_alloc(vb_ema_result *res, size_t n_modes, vb_error *err)
{
    size_t no = res->n_out, nf = res->n_out * res->n_ref;
    res->mode = n_modes ? vb_calloc(n_modes, sizeof *res->mode) : NULL;
    if (n_modes && !res->mode) return vb_error_set(err, VB_ENOMEM, "out of memory");
    res->n_modes = n_modes;
    for (size_t m = 0; m < n_modes; m++) {
        vb_ema_mode *md = &res->mode[m];
        md->stab_index = (size_t)-1;
        md->shape_re = vb_calloc(no, sizeof(double));
        md->shape_im = vb_calloc(no, sizeof(double));
        md->resid_re = vb_calloc(nf, sizeof(double));
        md->resid_im = vb_calloc(nf, sizeof(double));
        if (!md->shape_re || !md->shape_im || !md->resid_re || !md->resid_im)
            return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return VB_OK;
}

void ema_pole_from_modal(double freq_hz, double zeta, double *s_re, double *s_im)
{
    double w = TWO_PI * freq_hz;
    *s_re = -zeta * w;
    *s_im = w * sqrt(1 - zeta * zeta);
}

static void pole_to_modal(double s_re, double s_im, double *freq_hz, double *zeta)
{
    double w = hypot(s_re, s_im);
    *freq_hz = w / TWO_PI;
    *zeta = w > 0 ? -s_re / w : 0;
}

static int check_opts(const vb_ema_opts *o, vb_error *err)
{
    if ((unsigned)o->method > VB_EMA_LSCF)
        return vb_error_set(err, VB_EINVAL, "EMA method %d is not one of peak, circle, lsce, lscf",
                            (int)o->method);
    if (!(o->band_lo_hz >= 0) || !isfinite(o->band_lo_hz) || !isfinite(o->band_hi_hz) ||
        (o->band_hi_hz > 0 && o->band_hi_hz <= o->band_lo_hz))
        return vb_error_set(err, VB_EINVAL, "band %g:%g Hz: need 0 <= A < B", o->band_lo_hz,
                            o->band_hi_hz);
    if (!(o->peak_prominence >= 1) || !isfinite(o->peak_prominence))
        return vb_error_set(err, VB_EINVAL, "peak prominence %g must be a finite number >= 1",
                            o->peak_prominence);
    if (o->method >= VB_EMA_LSCE &&
        (o->order_min < 1 || o->order_max < o->order_min || o->order_step < 1))
        return vb_error_set(err, VB_EINVAL,
                            "model orders %zu..%zu step %zu: need 1 <= min <= max, step >= 1",
                            o->order_min, o->order_max, o->order_step);
    return VB_OK;
}

/* The parametric poles at every order into the diagram; the selected poles
 * into s_re/s_im (vb_malloc'ed, *n_sel of them) and their diagram indices. */
static int run_orders(const vb_frfset *set, size_t k_lo, size_t k_hi, const vb_ema_opts *o,
                      vb_ema_result *res, size_t *n_sel, size_t **sel, vb_error *err)
{
    int (*est)(const vb_frfset *, size_t, size_t, size_t, const size_t *, ema_order_poles *,
               vb_error *) = o->method == VB_EMA_LSCE ? ema_lsce_poles : ema_lscf_poles;
    size_t n_ord = (o->order_max - o->order_min) / o->order_step + 1, tot = 0;
    size_t *orders = vb_calloc(n_ord, sizeof *orders), *cnt = vb_calloc(n_ord, sizeof *cnt);
    ema_order_poles *per = vb_calloc(n_ord, sizeof *per);
    double *f = NULL, *z = NULL, *vr = NULL, *vi = NULL;
    int rc = orders && cnt && per ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; !rc && i < n_ord; i++)
        orders[i] = o->order_min + i * o->order_step;
    if (!rc) rc = est(set, k_lo, k_hi, n_ord, orders, per, err);
    for (size_t i = 0; !rc && i < n_ord; i++)
        tot += (cnt[i] = per[i].n);
    size_t vlen = set->n_ref > 1 ? set->n_ref : 0;
    for (size_t i = 0; vlen && !rc && i < n_ord; i++)
        if (per[i].n && !per[i].part_re) vlen = 0;
    if (!rc) {
        f = vb_calloc(tot + 1, sizeof *f);
        z = vb_calloc(tot + 1, sizeof *z);
        vr = vlen ? vb_calloc(tot * vlen + 1, sizeof *vr) : NULL;
        vi = vlen ? vb_calloc(tot * vlen + 1, sizeof *vi) : NULL;
        if (!f || !z || (vlen && (!vr || !vi))) rc = vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t i = 0, p = 0; !rc && i < n_ord; i++)
        for (size_t j = 0; j < per[i].n; j++, p++) {
            pole_to_modal(per[i].s_re[j], per[i].s_im[j], &f[p], &z[p]);
            if (!vlen) continue;
            memcpy(vr + p * vlen, per[i].part_re + j * vlen, vlen * sizeof(double));
            if (per[i].part_im)
                memcpy(vi + p * vlen, per[i].part_im + j * vlen, vlen * sizeof(double));
        }
    if (!rc) rc = vb_stab_build(n_ord, orders, cnt, f, z, vlen, vr, vi, &o->tol, &res->stab, err);
    if (!rc) rc = vb_stab_select(&res->stab, &o->tol, n_sel, sel, err);
    if (!rc && *n_sel == 0)
        rc = vb_error_set(err, VB_ENOCONV,
                          "no pole is stable over model orders %zu..%zu (step %zu; a mode must "
                          "be stable in %zu orders)",
                          o->order_min, o->order_max, o->order_step, o->tol.min_orders);
    for (size_t i = 0; per && i < n_ord; i++)
        ema_order_poles_free(&per[i]);
    free(per);
    free(orders);
    free(cnt);
    free(f);
    free(z);
    free(vr);
    free(vi);
    return rc;
}

static int parametric(const vb_frfset *set, size_t k_lo, size_t k_hi, const vb_ema_opts *o,
                      vb_ema_result *res, vb_error *err)
{
    size_t n_sel = 0, *sel = NULL;
    int rc = run_orders(set, k_lo, k_hi, o, res, &n_sel, &sel, err);
    double *sr = NULL, *si = NULL;
    if (!rc) {
        sr = vb_calloc(n_sel, sizeof *sr);
        si = vb_calloc(n_sel, sizeof *si);
        if (!sr || !si) rc = vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    if (!rc) rc = ema_modes_alloc(res, n_sel, err);
    for (size_t m = 0; !rc && m < n_sel; m++) {
        const vb_stab_pole *p = &res->stab.pole[sel[m]];
        ema_pole_from_modal(p->freq_hz, p->zeta, &sr[m], &si[m]);
        res->mode[m].stab_index = sel[m];
    }
    if (!rc) rc = ema_lsfd(set, k_lo, k_hi, n_sel, sr, si, o->residuals, res, err);
    free(sr);
    free(si);
    free(sel);
    return rc;
}

/* Peak and circle: the single-mode estimates, optionally refined by LSFD. */
static int single_mode(const vb_frfset *set, size_t k_lo, size_t k_hi, const vb_ema_opts *o,
                       vb_ema_result *res, vb_error *err)
{
    int rc = o->method == VB_EMA_PEAK ? ema_peak_pick(set, k_lo, k_hi, o, res, err)
                                      : ema_circle_fit(set, k_lo, k_hi, o, res, err);
    if (rc || !o->lsfd || res->n_modes == 0) return rc;
    double *sr = vb_calloc(res->n_modes, sizeof *sr), *si = vb_calloc(res->n_modes, sizeof *si);
    if (!sr || !si) rc = vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t m = 0; !rc && m < res->n_modes; m++) {
        sr[m] = res->mode[m].s_re;
        si[m] = res->mode[m].s_im;
    }
    if (!rc) rc = ema_lsfd(set, k_lo, k_hi, res->n_modes, sr, si, o->residuals, res, err);
    free(sr);
    free(si);
    return rc;
}

static void finish_modes(vb_ema_result *res)
{
    for (size_t m = 0; m < res->n_modes; m++) {
        vb_ema_mode *md = &res->mode[m];
        pole_to_modal(md->s_re, md->s_im, &md->freq_hz, &md->zeta);
        vb_shape_normalise(res->n_out, md->shape_re, md->shape_im);
        vb_mpc_mpd(res->n_out, md->shape_re, md->shape_im, &md->mpc, &md->mpd_deg);
    }
}

int vb_ema_identify(const vb_frfset *set, const vb_ema_opts *opts, vb_ema_result *out,
                    vb_error *err)
{
    memset(out, 0, sizeof *out);
    int rc = check_opts(opts, err);
    if (!rc) rc = vb_frfset_check(set, err);
    size_t k_lo = 0, k_hi = 0;
    size_t min_lines = opts->method <= VB_EMA_CIRCLE ? 5 : 4;
    if (!rc)
        rc = vb_frfset_band(set, opts->band_lo_hz, opts->band_hi_hz, min_lines, &k_lo, &k_hi, err);
    int lr_needs_w = opts->residuals && (opts->method >= VB_EMA_LSCE || opts->lsfd);
    if (!rc && lr_needs_w && set->freq_hz[k_lo] <= 0) k_lo++;
    if (!rc && k_hi - k_lo < min_lines)
        rc = vb_error_set(err, VB_EINVAL,
                          "band %g:%g Hz holds %zu lines above 0 Hz; at least %zu "
                          "needed",
                          opts->band_lo_hz, opts->band_hi_hz, k_hi - k_lo, min_lines);
    if (rc) return rc;
    out->method = opts->method;
    out->n_out = set->n_out;
    out->n_ref = set->n_ref;
    out->k_lo = k_lo;
    out->k_hi = k_hi;
    rc = opts->method >= VB_EMA_LSCE ? parametric(set, k_lo, k_hi, opts, out, err)
                                     : single_mode(set, k_lo, k_hi, opts, out, err);
    if (!rc) finish_modes(out);
    if (!rc && !out->fit_error) rc = ema_fit_error(set, out, err);
    if (rc) vb_ema_result_free(out);
    return rc;
}

/* (i w)^p as a complex number. */
void ema_iw_power(double w, int p, double *re, double *im)
{
    double r = 1, i = 0;
    for (int k = 0; k < p; k++) {
        double t = -i * w;
        i = r * w;
        r = t;
    }
    *re = r;
    *im = i;
}

int ema_kind_power(const vb_frfset *set)
{
    return set->kind == VB_FRF_KIND_UNKNOWN ? 0 : (int)set->kind;
}

int vb_ema_synthesise(const vb_frfset *set, const vb_ema_result *res, double *re, double *im,
                      vb_error *err)
{
    if (res->n_out != set->n_out || res->n_ref != set->n_ref || res->k_hi > set->n_freq ||
        res->k_lo >= res->k_hi)
        return vb_error_set(err, VB_EINVAL,
                            "EMA result (%zu x %zu FRFs, lines %zu..%zu) does not fit the set "
                            "(%zu x %zu, %zu lines)",
                            res->n_out, res->n_ref, res->k_lo, res->k_hi, set->n_out, set->n_ref,
                            set->n_freq);
    size_t nk = res->k_hi - res->k_lo, no = set->n_out;
    int p = ema_kind_power(set);
    for (size_t r = 0; r < set->n_ref; r++)
        for (size_t o = 0; o < no; o++) {
            size_t j = r * no + o;
            for (size_t k = 0; k < nk; k++) {
                double w = TWO_PI * set->freq_hz[res->k_lo + k], hr = 0, hi = 0;
                for (size_t m = 0; m < res->n_modes; m++) {
                    const vb_ema_mode *md = &res->mode[m];
                    double ar = md->resid_re[j], ai = md->resid_im[j];
                    /* A / (iw - s) + conj(A) / (iw - conj s) */
                    double d1r = -md->s_re, d1i = w - md->s_im, d2r = -md->s_re, d2i = w + md->s_im;
                    double n1 = d1r * d1r + d1i * d1i, n2 = d2r * d2r + d2i * d2i;
                    hr += (ar * d1r + ai * d1i) / n1 + (ar * d2r - ai * d2i) / n2;
                    hi += (ai * d1r - ar * d1i) / n1 + (-ai * d2r - ar * d2i) / n2;
                }
                if (res->ur_re) {
                    hr += res->ur_re[j];
                    hi += res->ur_im[j];
                    if (w > 0) {
                        hr -= res->lr_re[j] / (w * w);
                        hi -= res->lr_im[j] / (w * w);
                    }
                }
                double pr, pi;
                ema_iw_power(w, p, &pr, &pi);
                re[j * nk + k] = hr * pr - hi * pi;
                im[j * nk + k] = hr * pi + hi * pr;
            }
        }
    return VB_OK;
}

int ema_fit_error(const vb_frfset *set, vb_ema_result *res, vb_error *err)
{
    size_t nk = res->k_hi - res->k_lo, nf = set->n_out * set->n_ref;
    double *re = vb_malloc(nf * nk * sizeof *re), *im = vb_malloc(nf * nk * sizeof *im);
    res->fit_error = vb_calloc(nf, sizeof(double));
    int rc = re && im && res->fit_error ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    if (!rc) rc = vb_ema_synthesise(set, res, re, im, err);
    for (size_t j = 0; !rc && j < nf; j++) {
        const double *hr = set->re + j * set->n_freq + res->k_lo;
        const double *hi = set->im + j * set->n_freq + res->k_lo;
        double num = 0, den = 0;
        for (size_t k = 0; k < nk; k++) {
            double dr = re[j * nk + k] - hr[k], di = im[j * nk + k] - hi[k];
            num += dr * dr + di * di;
            den += hr[k] * hr[k] + hi[k] * hi[k];
        }
        res->fit_error[j] = den > 0 ? sqrt(num / den) : (num > 0 ? 1 : 0);
    }
    free(re);
    free(im);
    return rc;
}

/* Shapes from the residues of mode m: the dominant left singular vector of
 * the n_out x n_ref residue matrix (n_ref > 1), else the residue column. */
int ema_shape_from_residues(vb_ema_result *res, size_t m, vb_error *err)
{
    vb_ema_mode *md = &res->mode[m];
    size_t no = res->n_out;
    if (res->n_ref == 1) {
        memcpy(md->shape_re, md->resid_re, no * sizeof(double));
        memcpy(md->shape_im, md->resid_im, no * sizeof(double));
        return VB_OK;
    }
    return ema_dominant_vector(no, res->n_ref, md->resid_re, md->resid_im, md->shape_re,
                               md->shape_im, err);
}
