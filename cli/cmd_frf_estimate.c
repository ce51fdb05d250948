/*
 * cmd_frf_estimate.c: `vibra frf-estimate INPUT OUTPUT`: H1 or H2 and the
 * coherence from an excitation and a response record.
 */
#include <string.h>

#include "commands.h"
#include "signal_cli.h"
#include "vibra/signal/frf_estimate.h"
#include "vibra/write/signal_write.h"

static struct {
    const char *estimator, *window, *nfft, *format, *in_channel, *out_channel;
    double overlap;
} opt;

static const cli_option options[] = {
    CLI_SIGNAL_OPTIONS,
    {"input-channel", CLI_STRING, &opt.in_channel, "C", NULL,
     "channel of INPUT (default: --channel)"},
    {"output-channel", CLI_STRING, &opt.out_channel, "C", NULL,
     "channel of OUTPUT (default: --channel)"},
    {"estimator", CLI_CHOICE, &opt.estimator, NULL, "h1|h2",
     "H1 = Gxy/Gxx (noise on the output) or H2 = Gyy/Gyx (noise on the input); default h1"},
    {"window", CLI_STRING, &opt.window, "W", NULL, "hann (default), rect (impacts), flattop, ..."},
    {"nfft", CLI_STRING, &opt.nfft, "N", NULL, "segment length (default 4096)"},
    {"overlap", CLI_DOUBLE, &opt.overlap, "F", NULL, "segment overlap 0..0.95 (default 0.5)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
};

static int estimate(const vb_signal *x, const vb_signal *y)
{
    vb_frf_estimate_opts o = vb_frf_estimate_opts_default();
    vb_error err;
    vb_error_clear(&err);
    if (vb_window_parse(opt.window, &o.window, &err))
        return cli_fail(2, "frf-estimate: --window: %s", err.message);
    if (cli_parse_size("frf-estimate", "nfft", opt.nfft, &o.nfft)) return 2;
    o.overlap = opt.overlap;
    o.estimator = strcmp(opt.estimator, "h2") == 0 ? VB_FRF_H2 : VB_FRF_H1;
    if (x->n_samples != y->n_samples || x->fs_hz != y->fs_hz)
        return cli_fail(2, "frf-estimate: input and output differ in length or sample rate");
    vb_frf_estimate f;
    if (vb_frf_estimate_compute(x->n_samples, x->data, y->data, x->fs_hz, &o, &f, &err))
        return cli_report(&err);
    char unit[2 * VB_SIGNAL_UNIT_MAX + 4];
    snprintf(unit, sizeof unit, "(%s)/(%s)", y->unit, x->unit);
    vb_outfile of;
    int s = cli_output_open(&of);
    if (!s)
        s = cli_output_close(&of, strcmp(opt.format, "json") == 0
                                      ? vb_frf_estimate_write_json(of.f, &f, unit)
                                      : vb_frf_estimate_write_csv(of.f, &f, unit));
    vb_frf_estimate_free(&f);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.estimator = "h1";
    opt.window = "hann";
    opt.format = "csv";
    opt.overlap = 0.5;
    cli_signal_args_reset();
    const char *pos[2];
    size_t npos = 0;
    int s = cli_parse(&cmd_frf_estimate, argc, argv, pos, 2, &npos);
    if (s >= 0) return s;
    if (npos != 2)
        return cli_fail(2, "frf-estimate: give INPUT and OUTPUT signal files (see --help)");
    vb_signal *x = NULL, *y = NULL;
    const char *both = cli_sig.channel;
    cli_sig.channel = opt.in_channel ? opt.in_channel : both;
    if ((s = cli_load_channel("frf-estimate", pos[0], &x))) return s;
    cli_sig.channel = opt.out_channel ? opt.out_channel : both;
    if (!(s = cli_load_channel("frf-estimate", pos[1], &y))) s = estimate(x, y);
    vb_signal_free(x);
    vb_signal_free(y);
    return s;
}

const cli_command cmd_frf_estimate = {
    .name = "frf-estimate",
    .run = run,
    .summary = "H1/H2 frequency response and coherence from excitation and response records",
    .usage = "INPUT OUTPUT [--channel C | --input-channel C --output-channel C] "
             "[--estimator h1|h2] [--window W] [--nfft N] [--format csv|json]",
    .details = "Welch-averaged auto and cross spectra of the two records (same length and fs).\n"
               "CSV columns freq_hz,h1_re,h1_im,h1_mag,h1_phase_deg,coherence, ready for\n"
               "`vibra damping --method halfpower`.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
