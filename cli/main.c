/*
 * main.c: the vibra command: the subcommand table and dispatch.
 *
 * `vibra <command> [args]` runs cli_commands[i].run with argv starting at the
 * command name. Adding a command: write cli/cmd_<name>.c, declare its
 * cli_command in commands.h, add one line to the table below.
 *
 * VIBRA_FAIL_ALLOC is a testing aid (fail_alloc.c): it makes allocations
 * fail one at a time. Standard output is flushed and closed before exit and a failure there
 * (a full disk, a closed descriptor) is reported as an I/O failure (exit 3).
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "batch_worker.h"
#include "cli.h"
#include "commands.h"
#include "fail_alloc.h"
#include "progress_line.h"
#include "vibra/version.h"

const cli_command *const cli_commands[] = {
    &cmd_modes,  &cmd_sdof,    &cmd_frf,     &cmd_simulate,     &cmd_spectrum,
    &cmd_levels, &cmd_analyze, &cmd_damping, &cmd_frf_estimate, &cmd_report,
    &cmd_rspec,  &cmd_gm,      &cmd_srs,     &cmd_rsa,
    &cmd_torsion,
    &cmd_oscillator,
    &cmd_continuous,
    &cmd_balance, &cmd_engine,
    &cmd_estimate,
    &cmd_rotor,
    &cmd_chatter,
    &cmd_noise,
    &cmd_absorber, &cmd_pickup,
    &cmd_isolator, &cmd_random,
    &cmd_shoot,
    &cmd_equilibria, &cmd_duffing,
    &cmd_sweep,
    &cmd_hbm,
    &cmd_batch,
    &cmd_store,
    &cmd_trend, &cmd_alarms,
    &cmd_oma, &cmd_correlate,
    &cmd_ema,
    &cmd_runup,
};
const size_t cli_n_commands = sizeof cli_commands / sizeof cli_commands[0];

const cli_command *cli_find_command(const char *name)
{
    for (size_t i = 0; i < cli_n_commands; i++)
        if (strcmp(cli_commands[i]->name, name) == 0) return cli_commands[i];
    return NULL;
}

static void print_main_help(FILE *out)
{
    fprintf(out, "usage: vibra <command> [options]\n\n"
                 "vibra: mechanical-vibration analysis of lumped models and measured signals.\n\n"
                 "commands:\n");
    for (size_t i = 0; i < cli_n_commands; i++)
        fprintf(out, "  %-12s %s\n", cli_commands[i]->name, cli_commands[i]->summary);
    fprintf(out, "  %-12s %s\n", "help", "show help for a command: vibra help <command>");
    fprintf(out, "\n'vibra <command> --help' shows a command's options. "
                 "vibra --version prints the version.\n");
}

static int help_command(int argc, char **argv)
{
    if (argc < 3) {
        print_main_help(stdout);
        return 0;
    }
    const cli_command *c = cli_find_command(argv[2]);
    if (!c) return cli_fail(2, "help: unknown command '%s' (see 'vibra --help')", argv[2]);
    cli_print_help(stdout, c);
    return 0;
}

/* A closed descriptor 0, 1 or 2 would be reused by the next file opened, and
 * results or messages would land in it: hold each with /dev/null, stdout
 * read-only so that writing to it fails as it would on the closed one. */
static void hold_std_fds(void)
{
    static const int modes[3] = {O_RDONLY, O_RDONLY, O_WRONLY};
    for (int fd = 0; fd < 3; fd++) {
        if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
        int h = open("/dev/null", modes[fd]);
        if (h >= 0 && h != fd) {
            dup2(h, fd);
            close(h);
        }
    }
}

/* Flush and close stdout; exit status 3 with a message when that fails and
 * nothing was reported before. */
static int close_stdout(int status)
{
    errno = 0;
    int bad = fflush(stdout) != 0 || ferror(stdout);
    int e = errno;
    if (fclose(stdout) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (!bad || status) return status;
    return cli_fail(3, "writing to standard output failed: %s", e ? strerror(e) : "write error");
}

static int dispatch(int argc, char **argv)
{
    if (argc < 2) {
        print_main_help(stderr);
        return 2;
    }
    const char *name = argv[1];
    if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0) {
        print_main_help(stdout);
        return 0;
    }
    if (strcmp(name, "--version") == 0) {
        printf("vibra %s\n", VB_VERSION_STRING);
        return 0;
    }
    if (strcmp(name, "help") == 0) return help_command(argc, argv);
    if (strcmp(name, BATCH_WORKER_ARG) == 0) return batch_worker_main(); /* batch_worker.h */
    const cli_command *c = cli_find_command(name);
    if (!c) return cli_fail(2, "unknown command '%s' (see 'vibra --help')", name);
    /* --quiet and --progress are every command's (cli/progress_line.h). */
    argc = cli_progress_take_options(argc, argv);
    return c->run(argc - 1, argv + 1);
}

int main(int argc, char **argv)
{
    hold_std_fds();
    /* Results can be tens of megabytes (mode shapes of large models): a large
     * stdout buffer saves most of the per-call cost of stdio. */
    static char out_buffer[1 << 20];
    setvbuf(stdout, out_buffer, _IOFBF, sizeof out_buffer);
    return close_stdout(cli_fail_alloc_run(dispatch, argc, argv));
}
