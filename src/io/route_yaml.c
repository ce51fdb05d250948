/*
 * route_yaml.c: a condition-monitoring route file into a vb_route (schema in
 * vibra/io/route.h, docs/route.md).
 *
 * One pass over the document: the baseline settings, then each machine with
 * its bearings (before the points, which name them), limits and points. Every
 * error names the file, the line and the key path (machines[2].points[1].units)
 * and is VB_EINVAL, whatever the helper that found it reported. The sizes are
 * bounded (text, machines, points, bearings), so a short hostile file cannot
 * make the reader allocate much more than the file's own parse tree.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "io/file_impl.h"
#include "io/route_quantity_internal.h"
#include "io/yaml_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/io/route.h"

#define ROUTE_MAX_BYTES    ((size_t)16 << 20) /* a route of a large plant is < 1 MiB */
#define ROUTE_MAX_MACHINES 10000
#define ROUTE_MAX_POINTS   1000 /* per machine */
#define ROUTE_MAX_BEARINGS 100  /* per machine */
#define ROUTE_MAX_NAME     100  /* bytes of a name */
#define ROUTE_MAX_TEXT     1000 /* bytes of a free text (type, location, channel) */
#define ROUTE_MAX_RPM      1e6
#define ROUTE_MAX_TEETH    100000
#define ROUTE_MAX_BASELINE 1000

static const char *const top_keys[] = {"baseline", "machines", NULL};
static const char *const baseline_keys[] = {"count", "alert", "danger", NULL};
static const char *const machine_keys[] = {"name",      "type",       "rpm",  "speed_channel",
                                           "iso_group", "foundation", "gear", "bearings",
                                           "limits",    "points",     NULL};
static const char *const gear_keys[] = {"teeth", NULL};
static const char *const bearing_keys[] = {"geometry", "orders", NULL};
static const char *const geometry_keys[] = {"n", "d", "D", "angle", NULL};
static const char *const orders_keys[] = {"bpfo", "bpfi", "bsf", "ftf", NULL};
static const char *const limit_keys[] = {"alert", "danger", NULL};
static const char *const point_keys[] = {"name",        "location", "direction", "bearing", "units",
                                         "sensitivity", "channel",  "limits",    NULL};
static const char *const directions[] = {"horizontal", "vertical", "axial",
                                         "radial",     "other",    NULL};

/* Spellings of the sensor units and their normal form. */
static const struct {
    const char *text, *unit;
} unit_names[] = {
    {"m/s^2", "m/s^2"}, {"m/s2", "m/s^2"}, {"g", "g"}, {"m/s", "m/s"}, {"mm/s", "mm/s"},
};

typedef struct reader {
    vb_yaml y;
    vb_route *route;
    struct fy_node *ctx; /* the innermost node with a line, for empty {} and [] */
} reader;

static void join(char *buf, const char *path, const char *key)
{
    snprintf(buf, VB_ERROR_KEY_MAX, "%s%s%s", path, path[0] ? "." : "", key);
}

/* n, or parent when n has no line (an empty flow collection may have none). */
static struct fy_node *at(struct fy_node *n, struct fy_node *parent)
{
    return vb_yaml_line(n) > 0 ? n : parent;
}

static int fail(reader *r, struct fy_node *n, const char *key, const char *fmt, const char *a)
{
    return vb_yaml_fail(&r->y, at(n, r->ctx), key, VB_EINVAL, fmt, a);
}

static int oom(reader *r)
{
    return vb_error_set(r->y.err, VB_ENOMEM, "out of memory");
}

/* A scalar as a string of at most max bytes without control characters. */
static int text(reader *r, struct fy_node *n, const char *key, size_t max, char **out)
{
    size_t len = 0;
    const char *s = n && fy_node_is_scalar(n) ? fy_node_get_scalar(n, &len) : NULL;
    if (!s) return fail(r, n, key, "expected a single value%s", "");
    if (len > max) return vb_yaml_fail(&r->y, n, key, VB_EINVAL, "longer than %zu bytes", max);
    for (size_t i = 0; i < len; i++)
        if ((unsigned char)s[i] < 0x20 || s[i] == 0x7f)
            return fail(r, n, key, "holds a control character%s", "");
    return vb_yaml_string(&r->y, n, key, out);
}

/* map[key] as text; absent: a copy of def (NULL stays NULL). */
static int opt_text(reader *r, struct fy_node *map, const char *path, const char *key,
                    const char *def, char **out)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, key);
    struct fy_node *n = vb_yaml_get(map, key);
    if (n) return text(r, n, k, ROUTE_MAX_TEXT, out);
    if (def && !(*out = vb_util_strdup(def))) return oom(r);
    return VB_OK;
}

/* A name: 1 to ROUTE_MAX_NAME bytes, no '/', not "." or "..". */
static int name(reader *r, struct fy_node *map, const char *path, char **out)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, "name");
    struct fy_node *n = vb_yaml_get(map, "name");
    if (!n) return fail(r, map, k, "missing key '%s'", "name");
    int s = text(r, n, k, ROUTE_MAX_NAME, out);
    if (s) return s;
    if (!(*out)[0]) return fail(r, n, k, "must not be empty%s", "");
    if (strchr(*out, '/') || strchr(*out, '\\'))
        return fail(r, n, k, "'%s': a name holds no '/' or '\\' (it names a folder)", *out);
    if (strcmp(*out, ".") == 0 || strcmp(*out, "..") == 0)
        return fail(r, n, k, "'%s' is not a name", *out);
    return VB_OK;
}

/* map[key] as a number in (lo, hi] (lo_open) or [lo, hi]; absent: def unless required. */
static int number(reader *r, struct fy_node *map, const char *path, const char *key, int required,
                  double def, double lo, int lo_open, double hi, double *out)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, key);
    struct fy_node *n = vb_yaml_get(map, key);
    if (!n) {
        if (required) return fail(r, map, k, "missing key '%s'", key);
        *out = def;
        return VB_OK;
    }
    int s = vb_yaml_number(&r->y, n, k, out);
    if (s) return s;
    if ((lo_open ? !(*out > lo) : !(*out >= lo)) || !(*out <= hi))
        return vb_yaml_fail(&r->y, n, k, VB_EINVAL, "%g must lie in %s%g, %g]", *out,
                            lo_open ? "(" : "[", lo, hi);
    return VB_OK;
}

/* A whole number in [lo, hi]. */
static int whole(reader *r, struct fy_node *n, const char *key, int lo, int hi, int *out)
{
    double v;
    int s = vb_yaml_number(&r->y, n, key, &v);
    if (s) return s;
    if (v != floor(v) || v < lo || v > hi)
        return vb_yaml_fail(&r->y, n, key, VB_EINVAL, "must be a whole number from %d to %d", lo,
                            hi);
    *out = (int)v;
    return VB_OK;
}

static int mapping(reader *r, struct fy_node *n, const char *path, const char *const *keys)
{
    r->ctx = at(n, r->ctx);
    int s = vb_yaml_expect_map(&r->y, n, path);
    return s ? s : vb_yaml_check_keys(&r->y, n, keys, path);
}

/* The key of a mapping pair as a name (for bearings and limits). */
static int pair_key(reader *r, struct fy_node_pair *p, const char *path, char **out)
{
    struct fy_node *k = fy_node_pair_key(p);
    r->ctx = at(k, r->ctx);
    int s = text(r, k, path, ROUTE_MAX_NAME, out);
    if (s) return s;
    if (!(*out)[0] || strchr(*out, '/') || strchr(*out, '\\'))
        return fail(r, k, path, "'%s' is not a name (empty, or holds '/')", *out);
    return VB_OK;
}

static int baseline(reader *r, struct fy_node *root)
{
    vb_route_baseline *b = &r->route->baseline;
    *b = (vb_route_baseline){5, 2.5, 5};
    struct fy_node *n = vb_yaml_get(root, "baseline");
    if (!n) return VB_OK;
    int s;
    if ((s = mapping(r, n, "baseline", baseline_keys))) return s;
    struct fy_node *c = vb_yaml_get(n, "count");
    if (c && (s = whole(r, c, "baseline.count", 1, ROUTE_MAX_BASELINE, &b->count))) return s;
    if ((s = number(r, n, "baseline", "alert", 0, 2.5, 1, 1, 1e6, &b->alert_factor))) return s;
    if ((s = number(r, n, "baseline", "danger", 0, 5, 1, 1, 1e6, &b->danger_factor))) return s;
    if (!(b->danger_factor > b->alert_factor))
        return vb_yaml_fail(&r->y, vb_yaml_get(n, "danger") ? vb_yaml_get(n, "danger") : n,
                            "baseline.danger", VB_EINVAL,
                            "danger factor %g must exceed the alert factor %g", b->danger_factor,
                            b->alert_factor);
    return VB_OK;
}

/* limits: {quantity: {alert, danger}, ...} */
static int limits(reader *r, struct fy_node *owner, const char *path, vb_route_limit **out,
                  size_t *n_out)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, "limits");
    struct fy_node *n = vb_yaml_get(owner, "limits");
    if (!n) return VB_OK;
    int s = vb_yaml_expect_map(&r->y, n, k);
    if (s) return s;
    size_t count = (size_t)fy_node_mapping_item_count(n), nq = 0;
    vb_route_quantities(&nq);
    if (count > nq) return vb_yaml_fail(&r->y, n, k, VB_EINVAL, "more than %zu quantities", nq);
    if (count && !(*out = vb_calloc(count, sizeof **out))) return oom(r);
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(n, &it))) {
        r->ctx = owner;
        vb_route_limit *l = &(*out)[(*n_out)++];
        if ((s = pair_key(r, p, k, &l->quantity))) return s;
        char q[VB_ERROR_KEY_MAX];
        join(q, k, l->quantity);
        if (!vb_route_quantity_unit(l->quantity))
            return fail(r, fy_node_pair_key(p), q,
                        "unknown quantity '%s' (see vibra/store/measure.h: velocity_rms, "
                        "envelope_bpfo, ...)",
                        l->quantity);
        struct fy_node *v = fy_node_pair_value(p);
        if ((s = mapping(r, v, q, limit_keys)) ||
            (s = number(r, v, q, "alert", 1, 0, 0, 1, HUGE_VAL, &l->alert)) ||
            (s = number(r, v, q, "danger", 1, 0, 0, 1, HUGE_VAL, &l->danger)))
            return s;
        if (!(l->danger > l->alert)) {
            char d[VB_ERROR_KEY_MAX];
            join(d, q, "danger");
            return vb_yaml_fail(&r->y, vb_yaml_get(v, "danger"), d, VB_EINVAL,
                                "danger %g must exceed alert %g", l->danger, l->alert);
        }
    }
    return VB_OK;
}

static int geometry(reader *r, struct fy_node *g, const char *path, vb_route_bearing *b)
{
    int s;
    if ((s = mapping(r, g, path, geometry_keys))) return s;
    char k[VB_ERROR_KEY_MAX];
    join(k, path, "n");
    struct fy_node *n = vb_yaml_get(g, "n");
    if (!n) return fail(r, g, k, "missing key '%s' (rolling elements)", "n");
    if ((s = whole(r, n, k, 3, 1000, &b->geometry.n_elements)) ||
        (s = number(r, g, path, "d", 1, 0, 0, 1, HUGE_VAL, &b->geometry.element_diameter)) ||
        (s = number(r, g, path, "D", 1, 0, 0, 1, HUGE_VAL, &b->geometry.pitch_diameter)) ||
        (s = number(r, g, path, "angle", 0, 0, 0, 0, 90, &b->geometry.contact_angle_deg)))
        return s;
    if (b->geometry.contact_angle_deg >= 90) {
        join(k, path, "angle");
        return fail(r, vb_yaml_get(g, "angle"), k, "contact angle must lie in [0, 90) degrees%s",
                    "");
    }
    vb_error tmp;
    vb_error_clear(&tmp);
    if (vb_bearing_orders_from_geometry(&b->geometry, &b->orders, &tmp))
        return fail(r, g, path, "%s", tmp.message);
    b->has_geometry = 1;
    return VB_OK;
}

static int orders(reader *r, struct fy_node *o, const char *path, vb_route_bearing *b)
{
    int s;
    double *v[] = {&b->orders.bpfo, &b->orders.bpfi, &b->orders.bsf, &b->orders.ftf};
    if ((s = mapping(r, o, path, orders_keys))) return s;
    for (size_t i = 0; i < 4; i++)
        if ((s = number(r, o, path, orders_keys[i], 1, 0, 0, 1, 1e4, v[i]))) return s;
    return VB_OK;
}

static int bearing(reader *r, struct fy_node *v, const char *path, vb_route_bearing *b)
{
    int s;
    if ((s = mapping(r, v, path, bearing_keys))) return s;
    struct fy_node *g = vb_yaml_get(v, "geometry"), *o = vb_yaml_get(v, "orders");
    char k[VB_ERROR_KEY_MAX];
    if (g && o) return fail(r, o, path, "give geometry or orders, not both%s", "");
    if (!g && !o)
        return fail(r, v, path, "missing key 'geometry' (n, d, D, angle) or 'orders'%s", "");
    join(k, path, g ? "geometry" : "orders");
    return g ? geometry(r, g, k, b) : orders(r, o, k, b);
}

static int bearings(reader *r, struct fy_node *mn, const char *path, vb_route_machine *m)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, "bearings");
    struct fy_node *n = vb_yaml_get(mn, "bearings");
    if (!n) return VB_OK;
    int s = vb_yaml_expect_map(&r->y, n, k);
    if (s) return s;
    size_t count = (size_t)fy_node_mapping_item_count(n);
    if (count > ROUTE_MAX_BEARINGS)
        return vb_yaml_fail(&r->y, n, k, VB_EINVAL, "more than %d bearings", ROUTE_MAX_BEARINGS);
    if (count && !(m->bearings = vb_calloc(count, sizeof *m->bearings))) return oom(r);
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(n, &it))) {
        r->ctx = mn;
        vb_route_bearing *b = &m->bearings[m->n_bearings++];
        if ((s = pair_key(r, p, k, &b->name))) return s;
        char bk[VB_ERROR_KEY_MAX];
        join(bk, k, b->name);
        if ((s = bearing(r, fy_node_pair_value(p), bk, b))) return s;
    }
    return VB_OK;
}

static int units(reader *r, struct fy_node *pn, const char *path, vb_route_point *p)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, "units");
    struct fy_node *n = vb_yaml_get(pn, "units");
    if (!n) return fail(r, pn, k, "missing key '%s' (m/s2, g, m/s or mm/s)", "units");
    char *u = NULL;
    int s = text(r, n, k, ROUTE_MAX_NAME, &u);
    if (s) return s;
    for (size_t i = 0; i < sizeof unit_names / sizeof unit_names[0]; i++)
        if (strcmp(u, unit_names[i].text) == 0) {
            free(u);
            return (p->units = vb_util_strdup(unit_names[i].unit)) ? VB_OK : oom(r);
        }
    s = fail(r, n, k, "unit '%s': a point measures m/s2 (m/s^2), g, m/s or mm/s", u);
    free(u);
    return s;
}

static int direction(reader *r, struct fy_node *pn, const char *path, vb_route_point *p)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, "direction");
    int s = opt_text(r, pn, path, "direction", "other", &p->direction);
    if (s) return s;
    for (size_t i = 0; directions[i]; i++)
        if (strcmp(p->direction, directions[i]) == 0) return VB_OK;
    return fail(r, vb_yaml_get(pn, "direction"), k,
                "'%s': horizontal, vertical, axial, radial or other", p->direction);
}

static int point(reader *r, struct fy_node *pn, const char *path, const vb_route_machine *m,
                 vb_route_point *p)
{
    int s;
    p->line = (int)vb_yaml_line(pn);
    r->ctx = pn;
    if ((s = mapping(r, pn, path, point_keys)) || (s = name(r, pn, path, &p->name))) return s;
    for (size_t i = 0; i + 1 < m->n_points; i++)
        if (strcmp(m->points[i].name, p->name) == 0)
            return fail(r, vb_yaml_get(pn, "name"), path, "point '%s' is already on this machine",
                        p->name);
    if ((s = opt_text(r, pn, path, "location", "", &p->location)) ||
        (s = direction(r, pn, path, p)) ||
        (s = opt_text(r, pn, path, "bearing", NULL, &p->bearing)) || (s = units(r, pn, path, p)) ||
        (s = number(r, pn, path, "sensitivity", 0, 1, 0, 1, 1e12, &p->sensitivity)) ||
        (s = opt_text(r, pn, path, "channel", NULL, &p->channel)) ||
        (s = limits(r, pn, path, &p->limits, &p->n_limits)))
        return s;
    if (p->bearing && !vb_route_find_bearing(m, p->bearing)) {
        char k[VB_ERROR_KEY_MAX];
        join(k, path, "bearing");
        return fail(r, vb_yaml_get(pn, "bearing"), k, "no bearing '%s' on this machine",
                    p->bearing);
    }
    return VB_OK;
}

static int points(reader *r, struct fy_node *mn, const char *path, vb_route_machine *m)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, "points");
    struct fy_node *n = vb_yaml_get(mn, "points");
    if (!n) return fail(r, mn, k, "missing key '%s' (the measurement points)", "points");
    int s = vb_yaml_expect_seq(&r->y, n, k);
    if (s) return s;
    size_t count = (size_t)fy_node_sequence_item_count(n);
    if (count == 0) return fail(r, at(n, mn), k, "a machine needs at least one point%s", "");
    if (count > ROUTE_MAX_POINTS)
        return vb_yaml_fail(&r->y, n, k, VB_EINVAL, "more than %d points", ROUTE_MAX_POINTS);
    if (!(m->points = vb_calloc(count, sizeof *m->points))) return oom(r);
    void *it = NULL;
    struct fy_node *item;
    while ((item = fy_node_sequence_iterate(n, &it))) {
        char pk[VB_ERROR_KEY_MAX];
        snprintf(pk, sizeof pk, "%s[%zu]", k, m->n_points + 1);
        m->n_points++;
        if ((s = point(r, item, pk, m, &m->points[m->n_points - 1]))) return s;
    }
    return VB_OK;
}

static int speed(reader *r, struct fy_node *mn, const char *path, vb_route_machine *m)
{
    struct fy_node *rpm = vb_yaml_get(mn, "rpm"), *ch = vb_yaml_get(mn, "speed_channel");
    if (rpm && ch) {
        char k[VB_ERROR_KEY_MAX];
        join(k, path, "speed_channel");
        return fail(r, ch, k, "give rpm or speed_channel, not both%s", "");
    }
    int s = number(r, mn, path, "rpm", 0, 0, 0, 1, ROUTE_MAX_RPM, &m->rpm);
    return s ? s : opt_text(r, mn, path, "speed_channel", NULL, &m->speed_channel);
}

static int gear(reader *r, struct fy_node *mn, const char *path, vb_route_machine *m)
{
    struct fy_node *g = vb_yaml_get(mn, "gear");
    if (!g) return VB_OK;
    char k[VB_ERROR_KEY_MAX], tk[VB_ERROR_KEY_MAX];
    join(k, path, "gear");
    join(tk, k, "teeth");
    int s;
    if ((s = mapping(r, g, k, gear_keys))) return s;
    struct fy_node *t = vb_yaml_get(g, "teeth");
    if (!t) return fail(r, g, tk, "missing key '%s' ([Z1, Z2])", "teeth");
    if (!fy_node_is_sequence(t) || fy_node_sequence_item_count(t) != 2)
        return fail(r, t, tk, "expected two numbers of teeth [Z1 on this shaft, Z2 mating]%s", "");
    for (int i = 0; i < 2; i++)
        if ((s = whole(r, fy_node_sequence_get_by_index(t, i), tk, 1, ROUTE_MAX_TEETH,
                       &m->gear_teeth[i])))
            return s;
    return VB_OK;
}

static int iso(reader *r, struct fy_node *mn, const char *path, vb_route_machine *m)
{
    char k[VB_ERROR_KEY_MAX];
    join(k, path, "iso_group");
    struct fy_node *g = vb_yaml_get(mn, "iso_group");
    int s;
    if (g && (s = whole(r, g, k, 1, 2, &m->iso_group))) return s;
    struct fy_node *f = vb_yaml_get(mn, "foundation");
    m->foundation = VB_ISO_RIGID;
    if (!f) return VB_OK;
    join(k, path, "foundation");
    char *v = NULL;
    if ((s = text(r, f, k, ROUTE_MAX_NAME, &v))) return s;
    vb_error tmp;
    vb_error_clear(&tmp);
    if (vb_iso_foundation_parse(v, &m->foundation, &tmp)) s = fail(r, f, k, "%s", tmp.message);
    free(v);
    return s;
}

static int machine(reader *r, struct fy_node *mn, const char *path, vb_route_machine *m)
{
    int s;
    m->line = (int)vb_yaml_line(mn);
    r->ctx = mn;
    if ((s = mapping(r, mn, path, machine_keys)) || (s = name(r, mn, path, &m->name))) return s;
    for (size_t i = 0; i + 1 < r->route->n_machines; i++)
        if (strcmp(r->route->machines[i].name, m->name) == 0)
            return fail(r, vb_yaml_get(mn, "name"), path, "machine '%s' is already on the route",
                        m->name);
    if ((s = opt_text(r, mn, path, "type", "", &m->type)) || (s = speed(r, mn, path, m)) ||
        (s = iso(r, mn, path, m)) || (s = gear(r, mn, path, m)) || (s = bearings(r, mn, path, m)) ||
        (s = limits(r, mn, path, &m->limits, &m->n_limits)))
        return s;
    return points(r, mn, path, m);
}

static int read_document(reader *r)
{
    struct fy_node *root = vb_yaml_root(&r->y);
    int s;
    if (!root) {
        vb_error_set(r->y.err, VB_EINVAL, "no route: the file is empty");
        vb_error_locate(r->y.err, r->y.source, 1, 0, NULL);
        return VB_EINVAL;
    }
    r->ctx = root;
    if ((s = mapping(r, root, "", top_keys)) || (s = baseline(r, root))) return s;
    r->ctx = root;
    struct fy_node *list = vb_yaml_get(root, "machines");
    if (!list) return fail(r, root, "machines", "missing key '%s'", "machines");
    if ((s = vb_yaml_expect_seq(&r->y, list, "machines"))) return s;
    size_t count = (size_t)fy_node_sequence_item_count(list);
    if (count == 0)
        return fail(r, at(list, root), "machines", "a route needs at least one machine%s", "");
    if (count > ROUTE_MAX_MACHINES)
        return vb_yaml_fail(&r->y, list, "machines", VB_EINVAL, "more than %d machines",
                            ROUTE_MAX_MACHINES);
    if (!(r->route->machines = vb_calloc(count, sizeof *r->route->machines))) return oom(r);
    void *it = NULL;
    struct fy_node *item;
    while ((item = fy_node_sequence_iterate(list, &it))) {
        char path[VB_ERROR_KEY_MAX];
        snprintf(path, sizeof path, "machines[%zu]", r->route->n_machines + 1);
        r->route->n_machines++;
        if ((s = machine(r, item, path, &r->route->machines[r->route->n_machines - 1]))) return s;
    }
    return VB_OK;
}

static void limits_free(vb_route_limit *l, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(l[i].quantity);
    free(l);
}

static void machine_free(vb_route_machine *m)
{
    free(m->name);
    free(m->type);
    free(m->speed_channel);
    for (size_t i = 0; i < m->n_bearings; i++)
        free(m->bearings[i].name);
    free(m->bearings);
    for (size_t i = 0; i < m->n_points; i++) {
        vb_route_point *p = &m->points[i];
        free(p->name);
        free(p->location);
        free(p->direction);
        free(p->bearing);
        free(p->units);
        free(p->channel);
        limits_free(p->limits, p->n_limits);
    }
    free(m->points);
    limits_free(m->limits, m->n_limits);
}

void vb_route_free(vb_route *route)
{
    if (!route) return;
    for (size_t i = 0; i < route->n_machines; i++)
        machine_free(&route->machines[i]);
    free(route->machines);
    free(route->file);
    free(route);
}

int vb_route_parse(const char *text_in, size_t len, const char *name_in, vb_route **out,
                   vb_error *err)
{
    *out = NULL;
    const char *source = name_in ? name_in : "route";
    if (len > ROUTE_MAX_BYTES) {
        vb_error_set(err, VB_EINVAL, "a route file holds at most %zu bytes, not %zu",
                     ROUTE_MAX_BYTES, len);
        vb_error_locate(err, source, 0, 0, NULL);
        return VB_EINVAL;
    }
    reader r = {.route = vb_calloc(1, sizeof(vb_route))};
    if (!r.route || !(r.route->file = vb_util_strdup(source))) {
        vb_route_free(r.route);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    int s = vb_yaml_parse(&r.y, text_in, len, source, err);
    if (s == VB_OK) s = read_document(&r);
    long ctx_line = r.ctx ? vb_yaml_line(r.ctx) : 0;
    vb_yaml_free(&r.y);
    if (s) {
        if (s != VB_ENOMEM) s = VB_EINVAL; /* syntax and schema errors alike */
        if (err) {
            err->status = s;
            if (!err->file[0]) vb_error_locate(err, source, 0, 0, NULL);
            if (err->line == 0) err->line = ctx_line;
        }
        vb_route_free(r.route);
        return s;
    }
    *out = r.route;
    return VB_OK;
}

int vb_route_read(const char *path, vb_route **out, vb_error *err)
{
    *out = NULL;
    char *buf = NULL;
    size_t len = 0;
    int s = vb_file_read(path, &buf, &len, err);
    if (s) return s == VB_ERANGE ? VB_EINVAL : s;
    s = vb_route_parse(buf, len, path, out, err);
    free(buf);
    return s;
}

const vb_route_machine *vb_route_find_machine(const vb_route *route, const char *mname)
{
    for (size_t i = 0; route && mname && i < route->n_machines; i++)
        if (strcmp(route->machines[i].name, mname) == 0) return &route->machines[i];
    return NULL;
}

const vb_route_point *vb_route_find_point(const vb_route_machine *m, const char *pname)
{
    for (size_t i = 0; m && pname && i < m->n_points; i++)
        if (m->points[i].name && strcmp(m->points[i].name, pname) == 0) return &m->points[i];
    return NULL;
}

const vb_route_bearing *vb_route_find_bearing(const vb_route_machine *m, const char *bname)
{
    for (size_t i = 0; m && bname && i < m->n_bearings; i++)
        if (m->bearings[i].name && strcmp(m->bearings[i].name, bname) == 0) return &m->bearings[i];
    return NULL;
}

static const vb_route_limit *limit_in(const vb_route_limit *l, size_t n, const char *q)
{
    for (size_t i = 0; l && i < n; i++)
        if (l[i].quantity && strcmp(l[i].quantity, q) == 0) return &l[i];
    return NULL;
}

const vb_route_limit *vb_route_find_limit(const vb_route_machine *m, const vb_route_point *p,
                                          const char *quantity)
{
    if (!quantity) return NULL;
    const vb_route_limit *l = p ? limit_in(p->limits, p->n_limits, quantity) : NULL;
    return l ? l : m ? limit_in(m->limits, m->n_limits, quantity) : NULL;
}
