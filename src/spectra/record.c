/*
 * record.c: the ground-motion record type (vibra/spectra/record.h): freeing it,
 * acceleration units and format names.
 */
#include <stdlib.h>
#include <string.h>

#include "vibra/spectra/record.h"

void vb_record_free(vb_record *rec)
{
    if (!rec) return;
    free(rec->accel_m_s2);
    rec->accel_m_s2 = NULL;
    rec->n = 0;
}

double vb_units_to_m_s2(vb_accel_units units)
{
    switch (units) {
    case VB_UNITS_G:
        return VB_G_STANDARD;
    case VB_UNITS_M_S2:
        return 1.0;
    case VB_UNITS_GAL:
        return 0.01;
    default:
        return 0.0;
    }
}

const char *vb_units_name(vb_accel_units units)
{
    switch (units) {
    case VB_UNITS_G:
        return "g";
    case VB_UNITS_M_S2:
        return "m/s2";
    case VB_UNITS_GAL:
        return "gal";
    default:
        return "auto";
    }
}

int vb_units_parse(const char *s, vb_accel_units *units, vb_error *err)
{
    if (!strcmp(s, "g"))
        *units = VB_UNITS_G;
    else if (!strcmp(s, "m/s2") || !strcmp(s, "m/s^2"))
        *units = VB_UNITS_M_S2;
    else if (!strcmp(s, "gal") || !strcmp(s, "cm/s2") || !strcmp(s, "cm/s^2"))
        *units = VB_UNITS_GAL;
    else
        return vb_error_set(err, VB_EINVAL, "units must be g, m/s2 or gal, not '%s'", s);
    return VB_OK;
}

const char *vb_record_format_name(vb_record_format format)
{
    switch (format) {
    case VB_RECORD_AT2:
        return "AT2";
    case VB_RECORD_ESM:
        return "ESM";
    case VB_RECORD_SMC:
        return "SMC";
    case VB_RECORD_TEXT:
        return "text";
    default:
        return "auto";
    }
}
