/*
 * batch_manifest.c: the manifest of `vibra batch` read into tasks, parameter
 * studies sampled, and numbers picked out of JSON output (vibra/io/batch_manifest.h).
 *
 * The CSV reader follows RFC 4180 (quoted fields may hold commas, newlines and
 * doubled quotes; CRLF or LF record ends) and keeps each record's first line
 * for messages. The YAML reader uses the schema helpers of yaml_impl.h, so an
 * unknown key is reported with the nearest allowed one.
 *
 * The generator is Vigna's splitmix64 (to seed) and Blackman & Vigna's
 * xoshiro256** 1.0 (https://prng.di.unimi.it/, public domain), written out
 * so that a seed gives the same stream on every machine.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "io/file_impl.h"
#include "io/yaml_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/io/batch_manifest.h"

/* ---- the generator ---- */

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

void vb_batch_rng_init(vb_batch_rng *r, uint64_t seed)
{
    for (int i = 0; i < 4; i++)
        r->s[i] = splitmix64(&seed);
}

uint64_t vb_batch_rng_next(vb_batch_rng *r)
{
    uint64_t *s = r->s;
    uint64_t result = rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double vb_batch_rng_uniform(vb_batch_rng *r)
{
    return (double)(vb_batch_rng_next(r) >> 11) * 0x1.0p-53;
}

/* Uniform integer in [0, n) without modulo bias (rejection). */
static uint64_t rng_below(vb_batch_rng *r, uint64_t n)
{
    uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t x;
    do
        x = vb_batch_rng_next(r);
    while (x >= limit);
    return x % n;
}

/* ---- shell-like splitting ---- */

void vb_batch_args_free(char **words, size_t n)
{
    for (size_t i = 0; words && i < n; i++)
        free(words[i]);
    free(words);
}

static int push_word(char ***words, size_t *n, const char *w, size_t len, vb_error *err)
{
    char **nw = vb_realloc(*words, (*n + 1) * sizeof *nw);
    if (!nw) return vb_error_set(err, VB_ENOMEM, "out of memory");
    *words = nw;
    if (!(nw[*n] = vb_malloc(len + 1))) return vb_error_set(err, VB_ENOMEM, "out of memory");
    memcpy(nw[*n], w, len);
    nw[*n][len] = '\0';
    (*n)++;
    return VB_OK;
}

/* One word starting at s[*i] into buf (at least strlen(s)+1 bytes). */
static int split_word(const char *s, size_t *i, char *buf, size_t *len, vb_error *err)
{
    size_t k = 0, j = *i;
    while (s[j] && !isspace((unsigned char)s[j])) {
        char c = s[j++];
        if (c == '\\') {
            if (!s[j]) return vb_error_set(err, VB_EPARSE, "options end with a lone backslash");
            if (s[j] == '\n')
                j++;
            else
                buf[k++] = s[j++];
        } else if (c == '\'') {
            while (s[j] && s[j] != '\'')
                buf[k++] = s[j++];
            if (!s[j]) return vb_error_set(err, VB_EPARSE, "unterminated single quote in options");
            j++;
        } else if (c == '"') {
            while (s[j] && s[j] != '"') {
                if (s[j] == '\\' && s[j + 1] && strchr("\"\\$`\n", s[j + 1])) {
                    if (s[j + 1] != '\n') buf[k++] = s[j + 1];
                    j += 2;
                } else
                    buf[k++] = s[j++];
            }
            if (!s[j]) return vb_error_set(err, VB_EPARSE, "unterminated double quote in options");
            j++;
        } else
            buf[k++] = c;
    }
    *i = j;
    *len = k;
    return VB_OK;
}

int vb_batch_split_options(const char *s, char ***words, size_t *n, vb_error *err)
{
    *words = NULL;
    *n = 0;
    char *buf = vb_malloc(strlen(s) + 1);
    if (!buf) return vb_error_set(err, VB_ENOMEM, "out of memory");
    int st = VB_OK;
    size_t i = 0;
    for (;;) {
        while (s[i] && isspace((unsigned char)s[i]))
            i++;
        if (!s[i]) break;
        size_t len = 0;
        if ((st = split_word(s, &i, buf, &len, err)) || (st = push_word(words, n, buf, len, err)))
            break;
    }
    free(buf);
    if (st) {
        vb_batch_args_free(*words, *n);
        *words = NULL;
        *n = 0;
    }
    return st;
}

/* ---- the manifest ---- */

void vb_batch_manifest_free(vb_batch_manifest *m)
{
    if (!m) return;
    for (size_t i = 0; i < m->n_tasks; i++) {
        vb_batch_task *t = &m->tasks[i];
        free(t->id);
        free(t->command);
        free(t->input);
        vb_batch_args_free(t->args, t->n_args);
    }
    free(m->tasks);
    for (size_t i = 0; i < m->n_studies; i++) {
        vb_batch_study *s = &m->studies[i];
        free(s->id);
        free(s->command);
        free(s->template_path);
        vb_batch_args_free(s->args, s->n_args);
        for (size_t j = 0; j < s->n_params; j++) {
            free(s->params[j].name);
            free(s->params[j].values);
        }
        free(s->params);
        free(s->samples);
        for (size_t j = 0; j < s->n_collect; j++) {
            free(s->collect[j].name);
            free(s->collect[j].path);
        }
        free(s->collect);
    }
    free(m->studies);
    memset(m, 0, sizeof *m);
}

/* path made relative to dir (dir ends with '/' or is ""); absolute, "-" and ""
 * kept. */
static char *resolve(const char *dir, const char *path)
{
    if (!path[0] || path[0] == '/' || strcmp(path, "-") == 0 || !dir[0])
        return vb_util_strdup(path);
    size_t a = strlen(dir), b = strlen(path);
    char *r = vb_malloc(a + b + 1);
    if (!r) return NULL;
    memcpy(r, dir, a);
    memcpy(r + a, path, b + 1);
    return r;
}

static char *dir_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    size_t n = slash ? (size_t)(slash - path) + 1 : 0;
    char *d = vb_malloc(n + 1);
    if (!d) return NULL;
    memcpy(d, path, n);
    d[n] = '\0';
    return d;
}

static int add_task(vb_batch_manifest *m, size_t *cap, vb_batch_task **out, vb_error *err)
{
    if (m->n_tasks >= VB_BATCH_MAX_TASKS)
        return vb_error_set(err, VB_EMODEL, "more than %d tasks in one manifest",
                            VB_BATCH_MAX_TASKS);
    if (m->n_tasks == *cap) {
        size_t nc = *cap ? 2 * *cap : 64;
        vb_batch_task *nt = vb_realloc(m->tasks, nc * sizeof *nt);
        if (!nt) return vb_error_set(err, VB_ENOMEM, "out of memory");
        m->tasks = nt;
        *cap = nc;
    }
    *out = &m->tasks[m->n_tasks++];
    memset(*out, 0, sizeof **out);
    (*out)->study = -1;
    return VB_OK;
}

/* Fill a plain task from its four texts (copied). */
static int fill_task(vb_batch_task *t, const char *dir, const char *id, const char *command,
                     const char *input, long line, vb_error *err)
{
    t->line = line;
    t->id = vb_util_strdup(id);
    t->command = vb_util_strdup(command);
    t->input = resolve(dir, input);
    if (!t->id || !t->command || !t->input) return vb_error_set(err, VB_ENOMEM, "out of memory");
    return VB_OK;
}

/* ---- CSV ---- */

typedef struct csv_rec {
    char *f[8];
    size_t n;
    long line; /* first line of the record */
} csv_rec;

/* Parse one record at text[*pos]; fields point into buf (len+1 bytes, reused). */
static int csv_next(const char *text, size_t len, size_t *pos, long *line, char *buf, csv_rec *r,
                    const char *file, vb_error *err)
{
    size_t i = *pos, k = 0;
    r->n = 0;
    r->line = *line;
    r->f[r->n++] = buf;
    for (;;) {
        if (i < len && text[i] == '"') {
            i++;
            for (;;) {
                if (i >= len) {
                    vb_error_set(err, VB_EPARSE, "unterminated quoted field");
                    vb_error_locate(err, file, r->line, 0, NULL);
                    return VB_EPARSE;
                }
                if (text[i] == '"' && i + 1 < len && text[i + 1] == '"')
                    buf[k++] = '"', i += 2;
                else if (text[i] == '"') {
                    i++;
                    break;
                } else {
                    if (text[i] == '\n') (*line)++;
                    buf[k++] = text[i++];
                }
            }
        }
        while (i < len && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
            buf[k++] = text[i++];
        buf[k++] = '\0';
        if (i < len && text[i] == ',') {
            i++;
            if (r->n == 8) {
                vb_error_set(err, VB_EPARSE,
                             "more than 4 fields (quote an options string with commas)");
                vb_error_locate(err, file, r->line, 0, NULL);
                return VB_EPARSE;
            }
            r->f[r->n++] = buf + k;
            continue;
        }
        if (i < len && text[i] == '\r') i++;
        if (i < len && text[i] == '\n') i++;
        (*line)++;
        *pos = i;
        return VB_OK;
    }
}

static int csv_blank(const csv_rec *r)
{
    return r->n == 1 && r->f[0][0] == '\0';
}

static int read_csv(const char *text, size_t len, const char *file, const char *dir,
                    vb_batch_manifest *m, vb_error *err)
{
    static const char *const cols[] = {"id", "command", "input", "options"};
    char *buf = vb_malloc(len + 16);
    if (!buf) return vb_error_set(err, VB_ENOMEM, "out of memory");
    size_t pos = 0, cap = 0;
    long line = 1;
    csv_rec r;
    int st = VB_OK;
    int got = 0;
    while (!st && !got && pos < len)
        if (!(st = csv_next(text, len, &pos, &line, buf, &r, file, err)) && !csv_blank(&r)) got = 1;
    int ok = got && r.n == 4;
    for (size_t c = 0; ok && c < 4; c++)
        ok = strcmp(r.f[c], cols[c]) == 0;
    if (!st && !ok) {
        st = vb_error_set(err, VB_EPARSE, "the header must be 'id,command,input,options'");
        vb_error_locate(err, file, got ? r.line : 1, 0, NULL);
    }
    while (!st && pos < len) {
        if ((st = csv_next(text, len, &pos, &line, buf, &r, file, err))) break;
        if (csv_blank(&r)) continue;
        if (r.n != 4) {
            vb_error_set(err, VB_EPARSE, "%zu fields, want 4 (id,command,input,options)", r.n);
            vb_error_locate(err, file, r.line, 0, NULL);
            st = VB_EPARSE;
            break;
        }
        vb_batch_task *t = NULL;
        if ((st = add_task(m, &cap, &t, err)) ||
            (st = fill_task(t, dir, r.f[0], r.f[1], r.f[2], r.line, err))) {
            vb_error_locate(err, file, r.line, 0, NULL);
            break;
        }
        if ((st = vb_batch_split_options(r.f[3], &t->args, &t->n_args, err))) {
            vb_error_locate(err, file, r.line, 0, "options");
            break;
        }
    }
    free(buf);
    return st;
}

/* ---- YAML ---- */

static const char *const top_keys[] = {"tasks", "study", NULL};
static const char *const task_keys[] = {"id", "command", "input", "options", NULL};
static const char *const study_keys[] = {"id",       "command", "template", "options", "parameters",
                                         "sampling", "samples", "seed",     "collect", NULL};
static const char *const param_keys[] = {"min", "max", "n", "values", NULL};

static int valid_name(const char *s)
{
    if (!(isalpha((unsigned char)*s) || *s == '_')) return 0;
    for (s++; *s; s++)
        if (!(isalnum((unsigned char)*s) || *s == '_')) return 0;
    return 1;
}

/* map[key] as a string; required or *out NULL when absent. */
static int ystr(const vb_yaml *y, struct fy_node *map, const char *key, const char *path,
                int required, char **out)
{
    char k[VB_ERROR_KEY_MAX];
    snprintf(k, sizeof k, "%s.%s", path, key);
    *out = NULL;
    struct fy_node *n = vb_yaml_get(map, key);
    if (!n) {
        if (required) return vb_yaml_fail(y, map, k, VB_EMODEL, "missing key '%s'", key);
        return VB_OK;
    }
    return vb_yaml_string(y, n, k, out);
}

/* options: a string (split) or a list of strings (taken word for word). */
static int yoptions(const vb_yaml *y, struct fy_node *map, const char *path, char ***args,
                    size_t *n)
{
    char k[VB_ERROR_KEY_MAX];
    snprintf(k, sizeof k, "%s.options", path);
    *args = NULL;
    *n = 0;
    struct fy_node *o = vb_yaml_get(map, "options");
    if (!o) return VB_OK;
    int st;
    if (fy_node_is_sequence(o)) {
        void *it = NULL;
        struct fy_node *w;
        while ((w = fy_node_sequence_iterate(o, &it))) {
            char *s = NULL;
            if ((st = vb_yaml_string(y, w, k, &s))) return st;
            st = push_word(args, n, s, strlen(s), y->err);
            free(s);
            if (st) return st;
        }
        return VB_OK;
    }
    char *s = NULL;
    if ((st = vb_yaml_string(y, o, k, &s))) return st;
    st = vb_batch_split_options(s, args, n, y->err);
    free(s);
    if (st) vb_error_locate(y->err, y->source, vb_yaml_line(o), 0, k);
    return st;
}

static int ytask(const vb_yaml *y, struct fy_node *node, size_t index, const char *dir,
                 vb_batch_manifest *m, size_t *cap)
{
    char path[64];
    snprintf(path, sizeof path, "tasks[%zu]", index);
    int st;
    if ((st = vb_yaml_expect_map(y, node, path)) ||
        (st = vb_yaml_check_keys(y, node, task_keys, path)))
        return st;
    char *id = NULL, *cmd = NULL, *input = NULL;
    vb_batch_task *t = NULL;
    if (!(st = ystr(y, node, "id", path, 1, &id)) &&
        !(st = ystr(y, node, "command", path, 1, &cmd)) &&
        !(st = ystr(y, node, "input", path, 0, &input))) {
        if ((st = add_task(m, cap, &t, y->err)) ||
            (st = fill_task(t, dir, id, cmd, input ? input : "", vb_yaml_line(node), y->err)))
            vb_error_locate(y->err, y->source, vb_yaml_line(node), 0, path);
        else
            st = yoptions(y, node, path, &t->args, &t->n_args);
    }
    free(id);
    free(cmd);
    free(input);
    return st;
}

static int yparam(const vb_yaml *y, struct fy_node *key, struct fy_node *val, vb_batch_param *p,
                  vb_batch_sampling sampling)
{
    size_t len = 0;
    const char *name = fy_node_get_scalar(key, &len);
    char k[VB_ERROR_KEY_MAX];
    snprintf(k, sizeof k, "study.parameters.%.*s", (int)len, name ? name : "");
    if (!name || !(p->name = vb_malloc(len + 1)))
        return vb_error_set(y->err, VB_ENOMEM, "out of memory");
    memcpy(p->name, name, len);
    p->name[len] = '\0';
    if (!valid_name(p->name))
        return vb_yaml_fail(y, key, k, VB_EMODEL,
                            "a parameter name is a letter or '_' then letters, digits, '_'");
    int st;
    if ((st = vb_yaml_expect_map(y, val, k)) || (st = vb_yaml_check_keys(y, val, param_keys, k)))
        return st;
    struct fy_node *vals = vb_yaml_get(val, "values");
    if (vals) {
        if (sampling != VB_BATCH_GRID)
            return vb_yaml_fail(
                y, vals, k, VB_EMODEL,
                "values: is for grid sampling; lhs and monte-carlo need min and max");
        if ((st = vb_yaml_expect_seq(y, vals, k))) return st;
        int nv = fy_node_sequence_item_count(vals);
        if (nv < 1) return vb_yaml_fail(y, vals, k, VB_EMODEL, "values: give at least one value");
        if (!(p->values = vb_calloc((size_t)nv, sizeof *p->values)))
            return vb_error_set(y->err, VB_ENOMEM, "out of memory");
        for (int i = 0; i < nv; i++)
            if ((st = vb_yaml_number(y, fy_node_sequence_get_by_index(vals, i), k, &p->values[i])))
                return st;
        p->n_values = (size_t)nv;
        return VB_OK;
    }
    if ((st = vb_yaml_required_number(y, val, "min", k, &p->min)) ||
        (st = vb_yaml_required_number(y, val, "max", k, &p->max)))
        return st;
    if (!(p->max > p->min))
        return vb_yaml_fail(y, val, k, VB_EMODEL, "max must be greater than min");
    struct fy_node *nn = vb_yaml_get(val, "n");
    if (sampling == VB_BATCH_GRID) {
        double n = 0;
        if (!nn)
            return vb_yaml_fail(y, val, k, VB_EMODEL,
                                "grid sampling needs n (points from min to max) or values");
        if ((st = vb_yaml_number(y, nn, k, &n))) return st;
        if (n < 2 || n > 1e6 || n != floor(n))
            return vb_yaml_fail(y, nn, k, VB_EMODEL, "n must be a whole number from 2 to 1e6");
        p->n = (size_t)n;
    } else if (nn)
        return vb_yaml_fail(y, nn, k, VB_EMODEL,
                            "n is for grid sampling; lhs and monte-carlo take samples");
    return VB_OK;
}

static int ycollect(const vb_yaml *y, struct fy_node *c, vb_batch_study *s)
{
    int st;
    if (!c) return VB_OK;
    if ((st = vb_yaml_expect_map(y, c, "study.collect"))) return st;
    int n = fy_node_mapping_item_count(c);
    if (n > 0 && !(s->collect = vb_calloc((size_t)n, sizeof *s->collect)))
        return vb_error_set(y->err, VB_ENOMEM, "out of memory");
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(c, &it))) {
        vb_batch_collect *q = &s->collect[s->n_collect++];
        if ((st = vb_yaml_string(y, fy_node_pair_key(p), "study.collect", &q->name))) return st;
        if (!valid_name(q->name))
            return vb_yaml_fail(y, fy_node_pair_key(p), "study.collect", VB_EMODEL,
                                "a column name is a letter or '_' then letters, digits, '_'");
        if ((st = vb_yaml_string(y, fy_node_pair_value(p), "study.collect", &q->path))) return st;
    }
    return VB_OK;
}

static int ysampling(const vb_yaml *y, struct fy_node *map, vb_batch_study *s)
{
    static const char *const names[] = {"grid", "lhs", "monte-carlo"};
    char *v = NULL;
    int st = ystr(y, map, "sampling", "study", 0, &v);
    if (st) return st;
    s->sampling = VB_BATCH_GRID;
    if (!v) return VB_OK;
    for (int i = 0; i < 3; i++)
        if (strcmp(v, names[i]) == 0) {
            s->sampling = (vb_batch_sampling)i;
            free(v);
            return VB_OK;
        }
    free(v);
    return vb_yaml_fail(y, vb_yaml_get(map, "sampling"), "study.sampling", VB_EMODEL,
                        "sampling must be grid, lhs or monte-carlo");
}

/* A whole non-negative number under key, or def when absent. */
static int ycount(const vb_yaml *y, struct fy_node *map, const char *key, double max, double def,
                  double *out)
{
    char k[VB_ERROR_KEY_MAX];
    snprintf(k, sizeof k, "study.%s", key);
    struct fy_node *n = vb_yaml_get(map, key);
    *out = def;
    if (!n) return VB_OK;
    int st = vb_yaml_number(y, n, k, out);
    if (st) return st;
    if (*out < 0 || *out > max || *out != floor(*out))
        return vb_yaml_fail(y, n, k, VB_EMODEL, "must be a whole number from 0 to %.17g", max);
    return VB_OK;
}

static int ystudy_fields(const vb_yaml *y, struct fy_node *node, const char *dir, vb_batch_study *s)
{
    int st;
    char *tmpl = NULL;
    if ((st = vb_yaml_expect_map(y, node, "study")) ||
        (st = vb_yaml_check_keys(y, node, study_keys, "study")) ||
        (st = ystr(y, node, "id", "study", 1, &s->id)) ||
        (st = ystr(y, node, "command", "study", 1, &s->command)) ||
        (st = ystr(y, node, "template", "study", 1, &tmpl)))
        return st;
    s->template_path = resolve(dir, tmpl);
    free(tmpl);
    if (!s->template_path) return vb_error_set(y->err, VB_ENOMEM, "out of memory");
    if ((st = yoptions(y, node, "study", &s->args, &s->n_args)) || (st = ysampling(y, node, s)))
        return st;
    double samples = 0, seed = 0;
    if ((st = ycount(y, node, "samples", VB_BATCH_MAX_TASKS, 0, &samples)) ||
        (st = ycount(y, node, "seed", 9007199254740992.0, 1, &seed)))
        return st;
    s->n_samples = (size_t)samples;
    s->seed = (uint64_t)seed;
    if (s->sampling != VB_BATCH_GRID && s->n_samples < 1)
        return vb_yaml_fail(y, node, "study.samples", VB_EMODEL,
                            "lhs and monte-carlo need samples (at least 1)");
    struct fy_node *ps = vb_yaml_get(node, "parameters");
    if (!ps)
        return vb_yaml_fail(y, node, "study.parameters", VB_EMODEL, "missing key 'parameters'");
    if ((st = vb_yaml_expect_map(y, ps, "study.parameters"))) return st;
    int np = fy_node_mapping_item_count(ps);
    if (np < 1)
        return vb_yaml_fail(y, ps, "study.parameters", VB_EMODEL, "give at least one parameter");
    if (!(s->params = vb_calloc((size_t)np, sizeof *s->params)))
        return vb_error_set(y->err, VB_ENOMEM, "out of memory");
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(ps, &it)))
        if ((st = yparam(y, fy_node_pair_key(p), fy_node_pair_value(p), &s->params[s->n_params++],
                         s->sampling)))
            return st;
    return ycollect(y, vb_yaml_get(node, "collect"), s);
}

/* Read one study's fields (sampled later, expand_studies). */
static int ystudy(const vb_yaml *y, struct fy_node *node, const char *dir, vb_batch_manifest *m)
{
    vb_batch_study *ns = vb_realloc(m->studies, (m->n_studies + 1) * sizeof *ns);
    if (!ns) return vb_error_set(y->err, VB_ENOMEM, "out of memory");
    m->studies = ns;
    vb_batch_study *s = &ns[m->n_studies++];
    memset(s, 0, sizeof *s);
    s->line = vb_yaml_line(node);
    return ystudy_fields(y, node, dir, s);
}

static size_t grid_points(const vb_batch_study *s);

/* Sample every study and add its tasks, once the task count they come to is
 * known to stay within VB_BATCH_MAX_TASKS (checked before anything is drawn,
 * so a short file cannot make the reader fill the memory). */
static int expand_studies(const vb_yaml *y, vb_batch_manifest *m, size_t *cap)
{
    size_t total = m->n_tasks;
    for (size_t k = 0; k < m->n_studies; k++) {
        const vb_batch_study *s = &m->studies[k];
        size_t n = s->sampling == VB_BATCH_GRID ? grid_points(s) : s->n_samples;
        if (n > (size_t)VB_BATCH_MAX_TASKS - total) {
            vb_error_set(y->err, VB_EMODEL, "study '%s' brings the manifest to more than %d tasks",
                         s->id, VB_BATCH_MAX_TASKS);
            vb_error_locate(y->err, y->source, s->line, 0, "study");
            return VB_EMODEL;
        }
        total += n;
    }
    int st = VB_OK;
    for (size_t k = 0; !st && k < m->n_studies; k++) {
        vb_batch_study *s = &m->studies[k];
        if ((st = vb_batch_study_sample(s, y->err))) {
            vb_error_locate(y->err, y->source, s->line, 0, "study");
            break;
        }
        for (size_t i = 0; !st && i < s->n_samples; i++) {
            vb_batch_task *t = NULL;
            char id[VB_ERROR_KEY_MAX + 32];
            snprintf(id, sizeof id, "%s-%zu", s->id, i);
            if ((st = add_task(m, cap, &t, y->err)) ||
                (st = fill_task(t, "", id, s->command, s->template_path, s->line, y->err)))
                break;
            t->study = (int)k;
            t->sample = i;
        }
    }
    return st;
}

static int read_yaml(const char *text, size_t len, const char *file, const char *dir,
                     vb_batch_manifest *m, vb_error *err)
{
    vb_yaml y;
    int st = vb_yaml_parse(&y, text, len, file, err);
    if (st) {
        vb_yaml_free(&y); /* a failed parse still holds the parser (yaml_impl.h) */
        return st;
    }
    struct fy_node *root = vb_yaml_root(&y), *n;
    size_t cap = 0;
    if (!root) {
        st = vb_error_set(err, VB_EMODEL, "no tasks: the manifest is empty");
        vb_error_locate(err, file, 1, 0, NULL);
    } else if (!(st = vb_yaml_expect_map(&y, root, "manifest")) &&
               !(st = vb_yaml_check_keys(&y, root, top_keys, ""))) {
        if ((n = vb_yaml_get(root, "tasks")) && !(st = vb_yaml_expect_seq(&y, n, "tasks"))) {
            void *it = NULL;
            struct fy_node *t;
            for (size_t i = 0; !st && (t = fy_node_sequence_iterate(n, &it)); i++)
                st = ytask(&y, t, i, dir, m, &cap);
        }
        if (!st && (n = vb_yaml_get(root, "study"))) {
            if (fy_node_is_sequence(n)) {
                void *it = NULL;
                struct fy_node *t;
                while (!st && (t = fy_node_sequence_iterate(n, &it)))
                    st = ystudy(&y, t, dir, m);
            } else
                st = ystudy(&y, n, dir, m);
            if (!st) st = expand_studies(&y, m, &cap);
        }
    }
    vb_yaml_free(&y);
    return st;
}

/* ---- checks ---- */

static const vb_batch_task *sort_base;
static int by_id(const void *a, const void *b)
{
    const vb_batch_task *x = &sort_base[*(const size_t *)a], *y = &sort_base[*(const size_t *)b];
    int c = strcmp(x->id, y->id);
    return c ? c : (x->line > y->line) - (x->line < y->line);
}

static int check_ids(const vb_batch_manifest *m, const char *file, vb_error *err)
{
    for (size_t i = 0; i < m->n_tasks; i++) {
        const char *id = m->tasks[i].id;
        int bad = !id[0];
        for (const char *c = id; *c; c++)
            if (*c == '\n' || *c == '\r' || *c == '/' || (unsigned char)*c < 0x20) bad = 1;
        if (bad) {
            vb_error_set(err, VB_EMODEL,
                         "task id '%s' is empty or holds '/' or a control character", id);
            vb_error_locate(err, file, m->tasks[i].line, 0, "id");
            return VB_EMODEL;
        }
    }
    if (m->n_tasks < 2) return VB_OK;
    size_t *ix = vb_malloc(m->n_tasks * sizeof *ix);
    if (!ix) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; i < m->n_tasks; i++)
        ix[i] = i;
    sort_base = m->tasks; /* the manifest is read by one thread at a time */
    qsort(ix, m->n_tasks, sizeof *ix, by_id);
    int st = VB_OK;
    for (size_t i = 1; i < m->n_tasks && !st; i++) {
        const vb_batch_task *a = &m->tasks[ix[i - 1]], *b = &m->tasks[ix[i]];
        if (strcmp(a->id, b->id) == 0) {
            st = vb_error_set(err, VB_EMODEL, "duplicate task id '%s' (first on line %ld)", b->id,
                              a->line);
            vb_error_locate(err, file, b->line, 0, "id");
        }
    }
    free(ix);
    return st;
}

static int has_suffix(const char *s, const char *suf)
{
    size_t a = strlen(s), b = strlen(suf);
    return a >= b && strcmp(s + a - b, suf) == 0;
}

int vb_batch_manifest_read(const char *path, vb_batch_manifest *m, vb_error *err)
{
    memset(m, 0, sizeof *m);
    char *text = NULL, *dir = NULL;
    size_t len = 0;
    int st = vb_file_read(path, &text, &len, err);
    if (st) return st;
    if (!(dir = dir_of(path)))
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    else if (has_suffix(path, ".yaml") || has_suffix(path, ".yml"))
        st = read_yaml(text, len, path, dir, m, err);
    else
        st = read_csv(text, len, path, dir, m, err);
    if (!st && m->n_tasks == 0) {
        st = vb_error_set(err, VB_EMODEL, "the manifest lists no tasks");
        vb_error_locate(err, path, 1, 0, NULL);
    }
    if (!st) st = check_ids(m, path, err);
    free(text);
    free(dir);
    if (st) vb_batch_manifest_free(m);
    return st;
}

/* ---- sampling ---- */

/* The points of a grid study, or 0 when there are none or more than
 * VB_BATCH_MAX_TASKS. */
static size_t grid_points(const vb_batch_study *s)
{
    size_t total = 1;
    for (size_t j = 0; j < s->n_params; j++) {
        size_t n = s->params[j].values ? s->params[j].n_values : s->params[j].n;
        if (n == 0 || total > (size_t)VB_BATCH_MAX_TASKS / n) return 0;
        total *= n;
    }
    return total;
}

/* Samples times parameters: the numbers a study holds (and, for lhs, the
 * permutation entries), at most VB_BATCH_MAX_VALUES. */
static int check_values(size_t n, size_t np, vb_error *err)
{
    if (np > 0 && n > (size_t)VB_BATCH_MAX_VALUES / np)
        return vb_error_set(err, VB_ERANGE,
                            "%zu samples of %zu parameters: more than %.0e values in one study", n,
                            np, (double)VB_BATCH_MAX_VALUES);
    return VB_OK;
}

static int sample_grid(vb_batch_study *s, vb_error *err)
{
    size_t total = grid_points(s);
    if (total == 0)
        return vb_error_set(err, VB_ERANGE, "the grid has more than %d points", VB_BATCH_MAX_TASKS);
    int st = check_values(total, s->n_params, err);
    if (st) return st;
    if (!(s->samples = vb_malloc(total * s->n_params * sizeof *s->samples)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    s->n_samples = total;
    for (size_t i = 0; i < total; i++) {
        size_t rest = i;
        for (size_t jj = s->n_params; jj-- > 0;) { /* the last parameter varies fastest */
            const vb_batch_param *p = &s->params[jj];
            size_t n = p->values ? p->n_values : p->n, k = rest % n;
            rest /= n;
            s->samples[i * s->n_params + jj] =
                p->values ? p->values[k]
                          : (k + 1 == n ? p->max
                                        : p->min + (p->max - p->min) * (double)k / (double)(n - 1));
        }
    }
    return VB_OK;
}

int vb_batch_study_sample(vb_batch_study *s, vb_error *err)
{
    free(s->samples);
    s->samples = NULL;
    if (s->sampling == VB_BATCH_GRID) return sample_grid(s, err);
    size_t n = s->n_samples, np = s->n_params;
    if (n == 0) return vb_error_set(err, VB_EINVAL, "samples must be at least 1");
    int st = check_values(n, np, err);
    if (st) return st;
    if (!(s->samples = vb_malloc(n * np * sizeof *s->samples)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    vb_batch_rng r;
    vb_batch_rng_init(&r, s->seed);
    if (s->sampling == VB_BATCH_MONTE_CARLO) {
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < np; j++) {
                const vb_batch_param *p = &s->params[j];
                s->samples[i * np + j] = p->min + (p->max - p->min) * vb_batch_rng_uniform(&r);
            }
        return VB_OK;
    }
    size_t *perm = vb_malloc(n * np * sizeof *perm);
    if (!perm) return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t j = 0; j < np; j++) {
        size_t *pj = perm + j * n;
        for (size_t i = 0; i < n; i++)
            pj[i] = i;
        for (size_t i = n; i > 1; i--) {
            size_t k = (size_t)rng_below(&r, i), t = pj[i - 1];
            pj[i - 1] = pj[k];
            pj[k] = t;
        }
    }
    for (size_t j = 0; j < np; j++) {
        const vb_batch_param *p = &s->params[j];
        for (size_t i = 0; i < n; i++) {
            double x = p->min + (p->max - p->min) *
                                    ((double)perm[j * n + i] + vb_batch_rng_uniform(&r)) /
                                    (double)n;
            s->samples[i * np + j] = x < p->max ? x : p->max;
        }
    }
    free(perm);
    return VB_OK;
}

/* ---- JSON paths ---- */

int vb_batch_json_number(const char *json, size_t len, const char *path, double *out, vb_error *err)
{
    vb_yaml y;
    int st = vb_yaml_parse(&y, json, len, "output", err);
    if (st) {
        vb_yaml_free(&y);
        return st;
    }
    struct fy_node *n = vb_yaml_root(&y);
    const char *p = path;
    char key[VB_ERROR_KEY_MAX];
    while (n && *p && !st) {
        if (*p == '[') {
            char *end = NULL;
            long k = strtol(p + 1, &end, 10);
            if (end == p + 1 || *end != ']' || k < 0 || !fy_node_is_sequence(n))
                n = NULL;
            else {
                n = fy_node_sequence_get_by_index(n, (int)k);
                p = end + 1;
            }
        } else {
            if (*p == '.') p++;
            size_t k = strcspn(p, ".[");
            if (k == 0 || k >= sizeof key || !fy_node_is_mapping(n))
                n = NULL;
            else {
                memcpy(key, p, k);
                key[k] = '\0';
                n = vb_yaml_get(n, key);
                p += k;
            }
        }
    }
    if (!n)
        st = vb_error_set(err, VB_EINVAL, "collect: no value at '%s' in the command's JSON output",
                          path);
    else if (!fy_node_is_scalar(n))
        st = vb_error_set(err, VB_EINVAL,
                          "collect: '%s' is not a number in the command's JSON output", path);
    else if ((st = vb_yaml_number(&y, n, path, out)))
        vb_error_set(err, st, "collect: '%s' is not a finite number in the command's JSON output",
                     path);
    vb_yaml_free(&y);
    return st;
}
