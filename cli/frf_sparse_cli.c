/*
 * frf_sparse_cli.c: `vibra frf MODEL --sparse ...`: the FRF of a large model by
 * sparse direct solves, or with --method modal by superposition of the modes
 * below twice (--modal-cutoff) the top frequency (vibra/modal/modes_sparse.h, band [0, 2·to_hz],
 * complete by its Sturm counts) with the residual flexibility of the rest
 * (vibra/response/frf_sparse.h; without it when K is singular), written by the dense
 * path's writers (same CSV columns and JSON keys). The sparse path samples
 * the grid as given: no resonance refinement and no peaks (--dense for
 * those), and --to-hz is required (no highest natural frequency is
 * computed). 0 Hz is left out of the grid when Z(0) is singular (a rigid-body
 * mode), as the dense path leaves it out.
 */
#include "frf_sparse_cli.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "load_args.h"
#include "progress_line.h"
#include "vibra/base/alloc.h"
#include "vibra/io/model_io.h"
#include "vibra/modal/modes_sparse.h"
#include "vibra/response/frf_sparse.h"
#include "vibra/write/response_write.h"

static int check_args(const cli_frf_sparse_args *a)
{
    if (a->sparse && a->dense) return cli_fail(2, "frf: give --sparse or --dense, not both");
    if (strcmp(a->method, "direct") != 0 && strcmp(a->method, "modal") != 0)
        return cli_fail(2, "frf: --method must be direct or modal");
    if (a->peaks || a->plot)
        return cli_fail(2, "frf: --peaks and --plot need the dense path's resonance refinement "
                           "(add --dense)");
    if (!(a->modal_cutoff > 1) || !isfinite(a->modal_cutoff))
        return cli_fail(2, "frf: --modal-cutoff must be > 1 (got %g)", a->modal_cutoff);
    if (!(a->to_hz > 0))
        return cli_fail(2, "frf: the sparse path needs --to-hz B (it computes no natural "
                           "frequencies to choose the range by)");
    return -1;
}

/* The grid of vb_frf_solve without refinement: points linear or log, last = to_hz. */
static double *grid(const cli_frf_sparse_args *a, size_t n)
{
    double *f = vb_malloc(n * sizeof *f);
    for (size_t k = 0; f && k < n; k++) {
        double t = (double)k / (double)(n - 1);
        f[k] = a->log ? a->from_hz * pow(a->to_hz / a->from_hz, t)
                      : a->from_hz + (a->to_hz - a->from_hz) * t;
        if (k == n - 1) f[k] = a->to_hz;
    }
    return f;
}

static int write(const cli_frf_sparse_args *a, const vb_frf *f, const vb_frf_labels *l)
{
    vb_outfile o;
    int s = cli_file_open(&o, a->write);
    if (s) return s;
    s = strcmp(a->format, "json") == 0 ? vb_frf_write_json(o.f, f, l) : vb_frf_write_csv(o.f, f, l);
    if (s) s = cli_write_failed("frf", s);
    return cli_file_close(&o, s);
}

/* H on the grid into f by modal superposition (see the head comment); 0 Hz
 * dropped when a rigid-body mode makes it singular. */
static int solve_modal(const char *path, const vb_sparse_system *sys, long in, long out,
                       const vb_frf_sparse_opts *so, double cutoff, vb_frf *f)
{
    vb_error err;
    vb_error_clear(&err);
    vb_modes_sparse_opts mo = vb_modes_sparse_opts_default();
    mo.use_band = 1, mo.band_hz[0] = 0.0, mo.band_hz[1] = cutoff * f->freq_hz[f->n - 1];
    cli_progress p;
    cli_progress_begin(&p, "frf: modes", 0, "solves");
    mo.progress.fn = cli_progress_cb, mo.progress.user = &p;
    vb_modes_sparse m;
    int st = vb_modes_sparse_solve(sys, &mo, &m, &err);
    cli_progress_end(&p);
    if (st == VB_OK) {
        int rigid = 0;
        for (size_t r = 0; r < m.n_modes; r++)
            rigid |= m.kind[r] != VB_MODE_ELASTIC;
        if (rigid) cli_warn("frf: rigid-body modes: no residual flexibility (K is singular)");
        size_t skip = rigid && f->freq_hz[0] == 0 ? 1 : 0;
        f->n -= skip;
        memmove(f->freq_hz, f->freq_hz + skip, f->n * sizeof *f->freq_hz);
        st = vb_frf_sparse_modal_eval(sys, &m, !rigid, 1, &in, 1, &out, so, f->n, f->freq_hz,
                                      f->re, f->im, &err);
        vb_modes_sparse_free(&m);
    }
    if (st) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    return -1;
}

/* H on the grid into f; 0 Hz dropped first when it is singular. */
static int solve(const char *path, const vb_sparse_system *sys, long in, long out,
                 const vb_frf_sparse_opts *so, vb_frf *f)
{
    vb_error err;
    vb_error_clear(&err);
    size_t skip = 0;
    if (f->freq_hz[0] == 0) {
        double re, im;
        vb_frf_sparse_opts one = *so;
        one.progress.fn = NULL;
        if (vb_frf_sparse_eval(sys, 1, &in, 1, &out, &one, 1, f->freq_hz, &re, &im, &err) ==
            VB_ESINGULAR)
            skip = 1;
    }
    f->n -= skip;
    memmove(f->freq_hz, f->freq_hz + skip, f->n * sizeof *f->freq_hz);
    cli_progress p;
    cli_progress_begin(&p, "frf", (double)f->n, "frequencies");
    vb_frf_sparse_opts o = *so;
    o.progress.fn = cli_progress_cb, o.progress.user = &p;
    int st = vb_frf_sparse_eval(sys, 1, &in, 1, &out, &o, f->n, f->freq_hz, f->re, f->im, &err);
    cli_progress_end(&p);
    if (st) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    return -1;
}

static int run_sparse(const char *path, vb_model *model, const cli_frf_sparse_args *a)
{
    vb_frf_sparse_opts so = vb_frf_sparse_opts_default();
    vb_error err;
    vb_error_clear(&err);
    if (vb_frf_quantity_parse(a->quantity, &so.quantity, &err))
        return cli_fail(2, "frf: --quantity: %s", err.message);
    int base = so.quantity == VB_FRF_TRANSMISSIBILITY ||
               so.quantity == VB_FRF_RELATIVE_TRANSMISSIBILITY;
    long in = -1, out = -1;
    if (!base && !a->input) return cli_fail(2, "frf: give --input DOF");
    if (so.quantity != VB_FRF_FORCE_TRANSMISSIBILITY && !a->output)
        return cli_fail(2, "frf: give --output DOF");
    if (!base && (in = cli_find_dof("frf", path, model, a->input)) < 0) return 2;
    if (so.quantity == VB_FRF_FORCE_TRANSMISSIBILITY && !a->output)
        out = in;
    else if ((out = cli_find_dof("frf", path, model, a->output)) < 0)
        return 2;
    if (base && a->input) cli_warn("frf: --input is ignored for base excitation");
    vb_sparse_system sys;
    if (vb_model_assemble_sparse(model, &sys, &err)) {
        if (!err.file[0]) vb_error_locate(&err, path, 0, 0, NULL);
        return cli_report(&err);
    }
    vb_frf f;
    memset(&f, 0, sizeof f);
    f.n = (size_t)a->points, f.quantity = so.quantity;
    f.freq_hz = grid(a, f.n);
    f.re = vb_malloc(f.n * sizeof(double)), f.im = vb_malloc(f.n * sizeof(double));
    int s = f.freq_hz && f.re && f.im ? -1 : cli_fail(1, "frf: out of memory");
    int modal = strcmp(a->method, "modal") == 0;
    if (s < 0)
        s = modal ? solve_modal(path, &sys, in, out, &so, a->modal_cutoff, &f) : solve(path, &sys, in, out, &so, &f);
    if (s < 0) {
        vb_frf_sparse_unit(&sys, so.quantity, in, out, f.unit, sizeof f.unit);
        vb_frf_labels l = {in >= 0 ? model->dofs[in].name : NULL,
                           so.quantity == VB_FRF_FORCE_TRANSMISSIBILITY ? NULL
                                                                        : model->dofs[out].name,
                           modal ? "sparse-modal" : "sparse-direct",
                           "the sparse path samples the grid without resonance refinement "
                           "(--dense for peaks)"};
        s = write(a, &f, &l);
    }
    vb_frf_free(&f);
    vb_sparse_system_free(&sys);
    return s;
}

int cli_frf_sparse_run(const char *path, const cli_frf_sparse_args *a, int *handled)
{
    vb_error err;
    vb_error_clear(&err);
    vb_model *model = NULL;
    int path_rule = cli_sparse_probe(path, a->sparse, a->dense, &model);
    *handled = path_rule <= 0;
    if (path_rule != 0) return path_rule < 0 ? -path_rule : 0;
    int s = check_args(a);
    if (s >= 0) {
        vb_model_free(model);
        return s;
    }
    if (!model && vb_model_read_yaml(path, &model, &err)) return cli_report(&err);
    if (model->n_nonlinear)
        s = cli_fail(2, "frf: '%s': the model has nonlinear elements (use hbm or sweep)", path);
    else
        s = run_sparse(path, model, a);
    vb_model_free(model);
    return s < 0 ? 0 : s;
}
