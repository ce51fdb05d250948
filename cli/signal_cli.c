/*
 * signal_cli.c: shared plumbing of the signal subcommands (signal_cli.h).
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "signal_cli.h"
#include "vibra/base/alloc.h"

#define G_STANDARD 9.80665 /* m/s^2 per g (ISO 80000-3) */

cli_signal_args cli_sig;

void cli_signal_args_reset(void)
{
    memset(&cli_sig, 0, sizeof cli_sig);
    cli_sig.calibration = 1.0;
}

static int parse_positive(const char *text, double *v)
{
    char *end = NULL;
    errno = 0;
    *v = strtod(text, &end);
    return end != text && *end == '\0' && errno == 0 && isfinite(*v) && *v > 0;
}

int cli_signal_read_opts(const char *cmd, vb_signal_read_opts *o)
{
    *o = vb_signal_read_opts_default();
    if (cli_sig.fs && !parse_positive(cli_sig.fs, &o->fs_hz))
        return cli_fail(2, "%s: --fs must be a finite number > 0, not '%s'", cmd, cli_sig.fs);
    if (cli_sig.calibration == 0) return cli_fail(2, "%s: --calibration must be non-zero", cmd);
    o->calibration = cli_sig.calibration;
    o->channel = cli_sig.channel;
    o->unit = cli_sig.unit;
    return 0;
}

/* An empty unit becomes the one the channel's name states, else m/s^2. */
static void default_unit(char *unit, size_t n, const char *channel)
{
    if (!unit[0] && !vb_column_unit(channel, unit, n)) snprintf(unit, n, "m/s^2");
}

int cli_load_channel(const char *cmd, const char *path, vb_signal **out)
{
    vb_signal_read_opts o;
    int s = cli_signal_read_opts(cmd, &o);
    if (s) return s;
    vb_error err;
    vb_error_clear(&err);
    vb_signal *all = NULL;
    if (vb_signal_read(path, &o, &all, &err)) return cli_report(&err);
    if (all->n_channels == 1) {
        default_unit(all->unit, sizeof all->unit, all->names[0]);
        *out = all;
        return 0;
    }
    cli_warn("%s: '%s' has %zu channels; using '%s' (choose with --channel)", cmd, path,
             all->n_channels, all->names[0]);
    s = vb_signal_extract(all, 0, out, &err);
    if (!s) default_unit((*out)->unit, sizeof(*out)->unit, all->names[0]);
    vb_signal_free(all);
    return s ? cli_report(&err) : 0;
}

enum { ACCELERATION, VELOCITY };

/* Units the signal commands convert, with their factor to m/s^2 or m/s. */
static const struct {
    const char *unit;
    int kind;
    double to_si;
} known_units[] = {
    {"m/s^2", ACCELERATION, 1.0}, {"m/s2", ACCELERATION, 1.0},    {"g", ACCELERATION, G_STANDARD},
    {"gal", ACCELERATION, 0.01},  {"cm/s^2", ACCELERATION, 0.01}, {"mm/s^2", ACCELERATION, 0.001},
    {"m/s", VELOCITY, 1.0},       {"mm/s", VELOCITY, 1e-3},       {"cm/s", VELOCITY, 1e-2},
    {"in/s", VELOCITY, 0.0254},
};

static int unit_of_kind(const char *unit, int kind, double *to_si)
{
    *to_si = 1.0;
    for (size_t i = 0; i < sizeof known_units / sizeof known_units[0]; i++)
        if (known_units[i].kind == kind && strcmp(unit, known_units[i].unit) == 0) {
            *to_si = known_units[i].to_si;
            return 1;
        }
    return 0;
}

int cli_is_accel(const char *unit, double *to_si)
{
    return unit_of_kind(unit, ACCELERATION, to_si);
}

int cli_is_velocity(const char *unit, double *to_si)
{
    return unit_of_kind(unit, VELOCITY, to_si);
}

void cli_accel_to_si(vb_signal *sig)
{
    double k;
    if (!cli_is_accel(sig->unit, &k) || k == 1.0) return;
    for (size_t i = 0; i < sig->n_samples * sig->n_channels; i++)
        sig->data[i] *= k;
    snprintf(sig->unit, sizeof sig->unit, "m/s^2");
}

int cli_parse_size(const char *cmd, const char *opt, const char *text, size_t *v)
{
    if (!text) return 0;
    char *end = NULL;
    errno = 0;
    unsigned long long x = strtoull(text, &end, 10);
    if (end == text || *end || errno || x == 0 || text[0] == '-')
        return cli_fail(2, "%s: --%s needs a positive integer, not '%s'", cmd, opt, text);
    *v = (size_t)x;
    return 0;
}

int cli_parse_band(const char *cmd, const char *opt, const char *text, double *lo, double *hi)
{
    char *end = NULL;
    errno = 0;
    *lo = strtod(text, &end);
    if (end == text || *end != '-' || !isfinite(*lo)) goto bad;
    const char *p = end + 1;
    *hi = strtod(p, &end);
    if (end == p || *end || !isfinite(*hi) || !(*lo >= 0) || !(*hi > *lo)) goto bad;
    return 0;
bad:
    return cli_fail(2, "%s: --%s needs LO-HI in Hz with 0 <= LO < HI, not '%s'", cmd, opt, text);
}

static int kv_one(const char *cmd, const char *opt, const char *item, size_t len,
                  const char *const *keys, double *values, int *seen)
{
    const char *eq = memchr(item, '=', len);
    if (!eq) return cli_fail(2, "%s: --%s: '%.*s' is not key=value", cmd, opt, (int)len, item);
    for (size_t i = 0; keys[i]; i++) {
        if (strlen(keys[i]) != (size_t)(eq - item) || strncmp(keys[i], item, (size_t)(eq - item)))
            continue;
        char num[64];
        size_t vl = len - (size_t)(eq - item) - 1;
        snprintf(num, sizeof num, "%.*s", (int)(vl < 63 ? vl : 63), eq + 1);
        char *end = NULL;
        errno = 0;
        values[i] = strtod(num, &end);
        if (end == num || *end || errno || !isfinite(values[i]))
            return cli_fail(2, "%s: --%s: %s needs a finite number, not '%s'", cmd, opt, keys[i],
                            num);
        seen[i] = 1;
        return 0;
    }
    return cli_fail(2, "%s: --%s: unknown key '%.*s'", cmd, opt, (int)(eq - item), item);
}

int cli_parse_kv(const char *cmd, const char *opt, const char *text, const char *const *keys,
                 double *values, int *seen)
{
    for (const char *p = text; *p;) {
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        int s = kv_one(cmd, opt, p, len, keys, values, seen);
        if (s) return s;
        if (!comma) break;
        p = comma + 1;
    }
    return 0;
}

int cli_output_open(vb_outfile *o)
{
    vb_error err;
    vb_error_clear(&err);
    if (vb_outfile_open(o, cli_sig.output ? cli_sig.output : "-", &err)) return cli_report(&err);
    return 0;
}

int cli_output_close(vb_outfile *o, int status)
{
    vb_error err;
    vb_error_clear(&err);
    if (status) {
        vb_outfile_abort(o);
        return cli_write_failed(NULL, status);
    }
    if (vb_outfile_commit(o, &err)) return cli_report(&err);
    return 0;
}

#define BLOCK_FRAMES 65536
#define BLOCK_VALUES ((size_t)1 << 20)

int cli_stream_open(const char *cmd, const char *path, cli_stream *st)
{
    memset(st, 0, sizeof *st);
    st->cmd = cmd;
    vb_signal_read_opts ro;
    int s = cli_signal_read_opts(cmd, &ro);
    if (s) return s;
    vb_error err;
    vb_error_clear(&err);
    if (vb_signal_reader_open(path, &ro, &st->r, &err)) return cli_report(&err);
    st->nc = vb_signal_reader_n_channels(st->r);
    if (st->nc > 1)
        cli_warn("%s: '%s' has %zu channels; using '%s' (choose with --channel)", cmd, path, st->nc,
                 vb_signal_reader_name(st->r, 0));
    snprintf(st->channel, sizeof st->channel, "%s", vb_signal_reader_name(st->r, 0));
    snprintf(st->unit, sizeof st->unit, "%s", vb_signal_reader_unit(st->r));
    default_unit(st->unit, sizeof st->unit, st->channel);
    st->fs_hz = vb_signal_reader_fs_hz(st->r);
    return 0;
}

static void feed(const cli_sinks *k, size_t n, const double *x, double *scaled)
{
    if (k->stats) vb_stats_push(k->stats, n, x);
    if (k->bank) vb_octave_bank_push(k->bank, n, x);
    if (!k->plan) return;
    if (k->plan_scale == 1.0 || k->plan_scale == 0) {
        vb_spectrum_plan_push(k->plan, n, x);
        return;
    }
    for (size_t i = 0; i < n; i++)
        scaled[i] = x[i] * k->plan_scale;
    vb_spectrum_plan_push(k->plan, n, scaled);
}

/* The plan of sinks->plan_opts for a stream whose first block holds got of
 * block frames (the whole record when got < block, see read_block). */
static int make_plan(const char *cmd, cli_stream *st, cli_sinks *k, size_t got, size_t block)
{
    vb_spectrum_opts so = *k->plan_opts;
    if (k->fit_nfft && got < block && got < so.nfft && got >= 16) {
        size_t n = 16;
        while (2 * n <= got)
            n *= 2;
        cli_warn("%s: the record has %zu samples, fewer than the default segment %zu: "
                 "nfft %zu (set it with --nfft)",
                 cmd, got, so.nfft, n);
        so.nfft = n;
    }
    vb_error err;
    vb_error_clear(&err);
    if (vb_spectrum_plan_create(&so, st->fs_hz, &k->plan, &err)) return cli_report(&err);
    return 0;
}

/* Read up to max frames into frames, calling the reader until the block is
 * full or the record ends (a reader may deliver fewer frames per call than
 * asked when frames are wide), so *got < max means the end of the record. */
static int read_block(cli_stream *st, size_t max, double *frames, size_t *got, vb_error *err)
{
    size_t n = 0;
    *got = 0;
    do {
        int s = vb_signal_reader_read(st->r, max - *got, frames + *got * st->nc, &n, err);
        if (s) return s;
        *got += n;
    } while (n > 0 && *got < max);
    return 0;
}

int cli_stream_pump(cli_stream *st, cli_sinks *sinks)
{
    /* Blocks of at most BLOCK_VALUES values, so memory is bounded by bytes
     * whatever the channel count a file declares. */
    size_t nc = st->nc ? st->nc : 1, block = BLOCK_VALUES / nc;
    if (block > BLOCK_FRAMES) block = BLOCK_FRAMES;
    if (block == 0) block = 1;
    double *frames = vb_malloc(block * nc * sizeof *frames), *x = vb_malloc(2 * block * sizeof *x);
    vb_error err;
    vb_error_clear(&err);
    size_t got = 0;
    int s = frames && x ? 0 : cli_fail(1, "out of memory");
    while (!s) {
        if (read_block(st, block, frames, &got, &err)) {
            s = cli_report(&err);
            break;
        }
        if (st->n_read == 0 && sinks->plan_opts && !sinks->plan &&
            (s = make_plan(st->cmd, st, sinks, got, block)))
            break;
        if (got == 0) break;
        for (size_t i = 0; i < got; i++)
            x[i] = frames[i * nc + st->sel];
        feed(sinks, got, x, x + block);
        st->n_read += got;
        if (got < block) break; /* the end of the record */
    }
    free(frames);
    free(x);
    return s;
}

void cli_stream_close(cli_stream *st)
{
    vb_signal_reader_close(st->r);
    st->r = NULL;
}
