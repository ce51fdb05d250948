/*
 * ema_write.c: the EMA result as a table, a stabilisation listing and JSON
 * (vibra/write/ema_write.h).
 */
#include "vibra/write/ema_write.h"
#include "vibra/base/alloc.h"
#include "vibra/base/error.h"
#include "vibra/ident/mac.h"
#include "vibra/write/json.h"
#include "write/finite_impl.h"
#include "write/stab_json_impl.h"

#include <math.h>
#include <stdlib.h>

static int result_finite(const vb_ema_result *r)
{
    size_t no = r->n_out, nf = r->n_out * r->n_ref;
    for (size_t m = 0; m < r->n_modes; m++) {
        const vb_ema_mode *md = &r->mode[m];
        double v[4] = {md->freq_hz, md->zeta, md->mpc, md->mpd_deg};
        if (!vb_write_finite(4, v) || !vb_write_finite(no, md->shape_re) ||
            !vb_write_finite(no, md->shape_im))
            return 0;
    }
    for (size_t p = 0; p < r->stab.n_poles; p++) {
        double v[2] = {r->stab.pole[p].freq_hz, r->stab.pole[p].zeta};
        if (!vb_write_finite(2, v)) return 0;
    }
    return vb_write_finite(r->fit_error ? nf : 0, r->fit_error);
}

static void fit_summary(const vb_ema_result *r, double *mean, double *worst, size_t *jw)
{
    size_t nf = r->n_out * r->n_ref;
    *mean = *worst = 0;
    *jw = 0;
    for (size_t j = 0; r->fit_error && j < nf; j++) {
        *mean += r->fit_error[j] / (double)nf;
        if (r->fit_error[j] > *worst) *worst = r->fit_error[j], *jw = j;
    }
}

int vb_ema_write_table(FILE *out, const vb_frfset *set, const vb_ema_result *r)
{
    if (!result_finite(r)) return VB_ERANGE;
    fprintf(out, "# EMA (%s), %zu responses x %zu references, band %.6g..%.6g Hz\n",
            vb_ema_method_name(r->method), r->n_out, r->n_ref, set->freq_hz[r->k_lo],
            set->freq_hz[r->k_hi - 1]);
    fprintf(out, "%4s  %12s  %9s  %7s  %8s\n", "mode", "freq_hz", "zeta_pct", "mpc", "mpd_deg");
    for (size_t m = 0; m < r->n_modes; m++) {
        const vb_ema_mode *md = &r->mode[m];
        fprintf(out, "%4zu  %12.6g  %9.4g  %7.4f  %8.3f\n", m + 1, md->freq_hz, 100 * md->zeta,
                md->mpc, md->mpd_deg);
    }
    double mean, worst;
    size_t jw;
    fit_summary(r, &mean, &worst, &jw);
    if (r->fit_error) {
        char a[VB_DOF_NAME_MAX + 8], b[VB_DOF_NAME_MAX + 8];
        vb_dof_label_format(&set->out[jw % r->n_out], a, sizeof a);
        vb_dof_label_format(&set->ref[jw / r->n_out], b, sizeof b);
        fprintf(out,
                "# fit error |H_synth - H| / |H| over the band: mean %.3g, worst %.3g (%s/%s)%s\n",
                mean, worst, a, b, r->ur_re ? ", with upper and lower residuals" : "");
    }
    return ferror(out) ? VB_EIO : VB_OK;
}

static const char STATUS_CHAR[] = {'o', 'f', 'd', 'v', '+'};

int vb_ema_write_stab(FILE *out, const vb_ema_result *r)
{
    if (!result_finite(r)) return VB_ERANGE;
    const vb_stab_diagram *d = &r->stab;
    fprintf(out, "# stabilisation: o new, f frequency, d frequency + damping, v frequency + "
                 "vector, + stable\n");
    for (size_t i = 0; i < d->n_orders; i++) {
        fprintf(out, "order %3zu:", d->order[i]);
        for (size_t p = d->first[i]; p < d->first[i + 1]; p++) {
            const vb_stab_pole *q = &d->pole[p];
            unsigned st = (unsigned)q->status;
            fprintf(out, " %.5g%c", q->freq_hz, st < sizeof STATUS_CHAR ? STATUS_CHAR[st] : '?');
        }
        fputc('\n', out);
    }
    return ferror(out) ? VB_EIO : VB_OK;
}

static void json_modes(vb_json *js, const vb_frfset *set, const vb_ema_result *r)
{
    char lab[VB_DOF_NAME_MAX + 8];
    vb_json_array_begin(js, "modes");
    for (size_t m = 0; m < r->n_modes; m++) {
        const vb_ema_mode *md = &r->mode[m];
        vb_json_object_begin(js, NULL);
        vb_json_number(js, "freq_hz", md->freq_hz);
        vb_json_number(js, "zeta", md->zeta);
        vb_json_number(js, "mpc", md->mpc);
        vb_json_number(js, "mpd_deg", md->mpd_deg);
        vb_json_array_begin(js, "shape");
        for (size_t o = 0; o < r->n_out; o++) {
            vb_dof_label_format(&set->out[o], lab, sizeof lab);
            vb_json_object_begin(js, NULL);
            vb_json_string(js, "dof", lab);
            vb_json_number(js, "re", md->shape_re[o]);
            vb_json_number(js, "im", md->shape_im[o]);
            vb_json_object_end(js);
        }
        vb_json_array_end(js);
        vb_json_object_end(js);
    }
    vb_json_array_end(js);
}

static void json_fit(vb_json *js, const vb_frfset *set, const vb_ema_result *r)
{
    char a[VB_DOF_NAME_MAX + 8], b[VB_DOF_NAME_MAX + 8];
    vb_json_array_begin(js, "fit_error");
    for (size_t j = 0; j < r->n_out * r->n_ref; j++) {
        vb_dof_label_format(&set->out[j % r->n_out], a, sizeof a);
        vb_dof_label_format(&set->ref[j / r->n_out], b, sizeof b);
        vb_json_object_begin(js, NULL);
        vb_json_string(js, "dof", a);
        vb_json_string(js, "ref", b);
        vb_json_number(js, "rel_error", r->fit_error[j]);
        vb_json_object_end(js);
    }
    vb_json_array_end(js);
}

/* The auto-MAC of the identified shapes, n_modes^2 (vb_malloc'ed; NULL: none or no memory). */
static double *auto_mac(const vb_ema_result *r)
{
    size_t nm = r->n_modes, no = r->n_out;
    if (nm == 0) return NULL;
    double *re = vb_malloc(nm * no * sizeof *re), *im = vb_malloc(nm * no * sizeof *im);
    double *mac = vb_malloc(nm * nm * sizeof *mac);
    if (re && im && mac) {
        for (size_t m = 0; m < nm; m++)
            for (size_t o = 0; o < no; o++) {
                re[m * no + o] = r->mode[m].shape_re[o];
                im[m * no + o] = r->mode[m].shape_im[o];
            }
        vb_mac_matrix(no, nm, re, im, no, nm, re, im, no, mac);
    } else {
        free(mac);
        mac = NULL;
    }
    free(re);
    free(im);
    return mac;
}

int vb_ema_write_json(FILE *out, const vb_frfset *set, const vb_ema_result *r)
{
    if (!result_finite(r)) return VB_ERANGE;
    double *mac = auto_mac(r);
    if (r->n_modes && !mac) return VB_ENOMEM;
    char lab[VB_DOF_NAME_MAX + 8];
    vb_json js;
    vb_json_init(&js, out);
    vb_json_object_begin(&js, NULL);
    vb_json_string(&js, "method", vb_ema_method_name(r->method));
    vb_json_array_begin(&js, "band_hz");
    vb_json_number(&js, NULL, set->freq_hz[r->k_lo]);
    vb_json_number(&js, NULL, set->freq_hz[r->k_hi - 1]);
    vb_json_array_end(&js);
    vb_json_array_begin(&js, "dofs");
    for (size_t o = 0; o < r->n_out; o++) {
        vb_dof_label_format(&set->out[o], lab, sizeof lab);
        vb_json_string(&js, NULL, lab);
    }
    vb_json_array_end(&js);
    json_modes(&js, set, r);
    if (r->stab.n_orders) stab_json_write(&js, &r->stab);
    vb_json_array_begin(&js, "auto_mac");
    for (size_t i = 0; i < r->n_modes; i++) {
        vb_json_array_begin(&js, NULL);
        for (size_t k = 0; k < r->n_modes; k++)
            vb_json_number(&js, NULL, mac[i * r->n_modes + k]);
        vb_json_array_end(&js);
    }
    vb_json_array_end(&js);
    if (r->fit_error) json_fit(&js, set, r);
    vb_json_object_end(&js);
    vb_json_finish(&js);
    free(mac);
    return vb_json_status(&js);
}
