/*
 * enum_internal.h: enum values to names and back through one {name, value}
 * table per enum, for every vb_*_name / vb_*_parse pair of the library
 * (library-internal, not installed; see util_internal.h).
 *
 * A table lists each value once under its name; later entries with a value
 * already listed are aliases: vb_enum_parse accepts them, vb_enum_name and the
 * error message never show them.
 */
#ifndef VIBRA_ENUM_INTERNAL_H
#define VIBRA_ENUM_INTERNAL_H

#include <stddef.h>

#include "vibra/base/error.h"

typedef struct vb_enum_entry {
    const char *name;
    int value;
} vb_enum_entry;

#define VB_ENUM_COUNT(table) (sizeof(table) / sizeof((table)[0]))

/* The name of value in table (n entries), fallback if it has none. */
const char *vb_enum_name(const vb_enum_entry *table, size_t n, int value, const char *fallback);

/* The value named name (exact, case-sensitive match) into *value. VB_EINVAL
 * otherwise, with the message "<what> must be a, b or c, not '<name>'". */
int vb_enum_parse(const vb_enum_entry *table, size_t n, const char *name, const char *what,
                  int *value, vb_error *err);

#endif
