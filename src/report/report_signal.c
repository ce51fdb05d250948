/*
 * report_signal.c: the report sections of a measured signal: "Signal"
 * (record, levels, ISO zone) and "Diagnosis" (running speed, findings with
 * their evidence, line tables, the diagnosis figure) (vibra/plot_signal.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vibra/plot/plot_signal.h"
#include "vibra/report/report_signal.h"
#include "vibra/base/alloc.h"

#define CELL 200

static int signal_facts(vb_report *rep, const vb_report_signal_info *in, vb_error *err)
{
    const vb_stats_result *s = &in->stats;
    char v[10][CELL];
    const char *u = in->unit;
    snprintf(v[0], CELL, "%s", in->file);
    snprintf(v[1], CELL, "%s", in->channel);
    snprintf(v[2], CELL, "%zu at %g Hz (%.4g s)", s->n, in->fs_hz, (double)s->n / in->fs_hz);
    snprintf(v[3], CELL, "%.4g %s", s->rms, u);
    snprintf(v[4], CELL, "%.4g %s (peak-to-peak %.4g %s)", s->peak, u, s->peak_to_peak, u);
    snprintf(v[5], CELL, "%.3f", s->crest);
    snprintf(v[6], CELL, "%.3f (3 for Gaussian noise; high values mean impacts)", s->kurtosis);
    snprintf(v[7], CELL, "%.3f", s->skewness);
    const char *keys[9] = {"file",         "channel",  "samples",  "rms",        "peak",
                           "crest factor", "kurtosis", "skewness", "ISO 10816-3"};
    size_t n = 8;
    if (in->has_zone) {
        snprintf(v[8], CELL,
                 "zone %c for %.3g mm/s rms (group %d, %s foundation; A/B %.3g, B/C "
                 "%.3g, C/D %.3g mm/s): %s",
                 in->zone.zone, in->velocity_rms_mm_s, in->group, in->foundation, in->zone.ab_mm_s,
                 in->zone.bc_mm_s, in->zone.cd_mm_s, in->zone.meaning);
        n = 9;
    }
    const char *vals[9] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]};
    return vb_report_facts(rep, n, keys, vals, err);
}

static int findings_table(vb_report *rep, const vb_diagnosis *d, vb_error *err)
{
    if (d->n_findings == 0)
        return vb_report_paragraph(rep,
                                   "No fault pattern stands out in the spectrum or the "
                                   "envelope spectrum.",
                                   err);
    static const char *const header[] = {"finding", "f (Hz)", "amplitude", "evidence"};
    static const int numeric[] = {0, 1, 1, 0};
    size_t nr = d->n_findings;
    char *text = vb_calloc(nr * 4, 256);
    const char **cells = vb_calloc(nr * 4, sizeof *cells);
    if (!text || !cells) {
        free(text);
        free(cells);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t i = 0; i < nr; i++) {
        const vb_finding *f = &d->findings[i];
        char *c = text + i * 4 * 256;
        snprintf(c, 256, "%s", f->fault);
        snprintf(c + 256, 256, "%.5g", f->freq_hz);
        snprintf(c + 512, 256, "%.4g %s", f->amplitude, f->amplitude_unit);
        snprintf(c + 768, 256, "%s", f->evidence);
        for (int j = 0; j < 4; j++)
            cells[i * 4 + j] = c + 256 * j;
    }
    vb_report_table t = {"Findings, strongest first", 4, nr, header, cells, numeric};
    int s = vb_report_table_add(rep, &t, err);
    free(text);
    free(cells);
    return s;
}

static int lines_table(vb_report *rep, const char *caption, const vb_line *l, size_t n,
                       const char *unit, vb_error *err)
{
    if (n == 0) return VB_OK;
    char amp[48];
    snprintf(amp, sizeof amp, "amplitude (%s)", unit);
    const char *header[] = {"line", "expected (Hz)", "found (Hz)", amp, "x floor"};
    static const int numeric[] = {0, 1, 1, 1, 1};
    char *text = vb_calloc(n * 5, 32);
    const char **cells = vb_calloc(n * 5, sizeof *cells);
    if (!text || !cells) {
        free(text);
        free(cells);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t i = 0; i < n; i++) {
        char *c = text + i * 5 * 32;
        snprintf(c, 32, "%s", l[i].label);
        snprintf(c + 32, 32, "%.5g", l[i].expected_hz);
        if (l[i].found)
            snprintf(c + 64, 32, "%.5g", l[i].freq_hz);
        else
            snprintf(c + 64, 32, "- (%s)", l[i].claimed_by[0] ? l[i].claimed_by : "no peak");
        snprintf(c + 96, 32, "%.4g", l[i].amplitude);
        snprintf(c + 128, 32, "%.1f", l[i].snr);
        for (int j = 0; j < 5; j++)
            cells[i * 5 + j] = c + 32 * j;
    }
    vb_report_table t = {caption, 5, n, header, cells, numeric};
    int s = vb_report_table_add(rep, &t, err);
    free(text);
    free(cells);
    return s;
}

static int diagnosis_section(vb_report *rep, const vb_diagnosis *d, vb_error *err)
{
    char p[400];
    snprintf(p, sizeof p,
             "Running speed %.5g Hz (%.5g rpm)%s. Overall velocity %.4g mm/s rms (10-1000 Hz), "
             "acceleration %.4g m/s^2 rms.%s",
             d->shaft_hz, 60 * d->shaft_hz,
             d->shaft_estimated ? ", estimated from the largest 5-120 Hz velocity line" : "",
             d->velocity_rms_mm_s, d->accel_rms,
             d->envelope.spectrum.n_bins ? " The envelope spectrum is that of the Hilbert "
                                           "envelope of the band below."
                                         : "");
    int s;
    if ((s = vb_report_section(rep, "Diagnosis", err)) || (s = vb_report_paragraph(rep, p, err)) ||
        (s = findings_table(rep, d, err)) ||
        (s = lines_table(rep, "Spectrum lines (orders: velocity mm/s rms; gear: m/s^2 rms)",
                         d->lines, d->n_lines, "rms", err)))
        return s;
    if (d->envelope.spectrum.n_bins) {
        snprintf(p, sizeof p, "Envelope band %.5g-%.5g Hz%s.", d->envelope.f_lo_hz,
                 d->envelope.f_hi_hz,
                 d->envelope.by_kurtosis ? ", chosen by spectral kurtosis" : "");
        if ((s = vb_report_paragraph(rep, p, err)) ||
            (s = lines_table(rep, "Envelope lines", d->env_lines, d->n_env_lines, "m/s^2 rms",
                             err)))
            return s;
    }
    vb_figure *fig = NULL;
    if ((s = vb_plot_diagnosis_figure(d, NULL, &fig, err))) return s;
    s = vb_report_figure(rep, fig,
                         "Velocity spectrum with the shaft and gear lines present; "
                         "envelope spectrum with the bearing lines.",
                         err);
    vb_figure_free(fig);
    return s;
}

int vb_report_signal(vb_report *rep, const vb_report_signal_info *info, const vb_diagnosis *d,
                     vb_error *err)
{
    int s;
    if ((s = vb_report_section(rep, "Signal", err)) || (s = signal_facts(rep, info, err))) return s;
    return d ? diagnosis_section(rep, d, err) : VB_OK;
}
