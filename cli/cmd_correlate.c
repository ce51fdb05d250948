/*
 * cmd_correlate.c: `vibra correlate MODEL MODES.json --map points.yaml`:
 * identified modes (vibra ema / vibra oma JSON) against a model's undamped
 * modes: MAC matrix, pairing, frequency differences, COMAC per mapped DOF.
 */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "load_args.h"
#include "vibra/base/alloc.h"
#include "vibra/ident/correlate.h"
#include "vibra/io/modes_json_io.h"
#include "vibra/io/point_map.h"
#include "vibra/modal/modal.h"
#include "vibra/write/correlate_write.h"

static struct {
    const char *map, *format;
} opt;

static const cli_option options[] = {
    {"map", CLI_STRING, &opt.map, "POINTS.yaml", NULL,
     "measured DOF -> model DOF map: map: [{dof, model, sign}] (required)"},
    {"format", CLI_CHOICE, &opt.format, NULL, "table|json", "output format (default table)"},
};

/* Arrays the correlation reads, built from the files. */
typedef struct corr_in {
    size_t n, nt, nm;
    double *ft, *ar, *ai, *fm, *b, *sign;
    size_t *mode_no;
    const char **dof, **mdof;
} corr_in;

static void corr_in_free(corr_in *c)
{
    free(c->ft), free(c->ar), free(c->ai), free(c->fm), free(c->b), free(c->sign);
    free(c->mode_no), free(c->dof), free(c->mdof);
}

/* Index of each map entry's DOF in the test file; exit status on failure. */
static int match_dofs(const vb_id_modes *t, const vb_point_map *map, const char *tpath,
                      size_t *col)
{
    for (size_t k = 0; k < map->n; k++) {
        size_t c = 0;
        while (c < t->n_dofs && strcmp(t->dofs[c], map->entry[k].dof) != 0)
            c++;
        if (c == t->n_dofs)
            return cli_fail(2, "'%s' line %ld: key 'map[%zu].dof': '%s' is not a DOF of '%s' "
                               "(it has %zu, the first '%s')",
                            opt.map, map->entry[k].line, k + 1, map->entry[k].dof, tpath,
                            t->n_dofs, t->dofs[0]);
        col[k] = c;
    }
    for (size_t c = 0; c < t->n_dofs; c++) {
        size_t k = 0;
        while (k < map->n && col[k] != c)
            k++;
        if (k == map->n)
            cli_warn("correlate: DOF '%s' of '%s' is not in the map: left out", t->dofs[c], tpath);
    }
    return 0;
}

static int build(const vb_model *model, const vb_modes *modes, const vb_id_modes *t,
                 const vb_point_map *map, const size_t *col, corr_in *in)
{
    size_t n = map->n, nt = t->n_modes, nm = 0;
    for (size_t j = 0; j < modes->n; j++)
        nm += modes->kind[j] == VB_MODE_ELASTIC;
    if (!nm) return cli_fail(2, "correlate: the model has no elastic mode");
    in->n = n, in->nt = nt, in->nm = nm;
    in->ft = vb_malloc(nt * sizeof *in->ft), in->ar = vb_malloc(n * nt * sizeof *in->ar);
    in->ai = vb_malloc(n * nt * sizeof *in->ai), in->fm = vb_malloc(nm * sizeof *in->fm);
    in->b = vb_malloc(n * nm * sizeof *in->b), in->sign = vb_malloc(n * sizeof *in->sign);
    in->mode_no = vb_malloc(nm * sizeof *in->mode_no);
    in->dof = vb_malloc(n * sizeof *in->dof), in->mdof = vb_malloc(n * sizeof *in->mdof);
    if (!in->ft || !in->ar || !in->ai || !in->fm || !in->b || !in->sign || !in->mode_no ||
        !in->dof || !in->mdof)
        return cli_fail(1, "correlate: out of memory");
    for (size_t k = 0; k < n; k++) {
        in->sign[k] = map->entry[k].sign;
        in->dof[k] = map->entry[k].dof;
        in->mdof[k] = model->dofs[map->entry[k].model_dof].name;
    }
    for (size_t i = 0; i < nt; i++) {
        in->ft[i] = t->mode[i].freq_hz;
        for (size_t k = 0; k < n; k++) {
            in->ar[i * n + k] = in->sign[k] * t->mode[i].shape_re[col[k]];
            in->ai[i * n + k] = in->sign[k] * t->mode[i].shape_im[col[k]];
        }
    }
    for (size_t j = 0, q = 0; j < modes->n; j++) {
        if (modes->kind[j] != VB_MODE_ELASTIC) continue;
        in->fm[q] = modes->freq_hz[j];
        in->mode_no[q] = j + 1;
        for (size_t k = 0; k < n; k++)
            in->b[q * n + k] = modes->shape_full[j * modes->n_full + map->entry[k].model_dof];
        q++;
    }
    return 0;
}

static int correlate(const char *mpath, const char *tpath, const vb_model *model,
                     const vb_modes *modes, const vb_id_modes *t, const vb_point_map *map)
{
    size_t *col = vb_calloc(map->n, sizeof *col);
    if (!col) return cli_fail(1, "correlate: out of memory");
    corr_in in;
    memset(&in, 0, sizeof in);
    int s = match_dofs(t, map, tpath, col);
    if (!s && !t->n_modes) s = cli_fail(2, "correlate: '%s' holds no mode", tpath);
    if (!s && map->n < 2)
        s = cli_fail(2, "correlate: '%s' maps %zu DOF; MAC needs at least 2", opt.map, map->n);
    if (!s) s = build(model, modes, t, map, col, &in);
    vb_correlation c;
    memset(&c, 0, sizeof c);
    vb_error err;
    vb_error_clear(&err);
    if (!s && vb_correlate(in.n, in.nt, in.ft, in.ar, in.ai, in.nm, in.fm, in.b, &c, &err))
        s = cli_report(&err);
    if (!s) {
        vb_correlate_labels l = {mpath, tpath, in.dof, in.mdof, in.sign, in.ft, in.fm, in.mode_no};
        int w = strcmp(opt.format, "json") == 0 ? vb_correlate_write_json(stdout, &l, &c)
                                                : vb_correlate_write_table(stdout, &l, &c);
        if (w) s = cli_write_failed("correlate", w);
    }
    vb_correlation_free(&c);
    corr_in_free(&in);
    free(col);
    return s;
}

static int run(int argc, char **argv)
{
    memset(&opt, 0, sizeof opt);
    opt.format = "table";
    const char *pos[2];
    size_t npos = 0;
    int s = cli_parse(&cmd_correlate, argc, argv, pos, 2, &npos);
    if (s >= 0) return s;
    if (npos != 2)
        return cli_fail(2, "correlate: give a MODEL and a MODES.json file (see 'vibra correlate "
                           "--help')");
    if (!opt.map) return cli_fail(2, "correlate: --map POINTS.yaml is required");
    vb_model *model = NULL;
    vb_system sys;
    vb_modes modes;
    if ((s = cli_load_modes(pos[0], &model, &sys, &modes))) return s;
    vb_id_modes t;
    vb_point_map map;
    memset(&t, 0, sizeof t);
    memset(&map, 0, sizeof map);
    vb_error err;
    vb_error_clear(&err);
    if (vb_id_modes_read(pos[1], &t, &err) || vb_point_map_read(opt.map, model, &map, &err))
        s = cli_report(&err);
    else
        s = correlate(pos[0], pos[1], model, &modes, &t, &map);
    vb_point_map_free(&map);
    vb_id_modes_free(&t);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
    return s;
}

const cli_command cmd_correlate = {
    .name = "correlate",
    .run = run,
    .summary = "test-analysis correlation: identified modes against a model's (MAC, COMAC)",
    .usage = "MODEL MODES.json --map POINTS.yaml [--format table|json]",
    .details = "MODES.json is the output of `vibra ema` or `vibra oma --format json`; the map\n"
               "names the model DOF (and sign) of each measured DOF. Each measured mode is\n"
               "paired with the undamped model mode of highest MAC; the output gives the MAC\n"
               "matrix, the frequency differences (%) and the COMAC of every mapped DOF over\n"
               "the pairs. See docs/correlate.md.",
    .options = options,
    .n_options = sizeof options / sizeof options[0],
};
