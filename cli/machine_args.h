/*
 * machine_args.h: the machine options of the diagnosis commands (analyze,
 * report of a signal): --rpm, --gear-teeth, --bearing, --bearing-geometry,
 * --env-band, --nfft, parsed into a vb_diagnose_opts.
 */
#ifndef VIBRA_MACHINE_ARGS_H
#define VIBRA_MACHINE_ARGS_H

#include "cli.h"
#include "vibra/signal/diagnose.h"

typedef struct cli_machine_args {
    const char *rpm, *gear, *bearing, *geometry, *env_band, *nfft;
} cli_machine_args;

extern cli_machine_args cli_mach;

/* clang-format off */
#define CLI_MACHINE_OPTIONS                                                                    \
    {"rpm", CLI_STRING, &cli_mach.rpm, "R", NULL,                                              \
     "running speed in rpm (else estimated from the spectrum, and said so)"},                 \
    {"gear-teeth", CLI_STRING, &cli_mach.gear, "Z1,Z2", NULL,                                  \
     "teeth of the gear on the measured shaft and of its mate"},                               \
    {"bearing", CLI_STRING, &cli_mach.bearing, "BPFO=..,BPFI=..,BSF=..,FTF=..", NULL,          \
     "bearing defect frequencies as orders of shaft speed"},                                   \
    {"bearing-geometry", CLI_STRING, &cli_mach.geometry, "n=..,d=..,D=..,angle=..", NULL,      \
     "rolling elements, element and pitch diameter (one unit), contact angle (deg)"},          \
    {"env-band", CLI_STRING, &cli_mach.env_band, "LO-HI", NULL,                                \
     "envelope band-pass in Hz (default: chosen by spectral kurtosis)"},                       \
    {"nfft", CLI_STRING, &cli_mach.nfft, "N", NULL,                                            \
     "spectrum segment length (default from the speed)"}
/* clang-format on */

void cli_machine_args_reset(void);
/* Parse cli_mach into o (from vb_diagnose_opts_default). 0 or 2 after printing. */
int cli_machine_opts(const char *cmd, vb_diagnose_opts *o);

#endif
