/*
 * test_stab.c: stabilisation diagrams (stab.h): pole status against the
 * previous order and the selection rule, on diagrams built here with known
 * physical poles (slightly jittered from order to order) among seeded random
 * noise poles. The reference is the rule itself, applied by hand to the
 * constructed cases.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/ident/stab.h"

#define N_ORDERS 20
#define MAX_POLES 64

typedef struct diagram_in {
    size_t orders[N_ORDERS], n_per[N_ORDERS], n;
    double f[N_ORDERS * MAX_POLES], z[N_ORDERS * MAX_POLES];
    double vr[N_ORDERS * MAX_POLES * 3];
} diagram_in;

static double uniform(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / 16777216.0;
}

static void add(diagram_in *d, size_t i, double f, double z, const double v[3])
{
    d->f[d->n] = f;
    d->z[d->n] = z;
    memcpy(d->vr + 3 * d->n, v, 3 * sizeof(double));
    d->n_per[i]++;
    d->n++;
}

/* Orders 2, 4, ..., 40. Physical poles 10 Hz (zeta 2 %) and 25 Hz (1 %) from
 * order 6 on, jittered by 1e-4; a spurious pole at 17 Hz stable in frequency
 * and damping but with a random vector; 3 random noise poles per order. */
static void make(diagram_in *d)
{
    memset(d, 0, sizeof *d);
    unsigned s = 12345;
    const double v10[3] = {1, 0.5, -0.2}, v25[3] = {0.3, -1, 0.8};
    for (size_t i = 0; i < N_ORDERS; i++) {
        d->orders[i] = 2 * (i + 1);
        for (int k = 0; k < 3; k++) {
            const double v[3] = {uniform(&s) - 0.5, uniform(&s) - 0.5, uniform(&s) - 0.5};
            add(d, i, 1 + 49 * uniform(&s), 0.3 * uniform(&s) - 0.05, v);
        }
        if (d->orders[i] < 6) continue;
        double j = 1e-4 * (uniform(&s) - 0.5);
        add(d, i, 10 * (1 + j), 0.02 * (1 + j), v10);
        add(d, i, 25 * (1 - j), 0.01 * (1 + j), v25);
        const double vr[3] = {uniform(&s), uniform(&s) - 0.5, uniform(&s) - 0.5};
        add(d, i, 17 * (1 + j), 0.03, vr);
    }
}

Test(stab, physical_poles_are_stable_and_selected_noise_is_not)
{
    diagram_in in;
    make(&in);
    vb_stab_tol tol = vb_stab_tol_default();
    vb_stab_diagram d;
    vb_error err;
    cr_assert_eq(vb_stab_build(N_ORDERS, in.orders, in.n_per, in.f, in.z, 3, in.vr, NULL, &tol,
                               &d, &err),
                 VB_OK, "%s", err.message);
    cr_assert_eq(d.n_poles, in.n);
    size_t stable10 = 0, stable25 = 0, stable17 = 0;
    for (size_t p = 0; p < d.n_poles; p++) {
        const vb_stab_pole *q = &d.pole[p];
        if (q->zeta <= 0 || q->zeta >= tol.zeta_max) cr_assert_eq(q->status, VB_STAB_NEW);
        if (q->status != VB_STAB_STABLE) continue;
        if (fabs(q->freq_hz - 10) < 0.01) stable10++;
        if (fabs(q->freq_hz - 25) < 0.01) stable25++;
        if (fabs(q->freq_hz - 17) < 0.01) stable17++;
    }
    /* orders 6..40 hold the poles: 18 orders, the first of them NEW */
    cr_assert_eq(stable10, 17);
    cr_assert_eq(stable25, 17);
    cr_assert_lt(stable17, 5, "random vectors should rarely pass MAC 0.98: %zu", stable17);
    size_t n_sel, *sel;
    cr_assert_eq(vb_stab_select(&d, &tol, &n_sel, &sel, &err), VB_OK);
    cr_assert_eq(n_sel, 2, "selected %zu", n_sel);
    check_close(d.pole[sel[0]].freq_hz, 10, 1e-4, 0);
    check_close(d.pole[sel[1]].freq_hz, 25, 1e-4, 0);
    cr_assert_eq(d.pole[sel[0]].order, 40, "representative at the highest order");
    cr_assert_str_eq(vb_stab_status_name(d.pole[sel[0]].status), "stable");
    free(sel);
    vb_stab_diagram_free(&d);
}

Test(stab, without_vectors_frequency_and_damping_decide)
{
    diagram_in in;
    make(&in);
    vb_stab_tol tol = vb_stab_tol_default();
    vb_stab_diagram d;
    vb_error err;
    cr_assert_eq(vb_stab_build(N_ORDERS, in.orders, in.n_per, in.f, in.z, 0, NULL, NULL, &tol, &d,
                               &err),
                 VB_OK);
    size_t n_sel, *sel;
    cr_assert_eq(vb_stab_select(&d, &tol, &n_sel, &sel, &err), VB_OK);
    /* the 17 Hz pole is now stable too: three modes */
    cr_assert_eq(n_sel, 3, "selected %zu", n_sel);
    check_close(d.pole[sel[1]].freq_hz, 17, 1e-4, 0);
    free(sel);
    /* a stricter count than the orders that hold the poles selects none */
    tol.min_orders = 18;
    cr_assert_eq(vb_stab_select(&d, &tol, &n_sel, &sel, &err), VB_OK);
    cr_assert_eq(n_sel, 0);
    cr_assert_null(sel);
    vb_stab_diagram_free(&d);
}

Test(stab, status_follows_each_criterion)
{
    /* two orders, one pole each: vary the second */
    const size_t orders[] = {2, 4}, n_per[] = {1, 1};
    const double v1[] = {1, 0, 0, 1, 0, 0}, v2[] = {1, 0, 0, 0, 1, 0};
    struct { double f, z; const double *v; vb_stab_status want; } c[] = {
        {10.05, 0.0201, v1, VB_STAB_STABLE}, /* 0.5 % freq, 0.5 % damp, same vector */
        {10.2, 0.02, v1, VB_STAB_NEW},       /* 2 % in frequency */
        {10.05, 0.03, v1, VB_STAB_VEC},      /* damping off by 50 % */
        {10.05, 0.0201, v2, VB_STAB_DAMP},   /* orthogonal vector */
        {10.05, 0.03, v2, VB_STAB_FREQ},
        {10.0, -0.01, v1, VB_STAB_NEW},      /* unphysical */
    };
    vb_stab_tol tol = vb_stab_tol_default();
    for (size_t i = 0; i < sizeof c / sizeof *c; i++) {
        double f[] = {10, c[i].f}, z[] = {0.02, c[i].z}, vr[6];
        memcpy(vr, v1, 3 * sizeof(double));
        memcpy(vr + 3, c[i].v + 3, 3 * sizeof(double));
        vb_stab_diagram d;
        vb_error err;
        cr_assert_eq(vb_stab_build(2, orders, n_per, f, z, 3, vr, NULL, &tol, &d, &err), VB_OK);
        cr_assert_eq(d.pole[0].status, VB_STAB_NEW);
        cr_assert_eq(d.pole[1].status, c[i].want, "case %zu: %s", i,
                     vb_stab_status_name(d.pole[1].status));
        vb_stab_diagram_free(&d);
    }
}

Test(stab, bad_input_is_refused)
{
    const size_t orders[] = {4, 4}, n_per[] = {1, 1};
    double f[] = {10, 10}, z[] = {0.01, 0.01};
    vb_stab_tol tol = vb_stab_tol_default();
    vb_stab_diagram d;
    vb_error err;
    cr_assert_eq(vb_stab_build(2, orders, n_per, f, z, 0, NULL, NULL, &tol, &d, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "increase"));
    const size_t ok[] = {2, 4};
    f[1] = NAN;
    cr_assert_eq(vb_stab_build(2, ok, n_per, f, z, 0, NULL, NULL, &tol, &d, &err), VB_EINVAL);
    f[1] = 10;
    tol.freq_rel = 0;
    cr_assert_eq(vb_stab_build(2, ok, n_per, f, z, 0, NULL, NULL, &tol, &d, &err), VB_EINVAL);
}
