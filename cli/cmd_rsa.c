/*
 * cmd_rsa.c: `vibra rsa MODEL --spectrum FILE`: modal response-spectrum analysis.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "load_args.h"
#include "vibra/modal/modal.h"
#include "vibra/spectra/rsa.h"
#include "vibra/io/spectrum_read.h"
#include "vibra/write/spectra_write.h"

static struct {
    const char *spectrum, *combine, *format;
    double damping, modes;
} opt;

static const cli_option options[] = {
    {"spectrum", CLI_STRING, &opt.spectrum, "FILE", NULL,
     "CSV with columns period_s and psa_m_s2 (or psa_g, psa_cm_s2; vibra rspec output works)"},
    {"damping", CLI_DOUBLE, &opt.damping, "Z", NULL,
     "damping ratio: picks the spectrum's rows and sets CQC (default 0.05)"},
    {"combine", CLI_CHOICE, &opt.combine, NULL, "srss|cqc|abs", "modal combination (default cqc)"},
    {"modes", CLI_DOUBLE, &opt.modes, "N", NULL, "include the N lowest modes (default all)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
};

static int analyse(const char *path, const vb_model *model, const vb_system *sys,
                   const vb_design_spectrum *sp)
{
    vb_error err;
    vb_error_clear(&err);
    vb_modes modes;
    if (vb_modal_solve(sys, NULL, &modes, &err)) {
        vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    vb_rsa_opts o = vb_rsa_opts_default();
    vb_rsa_combine_parse(opt.combine, &o.combine, NULL);
    o.zeta = opt.damping;
    o.n_modes = (size_t)opt.modes;
    vb_rsa r;
    int s = 0;
    if (vb_rsa_solve(model, sys, &modes, sp, &o, &r, &err)) {
        s = cli_fail(vb_status_exit_code(err.status), "rsa: '%s': %s", path, err.message);
    } else {
        if (r.mass_warning)
            cli_warn("rsa: the %zu modes included carry %.1f %% of the mass (< 90 %%)", r.n_modes,
                     r.mass_pct_included);
        int w = strcmp(opt.format, "json") == 0 ? vb_rsa_write_json(stdout, model, &r)
                                                : vb_rsa_write_table(stdout, model, &r);
        if (w) s = cli_write_failed("rsa", w);
        vb_rsa_free(&r);
    }
    vb_modes_free(&modes);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.combine = "cqc";
    opt.format = "table";
    opt.damping = 0.05;
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_rsa, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "rsa: give one MODEL file (see 'vibra rsa --help')");
    if (!opt.spectrum) return cli_fail(2, "rsa: --spectrum FILE is required");
    if (!(opt.damping >= 0 && opt.damping < 1))
        return cli_fail(2, "rsa: --damping must be in [0, 1)");
    if (opt.modes < 0 || opt.modes != floor(opt.modes) || opt.modes > 1e6)
        return cli_fail(2, "rsa: --modes must be a whole number");
    vb_error err;
    vb_error_clear(&err);
    double *t = NULL, *a = NULL;
    size_t n = 0;
    if (vb_design_spectrum_read(opt.spectrum, opt.damping, &t, &a, &n, &err))
        return cli_report(&err);
    vb_model *model = NULL;
    vb_system sys;
    if (!(s = cli_load_system(pos[0], &model, &sys))) {
        vb_design_spectrum sp = {n, t, a};
        s = analyse(pos[0], model, &sys, &sp);
        vb_system_free(&sys);
        vb_model_free(model);
    }
    free(t);
    free(a);
    return s;
}

const cli_command cmd_rsa = {
    .name = "rsa",
    .run = run,
    .summary = "modal response-spectrum analysis: floor displacements, drifts, shears",
    .usage = "MODEL --spectrum FILE [--damping Z] [--combine srss|cqc|abs] [--format table|json]",
    .details = "Ground motion along every translational DOF. Per mode: period, participation,\n"
               "effective mass and its cumulative %, PSA(T) interpolated linearly in T, and\n"
               "the peak modal responses; combined peak displacements, spring deformations\n"
               "(inter-storey drifts), spring forces (storey shears) and base shear by SRSS,\n"
               "CQC (Der Kiureghian) or ABS. Warns when the modes carry < 90 % of the mass.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
