/*
 * signal_report.c: levels, diagnosis, damping and FRF-estimate results as
 * tables (for people) and JSON / CSV (for programs) (vibra/signal_write.h).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/util_internal.h"
#include "write/finite_impl.h"
#include "vibra/write/json.h"
#include "vibra/write/signal_write.h"

/* ---- levels --------------------------------------------------------------- */

/* The numbers the levels writers print, all finite (finite_impl.h). */
static int levels_finite(const vb_levels_report *r)
{
    const vb_stats_result *s = &r->stats;
    const double v[] = {
        s->rms,   s->peak,     s->peak_to_peak, s->mean,
        s->crest, s->kurtosis, s->skewness,     r->has_velocity ? r->velocity_rms_mm_s : 0};
    const vb_octave *o = r->octave;
    return vb_write_finite(sizeof v / sizeof v[0], v) &&
           (!o || (vb_write_finite(o->n_bands, o->rms) &&
                   vb_write_finite(o->n_bands, o->level_db) && isfinite(o->band_sum_db) &&
                   isfinite(o->overall_rms) && (o->a_weight || isfinite(o->overall_db))));
}

static void stats_table(FILE *out, const vb_levels_report *r)
{
    const vb_stats_result *s = &r->stats;
    fprintf(out, "signal '%s' channel '%s': %zu samples at %g Hz (%.4g s), unit %s\n", r->file,
            r->channel, s->n, r->fs_hz, (double)s->n / r->fs_hz, r->unit[0] ? r->unit : "-");
    fprintf(out, "  rms           %12.6g %s\n", s->rms, r->unit);
    fprintf(out, "  peak          %12.6g %s\n", s->peak, r->unit);
    fprintf(out, "  peak-to-peak  %12.6g %s\n", s->peak_to_peak, r->unit);
    fprintf(out, "  mean          %12.6g %s\n", s->mean, r->unit);
    fprintf(out, "  crest factor  %12.4f\n", s->crest);
    fprintf(out, "  kurtosis      %12.4f   (normal 3)\n", s->kurtosis);
    fprintf(out, "  skewness      %12.4f\n", s->skewness);
}

int vb_levels_write_table(FILE *out, const vb_levels_report *r)
{
    if (!levels_finite(r)) return VB_ERANGE;
    stats_table(out, r);
    if (r->has_velocity)
        fprintf(out, "  velocity rms  %12.4g mm/s  (%g-%g Hz, from the %s PSD)\n",
                r->velocity_rms_mm_s, r->band_lo_hz, r->band_hi_hz,
                r->velocity_measured ? "velocity" : "acceleration");
    if (r->has_zone)
        fprintf(out,
                "  ISO 10816-3 zone %c (group %d, %s foundation; A/B %.3g, B/C %.3g, C/D "
                "%.3g mm/s): %s\n",
                r->zone.zone, r->group, r->foundation, r->zone.ab_mm_s, r->zone.bc_mm_s,
                r->zone.cd_mm_s, r->zone.meaning);
    const vb_octave *o = r->octave;
    if (!o) return ferror(out) ? VB_EIO : VB_OK;
    fprintf(out, "\n1/%d-octave bands (IEC 61260-1 base 10), dB re %g %s%s:\n", o->fraction, o->ref,
            r->level_unit, o->a_weight ? ", A-weighted (IEC 61672-1)" : "");
    fprintf(out, "%10s %12s %12s %12s %10s\n", "nominal_hz", "lower_hz", "upper_hz", "rms",
            "level_db");
    for (size_t b = 0; b < o->n_bands; b++)
        fprintf(out, "%10g %12.5g %12.5g %12.5g %10.2f\n", o->nominal_hz[b], o->lower_hz[b],
                o->upper_hz[b], o->rms[b], o->level_db[b]);
    fprintf(out, "%10s %38s %10.2f  (energy sum of the bands; overlapping skirts count twice)\n",
            "band sum", "", o->band_sum_db);
    if (isnan(o->overall_db))
        fprintf(out, "%10s %38s %10s  (broadband, not A-weighted here: %.5g %s rms unweighted)\n",
                "overall", "", "n/a", o->overall_rms, r->level_unit);
    else
        fprintf(out, "%10s %38s %10.2f  (broadband rms %.5g %s, mean removed)\n", "overall", "",
                o->overall_db, o->overall_rms, r->level_unit);
    return ferror(out) ? VB_EIO : VB_OK;
}

static void octave_json(vb_json *j, const vb_levels_report *r)
{
    const vb_octave *o = r->octave;
    vb_json_object_begin(j, "octave_bands");
    vb_json_integer(j, "fraction", o->fraction);
    vb_json_string(j, "standard", "IEC 61260-1:2014 base 10");
    vb_json_bool(j, "a_weighted", o->a_weight);
    vb_json_number(j, "db_ref", o->ref);
    vb_json_string(j, "db_ref_unit", r->level_unit);
    vb_json_number(j, "overall_rms", o->overall_rms);
    vb_json_optional(j, "overall_db", o->overall_db); /* null when A-weighted */
    vb_json_number(j, "band_sum_db", o->band_sum_db);
    vb_json_array_begin(j, "bands");
    for (size_t b = 0; b < o->n_bands; b++) {
        vb_json_object_begin(j, NULL);
        vb_json_number(j, "nominal_hz", o->nominal_hz[b]);
        vb_json_number(j, "centre_hz", o->centre_hz[b]);
        vb_json_number(j, "lower_hz", o->lower_hz[b]);
        vb_json_number(j, "upper_hz", o->upper_hz[b]);
        vb_json_number(j, "rms", o->rms[b]);
        vb_json_number(j, "level_db", o->level_db[b]);
        vb_json_object_end(j);
    }
    vb_json_array_end(j);
    vb_json_object_end(j);
}

int vb_levels_write_json(FILE *out, const vb_levels_report *r)
{
    if (!levels_finite(r)) return VB_ERANGE;
    vb_json j;
    const vb_stats_result *s = &r->stats;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "file", r->file);
    vb_json_string(&j, "channel", r->channel);
    vb_json_string(&j, "unit", r->unit);
    vb_json_number(&j, "fs_hz", r->fs_hz);
    vb_json_integer(&j, "n_samples", (long long)s->n);
    vb_json_number(&j, "rms", s->rms);
    vb_json_number(&j, "peak", s->peak);
    vb_json_number(&j, "peak_to_peak", s->peak_to_peak);
    vb_json_number(&j, "mean", s->mean);
    vb_json_number(&j, "crest_factor", s->crest);
    vb_json_number(&j, "kurtosis", s->kurtosis);
    vb_json_number(&j, "skewness", s->skewness);
    if (r->has_velocity) {
        vb_json_number(&j, "velocity_rms_mm_s", r->velocity_rms_mm_s);
        vb_json_number(&j, "velocity_band_lo_hz", r->band_lo_hz);
        vb_json_number(&j, "velocity_band_hi_hz", r->band_hi_hz);
        vb_json_string(&j, "velocity_from", r->velocity_measured ? "velocity" : "acceleration");
    }
    if (r->has_zone) {
        vb_json_object_begin(&j, "iso10816_3");
        char z[2] = {r->zone.zone, '\0'};
        vb_json_string(&j, "zone", z);
        vb_json_integer(&j, "group", r->group);
        vb_json_string(&j, "foundation", r->foundation);
        vb_json_number(&j, "ab_mm_s", r->zone.ab_mm_s);
        vb_json_number(&j, "bc_mm_s", r->zone.bc_mm_s);
        vb_json_number(&j, "cd_mm_s", r->zone.cd_mm_s);
        vb_json_string(&j, "meaning", r->zone.meaning);
        vb_json_object_end(&j);
    }
    if (r->octave) octave_json(&j, r);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}

/* ---- diagnosis ------------------------------------------------------------ */

static int lines_finite(const vb_line *l, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(l[i].expected_hz) || (l[i].found && !isfinite(l[i].freq_hz)) ||
            !isfinite(l[i].amplitude) || !isfinite(l[i].snr)) /* freq_hz NAN: not found */
            return 0;
    return 1;
}

static int diagnosis_finite(const vb_diagnosis *d)
{
    return isfinite(d->shaft_hz) && isfinite(d->velocity_rms_mm_s) && isfinite(d->accel_rms) &&
           lines_finite(d->lines, d->n_lines) && lines_finite(d->env_lines, d->n_env_lines);
}

static void lines_table(FILE *out, const char *title, const vb_line *l, size_t n, const char *unit)
{
    if (n == 0) return;
    fprintf(out, "\n%s:\n%-12s %12s %12s %12s %8s\n", title, "line", "expected_hz", "found_hz",
            unit, "x_floor");
    for (size_t i = 0; i < n; i++) {
        if (l[i].found) {
            fprintf(out, "%-12s %12.5g %12.5g %12.4g %8.1f\n", l[i].label, l[i].expected_hz,
                    l[i].freq_hz, l[i].amplitude, l[i].snr);
            continue;
        }
        fprintf(out, "%-12s %12.5g %12s %12s %8s  %s%s\n", l[i].label, l[i].expected_hz, "-", "-",
                "-", l[i].claimed_by[0] ? "no other peak: the line is " : "no peak in the window",
                l[i].claimed_by);
    }
}

int vb_diagnosis_write_table(FILE *out, const vb_diagnosis *d, const vb_diagnosis_context *c)
{
    if (!diagnosis_finite(d)) return VB_ERANGE;
    fprintf(out, "signal '%s' channel '%s'\n", c->file, c->channel);
    fprintf(out, "running speed %.5g Hz (%.5g rpm)%s\n", d->shaft_hz, 60 * d->shaft_hz,
            d->shaft_estimated ? ", ESTIMATED from the largest 5-120 Hz velocity line" : "");
    fprintf(out, "overall velocity %.4g mm/s rms, acceleration %.4g m/s^2 rms\n",
            d->velocity_rms_mm_s, d->accel_rms);
    lines_table(out, "spectrum lines (orders: velocity mm/s rms; gear: m/s^2 rms)", d->lines,
                d->n_lines, "amplitude");
    if (d->envelope.spectrum.n_bins) {
        fprintf(out, "\nenvelope band %.5g-%.5g Hz%s\n", d->envelope.f_lo_hz, d->envelope.f_hi_hz,
                d->envelope.by_kurtosis ? " (chosen by spectral kurtosis)" : "");
        lines_table(out, "envelope lines (m/s^2 rms)", d->env_lines, d->n_env_lines, "amplitude");
    }
    fprintf(out, "\nfindings:\n");
    if (d->n_findings == 0) fprintf(out, "  none: no fault pattern stands out\n");
    for (size_t i = 0; i < d->n_findings; i++)
        fprintf(out, "  %zu. %s: %s\n", i + 1, d->findings[i].fault, d->findings[i].evidence);
    return ferror(out) ? VB_EIO : VB_OK;
}

static void lines_json(vb_json *j, const char *key, const vb_line *l, size_t n)
{
    vb_json_array_begin(j, key);
    for (size_t i = 0; i < n; i++) {
        vb_json_object_begin(j, NULL);
        vb_json_string(j, "label", l[i].label);
        vb_json_number(j, "expected_hz", l[i].expected_hz);
        vb_json_bool(j, "found", l[i].found);
        vb_json_string(j, "claimed_by", l[i].claimed_by[0] ? l[i].claimed_by : NULL);
        vb_json_optional(j, "freq_hz", l[i].freq_hz); /* null when not found */
        vb_json_number(j, "amplitude", l[i].amplitude);
        vb_json_number(j, "snr", l[i].snr);
        vb_json_object_end(j);
    }
    vb_json_array_end(j);
}

static void findings_json(vb_json *j, const vb_diagnosis *d)
{
    vb_json_array_begin(j, "findings");
    for (size_t i = 0; i < d->n_findings; i++) {
        const vb_finding *f = &d->findings[i];
        vb_json_object_begin(j, NULL);
        vb_json_string(j, "fault", f->fault);
        vb_json_number(j, "freq_hz", f->freq_hz);
        vb_json_number(j, "amplitude", f->amplitude);
        vb_json_string(j, "amplitude_unit", f->amplitude_unit);
        vb_json_number(j, "score", f->score);
        vb_json_string(j, "evidence", f->evidence);
        vb_json_object_end(j);
    }
    vb_json_array_end(j);
}

int vb_diagnosis_write_json(FILE *out, const vb_diagnosis *d, const vb_diagnosis_context *c)
{
    if (!diagnosis_finite(d)) return VB_ERANGE;
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "file", c->file);
    vb_json_string(&j, "channel", c->channel);
    vb_json_number(&j, "shaft_hz", d->shaft_hz);
    vb_json_number(&j, "rpm", 60 * d->shaft_hz);
    vb_json_bool(&j, "shaft_estimated", d->shaft_estimated);
    vb_json_number(&j, "velocity_rms_mm_s", d->velocity_rms_mm_s);
    vb_json_number(&j, "accel_rms_m_s2", d->accel_rms);
    if (c->has_bearing) {
        vb_json_object_begin(&j, "bearing_orders");
        vb_json_number(&j, "bpfo", c->bearing.bpfo);
        vb_json_number(&j, "bpfi", c->bearing.bpfi);
        vb_json_number(&j, "bsf", c->bearing.bsf);
        vb_json_number(&j, "ftf", c->bearing.ftf);
        vb_json_object_end(&j);
    }
    lines_json(&j, "lines", d->lines, d->n_lines);
    if (d->envelope.spectrum.n_bins) {
        vb_json_object_begin(&j, "envelope");
        vb_json_number(&j, "band_lo_hz", d->envelope.f_lo_hz);
        vb_json_number(&j, "band_hi_hz", d->envelope.f_hi_hz);
        vb_json_bool(&j, "band_by_spectral_kurtosis", d->envelope.by_kurtosis);
        vb_json_number(&j, "df_hz", d->envelope.spectrum.df_hz);
        lines_json(&j, "lines", d->env_lines, d->n_env_lines);
        vb_json_object_end(&j);
    }
    findings_json(&j, d);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}

/* ---- damping and FRF ------------------------------------------------------- */

static int damping_json(FILE *out, const char *file, const vb_logdec *ld, const vb_halfpower *hp,
                        const vb_decay_fit *fit)
{
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "file", file);
    vb_json_string(&j, "method", ld ? "logdec" : hp ? "halfpower" : "fit");
    if (ld) {
        vb_json_number(&j, "zeta", ld->zeta);
        vb_json_number(&j, "freq_hz", ld->freq_hz);
        vb_json_number(&j, "damped_freq_hz", ld->damped_freq_hz);
        vb_json_number(&j, "log_decrement", ld->delta);
        vb_json_number(&j, "log_decrement_spread", ld->delta_spread);
        vb_json_number(&j, "zeta_n_cycle", ld->zeta_n_cycle);
        vb_json_integer(&j, "n_peaks", (long long)ld->n_peaks);
    } else if (hp) {
        vb_json_number(&j, "zeta", hp->zeta);
        vb_json_number(&j, "freq_hz", hp->freq_hz);
        vb_json_number(&j, "zeta_simple", hp->zeta_simple);
        vb_json_number(&j, "peak_freq_hz", hp->peak_freq_hz);
        vb_json_number(&j, "f1_hz", hp->f1_hz);
        vb_json_number(&j, "f2_hz", hp->f2_hz);
    } else {
        vb_json_number(&j, "zeta", fit->zeta);
        vb_json_number(&j, "freq_hz", fit->freq_hz);
        vb_json_number(&j, "damped_freq_hz", fit->damped_freq_hz);
        vb_json_number(&j, "decay_rate_1_s", fit->sigma_1_s);
        vb_json_number(&j, "rms_residual", fit->rms_residual);
    }
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}

/* The numbers the damping writers print, all finite (finite_impl.h). */
static int damping_finite(const vb_logdec *ld, const vb_halfpower *hp, const vb_decay_fit *fit)
{
    if (ld) {
        const double v[] = {ld->zeta,  ld->freq_hz,      ld->damped_freq_hz,
                            ld->delta, ld->delta_spread, ld->zeta_n_cycle};
        return vb_write_finite(sizeof v / sizeof v[0], v);
    }
    if (hp) {
        const double v[] = {hp->zeta,         hp->freq_hz, hp->zeta_simple,
                            hp->peak_freq_hz, hp->f1_hz,   hp->f2_hz};
        return vb_write_finite(sizeof v / sizeof v[0], v);
    }
    const double v[] = {fit->zeta, fit->freq_hz, fit->damped_freq_hz, fit->sigma_1_s,
                        fit->rms_residual};
    return vb_write_finite(sizeof v / sizeof v[0], v);
}

int vb_damping_write(FILE *out, int json, const char *file, const vb_logdec *ld,
                     const vb_halfpower *hp, const vb_decay_fit *fit)
{
    if (!damping_finite(ld, hp, fit)) return VB_ERANGE;
    if (json) return damping_json(out, file, ld, hp, fit);
    if (ld)
        fprintf(out,
                "logarithmic decrement of '%s' (%zu peaks)\n  zeta %.6g (least squares; "
                "n-cycle formula %.6g)\n  log decrement %.6g +- %.2g per cycle\n  natural "
                "frequency %.6g Hz (damped %.6g Hz)\n",
                file, ld->n_peaks, ld->zeta, ld->zeta_n_cycle, ld->delta, ld->delta_spread,
                ld->freq_hz, ld->damped_freq_hz);
    else if (hp)
        fprintf(out,
                "half-power bandwidth of '%s'\n  zeta %.6g (exact SDOF; (f2-f1)/2f gives "
                "%.6g)\n  natural frequency %.6g Hz, half-power points %.6g and %.6g Hz\n",
                file, hp->zeta, hp->zeta_simple, hp->freq_hz, hp->f1_hz, hp->f2_hz);
    else
        fprintf(out,
                "damped-sinusoid fit of '%s'\n  zeta %.6g\n  natural frequency %.6g Hz "
                "(damped %.6g Hz), decay rate %.6g 1/s, rms residual %.3g\n",
                file, fit->zeta, fit->freq_hz, fit->damped_freq_hz, fit->sigma_1_s,
                fit->rms_residual);
    return ferror(out) ? VB_EIO : VB_OK;
}

static int frf_estimate_finite(const vb_frf_estimate *f)
{
    return vb_write_finite(f->n_bins, f->re) && vb_write_finite(f->n_bins, f->im) &&
           vb_write_finite(f->n_bins, f->coherence);
}

static const char *est_name(const vb_frf_estimate *f)
{
    return f->estimator == VB_FRF_H1 ? "h1" : "h2";
}

int vb_frf_estimate_write_csv(FILE *out, const vb_frf_estimate *f, const char *unit_ratio)
{
    if (!frf_estimate_finite(f)) return VB_ERANGE;
    const char *e = est_name(f);
    fprintf(out, "# vibra frf-estimate: %s in %s, %zu averages, df %.6g Hz; coherence in [0, 1]\n",
            f->estimator == VB_FRF_H1 ? "H1 = Gxy/Gxx" : "H2 = Gyy/Gyx", unit_ratio, f->n_averages,
            f->df_hz);
    fprintf(out, "freq_hz,%s_re,%s_im,%s_mag,%s_phase_deg,coherence\n", e, e, e, e);
    for (size_t k = 0; k < f->n_bins; k++)
        fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", f->freq_hz[k], f->re[k], f->im[k],
                hypot(f->re[k], f->im[k]), atan2(f->im[k], f->re[k]) * 180 / VB_PI,
                f->coherence[k]);
    return ferror(out) ? VB_EIO : VB_OK;
}

int vb_frf_estimate_write_json(FILE *out, const vb_frf_estimate *f, const char *unit_ratio)
{
    if (!frf_estimate_finite(f)) return VB_ERANGE;
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "estimator", est_name(f));
    vb_json_string(&j, "unit", unit_ratio);
    vb_json_integer(&j, "n_averages", (long long)f->n_averages);
    vb_json_number(&j, "df_hz", f->df_hz);
    const char *keys[] = {"freq_hz", "re", "im", "coherence"};
    const double *arr[] = {f->freq_hz, f->re, f->im, f->coherence};
    for (int a = 0; a < 4; a++) {
        vb_json_array_begin(&j, keys[a]);
        for (size_t k = 0; k < f->n_bins; k++)
            vb_json_number(&j, NULL, arr[a][k]);
        vb_json_array_end(&j);
    }
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}
