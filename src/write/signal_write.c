/*
 * signal_write.c: spectra and spectrograms as CSV and JSON, and the unit
 * tokens used in column names (vibra/signal_write.h).
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "write/finite_impl.h"
#include "vibra/write/json.h"
#include "write/signal_write_impl.h"
#include "vibra/write/signal_write.h"

/* Append factor "base^exp" (exp * power) to buf as "base" or "base<k>". */
static void factor(char *buf, size_t n, const char *f, size_t len, int sign, int power)
{
    char base[32];
    int e = 1;
    size_t k = 0;
    for (; k < len && f[k] != '^' && k + 1 < sizeof base; k++)
        base[k] = isalnum((unsigned char)f[k]) ? f[k] : '_';
    base[k] = '\0';
    if (k < len && f[k] == '^') {
        char *end = NULL;
        long v = strtol(f + k + 1, &end, 10);
        if (end != f + k + 1 && v > -100 && v < 100) e = (int)v; /* "m^x": exponent 1 */
    }
    int p = e * power * sign;
    size_t used = strlen(buf);
    const char *sep = used ? "_" : "";
    if (p == 1 || p == -1)
        snprintf(buf + used, n - used, "%s%s", sep, base);
    else
        snprintf(buf + used, n - used, "%s%s%d", sep, base, p < 0 ? -p : p);
}

char *vb_unit_token(const char *unit, int power, char *buf, size_t n)
{
    buf[0] = '\0';
    if (!unit || !*unit) unit = "u";
    for (const char *p = unit;;) { /* factors between '*' and '/': N*m -> N, m */
        size_t len = strcspn(p, "*/");
        factor(buf, n, p, len, 1, power);
        if (!p[len]) break;
        p += len + 1;
    }
    return buf;
}

char *vb_unit_integrated(const char *unit, int times, char *buf, size_t n)
{
    snprintf(buf, n, "%s", unit ? unit : "");
    for (int t = 0; t < times; t++) {
        size_t len = strlen(buf);
        if (len > 4 && strcmp(buf + len - 4, "/s^2") == 0)
            strcpy(buf + len - 2, "");
        else if (len > 2 && strcmp(buf + len - 2, "/s") == 0)
            buf[len - 2] = '\0';
        else if (len + 3 < n)
            strcat(buf, "*s");
    }
    return buf;
}

char *vb_spectrum_column(const vb_spectrum *s, const char *unit, char *buf, size_t n)
{
    char t1[64], t2[64];
    vb_unit_token(unit, 1, t1, sizeof t1);
    vb_unit_token(unit, 2, t2, sizeof t2);
    const vb_scaling_info *d = vb_scaling_describe(s->scaling);
    if (!d) {
        if (n) buf[0] = '\0';
        return buf;
    }
    snprintf(buf, n, d->column, d->unit_power == 2 ? t2 : t1);
    return buf;
}

static const char *scaling_words(vb_scaling s)
{
    const vb_scaling_info *d = vb_scaling_describe(s);
    return d ? d->words : "";
}

static void statement(FILE *out, const vb_spectrum *s, const vb_spectrum_context *c)
{
    char wn[32];
    fprintf(out, "# vibra spectrum of '%s' channel '%s' (%s), fs %.17g Hz\n", c->file, c->channel,
            c->unit, s->fs_hz);
    fprintf(out,
            "# one-sided %s; %s window (periodic), coherent gain %.6g, ENBW %.6g bins = "
            "%.6g Hz; corrected for both\n",
            scaling_words(s->scaling), vb_window_name(c->window, wn, sizeof wn), s->coherent_gain,
            s->enbw_bins, s->enbw_hz);
    fprintf(out, "# nfft %zu, df %.6g Hz, %zu %s averages, overlap %.3g, segment mean removed\n",
            s->nfft, s->df_hz, s->n_averages, vb_average_name(c->average), c->overlap);
    if (s->integrated)
        fprintf(out,
                "# integrated %d time%s in frequency (divided by (2 pi f)^%d), zero below "
                "%.6g Hz\n",
                s->integrated, s->integrated > 1 ? "s" : "", s->integrated, s->f_low_cut_hz);
}

int vb_spectrum_write_csv(FILE *out, const vb_spectrum *s, const vb_spectrum_context *c)
{
    if (!vb_write_finite(s->n_bins, s->value)) return VB_ERANGE;
    char col[96];
    statement(out, s, c);
    fprintf(out, "freq_hz,%s\n", vb_spectrum_column(s, c->unit, col, sizeof col));
    for (size_t k = 0; k < s->n_bins; k++)
        fprintf(out, "%.17g,%.17g\n", s->freq_hz[k], s->value[k]);
    return ferror(out) ? VB_EIO : VB_OK;
}

static void scaling_json(vb_json *j, const vb_spectrum *s, const vb_spectrum_context *c)
{
    char wn[32], col[96];
    vb_json_object_begin(j, "scaling");
    vb_json_string(j, "kind", vb_scaling_name(s->scaling));
    vb_json_string(j, "column", vb_spectrum_column(s, c->unit, col, sizeof col));
    vb_json_string(j, "meaning", scaling_words(s->scaling));
    vb_json_bool(j, "one_sided", 1);
    vb_json_string(j, "window", vb_window_name(c->window, wn, sizeof wn));
    vb_json_number(j, "coherent_gain", s->coherent_gain);
    vb_json_number(j, "enbw_bins", s->enbw_bins);
    vb_json_number(j, "enbw_hz", s->enbw_hz);
    const vb_scaling_info *d = vb_scaling_describe(s->scaling);
    vb_json_bool(j, "coherent_gain_corrected", d && !d->density);
    vb_json_bool(j, "enbw_corrected", d && d->density);
    vb_json_object_end(j);
}

int vb_spectrum_write_json(FILE *out, const vb_spectrum *s, const vb_spectrum_context *c)
{
    if (!vb_write_finite(s->n_bins, s->value)) return VB_ERANGE;
    vb_json j;
    vb_json_init(&j, out);
    vb_json_object_begin(&j, NULL);
    vb_json_string(&j, "file", c->file);
    vb_json_string(&j, "channel", c->channel);
    vb_json_string(&j, "unit", c->unit);
    vb_json_number(&j, "fs_hz", s->fs_hz);
    vb_json_integer(&j, "nfft", (long long)s->nfft);
    vb_json_number(&j, "df_hz", s->df_hz);
    vb_json_string(&j, "averaging", vb_average_name(c->average));
    vb_json_integer(&j, "n_averages", (long long)s->n_averages);
    vb_json_number(&j, "overlap", c->overlap);
    vb_json_integer(&j, "integrated", s->integrated);
    if (s->integrated) vb_json_number(&j, "f_low_cut_hz", s->f_low_cut_hz);
    scaling_json(&j, s, c);
    vb_json_array_begin(&j, "peaks");
    for (size_t i = 0; i < c->n_peaks; i++) {
        vb_json_object_begin(&j, NULL);
        vb_json_number(&j, "freq_hz", c->peaks[i].freq_hz);
        vb_json_number(&j, "value", c->peaks[i].value);
        vb_json_object_end(&j);
    }
    vb_json_array_end(&j);
    vb_json_array_begin(&j, "freq_hz");
    for (size_t k = 0; k < s->n_bins; k++)
        vb_json_number(&j, NULL, s->freq_hz[k]);
    vb_json_array_end(&j);
    vb_json_array_begin(&j, "value");
    for (size_t k = 0; k < s->n_bins; k++)
        vb_json_number(&j, NULL, s->value[k]);
    vb_json_array_end(&j);
    vb_json_object_end(&j);
    vb_json_finish(&j);
    return vb_json_status(&j);
}

int vb_spectrogram_write_csv(FILE *out, const vb_spectrogram *g, const vb_spectrum_context *c)
{
    if (!vb_write_finite(g->n_frames * g->n_bins, g->value)) return VB_ERANGE;
    vb_spectrum one = {0};
    one.scaling = g->scaling;
    char col[96];
    fprintf(out,
            "# vibra spectrogram of '%s' channel '%s': one-sided %s per frame, df %.6g Hz, "
            "frame step %.6g s\n",
            c->file, c->channel, scaling_words(g->scaling), g->df_hz, g->dt_s);
    fprintf(out, "time_s,freq_hz,%s\n", vb_spectrum_column(&one, c->unit, col, sizeof col));
    for (size_t f = 0; f < g->n_frames; f++)
        for (size_t k = 0; k < g->n_bins; k++)
            fprintf(out, "%.17g,%.17g,%.17g\n", g->time_s[f], g->freq_hz[k],
                    g->value[f * g->n_bins + k]);
    return ferror(out) ? VB_EIO : VB_OK;
}
