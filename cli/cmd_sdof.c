/*
 * cmd_sdof.c: `vibra sdof --m M --k K ...`: every textbook quantity of an SDOF oscillator.
 */
#include <math.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "vibra/response/sdof.h"
#include "vibra/write/response_write.h"

/* NaN marks an option that was not given (the parser only stores finite numbers). */
static struct {
    double m, k, c, zeta, x0, v0, F0, freq_hz, me, Y, g, friction, eta;
    const char *format;
} opt;

static const cli_option options[] = {
    {"m", CLI_DOUBLE, &opt.m, "KG", NULL, "mass, kg (required, > 0)"},
    {"k", CLI_DOUBLE, &opt.k, "N/M", NULL, "stiffness, N/m (required, > 0)"},
    {"c", CLI_DOUBLE, &opt.c, "N*S/M", NULL, "viscous damping, N*s/m (default 0)"},
    {"zeta", CLI_DOUBLE, &opt.zeta, "Z", NULL, "damping ratio instead of --c"},
    {"x0", CLI_DOUBLE, &opt.x0, "M", NULL, "initial displacement, m (free response)"},
    {"v0", CLI_DOUBLE, &opt.v0, "M/S", NULL, "initial velocity, m/s (free response)"},
    {"F0", CLI_DOUBLE, &opt.F0, "N", NULL, "harmonic force amplitude, N (with --freq-hz)"},
    {"freq-hz", CLI_DOUBLE, &opt.freq_hz, "HZ", NULL, "forcing frequency, Hz"},
    {"me", CLI_DOUBLE, &opt.me, "KG*M", NULL, "rotating unbalance m*e at --freq-hz, kg*m"},
    {"Y", CLI_DOUBLE, &opt.Y, "M", NULL, "base displacement amplitude at --freq-hz, m"},
    {"friction", CLI_DOUBLE, &opt.friction, "N", NULL,
     "Coulomb friction force, N (forced response by equivalent viscous damping)"},
    {"loss-factor", CLI_DOUBLE, &opt.eta, "ETA", NULL,
     "hysteretic loss factor eta (forced response: c_eq = eta*k/w)"},
    {"g", CLI_DOUBLE, &opt.g, "M/S2", NULL, "gravity for the static deflection (9.80665)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
};

static int given(double v)
{
    return !isnan(v);
}

static int build_params(vb_sdof_params *p)
{
    *p = vb_sdof_params_default();
    if (!given(opt.m) || !given(opt.k)) return cli_fail(2, "sdof: give --m and --k");
    if (given(opt.c) && given(opt.zeta)) return cli_fail(2, "sdof: give --c or --zeta, not both");
    p->m_kg = opt.m, p->k_n_m = opt.k;
    if (given(opt.c)) p->c_ns_m = opt.c;
    if (given(opt.zeta)) p->zeta_given = 1, p->zeta = opt.zeta;
    if (given(opt.x0) || given(opt.v0)) {
        p->ic_given = 1;
        p->x0_m = given(opt.x0) ? opt.x0 : 0;
        p->v0_m_s = given(opt.v0) ? opt.v0 : 0;
    }
    int forced =
        given(opt.F0) || given(opt.me) || given(opt.Y) || given(opt.friction) || given(opt.eta);
    if (forced && !given(opt.freq_hz))
        return cli_fail(2, "sdof: --F0, --me, --Y, --friction and --loss-factor need --freq-hz");
    if (given(opt.freq_hz)) {
        p->force_given = 1;
        p->freq_hz = opt.freq_hz;
        p->F0_n = given(opt.F0) ? opt.F0 : 1.0;
    }
    if (given(opt.me)) p->me_kg_m = opt.me;
    if (given(opt.Y)) p->Y_m = opt.Y;
    if (given(opt.g)) p->g_m_s2 = opt.g;
    if (given(opt.friction)) p->friction_n = opt.friction;
    if (given(opt.eta)) p->loss_factor = opt.eta;
    return -1;
}

static int run(int argc, char **argv)
{
    opt.m = opt.k = opt.c = opt.zeta = opt.x0 = opt.v0 = NAN;
    opt.F0 = opt.freq_hz = opt.me = opt.Y = opt.g = opt.friction = opt.eta = NAN;
    opt.format = "table";
    const char *pos[1];
    size_t npos = 0;
    int s = cli_parse(&cmd_sdof, argc, argv, pos, 0, &npos);
    if (s >= 0) return s;
    vb_sdof_params p;
    if ((s = build_params(&p)) >= 0) return s;
    vb_sdof_result r;
    vb_error err;
    vb_error_clear(&err);
    if (vb_sdof_solve(&p, &r, &err)) {
        char buf[VB_ERROR_MESSAGE_MAX];
        snprintf(buf, sizeof buf, "sdof: %s", err.message);
        return cli_fail(2, "%s", buf);
    }
    s = strcmp(opt.format, "json") == 0 ? vb_sdof_write_json(stdout, &r)
                                        : vb_sdof_write_table(stdout, &r);
    return s ? cli_write_failed("sdof", s) : 0;
}

const cli_command cmd_sdof = {
    .name = "sdof",
    .run = run,
    .summary = "every textbook quantity of a single-degree-of-freedom oscillator",
    .usage = "--m M --k K [--c C | --zeta Z] [--x0 X --v0 V] [--F0 F --freq-hz f] "
             "[--me ME] [--Y Y]\n       [--friction F --loss-factor ETA] [--format table|json]",
    .details = "Natural and damped frequencies, critical damping, damping class, logarithmic\n"
               "decrement, Q and half-power bandwidth of the velocity response (exact: 2 zeta\n"
               "wn) and the displacement half-power bandwidth, static deflection and the\n"
               "displacement, velocity and acceleration resonances (none where they do not\n"
               "exist: zeta >= 1/sqrt(2)). With --x0/--v0, the free response of the damping\n"
               "class (under-, critically or overdamped closed form); with --freq-hz, the\n"
               "steady-state amplitude (of --F0, default 1 N), phase lag (undefined at\n"
               "undamped resonance), magnification factor, force transmissibility, energy\n"
               "dissipated per cycle, the unbalance (--me) and base-excitation (--Y)\n"
               "responses, and with --friction or --loss-factor their equivalent viscous\n"
               "damping. Closed forms: Rao, Mechanical Vibrations; Den Hartog (friction).",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
