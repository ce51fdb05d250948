/*
 * diagnose.c: bearing frequencies, shaft-order and gear lines, envelope
 * lines and findings (vibra/diagnose.h).
 *
 * Rules, in the words of the usual vibration-analysis charts (e.g. ISO
 * 13373-3, Randall "Vibration-based Condition Monitoring" ch. 5): a line is
 * present when it stands snr_min times above the median floor of the
 * spectrum around it; 1x dominating the overall velocity points to
 * unbalance, a 2x of half the 1x or more to misalignment, a 0.5x to
 * looseness or rub; the gear-mesh line with +-1x sidebands to gear faults;
 * envelope lines at BPFO, BPFI (+-1x sidebands), 2xBSF or FTF with
 * harmonics to an outer-race, inner-race, rolling-element or cage defect.
 * Frequencies match within max(2 lines, 2 %) to allow for slip: a line is the
 * largest spectral peak inside that window (never a skirt reaching into it from
 * a line outside), and a peak found by an earlier label (GMF before its
 * sidebands, a defect frequency before its harmonics) is not reported again
 * under a later one. Shaft-order findings also need the line above
 * min_order_mm_s.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "vibra/signal/diagnose.h"
#include "vibra/signal/levels.h"
#include "vibra/base/alloc.h"

#define MAX_LINES    32
#define MAX_FINDINGS 8

int vb_bearing_orders_from_geometry(const vb_bearing_geometry *g, vb_bearing_orders *out,
                                    vb_error *err)
{
    memset(out, 0, sizeof *out);
    if (g->n_elements < 3)
        return vb_error_set(err, VB_EINVAL, "a bearing needs at least 3 rolling elements");
    if (!(g->element_diameter > 0) || !(g->pitch_diameter > g->element_diameter))
        return vb_error_set(err, VB_EINVAL, "need 0 < element diameter d < pitch diameter D");
    if (!(g->contact_angle_deg >= 0 && g->contact_angle_deg < 90))
        return vb_error_set(err, VB_EINVAL, "contact angle must be in [0, 90) degrees");
    double r = g->element_diameter / g->pitch_diameter * cos(g->contact_angle_deg * VB_PI / 180);
    double n = g->n_elements;
    out->ftf = 0.5 * (1 - r);
    out->bpfo = 0.5 * n * (1 - r);
    out->bpfi = 0.5 * n * (1 + r);
    out->bsf = g->pitch_diameter / (2 * g->element_diameter) * (1 - r * r);
    return VB_OK;
}

vb_diagnose_opts vb_diagnose_opts_default(void)
{
    vb_diagnose_opts o;
    memset(&o, 0, sizeof o);
    o.envelope = vb_envelope_opts_default();
    o.snr_min = 4.0;
    o.min_order_mm_s = 0.1;
    return o;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of the spectrum over +-30 lines around f, leaving out +-3 lines. */
static double floor_near(const vb_spectrum *s, double f)
{
    double buf[64];
    size_t m = 0;
    long k0 = lround(f / s->df_hz);
    for (long k = k0 - 30; k <= k0 + 30; k++)
        if (k >= 1 && (size_t)k < s->n_bins && labs(k - k0) > 3) buf[m++] = s->value[k];
    if (m == 0) return 0;
    qsort(buf, m, sizeof *buf, cmp_double);
    return buf[m / 2];
}

/* Measure one line near expected_hz in s: the largest peak within max(2 lines,
 * 2 %) (vb_spectrum_max_near never returns one outside it). */
static vb_line measure(const vb_spectrum *s, const char *label, double expected_hz)
{
    vb_line l;
    memset(&l, 0, sizeof l);
    snprintf(l.label, sizeof l.label, "%s", label);
    l.expected_hz = expected_hz;
    double tol = fmax(2 * s->df_hz, 0.02 * expected_hz);
    vb_window hann = {VB_WINDOW_HANN, 0}; /* every spectrum here is Hann-windowed */
    l.amplitude = vb_spectrum_max_near(s, &hann, expected_hz, tol, &l.freq_hz);
    l.found = !isnan(l.freq_hz);
    double fl = l.found ? floor_near(s, l.freq_hz) : 0;
    l.snr = fl > 0 ? l.amplitude / fl : 0;
    return l;
}

/* Not found, with the earlier label that holds the peak (if any). */
static void lose(vb_line *l, const char *claimed_by)
{
    l->found = 0;
    l->freq_hz = NAN;
    l->amplitude = l->snr = 0;
    snprintf(l->claimed_by, sizeof l->claimed_by, "%s", claimed_by ? claimed_by : "");
}

/* Lines measured on one spectrum, in the order of their labels' rank: the
 * primary line before its harmonics, GMF before its sidebands. A peak belongs to
 * the first label that finds it; a later window that reaches it (within one
 * line) reports nothing rather than the same line under another name. */
static void add_line(vb_line *lines, size_t *n, size_t first, const vb_spectrum *s,
                     const char *label, double f)
{
    if (*n >= MAX_LINES || !(f > s->df_hz) || f > 0.45 * s->fs_hz) return;
    vb_line l = measure(s, label, f);
    for (size_t i = first; l.found && i < *n; i++)
        if (lines[i].found && fabs(lines[i].freq_hz - l.freq_hz) < s->df_hz)
            lose(&l, lines[i].label);
    lines[(*n)++] = l;
}

static const vb_line *find(const vb_line *lines, size_t n, const char *label)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(lines[i].label, label) == 0) return &lines[i];
    return NULL;
}

static void add_finding(vb_diagnosis *d, const char *fault, const vb_line *l, const char *unit,
                        double score, const char *evidence)
{
    if (d->n_findings >= MAX_FINDINGS) return;
    vb_finding *f = &d->findings[d->n_findings++];
    snprintf(f->fault, sizeof f->fault, "%s", fault);
    snprintf(f->evidence, sizeof f->evidence, "%s", evidence);
    f->freq_hz = l->freq_hz;
    f->amplitude = l->amplitude;
    f->amplitude_unit = unit;
    f->score = score;
}

/* ---- spectra ---------------------------------------------------------------- */

static size_t choose_nfft(size_t n, double fs, double shaft_hz, size_t given)
{
    if (given) return given;
    size_t want = 16384;
    if (shaft_hz > 0)
        for (want = 256; (double)want < 20.0 * fs / shaft_hz;)
            want *= 2;
    while (want > n)
        want /= 2;
    return want;
}

/* Acceleration (m/s^2 rms) and velocity (mm/s rms) spectra, overall levels. */
static int spectra(size_t n, const double *x, double fs, size_t nfft, vb_diagnosis *d,
                   vb_spectrum *acc, vb_error *err)
{
    vb_spectrum_opts so = vb_spectrum_opts_default();
    so.nfft = nfft;
    so.scaling = VB_SCALE_PSD;
    vb_spectrum psd;
    int s = vb_spectrum_compute(n, x, fs, &so, &psd, err);
    if (s) return s;
    double hi = fmin(1000.0, 0.45 * fs), lo = d->shaft_hz > 0 && d->shaft_hz < 10 ? 2.0 : 10.0;
    s = vb_levels_band_rms(&psd, lo, hi, 1, &d->velocity_rms_mm_s, err);
    d->velocity_rms_mm_s *= 1000.0;
    if (!s) s = vb_levels_band_rms(&psd, psd.df_hz, 0.5 * fs, 0, &d->accel_rms, err);
    vb_spectrum_free(&psd);
    so.scaling = VB_SCALE_RMS;
    if (!s) s = vb_spectrum_compute(n, x, fs, &so, acc, err);
    if (!s) s = vb_spectrum_compute(n, x, fs, &so, &d->velocity, err);
    if (!s)
        s = vb_spectrum_integrate(&d->velocity, 1, fmin(2.0, 0.4 * fmax(d->shaft_hz, 2.5)), err);
    for (size_t k = 0; !s && k < d->velocity.n_bins; k++)
        d->velocity.value[k] *= 1000.0;
    return s;
}

/* Largest velocity peak between 5 and 120 Hz: the running speed estimate. */
static double estimate_shaft(const vb_spectrum *v)
{
    vb_peak p;
    size_t np = 0;
    vb_window hann = {VB_WINDOW_HANN, 0};
    vb_spectrum_peaks(v, &hann, 5.0, fmin(120.0, 0.25 * v->fs_hz), 0, 1, &p, &np);
    return np ? p.freq_hz : 0;
}

/* ---- findings ------------------------------------------------------------- */

/* Line l is there: snr_min above the floor and at least min_mm_s. */
static int present(const vb_line *l, double snr_min, double min_mm_s)
{
    return l && l->snr >= snr_min && l->amplitude >= min_mm_s;
}

static void shaft_findings(vb_diagnosis *d, double snr_min, double min_mm_s)
{
    const vb_line *h1 = find(d->lines, d->n_lines, "1x"), *h2 = find(d->lines, d->n_lines, "2x"),
                  *h3 = find(d->lines, d->n_lines, "3x"), *hh = find(d->lines, d->n_lines, "0.5x");
    double v = fmax(d->velocity_rms_mm_s, 1e-300);
    char ev[200];
    if (present(h1, snr_min, min_mm_s) && (!h2 || h1->amplitude > 2 * h2->amplitude) &&
        (!h3 || h1->amplitude > 2 * h3->amplitude) && h1->amplitude >= 0.5 * v) {
        snprintf(ev, sizeof ev,
                 "1x at %.4g Hz, %.3g mm/s rms, dominates (%.0f %% of overall "
                 "%.3g mm/s): unbalance likely",
                 h1->freq_hz, h1->amplitude, 100 * h1->amplitude / v, v);
        add_finding(d, "unbalance", h1, "mm/s rms", 10 * h1->amplitude / v, ev);
    }
    if (h1 && present(h2, snr_min, min_mm_s) && h2->amplitude >= 0.5 * h1->amplitude &&
        h2->amplitude >= 0.3 * v) {
        snprintf(ev, sizeof ev,
                 "2x at %.4g Hz, %.3g mm/s rms, is %.0f %% of 1x: misalignment "
                 "possible",
                 h2->freq_hz, h2->amplitude, 100 * h2->amplitude / h1->amplitude);
        add_finding(d, "misalignment", h2, "mm/s rms", 10 * h2->amplitude / v, ev);
    }
    if (h1 && present(hh, snr_min, min_mm_s) && hh->amplitude >= 0.2 * h1->amplitude &&
        hh->amplitude >= 0.1 * v) {
        snprintf(ev, sizeof ev, "0.5x at %.4g Hz, %.3g mm/s rms: looseness or rub possible",
                 hh->freq_hz, hh->amplitude);
        add_finding(d, "looseness", hh, "mm/s rms", 10 * hh->amplitude / v, ev);
    }
}

/* 1 if the lines labelled a or b stand snr_min above the floor. */
static int either_present(const vb_diagnosis *d, const char *a, const char *b, double snr_min)
{
    const vb_line *lo = find(d->lines, d->n_lines, a), *hi = find(d->lines, d->n_lines, b);
    return (lo && lo->snr >= snr_min) || (hi && hi->snr >= snr_min);
}

static void gear_findings(vb_diagnosis *d, double snr_min)
{
    const vb_line *g = find(d->lines, d->n_lines, "GMF");
    if (!g || g->snr < snr_min) return;
    int sb1 = either_present(d, "GMF-1x", "GMF+1x", snr_min);
    int sb2 = either_present(d, "GMF-1x(Z2)", "GMF+1x(Z2)", snr_min);
    const char *which = sb1 && sb2 ? " of both shafts" : sb2 ? " of the mating shaft (Z2)" : "";
    char ev[200];
    if (sb1 || sb2)
        snprintf(ev, sizeof ev,
                 "gear mesh at %.5g Hz, %.3g m/s^2 rms, %.0f x floor; +-1x sidebands%s present: "
                 "eccentricity, wear or a local tooth fault",
                 g->freq_hz, g->amplitude, g->snr, which);
    else
        snprintf(ev, sizeof ev,
                 "gear mesh at %.5g Hz, %.3g m/s^2 rms, %.0f x floor; no +-1x sidebands",
                 g->freq_hz, g->amplitude, g->snr);
    add_finding(d, "gear mesh", g, "m/s^2 rms", g->snr / snr_min, ev);
}

typedef struct bearing_rule {
    const char *fault, *line, *harm2, *harm3, *what;
} bearing_rule;

static const bearing_rule bearing_rules[] = {
    {"outer race", "BPFO", "2xBPFO", "3xBPFO", "outer-race defect"},
    {"inner race", "BPFI", "2xBPFI", "3xBPFI", "inner-race defect"},
    {"ball", "2xBSF", "BSF", "4xBSF", "rolling-element defect"},
    {"cage", "FTF", "2xFTF", "3xFTF", "cage defect"},
};

static void bearing_findings(vb_diagnosis *d, double snr_min)
{
    for (size_t i = 0; i < sizeof bearing_rules / sizeof bearing_rules[0]; i++) {
        const bearing_rule *r = &bearing_rules[i];
        const vb_line *l = find(d->env_lines, d->n_env_lines, r->line),
                      *h2 = find(d->env_lines, d->n_env_lines, r->harm2),
                      *h3 = find(d->env_lines, d->n_env_lines, r->harm3);
        if (!l || l->snr < snr_min) continue;
        int nh = (h2 && h2->snr >= snr_min) + (h3 && h3->snr >= snr_min);
        double score = l->snr / snr_min + 0.5 * nh;
        char ev[200];
        snprintf(ev, sizeof ev,
                 "envelope peak at %.4g Hz = %s (%.4g Hz), %.0f x floor, %d "
                 "harmonic%s: %s",
                 l->freq_hz, r->line, l->expected_hz, l->snr, nh, nh == 1 ? "" : "s", r->what);
        add_finding(d, r->fault, l, "m/s^2 rms (envelope)", score, ev);
    }
}

static int cmp_finding(const void *a, const void *b)
{
    double x = ((const vb_finding *)a)->score, y = ((const vb_finding *)b)->score;
    return (x < y) - (x > y);
}

/* ---- lines ---------------------------------------------------------------- */

static void order_lines(vb_diagnosis *d, const vb_spectrum *acc, const vb_diagnose_opts *o)
{
    static const double h[] = {0.5, 1, 2, 3};
    static const char *const lab[] = {"0.5x", "1x", "2x", "3x"};
    double fr = d->shaft_hz;
    for (int i = 0; i < 4; i++)
        add_line(d->lines, &d->n_lines, 0, &d->velocity, lab[i], h[i] * fr);
    if (o->gear_teeth[0] <= 0) return;
    size_t g0 = d->n_lines; /* the gear lines, on the acceleration spectrum */
    double gmf = o->gear_teeth[0] * fr;
    add_line(d->lines, &d->n_lines, g0, acc, "GMF", gmf);
    add_line(d->lines, &d->n_lines, g0, acc, "2xGMF", 2 * gmf);
    add_line(d->lines, &d->n_lines, g0, acc, "3xGMF", 3 * gmf);
    add_line(d->lines, &d->n_lines, g0, acc, "GMF-1x", gmf - fr);
    add_line(d->lines, &d->n_lines, g0, acc, "GMF+1x", gmf + fr);
    if (o->gear_teeth[1] > 0) {
        double f2 = fr * o->gear_teeth[0] / o->gear_teeth[1];
        add_line(d->lines, &d->n_lines, g0, acc, "GMF-1x(Z2)", gmf - f2);
        add_line(d->lines, &d->n_lines, g0, acc, "GMF+1x(Z2)", gmf + f2);
    }
}

static void envelope_lines(vb_diagnosis *d, const vb_bearing_orders *b)
{
    const vb_spectrum *e = &d->envelope.spectrum;
    double fr = d->shaft_hz;
    struct {
        const char *name;
        double order;
    } base[] = {{"BPFO", b->bpfo}, {"BPFI", b->bpfi}, {"BSF", b->bsf}, {"FTF", b->ftf}};
    for (int i = 0; i < 4; i++) {
        char lab[VB_LABEL_MAX];
        for (int h = 1; h <= (i == 2 ? 4 : 3); h++) {
            if (h == 1)
                snprintf(lab, sizeof lab, "%s", base[i].name);
            else
                snprintf(lab, sizeof lab, "%dx%s", h, base[i].name);
            add_line(d->env_lines, &d->n_env_lines, 0, e, lab, h * base[i].order * fr);
        }
    }
    add_line(d->env_lines, &d->n_env_lines, 0, e, "BPFI-1x", b->bpfi * fr - fr);
    add_line(d->env_lines, &d->n_env_lines, 0, e, "BPFI+1x", b->bpfi * fr + fr);
}

/* ---- driver --------------------------------------------------------------- */

static int check_input(size_t n, const double *x, double fs, const vb_diagnose_opts *o,
                       vb_error *err)
{
    if (!(fs > 0) || !isfinite(fs)) return vb_error_set(err, VB_EINVAL, "fs must be > 0");
    if (n < 256) return vb_error_set(err, VB_EINVAL, "record too short to diagnose (%zu)", n);
    if (o->shaft_hz < 0 || !isfinite(o->shaft_hz) || o->shaft_hz > 0.2 * fs)
        return vb_error_set(err, VB_EINVAL, "shaft speed must be in (0, fs/5]");
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i])) return vb_error_set(err, VB_EINVAL, "sample %zu is not finite", i + 1);
    return VB_OK;
}

static int alloc_diag(vb_diagnosis *d, vb_error *err)
{
    d->lines = vb_calloc(MAX_LINES, sizeof *d->lines);
    d->env_lines = vb_calloc(MAX_LINES, sizeof *d->env_lines);
    d->findings = vb_calloc(MAX_FINDINGS, sizeof *d->findings);
    if (d->lines && d->env_lines && d->findings) return VB_OK;
    return vb_error_set(err, VB_ENOMEM, "out of memory");
}

int vb_diagnose(size_t n, const double *x, double fs_hz, const vb_diagnose_opts *opts,
                vb_diagnosis *d, vb_error *err)
{
    vb_diagnose_opts o = opts ? *opts : vb_diagnose_opts_default();
    memset(d, 0, sizeof *d);
    int s = check_input(n, x, fs_hz, &o, err);
    if (!s) s = alloc_diag(d, err);
    vb_spectrum acc = {0};
    d->shaft_hz = o.shaft_hz;
    if (!s) s = spectra(n, x, fs_hz, choose_nfft(n, fs_hz, o.shaft_hz, o.nfft), d, &acc, err);
    if (!s && d->shaft_hz <= 0) {
        d->shaft_hz = estimate_shaft(&d->velocity);
        d->shaft_estimated = 1;
        if (!(d->shaft_hz > 0))
            s = vb_error_set(err, VB_EINVAL, "no running-speed line in 5-120 Hz: give the speed");
    }
    if (!s) order_lines(d, &acc, &o);
    if (!s && o.has_bearing) s = vb_envelope_compute(n, x, fs_hz, &o.envelope, &d->envelope, err);
    if (!s && o.has_bearing) envelope_lines(d, &o.bearing);
    if (!s) {
        shaft_findings(d, o.snr_min, o.min_order_mm_s);
        gear_findings(d, o.snr_min);
        bearing_findings(d, o.snr_min);
        qsort(d->findings, d->n_findings, sizeof *d->findings, cmp_finding);
    }
    vb_spectrum_free(&acc);
    if (s) vb_diagnosis_free(d);
    return s;
}

void vb_diagnosis_free(vb_diagnosis *d)
{
    if (!d) return;
    vb_spectrum_free(&d->velocity);
    vb_envelope_free(&d->envelope);
    free(d->lines);
    free(d->env_lines);
    free(d->findings);
    memset(d, 0, sizeof *d);
}
