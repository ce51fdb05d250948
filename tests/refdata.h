/*
 * refdata.h: locating the shared real-record folder for tests.
 *
 * $VIBRA_REFDATA if set, else VIBRA_SOURCE_DIR/../shared/refdata. Tests call
 * refdata_file("opensees/elCentro.at2") and skip (cr_skip_test) on NULL.
 */
#ifndef VIBRA_TESTS_REFDATA_H
#define VIBRA_TESTS_REFDATA_H

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* Path of rel under the refdata folder (static buffer), NULL if it is absent. */
static inline const char *refdata_file(const char *rel)
{
    static char buf[4096];
    const char *dir = getenv("VIBRA_REFDATA");
    if (dir && *dir)
        snprintf(buf, sizeof buf, "%s/%s", dir, rel);
    else
        snprintf(buf, sizeof buf, "%s/../shared/refdata/%s", VIBRA_SOURCE_DIR, rel);
    return access(buf, R_OK) == 0 ? buf : NULL;
}

#define REFDATA_OR_SKIP(var, rel)                                                                  \
    const char *var = refdata_file(rel);                                                           \
    if (!var) cr_skip_test("refdata '%s' absent (set VIBRA_REFDATA)", rel)

#endif
