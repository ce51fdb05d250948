/*
 * cmd_levels.c: `vibra levels SIGNAL`: overall statistics, velocity RMS in
 * the ISO band with its ISO 10816-3 zone, and fractional-octave band levels.
 *
 * The file is streamed block by block into the statistics, a PSD plan and the
 * octave filter bank, so its length is not bounded by memory.
 */
#include <math.h>
#include <string.h>

#include "commands.h"
#include "signal_cli.h"
#include "vibra/signal/levels.h"
#include "vibra/signal/octave.h"
#include "vibra/write/signal_write.h"

#define LEVELS_NFFT 8192 /* PSD segment for the velocity: df = fs/8192 */

static struct {
    const char *group, *foundation, *band, *octave, *format, *nfft;
    double db_ref;
    int a_weight;
} opt;

static const cli_option options[] = {
    CLI_SIGNAL_OPTIONS,
    {"group", CLI_CHOICE, &opt.group, NULL, "1|2",
     "ISO 10816-3 machine group: 1 large (300 kW-50 MW), 2 medium (15-300 kW)"},
    {"foundation", CLI_CHOICE, &opt.foundation, NULL, "rigid|flexible",
     "foundation for the ISO zone (default rigid)"},
    {"band", CLI_STRING, &opt.band, "LO-HI", NULL,
     "velocity band in Hz (default 10-1000; 2-1000 for machines below 600 rpm)"},
    {"octave", CLI_CHOICE, &opt.octave, NULL, "1|3", "add 1/1- or 1/3-octave band levels"},
    {"a-weight", CLI_FLAG, &opt.a_weight, NULL, NULL, "A-weight the band levels (IEC 61672-1)"},
    {"db-ref", CLI_DOUBLE, &opt.db_ref, "REF", NULL,
     "dB reference in the signal unit (default 1e-6 m/s^2, ISO 1683; 1e-9 m/s for a velocity; "
     "2e-5 for Pa)"},
    {"nfft", CLI_STRING, &opt.nfft, "N", NULL,
     "PSD segment length for the velocity (default 8192, or the largest power of two the "
     "record holds when it is shorter)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
};

/* The sinks for a stream: stats always, a PSD plan for acceleration or velocity, a bank
 * for --octave. */
static int make_sinks(const cli_stream *st, cli_sinks *k, vb_spectrum_opts *so, vb_octave_opts *oo,
                      int psd)
{
    vb_error err;
    vb_error_clear(&err);
    if (psd) {
        *so = vb_spectrum_opts_default();
        so->nfft = LEVELS_NFFT;
        if (cli_parse_size("levels", "nfft", opt.nfft, &so->nfft)) return 2;
        k->plan_opts = so;
        k->fit_nfft = !opt.nfft;
    }
    if (!opt.octave) return 0;
    double to_unit = 1;
    *oo = vb_octave_opts_default();
    oo->fraction = opt.octave[0] - '0';
    oo->a_weight = opt.a_weight;
    if (opt.db_ref > 0)
        oo->ref = opt.db_ref;
    else if (strcmp(st->unit, "Pa") == 0)
        oo->ref = 2e-5;
    else if (strcmp(st->unit, "g") == 0)
        oo->ref = 1e-6 / 9.80665;
    else if (cli_is_velocity(st->unit, &to_unit))
        oo->ref = 1e-9 / to_unit; /* ISO 1683: 1 nm/s */
    if (vb_octave_bank_create(oo, st->fs_hz, 0, &k->bank, &err)) return cli_report(&err);
    return 0;
}

/* The default band (ISO 10816-3: 10-1000 Hz), its top cut to the Nyquist
 * frequency of a slower record (with a note); 0 when nothing is left. */
static int default_band(const vb_levels_report *r, double *lo, double *hi)
{
    *lo = 10;
    *hi = 1000;
    double nyq = r->fs_hz / 2;
    if (nyq >= *hi) return 1;
    if (nyq <= *lo) {
        cli_warn("levels: fs %g Hz: the velocity band 10-1000 Hz lies above the Nyquist "
                 "frequency %g Hz; no velocity RMS (choose a band with --band)",
                 r->fs_hz, nyq);
        return 0;
    }
    *hi = nyq;
    cli_warn("levels: fs %g Hz: velocity band 10-%g Hz (the Nyquist frequency), not "
             "10-1000 Hz",
             r->fs_hz, nyq);
    return 1;
}

/* Velocity RMS in the band from the PSD of the acceleration (m/s^2, integrated
 * once) or of the velocity (m/s, as it is), and the zone. */
static int velocity(const cli_sinks *k, vb_levels_report *r)
{
    if (opt.band) {
        if (cli_parse_band("levels", "band", opt.band, &r->band_lo_hz, &r->band_hi_hz)) return 2;
    } else if (!default_band(r, &r->band_lo_hz, &r->band_hi_hz)) {
        return opt.group ? cli_fail(2, "levels: --group needs the velocity: give --band") : 0;
    }
    vb_error err;
    vb_error_clear(&err);
    vb_spectrum psd;
    if (vb_spectrum_plan_result(k->plan, &psd, &err)) {
        vb_error_locate(&err, r->file, 0, 0, err.status == VB_EINVAL ? "nfft" : NULL);
        return cli_report(&err);
    }
    int s = vb_levels_band_rms(&psd, r->band_lo_hz, r->band_hi_hz, r->velocity_measured ? 0 : 1,
                               &r->velocity_rms_mm_s, &err);
    vb_spectrum_free(&psd);
    if (s) return cli_fail(2, "levels: --band: %s", err.message);
    r->velocity_rms_mm_s *= 1000;
    r->has_velocity = 1;
    if (!opt.group) return 0;
    r->group = opt.group[0] - '0';
    r->foundation = opt.foundation;
    vb_iso_foundation fd;
    if (vb_iso_foundation_parse(opt.foundation, &fd, &err)) return cli_report(&err);
    if (vb_iso10816_zone(r->velocity_rms_mm_s, (vb_iso_group)r->group, fd, &r->zone, &err))
        return cli_report(&err);
    r->has_zone = 1;
    return 0;
}

static int finish(const cli_sinks *k, const vb_stats *stats, vb_levels_report *r, vb_octave *oct)
{
    vb_error err;
    vb_error_clear(&err);
    if (vb_stats_result_get(stats, &r->stats, &err)) {
        vb_error_locate(&err, r->file, 0, 0, NULL);
        return cli_report(&err);
    }
    int s = k->plan ? velocity(k, r) : 0;
    if (!s && k->bank) {
        if (vb_octave_bank_result(k->bank, oct, &err)) {
            vb_error_locate(&err, r->file, 0, 0, "octave");
            return cli_report(&err);
        }
        r->octave = oct;
        r->level_unit = r->unit;
    }
    if (s) return s;
    vb_outfile of;
    if ((s = cli_output_open(&of))) return s;
    return cli_output_close(&of, strcmp(opt.format, "json") == 0 ? vb_levels_write_json(of.f, r)
                                                                 : vb_levels_write_table(of.f, r));
}

static int levels(const char *path)
{
    cli_stream st;
    int s = cli_stream_open("levels", path, &st);
    if (s) return s;
    double to_si = 1;
    int accel = cli_is_accel(st.unit, &to_si), vel = !accel && cli_is_velocity(st.unit, &to_si);
    if (opt.group && !accel && !vel) {
        cli_stream_close(&st);
        return cli_fail(2,
                        "levels: the ISO zone needs an acceleration (m/s^2, g) or a velocity "
                        "(m/s, mm/s), set with --unit, not "
                        "'%s'",
                        st.unit);
    }
    vb_stats stats;
    vb_stats_init(&stats);
    cli_sinks k = {NULL, to_si, &stats, NULL, NULL, 0};
    vb_spectrum_opts so;
    vb_octave_opts oo;
    vb_octave oct = {0};
    vb_levels_report r;
    memset(&r, 0, sizeof r);
    r.file = path;
    r.channel = st.channel;
    r.unit = st.unit;
    r.fs_hz = st.fs_hz;
    r.velocity_measured = vel;
    if (!(s = make_sinks(&st, &k, &so, &oo, accel || vel)) && !(s = cli_stream_pump(&st, &k)))
        s = finish(&k, &stats, &r, &oct);
    vb_octave_free(&oct);
    vb_octave_bank_free(k.bank);
    vb_spectrum_plan_free(k.plan);
    cli_stream_close(&st);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.format = "table";
    opt.foundation = "rigid";
    cli_signal_args_reset();
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_levels, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "levels: give one SIGNAL file (see 'vibra levels --help')");
    if (opt.db_ref < 0) return cli_fail(2, "levels: --db-ref must be > 0");
    return levels(pos[0]);
}

const cli_command cmd_levels = {
    .name = "levels",
    .run = run,
    .summary = "overall levels: rms, peak, crest, kurtosis, ISO velocity zone, octave bands",
    .usage = "SIGNAL [--fs F] [--channel C] [--group 1|2 --foundation rigid|flexible] "
             "[--octave 1|3 [--a-weight]] [--format table|json]",
    .details = "Velocity RMS (mm/s) is integrated from the acceleration PSD over the band (or\n"
               "taken from the PSD of a velocity input: m/s, mm/s, as in a vel_m_s column)\n"
               "(ISO 10816-3: 10-1000 Hz; 2-1000 Hz for 120-600 rpm) and rated A/B/C/D with the\n"
               "ISO 10816-3:2009 / 20816-3:2022 boundaries for the group and foundation.\n"
               "Octave bands: IEC 61260-1 base-10 edges, 3rd-order Butterworth band-pass filters\n"
               "in second-order sections; dB re --db-ref (1e-6 m/s^2 by default, ISO 1683).",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
