/*
 * test_store_route.c: the route kept in a store (vb_store_route): the route
 * read back from meta.route_text equals the route parsed from the file, names
 * its original file, and a damaged route text is refused with the store's
 * name, the line and the key.
 */
#define _POSIX_C_SOURCE 200809L
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/vibra.h"

static const char text[] = "baseline: {count: 3}\n"
                           "machines:\n"
                           "  - name: pump-3\n"
                           "    rpm: 1480\n"
                           "    iso_group: 2\n"
                           "    bearings:\n"
                           "      DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}\n"
                           "    limits: {velocity_rms: {alert: 2.8, danger: 4.5}}\n"
                           "    points:\n"
                           "      - {name: DE-H, bearing: DE, direction: horizontal, units: m/s2}\n"
                           "      - {name: DE-V, bearing: DE, direction: vertical, units: g,\n"
                           "         sensitivity: 0.1}\n";

static void make_store(char *dir, char *path, size_t n)
{
    cr_assert(mkdtemp(dir));
    snprintf(path, n, "%s/s.db", dir);
    vb_error err;
    cr_assert_eq(vb_store_create(path, text, sizeof text - 1, "plant/route.yaml", &err), VB_OK,
                 "%s", err.message);
}

static void remove_dir(const char *dir)
{
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    cr_assert_eq(system(cmd), 0);
}

Test(store_route, round_trip)
{
    char dir[] = "/tmp/vibra_sroute_XXXXXX", path[64];
    make_store(dir, path, sizeof path);
    vb_store *s = NULL;
    vb_error err;
    cr_assert_eq(vb_store_open(path, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    vb_route *r = NULL;
    cr_assert_eq(vb_store_route(s, &r, &err), VB_OK, "%s", err.message);
    cr_assert_str_eq(r->file, "plant/route.yaml");
    cr_assert_eq(r->baseline.count, 3);
    cr_assert_eq(r->n_machines, 1);
    const vb_route_machine *m = vb_route_find_machine(r, "pump-3");
    cr_assert_not_null(m);
    check_close(m->rpm, 1480, 0, 0);
    cr_assert_eq(m->n_points, 2);
    const vb_route_point *p = vb_route_find_point(m, "DE-V");
    cr_assert_str_eq(p->units, "g");
    check_close(p->sensitivity, 0.1, 0, 0);
    check_close(vb_route_find_limit(m, p, "velocity_rms")->danger, 4.5, 0, 0);
    vb_bearing_orders o;
    cr_assert_eq(vb_bearing_orders_from_geometry(&m->bearings[0].geometry, &o, NULL), VB_OK);
    cr_assert_eq(m->bearings[0].orders.bpfo, o.bpfo);
    vb_route_free(r);
    vb_store_close(s);
    remove_dir(dir);
}

Test(store_route, damaged_text)
{
    char dir[] = "/tmp/vibra_sroute_XXXXXX", path[64];
    make_store(dir, path, sizeof path);
    sqlite3 *db;
    cr_assert_eq(sqlite3_open(path, &db), SQLITE_OK);
    cr_assert_eq(sqlite3_exec(db,
                              "UPDATE meta SET value = 'machines:\n  - {name: a, rpm: -1, "
                              "points: [{name: p, units: g}]}\n' WHERE key = 'route_text'",
                              NULL, NULL, NULL),
                 SQLITE_OK);
    sqlite3_close(db);
    vb_store *s = NULL;
    vb_error err;
    cr_assert_eq(vb_store_open(path, VB_STORE_READ_ONLY, &s, &err), VB_OK, "%s", err.message);
    vb_route *r = NULL;
    vb_error_clear(&err);
    cr_assert_eq(vb_store_route(s, &r, &err), VB_EINVAL);
    cr_assert_null(r);
    cr_assert(strstr(err.file, path), "%s", err.file);
    cr_assert(strstr(err.file, "plant/route.yaml"), "%s", err.file);
    cr_assert_eq(err.line, 2);
    cr_assert_str_eq(err.key, "machines[1].rpm");
    vb_store_close(s);
    remove_dir(dir);
}
