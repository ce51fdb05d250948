/*
 * transient_sparse.c: Newmark-β and HHT-α on sparse matrices (see
 * vibra/response/transient_sparse.h).
 *
 * The scheme and the driver are those of transient_newmark.c and transient.c
 * (same predictor, same HHT equilibrium, same splitting of output steps at
 * the corners of the loads with one-sided load values, impulses as velocity
 * jumps at their t0), on CSC matrices: the effective matrix
 * S(h) = M + (1+α)γh C + (1+α)βh² K is filled on the union pattern of M, C, K
 * (csc_sum_impl.h) and factored by vb_sparse_factor, once per step length in
 * a few cached slots (the output step in slot 0, pieces of split steps round
 * robin), refactored numerically on the kept symbolic analysis. A step is
 * two sparse products (C ṽ, K x̃; four with HHT) and one solve; it allocates
 * nothing.
 *
 * Massless DOFs m (empty rows of M): where the dense path condenses them
 * (x_m = R x_r), the full equations are stepped here, and accelerations and
 * velocities that the equations do not fix at a restart (the start, an
 * impulse, a corner) are put on the constraint: y_m = K_mm⁻¹(g_m − K_mr y_r)
 * with g the force on them for x, 0 for v and a (their loads' rates are left
 * out). With undamped massless DOFs the stepped massless rows then keep
 * K_m x = f_m exactly, so the DOFs with mass follow the condensed system's
 * Newmark recursion to rounding. References: N. M. Newmark, J. Eng. Mech. Div.
 * ASCE 85, 1959; H. M. Hilber, T. J. R. Hughes, R. L. Taylor, Earthq. Eng.
 * Struct. Dyn. 5, 1977.
 */
#include "vibra/response/transient_sparse.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "response/csc_sum_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/base/sparse.h"

/* Factor slots: the output step and pieces of split steps (round robin). */
#define N_SLOTS 4
/* A corner or impulse within this fraction of a step of a sample time is taken
 * there (as transient.c). */
#define ON_SAMPLE_RTOL 1e-9

typedef struct ts_run {
    const vb_sparse_system *sys;
    const vb_loads *loads;
    const vb_transient_sparse_opts *o;
    size_t n, nr, nm;      /* DOFs, with mass, massless */
    double h, al, be, ga;  /* output step; α, β, γ */
    long *kept;            /* n_full: kept index of a model DOF, -1 */
    long *ridx, *midx;     /* nr, nm kept indices */
    double *Mr;            /* M r */
    vb_sparse_factor *Mrr; /* M on the DOFs with mass */
    vb_sparse_factor *Kmm; /* K on the massless DOFs (NULL if none) */
    vb_csc_sum sum;        /* pattern of M, C, K (upper) */
    double hs[N_SLOTS];
    vb_sparse_factor *S[N_SLOTS];
    size_t next_slot;
    double *f, *f0, *xt, *vt, *rhs, *q, *y, *wr, *wm; /* n, except wr (nr) and wm (nm) */
    double t_piece, t_break, t_f0;
    int at_corner;
    long *out;             /* n_out kept indices */
    double *xo, *vo, *ao;  /* n_out */
} ts_run;

vb_transient_sparse_opts vb_transient_sparse_opts_default(void)
{
    vb_transient_opts d = vb_transient_opts_default();
    vb_transient_sparse_opts o = {.method = VB_TRANSIENT_NEWMARK,
                                  .duration_s = d.duration_s,
                                  .dt_s = d.dt_s,
                                  .beta = d.beta,
                                  .gamma = d.gamma,
                                  .alpha = d.alpha,
                                  .steps_per_period = d.steps_per_period,
                                  .n_out = 0,
                                  .out_dofs = NULL,
                                  .progress = {0}};
    return o;
}

static void run_free(ts_run *R)
{
    free(R->kept), free(R->ridx), free(R->midx), free(R->Mr);
    vb_sparse_factor_free(R->Mrr);
    vb_sparse_factor_free(R->Kmm);
    for (int k = 0; k < N_SLOTS; k++)
        vb_sparse_factor_free(R->S[k]);
    vb_csc_sum_free(&R->sum);
    free(R->f), free(R->f0), free(R->xt), free(R->vt), free(R->rhs), free(R->q), free(R->y);
    free(R->wr), free(R->wm), free(R->out), free(R->xo), free(R->vo), free(R->ao);
}

static int check_params(const vb_transient_sparse_opts *o, vb_error *err)
{
    if (!(isfinite(o->duration_s) && o->duration_s > 0))
        return vb_error_set(err, VB_ERANGE, "the duration must be > 0 s");
    if (!(isfinite(o->dt_s) && o->dt_s > 0))
        return vb_error_set(err, VB_ERANGE, "the time step must be > 0 s");
    if (o->dt_s > o->duration_s)
        return vb_error_set(err, VB_ERANGE, "the time step %g s exceeds the duration %g s", o->dt_s,
                            o->duration_s);
    if (o->method != VB_TRANSIENT_NEWMARK && o->method != VB_TRANSIENT_HHT)
        return vb_error_set(err, VB_EUNSUPPORTED,
                            "sparse models are integrated by newmark or hht (method %s)",
                            vb_transient_method_name(o->method));
    if (o->method == VB_TRANSIENT_NEWMARK && !(o->gamma >= 0.5 && o->beta >= 0 && o->beta <= 0.5))
        return vb_error_set(err, VB_ERANGE, "Newmark needs gamma >= 1/2 and 0 <= beta <= 1/2");
    if (o->method == VB_TRANSIENT_NEWMARK && o->beta < o->gamma / 2)
        return vb_error_set(err, VB_EUNSUPPORTED,
                            "Newmark with beta = %g < gamma/2 is only conditionally stable, and "
                            "the sparse path has no highest-mode estimate to check dt against "
                            "(use beta >= gamma/2, or the dense path)",
                            o->beta);
    if (o->method == VB_TRANSIENT_HHT && !(o->alpha >= -1.0 / 3.0 && o->alpha <= 0))
        return vb_error_set(err, VB_ERANGE, "HHT needs -1/3 <= alpha <= 0");
    return VB_OK;
}

/* The harmonic-load rule of vb_transient_opts.steps_per_period. */
static int check_loads(const vb_loads *loads, const vb_transient_sparse_opts *o, double h,
                       vb_error *err)
{
    double spp = o->steps_per_period;
    for (size_t k = 0; spp > 0 && k < loads->n; k++) {
        const vb_load *l = &loads->load[k];
        if ((l->kind == VB_LOAD_HARMONIC || l->kind == VB_LOAD_UNBALANCE) &&
            l->freq_hz * h * spp > 1.0)
            return vb_error_set(err, VB_ERANGE,
                                "step too large for the requested accuracy: a %g Hz load needs "
                                "dt <= %g s (%g steps per period)",
                                l->freq_hz, 1.0 / (l->freq_hz * spp), spp);
    }
    return VB_OK;
}

/* The block of symmetric a on the kept indices idx (k of them), factored. */
static int factor_block(const vb_csc *a, const long *map, size_t k, vb_sparse_factor **out,
                        const char *what, vb_error *err)
{
    size_t nt = 0;
    int64_t *r = vb_malloc((a->nnz ? a->nnz : 1) * sizeof *r);
    int64_t *c = vb_malloc((a->nnz ? a->nnz : 1) * sizeof *c);
    double *v = vb_malloc((a->nnz ? a->nnz : 1) * sizeof *v);
    vb_csc *b = NULL;
    int st = r && c && v ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t j = 0; st == VB_OK && j < a->n_cols; j++)
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
            long i2 = map[a->rowind[p]], j2 = map[j];
            if (i2 >= 0 && j2 >= 0) r[nt] = i2, c[nt] = j2, v[nt++] = a->values[p];
        }
    if (st == VB_OK) st = vb_csc_from_triplets(k, k, 1, nt, r, c, v, &b, err);
    free(r), free(c), free(v);
    if (st == VB_OK) st = vb_sparse_factor_create(b, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, out, err);
    vb_csc_free(b);
    if (st == VB_ENOTPOSDEF || st == VB_ESINGULAR)
        vb_error_set(err, st, "%s", what);
    return st;
}

/* Which DOFs carry mass; the index maps; the blocks M_rr and K_mm factored. */
static int split_dofs(ts_run *R, vb_error *err)
{
    const vb_sparse_system *s = R->sys;
    size_t n = R->n;
    char *mass = vb_calloc(n ? n : 1, 1);
    long *map = vb_malloc((n ? n : 1) * sizeof *map);
    R->ridx = vb_malloc((n ? n : 1) * sizeof *R->ridx);
    R->midx = vb_malloc((n ? n : 1) * sizeof *R->midx);
    int st = mass && map && R->ridx && R->midx ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t j = 0; st == VB_OK && j < n; j++)
        for (int64_t p = s->M->colptr[j]; p < s->M->colptr[j + 1]; p++)
            if (s->M->values[p] != 0) mass[j] = mass[s->M->rowind[p]] = 1;
    for (size_t i = 0; st == VB_OK && i < n; i++) {
        if (mass[i])
            map[i] = (long)R->nr, R->ridx[R->nr++] = (long)i;
        else
            map[i] = -1, R->midx[R->nm++] = (long)i;
    }
    if (st == VB_OK && R->nr == 0)
        st = vb_error_set(err, VB_EMODEL, "the model has no mass: nothing to integrate");
    if (st == VB_OK)
        st = factor_block(s->M, map, R->nr, &R->Mrr,
                          "the mass matrix is not positive definite on the DOFs with mass", err);
    for (size_t i = 0; st == VB_OK && i < n; i++)
        map[i] = -1;
    for (size_t k = 0; st == VB_OK && k < R->nm; k++)
        map[R->midx[k]] = (long)k;
    if (st == VB_OK && R->nm > 0)
        st = factor_block(s->K, map, R->nm, &R->Kmm,
                          "the stiffness of the massless DOFs is singular: a massless DOF needs "
                          "a spring path to a DOF with mass or to the ground",
                          err);
    free(mass), free(map);
    return st;
}

static int alloc_vectors(ts_run *R, vb_error *err)
{
    size_t n = R->n ? R->n : 1;
    double **v[] = {&R->f, &R->f0, &R->xt, &R->vt, &R->rhs, &R->q, &R->y, &R->Mr};
    int ok = 1;
    for (size_t k = 0; k < sizeof v / sizeof v[0]; k++)
        ok = ok && (*v[k] = vb_util_zeros(n)) != NULL;
    R->wr = vb_util_zeros(R->nr ? R->nr : 1), R->wm = vb_util_zeros(R->nm ? R->nm : 1);
    return ok && R->wr && R->wm ? VB_OK : vb_error_set(err, VB_ENOMEM, "out of memory");
}

/* Model DOF → kept index, and the output DOFs. */
static int map_dofs(ts_run *R, vb_error *err)
{
    const vb_sparse_system *s = R->sys;
    size_t no = R->o->n_out ? R->o->n_out : 1;
    R->kept = vb_malloc((s->n_full ? s->n_full : 1) * sizeof *R->kept);
    R->out = vb_malloc(no * sizeof *R->out);
    R->xo = vb_util_zeros(no), R->vo = vb_util_zeros(no), R->ao = vb_util_zeros(no);
    if (!R->kept || !R->out || !R->xo || !R->vo || !R->ao)
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t d = 0; d < s->n_full; d++)
        R->kept[d] = -1;
    for (size_t i = 0; i < s->n; i++)
        R->kept[s->dof[i]] = (long)i;
    for (size_t k = 0; k < R->o->n_out; k++) {
        long d = R->o->out_dofs[k];
        if (d < 0 || (size_t)d >= s->n_full || R->kept[d] < 0)
            return vb_error_set(err, VB_EINVAL, "output DOF index %ld out of range", d);
        R->out[k] = R->kept[d];
    }
    return VB_OK;
}

/* f(t) on the piece through R->t_piece: forces on their DOFs − M r a_g. */
static void force(ts_run *R, double t, double *f)
{
    double ag = 0;
    memset(f, 0, R->n * sizeof *f);
    for (size_t k = 0; k < R->loads->n; k++) {
        const vb_load *l = &R->loads->load[k];
        double y = isnan(R->t_piece) ? vb_load_eval(l, t) : vb_load_eval_piece(l, t, R->t_piece);
        if (l->kind == VB_LOAD_GROUND)
            ag += y;
        else if (l->kind != VB_LOAD_IMPULSE && R->kept[l->dof] >= 0)
            f[R->kept[l->dof]] += y;
    }
    if (ag == 0) return;
    for (size_t i = 0; i < R->n; i++)
        f[i] -= R->Mr[i] * ag;
}

/* y_m = K_mm⁻¹(g_m − K_mr y_r): the massless DOFs on their constraint (g NULL: 0). */
static int project(ts_run *R, double *y, const double *g, vb_error *err)
{
    if (R->nm == 0) return VB_OK;
    for (size_t k = 0; k < R->nm; k++)
        y[R->midx[k]] = 0;
    vb_csc_matvec(R->sys->K, y, R->q);
    for (size_t k = 0; k < R->nm; k++)
        R->wm[k] = (g ? g[R->midx[k]] : 0) - R->q[R->midx[k]];
    int st = vb_sparse_factor_solve(R->Kmm, 1, R->wm, R->wm, err);
    for (size_t k = 0; st == VB_OK && k < R->nm; k++)
        y[R->midx[k]] = R->wm[k];
    return st;
}

/* a = M⁻¹(f(t) − C v − K x) on the DOFs with mass, the massless ones projected. */
static int accel(ts_run *R, double t, const double *x, const double *v, double *a, vb_error *err)
{
    force(R, t, R->f);
    vb_csc_matvec(R->sys->K, x, R->q);
    for (size_t i = 0; i < R->n; i++)
        R->y[i] = R->f[i] - R->q[i];
    if (R->sys->C) {
        vb_csc_matvec(R->sys->C, v, R->q);
        for (size_t i = 0; i < R->n; i++)
            R->y[i] -= R->q[i];
    }
    for (size_t k = 0; k < R->nr; k++)
        R->wr[k] = R->y[R->ridx[k]];
    int st = vb_sparse_factor_solve(R->Mrr, 1, R->wr, R->wr, err);
    memset(a, 0, R->n * sizeof *a);
    for (size_t k = 0; st == VB_OK && k < R->nr; k++)
        a[R->ridx[k]] = R->wr[k];
    return st ? st : project(R, a, NULL, err);
}

/* Velocity jumps of the impulses with t0 in [ta, tb): Δv_r = M_rr⁻¹ Tᵀp (an
 * impulse on a massless DOF reaches the others through −K_rm K_mm⁻¹). */
static int impulses(ts_run *R, double ta, double tb, double *v, vb_error *err)
{
    size_t count = 0;
    double *p = R->y;
    memset(p, 0, R->n * sizeof *p);
    for (size_t k = 0; k < R->loads->n; k++) {
        const vb_load *l = &R->loads->load[k];
        if (l->kind != VB_LOAD_IMPULSE || l->t0_s < ta || l->t0_s >= tb || R->kept[l->dof] < 0)
            continue;
        p[R->kept[l->dof]] += l->amplitude, count++;
    }
    if (!count) return VB_OK;
    int st = VB_OK;
    if (R->nm > 0) { /* p_r += −K_rm K_mm⁻¹ p_m */
        for (size_t k = 0; k < R->nm; k++)
            R->wm[k] = p[R->midx[k]];
        if ((st = vb_sparse_factor_solve(R->Kmm, 1, R->wm, R->wm, err))) return st;
        memset(R->xt, 0, R->n * sizeof *R->xt);
        for (size_t k = 0; k < R->nm; k++)
            R->xt[R->midx[k]] = R->wm[k];
        vb_csc_matvec(R->sys->K, R->xt, R->q);
        for (size_t i = 0; i < R->n; i++)
            p[i] -= R->q[i];
    }
    for (size_t k = 0; k < R->nr; k++)
        R->wr[k] = p[R->ridx[k]];
    if ((st = vb_sparse_factor_solve(R->Mrr, 1, R->wr, R->wr, err))) return st;
    for (size_t k = 0; k < R->nr; k++)
        v[R->ridx[k]] += R->wr[k];
    return project(R, v, NULL, err);
}

/* S(h) into slot k: M + (1+α)(γh C + βh² K), Cholesky, else LDLᵀ. */
static int factor_slot(ts_run *R, double h, int k, vb_error *err)
{
    double c[3] = {1.0, (1 + R->al) * R->ga * h, (1 + R->al) * R->be * h * h};
    vb_csc *S = R->sum.pat;
    vb_csc_sum_values(&R->sum, c, S->values);
    R->hs[k] = NAN;
    int st;
    if (R->S[k]) {
        st = vb_sparse_factor_refactor(R->S[k], S, 0.0, NULL, err);
    } else {
        st = vb_sparse_factor_create(S, 0.0, NULL, VB_SPARSE_FACTOR_CHOLESKY, &R->S[k], err);
        if (st == VB_ENOTPOSDEF)
            st = vb_sparse_factor_create(S, 0.0, NULL, VB_SPARSE_FACTOR_LDL, &R->S[k], err);
    }
    if (st == VB_ENOTPOSDEF && R->S[k]) { /* a refactor of a Cholesky slot: start it again */
        vb_sparse_factor_free(R->S[k]);
        R->S[k] = NULL;
        st = vb_sparse_factor_create(S, 0.0, NULL, VB_SPARSE_FACTOR_LDL, &R->S[k], err);
    }
    if (st == VB_ESINGULAR || st == VB_ENOTPOSDEF)
        return vb_error_set(err, VB_ESINGULAR,
                            "the Newmark iteration matrix is singular (dt %g s)", h);
    if (st == VB_OK) R->hs[k] = h;
    return st;
}

static int same_h(const ts_run *R, double h1, double h2)
{
    return fabs(h1 - h2) <= 16 * DBL_EPSILON * R->o->duration_s;
}

static int slot(ts_run *R, double h, int *k, vb_error *err)
{
    for (int i = 0; i < N_SLOTS; i++)
        if (same_h(R, R->hs[i], h)) {
            *k = i;
            return VB_OK;
        }
    *k = (int)R->next_slot;
    R->next_slot = R->next_slot + 1 < N_SLOTS ? R->next_slot + 1 : 1;
    return factor_slot(R, h, *k, err);
}

/* rhs += c (C v + K x). */
static void add_internal(ts_run *R, double c, const double *x, const double *v)
{
    if (R->sys->C) {
        vb_csc_matvec(R->sys->C, v, R->q);
        for (size_t i = 0; i < R->n; i++)
            R->rhs[i] += c * R->q[i];
    }
    vb_csc_matvec(R->sys->K, x, R->q);
    for (size_t i = 0; i < R->n; i++)
        R->rhs[i] += c * R->q[i];
}

/* One Newmark/HHT step t → t + h (as nm_step in transient_newmark.c). */
static int step(ts_run *R, double t, double h, double *x, double *v, double *a, vb_error *err)
{
    size_t n = R->n;
    double al = R->al, be = R->be, ga = R->ga;
    int k = 0;
    int st = slot(R, h, &k, err);
    if (st) return st;
    if (R->at_corner || R->t_f0 != t) force(R, t, R->f0);
    force(R, t + h, R->f);
    for (size_t i = 0; i < n; i++) {
        R->xt[i] = x[i] + h * v[i] + h * h * (0.5 - be) * a[i];
        R->vt[i] = v[i] + h * (1 - ga) * a[i];
        R->rhs[i] = (1 + al) * R->f[i] - al * R->f0[i];
    }
    add_internal(R, -(1 + al), R->xt, R->vt);
    if (al != 0) add_internal(R, al, x, v);
    if ((st = vb_sparse_factor_solve(R->S[k], 1, R->rhs, R->rhs, err))) return st;
    for (size_t i = 0; i < n; i++) {
        a[i] = R->rhs[i];
        x[i] = R->xt[i] + be * h * h * a[i];
        v[i] = R->vt[i] + ga * h * a[i];
    }
    memcpy(R->f0, R->f, n * sizeof *R->f0);
    R->t_f0 = t + h;
    return VB_OK;
}

/* The end of the piece that starts at ta: the next corner in (ta, tb), else tb. */
static double piece_end(const ts_run *R, double ta, double tb)
{
    double eps = ON_SAMPLE_RTOL * R->h, te = vb_loads_next_corner(R->loads, ta + eps, tb - eps);
    return te < tb - eps ? te : tb;
}

static void set_piece(ts_run *R, double ta, double tb)
{
    R->t_piece = 0.5 * (ta + tb);
    R->t_break = fmax(tb, piece_end(R, ta, R->o->duration_s));
}

/* At a corner tc: impulses there and the acceleration a(tc⁺). */
static int corner(ts_run *R, double tc, double *x, double *v, double *a, vb_error *err)
{
    double eps = ON_SAMPLE_RTOL * R->h;
    int st = impulses(R, tc - eps, tc + eps, v, err);
    set_piece(R, tc, piece_end(R, tc, tc + R->h));
    R->at_corner = 1;
    return st ? st : accel(R, tc, x, v, a, err);
}

static int is_corner(const ts_run *R, double t)
{
    double eps = ON_SAMPLE_RTOL * R->h;
    return vb_loads_next_corner(R->loads, t - eps, t + eps) < t + eps;
}

/* The output step t → t + h in pieces between the corners of the loads. */
static int one_step(ts_run *R, double t, double *x, double *v, double *a, vb_error *err)
{
    double t1 = t + R->h, tc = t;
    for (;;) {
        double te = piece_end(R, tc, t1);
        set_piece(R, tc, te);
        int st = step(R, tc, tc == t && te == t1 ? R->h : te - tc, x, v, a, err);
        R->at_corner = 0;
        if (st) return st;
        if (te == t1) break;
        if ((st = corner(R, te, x, v, a, err))) return st;
        tc = te;
    }
    return is_corner(R, t1) ? corner(R, t1, x, v, a, err) : VB_OK;
}

static int emit(ts_run *R, double t, const double *x, const double *v, const double *a,
                vb_transient_sink sink, void *user)
{
    size_t no = R->o->n_out;
    if (no == 0) return sink(user, t, R->n, x, v, a);
    for (size_t k = 0; k < no; k++)
        R->xo[k] = x[R->out[k]], R->vo[k] = v[R->out[k]], R->ao[k] = a[R->out[k]];
    return sink(user, t, no, R->xo, R->vo, R->ao);
}

/* Initial x, v at the DOFs with mass from the loads' initial conditions. */
static int initial_state(ts_run *R, double *x, double *v, vb_error *err)
{
    for (size_t k = 0; k < R->loads->n_initial; k++) {
        const vb_initial *ic = &R->loads->initial[k];
        long i = ic->dof >= 0 && (size_t)ic->dof < R->sys->n_full ? R->kept[ic->dof] : -1;
        int massless = 0;
        for (size_t m = 0; i >= 0 && m < R->nm; m++)
            massless = massless || R->midx[m] == i;
        if (i < 0 || massless) {
            vb_error_set(err, VB_EMODEL,
                         "initial conditions need a DOF with mass (a massless DOF follows "
                         "its neighbours)");
            vb_error_locate(err, NULL, ic->line, 0, "initial");
            return VB_EMODEL;
        }
        x[i] += ic->x;
        v[i] += ic->v;
    }
    return VB_OK;
}

static int integrate(ts_run *R, size_t steps, double *x, double *v, double *a,
                     vb_transient_sink sink, void *user, vb_error *err)
{
    double h = R->h, eps = ON_SAMPLE_RTOL * h;
    int st = initial_state(R, x, v, err);
    if (st == VB_OK) st = impulses(R, -eps, eps, v, err);
    if (st == VB_OK) {
        set_piece(R, 0, piece_end(R, 0, h));
        R->at_corner = 1;
        force(R, 0, R->f0);
        st = project(R, x, R->f0, err);
    }
    if (st == VB_OK) st = project(R, v, NULL, err);
    if (st == VB_OK) st = factor_slot(R, h, 0, err);
    if (st == VB_OK) st = accel(R, 0, x, v, a, err);
    if (st == VB_OK) st = emit(R, 0.0, x, v, a, sink, user);
    size_t every = steps / 200 ? steps / 200 : 1;
    for (size_t k = 1; st == VB_OK && k <= steps; k++) {
        double t = (double)(k - 1) * h, t1 = (double)k * h;
        if ((st = one_step(R, t, x, v, a, err))) break;
        st = emit(R, t1, x, v, a, sink, user);
        if (R->o->progress.fn && (k % every == 0 || k == steps))
            R->o->progress.fn(R->o->progress.user, (double)k, (double)steps);
    }
    return st;
}

int vb_transient_sparse_solve(const vb_sparse_system *sys, const vb_loads *loads,
                              const vb_transient_sparse_opts *opts, vb_transient_sink sink,
                              void *user, vb_error *err)
{
    vb_transient_sparse_opts o = opts ? *opts : vb_transient_sparse_opts_default();
    vb_loads none;
    vb_loads_init(&none);
    if (!loads) loads = &none;
    int st = check_params(&o, err);
    if (st) return st;
    if (sys->n_zeta_modal > 0) /* never integrate as if undamped */
        return vb_error_set(err, VB_EUNSUPPORTED,
                            "modal damping ratios are not a sparse damping matrix: sparse time "
                            "integration needs element dampers or Rayleigh damping (or the dense "
                            "path)");
    size_t steps = (size_t)ceil(o.duration_s / o.dt_s * (1 - 1e-12));
    ts_run R;
    memset(&R, 0, sizeof R);
    R.sys = sys, R.loads = loads, R.o = &o, R.n = sys->n;
    R.h = o.duration_s / (double)steps;
    R.t_piece = NAN, R.t_f0 = NAN, R.next_slot = 1;
    for (int k = 0; k < N_SLOTS; k++)
        R.hs[k] = NAN;
    if (o.method == VB_TRANSIENT_HHT)
        R.al = o.alpha, R.be = (1 - o.alpha) * (1 - o.alpha) / 4, R.ga = 0.5 - o.alpha;
    else
        R.al = 0, R.be = o.beta, R.ga = o.gamma;
    if ((st = check_loads(loads, &o, R.h, err))) return st;
    const vb_csc *terms[3] = {sys->M, sys->C, sys->K};
    st = map_dofs(&R, err);
    if (st == VB_OK) st = split_dofs(&R, err);
    if (st == VB_OK) st = alloc_vectors(&R, err);
    if (st == VB_OK) vb_csc_matvec(sys->M, sys->r, R.Mr);
    if (st == VB_OK) st = vb_csc_sum_init(&R.sum, 3, terms, 0, err);
    double *x = vb_util_zeros(R.n ? R.n : 1), *v = vb_util_zeros(R.n ? R.n : 1);
    double *a = vb_util_zeros(R.n ? R.n : 1);
    if (st == VB_OK && (!x || !v || !a)) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    if (st == VB_OK) st = integrate(&R, steps, x, v, a, sink, user, err);
    free(x), free(v), free(a);
    run_free(&R);
    return st;
}
