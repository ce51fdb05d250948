/*
 * signal_report_cmd.c: the HTML report of a measured signal (signal_report_cmd.h):
 * statistics and the ISO zone, then the diagnosis, drawn with
 * vb_report_signal.
 */
#include "signal_report_cmd.h"

#include <string.h>
#include <strings.h>

#include "machine_args.h"
#include "signal_cli.h"

#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot_signal.h"
#include "vibra/report/report_signal.h"
#endif

int cli_is_signal_file(const char *path)
{
    const char *dot = strrchr(path, '.');
    return !(dot && (strcasecmp(dot, ".yaml") == 0 || strcasecmp(dot, ".yml") == 0));
}

#ifdef VIBRA_HAVE_PLOT
/* Statistics and, with a group, the ISO zone of the overall velocity. */
static int levels(const vb_signal *sig, const vb_diagnosis *d, const char *group,
                  const char *foundation, vb_report_signal_info *in)
{
    vb_stats st;
    vb_stats_init(&st);
    vb_stats_push(&st, sig->n_samples, sig->data);
    vb_error err;
    vb_error_clear(&err);
    if (vb_stats_result_get(&st, &in->stats, &err)) return cli_report(&err);
    if (!group) return 0;
    in->group = group[0] - '0';
    in->foundation = foundation;
    vb_iso_foundation fd;
    if (vb_iso_foundation_parse(foundation, &fd, &err)) return cli_report(&err);
    if (vb_iso10816_zone(d->velocity_rms_mm_s, (vb_iso_group)in->group, fd, &in->zone, &err))
        return cli_report(&err);
    in->has_zone = 1;
    in->velocity_rms_mm_s = d->velocity_rms_mm_s;
    return 0;
}

static int write(const char *path, const char *output, const char *title,
                 const vb_report_signal_info *in, const vb_diagnosis *d)
{
    vb_error err;
    vb_error_clear(&err);
    vb_report *rep = NULL;
    int s = vb_report_create(title ? title : "vibra signal report", path, &rep, &err);
    if (!s) s = vb_report_signal(rep, in, d, &err);
    if (!s) s = vb_report_write(rep, output, &err);
    vb_report_free(rep);
    return s ? cli_report(&err) : 0;
}

int cli_report_signal(const char *path, const char *output, const char *title, const char *group,
                      const char *foundation)
{
    vb_diagnose_opts o;
    int s = cli_machine_opts("report", &o);
    vb_signal *sig = NULL;
    if (s || (s = cli_load_channel("report", path, &sig))) return s;
    double k;
    if (!cli_is_accel(sig->unit, &k)) {
        s = cli_fail(2,
                     "report: '%s' channel '%s' is in %s: a signal report needs an acceleration "
                     "(m/s^2, g; set with --unit)",
                     path, sig->names[0], sig->unit);
        vb_signal_free(sig);
        return s;
    }
    cli_accel_to_si(sig);
    vb_diagnosis d;
    vb_error err;
    vb_error_clear(&err);
    if (vb_diagnose(sig->n_samples, sig->data, sig->fs_hz, &o, &d, &err)) {
        vb_error_locate(&err, path, 0, 0, NULL);
        vb_signal_free(sig);
        return cli_report(&err);
    }
    vb_report_signal_info in;
    memset(&in, 0, sizeof in);
    in.file = path;
    in.channel = sig->names[0];
    in.unit = sig->unit;
    in.fs_hz = sig->fs_hz;
    if (!(s = levels(sig, &d, group, foundation, &in))) s = write(path, output, title, &in, &d);
    vb_diagnosis_free(&d);
    vb_signal_free(sig);
    return s;
}
#else
int cli_report_signal(const char *path, const char *output, const char *title, const char *group,
                      const char *foundation)
{
    (void)path, (void)output, (void)title, (void)group, (void)foundation;
    return cli_fail(2, "report: vibra was built without PLplot, which the report needs");
}
#endif
