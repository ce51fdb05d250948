/*
 * vibra/io/route.h: a condition-monitoring route (docs/route.md): the machines
 * of a plant and their measurement points, so that a measurement is analysed
 * with the right parameters (speed, ISO group and foundation, bearing fault
 * orders, gear teeth, sensor units and sensitivity, alarm limits) without
 * typing them again.
 *
 * route.yaml:
 *
 *   baseline: {count: 5, alert: 2.5, danger: 5}      # optional, these defaults
 *   machines:
 *     - name: pump-3
 *       type: centrifugal pump                        # optional, free text
 *       rpm: 1480                                     # or speed_channel: tacho
 *       iso_group: 2                                  # 1 or 2; optional
 *       foundation: rigid                             # rigid | flexible (rigid)
 *       gear: {teeth: [23, 61]}                       # optional
 *       bearings:
 *         DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}
 *         NDE: {orders: {bpfo: 3.05, bpfi: 4.95, bsf: 1.99, ftf: 0.38}}
 *       limits: {velocity_rms: {alert: 4.5, danger: 7.1}}   # optional, per quantity
 *       points:
 *         - {name: DE-H, bearing: DE, direction: horizontal, units: m/s2,
 *            sensitivity: 1.0, location: drive end, channel: 1, limits: {...}}
 *
 * Units of a point: what the sensor measures, after the sensitivity: m/s2
 * (also m/s^2), g, m/s, mm/s. Sensitivity: volts per physical unit
 * (e.g. 0.0102 for 10.2 mV/(m/s^2)); a file in mV is taken to volts first, a
 * file without a unit is divided by it as it is, and a file in physical units
 * does not use it (vibra/store/measure.h); 1 by default. Limits: quantity names of vibra/store/measure.h,
 * alert < danger, in the quantity's unit; a point's limits override its
 * machine's for the same quantity.
 *
 * Names are unique (machines in the route, points and bearings in a machine)
 * and hold no '/' (they name folders in `vibra store import`). Errors name the
 * file, line and key. The caller frees a route with vb_route_free.
 */
#ifndef VIBRA_IO_ROUTE_H
#define VIBRA_IO_ROUTE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/signal/diagnose.h"
#include "vibra/signal/levels.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

typedef struct vb_route_limit {
    char *quantity; /* e.g. "velocity_rms", "envelope_bpfo" */
    double alert, danger;
} vb_route_limit;

typedef struct vb_route_bearing {
    char *name;
    int has_geometry;             /* 1: orders computed from geometry */
    vb_bearing_geometry geometry; /* when has_geometry */
    vb_bearing_orders orders;     /* always set */
} vb_route_bearing;

typedef struct vb_route_point {
    char *name;
    char *location;  /* "" when not given */
    char *direction; /* horizontal | vertical | axial | radial | other */
    char *bearing;   /* a bearing of the machine, or NULL */
    char *units;     /* normalised: "m/s^2", "g", "m/s" or "mm/s" */
    double sensitivity;
    char *channel; /* column name or 1-based number in the file; NULL: the first */
    vb_route_limit *limits;
    size_t n_limits;
    int line; /* line in the route file */
} vb_route_point;

typedef struct vb_route_machine {
    char *name;
    char *type;          /* "" when not given */
    double rpm;          /* running speed; 0 when not given (speed_channel or per measurement) */
    char *speed_channel; /* NULL when not given */
    int iso_group;       /* 1 or 2; 0: no ISO zone */
    vb_iso_foundation foundation;
    int gear_teeth[2]; /* 0, 0: no gear */
    vb_route_bearing *bearings;
    size_t n_bearings;
    vb_route_point *points;
    size_t n_points;
    vb_route_limit *limits;
    size_t n_limits;
    int line;
} vb_route_machine;

typedef struct vb_route_baseline {
    int count;           /* baseline = median of the first `count` measurements; 5 */
    double alert_factor; /* alert at factor x baseline; 2.5 */
    double danger_factor; /* danger at factor x baseline; 5 */
} vb_route_baseline;

typedef struct vb_route {
    char *file; /* as given to vb_route_read, or the name given to vb_route_parse */
    vb_route_baseline baseline;
    vb_route_machine *machines;
    size_t n_machines;
} vb_route;

/* Read and check a route file. VB_EINVAL (file, line, key) on any error, VB_EIO
 * when it cannot be read, VB_ENOMEM. */
int vb_route_read(const char *path, vb_route **out, vb_error *err);
/* The same from text in memory (len bytes, need not end in NUL); name labels errors. */
int vb_route_parse(const char *text, size_t len, const char *name, vb_route **out,
                   vb_error *err);
void vb_route_free(vb_route *route);

/* NULL when absent. */
const vb_route_machine *vb_route_find_machine(const vb_route *route, const char *name);
const vb_route_point *vb_route_find_point(const vb_route_machine *m, const char *name);
const vb_route_bearing *vb_route_find_bearing(const vb_route_machine *m, const char *name);
/* The limit for a quantity at a point: the point's, else the machine's; NULL if none. */
const vb_route_limit *vb_route_find_limit(const vb_route_machine *m, const vb_route_point *p,
                                          const char *quantity);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
