/*
 * route_quantity.c: the list of stored quantities and their units
 * (io/route_quantity_internal.h). It lives below the store so that the route
 * reader can check limit names against the same list the analysis fills.
 */
#include "io/route_quantity_internal.h"

#include <string.h>

static const vb_quantity_def quantities[] = {
    {"velocity_rms", "mm/s"},
    {"accel_rms", "m/s^2"},
    {"accel_peak", "m/s^2"},
    {"crest", "1"},
    {"kurtosis", "1"},
    {"order_1x", "mm/s"},
    {"order_2x", "mm/s"},
    {"order_3x", "mm/s"},
    {"gmf", "m/s^2"},
    {"envelope_bpfo", "m/s^2"},
    {"envelope_bpfi", "m/s^2"},
    {"envelope_bsf", "m/s^2"},
    {"envelope_ftf", "m/s^2"},
    {"accel_band_10_1000", "m/s^2"},
    {"accel_band_1000_5000", "m/s^2"},
    {"accel_band_5000_20000", "m/s^2"},
};

const vb_quantity_def *vb_route_quantities(size_t *n)
{
    *n = sizeof quantities / sizeof quantities[0];
    return quantities;
}

const char *vb_route_quantity_unit(const char *name)
{
    for (size_t i = 0; name && i < sizeof quantities / sizeof quantities[0]; i++)
        if (strcmp(quantities[i].name, name) == 0) return quantities[i].unit;
    return NULL;
}
