/*
 * machine_args.c: parsing the machine options of the diagnosis commands
 * (machine_args.h).
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "machine_args.h"
#include "signal_cli.h"

cli_machine_args cli_mach;

void cli_machine_args_reset(void)
{
    memset(&cli_mach, 0, sizeof cli_mach);
}

static int parse_gear(const char *cmd, vb_diagnose_opts *o)
{
    const char *t = cli_mach.gear;
    char *end = NULL;
    errno = 0;
    long z1 = strtol(t, &end, 10), z2 = 0;
    if (end != t && *end == ',') {
        const char *p = end + 1;
        z2 = strtol(p, &end, 10);
        if (end == p) z2 = -1;
    }
    if (*end || errno || z1 < 1 || z1 > 100000 || z2 < 0 || z2 > 100000)
        return cli_fail(2, "%s: --gear-teeth needs Z1 or Z1,Z2 (positive integers), not '%s'", cmd,
                        t);
    o->gear_teeth[0] = (int)z1;
    o->gear_teeth[1] = (int)z2;
    return 0;
}

static int parse_orders(const char *cmd, vb_diagnose_opts *o)
{
    static const char *const keys[] = {"BPFO", "BPFI", "BSF", "FTF", NULL};
    double v[4] = {0};
    int seen[4] = {0};
    if (cli_parse_kv(cmd, "bearing", cli_mach.bearing, keys, v, seen)) return 2;
    for (int i = 0; i < 4; i++)
        if (!seen[i] || !(v[i] > 0))
            return cli_fail(2, "%s: --bearing needs %s > 0 (orders of shaft speed)", cmd, keys[i]);
    o->bearing = (vb_bearing_orders){v[0], v[1], v[2], v[3]};
    return 0;
}

static int parse_geometry(const char *cmd, vb_diagnose_opts *o)
{
    static const char *const keys[] = {"n", "d", "D", "angle", NULL};
    double v[4] = {0};
    int seen[4] = {0};
    if (cli_parse_kv(cmd, "bearing-geometry", cli_mach.geometry, keys, v, seen)) return 2;
    if (!seen[0] || !seen[1] || !seen[2] || v[0] != floor(v[0]))
        return cli_fail(2, "%s: --bearing-geometry needs n (integer), d and D", cmd);
    vb_bearing_geometry g = {(int)v[0], v[1], v[2], v[3]};
    vb_error err;
    vb_error_clear(&err);
    if (vb_bearing_orders_from_geometry(&g, &o->bearing, &err))
        return cli_fail(2, "%s: --bearing-geometry: %s", cmd, err.message);
    return 0;
}

static int parse_bearing(const char *cmd, vb_diagnose_opts *o)
{
    if (cli_mach.bearing && cli_mach.geometry)
        return cli_fail(2, "%s: give --bearing or --bearing-geometry, not both", cmd);
    int s = cli_mach.bearing    ? parse_orders(cmd, o)
            : cli_mach.geometry ? parse_geometry(cmd, o)
                                : 0;
    o->has_bearing = !s && (cli_mach.bearing || cli_mach.geometry);
    return s;
}

int cli_machine_opts(const char *cmd, vb_diagnose_opts *o)
{
    *o = vb_diagnose_opts_default();
    if (cli_mach.rpm) {
        char *end = NULL;
        errno = 0;
        double r = strtod(cli_mach.rpm, &end);
        if (end == cli_mach.rpm || *end || errno || !isfinite(r) || !(r > 0))
            return cli_fail(2, "%s: --rpm must be a number > 0, not '%s'", cmd, cli_mach.rpm);
        o->shaft_hz = r / 60.0;
    }
    if (cli_mach.gear && parse_gear(cmd, o)) return 2;
    if (parse_bearing(cmd, o)) return 2;
    if (cli_mach.env_band && cli_parse_band(cmd, "env-band", cli_mach.env_band,
                                            &o->envelope.f_lo_hz, &o->envelope.f_hi_hz))
        return 2;
    return cli_parse_size(cmd, "nfft", cli_mach.nfft, &o->nfft);
}
