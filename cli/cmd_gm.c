/*
 * cmd_gm.c: `vibra gm RECORD`: ground-motion intensity measures.
 */
#include <math.h>
#include <string.h>

#include "commands.h"
#include "record_args.h"
#include "vibra/spectra/gm.h"
#include "vibra/write/spectra_write.h"

static struct {
    cli_record_args rec;
    double baseline;
    const char *integration;
    const char *format;
} opt;

static const cli_option options[] = {
    CLI_RECORD_OPTIONS(opt.rec),
    {"baseline", CLI_DOUBLE, &opt.baseline, "P", NULL,
     "degree of the velocity baseline removed before PGV and PGD, 0 (none) to 3 (default 2)"},
    {"integration", CLI_CHOICE, &opt.integration, NULL, "samples|linear",
     "rule for Arias intensity, CAV and D5-95: sample sums dt*sum (a band-limited record) or "
     "exact integrals of the linear interpolant"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
};

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    cli_record_args_reset(&opt.rec);
    opt.baseline = 2;
    opt.format = "table";
    vb_gm_opts o = vb_gm_opts_default();
    opt.integration = vb_gm_integration_name(o.integration);
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_gm, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "gm: give one RECORD file (see 'vibra gm --help')");
    if (!(opt.baseline >= 0 && opt.baseline <= 3) || opt.baseline != floor(opt.baseline))
        return cli_fail(2, "gm: --baseline must be 0, 1, 2 or 3");
    vb_record r;
    if ((s = cli_load_record("gm", pos[0], &opt.rec, &r))) return s;
    o.baseline_order = (int)opt.baseline;
    o.integration = (vb_gm_integration)vb_gm_integration_from_name(opt.integration);
    vb_gm g;
    vb_error err;
    vb_error_clear(&err);
    if (vb_gm_solve(r.n, r.dt_s, r.accel_m_s2, &o, &g, &err)) {
        s = cli_fail(vb_status_exit_code(err.status), "gm: %s", err.message);
    } else {
        vb_record_info in = {pos[0], &r};
        int w = strcmp(opt.format, "json") == 0 ? vb_gm_write_json(stdout, &in, &g)
                                                : vb_gm_write_table(stdout, &in, &g);
        if (w) s = cli_write_failed("gm", w);
    }
    vb_record_free(&r);
    return s;
}

const cli_command cmd_gm = {
    .name = "gm",
    .run = run,
    .summary = "ground-motion measures: PGA, PGV, PGD, Arias intensity, CAV, D5-95, Tp",
    .usage = "RECORD [--units g|m/s2|gal] [--baseline P] [--integration samples|linear]\n"
             "       [--format table|json]",
    .details = "PGV and PGD come from exact integration of the piecewise-linear acceleration\n"
               "after removing the least-squares polynomial c1 t + ... + cP t^P from the\n"
               "velocity (P = 2 by default; 0 for none). Arias intensity pi/(2g) int a^2 dt\n"
               "(g = 9.80665), CAV = int |a| dt, D5-95 from the Husid curve, the integrals\n"
               "by sample sums dt*sum (--integration samples, the rule of PEER, Boore and\n"
               "eqsig for band-limited records) or on the linear interpolant (linear). Tp =\n"
               "period of the peak 5 %-damped PSA between 0.02 and 4 s.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
