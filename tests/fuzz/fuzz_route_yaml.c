/*
 * fuzz_route_yaml.c: the route reader (vibra/io/route.h) from memory. It must
 * refuse or accept without a crash, a leak or an undocumented status; a route
 * it accepts must keep the header's promises: names set and free of '/',
 * units normalised, sensitivity > 0, bearing orders finite and positive, a
 * point's bearing on its machine, 0 < alert < danger, baseline factors in
 * order, and every lookup finding what the arrays hold.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "vibra/io/route.h"

static void bug(const char *what)
{
    fprintf(stderr, "fuzz: route accepted with %s\n", what);
    abort();
}

static void check_limits(const vb_route_limit *l, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!l[i].quantity || !(l[i].alert > 0) || !(l[i].danger > l[i].alert) ||
            !isfinite(l[i].danger))
            bug("a bad limit");
}

static void check_point(const vb_route_machine *m, const vb_route_point *p)
{
    static const char *const units[] = {"m/s^2", "g", "m/s", "mm/s"};
    int ok = 0;
    for (size_t u = 0; u < 4; u++) ok |= p->units && strcmp(p->units, units[u]) == 0;
    if (!ok) bug("units not normalised");
    if (!p->name || !p->name[0] || strchr(p->name, '/')) bug("a bad point name");
    if (!p->location || !p->direction) bug("no location or direction");
    if (!(p->sensitivity > 0) || !isfinite(p->sensitivity)) bug("a bad sensitivity");
    if (p->bearing && !vb_route_find_bearing(m, p->bearing)) bug("a point's bearing missing");
    if (vb_route_find_point(m, p->name) != p) bug("a point name twice");
    check_limits(p->limits, p->n_limits);
}

static void check_machine(const vb_route *r, const vb_route_machine *m)
{
    if (!m->name || !m->name[0] || strchr(m->name, '/')) bug("a bad machine name");
    if (vb_route_find_machine(r, m->name) != m) bug("a machine name twice");
    if (!(m->rpm >= 0) || !isfinite(m->rpm) || (m->rpm > 0 && m->speed_channel))
        bug("a bad speed");
    if (m->iso_group < 0 || m->iso_group > 2) bug("a bad iso group");
    if (m->gear_teeth[0] < 0 || m->gear_teeth[1] < 0) bug("negative teeth");
    if (m->n_points == 0) bug("a machine without points");
    for (size_t b = 0; b < m->n_bearings; b++) {
        const vb_bearing_orders *o = &m->bearings[b].orders;
        if (!(o->bpfo > 0 && o->bpfi > 0 && o->bsf > 0 && o->ftf > 0) ||
            !isfinite(o->bpfo + o->bpfi + o->bsf + o->ftf))
            bug("bad bearing orders");
        if (vb_route_find_bearing(m, m->bearings[b].name) != &m->bearings[b])
            bug("a bearing name twice");
    }
    check_limits(m->limits, m->n_limits);
    for (size_t p = 0; p < m->n_points; p++) check_point(m, &m->points[p]);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    vb_route *r = NULL;
    vb_error err;
    int s = vb_route_parse((const char *)data, size, "fuzz.yaml", &r, &err);
    fuzz_check_status("vb_route_parse", s);
    if (s) {
        if (r) bug("a failure that returned a route");
        if (s != VB_EINVAL && s != VB_ENOMEM) bug("a status other than VB_EINVAL");
        return 0;
    }
    if (r->n_machines == 0) bug("no machines");
    if (!(r->baseline.count >= 1) || !(r->baseline.alert_factor > 1) ||
        !(r->baseline.danger_factor > r->baseline.alert_factor))
        bug("a bad baseline");
    for (size_t i = 0; i < r->n_machines; i++) check_machine(r, &r->machines[i]);
    vb_route_free(r);
    return 0;
}
