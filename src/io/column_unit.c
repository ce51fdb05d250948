/*
 * column_unit.c: the unit a column name states in vibra's own style
 * (vibra/signal_io.h, vb_column_unit).
 *
 * vibra writes a physical quantity as NAME_UNIT with the unit spelled in
 * '_'-separated parts ("acc_m_s2", "vel_mm_s", "x_disp_m"), so a file it
 * writes, or one written the same way, needs no --unit / --units. The suffix
 * table is the whole vocabulary; longer suffixes come first so "n_m" (N*m)
 * wins over "m".
 */
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "vibra/io/signal_io.h"

static const struct {
    const char *suffix, *unit;
} suffixes[] = {
    {"rad_s2", "rad/s^2"},
    {"cm_s2", "cm/s^2"},
    {"mm_s2", "mm/s^2"},
    {"m_s2", "m/s^2"},
    {"rad_s", "rad/s"},
    {"cm_s", "cm/s"},
    {"mm_s", "mm/s"},
    {"in_s", "in/s"},
    {"m_s", "m/s"},
    {"n_m", "N*m"},
    {"gal", "gal"},
    {"rad", "rad"},
    {"mm", "mm"},
    {"cm", "cm"},
    {"um", "um"},
    {"pa", "Pa"},
    {"g", "g"},
    {"m", "m"},
    {"n", "N"},
};

int vb_column_unit(const char *name, char *unit, size_t n)
{
    if (n) unit[0] = '\0';
    size_t len = name ? strlen(name) : 0;
    for (size_t i = 0; i < sizeof suffixes / sizeof suffixes[0]; i++) {
        size_t m = strlen(suffixes[i].suffix);
        if (len < m + 2 || name[len - m - 1] != '_') continue;
        if (strcasecmp(name + len - m, suffixes[i].suffix) != 0) continue;
        if (n) snprintf(unit, n, "%s", suffixes[i].unit);
        return 1;
    }
    return 0;
}
