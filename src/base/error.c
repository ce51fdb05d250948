/*
 * error.c: the status list's messages and the vb_error record.
 *
 * Messages are stored in the caller's vb_error, never in globals, so the
 * library is re-entrant and thread-safe (SQLite keeps its message on the
 * handle for the same reason).
 */
#include "vibra/base/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void vb_error_clear(vb_error *err)
{
    if (!err) return;
    memset(err, 0, sizeof *err);
    err->offset_bytes = -1;
}

int vb_error_vset(vb_error *err, int status, const char *fmt, va_list ap)
{
    if (!err) return status;
    err->status = status;
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    return status;
}

int vb_error_set(vb_error *err, int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vb_error_vset(err, status, fmt, ap);
    va_end(ap);
    return status;
}

static void copy_str(char *dst, size_t n, const char *src)
{
    if (!src) return;
    snprintf(dst, n, "%s", src);
}

void vb_error_locate(vb_error *err, const char *file, long line, long column, const char *key)
{
    if (!err) return;
    copy_str(err->file, sizeof err->file, file);
    copy_str(err->key, sizeof err->key, key);
    if (line > 0) err->line = line;
    if (column > 0) err->column = column;
}

const char *vb_strerror(int status)
{
    switch (status) {
#define VB_STATUS_TEXT(name, value, exit_code, message)                                            \
    case name:                                                                                     \
        return message;
        VB_STATUS_LIST(VB_STATUS_TEXT)
#undef VB_STATUS_TEXT
    }
    return "unknown status";
}

int vb_status_exit_code(int status)
{
    switch (status) {
#define VB_STATUS_EXIT(name, value, exit_code, message)                                            \
    case name:                                                                                     \
        return exit_code;
        VB_STATUS_LIST(VB_STATUS_EXIT)
#undef VB_STATUS_EXIT
    }
    return 1;
}

char *vb_error_format(const vb_error *err, char *buf, size_t n)
{
    if (!buf || n == 0) return buf;
    buf[0] = '\0';
    if (!err) return buf;
    char where[VB_ERROR_FILE_MAX + 64] = "";
    if (err->file[0] && err->line > 0)
        snprintf(where, sizeof where, "'%s' line %ld: ", err->file, err->line);
    else if (err->file[0] && err->offset_bytes >= 0)
        snprintf(where, sizeof where, "'%s' byte %lld: ", err->file, err->offset_bytes);
    else if (err->file[0])
        snprintf(where, sizeof where, "'%s': ", err->file);
    else if (err->line > 0)
        snprintf(where, sizeof where, "line %ld: ", err->line);
    const char *msg = err->message[0] ? err->message : vb_strerror(err->status);
    if (err->key[0])
        snprintf(buf, n, "%s%s: %s", where, err->key, msg);
    else
        snprintf(buf, n, "%s%s", where, msg);
    return buf;
}
