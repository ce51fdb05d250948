/*
 * route_quantity_internal.h: the names and units of the quantities a
 * measurement store keeps (vibra/store/measure.h, "Quantities"), in one list
 * for the route reader (limits are checked against it) and the measure
 * analysis (vb_quantity_unit, the order of the values). Library-internal.
 */
#ifndef VIBRA_ROUTE_QUANTITY_INTERNAL_H
#define VIBRA_ROUTE_QUANTITY_INTERNAL_H

#include <stddef.h>

typedef struct vb_quantity_def {
    const char *name, *unit;
} vb_quantity_def;

/* The list in the order of vibra/store/measure.h; *n its length. */
const vb_quantity_def *vb_route_quantities(size_t *n);
/* The unit of a quantity name, NULL when the name is not on the list. */
const char *vb_route_quantity_unit(const char *name);

#endif
