/*
 * commands.h: one cli_command per subcommand, each defined in cli/cmd_<name>.c.
 */
#ifndef VIBRA_COMMANDS_H
#define VIBRA_COMMANDS_H

#include "cli.h"

extern const cli_command cmd_modes;
extern const cli_command cmd_sdof;
extern const cli_command cmd_frf;
extern const cli_command cmd_simulate;
extern const cli_command cmd_spectrum;
extern const cli_command cmd_levels;
extern const cli_command cmd_analyze;
extern const cli_command cmd_damping;
extern const cli_command cmd_frf_estimate;
extern const cli_command cmd_report;
extern const cli_command cmd_rspec;
extern const cli_command cmd_gm;
extern const cli_command cmd_srs;
extern const cli_command cmd_rsa;
extern const cli_command cmd_torsion;
extern const cli_command cmd_oscillator;
extern const cli_command cmd_continuous;
extern const cli_command cmd_balance;
extern const cli_command cmd_engine;
extern const cli_command cmd_estimate;
extern const cli_command cmd_rotor;
extern const cli_command cmd_chatter;
extern const cli_command cmd_noise;
extern const cli_command cmd_absorber;
extern const cli_command cmd_pickup;
extern const cli_command cmd_isolator;
extern const cli_command cmd_random;
extern const cli_command cmd_sweep;
extern const cli_command cmd_hbm;
extern const cli_command cmd_shoot;
extern const cli_command cmd_rotor_cantilever; /* a `rotor` analysis (cmd_rotor.c) */
extern const cli_command cmd_equilibria;
extern const cli_command cmd_duffing;
extern const cli_command cmd_batch;
extern const cli_command cmd_store;
extern const cli_command cmd_trend;
extern const cli_command cmd_ema;
extern const cli_command cmd_alarms;
extern const cli_command cmd_runup;
extern const cli_command cmd_oma;
extern const cli_command cmd_correlate;

#endif
