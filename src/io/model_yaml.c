/*
 * model_yaml.c: the YAML model reader (schema in docs/model-format.md).
 *
 * Sections are read in a fixed order whatever their order in the file:
 * masses (which define DOFs), springs, dampers and gears (which may name
 * massless DOFs, created on first use), then damping. vb_model_validate then checks
 * the rules that need the whole model. Every error carries the line.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "vibra/io/model_io.h"
#include "vibra/base/alloc.h"
#include "io/beam_yaml_impl.h"
#include "io/file_impl.h"
#include "io/matrices_yaml_impl.h"
#include "io/nonlinear_yaml_impl.h"
#include "io/yaml_impl.h"

/* loads and initial belong to the same file but are read by vb_loads_read_yaml
 * (src/io/load_yaml.c), so vb_model stays a structural description. */
static const char *const top_keys[] = {"name",    "masses", "springs", "dampers", "gears",
                                       "damping", "loads",  "initial", "beam",  "nonlinear", "matrices",
                                       NULL};
static const char *const mass_keys[] = {"dof", "m", "J", NULL};
static const char *const spring_keys[] = {"between", "k", "shaft", "name", NULL};
static const char *const damper_keys[] = {"between", "c", "name", NULL};
static const char *const gear_keys[] = {"between", "teeth", "internal", "mesh_stiffness",
                                        "base_radii", "name", NULL};
static const char *const shaft_keys[] = {"G", "d", "L", "d_inner", NULL};
static const char *const damping_keys[] = {"modal", "rayleigh", "loss_factor", NULL};
static const char *const rayleigh_keys[] = {"alpha", "beta", "zeta", "freqs_hz", NULL};

typedef struct reader {
    vb_yaml y;
    vb_model *model;
} reader;

/* path "section[i]" for messages (1-based i, as a person counts entries). */
static void item_path(char *buf, size_t n, const char *section, size_t i)
{
    snprintf(buf, n, "%s[%zu]", section, i + 1);
}

static int read_mass(reader *r, struct fy_node *item, const char *path)
{
    int s;
    if ((s = vb_yaml_expect_map(&r->y, item, path))) return s;
    if ((s = vb_yaml_check_keys(&r->y, item, mass_keys, path))) return s;
    struct fy_node *dof = vb_yaml_get(item, "dof");
    if (!dof) return vb_yaml_fail(&r->y, item, path, VB_EMODEL, "missing key 'dof'");
    struct fy_node *m = vb_yaml_get(item, "m"), *J = vb_yaml_get(item, "J");
    if (m && J) return vb_yaml_fail(&r->y, J, path, VB_EMODEL, "give either m (kg) or J (kg·m²)");
    if (!m && !J)
        return vb_yaml_fail(&r->y, item, path, VB_EMODEL,
                            "missing key 'm' (mass, kg) or 'J' (inertia, kg·m²)");
    char key[VB_ERROR_KEY_MAX], *name = NULL;
    snprintf(key, sizeof key, "%s.%s", path, m ? "m" : "J");
    double value = 0;
    if ((s = vb_yaml_number(&r->y, m ? m : J, key, &value))) return s;
    if (!(value > 0)) return vb_yaml_fail(&r->y, m ? m : J, key, VB_EMODEL, "must be > 0");
    char dkey[VB_ERROR_KEY_MAX];
    snprintf(dkey, sizeof dkey, "%s.dof", path);
    if ((s = vb_yaml_string(&r->y, dof, dkey, &name))) return s;
    s = vb_model_add_dof(r->model, name, m ? VB_DOF_TRANSLATION : VB_DOF_ROTATION, value,
                         vb_yaml_line(dof), NULL, r->y.err);
    free(name);
    if (s) vb_error_locate(r->y.err, r->y.source, vb_yaml_line(dof), 0, dkey);
    return s;
}

/* DOF index named by node: ground, an existing DOF, or a new massless one. */
static int resolve_dof(reader *r, struct fy_node *node, const char *key, long *index)
{
    char *name = NULL;
    int s = vb_yaml_string(&r->y, node, key, &name);
    if (s) return s;
    if (strcmp(name, "ground") == 0) {
        *index = VB_GROUND;
    } else if ((*index = vb_model_find_dof(r->model, name)) < 0 && r->model->matrices) {
        s = vb_yaml_fail(&r->y, node, key, VB_EMODEL,
                         "DOF '%s' is not one of the matrices' DOFs (a model with matrices: "
                         "has only those)",
                         name);
    } else if (*index < 0) {
        s = vb_model_add_dof(r->model, name, VB_DOF_UNSET, 0.0, 0, index, r->y.err);
        if (s == VB_OK && name[0] == '\0')
            s = vb_yaml_fail(&r->y, node, key, VB_EMODEL, "empty DOF name");
    }
    free(name);
    return s;
}

static int read_between(reader *r, struct fy_node *item, const char *path, long *a, long *b)
{
    char key[VB_ERROR_KEY_MAX];
    snprintf(key, sizeof key, "%s.between", path);
    struct fy_node *bt = vb_yaml_get(item, "between");
    if (!bt) return vb_yaml_fail(&r->y, item, path, VB_EMODEL, "missing key 'between'");
    int s = vb_yaml_expect_seq(&r->y, bt, key);
    if (s) return s;
    if (fy_node_sequence_item_count(bt) != 2)
        return vb_yaml_fail(&r->y, bt, key, VB_EMODEL, "expected two ends [a, b]");
    if ((s = resolve_dof(r, fy_node_sequence_get_by_index(bt, 0), key, a))) return s;
    return resolve_dof(r, fy_node_sequence_get_by_index(bt, 1), key, b);
}

/* A shaft's segments as read, in order from end a to end b. */
typedef struct shaft_list {
    size_t n;
    vb_shaft_segment *seg;
} shaft_list;

/* kt = G π (d⁴ - d_inner⁴) / (32 L) of one shaft segment. */
static int shaft_segment(reader *r, struct fy_node *seg, const char *path, vb_shaft_segment *out)
{
    int s;
    if ((s = vb_yaml_expect_map(&r->y, seg, path))) return s;
    if ((s = vb_yaml_check_keys(&r->y, seg, shaft_keys, path))) return s;
    double G, d, L, di = 0;
    if ((s = vb_yaml_required_number(&r->y, seg, "G", path, &G))) return s;
    if ((s = vb_yaml_required_number(&r->y, seg, "d", path, &d))) return s;
    if ((s = vb_yaml_required_number(&r->y, seg, "L", path, &L))) return s;
    if (vb_yaml_get(seg, "d_inner") &&
        (s = vb_yaml_required_number(&r->y, seg, "d_inner", path, &di)))
        return s;
    if (!(G > 0) || !(d > 0) || !(L > 0) || di < 0 || !(di < d))
        return vb_yaml_fail(&r->y, seg, path, VB_EMODEL,
                            "shaft needs G > 0 (Pa), d > 0 (m), L > 0 (m), 0 <= d_inner < d");
    out->k = G * VB_PI * (pow(d, 4) - pow(di, 4)) / (32.0 * L);
    out->length_m = L;
    return VB_OK;
}

/* A shaft: one segment, or a list of segments in series (1/kt = Σ 1/kt_i).
 * The segments go to list (the caller frees list->seg). */
static int read_shaft(reader *r, struct fy_node *sh, const char *path, shaft_list *list,
                      double *kt)
{
    int seq = fy_node_is_sequence(sh);
    int count = seq ? fy_node_sequence_item_count(sh) : 1;
    if (count < 1) return vb_yaml_fail(&r->y, sh, path, VB_EMODEL, "empty list of segments");
    if (!(list->seg = vb_malloc((size_t)count * sizeof *list->seg)))
        return vb_error_set(r->y.err, VB_ENOMEM, "out of memory");
    double flex = 0;
    for (int i = 0; i < count; i++) {
        char key[VB_ERROR_KEY_MAX];
        if (seq)
            item_path(key, sizeof key, path, (size_t)i);
        else
            snprintf(key, sizeof key, "%s", path);
        int s = shaft_segment(r, seq ? fy_node_sequence_get_by_index(sh, i) : sh, key,
                              &list->seg[i]);
        if (s) return s;
        flex += 1.0 / list->seg[i].k;
        list->n++;
    }
    *kt = 1.0 / flex;
    return VB_OK;
}

static int read_element(reader *r, struct fy_node *item, const char *path, vb_element_kind kind)
{
    int s;
    int spring = kind == VB_ELEMENT_SPRING;
    if ((s = vb_yaml_expect_map(&r->y, item, path))) return s;
    if ((s = vb_yaml_check_keys(&r->y, item, spring ? spring_keys : damper_keys, path))) return s;
    long a, b;
    if ((s = read_between(r, item, path, &a, &b))) return s;
    struct fy_node *shaft = spring ? vb_yaml_get(item, "shaft") : NULL;
    const char *vkey = spring ? "k" : "c";
    double value = 0;
    char key[VB_ERROR_KEY_MAX];
    if (shaft && vb_yaml_get(item, "k"))
        return vb_yaml_fail(&r->y, shaft, path, VB_EMODEL, "give either k or shaft, not both");
    shaft_list segs = {0};
    if (shaft) {
        snprintf(key, sizeof key, "%s.shaft", path);
        s = read_shaft(r, shaft, key, &segs, &value);
    } else {
        s = vb_yaml_required_number(&r->y, item, vkey, path, &value);
        snprintf(key, sizeof key, "%s.%s", path, vkey);
    }
    if (s == VB_OK && !spring && value < 0)
        s = vb_yaml_fail(&r->y, vb_yaml_get(item, vkey), key, VB_EMODEL, "must be >= 0");
    char *label = NULL;
    struct fy_node *nm = vb_yaml_get(item, "name");
    if (s == VB_OK && nm) s = vb_yaml_string(&r->y, nm, path, &label);
    if (s) {
        free(segs.seg);
        return s;
    }
    s = vb_model_add_element(r->model, kind, label, a, b, value, shaft != NULL,
                             vb_yaml_line(item), r->y.err);
    if (s == VB_OK && segs.n)
        s = vb_model_set_shaft_segments(r->model, r->model->n_elements - 1, segs.n, segs.seg,
                                        r->y.err);
    free(label);
    free(segs.seg);
    if (s) vb_error_locate(r->y.err, r->y.source, vb_yaml_line(item), 0, key);
    return s;
}

/* Two numbers [x, y] under key of item (a pair: teeth, base radii). */
static int read_pair(reader *r, struct fy_node *item, const char *name, const char *path,
                     double out[2])
{
    char key[VB_ERROR_KEY_MAX];
    snprintf(key, sizeof key, "%s.%s", path, name);
    struct fy_node *node = vb_yaml_get(item, name);
    if (!node || !fy_node_is_sequence(node) || fy_node_sequence_item_count(node) != 2)
        return vb_yaml_fail(&r->y, node ? node : item, key, VB_EMODEL,
                            "expected a pair [%s of the first gear, of the second]", name);
    for (int i = 0; i < 2; i++) {
        int s = vb_yaml_number(&r->y, fy_node_sequence_get_by_index(node, i), key, &out[i]);
        if (s) return s;
    }
    return VB_OK;
}

/* Optional boolean `internal` of a gear (true/false). */
static int read_internal(reader *r, struct fy_node *item, const char *path, int *internal)
{
    struct fy_node *node = vb_yaml_get(item, "internal");
    *internal = 0;
    if (!node) return VB_OK;
    char key[VB_ERROR_KEY_MAX], *text = NULL;
    snprintf(key, sizeof key, "%s.internal", path);
    int s = vb_yaml_string(&r->y, node, key, &text);
    if (s) return s;
    if (strcmp(text, "true") == 0) *internal = 1;
    else if (strcmp(text, "false") != 0)
        s = vb_yaml_fail(&r->y, node, key, VB_EMODEL, "expected true or false");
    free(text);
    return s;
}

/* teeth: whole numbers > 0; then the mesh's optional stiffness and radii. */
static int read_gear_numbers(reader *r, struct fy_node *item, const char *path, vb_gear *g)
{
    double teeth[2], radii[2] = {0, 0};
    int s = read_pair(r, item, "teeth", path, teeth);
    if (s) return s;
    char key[VB_ERROR_KEY_MAX];
    snprintf(key, sizeof key, "%s.teeth", path);
    for (int i = 0; i < 2; i++)
        if (!(teeth[i] >= 1) || teeth[i] != floor(teeth[i]) || teeth[i] > 1e6)
            return vb_yaml_fail(&r->y, vb_yaml_get(item, "teeth"), key, VB_EMODEL,
                                "teeth must be whole numbers >= 1");
    g->teeth_a = (long)teeth[0], g->teeth_b = (long)teeth[1];
    if (vb_yaml_get(item, "mesh_stiffness")) {
        if ((s = vb_yaml_required_number(&r->y, item, "mesh_stiffness", path,
                                         &g->mesh_stiffness)))
            return s;
        if (!(g->mesh_stiffness > 0)) {
            snprintf(key, sizeof key, "%s.mesh_stiffness", path);
            return vb_yaml_fail(&r->y, vb_yaml_get(item, "mesh_stiffness"), key, VB_EMODEL,
                                "must be > 0 N/m (leave it out for a rigid mesh)");
        }
        if ((s = read_pair(r, item, "base_radii", path, radii))) return s;
    } else if (vb_yaml_get(item, "base_radii")) {
        snprintf(key, sizeof key, "%s.base_radii", path);
        return vb_yaml_fail(&r->y, vb_yaml_get(item, "base_radii"), key, VB_EMODEL,
                            "base radii are used only with mesh_stiffness");
    }
    g->radius_a = radii[0], g->radius_b = radii[1];
    return VB_OK;
}

static int read_gear(reader *r, struct fy_node *item, const char *path)
{
    int s;
    if ((s = vb_yaml_expect_map(&r->y, item, path))) return s;
    if ((s = vb_yaml_check_keys(&r->y, item, gear_keys, path))) return s;
    vb_gear g = {.line = vb_yaml_line(item)};
    if ((s = read_between(r, item, path, &g.a, &g.b))) return s;
    char key[VB_ERROR_KEY_MAX];
    snprintf(key, sizeof key, "%s.between", path);
    if (g.a == VB_GROUND || g.b == VB_GROUND)
        return vb_yaml_fail(&r->y, vb_yaml_get(item, "between"), key, VB_EMODEL,
                            "a gear meshes with another gear, not with ground");
    if ((s = read_internal(r, item, path, &g.internal))) return s;
    if ((s = read_gear_numbers(r, item, path, &g))) return s;
    if ((s = vb_model_add_gear(r->model, &g, r->y.err)))
        vb_error_locate(r->y.err, r->y.source, g.line, 0, key);
    return s;
}

static int read_gear_item(reader *r, struct fy_node *item, const char *path, int arg)
{
    (void)arg;
    return read_gear(r, item, path);
}

typedef int (*item_reader)(reader *r, struct fy_node *item, const char *path, int arg);

static int read_mass_item(reader *r, struct fy_node *item, const char *path, int arg)
{
    (void)arg;
    return read_mass(r, item, path);
}

static int read_element_item(reader *r, struct fy_node *item, const char *path, int arg)
{
    return read_element(r, item, path, (vb_element_kind)arg);
}

/* Apply fn to each entry of the list under key (absent is fine). */
static int read_list(reader *r, struct fy_node *root, const char *key, item_reader fn, int arg)
{
    struct fy_node *list = vb_yaml_get(root, key);
    if (!list) return VB_OK;
    int s = vb_yaml_expect_seq(&r->y, list, key);
    if (s) return s;
    void *it = NULL;
    struct fy_node *item;
    for (size_t i = 0; (item = fy_node_sequence_iterate(list, &it)); i++) {
        char path[VB_ERROR_KEY_MAX];
        item_path(path, sizeof path, key, i);
        if ((s = fn(r, item, path, arg))) return s;
    }
    return VB_OK;
}

static int read_modal_damping(reader *r, struct fy_node *node)
{
    vb_damping *d = &r->model->damping;
    const char *key = "damping.modal";
    int count = fy_node_is_sequence(node) ? fy_node_sequence_item_count(node) : 1;
    if (count < 1) return vb_yaml_fail(&r->y, node, key, VB_EMODEL, "empty list of ratios");
    if (!(d->zeta = vb_malloc((size_t)count * sizeof *d->zeta)))
        return vb_error_set(r->y.err, VB_ENOMEM, "out of memory");
    d->n_zeta = (size_t)count;
    d->kind = VB_DAMPING_MODAL;
    d->line = vb_yaml_line(node);
    for (int i = 0; i < count; i++) {
        struct fy_node *v =
            fy_node_is_sequence(node) ? fy_node_sequence_get_by_index(node, i) : node;
        int s = vb_yaml_number(&r->y, v, key, &d->zeta[i]);
        if (s) return s;
        if (d->zeta[i] < 0)
            return vb_yaml_fail(&r->y, v, key, VB_EMODEL, "damping ratio must be >= 0");
    }
    return VB_OK;
}

static int read_rayleigh(reader *r, struct fy_node *node)
{
    const char *key = "damping.rayleigh";
    vb_damping *d = &r->model->damping;
    int s;
    if ((s = vb_yaml_expect_map(&r->y, node, key))) return s;
    if ((s = vb_yaml_check_keys(&r->y, node, rayleigh_keys, key))) return s;
    d->kind = VB_DAMPING_RAYLEIGH;
    d->line = vb_yaml_line(node);
    if (vb_yaml_get(node, "alpha") || vb_yaml_get(node, "beta")) {
        if ((s = vb_yaml_required_number(&r->y, node, "alpha", key, &d->alpha))) return s;
        if ((s = vb_yaml_required_number(&r->y, node, "beta", key, &d->beta))) return s;
        if (d->alpha < 0 || d->beta < 0)
            return vb_yaml_fail(&r->y, node, key, VB_EMODEL, "alpha and beta must be >= 0");
        return VB_OK;
    }
    double zeta, f[2];
    if ((s = vb_yaml_required_number(&r->y, node, "zeta", key, &zeta))) return s;
    struct fy_node *fl = vb_yaml_get(node, "freqs_hz");
    if (!fl || !fy_node_is_sequence(fl) || fy_node_sequence_item_count(fl) != 2)
        return vb_yaml_fail(&r->y, fl ? fl : node, key, VB_EMODEL,
                            "give {alpha, beta} or {zeta, freqs_hz: [f1, f2]}");
    for (int i = 0; i < 2; i++)
        if ((s = vb_yaml_number(&r->y, fy_node_sequence_get_by_index(fl, i),
                                "damping.rayleigh.freqs_hz", &f[i])))
            return s;
    vb_error why;
    vb_error_clear(&why);
    if (vb_rayleigh_from_zeta(zeta, f[0], f[1], &d->alpha, &d->beta, &why))
        return vb_yaml_fail(&r->y, fl, key, VB_EMODEL, "%s", why.message);
    return VB_OK;
}

/* Hysteretic (structural) damping: K becomes K(1 + i eta) in the frequency domain. */
static int read_loss_factor(reader *r, struct fy_node *node)
{
    struct fy_node *eta = vb_yaml_get(node, "loss_factor");
    if (!eta) return VB_OK;
    int s = vb_yaml_number(&r->y, eta, "damping.loss_factor", &r->model->damping.loss_factor);
    if (s) return s;
    if (r->model->damping.loss_factor < 0)
        return vb_yaml_fail(&r->y, eta, "damping.loss_factor", VB_EMODEL, "must be >= 0");
    return VB_OK;
}

static int read_damping(reader *r, struct fy_node *root)
{
    struct fy_node *node = vb_yaml_get(root, "damping");
    if (!node) return VB_OK;
    int s;
    if ((s = vb_yaml_expect_map(&r->y, node, "damping"))) return s;
    if ((s = vb_yaml_check_keys(&r->y, node, damping_keys, "damping"))) return s;
    if ((s = read_loss_factor(r, node))) return s;
    struct fy_node *modal = vb_yaml_get(node, "modal"), *ray = vb_yaml_get(node, "rayleigh");
    if (modal && ray)
        return vb_yaml_fail(&r->y, ray, "damping", VB_EMODEL, "give modal or rayleigh, not both");
    if (modal) return read_modal_damping(r, modal);
    if (ray) return read_rayleigh(r, ray);
    return VB_OK;
}

static int read_name(reader *r, struct fy_node *root)
{
    struct fy_node *n = vb_yaml_get(root, "name");
    if (!n) return VB_OK;
    free(r->model->name);
    r->model->name = NULL;
    return vb_yaml_string(&r->y, n, "name", &r->model->name);
}

static int read_document(reader *r)
{
    struct fy_node *root = vb_yaml_root(&r->y);
    int s;
    if (!root) {
        long line = vb_yaml_content_line(&r->y);
        s = line ? VB_EPARSE : VB_EMODEL;
        if (line)
            vb_error_set(r->y.err, s, "the YAML parser found no document, yet line %ld holds text",
                         line);
        else
            vb_error_set(r->y.err, s, "no model: the file is empty or holds only comments");
        vb_error_locate(r->y.err, r->y.source, line ? line : 1, 0, NULL);
        return s;
    }
    if ((s = vb_yaml_expect_map(&r->y, root, "model"))) return s;
    if ((s = vb_yaml_check_keys(&r->y, root, top_keys, ""))) return s;
    if ((s = read_name(r, root))) return s;
    /* whole K, M, C from Matrix Market files bring their DOFs (io/matrices_yaml.c) */
    if ((s = vb_matrices_yaml_read(&r->y, root, r->model))) return s;
    /* a beam: model brings its own DOFs and stiffness block (io/beam_yaml.c) */
    if (vb_yaml_get(root, "beam") && (s = vb_beam_yaml_model(&r->y, root, r->model))) return s;
    if ((s = read_list(r, root, "masses", read_mass_item, 0))) return s;
    if ((s = read_list(r, root, "springs", read_element_item, VB_ELEMENT_SPRING))) return s;
    if ((s = read_list(r, root, "dampers", read_element_item, VB_ELEMENT_DAMPER))) return s;
    if ((s = read_list(r, root, "gears", read_gear_item, 0))) return s;
    if ((s = read_damping(r, root))) return s;
    if ((s = vb_nonlinear_yaml_read(&r->y, root, r->model))) return s;
    return vb_model_validate(r->model, r->y.err);
}

int vb_model_parse_yaml(const char *text, size_t len, const char *source, vb_model **model,
                        vb_error *err)
{
    *model = NULL;
    reader r = {.model = vb_model_create(NULL)};
    if (!r.model) return vb_error_set(err, VB_ENOMEM, "out of memory");
    if (source && !(r.model->source = vb_util_strdup(source))) {
        vb_model_free(r.model);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    int s = vb_yaml_parse(&r.y, text, len, r.model->source, err);
    if (s == VB_OK) s = read_document(&r);
    vb_yaml_free(&r.y);
    if (s) {
        if (err && !err->file[0] && source) vb_error_locate(err, source, 0, 0, NULL);
        vb_model_free(r.model);
        return s;
    }
    *model = r.model;
    return VB_OK;
}

int vb_model_read_yaml(const char *path, vb_model **model, vb_error *err)
{
    *model = NULL;
    char *text = NULL;
    size_t len = 0;
    int s = vb_file_read(path, &text, &len, err);
    if (s) return s;
    s = vb_model_parse_yaml(text, len, path, model, err);
    free(text);
    return s;
}
