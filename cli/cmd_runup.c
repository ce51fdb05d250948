/*
 * cmd_runup.c: `vibra runup SIGNAL`: order tracking of a run-up or
 * coast-down: speed from a tacho channel, an rpm channel or an rpm profile
 * file, order tracks (amplitude and phase lag against rpm), critical speeds
 * with their amplification factors, figures and the HTML report section.
 *
 * The record is loaded whole (every channel); the library resamples it in
 * blocks. See docs/runup.md.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "plotopt.h"
#include "signal_cli.h"
#include "vibra/base/alloc.h"
#include "vibra/base/numconv.h"
#include "vibra/signal/runup.h"
#include "vibra/write/runup_write.h"

#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_runup.h"
#include "vibra/report/report_runup.h"
#endif

#define MAX_ORDERS 32

static struct {
    const char *tacho, *rpm_channel, *rpm_profile, *orders, *format, *plot_kind, *report;
    const char *pulses, *spr, *block_revs, *nfft;
    double level, hysteresis, critical_order, plot_order;
    cli_plot_opts plot;
} opt;

static const cli_option options[] = {
    CLI_SIGNAL_OPTIONS,
    {"tacho", CLI_STRING, &opt.tacho, "C", NULL, "tacho pulse channel (name or 1-based number)"},
    {"pulses-per-rev", CLI_STRING, &opt.pulses, "N", NULL, "tacho pulses per revolution (1)"},
    {"level", CLI_DOUBLE, &opt.level, "L", NULL,
     "tacho trigger level (default mid-range of the channel)"},
    {"hysteresis", CLI_DOUBLE, &opt.hysteresis, "H", NULL,
     "re-arm below level - H (default 10 % of the channel's range)"},
    {"rpm-channel", CLI_STRING, &opt.rpm_channel, "C", NULL, "a channel that is the speed in rpm"},
    {"rpm-profile", CLI_STRING, &opt.rpm_profile, "CSV", NULL,
     "speed profile file: columns time_s,rpm (time from the record's first sample)"},
    {"orders", CLI_STRING, &opt.orders, "LIST", NULL, "orders to track, e.g. 1,2,3 (default 1)"},
    {"samples-per-rev", CLI_STRING, &opt.spr, "S", NULL,
     "angle-domain samples per revolution, even (64; orders up to S/4)"},
    {"block-revs", CLI_STRING, &opt.block_revs, "R", NULL,
     "revolutions per order spectrum (8; order resolution 1/R)"},
    {"critical-order", CLI_DOUBLE, &opt.critical_order, "N", NULL,
     "order whose peaks are the critical speeds (default 1, else the first tracked)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
    {"plot-kind", CLI_CHOICE, &opt.plot_kind, NULL, "tracks|bode|nyquist|waterfall",
     "figure drawn by --plot (default bode)"},
    {"plot-order", CLI_DOUBLE, &opt.plot_order, "N", NULL,
     "order of the Bode and Nyquist figures (default the critical order)"},
    {"nfft", CLI_STRING, &opt.nfft, "N", NULL, "waterfall segment length (default 1024)"},
    {"report", CLI_STRING, &opt.report, "FILE.html", NULL, "write the HTML report section"},
    CLI_PLOT_OPTIONS(opt.plot),
};

typedef struct job {
    const char *path;
    vb_signal *sig;
    size_t ch;
    vb_speed_law *law;
    char source[256];
    double orders[MAX_ORDERS];
    size_t n_orders, crit;
    vb_order_result res;
    vb_runup_critical *critical;
    size_t n_critical;
} job;

static int parse_orders(job *j)
{
    const char *s = opt.orders ? opt.orders : "1";
    j->n_orders = 0;
    while (*s) {
        char *end;
        double v = vb_numconv_strtod(s, &end);
        if (end == s || !(v > 0) || !isfinite(v) || (*end && *end != ','))
            return cli_fail(2, "runup: --orders: '%s' is not a list of positive numbers",
                            opt.orders);
        if (j->n_orders == MAX_ORDERS)
            return cli_fail(2, "runup: --orders: at most %d orders", MAX_ORDERS);
        j->orders[j->n_orders++] = v;
        s = *end ? end + 1 : end;
    }
    if (j->n_orders == 0) return cli_fail(2, "runup: --orders is empty");
    return 0;
}

/* Index of order v among the tracked ones, or n_orders. */
static size_t order_index(const job *j, double v)
{
    for (size_t o = 0; o < j->n_orders; o++)
        if (fabs(j->orders[o] - v) <= 1e-9 * v) return o;
    return j->n_orders;
}

static int find(const job *j, const char *opt_name, const char *which, size_t *c)
{
    vb_error err;
    vb_error_clear(&err);
    if (vb_signal_find_channel(j->sig, which, c, &err))
        return cli_fail(2, "runup: '%s': --%s: %s", j->path, opt_name, err.message);
    return 0;
}

/* The vibration channel: --channel, else the first that is not the speed's. */
static int pick_channel(job *j, size_t speed_ch)
{
    if (cli_sig.channel) return find(j, "channel", cli_sig.channel, &j->ch);
    j->ch = speed_ch == 0 && j->sig->n_channels > 1 ? 1 : 0;
    if (j->sig->n_channels > 2 || (j->sig->n_channels == 2 && speed_ch == (size_t)-1))
        cli_warn("runup: '%s' has %zu channels; using '%s' (choose with --channel)", j->path,
                 j->sig->n_channels, j->sig->names[j->ch]);
    return 0;
}

static int law_failed(const job *j, vb_error *err, const char *what)
{
    return cli_fail(vb_status_exit_code(err->status), "runup: '%s': %s: %s", j->path, what,
                    err->message);
}

static int from_tacho(job *j)
{
    size_t c, ppr = 1;
    int s = find(j, "tacho", opt.tacho, &c);
    if (s || (s = cli_parse_size("runup", "pulses-per-rev", opt.pulses, &ppr)) ||
        (s = pick_channel(j, c)))
        return s;
    vb_tacho_opts to = vb_tacho_opts_default();
    to.level = opt.level, to.hysteresis = opt.hysteresis;
    vb_error err;
    vb_error_clear(&err);
    double *e = NULL;
    size_t ne = 0;
    char what[160];
    snprintf(what, sizeof what, "tacho channel '%s'", j->sig->names[c]);
    if (vb_tacho_edges(j->sig->n_samples, vb_signal_channel(j->sig, c), j->sig->fs_hz, &to, &e, &ne,
                       &err) ||
        vb_speed_law_from_pulses(ne, e, (unsigned)ppr, &j->law, &err)) {
        free(e);
        return law_failed(j, &err, what);
    }
    free(e);
    snprintf(j->source, sizeof j->source, "tacho '%s', %zu pulse(s)/rev, %zu edges, level %s",
             j->sig->names[c], ppr, ne, isnan(opt.level) ? "mid-range" : "given");
    return 0;
}

static int from_rpm_channel(job *j)
{
    size_t c;
    int s = find(j, "rpm-channel", opt.rpm_channel, &c);
    if (s || (s = pick_channel(j, c))) return s;
    size_t n = j->sig->n_samples;
    double *t = vb_calloc(n ? n : 1, sizeof *t);
    if (!t) return cli_fail(1, "runup: out of memory");
    for (size_t i = 0; i < n; i++)
        t[i] = (double)i / j->sig->fs_hz;
    vb_error err;
    vb_error_clear(&err);
    s = vb_speed_law_from_rpm(n, t, vb_signal_channel(j->sig, c), &j->law, &err);
    free(t);
    snprintf(j->source, sizeof j->source, "rpm channel '%s'", j->sig->names[c]);
    return s ? law_failed(j, &err, j->source) : 0;
}

/* One data row "time_s,rpm" of an rpm profile; 0, 1 (not numbers: a header)
 * or 2 (bad). */
static int profile_row(char *line, double *t, double *rpm)
{
    char *end;
    *t = vb_numconv_strtod(line, &end);
    if (end == line) return 1;
    while (*end == ' ' || *end == '\t')
        end++;
    if (*end != ',' && *end != ';' && *end != '\t') return 2;
    char *p = end + 1;
    *rpm = vb_numconv_strtod(p, &end);
    while (*end == ' ' || *end == '\t' || *end == '\r' || *end == '\n')
        end++;
    return end == p || *end || !isfinite(*t) || !isfinite(*rpm) ? 2 : 0;
}

typedef struct profile {
    size_t n, cap;
    double *t, *rpm;
} profile;

static int profile_push(profile *p, double t, double rpm)
{
    if (p->n == p->cap) {
        size_t c = p->cap ? 2 * p->cap : 256;
        double *a = vb_realloc_array(p->t, c, sizeof *a);
        if (a) p->t = a;
        double *b = vb_realloc_array(p->rpm, c, sizeof *b);
        if (b) p->rpm = b;
        if (!a || !b) return 1;
        p->cap = c;
    }
    p->t[p->n] = t, p->rpm[p->n++] = rpm;
    return 0;
}

static int read_profile(const char *path, profile *p)
{
    FILE *f = fopen(path, "r");
    if (!f) return cli_fail(3, "runup: --rpm-profile '%s': %s", path, strerror(errno));
    char line[4096];
    long ln = 0;
    int s = 0, header = 0;
    while (!s && fgets(line, sizeof line, f)) {
        ln++;
        if (line[0] == '#' || line[strspn(line, " \t\r\n")] == '\0') continue;
        double t, rpm;
        int k = profile_row(line, &t, &rpm);
        if (k == 1 && !header && p->n == 0) {
            header = 1;
            continue;
        }
        if (k)
            s = cli_fail(2, "runup: '%s' line %ld: expected two numbers time_s,rpm", path, ln);
        else if (p->n && !(t > p->t[p->n - 1]))
            s = cli_fail(2,
                         "runup: '%s' line %ld: time_s %g does not increase (previous %g): the "
                         "time column must increase strictly",
                         path, ln, t, p->t[p->n - 1]);
        else if (profile_push(p, t, rpm))
            s = cli_fail(1, "runup: out of memory");
    }
    fclose(f);
    if (!s && p->n < 2) s = cli_fail(2, "runup: '%s': fewer than two speed samples", path);
    return s;
}

static int from_profile(job *j)
{
    int s = pick_channel(j, (size_t)-1);
    if (s) return s;
    profile p = {0};
    if (!(s = read_profile(opt.rpm_profile, &p))) {
        vb_error err;
        vb_error_clear(&err);
        if (vb_speed_law_from_rpm(p.n, p.t, p.rpm, &j->law, &err))
            s = cli_fail(2, "runup: '%s': %s", opt.rpm_profile, err.message);
        snprintf(j->source, sizeof j->source, "rpm profile '%s' (%zu samples)", opt.rpm_profile,
                 p.n);
    }
    free(p.t);
    free(p.rpm);
    return s;
}

static int load(job *j)
{
    vb_signal_read_opts o;
    int s = cli_signal_read_opts("runup", &o);
    if (s) return s;
    o.channel = NULL; /* every channel: the speed's and the vibration's */
    vb_error err;
    vb_error_clear(&err);
    if (vb_signal_read(j->path, &o, &j->sig, &err)) return cli_report(&err);
    if (opt.tacho) return from_tacho(j);
    if (opt.rpm_channel) return from_rpm_channel(j);
    return from_profile(j);
}

static void unit_of(const job *j, char *unit, size_t n)
{
    if (cli_sig.unit)
        snprintf(unit, n, "%s", cli_sig.unit);
    else if (!vb_column_unit(j->sig->names[j->ch], unit, n))
        snprintf(unit, n, "%s", j->sig->unit[0] ? j->sig->unit : "m/s^2");
}

static int analyse(job *j)
{
    vb_order_opts o = vb_order_opts_default();
    int s = cli_parse_size("runup", "samples-per-rev", opt.spr, &o.samples_per_rev);
    if (s || (s = cli_parse_size("runup", "block-revs", opt.block_revs, &o.block_revs))) return s;
    o.orders = j->orders, o.n_orders = j->n_orders;
    vb_error err;
    vb_error_clear(&err);
    if (vb_order_track(j->sig->n_samples, vb_signal_channel(j->sig, j->ch), j->sig->fs_hz, j->law,
                       &o, &j->res, &err))
        return cli_fail(vb_status_exit_code(err.status), "runup: '%s' channel '%s': %s", j->path,
                        j->sig->names[j->ch], err.message);
    if (vb_runup_critical_speeds(&j->res, j->crit, NULL, &j->critical, &j->n_critical, &err))
        return cli_report(&err);
    return 0;
}

static int write_out(const job *j, const char *unit)
{
    vb_runup_context c = {j->path,   j->sig->names[j->ch], unit,          j->sig->fs_hz,
                          j->source, j->critical,          j->n_critical, j->crit};
    vb_outfile of;
    int s = cli_output_open(&of);
    if (s) return s;
    int w = strcmp(opt.format, "json") == 0 ? vb_runup_write_json(of.f, &j->res, &c)
                                            : vb_runup_write_csv(of.f, &j->res, &c);
    return cli_output_close(&of, w);
}

#ifdef VIBRA_HAVE_PLOT
/* The waterfall's spectra (peak scaling) and each frame's rpm, frames
 * inside the speed law's span only (wf->value offset into g's). */
static int waterfall(const job *j, vb_spectrogram *g, vb_spectrogram *wf, double **rpm)
{
    vb_spectrum_opts so = vb_spectrum_opts_default();
    so.scaling = VB_SCALE_PEAK;
    so.nfft = 1024;
    if (cli_parse_size("runup", "nfft", opt.nfft, &so.nfft)) return 2;
    while (!opt.nfft && so.nfft > 64 && so.nfft * 8 > j->sig->n_samples)
        so.nfft /= 2;
    vb_error err;
    vb_error_clear(&err);
    if (vb_spectrogram_compute(j->sig->n_samples, vb_signal_channel(j->sig, j->ch), j->sig->fs_hz,
                               &so, g, &err))
        return cli_report(&err);
    double t0, t1;
    vb_speed_law_span(j->law, &t0, &t1);
    size_t a = 0, b = g->n_frames;
    while (a < b && g->time_s[a] < t0)
        a++;
    while (b > a && g->time_s[b - 1] > t1)
        b--;
    *wf = *g;
    wf->n_frames = b - a, wf->time_s = g->time_s + a, wf->value = g->value + a * g->n_bins;
    *rpm = vb_calloc(wf->n_frames ? wf->n_frames : 1, sizeof **rpm);
    if (!*rpm) return cli_fail(1, "runup: out of memory");
    for (size_t f = 0; f < wf->n_frames; f++)
        (*rpm)[f] = vb_speed_law_rpm(j->law, wf->time_s[f]);
    return 0;
}

static double f_max_of(const job *j)
{
    double lo, hi, omax = 0;
    vb_speed_law_range(j->law, &lo, &hi);
    for (size_t o = 0; o < j->n_orders; o++)
        omax = fmax(omax, j->orders[o]);
    return fmin(2.5 * omax * hi / 60, j->sig->fs_hz / 2);
}

static int plot(const job *j, const char *unit, size_t po)
{
    vb_runup_plot_info pi = {j->path, unit, j->critical, j->n_critical, j->crit};
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    const char *k = opt.plot_kind;
    if (strcmp(k, "waterfall") == 0) {
        vb_spectrogram g = {0}, wf;
        double *rpm = NULL;
        int s = waterfall(j, &g, &wf, &rpm);
        if (!s) {
            int b = vb_plot_runup_waterfall_figure(&wf, rpm, f_max_of(j), &j->res, &pi, &fig, &err);
            s = cli_plot_built("runup", &opt.plot, b, fig, &err);
        }
        free(rpm);
        vb_spectrogram_free(&g);
        return s;
    }
    int b = strcmp(k, "tracks") == 0    ? vb_plot_runup_tracks_figure(&j->res, &pi, &fig, &err)
            : strcmp(k, "nyquist") == 0 ? vb_plot_runup_nyquist_figure(&j->res, po, &pi, &fig, &err)
                                        : vb_plot_runup_bode_figure(&j->res, po, &pi, &fig, &err);
    return cli_plot_built("runup", &opt.plot, b, fig, &err);
}

static int report(const job *j, const char *unit)
{
    vb_spectrogram g = {0}, wf;
    double *rpm = NULL;
    int s = waterfall(j, &g, &wf, &rpm);
    vb_error err;
    vb_error_clear(&err);
    vb_report *rep = NULL;
    if (!s) {
        vb_report_runup_info in = {
            j->path, j->sig->names[j->ch], unit,          j->source, j->sig->fs_hz,
            &j->res, j->critical,          j->n_critical, j->crit,   wf.n_frames >= 2 ? &wf : NULL,
            rpm,     f_max_of(j)};
        int r = vb_report_create("vibra run-up report", j->path, &rep, &err);
        if (!r) r = vb_report_runup(rep, &in, &err);
        if (!r) r = vb_report_write(rep, opt.report, &err);
        if (r) s = cli_report(&err);
    }
    vb_report_free(rep);
    free(rpm);
    vb_spectrogram_free(&g);
    return s;
}
#else
static int report(const job *j, const char *unit)
{
    (void)j, (void)unit;
    return cli_fail(2, "runup: vibra was built without PLplot, which the report needs");
}
#endif

static int finish(job *j)
{
    char unit[VB_SIGNAL_UNIT_MAX];
    unit_of(j, unit, sizeof unit);
    int s = write_out(j, unit);
    size_t po = j->crit;
    if (!isnan(opt.plot_order) && (po = order_index(j, opt.plot_order)) == j->n_orders)
        return cli_fail(2, "runup: --plot-order %g is not among --orders", opt.plot_order);
#ifdef VIBRA_HAVE_PLOT
    if (!s && cli_plot_wanted(&opt.plot)) s = plot(j, unit, po);
#endif
    if (!s && opt.report) s = report(j, unit);
    return s;
}

static int check_speed_source(void)
{
    int n = !!opt.tacho + !!opt.rpm_channel + !!opt.rpm_profile;
    if (n != 1)
        return cli_fail(2, "runup: give exactly one of --tacho, --rpm-channel, --rpm-profile");
    return -1;
}

static void reset(void)
{
    memset(&opt, 0, sizeof opt);
    cli_plot_reset(&opt.plot);
    opt.format = "csv";
    opt.plot_kind = "bode";
    opt.level = opt.hysteresis = opt.critical_order = opt.plot_order = NAN;
    cli_signal_args_reset();
}

static int run(int argc, char **argv)
{
    reset();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_runup, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "runup: give one SIGNAL file (see 'vibra runup --help')");
    if ((s = check_speed_source()) >= 0 || (s = cli_plot_check("runup", &opt.plot)) >= 0) return s;
    job j;
    memset(&j, 0, sizeof j);
    j.path = pos[0];
    if ((s = parse_orders(&j))) return s;
    j.crit = order_index(&j, isnan(opt.critical_order) ? 1 : opt.critical_order);
    if (j.crit == j.n_orders) {
        if (!isnan(opt.critical_order))
            return cli_fail(2, "runup: --critical-order %g is not among --orders",
                            opt.critical_order);
        j.crit = 0;
    }
    if (!(s = load(&j)) && !(s = analyse(&j))) s = finish(&j);
    free(j.critical);
    vb_order_result_free(&j.res);
    vb_speed_law_free(j.law);
    vb_signal_free(j.sig);
    return s;
}

const cli_command cmd_runup = {
    .name = "runup",
    .run = run,
    .summary = "order tracking of a run-up or coast-down: order tracks, critical speeds, AF",
    .usage = "SIGNAL --tacho C [--pulses-per-rev N] | --rpm-channel C | --rpm-profile CSV "
             "[--orders 1,2,3] [--format csv|json] [--plot F] [--report F.html]",
    .details =
        "Computed order tracking: the signal is resampled at uniform shaft angle by\n"
        "windowed-sinc interpolation whose cutoff (0.75 of the angle-domain Nyquist) follows\n"
        "the speed, then order spectra of R revolutions (Hann, peak amplitude). Tracks give\n"
        "each order's amplitude and phase lag behind the tacho pulse against the block's mean\n"
        "rpm. Critical speeds: peaks of the critical order's track, with the half-power\n"
        "amplification factor AF = Nc/(N2-N1) and the phase change through the peak.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
