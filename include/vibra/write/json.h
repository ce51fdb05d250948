/*
 * vibra/write/json.h: a small streaming JSON writer for result output.
 *
 * Numbers are written with the fewest significant digits that read back to
 * the same double (vibra/base/numconv.h; never more than %.17g's 17), so
 * every double round-trips. A non-finite number is never printed as a number: vb_json_number
 * writes null and records it (vb_json_status then says VB_ERANGE), since a
 * result that overflowed must not pass for one; vb_json_optional is for values
 * that are NaN on purpose ("none", written as null). Keys and strings are
 * escaped. The writer writes to a stream the caller opened and
 * owns; it keeps no other state than nesting, in the caller's vb_json.
 */
#ifndef VIBRA_JSON_H
#define VIBRA_JSON_H

#include <stdio.h>

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_JSON_MAX_DEPTH 32

typedef struct vb_json {
    FILE *out;
    int depth;
    int count[VB_JSON_MAX_DEPTH]; /* items written at each level */
    int nonfinite;                /* non-finite values given to vb_json_number */
} vb_json;

void vb_json_init(vb_json *j, FILE *out);
/* key is the member name inside an object, NULL inside an array or at the top. */
void vb_json_object_begin(vb_json *j, const char *key);
void vb_json_object_end(vb_json *j);
void vb_json_array_begin(vb_json *j, const char *key);
void vb_json_array_end(vb_json *j);
/* A finite value; a non-finite one is written as null and counted in j->nonfinite. */
void vb_json_number(vb_json *j, const char *key, double value);
/* A value that may be absent: NaN is written as null (not counted); ±Inf is counted. */
void vb_json_optional(vb_json *j, const char *key, double value);
void vb_json_integer(vb_json *j, const char *key, long long value);
void vb_json_string(vb_json *j, const char *key, const char *value); /* NULL writes null */
void vb_json_bool(vb_json *j, const char *key, int value);
void vb_json_null(vb_json *j, const char *key);
/* Ends the document with a newline. */
void vb_json_finish(vb_json *j);
/* VB_EIO if the stream has an error, else VB_ERANGE if a value was not finite, else VB_OK. */
int vb_json_status(const vb_json *j);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
