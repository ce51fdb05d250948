/*
 * test_enum.c: the table-driven enum names and parsing (base/enum.c) and the
 * public name/parse pairs built on it: every name parses back to its value,
 * aliases parse but are never printed, and a bad name is VB_EINVAL with a
 * message listing the choices.
 */
#include <string.h>

#include "check.h"
#include "base/enum_internal.h"
#include "vibra/vibra.h"

static const vb_enum_entry colours[] = {{"red", 3}, {"green", 7}, {"blue", 11}, {"rouge", 3}};

Test(enum, name_and_parse_round_trip)
{
    for (size_t i = 0; i < VB_ENUM_COUNT(colours); i++) {
        int v = -1;
        cr_assert_eq(vb_enum_parse(colours, VB_ENUM_COUNT(colours), colours[i].name, "colour", &v,
                                   NULL),
                     VB_OK);
        cr_assert_eq(v, colours[i].value);
    }
    cr_assert_str_eq(vb_enum_name(colours, VB_ENUM_COUNT(colours), 3, "?"), "red");
    cr_assert_str_eq(vb_enum_name(colours, VB_ENUM_COUNT(colours), 5, "?"), "?");
}

Test(enum, bad_name_lists_choices_without_aliases)
{
    vb_error err;
    vb_error_clear(&err);
    int v = 42;
    cr_assert_eq(vb_enum_parse(colours, VB_ENUM_COUNT(colours), "Red", "colour", &v, &err),
                 VB_EINVAL);
    cr_assert_eq(v, 42);
    cr_assert_str_eq(err.message, "colour must be red, green or blue, not 'Red'");
}

Test(enum, public_pairs_round_trip)
{
    for (int i = VB_RSA_SRSS; i <= VB_RSA_ABS; i++) {
        vb_rsa_combine c;
        cr_assert_eq(vb_rsa_combine_parse(vb_rsa_combine_name((vb_rsa_combine)i), &c, NULL), 0);
        cr_assert_eq((int)c, i);
    }
    for (int i = VB_SRS_MAXIMAX; i <= VB_SRS_NEGATIVE; i++) {
        vb_srs_peak p;
        cr_assert_eq(vb_srs_peak_parse(vb_srs_peak_name((vb_srs_peak)i), &p, NULL), 0);
        cr_assert_eq((int)p, i);
    }
    for (int i = VB_FRF_RECEPTANCE; i <= VB_FRF_FORCE_TRANSMISSIBILITY; i++) {
        vb_frf_quantity q;
        cr_assert_eq(vb_frf_quantity_parse(vb_frf_quantity_name((vb_frf_quantity)i), &q, NULL), 0);
        cr_assert_eq((int)q, i);
    }
    for (int i = VB_SCALE_PEAK; i <= VB_SCALE_ASD; i++) {
        vb_scaling s;
        cr_assert_eq(vb_scaling_parse(vb_scaling_name((vb_scaling)i), &s, NULL), 0);
        cr_assert_eq((int)s, i);
        cr_assert_eq((int)vb_scaling_describe((vb_scaling)i)->scaling, i);
    }
    vb_accel_units u;
    cr_assert_eq(vb_units_parse("cm/s^2", &u, NULL), 0);
    cr_assert_eq(u, VB_UNITS_GAL);
    cr_assert_str_eq(vb_units_name(u), "gal");
    cr_assert_str_eq(vb_units_name(VB_UNITS_AUTO), "auto");
    cr_assert_null(vb_scaling_describe((vb_scaling)99));
}

Test(enum, units_message_names_the_choices)
{
    vb_error err;
    vb_error_clear(&err);
    vb_accel_units u;
    cr_assert_eq(vb_units_parse("furlongs", &u, &err), VB_EINVAL);
    cr_assert_str_eq(err.message, "units must be g, m/s2 or gal, not 'furlongs'");
}
