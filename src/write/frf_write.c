/*
 * frf_write.c: FRF and peak output (layout in vibra/frf_io.h).
 */
#include <math.h>

#include "base/util_internal.h"
#include "vibra/write/response_write.h"
#include "write/finite_impl.h"
#include "vibra/write/json.h"

static double phase_deg(double re, double im)
{
    return atan2(im, re) * 180.0 / VB_PI;
}

static void comment(FILE *out, const vb_frf *f, const vb_frf_labels *l)
{
    fprintf(out, "# %s, input %s, output %s, method %s\n", vb_frf_quantity_name(f->quantity),
            l->input ? l->input : "ground motion", l->output ? l->output : "ground",
            l->method ? l->method : "direct");
    fprintf(out, "# abs in %s, phase_deg in degrees\n", f->unit);
}

static int frf_finite(const vb_frf *f)
{
    return vb_write_finite(f->n, f->freq_hz) && vb_write_finite(f->n, f->re) &&
           vb_write_finite(f->n, f->im);
}

int vb_frf_write_csv(FILE *out, const vb_frf *f, const vb_frf_labels *l)
{
    if (!frf_finite(f)) return VB_ERANGE;
    comment(out, f, l);
    fprintf(out, "freq_hz,re,im,abs,phase_deg\n");
    for (size_t k = 0; k < f->n; k++)
        fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g\n", f->freq_hz[k], f->re[k], f->im[k],
                hypot(f->re[k], f->im[k]), phase_deg(f->re[k], f->im[k]));
    return ferror(out) ? VB_EIO : VB_OK;
}

int vb_frf_write_peaks_csv(FILE *out, const vb_frf *f, const vb_frf_labels *l)
{
    if (!frf_finite(f)) return VB_ERANGE;
    comment(out, f, l);
    if (l->peaks_note) fprintf(out, "# no peaks: %s\n", l->peaks_note);
    fprintf(out, "peak,freq_hz,amplitude,phase_deg,f1_hz,f2_hz,q,zeta\n");
    for (size_t k = 0; k < f->n_peaks; k++) {
        const vb_frf_peak *p = &f->peaks[k];
        fprintf(out, "%zu,%.17g,%.17g,%.17g", k + 1, p->freq_hz, p->amplitude, p->phase_deg);
        if (p->has_bandwidth)
            fprintf(out, ",%.17g,%.17g,%.17g,%.17g\n", p->f1_hz, p->f2_hz, p->q, p->zeta);
        else
            fprintf(out, ",,,,\n");
    }
    return ferror(out) ? VB_EIO : VB_OK;
}

typedef double (*column_fn)(const vb_frf *f, size_t k);
static double col_f(const vb_frf *f, size_t k)
{
    return f->freq_hz[k];
}
static double col_re(const vb_frf *f, size_t k)
{
    return f->re[k];
}
static double col_im(const vb_frf *f, size_t k)
{
    return f->im[k];
}
static double col_abs(const vb_frf *f, size_t k)
{
    return hypot(f->re[k], f->im[k]);
}
static double col_phase(const vb_frf *f, size_t k)
{
    return phase_deg(f->re[k], f->im[k]);
}

static void peaks_json(vb_json *j, const vb_frf *f)
{
    vb_json_array_begin(j, "peaks");
    for (size_t k = 0; k < f->n_peaks; k++) {
        const vb_frf_peak *p = &f->peaks[k];
        vb_json_object_begin(j, NULL);
        vb_json_number(j, "freq_hz", p->freq_hz);
        vb_json_number(j, "amplitude", p->amplitude);
        vb_json_number(j, "phase_deg", p->phase_deg);
        vb_json_optional(j, "f1_hz", p->f1_hz); /* NaN (no bandwidth) is written as null */
        vb_json_optional(j, "f2_hz", p->f2_hz);
        vb_json_optional(j, "q", p->q);
        vb_json_optional(j, "zeta", p->zeta);
        vb_json_object_end(j);
    }
    vb_json_array_end(j);
}

int vb_frf_write_json(FILE *out, const vb_frf *f, const vb_frf_labels *l)
{
    if (!frf_finite(f)) return VB_ERANGE;
    static const char *const names[] = {"freq_hz", "re", "im", "abs", "phase_deg"};
    static const column_fn cols[] = {col_f, col_re, col_im, col_abs, col_phase};
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "quantity", vb_frf_quantity_name(f->quantity));
    vb_json_string(&j, "input", l->input);
    vb_json_string(&j, "output", l->output);
    vb_json_string(&j, "method", l->method);
    vb_json_string(&j, "unit", f->unit);
    vb_json_integer(&j, "points", (long long)f->n);
    for (size_t c = 0; c < 5; c++) {
        vb_json_array_begin(&j, names[c]);
        for (size_t k = 0; k < f->n; k++)
            vb_json_number(&j, NULL, cols[c](f, k));
        vb_json_array_end(&j);
    }
    peaks_json(&j, f);
    if (l->peaks_note) vb_json_string(&j, "peaks_note", l->peaks_note);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}
