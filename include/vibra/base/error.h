/*
 * vibra/base/error.h: status codes and the error record every fallible call fills.
 *
 * Every fallible libvibra function returns an int status: VB_OK (0) on success,
 * a negative VB_E* code on failure. When the caller passes a vb_error, the
 * function also writes a one-line message there and, where it knows them, the
 * file, line, column and key at fault. The library never prints, exits or
 * aborts. A NULL vb_error is allowed: the status alone is returned.
 *
 * The codes tell a bad argument or bad input apart from a numerical failure,
 * as LAPACK's INFO does; the CLI maps them to exit statuses (vb_status_exit_code).
 */
#ifndef VIBRA_ERROR_H
#define VIBRA_ERROR_H

#include <stdarg.h>
#include <stddef.h>

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* X(name, value, exit status for the CLI, message). One list, so codes, messages
 * and exit statuses cannot drift apart. */
#define VB_STATUS_LIST(X)                                                                          \
    X(VB_OK, 0, 0, "success")                                                                      \
    X(VB_EINVAL, -1, 2, "invalid argument")                                                        \
    X(VB_ENOMEM, -2, 1, "out of memory")                                                           \
    X(VB_EIO, -3, 3, "input/output failure")                                                       \
    X(VB_EPARSE, -4, 2, "syntax error in input")                                                   \
    X(VB_EMODEL, -5, 2, "invalid model")                                                           \
    X(VB_ENOTPOSDEF, -6, 1, "matrix is not positive definite")                                     \
    X(VB_ESINGULAR, -7, 1, "matrix is singular")                                                   \
    X(VB_ENOCONV, -8, 1, "iteration did not converge")                                             \
    X(VB_EMAXSTEPS, -9, 1, "maximum number of steps reached")                                      \
    X(VB_ELAPACK, -10, 1, "LAPACK reported a failure")                                             \
    X(VB_EUNSUPPORTED, -11, 2, "unsupported feature or format")                                    \
    X(VB_ERANGE, -12, 2, "value out of range")

enum vb_status {
#define VB_STATUS_ENUM(name, value, exit_code, message) name = value,
    VB_STATUS_LIST(VB_STATUS_ENUM)
#undef VB_STATUS_ENUM
};

#define VB_ERROR_MESSAGE_MAX 512
#define VB_ERROR_FILE_MAX    512
#define VB_ERROR_KEY_MAX     128

/* The error record. line and column are 1-based; 0 means unknown.
 * offset_bytes is a byte offset into a binary file; -1 means unknown. */
typedef struct vb_error {
    int status;
    char message[VB_ERROR_MESSAGE_MAX]; /* what went wrong, without the location */
    char file[VB_ERROR_FILE_MAX];       /* file at fault, "" if none */
    char key[VB_ERROR_KEY_MAX];         /* key or field at fault, "" if none */
    long line;
    long column;
    long long offset_bytes;
} vb_error;

/* Reset err to "no error" (status VB_OK, empty strings). err may be NULL. */
void vb_error_clear(vb_error *err);

/* Record status and a printf-style message in err (err may be NULL); keeps any
 * location already set. Returns status, so callers can `return vb_error_set(...)`. */
int vb_error_set(vb_error *err, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* vb_error_set with a va_list, for callers that wrap it in their own
 * printf-style reporting function. */
int vb_error_vset(vb_error *err, int status, const char *fmt, va_list ap);

/* Record where the error is: file (may be NULL), 1-based line and column (0 if
 * unknown), and the key at fault (may be NULL). Leaves status and message. */
void vb_error_locate(vb_error *err, const char *file, long line, long column, const char *key);

/* Static text for a status code ("unknown status" for codes not in the list). */
const char *vb_strerror(int status);

/* Exit status the CLI uses for a status: 0 ok, 1 numerical failure,
 * 2 usage or bad input, 3 I/O failure. */
int vb_status_exit_code(int status);

/* Format err as one line, "'file' line L: key 'k': message", into buf of size n.
 * Parts that are unknown are left out. Returns buf. */
char *vb_error_format(const vb_error *err, char *buf, size_t n);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
