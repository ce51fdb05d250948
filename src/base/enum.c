/*
 * enum.c: table-driven enum names and parsing (enum_internal.h).
 */
#include "base/enum_internal.h"

#include <stdio.h>
#include <string.h>

const char *vb_enum_name(const vb_enum_entry *table, size_t n, int value, const char *fallback)
{
    for (size_t i = 0; i < n; i++)
        if (table[i].value == value) return table[i].name;
    return fallback;
}

/* 1 if entry i repeats the value of an earlier entry (an alias). */
static int is_alias(const vb_enum_entry *table, size_t i)
{
    for (size_t k = 0; k < i; k++)
        if (table[k].value == table[i].value) return 1;
    return 0;
}

int vb_enum_parse(const vb_enum_entry *table, size_t n, const char *name, const char *what,
                  int *value, vb_error *err)
{
    for (size_t i = 0; i < n; i++)
        if (name && strcmp(name, table[i].name) == 0) {
            *value = table[i].value;
            return VB_OK;
        }
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        m += !is_alias(table, i);
    char list[VB_ERROR_MESSAGE_MAX] = "";
    size_t len = 0, k = 0;
    for (size_t i = 0; i < n && len < sizeof list; i++) {
        if (is_alias(table, i)) continue;
        const char *sep = k == 0 ? "" : k + 1 == m ? " or " : ", ";
        int w = snprintf(list + len, sizeof list - len, "%s%s", sep, table[i].name);
        if (w < 0) break;
        len += (size_t)w;
        k++;
    }
    return vb_error_set(err, VB_EINVAL, "%s must be %s, not '%s'", what, list, name ? name : "");
}
