/*
 * modes_sparse_cli.c: `vibra modes MODEL --modes N | --band A:B [--sparse |
 * --dense] [--max-iter N] [--ncv N]`: the lowest N modes, or those in a band, of a
 * large model by shift-invert Lanczos on its sparse matrices
 * (vibra/modal/modes_sparse.h), or a subset of the dense modes with --dense.
 * Models above CLI_MODES_SPARSE_THRESHOLD DOFs take the sparse path by
 * themselves (the lowest 10 modes unless --modes or --band says otherwise).
 */
#include "modes_sparse_cli.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "progress_line.h"
#include "record_args.h"
#include "vibra/io/model_io.h"
#include "vibra/modal/modal.h"
#include "vibra/modal/modes_sparse.h"
#include "vibra/write/modal_write.h"
#include "vibra/write/modes_sparse_write.h"

/* A whole number >= 1 from s; 0 or exit status 2. */
static int parse_count(const char *opt, const char *s, size_t *out)
{
    char *end = NULL;
    errno = 0;
    long long v = strtoll(s, &end, 10);
    if (errno || end == s || *end != '\0' || v < 1)
        return cli_fail(2, "modes: %s '%s': give a whole number >= 1", opt, s);
    *out = (size_t)v;
    return 0;
}

/* The sparse options from the arguments; 0 or exit status 2. */
static int sparse_opts(const cli_modes_sparse_args *a, vb_modes_sparse_opts *o)
{
    *o = vb_modes_sparse_opts_default();
    if (a->modes && a->band) return cli_fail(2, "modes: give --modes or --band, not both");
    if (a->sparse && a->dense) return cli_fail(2, "modes: give --sparse or --dense, not both");
    int s;
    if (a->modes && (s = parse_count("--modes", a->modes, &o->n_modes))) return s;
    if (a->max_iter && (s = parse_count("--max-iter", a->max_iter, &o->max_iter))) return s;
    if (a->ncv && (s = parse_count("--ncv", a->ncv, &o->ncv))) return s;
    if (a->band) {
        double v[3];
        size_t n = 0;
        if ((s = cli_parse_range("modes", "--band", a->band, v, &n))) return s;
        if (n != 2) return cli_fail(2, "modes: --band '%s': give A:B in Hz", a->band);
        if (!(v[0] >= 0 && v[1] > v[0]))
            return cli_fail(2, "modes: --band %g:%g: need 0 <= A < B (Hz)", v[0], v[1]);
        o->use_band = 1;
        o->band_hz[0] = v[0], o->band_hz[1] = v[1];
    }
    return 0;
}

static int has_rigid_gears(const vb_model *model)
{
    for (size_t i = 0; i < model->n_gears; i++)
        if (!(model->gears[i].mesh_stiffness > 0)) return 1;
    return 0;
}

static int write_sparse(const char *format, const vb_model *model, const vb_modes_sparse *m)
{
    if (strcmp(format, "json") == 0) return vb_modes_sparse_write_json(stdout, model, m);
    if (strcmp(format, "csv") == 0) return vb_modes_sparse_write_csv(stdout, model, m);
    return vb_modes_sparse_write_table(stdout, model, m);
}

static int run_sparse(const char *path, vb_model *model, const cli_modes_sparse_args *a,
                      vb_modes_sparse_opts *o)
{
    if (a->plot) return cli_fail(2, "modes: --plot is not available on the sparse path (--dense)");
    if (a->damped) cli_warn("modes: the sparse path gives undamped modes only; --damped ignored");
    vb_error err;
    vb_error_clear(&err);
    vb_sparse_system sys;
    if (vb_model_assemble_sparse(model, &sys, &err)) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    cli_progress p;
    cli_progress_begin(&p, "modes", 0, "solves");
    o->progress.fn = cli_progress_cb;
    o->progress.user = &p;
    vb_modes_sparse m;
    int st = vb_modes_sparse_solve(&sys, o, &m, &err);
    cli_progress_end(&p);
    int s = 0;
    if (st) {
        vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    } else {
        if ((s = write_sparse(a->format, model, &m))) s = cli_write_failed("modes", s);
        vb_modes_sparse_free(&m);
    }
    vb_sparse_system_free(&sys);
    return s;
}

/* The dense modes, cut to the lowest N when --modes is given. */
static int run_dense(const char *path, vb_model *model, const cli_modes_sparse_args *a,
                     const vb_modes_sparse_opts *o)
{
    if (o->use_band || a->max_iter || a->ncv)
        return cli_fail(2, "modes: --band, --max-iter and --ncv belong to the sparse path (drop "
                           "--dense)");
    if (a->plot) return cli_fail(2, "modes: --plot with --modes: give all modes (drop --modes)");
    vb_error err;
    vb_error_clear(&err);
    vb_system sys;
    if (vb_model_assemble(model, &sys, &err)) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    vb_modes m;
    vb_modal_opts mo = vb_modal_opts_default();
    int s = 0;
    if (vb_modal_solve(&sys, &mo, &m, &err)) {
        vb_error_locate(&err, path, 0, 0, NULL);
        s = cli_report(&err);
    } else {
        size_t all = m.n;
        if (a->modes && o->n_modes < m.n) m.n = o->n_modes; /* the writers print m.n modes */
        const char *f = a->format;
        s = strcmp(f, "json") == 0  ? vb_modes_write_json(stdout, model, &m)
            : strcmp(f, "csv") == 0 ? vb_modes_write_csv(stdout, model, &m)
                                    : vb_modes_write_table(stdout, model, &m);
        if (s) s = cli_write_failed("modes", s);
        m.n = all;
        vb_modes_free(&m);
    }
    vb_system_free(&sys);
    return s;
}

int cli_sparse_probe(const char *path, int sparse, int dense, vb_model **model)
{
    *model = NULL;
    if (dense && !sparse) return 1;
    if (sparse) return 0;
    vb_error err;
    vb_error_clear(&err);
    int rs = vb_model_read_yaml(path, model, &err);
    if (rs == VB_ENOMEM) return -cli_report(&err);
    if (rs) return 1;
    if ((*model)->n_dofs > CLI_MODES_SPARSE_THRESHOLD && (*model)->n_nonlinear == 0) return 0;
    vb_model_free(*model);
    *model = NULL;
    return 1;
}

int cli_modes_sparse_run(const char *path, const cli_modes_sparse_args *a, int *handled)
{
    *handled = 1;
    vb_modes_sparse_opts o;
    int s = sparse_opts(a, &o);
    if (s) return s;
    vb_error err;
    vb_error_clear(&err);
    vb_model *model = NULL;
    if (vb_model_read_yaml(path, &model, &err)) return cli_report(&err);
    int asked = a->modes || a->band || a->max_iter || a->ncv || a->sparse || a->dense;
    int big = model->n_dofs > CLI_MODES_SPARSE_THRESHOLD && !has_rigid_gears(model);
    if (!asked && !big) {
        *handled = 0;
        vb_model_free(model);
        return 0;
    }
    if (model->n_nonlinear) {
        vb_model_free(model);
        return cli_fail(2, "'%s': the model has nonlinear elements; modes analyses linear models",
                        path);
    }
    int sparse = a->sparse || (!a->dense && (big || a->band || a->max_iter || a->ncv ||
                                             model->n_dofs > CLI_MODES_SPARSE_THRESHOLD));
    s = sparse ? run_sparse(path, model, a, &o) : run_dense(path, model, a, &o);
    vb_model_free(model);
    return s;
}
