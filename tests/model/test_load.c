/*
 * test_load.c: load shapes, tables, the mapping to retained DOFs, and the
 * `loads:` / `initial:` reader with its error cases.
 *
 * Shapes are checked at hand-picked times against their defining formulas;
 * the Tᵀ mapping against a load on a massless node, whose whole force must
 * reach the retained DOFs (Σ f conserved for a chain).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "base/util_internal.h"
#include "vibra/model/load.h"
#include "vibra/io/load_io.h"
#include "vibra/io/model_io.h"

static vb_load make(vb_load_kind kind)
{
    vb_load l;
    memset(&l, 0, sizeof l);
    l.kind = kind;
    return l;
}

Test(load, shapes)
{
    vb_load h = make(VB_LOAD_HARMONIC);
    h.amplitude = 2.5, h.freq_hz = 1.7, h.phase_rad = 0.3;
    check_close(vb_load_eval(&h, 0.41), 2.5 * sin(2 * VB_PI * 1.7 * 0.41 + 0.3), 1e-15, 0);
    vb_load s = make(VB_LOAD_STEP);
    s.amplitude = 500, s.t0_s = 1;
    check_close(vb_load_eval(&s, 0.999), 0, 0, 0);
    check_close(vb_load_eval(&s, 1.0), 500, 0, 0);
    vb_load r = make(VB_LOAD_RAMP);
    r.rate = 100, r.t0_s = 0.5, r.t1_s = 2;
    check_close(vb_load_eval(&r, 0.2), 0, 0, 0);
    check_close(vb_load_eval(&r, 1.25), 75, 1e-15, 0);
    check_close(vb_load_eval(&r, 7), 150, 1e-15, 0);
    vb_load p = make(VB_LOAD_PULSE);
    p.amplitude = 1e3, p.duration_s = 0.05, p.t0_s = 0.1;
    p.shape = VB_PULSE_HALF_SINE;
    check_close(vb_load_eval(&p, 0.125), 1e3, 1e-15, 0);
    check_close(vb_load_eval(&p, 0.11), 1e3 * sin(VB_PI * 0.2), 1e-12, 0);
    check_close(vb_load_eval(&p, 0.2), 0, 0, 0);
    p.shape = VB_PULSE_TRIANGULAR;
    check_close(vb_load_eval(&p, 0.1125), 500, 1e-12, 0);
    p.shape = VB_PULSE_RECTANGULAR;
    check_close(vb_load_eval(&p, 0.149), 1e3, 0, 0);
    check_close(vb_load_eval(&p, 0.09), 0, 0, 0);
}

Test(load, table_linear_between_samples_zero_outside)
{
    double t[] = {0.0, 0.5, 2.0}, v[] = {1.0, 3.0, -3.0};
    vb_load l = make(VB_LOAD_TABLE);
    l.n_samples = 3, l.t_s = t, l.value = v;
    check_close(vb_load_eval(&l, 0.25), 2.0, 1e-15, 0);
    check_close(vb_load_eval(&l, 0.5), 3.0, 0, 0);
    check_close(vb_load_eval(&l, 1.25), 0.0, 0, 1e-15);
    check_close(vb_load_eval(&l, 2.0), -3.0, 0, 0);
    check_close(vb_load_eval(&l, 2.01), 0.0, 0, 0);
    vb_loads ls;
    vb_loads_init(&ls);
    double bad_t[] = {0.0, 0.5, 0.5};
    l.t_s = bad_t;
    vb_error e;
    cr_assert_eq(vb_loads_add(&ls, &l, &e), VB_EINVAL);
    vb_loads_free(&ls);
}

Test(load, issue9_corners_and_one_sided_values)
{
    /* corners of every kind in (t_a, t_b), and the limits from either side */
    vb_load s = make(VB_LOAD_STEP);
    s.amplitude = 2.385, s.t0_s = 0.0105;
    check_close(vb_load_next_corner(&s, 0, 0.01), 0.01, 0, 0);
    check_close(vb_load_next_corner(&s, 0.01, 0.02), 0.0105, 0, 0);
    check_close(vb_load_next_corner(&s, 0.0105, 0.02), 0.02, 0, 0); /* open interval */
    check_close(vb_load_eval_piece(&s, 0.0105, 0.005), 0, 0, 0);
    check_close(vb_load_eval_piece(&s, 0.0105, 0.015), 2.385, 0, 0);
    vb_load r = make(VB_LOAD_RAMP);
    r.rate = 3.7, r.t0_s = 0.1234, r.t1_s = 0.4567;
    check_close(vb_load_next_corner(&r, 0.2, 1), 0.4567, 0, 0);
    check_close(vb_load_eval_piece(&r, 0.5, 0.3), 3.7 * (0.5 - 0.1234), 1e-15, 0); /* continued */
    check_close(vb_load_eval_piece(&r, 0.4567, 0.5), 3.7 * (0.4567 - 0.1234), 1e-15, 0);
    vb_load p = make(VB_LOAD_PULSE);
    p.amplitude = 1.7, p.t0_s = 0.2345, p.duration_s = 0.3141, p.shape = VB_PULSE_TRIANGULAR;
    check_close(vb_load_next_corner(&p, 0.3, 1), 0.2345 + 0.3141 / 2, 1e-15, 0);
    check_close(vb_load_eval_piece(&p, 0.2345 + 0.3141 / 2, 0.5), 1.7, 1e-14, 0);
    p.shape = VB_PULSE_RECTANGULAR;
    check_close(vb_load_next_corner(&p, 0.3, 1), 0.2345 + 0.3141, 1e-15, 0);
    check_close(vb_load_eval_piece(&p, 0.5486, 0.5), 1.7, 0, 0);
    check_close(vb_load_eval_piece(&p, 0.5486, 0.6), 0, 0, 0);
    double t[] = {0.0333, 0.1717, 0.2571}, v[] = {0.5, 2.0, -1.0};
    vb_load tb = make(VB_LOAD_TABLE);
    tb.n_samples = 3, tb.t_s = t, tb.value = v;
    check_close(vb_load_next_corner(&tb, 0, 1), 0.0333, 0, 0);
    check_close(vb_load_next_corner(&tb, 0.0333, 1), 0.1717, 0, 0);
    check_close(vb_load_next_corner(&tb, 0.2, 0.25), 0.25, 0, 0);
    check_close(vb_load_next_corner(&tb, 0.2571, 1), 1, 0, 0);
    check_close(vb_load_eval_piece(&tb, 0.0333, 0.01), 0, 0, 0);
    check_close(vb_load_eval_piece(&tb, 0.2571, 0.2), -1.0, 1e-15, 0);
    check_close(vb_load_eval_piece(&tb, 0.2571, 0.3), 0, 0, 0);
    vb_load h = make(VB_LOAD_HARMONIC);
    h.amplitude = 1.1, h.freq_hz = 3.3;
    check_close(vb_load_next_corner(&h, 0, 1), 1, 0, 0);
    check_close(vb_load_eval_piece(&h, 0.41, 0.2), vb_load_eval(&h, 0.41), 0, 0);
}

static const char *chain =
    "masses:\n  - {dof: a, m: 2.0}\n  - {dof: b, m: 3.0}\n"
    "springs:\n  - {between: [ground, a], k: 100}\n  - {between: [a, mid], k: 50}\n"
    "  - {between: [mid, b], k: 50}\n";

Test(load, force_on_massless_node_reaches_retained_dofs)
{
    vb_model *m = NULL;
    cr_assert_eq(vb_model_parse_yaml(chain, strlen(chain), "chain", &m, NULL), VB_OK);
    vb_system sys;
    cr_assert_eq(vb_model_assemble(m, &sys, NULL), VB_OK);
    vb_loads ls;
    vb_loads_init(&ls);
    vb_load l = make(VB_LOAD_STEP);
    l.dof = vb_model_find_dof(m, "mid");
    l.amplitude = 7.0;
    cr_assert_eq(vb_loads_add(&ls, &l, NULL), VB_OK);
    double f[2], w[3];
    vb_loads_eval(&ls, &sys, 1.0, f, w);
    check_close(f[0] + f[1], 7.0, 1e-14, 0); /* equal springs: half each */
    check_close(f[0], 3.5, 1e-14, 0);
    vb_load g = make(VB_LOAD_GROUND);
    double t[] = {0, 10}, v[] = {2.0, 2.0};
    g.n_samples = 2, g.t_s = t, g.value = v;
    vb_loads_free(&ls);
    cr_assert_eq(vb_loads_add(&ls, &g, NULL), VB_OK);
    vb_loads_eval(&ls, &sys, 1.0, f, w);
    check_close(f[0], -4.0, 1e-15, 0); /* −m r a_g */
    check_close(f[1], -6.0, 1e-15, 0);
    vb_loads_free(&ls);
    vb_system_free(&sys);
    vb_model_free(m);
}

/* Write text to dir/name. */
static void put(const char *dir, const char *name, const char *text)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    fputs(text, f);
    fclose(f);
}

static int read_loads(const char *model_text, const char *csv, vb_loads *ls, vb_error *e)
{
    char dir[] = "/tmp/vibra-load-XXXXXX";
    cr_assert(mkdtemp(dir));
    put(dir, "force.csv", csv);
    put(dir, "m.yaml", model_text);
    char path[512];
    snprintf(path, sizeof path, "%s/m.yaml", dir);
    vb_model *m = NULL;
    int s = vb_model_read_yaml(path, &m, e);
    if (s == VB_OK) s = vb_loads_read_yaml(path, m, ls, e);
    vb_model_free(m);
    char p[600];
    snprintf(p, sizeof p, "%s/force.csv", dir), unlink(p);
    snprintf(p, sizeof p, "%s/m.yaml", dir), unlink(p);
    rmdir(dir);
    return s;
}

static const char *base = "masses:\n  - {dof: x, m: 5.0}\nsprings:\n  - {between: [ground, x], "
                          "k: 20}\n";

Test(load, yaml_every_kind_and_relative_table_path)
{
    char text[2048];
    snprintf(text, sizeof text,
             "%sloads:\n"
             "  - {dof: x, harmonic: {amplitude: 1.0e3, freq_hz: 2.0, phase_deg: 90}}\n"
             "  - {dof: x, step: {amplitude: 500, t0: 1.0}}\n"
             "  - {dof: x, ramp: {rate: 100, t0: 0, t1: 2}}\n"
             "  - {dof: x, impulse: {magnitude: 10, t0: 0}}\n"
             "  - {dof: x, pulse: {shape: triangular, amplitude: 1.0e3, duration: 0.05}}\n"
             "  - {dof: x, table: {file: force.csv, scale: 2}}\n"
             "  - {dof: x, unbalance: {me: 0.002, speed_rpm: 3000}}\n"
             "  - {ground_acceleration: {file: force.csv, scale: 9.81}}\n"
             "initial:\n  - {dof: x, x: 0.01, v: -0.5}\n",
             base);
    vb_loads ls;
    vb_error e;
    int s = read_loads(text, "t_s,force_N\n0,1\n1,3\n", &ls, &e);
    cr_assert_eq(s, VB_OK, "%s (line %ld)", e.message, e.line);
    cr_assert_eq(ls.n, 8);
    check_close(ls.load[0].phase_rad, VB_PI / 2, 1e-15, 0);
    check_close(vb_load_eval(&ls.load[5], 0.5), 4.0, 1e-15, 0);
    check_close(ls.load[6].amplitude, 0.002 * pow(2 * VB_PI * 50, 2), 1e-15, 0);
    check_close(ls.load[7].value[1], 3 * 9.81, 1e-15, 0);
    cr_assert_eq(ls.n_initial, 1);
    check_close(ls.initial[0].v, -0.5, 0, 0);
    vb_loads_free(&ls);
}

Test(load, yaml_errors_name_line_and_key)
{
    char text[1024];
    vb_loads ls;
    vb_error e;
    snprintf(text, sizeof text, "%sloads:\n  - {dof: y, step: {amplitude: 1}}\n", base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    cr_assert(strstr(e.message, "unknown DOF 'y'"), "%s", e.message);
    cr_assert_eq(e.line, 6);
    vb_loads_free(&ls);
    snprintf(text, sizeof text, "%sloads:\n  - {dof: x, table: {file: force.csv}}\n", base);
    cr_assert_eq(read_loads(text, "t_s,force_N\n0,1\n0.5,2\n0.4,3\n", &ls, &e), VB_EMODEL);
    cr_assert_eq(e.line, 4, "line %ld", e.line);
    cr_assert(strstr(e.file, "force.csv"));
    vb_loads_free(&ls);
    cr_assert_eq(read_loads(text, "0,1\n0.5,2x\n", &ls, &e), VB_EPARSE);
    cr_assert_eq(e.line, 2);
    vb_loads_free(&ls);
    snprintf(text, sizeof text, "%sloads:\n  - {dof: x, ramp: {rate: 1, t0: 2, t1: 1}}\n", base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EINVAL);
    cr_assert_eq(e.line, 6);
    vb_loads_free(&ls);
    snprintf(text, sizeof text, "%sloads:\n  - {dof: x, step: {amplitude: 1}, ramp: {rate: 1}}\n",
             base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    vb_loads_free(&ls);
    snprintf(text, sizeof text,
             "%sloads:\n  - {dof: x, pulse: {shape: square, amplitude: 1, "
             "duration: 1}}\n",
             base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    vb_loads_free(&ls);
}

Test(load, yaml_more_bad_entries)
{
    const char *rot = "masses:\n  - {dof: r, J: 2.0}\nsprings:\n  - {between: [ground, r], k: 5}\n";
    char text[1024];
    vb_loads ls;
    vb_error e;
    snprintf(text, sizeof text, "%sloads:\n  - {dof: r, unbalance: {me: 1, speed_rpm: 60}}\n", rot);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    cr_assert(strstr(e.message, "translational"), "%s", e.message);
    vb_loads_free(&ls);
    snprintf(text, sizeof text, "%sloads:\n  - {dof: x, ground_acceleration: {file: force.csv}}\n",
             base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    vb_loads_free(&ls);
    snprintf(text, sizeof text, "%sloads:\n  - {dof: x}\n", base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    cr_assert(strstr(e.message, "missing the load kind"), "%s", e.message);
    vb_loads_free(&ls);
    snprintf(text, sizeof text, "%sloads:\n  - {dof: x, step: {amplitude: 1, t9: 2}}\n", base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    cr_assert(strstr(e.key, "t9"), "%s", e.key);
    vb_loads_free(&ls);
    snprintf(text, sizeof text, "%sloads:\n  - {dof: x, table: {file: missing.csv}}\n", base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EIO);
    cr_assert(strstr(e.file, "missing.csv"), "%s", e.file);
    vb_loads_free(&ls);
    snprintf(text, sizeof text, "%sinitial:\n  - {dof: x, x: abc}\n", base);
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    cr_assert_eq(e.line, 6);
    vb_loads_free(&ls);
    snprintf(text, sizeof text,
             "%ssprings:\n  - {between: [x, mid], k: 1}\n  - {between: [mid, ground], k: 1}\n"
             "initial:\n  - {dof: mid, x: 1}\n",
             "masses:\n  - {dof: x, m: 5.0}\n");
    cr_assert_eq(read_loads(text, "0,1\n", &ls, &e), VB_EMODEL);
    cr_assert(strstr(e.message, "with mass"), "%s", e.message);
    vb_loads_free(&ls);
}
