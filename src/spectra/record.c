/*
 * record.c: the ground-motion record type (vibra/spectra/record.h): freeing it,
 * acceleration units and format names.
 */
#include <stdlib.h>
#include <string.h>

#include "base/enum_internal.h"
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

/* Names first, then aliases (see enum_internal.h). */
static const vb_enum_entry unit_names[] = {
    {"g", VB_UNITS_G},          {"m/s2", VB_UNITS_M_S2},  {"gal", VB_UNITS_GAL},
    {"m/s^2", VB_UNITS_M_S2},   {"cm/s2", VB_UNITS_GAL},  {"cm/s^2", VB_UNITS_GAL},
};

const char *vb_units_name(vb_accel_units units)
{
    return vb_enum_name(unit_names, VB_ENUM_COUNT(unit_names), (int)units, "auto");
}

int vb_units_parse(const char *s, vb_accel_units *units, vb_error *err)
{
    int v;
    int st = vb_enum_parse(unit_names, VB_ENUM_COUNT(unit_names), s, "units", &v, err);
    if (st == VB_OK) *units = (vb_accel_units)v;
    return st;
}

static const vb_enum_entry format_names[] = {
    {"AT2", VB_RECORD_AT2}, {"ESM", VB_RECORD_ESM}, {"SMC", VB_RECORD_SMC}, {"text", VB_RECORD_TEXT}};

const char *vb_record_format_name(vb_record_format format)
{
    return vb_enum_name(format_names, VB_ENUM_COUNT(format_names), (int)format, "auto");
}
