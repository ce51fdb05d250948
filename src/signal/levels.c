/*
 * levels.c: statistics of a record, band RMS from a PSD, ISO 10816-3 zones
 * (vibra/levels.h).
 *
 * Moments are updated one sample at a time with the Welford/Terriberry
 * recurrences (no cancellation for records of millions of samples with an
 * offset), so a record can be pushed block by block.
 */
#include <math.h>
#include <string.h>

#include "base/enum_internal.h"
#include "base/util_internal.h"
#include "vibra/signal/levels.h"

void vb_stats_init(vb_stats *s)
{
    memset(s, 0, sizeof *s);
    s->min = INFINITY;
    s->max = -INFINITY;
}

void vb_stats_push(vb_stats *s, size_t n, const double *x)
{
    for (size_t i = 0; i < n; i++) {
        double n1 = (double)s->n, nn = n1 + 1.0;
        double d = x[i] - s->mean, dn = d / nn, dn2 = dn * dn, t1 = d * dn * n1;
        s->mean += dn;
        s->m4 += t1 * dn2 * (nn * nn - 3.0 * nn + 3.0) + 6.0 * dn2 * s->m2 - 4.0 * dn * s->m3;
        s->m3 += t1 * dn * (nn - 2.0) - 3.0 * dn * s->m2;
        s->m2 += t1;
        s->sum_sq += x[i] * x[i];
        s->n++;
        if (x[i] < s->min) s->min = x[i];
        if (x[i] > s->max) s->max = x[i];
    }
}

int vb_stats_result_get(const vb_stats *s, vb_stats_result *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    if (s->n == 0) return vb_error_set(err, VB_EINVAL, "no samples");
    double n = (double)s->n;
    out->n = s->n;
    out->mean = s->mean;
    out->rms = sqrt(s->sum_sq / n);
    out->std = sqrt(s->m2 / n);
    out->peak = fmax(fabs(s->min), fabs(s->max));
    out->peak_to_peak = s->max - s->min;
    if (!(out->rms > 0) || !(s->m2 > 0))
        return vb_error_set(err, VB_EINVAL,
                            "the signal is constant: crest factor and "
                            "kurtosis are undefined");
    out->crest = out->peak / out->rms;
    out->kurtosis = n * s->m4 / (s->m2 * s->m2);
    out->skewness = sqrt(n) * s->m3 / pow(s->m2, 1.5);
    return VB_OK;
}

int vb_levels_band_rms(const vb_spectrum *psd, double f_lo_hz, double f_hi_hz, int times,
                       double *rms, vb_error *err)
{
    *rms = 0;
    if (psd->scaling != VB_SCALE_PSD || psd->integrated)
        return vb_error_set(err, VB_EINVAL, "band RMS needs an unintegrated PSD");
    if (times < 0 || times > 2) return vb_error_set(err, VB_EINVAL, "integrate 0, 1 or 2 times");
    if (!(f_lo_hz < f_hi_hz) || (times > 0 && !(f_lo_hz > 0)) || f_lo_hz < 0)
        return vb_error_set(err, VB_EINVAL, "band %g-%g Hz is empty or starts at 0", f_lo_hz,
                            f_hi_hz);
    if (f_hi_hz > 0.5 * psd->fs_hz * (1 + 1e-12))
        return vb_error_set(err, VB_EINVAL, "band edge %g Hz is above Nyquist (%g Hz)", f_hi_hz,
                            0.5 * psd->fs_hz);
    double sum = 0;
    size_t used = 0;
    for (size_t k = 0; k < psd->n_bins; k++) {
        double f = psd->freq_hz[k];
        if (f < f_lo_hz || f > f_hi_hz) continue;
        sum += psd->value[k] / pow(VB_TWO_PI * f, 2.0 * times) * psd->df_hz;
        used++;
    }
    if (used == 0)
        return vb_error_set(err, VB_EINVAL, "no spectral line in %g-%g Hz (df %g Hz)", f_lo_hz,
                            f_hi_hz, psd->df_hz);
    *rms = sqrt(sum);
    return VB_OK;
}

/* ISO 10816-3:2009 Table A.1 (group 1) and A.2 (group 2), velocity RMS mm/s. */
static const double iso_bounds[2][2][3] = {
    {{2.3, 4.5, 7.1}, {3.5, 7.1, 11.0}}, /* group 1: rigid, flexible */
    {{1.4, 2.8, 4.5}, {2.3, 4.5, 7.1}},  /* group 2: rigid, flexible */
};

static const char *const iso_meaning[4] = {
    "newly commissioned machines",
    "acceptable for unrestricted long-term operation",
    "unsatisfactory for long-term continuous operation; plan remedial action",
    "severe enough to cause damage",
};

int vb_iso10816_zone(double v_rms_mm_s, vb_iso_group group, vb_iso_foundation foundation,
                     vb_iso_zone *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    if (group != VB_ISO_GROUP1 && group != VB_ISO_GROUP2)
        return vb_error_set(err, VB_EINVAL, "ISO 10816-3 machine group must be 1 or 2");
    if (foundation != VB_ISO_RIGID && foundation != VB_ISO_FLEXIBLE)
        return vb_error_set(err, VB_EINVAL, "foundation must be rigid or flexible");
    if (!(v_rms_mm_s >= 0) || !isfinite(v_rms_mm_s))
        return vb_error_set(err, VB_EINVAL, "velocity must be finite and >= 0");
    const double *b = iso_bounds[group - 1][foundation];
    int z = 0;
    while (z < 3 && v_rms_mm_s >= b[z])
        z++;
    out->zone = (char)('A' + z);
    out->ab_mm_s = b[0];
    out->bc_mm_s = b[1];
    out->cd_mm_s = b[2];
    out->meaning = iso_meaning[z];
    return VB_OK;
}

static const vb_enum_entry foundation_names[] = {{"rigid", VB_ISO_RIGID},
                                                  {"flexible", VB_ISO_FLEXIBLE}};

const char *vb_iso_foundation_name(vb_iso_foundation f)
{
    return vb_enum_name(foundation_names, VB_ENUM_COUNT(foundation_names), (int)f, "unknown");
}

int vb_iso_foundation_parse(const char *s, vb_iso_foundation *f, vb_error *err)
{
    int v;
    int st = vb_enum_parse(foundation_names, VB_ENUM_COUNT(foundation_names), s, "foundation", &v,
                           err);
    if (st == VB_OK) *f = (vb_iso_foundation)v;
    return st;
}
