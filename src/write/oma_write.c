/*
 * oma_write.c: OMA results as a table and as the identified-modes JSON
 * (vibra/write/oma_write.h).
 *
 * The table lists per mode the frequency, damping ratio, MPC, MPD and the
 * shape as magnitude and phase per channel (largest component 1 at 0 deg),
 * then the auto-MAC matrix; the JSON follows the contract shared with
 * `vibra ema` (re and im per DOF).
 */
#include <math.h>
#include <stdlib.h>

#include "write/finite_impl.h"
#include "write/stab_json_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/write/json.h"
#include "vibra/write/oma_write.h"

#define RAD_TO_DEG 57.29577951308232

static int result_finite(const vb_oma_result *r)
{
    for (size_t j = 0; j < r->n_modes; j++) {
        const vb_oma_mode *m = &r->mode[j];
        if (!isfinite(m->freq_hz) || isinf(m->zeta) || !isfinite(m->mpc) ||
            !isfinite(m->mpd_deg) || !vb_write_finite(r->n_channels, m->shape_re) ||
            !vb_write_finite(r->n_channels, m->shape_im))
            return 0;
    }
    for (size_t p = 0; p < r->stab.n_poles; p++)
        if (!isfinite(r->stab.pole[p].freq_hz) || !isfinite(r->stab.pole[p].zeta)) return 0;
    return 1;
}

/* The n_modes x n_modes auto-MAC (vb_malloc'ed; NULL when there are no modes
 * or no memory: *ok tells which). */
static double *auto_mac(const vb_oma_result *r, int *ok)
{
    size_t n = r->n_modes;
    *ok = 1;
    if (!n) return NULL;
    double *mac = vb_malloc(n * n * sizeof *mac);
    if (mac)
        vb_oma_auto_mac(r, mac);
    else
        *ok = 0;
    return mac;
}

static double band_hi(const vb_signal *sig, const vb_oma_opts *o)
{
    return o->band_hi_hz > 0 ? o->band_hi_hz : 0.5 * sig->fs_hz;
}

int vb_oma_write_table(FILE *out, const vb_signal *sig, const vb_oma_opts *opts,
                       const vb_oma_result *res)
{
    if (!result_finite(res)) return VB_ERANGE;
    int ok;
    double *mac = auto_mac(res, &ok);
    if (!ok) return VB_ENOMEM;
    size_t l = res->n_channels;
    fprintf(out, "# %s, band %g:%g Hz, %zu channels, %zu modes\n",
            vb_oma_method_name(res->method), opts->band_lo_hz, band_hi(sig, opts), l,
            res->n_modes);
    fprintf(out, "%4s %12s %9s %7s %8s", "", "", "", "", "");
    for (size_t c = 0; c < l; c++)
        fprintf(out, "  %16.16s", sig->names[c]);
    fprintf(out, "\n%4s %12s %9s %7s %8s", "mode", "freq_hz", "zeta", "mpc", "mpd_deg");
    for (size_t c = 0; c < l; c++)
        fprintf(out, "  %7s %8s", "|u|", "deg");
    fprintf(out, "\n");
    for (size_t j = 0; j < res->n_modes; j++) {
        const vb_oma_mode *m = &res->mode[j];
        fprintf(out, "%4zu %12.6g ", j + 1, m->freq_hz);
        if (isfinite(m->zeta))
            fprintf(out, "%9.5f", m->zeta);
        else
            fprintf(out, "%9s", "-");
        fprintf(out, " %7.4f %8.3f", m->mpc, m->mpd_deg);
        for (size_t c = 0; c < l; c++) {
            double a = hypot(m->shape_re[c], m->shape_im[c]);
            double ph = a > 0 ? atan2(m->shape_im[c], m->shape_re[c]) * RAD_TO_DEG : 0;
            fprintf(out, "  %7.4f %8.1f", a, ph);
        }
        fprintf(out, "\n");
    }
    if (res->n_modes) {
        fprintf(out, "\nauto-MAC\n%4s", "");
        for (size_t k = 0; k < res->n_modes; k++)
            fprintf(out, " %7zu", k + 1);
        fprintf(out, "\n");
        for (size_t j = 0; j < res->n_modes; j++) {
            fprintf(out, "%4zu", j + 1);
            for (size_t k = 0; k < res->n_modes; k++)
                fprintf(out, " %7.4f", mac[j * res->n_modes + k]);
            fprintf(out, "\n");
        }
    }
    if (res->stab.n_orders)
        fprintf(out, "\nstabilisation: %zu orders (%zu to %zu), %zu poles\n", res->stab.n_orders,
                res->stab.order[0], res->stab.order[res->stab.n_orders - 1], res->stab.n_poles);
    free(mac);
    return ferror(out) ? VB_EIO : VB_OK;
}

int vb_oma_write_json(FILE *out, const vb_signal *sig, const vb_oma_opts *opts,
                      const vb_oma_result *res)
{
    if (!result_finite(res)) return VB_ERANGE;
    int ok;
    double *mac = auto_mac(res, &ok);
    if (!ok) return VB_ENOMEM;
    size_t l = res->n_channels, n = res->n_modes;
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "method", vb_oma_method_name(res->method));
    vb_json_array_begin(&j, "band_hz");
    vb_json_number(&j, NULL, opts->band_lo_hz);
    vb_json_number(&j, NULL, band_hi(sig, opts));
    vb_json_array_end(&j);
    vb_json_array_begin(&j, "dofs");
    for (size_t c = 0; c < l; c++)
        vb_json_string(&j, NULL, sig->names[c]);
    vb_json_array_end(&j);
    vb_json_array_begin(&j, "modes");
    for (size_t k = 0; k < n; k++) {
        const vb_oma_mode *m = &res->mode[k];
        vb_json_object_begin(&j, NULL);
        vb_json_number(&j, "freq_hz", m->freq_hz);
        if (isfinite(m->zeta)) vb_json_number(&j, "zeta", m->zeta);
        vb_json_number(&j, "mpc", m->mpc);
        vb_json_number(&j, "mpd_deg", m->mpd_deg);
        vb_json_array_begin(&j, "shape");
        for (size_t c = 0; c < l; c++) {
            vb_json_object_begin(&j, NULL);
            vb_json_string(&j, "dof", sig->names[c]);
            vb_json_number(&j, "re", m->shape_re[c]);
            vb_json_number(&j, "im", m->shape_im[c]);
            vb_json_object_end(&j);
        }
        vb_json_array_end(&j);
        vb_json_object_end(&j);
    }
    vb_json_array_end(&j);
    if (res->stab.n_orders) stab_json_write(&j, &res->stab);
    vb_json_array_begin(&j, "auto_mac");
    for (size_t a = 0; a < n; a++) {
        vb_json_array_begin(&j, NULL);
        for (size_t b = 0; b < n; b++)
            vb_json_number(&j, NULL, mac[a * n + b]);
        vb_json_array_end(&j);
    }
    vb_json_array_end(&j);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    free(mac);
    return vb_json_status(&j);
}
