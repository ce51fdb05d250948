/*
 * modes_json_read.c: reading identified modes (vibra/io/modes_json_io.h).
 *
 * JSON is parsed as YAML (libfyaml; JSON is YAML 1.2's flow style) through
 * the schema-checked helpers of yaml_impl.h, so every error has the file,
 * the line and the key path.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/yaml_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/io/modes_json_io.h"

#define NOT_MODES "not an identified-modes file (the JSON of vibra ema or vibra oma): "

static const char *const top_keys[] = {"method", "band_hz", "dofs", "modes", "stabilisation",
                                       "auto_mac", "fit_error", NULL};
static const char *const mode_keys[] = {"freq_hz", "zeta", "mpc", "mpd_deg", "shape", NULL};
static const char *const shape_keys[] = {"dof", "re", "im", NULL};

static int optional_number(const vb_yaml *y, struct fy_node *map, const char *key,
                           const char *path, double *out)
{
    *out = NAN;
    struct fy_node *n = vb_yaml_get(map, key);
    if (!n) return VB_OK;
    char k[64];
    snprintf(k, sizeof k, "%s.%s", path, key);
    return vb_yaml_number(y, n, k, out);
}

static int read_dofs(const vb_yaml *y, struct fy_node *list, vb_id_modes *out)
{
    int s = vb_yaml_expect_seq(y, list, "dofs");
    if (s) return s;
    size_t n = (size_t)fy_node_sequence_item_count(list);
    if (!n) return vb_yaml_fail(y, list, "dofs", VB_EMODEL, "the dofs list is empty");
    out->dofs = vb_calloc(n, sizeof *out->dofs);
    if (!out->dofs) return vb_yaml_fail(y, list, "dofs", VB_ENOMEM, "out of memory");
    void *it = NULL;
    struct fy_node *e;
    for (size_t i = 0; (e = fy_node_sequence_iterate(list, &it)); i++) {
        char key[32];
        snprintf(key, sizeof key, "dofs[%zu]", i + 1);
        out->n_dofs = i + 1;
        if (!fy_node_is_scalar(e))
            return vb_yaml_fail(y, e, key, VB_EMODEL, NOT_MODES "a DOF must be a label string");
        if ((s = vb_yaml_string(y, e, key, &out->dofs[i]))) return s;
        for (size_t j = 0; j < i; j++)
            if (strcmp(out->dofs[j], out->dofs[i]) == 0)
                return vb_yaml_fail(y, e, key, VB_EMODEL, "DOF '%s' is listed twice",
                                    out->dofs[i]);
    }
    return VB_OK;
}

static int read_shape_entry(const vb_yaml *y, struct fy_node *e, const char *path,
                            const vb_id_modes *m, vb_id_mode *mode, unsigned char *seen)
{
    int s = vb_yaml_expect_map(y, e, path);
    if (!s) s = vb_yaml_check_keys(y, e, shape_keys, path);
    if (s) return s;
    char key[96], *label = NULL;
    struct fy_node *d = vb_yaml_get(e, "dof");
    snprintf(key, sizeof key, "%s.dof", path);
    if (!d) return vb_yaml_fail(y, e, key, VB_EMODEL, "missing key");
    if ((s = vb_yaml_string(y, d, key, &label))) return s;
    size_t k = 0;
    while (k < m->n_dofs && strcmp(m->dofs[k], label) != 0)
        k++;
    if (k == m->n_dofs)
        s = vb_yaml_fail(y, d, key, VB_EMODEL, "DOF '%s' is not in the dofs list", label);
    else if (seen[k])
        s = vb_yaml_fail(y, d, key, VB_EMODEL, "DOF '%s' appears twice in this shape", label);
    free(label);
    if (s) return s;
    seen[k] = 1;
    if ((s = vb_yaml_required_number(y, e, "re", path, &mode->shape_re[k]))) return s;
    double im = 0;
    if ((s = optional_number(y, e, "im", path, &im))) return s;
    mode->shape_im[k] = isnan(im) ? 0.0 : im;
    return VB_OK;
}

static int read_mode(const vb_yaml *y, struct fy_node *e, size_t i, const vb_id_modes *m,
                     vb_id_mode *mode)
{
    char path[32], key[64];
    snprintf(path, sizeof path, "modes[%zu]", i + 1);
    int s = vb_yaml_expect_map(y, e, path);
    if (s) return s;
    if (!vb_yaml_get(e, "shape") || vb_yaml_get(e, "kind") || vb_yaml_get(e, "omega_rad_s"))
        return vb_yaml_fail(y, e, path, VB_EMODEL,
                            NOT_MODES "a mode needs freq_hz and a shape list of {dof, re, im}");
    if ((s = vb_yaml_check_keys(y, e, mode_keys, path))) return s;
    if ((s = vb_yaml_required_number(y, e, "freq_hz", path, &mode->freq_hz))) return s;
    if (!(mode->freq_hz > 0)) {
        snprintf(key, sizeof key, "%s.freq_hz", path);
        return vb_yaml_fail(y, vb_yaml_get(e, "freq_hz"), key, VB_EMODEL,
                            "freq_hz must be > 0, not %g", mode->freq_hz);
    }
    if ((s = optional_number(y, e, "zeta", path, &mode->zeta)) ||
        (s = optional_number(y, e, "mpc", path, &mode->mpc)) ||
        (s = optional_number(y, e, "mpd_deg", path, &mode->mpd_deg)))
        return s;
    mode->shape_re = vb_calloc(m->n_dofs, sizeof(double));
    mode->shape_im = vb_calloc(m->n_dofs, sizeof(double));
    unsigned char *seen = vb_calloc(m->n_dofs, 1);
    if (!mode->shape_re || !mode->shape_im || !seen) {
        free(seen);
        return vb_yaml_fail(y, e, path, VB_ENOMEM, "out of memory");
    }
    struct fy_node *list = vb_yaml_get(e, "shape");
    snprintf(key, sizeof key, "%s.shape", path);
    s = vb_yaml_expect_seq(y, list, key);
    void *it = NULL;
    struct fy_node *se;
    for (size_t j = 0; !s && (se = fy_node_sequence_iterate(list, &it)); j++) {
        char p2[80];
        snprintf(p2, sizeof p2, "%s.shape[%zu]", path, j + 1);
        s = read_shape_entry(y, se, p2, m, mode, seen);
    }
    free(seen);
    return s;
}

static int read_top(const vb_yaml *y, struct fy_node *root, vb_id_modes *out)
{
    struct fy_node *dofs = vb_yaml_get(root, "dofs"), *modes = vb_yaml_get(root, "modes");
    if (!dofs || !modes || (dofs && fy_node_is_sequence(dofs) &&
                            fy_node_sequence_item_count(dofs) > 0 &&
                            !fy_node_is_scalar(fy_node_sequence_get_by_index(dofs, 0))))
        return vb_yaml_fail(y, root, !dofs ? "dofs" : !modes ? "modes" : "dofs", VB_EMODEL,
                            NOT_MODES "it needs a 'dofs' list of DOF labels and a 'modes' list");
    int s = vb_yaml_check_keys(y, root, top_keys, "");
    if (!s) s = read_dofs(y, dofs, out);
    if (s) return s;
    struct fy_node *mt = vb_yaml_get(root, "method");
    if (mt && (s = vb_yaml_string(y, mt, "method", &out->method))) return s;
    struct fy_node *band = vb_yaml_get(root, "band_hz");
    if (band) {
        if ((s = vb_yaml_expect_seq(y, band, "band_hz"))) return s;
        if (fy_node_sequence_item_count(band) != 2)
            return vb_yaml_fail(y, band, "band_hz", VB_EMODEL, "band_hz must be [lo, hi]");
        for (int i = 0; i < 2; i++)
            if ((s = vb_yaml_number(y, fy_node_sequence_get_by_index(band, i), "band_hz",
                                    &out->band_hz[i])))
                return s;
    }
    if ((s = vb_yaml_expect_seq(y, modes, "modes"))) return s;
    size_t n = (size_t)fy_node_sequence_item_count(modes);
    out->mode = n ? vb_calloc(n, sizeof *out->mode) : NULL;
    if (n && !out->mode) return vb_yaml_fail(y, modes, "modes", VB_ENOMEM, "out of memory");
    void *it = NULL;
    struct fy_node *e;
    for (size_t i = 0; (e = fy_node_sequence_iterate(modes, &it)); i++) {
        out->n_modes = i + 1;
        if ((s = read_mode(y, e, i, out, &out->mode[i]))) return s;
    }
    return VB_OK;
}

int vb_id_modes_read(const char *path, vb_id_modes *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    out->band_hz[0] = out->band_hz[1] = NAN;
    vb_yaml y;
    int s = vb_yaml_load(&y, path, err);
    struct fy_node *root = s ? NULL : vb_yaml_root(&y);
    if (!s && (!root || !fy_node_is_mapping(root)))
        s = vb_yaml_fail(&y, root, NULL, VB_EMODEL,
                         NOT_MODES "the document is not a JSON object");
    if (!s) s = read_top(&y, root, out);
    vb_yaml_free(&y);
    if (s) vb_id_modes_free(out);
    return s;
}

void vb_id_modes_free(vb_id_modes *m)
{
    if (!m) return;
    for (size_t i = 0; i < m->n_dofs; i++)
        free(m->dofs[i]);
    free(m->dofs);
    for (size_t j = 0; j < m->n_modes; j++) {
        free(m->mode[j].shape_re);
        free(m->mode[j].shape_im);
    }
    free(m->mode);
    free(m->method);
    memset(m, 0, sizeof *m);
}
