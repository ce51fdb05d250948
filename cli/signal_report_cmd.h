/*
 * signal_report_cmd.h: `vibra report SIGNAL -o FILE.html`: the report of a
 * measured signal (sections Signal and Diagnosis), options from cli_sig and
 * cli_mach plus the ISO group and foundation.
 */
#ifndef VIBRA_SIGNAL_REPORT_CMD_H
#define VIBRA_SIGNAL_REPORT_CMD_H

/* 1 if path names a signal file rather than a model (not .yaml/.yml). */
int cli_is_signal_file(const char *path);

/* Build and write the report. group: "1", "2" or NULL (no ISO zone).
 * Returns the exit status after printing any error. */
int cli_report_signal(const char *path, const char *output, const char *title, const char *group,
                      const char *foundation);

#endif
