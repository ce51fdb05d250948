/*
 * cmd_rspec.c: `vibra rspec RECORD`: elastic response spectra of a record.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "plotopt.h"
#include "record_args.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_spectra.h"
#endif
#include "vibra/spectra/rspec.h"
#include "vibra/io/spectrum_read.h"
#include "vibra/write/spectra_write.h"
#include "vibra/base/alloc.h"

static struct {
    cli_record_args rec;
    const char *damping, *periods, *periods_file, *format, *plot_axes, *quantities;
    cli_plot_opts plot, tripartite; /* tripartite uses only .plot (the file) */
    double max_dt_ratio;
} opt;

static const cli_option options[] = {
    CLI_RECORD_OPTIONS(opt.rec),
    {"damping", CLI_STRING, &opt.damping, "Z1,Z2,...", NULL, "damping ratios (default 0.05)"},
    {"periods", CLI_STRING, &opt.periods, "FIRST:LAST:N", NULL,
     "N log-spaced periods, s (default 0.01:10:200)"},
    {"periods-file", CLI_STRING, &opt.periods_file, "FILE", NULL,
     "periods (s) from a file, one a line"},
    {"max-dt-ratio", CLI_DOUBLE, &opt.max_dt_ratio, "R", NULL,
     "interpolate the record when dt > R*T (default 0.1)"},
    {"quantities", CLI_STRING, &opt.quantities, "Q1,Q2,...", NULL,
     "compute only these: sd,sv,sa,psv,psa,t_sd,t_sv,t_sa or all (default all)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "csv|json", "output format (default csv)"},
    CLI_PLOT_OPTIONS(opt.plot),
    {"plot-axes", CLI_CHOICE, &opt.plot_axes, NULL, "log|linear", "axes of --plot (default log)"},
    {"tripartite", CLI_STRING, &opt.tripartite.plot, "FILE", NULL,
     "tripartite (four-coordinate) plot of PSV, SD and PSA"},
};

#ifdef VIBRA_HAVE_PLOT
static int plots(const char *path, const vb_rspec *rs)
{
    vb_error err;
    vb_error_clear(&err);
    vb_figure *fig = NULL;
    char title[512];
    const char *base = strrchr(path, '/');
    snprintf(title, sizeof title, "Response spectrum: %s", base ? base + 1 : path);
    int s = 0;
    if (cli_plot_wanted(&opt.plot)) {
        int st = vb_plot_rspec_figure(rs, title, strcmp(opt.plot_axes, "linear") != 0, &fig, &err);
        s = cli_plot_built("rspec", &opt.plot, st, fig, &err);
    }
    if (!s && opt.tripartite.plot) {
        const double *psv[64];
        char text[64][32];
        const char *labels[64];
        size_t nc = rs->n_damping < 64 ? rs->n_damping : 64;
        for (size_t d = 0; d < nc; d++) {
            psv[d] = rs->psv_m_s + d * rs->n_periods;
            snprintf(text[d], sizeof text[d], "ζ = %.3g %%", 100 * rs->damping[d]);
            labels[d] = text[d];
        }
        vb_tripartite t = {title, rs->n_periods, rs->period_s, 0, nc, psv, labels};
        vb_error_clear(&err);
        int st = vb_plot_tripartite_figure(&t, &fig, &err);
        s = cli_plot_built("rspec", &opt.tripartite, st, fig, &err);
    }
    return s;
}
#else
static int plots(const char *path, const vb_rspec *rs)
{
    (void)path, (void)rs;
    return 0; /* cli_plot_check refused --plot and --tripartite already */
}
#endif

/* --quantities: a comma-separated list of output column names without their
 * unit suffix (the VB_RSPEC_* bits in order), or "all". */
static int quantities(unsigned *q)
{
    static const char *const names[] = {"sd", "sv", "sa", "psv", "psa", "t_sd", "t_sv", "t_sa"};
    *q = 0;
    for (const char *p = opt.quantities; p && *p;) {
        size_t len = strcspn(p, ","), i = 0;
        if (len == 3 && strncmp(p, "all", 3) == 0)
            *q |= VB_RSPEC_ALL;
        else {
            while (i < 8 && !(strlen(names[i]) == len && strncmp(p, names[i], len) == 0))
                i++;
            if (i == 8)
                return cli_fail(2,
                                "rspec: --quantities: '%.*s' is not one of "
                                "sd,sv,sa,psv,psa,t_sd,t_sv,t_sa,all",
                                (int)len, p);
            *q |= 1u << i;
        }
        p += len + (p[len] == ',');
    }
    if (!*q) return cli_fail(2, "rspec: --quantities: give at least one quantity");
    if (cli_plot_wanted(&opt.plot) && !(*q & VB_RSPEC_PSA))
        return cli_fail(2, "rspec: --plot draws PSA: add psa to --quantities");
    if (opt.tripartite.plot && !(*q & VB_RSPEC_PSV))
        return cli_fail(2, "rspec: --tripartite draws PSV: add psv to --quantities");
    return 0;
}

static int periods(double **t, size_t *n)
{
    if (opt.periods && opt.periods_file)
        return cli_fail(2, "rspec: give --periods or --periods-file, not both");
    vb_error err;
    vb_error_clear(&err);
    if (opt.periods_file) {
        if (vb_numbers_read(opt.periods_file, t, n, &err)) return cli_report(&err);
        return 0;
    }
    double v[3] = {0.01, 10, 200};
    size_t k = 3;
    if (opt.periods && cli_parse_range("rspec", "periods", opt.periods, v, &k)) return 2;
    if (k != 3 || v[2] < 2 || v[2] != floor(v[2]) || v[2] > 1e6)
        return cli_fail(2, "rspec: --periods needs FIRST:LAST:N with a whole N >= 2");
    *n = (size_t)v[2];
    if (!(*t = vb_malloc(*n * sizeof **t))) return cli_fail(1, "rspec: out of memory");
    if (vb_rspec_periods_log(v[0], v[1], *n, *t, &err)) {
        free(*t);
        *t = NULL;
        return cli_fail(2, "rspec: --periods: %s", err.message);
    }
    return 0;
}

static int spectrum(const char *path, const vb_record *r, const double *t, size_t nt,
                    const double *z, size_t nz, unsigned q)
{
    vb_rspec_opts o = vb_rspec_opts_default();
    o.quantities = q;
    o.period_s = t;
    o.n_periods = nt;
    o.damping = z;
    o.n_damping = nz;
    o.max_dt_ratio = opt.max_dt_ratio;
    vb_rspec rs;
    vb_error err;
    vb_error_clear(&err);
    if (vb_rspec_solve(r->n, r->dt_s, r->accel_m_s2, &o, &rs, &err))
        return cli_fail(vb_status_exit_code(err.status), "rspec: %s", err.message);
    int s = plots(path, &rs);
    if (!s) {
        vb_record_info in = {path, r};
        int w = strcmp(opt.format, "json") == 0 ? vb_rspec_write_json(stdout, &in, &rs)
                                                : vb_rspec_write_csv(stdout, &in, &rs);
        if (w) s = cli_write_failed("rspec", w);
    }
    vb_rspec_free(&rs);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    cli_record_args_reset(&opt.rec);
    opt.format = "csv";
    opt.max_dt_ratio = 0.1;
    opt.plot_axes = "log";
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_rspec, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if ((s = cli_plot_check("rspec", &opt.plot)) >= 0) return s;
    if ((s = cli_plot_check("rspec", &opt.tripartite)) >= 0) return s;
    if (npos != 1) return cli_fail(2, "rspec: give one RECORD file (see 'vibra rspec --help')");
    double *t = NULL, *z = NULL, z_default = 0.05;
    size_t nt = 0, nz = 1;
    unsigned q = VB_RSPEC_ALL;
    if (opt.quantities && (s = quantities(&q))) return s;
    vb_rspec_isa isa;
    vb_error isa_err;
    vb_error_clear(&isa_err);
    if (vb_rspec_isa_auto(&isa, &isa_err)) cli_warn("%s", isa_err.message);
    if ((s = periods(&t, &nt))) return s;
    if (opt.damping && (s = cli_parse_list("rspec", "damping", opt.damping, &z, &nz))) {
        free(t);
        return s;
    }
    vb_record r;
    if (!(s = cli_load_record("rspec", pos[0], &opt.rec, &r))) {
        s = spectrum(pos[0], &r, t, nt, z ? z : &z_default, nz, q);
        vb_record_free(&r);
    }
    free(t);
    free(z);
    return s;
}

const cli_command cmd_rspec = {
    .name = "rspec",
    .run = run,
    .summary = "elastic response spectra (SD, SV, SA, PSV, PSA) of a ground-motion record",
    .usage =
        "RECORD [--units g|m/s2|gal] [--damping 0.02,0.05] [--periods 0.01:10:200 | "
        "--periods-file F] [--quantities psa,...] [--format csv|json] [--plot F] [--tripartite F]",
    .details =
        "Records: PEER AT2 (both header layouts), ESM/ITACA ASCII, USGS SMC, SCEC BBP,\n"
        "and one- or multi-column text or CSV (time first). Values are converted to\n"
        "m/s2. Each oscillator is integrated by the exact piecewise-linear recurrence\n"
        "(Nigam-Jennings); the record is interpolated band-limitedly where dt > T/10.\n"
        "SA is the absolute acceleration; PSV = w SD, PSA = w^2 SD. CSV columns:\n"
        "damping,period_s,freq_hz,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2,t_sd_s,t_sv_s,t_sa_s\n"
        "after one '#' line naming the record and its units; --quantities keeps only\n"
        "the columns asked for (and computes only those: psa alone is the fastest).\n"
        "VIBRA_ISA=generic|baseline|avx2|avx512 forces a copy of the kernel (same\n"
        "results); one this CPU cannot run is ignored with a warning.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
