/*
 * test_route.c: the route reader (vibra/io/route.h): every key read back,
 * bearing orders from geometry agreeing with vb_bearing_orders_from_geometry
 * and with the closed form of Harris (ch. 7), units normalised, the lookups,
 * one case per error with its line and key, size limits, and every
 * allocation made to fail in turn.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "vibra/base/alloc.h"
#include "vibra/vibra.h"

static vb_route *parse(const char *text, vb_error *err)
{
    vb_route *r = NULL;
    vb_error_clear(err);
    int s = vb_route_parse(text, strlen(text), "route.yaml", &r, err);
    cr_assert((s == VB_OK) == (r != NULL));
    return r;
}

static const char *full =
    "# a plant\n"
    "baseline: {count: 7, alert: 2.25, danger: 4.75}\n"
    "machines:\n"
    "  - name: pump-3\n" /* line 4 */
    "    type: centrifugal pump\n"
    "    rpm: 1480\n"
    "    iso_group: 2\n"
    "    foundation: rigid\n"
    "    bearings:\n"
    "      DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}\n"
    "      NDE: {orders: {bpfo: 3.05, bpfi: 4.95, bsf: 1.99, ftf: 0.38}}\n"
    "    limits: {velocity_rms: {alert: 4.5, danger: 7.1}, envelope_bpfo: {alert: 0.5, "
    "danger: 1.5}}\n"
    "    points:\n"
    "      - {name: DE-H, bearing: DE, direction: horizontal, units: m/s2, sensitivity: 1.0}\n"
    "      - name: DE-V\n" /* line 15 */
    "        bearing: DE\n"
    "        direction: vertical\n"
    "        units: g\n"
    "        sensitivity: 0.0102\n"
    "        location: drive end\n"
    "        channel: 2\n"
    "        limits: {velocity_rms: {alert: 3.5, danger: 6.25}}\n"
    "      - {name: NDE-A, bearing: NDE, direction: axial, units: m/s^2}\n"
    "  - name: gearbox-1\n" /* line 24 */
    "    speed_channel: tacho\n"
    "    iso_group: 1\n"
    "    foundation: flexible\n"
    "    gear: {teeth: [23, 61]}\n"
    "    points:\n"
    "      - {name: IN-R, direction: radial, units: mm/s, sensitivity: 3.75}\n"
    "  - name: fan-2\n"
    "    points:\n"
    "      - {name: P1, units: m/s}\n";

Test(route, every_key)
{
    vb_error err;
    vb_route *r = parse(full, &err);
    cr_assert_not_null(r, "%s (line %ld, key %s)", err.message, err.line, err.key);
    cr_assert_str_eq(r->file, "route.yaml");
    cr_assert_eq(r->baseline.count, 7);
    check_close(r->baseline.alert_factor, 2.25, 0, 0);
    check_close(r->baseline.danger_factor, 4.75, 0, 0);
    cr_assert_eq(r->n_machines, 3);

    const vb_route_machine *m = &r->machines[0];
    cr_assert_str_eq(m->name, "pump-3");
    cr_assert_str_eq(m->type, "centrifugal pump");
    check_close(m->rpm, 1480, 0, 0);
    cr_assert_null(m->speed_channel);
    cr_assert_eq(m->iso_group, 2);
    cr_assert_eq(m->foundation, VB_ISO_RIGID);
    cr_assert_eq(m->gear_teeth[0], 0);
    cr_assert_eq(m->line, 4);
    cr_assert_eq(m->n_bearings, 2);
    cr_assert_str_eq(m->bearings[0].name, "DE");
    cr_assert_eq(m->bearings[0].has_geometry, 1);
    cr_assert_eq(m->bearings[0].geometry.n_elements, 9);
    check_close(m->bearings[0].geometry.element_diameter, 7.94, 0, 0);
    check_close(m->bearings[0].geometry.pitch_diameter, 39.04, 0, 0);
    check_close(m->bearings[0].geometry.contact_angle_deg, 0, 0, 0);
    cr_assert_str_eq(m->bearings[1].name, "NDE");
    cr_assert_eq(m->bearings[1].has_geometry, 0);
    check_close(m->bearings[1].orders.bpfo, 3.05, 0, 0);
    check_close(m->bearings[1].orders.bpfi, 4.95, 0, 0);
    check_close(m->bearings[1].orders.bsf, 1.99, 0, 0);
    check_close(m->bearings[1].orders.ftf, 0.38, 0, 0);
    cr_assert_eq(m->n_limits, 2);
    cr_assert_str_eq(m->limits[1].quantity, "envelope_bpfo");
    check_close(m->limits[1].alert, 0.5, 0, 0);
    check_close(m->limits[1].danger, 1.5, 0, 0);

    cr_assert_eq(m->n_points, 3);
    const vb_route_point *p = &m->points[0];
    cr_assert_str_eq(p->name, "DE-H");
    cr_assert_str_eq(p->bearing, "DE");
    cr_assert_str_eq(p->direction, "horizontal");
    cr_assert_str_eq(p->units, "m/s^2");
    check_close(p->sensitivity, 1, 0, 0);
    cr_assert_str_eq(p->location, "");
    cr_assert_null(p->channel);
    cr_assert_eq(p->n_limits, 0);
    p = &m->points[1];
    cr_assert_eq(p->line, 15);
    cr_assert_str_eq(p->units, "g");
    check_close(p->sensitivity, 0.0102, 0, 0);
    cr_assert_str_eq(p->location, "drive end");
    cr_assert_str_eq(p->channel, "2");
    cr_assert_eq(p->n_limits, 1);
    check_close(p->limits[0].danger, 6.25, 0, 0);
    cr_assert_str_eq(m->points[2].units, "m/s^2");
    cr_assert_str_eq(m->points[2].direction, "axial");

    m = &r->machines[1];
    cr_assert_eq(m->line, 24);
    cr_assert_str_eq(m->speed_channel, "tacho");
    check_close(m->rpm, 0, 0, 0);
    cr_assert_eq(m->iso_group, 1);
    cr_assert_eq(m->foundation, VB_ISO_FLEXIBLE);
    cr_assert_eq(m->gear_teeth[0], 23);
    cr_assert_eq(m->gear_teeth[1], 61);
    cr_assert_str_eq(m->points[0].units, "mm/s");
    cr_assert_str_eq(m->points[0].direction, "radial");
    check_close(m->points[0].sensitivity, 3.75, 0, 0);

    m = &r->machines[2];
    cr_assert_eq(m->iso_group, 0);
    cr_assert_eq(m->n_bearings, 0);
    cr_assert_str_eq(m->type, "");
    cr_assert_str_eq(m->points[0].direction, "other");
    cr_assert_str_eq(m->points[0].units, "m/s");
    check_close(m->points[0].sensitivity, 1, 0, 0);
    cr_assert_null(m->points[0].bearing);
    vb_route_free(r);
}

/* Orders from geometry: the reader's agree bit for bit with the library
 * call and, independently, with the closed form (Harris, Rolling Bearing
 * Analysis, ch. 7) evaluated here. */
Test(route, geometry_orders)
{
    vb_error err;
    vb_route *r = parse("machines:\n"
                        "  - name: m\n"
                        "    bearings:\n"
                        "      B: {geometry: {n: 11, d: 7.938, D: 38.5, angle: 15.5}}\n"
                        "    points: [{name: p, bearing: B, units: g}]\n",
                        &err);
    cr_assert_not_null(r, "%s", err.message);
    const vb_route_bearing *b = vb_route_find_bearing(&r->machines[0], "B");
    cr_assert_not_null(b);
    vb_bearing_orders want;
    cr_assert_eq(vb_bearing_orders_from_geometry(&b->geometry, &want, &err), VB_OK);
    cr_assert_eq(b->orders.bpfo, want.bpfo);
    cr_assert_eq(b->orders.bpfi, want.bpfi);
    cr_assert_eq(b->orders.bsf, want.bsf);
    cr_assert_eq(b->orders.ftf, want.ftf);
    double rr = 7.938 / 38.5 * cos(15.5 * 3.14159265358979323846 / 180);
    check_close(b->orders.ftf, (1 - rr) / 2, 1e-14, 0);
    check_close(b->orders.bpfo, 11 * (1 - rr) / 2, 1e-14, 0);
    check_close(b->orders.bpfi, 11 * (1 + rr) / 2, 1e-14, 0);
    check_close(b->orders.bsf, 38.5 / (2 * 7.938) * (1 - rr * rr), 1e-14, 0);
    vb_route_free(r);
}

Test(route, defaults_and_lookups)
{
    vb_error err;
    vb_route *r = parse(full, &err);
    cr_assert_not_null(r);
    const vb_route_machine *m = vb_route_find_machine(r, "pump-3");
    cr_assert_eq(m, &r->machines[0]);
    cr_assert_null(vb_route_find_machine(r, "pump-4"));
    cr_assert_null(vb_route_find_machine(r, NULL));
    const vb_route_point *p = vb_route_find_point(m, "DE-V");
    cr_assert_eq(p, &m->points[1]);
    cr_assert_null(vb_route_find_point(m, "DE-X"));
    cr_assert_null(vb_route_find_bearing(m, "XX"));
    /* the point's limit overrides the machine's; else the machine's; else none */
    check_close(vb_route_find_limit(m, p, "velocity_rms")->danger, 6.25, 0, 0);
    check_close(vb_route_find_limit(m, &m->points[0], "velocity_rms")->danger, 7.1, 0, 0);
    check_close(vb_route_find_limit(m, p, "envelope_bpfo")->alert, 0.5, 0, 0);
    check_close(vb_route_find_limit(m, NULL, "velocity_rms")->alert, 4.5, 0, 0);
    cr_assert_null(vb_route_find_limit(m, p, "kurtosis"));
    vb_route_free(r);

    r = parse("machines: [{name: a, points: [{name: b, units: m/s2}]}]\n", &err);
    cr_assert_not_null(r, "%s", err.message);
    cr_assert_eq(r->baseline.count, 5);
    check_close(r->baseline.alert_factor, 2.5, 0, 0);
    check_close(r->baseline.danger_factor, 5, 0, 0);
    cr_assert_eq(r->machines[0].foundation, VB_ISO_RIGID);
    vb_route_free(r);
    vb_route_free(NULL);
}

/* One case per error: the text, the line, the key and a word of the message. */
static const struct {
    const char *text;
    long line;
    const char *key, *word;
} bad[] = {
    {"", 1, "", "empty"},
    {"machines: [\n", 2, "", "syntax"},
    {"machine: []\n", 1, "machine", "did you mean 'machines'"},
    {"baseline: {count: 5}\n", 1, "machines", "missing"},
    {"machines: []\n", 1, "machines", "at least one"},
    {"machines: {a: 1}\n", 1, "machines", ""},
    {"machines:\n  - {rpm: 1480, points: [{name: p, units: g}]}\n", 2, "machines[1].name",
     "missing"},
    {"machines:\n  - {name: '', points: [{name: p, units: g}]}\n", 2, "machines[1].name", "empty"},
    {"machines:\n  - {name: a/b, points: [{name: p, units: g}]}\n", 2, "machines[1].name", "'/'"},
    {"machines:\n  - {name: '..', points: [{name: p, units: g}]}\n", 2, "machines[1].name",
     "not a name"},
    {"machines:\n  - {name: \"a\\tb\", points: [{name: p, units: g}]}\n", 2, "machines[1].name",
     "control"},
    {"machines:\n  - {name: a, points: [{name: p, units: g}]}\n"
     "  - {name: a, points: [{name: p, units: g}]}\n",
     3, "machines[2]", "already"},
    {"machines:\n  - {name: a, rpms: 3, points: [{name: p, units: g}]}\n", 2, "machines[1].rpms",
     "did you mean 'rpm'"},
    {"machines:\n  - {name: a, rpm: -3, points: [{name: p, units: g}]}\n", 2, "machines[1].rpm",
     "must lie"},
    {"machines:\n  - {name: a, rpm: 0, points: [{name: p, units: g}]}\n", 2, "machines[1].rpm",
     "must lie"},
    {"machines:\n  - {name: a, rpm: .nan, points: [{name: p, units: g}]}\n", 2, "machines[1].rpm",
     ""},
    {"machines:\n  - {name: a, rpm: 1e3x, points: [{name: p, units: g}]}\n", 2, "machines[1].rpm",
     ""},
    {"machines:\n  - {name: a, rpm: 3, speed_channel: t, points: [{name: p, units: g}]}\n", 2,
     "machines[1].speed_channel", "not both"},
    {"machines:\n  - {name: a, iso_group: 3, points: [{name: p, units: g}]}\n", 2,
     "machines[1].iso_group", "1 to 2"},
    {"machines:\n  - {name: a, iso_group: 1.5, points: [{name: p, units: g}]}\n", 2,
     "machines[1].iso_group", "whole"},
    {"machines:\n  - {name: a, foundation: soft, points: [{name: p, units: g}]}\n", 2,
     "machines[1].foundation", "rigid"},
    {"machines:\n  - {name: a, gear: {teeth: [23]}, points: [{name: p, units: g}]}\n", 2,
     "machines[1].gear.teeth", "two"},
    {"machines:\n  - {name: a, gear: {teeth: [23, 0]}, points: [{name: p, units: g}]}\n", 2,
     "machines[1].gear.teeth", "whole"},
    {"machines:\n  - {name: a, gear: {z: [23, 4]}, points: [{name: p, units: g}]}\n", 2,
     "machines[1].gear.z", "unknown"},
    {"machines:\n  - {name: a, gear: {}, points: [{name: p, units: g}]}\n", 2,
     "machines[1].gear.teeth", "missing"},
    {"machines:\n  - name: a\n    bearings:\n      B: {}\n    points: [{name: p, units: g}]\n", 4,
     "machines[1].bearings.B", "missing"},
    {"machines:\n  - name: a\n    bearings:\n      B: {geometry: {n: 9, d: 1, D: 5}, "
     "orders: {bpfo: 1, bpfi: 2, bsf: 1, ftf: 0.4}}\n    points: [{name: p, units: g}]\n",
     4, "machines[1].bearings.B", "not both"},
    {"machines:\n  - name: a\n    bearings:\n      B: {geometry: {n: 2, d: 1, D: 5}}\n"
     "    points: [{name: p, units: g}]\n",
     4, "machines[1].bearings.B.geometry.n", "3 to"},
    {"machines:\n  - name: a\n    bearings:\n      B: {geometry: {n: 9, d: 6, D: 5}}\n"
     "    points: [{name: p, units: g}]\n",
     4, "machines[1].bearings.B.geometry", ""},
    {"machines:\n  - name: a\n    bearings:\n      B: {geometry: {n: 9, d: 1, D: 5, angle: 90}}\n"
     "    points: [{name: p, units: g}]\n",
     4, "machines[1].bearings.B.geometry.angle", "must lie"},
    {"machines:\n  - name: a\n    bearings:\n      B: {geometry: {n: 9, d: 1}}\n"
     "    points: [{name: p, units: g}]\n",
     4, "machines[1].bearings.B.geometry.D", "missing"},
    {"machines:\n  - name: a\n    bearings:\n      B: {orders: {bpfo: 1, bpfi: 2, bsf: 1}}\n"
     "    points: [{name: p, units: g}]\n",
     4, "machines[1].bearings.B.orders.ftf", "missing"},
    {"machines:\n  - name: a\n    bearings:\n      B: {orders: {bpfo: 1, bpfi: 2, bsf: 1, "
     "ftf: 0, bpf: 3}}\n    points: [{name: p, units: g}]\n",
     4, "machines[1].bearings.B.orders.bpf", "did you mean"},
    {"machines:\n  - name: a\n    bearings:\n      B: {orders: {bpfo: 1, bpfi: 2, bsf: 1, "
     "ftf: 0}}\n    points: [{name: p, units: g}]\n",
     4, "machines[1].bearings.B.orders.ftf", "must lie"},
    {"machines:\n  - name: a\n    limits: {velocity: {alert: 1, danger: 2}}\n"
     "    points: [{name: p, units: g}]\n",
     3, "machines[1].limits.velocity", "unknown quantity"},
    {"machines:\n  - name: a\n    limits: {velocity_rms: {alert: 3, danger: 2}}\n"
     "    points: [{name: p, units: g}]\n",
     3, "machines[1].limits.velocity_rms.danger", "exceed"},
    {"machines:\n  - name: a\n    limits: {velocity_rms: {alert: 0, danger: 2}}\n"
     "    points: [{name: p, units: g}]\n",
     3, "machines[1].limits.velocity_rms.alert", "must lie"},
    {"machines:\n  - name: a\n    limits: {velocity_rms: {alert: 1}}\n"
     "    points: [{name: p, units: g}]\n",
     3, "machines[1].limits.velocity_rms.danger", "missing"},
    {"machines:\n  - name: a\n    limits: {velocity_rms: {alert: 1, danger: 2, warn: 1}}\n"
     "    points: [{name: p, units: g}]\n",
     3, "machines[1].limits.velocity_rms.warn", "unknown"},
    {"machines:\n  - {name: a}\n", 2, "machines[1].points", "missing"},
    {"machines:\n  - {name: a, points: []}\n", 2, "machines[1].points", "at least one"},
    {"machines:\n  - name: a\n    points:\n      - {units: g}\n", 4, "machines[1].points[1].name",
     "missing"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: g}\n      - {name: p, units: "
     "g}\n",
     5, "machines[1].points[2]", "already"},
    {"machines:\n  - name: a\n    points:\n      - {name: p}\n", 4, "machines[1].points[1].units",
     "missing"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: Pa}\n", 4,
     "machines[1].points[1].units", "'Pa'"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: in/s}\n", 4,
     "machines[1].points[1].units", "mm/s"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: g, sensitivity: 0}\n", 4,
     "machines[1].points[1].sensitivity", "must lie"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: g, sensitivity: -1}\n", 4,
     "machines[1].points[1].sensitivity", "must lie"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: g, sensitivity: inf}\n", 4,
     "machines[1].points[1].sensitivity", ""},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: g, direction: up}\n", 4,
     "machines[1].points[1].direction", "horizontal"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: g, bearing: DE}\n", 4,
     "machines[1].points[1].bearing", "no bearing 'DE'"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: g, sensitivty: 1}\n", 4,
     "machines[1].points[1].sensitivty", "did you mean 'sensitivity'"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: g,\n         limits: "
     "{crest: {alert: 5, danger: 4}}}\n",
     5, "machines[1].points[1].limits.crest.danger", "exceed"},
    {"machines:\n  - name: a\n    points:\n      - {name: p, units: [g]}\n", 4,
     "machines[1].points[1].units", "single"},
    {"baseline: {count: 0}\nmachines: [{name: a, points: [{name: p, units: g}]}]\n", 1,
     "baseline.count", "whole"},
    {"baseline: {count: 2.5}\nmachines: [{name: a, points: [{name: p, units: g}]}]\n", 1,
     "baseline.count", "whole"},
    {"baseline: {alert: 1}\nmachines: [{name: a, points: [{name: p, units: g}]}]\n", 1,
     "baseline.alert", "must lie"},
    {"baseline: {alert: 3, danger: 3}\nmachines: [{name: a, points: [{name: p, units: g}]}]\n", 1,
     "baseline.danger", "exceed"},
    {"baseline: {alert: 6}\nmachines: [{name: a, points: [{name: p, units: g}]}]\n", 1,
     "baseline.danger", "exceed"},
    {"baseline: {median: 3}\nmachines: [{name: a, points: [{name: p, units: g}]}]\n", 1,
     "baseline.median", "unknown"},
    {"baseline: 5\nmachines: [{name: a, points: [{name: p, units: g}]}]\n", 1, "baseline", ""},
};

Test(route, errors)
{
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        vb_error err;
        vb_route *r = parse(bad[i].text, &err);
        cr_assert_null(r, "case %zu: accepted:\n%s", i, bad[i].text);
        cr_assert_eq(err.status, VB_EINVAL, "case %zu: status %d (%s)", i, err.status, err.message);
        cr_assert_str_eq(err.file, "route.yaml", "case %zu", i);
        cr_assert_eq(err.line, bad[i].line, "case %zu: line %ld, want %ld (%s)", i, err.line,
                     bad[i].line, err.message);
        if (bad[i].key[0])
            cr_assert_str_eq(err.key, bad[i].key, "case %zu: key '%s' (%s)", i, err.key,
                             err.message);
        cr_assert(strstr(err.message, bad[i].word), "case %zu: message '%s' lacks '%s'", i,
                  err.message, bad[i].word);
    }
}

/* A bearing named twice in one mapping, or a limit quantity twice: refused
 * (duplicate keys), never silently merged. */
Test(route, duplicate_keys)
{
    vb_error err;
    vb_route *r = parse("machines:\n  - name: a\n    bearings:\n"
                        "      B: {orders: {bpfo: 1, bpfi: 2, bsf: 1, ftf: 0.4}}\n"
                        "      B: {orders: {bpfo: 1, bpfi: 2, bsf: 1, ftf: 0.4}}\n"
                        "    points: [{name: p, units: g}]\n",
                        &err);
    cr_assert_null(r);
    cr_assert_eq(err.status, VB_EINVAL);
    cr_assert_gt(err.line, 0);
}

/* Size limits: too many machines or points, or a text over the cap, are
 * refused before their arrays are allocated. */
Test(route, size_limits)
{
    size_t n = 10001, cap = 64 + n * 64;
    char *t = malloc(cap), *q = t;
    q += sprintf(q, "machines:\n");
    for (size_t i = 0; i < n; i++)
        q += sprintf(q, "  - {name: m%zu, points: [{name: p, units: g}]}\n", i);
    vb_error err;
    vb_route *r = parse(t, &err);
    cr_assert_null(r);
    cr_assert(strstr(err.message, "more than 10000 machines"), "%s", err.message);
    cr_assert_eq(err.line, 2);

    q = t;
    q += sprintf(q, "machines:\n  - name: m\n    points:\n");
    for (size_t i = 0; i < 1001; i++)
        q += sprintf(q, "      - {name: p%zu, units: g}\n", i);
    r = parse(t, &err);
    cr_assert_null(r);
    cr_assert(strstr(err.message, "more than 1000 points"), "%s", err.message);
    free(t);

    size_t big = ((size_t)16 << 20) + 1;
    char *b = malloc(big);
    memset(b, '#', big);
    r = NULL;
    vb_error_clear(&err);
    cr_assert_eq(vb_route_parse(b, big, "big.yaml", &r, &err), VB_EINVAL);
    cr_assert_null(r);
    cr_assert_str_eq(err.file, "big.yaml");
    free(b);
}

Test(route, read_file)
{
    char path[] = "/tmp/test_route_XXXXXX";
    int fd = mkstemp(path);
    cr_assert_geq(fd, 0);
    FILE *f = fdopen(fd, "w");
    fputs(full, f);
    fclose(f);
    vb_route *r = NULL;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_route_read(path, &r, &err), VB_OK, "%s", err.message);
    cr_assert_str_eq(r->file, path);
    cr_assert_eq(r->n_machines, 3);
    vb_route_free(r);
    remove(path);
    cr_assert_eq(vb_route_read(path, &r, &err), VB_EIO);
    cr_assert_null(r);
}

Test(route, alloc_failures)
{
    long total = 0;
    {
        vb_error err;
        vb_alloc_fail_at(0, 0);
        vb_route *r = parse(full, &err);
        total = vb_alloc_count();
        cr_assert_not_null(r);
        vb_route_free(r);
    }
    for (long k = 1; k <= total; k++) {
        vb_error err;
        vb_alloc_fail_at(k, 0);
        vb_route *r = NULL;
        vb_error_clear(&err);
        int s = vb_route_parse(full, strlen(full), "route.yaml", &r, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (failed) {
            cr_assert_null(r, "allocation %ld", k);
            cr_assert_eq(s, VB_ENOMEM, "allocation %ld: %d %s", k, s, err.message);
        }
        vb_route_free(r);
    }
}

/* The bundled example (examples/route/route.yaml) reads. */
Test(route, example)
{
    vb_route *r = NULL;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_route_read(src_path("examples/route/route.yaml"), &r, &err), VB_OK,
                 "%s line %ld key %s", err.message, err.line, err.key);
    cr_assert_eq(r->n_machines, 3);
    cr_assert_eq(vb_route_find_machine(r, "gearbox-1")->gear_teeth[1], 61);
    cr_assert_eq(vb_route_find_machine(r, "fan-7")->foundation, VB_ISO_FLEXIBLE);
    vb_route_free(r);
}
