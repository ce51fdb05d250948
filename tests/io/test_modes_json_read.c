/*
 * test_modes_json_read.c: the identified-modes JSON reader
 * (vibra/io/modes_json_io.h) and the point map (vibra/io/point_map.h):
 * round trip through the OMA writer, every schema error with its line and
 * key, and fault injection.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vibra/vibra.h"

static const char *good =
    "{\n"
    "  \"method\": \"lscf\",\n"
    "  \"band_hz\": [1.5, 40],\n"
    "  \"dofs\": [\"1+Z\", \"2+Z\", \"3-X\"],\n"
    "  \"modes\": [\n"
    "    {\"freq_hz\": 5.2138, \"zeta\": 0.0129, \"mpc\": 0.998, \"mpd_deg\": 1.25,\n"
    "     \"shape\": [{\"dof\": \"3-X\", \"re\": 1, \"im\": 0},\n"
    "               {\"dof\": \"1+Z\", \"re\": 0.385, \"im\": -0.0021},\n"
    "               {\"dof\": \"2+Z\", \"re\": 0.75}]},\n"
    "    {\"freq_hz\": 11.94,\n"
    "     \"shape\": [{\"dof\": \"1+Z\", \"re\": -0.786, \"im\": 0.01}]}\n"
    "  ],\n"
    "  \"stabilisation\": {\"orders\": []},\n"
    "  \"auto_mac\": [[1, 0.07], [0.07, 1]],\n"
    "  \"fit_error\": [{\"dof\": \"1+Z\", \"ref\": \"1+Z\", \"rel_error\": 0.01}]\n"
    "}\n";

Test(modes_json, reads_the_contract)
{
    char *path = write_temp(good, ".json");
    vb_id_modes m;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_id_modes_read(path, &m, &err), 0, "%s", err.message);
    cr_assert_str_eq(m.method, "lscf");
    check_close(m.band_hz[0], 1.5, 0, 0);
    check_close(m.band_hz[1], 40, 0, 0);
    cr_assert_eq(m.n_dofs, 3);
    cr_assert_str_eq(m.dofs[2], "3-X");
    cr_assert_eq(m.n_modes, 2);
    check_close(m.mode[0].freq_hz, 5.2138, 0, 0);
    check_close(m.mode[0].zeta, 0.0129, 0, 0);
    check_close(m.mode[0].mpd_deg, 1.25, 0, 0);
    check_close(m.mode[0].shape_re[0], 0.385, 0, 0);
    check_close(m.mode[0].shape_im[0], -0.0021, 0, 0);
    check_close(m.mode[0].shape_re[2], 1, 0, 0);
    check_close(m.mode[0].shape_im[1], 0, 0, 0); /* im defaults to 0 */
    cr_assert(isnan(m.mode[1].zeta) && isnan(m.mode[1].mpc));
    check_close(m.mode[1].shape_re[1], 0, 0, 0); /* left out: zero */
    vb_id_modes_free(&m);
    remove(path);
    free(path);
}

/* The OMA writer's JSON reads back to the same numbers (17 digits). */
Test(modes_json, round_trip_of_the_oma_writer)
{
    vb_signal *sig = NULL;
    vb_error err;
    cr_assert_eq(vb_signal_create(8192, 3, 64.0, &sig, &err), 0);
    unsigned long long st = 2024;
    for (size_t t = 0; t < 8192; t++) {
        double a = test_rand(&st) - 0.5, ph = 6.2831853 * 7.3 * (double)t / 64.0;
        sig->data[t] = sin(ph) + 0.1 * a;
        sig->data[8192 + t] = -0.43 * sin(ph) + 0.1 * (test_rand(&st) - 0.5);
        sig->data[2 * 8192 + t] = 0.71 * sin(ph) + 0.1 * (test_rand(&st) - 0.5);
    }
    vb_oma_opts o = vb_oma_opts_default();
    o.method = VB_OMA_FDD;
    o.nfft = 512;
    o.n_modes_max = 1;
    vb_oma_result r;
    cr_assert_eq(vb_oma_identify(sig, &o, &r, &err), 0, "%s", err.message);
    char *path = write_temp("", ".json");
    FILE *f = fopen(path, "w");
    cr_assert_eq(vb_oma_write_json(f, sig, &o, &r), 0);
    fclose(f);
    vb_id_modes m;
    cr_assert_eq(vb_id_modes_read(path, &m, &err), 0, "%s", err.message);
    cr_assert_str_eq(m.method, "fdd");
    cr_assert_eq(m.n_modes, r.n_modes);
    cr_assert_eq(m.n_dofs, 3);
    cr_assert_str_eq(m.dofs[1], "ch2");
    check_close(m.mode[0].freq_hz, r.mode[0].freq_hz, 0, 0);
    check_close(m.mode[0].freq_hz, 7.3, 0.01, 0);
    for (size_t c = 0; c < 3; c++) {
        check_close(m.mode[0].shape_re[c], r.mode[0].shape_re[c], 0, 0);
        check_close(m.mode[0].shape_im[c], r.mode[0].shape_im[c], 0, 0);
    }
    vb_id_modes_free(&m);
    vb_oma_result_free(&r);
    vb_signal_free(sig);
    remove(path);
    free(path);
}

typedef struct bad_case {
    const char *text, *want, *key;
    long line;
} bad_case;

Test(modes_json, refuses_other_shapes_with_line_and_key)
{
    static const bad_case cases[] = {
        /* vibra modes --format json is not an identified-modes file */
        {"{\"model\": \"x\", \"dofs\": [{\"name\": \"a\", \"kind\": \"translation\"}],\n"
         " \"modes\": []}\n",
         "not an identified-modes file", "dofs", 1},
        {"[1, 2]\n", "not a JSON object", "", 1},
        {"{\"modes\": []}\n", "not an identified-modes file", "dofs", 1},
        {"{\"dofs\": [\"a\", \"b\"],\n \"modes\": [{\"freq_hz\": 3,\n  \"shape\": [{\"dof\": \"c\", "
         "\"re\": 1}]}]}\n",
         "not in the dofs list", "modes[1].shape[1].dof", 3},
        {"{\"dofs\": [\"a\", \"b\"], \"modes\": [{\"freq_hz\": -3, \"shape\": []}]}\n", "> 0",
         "modes[1].freq_hz", 1},
        {"{\"dofs\": [\"a\", \"b\"], \"modes\": [{\"freq_hz\": 3, \"shape\": [], \"zetta\": 1}]}\n",
         "did you mean 'zeta'", "modes[1].zetta", 1},
        {"{\"dofs\": [\"a\", \"a\"], \"modes\": []}\n", "twice", "dofs[2]", 1},
        {"{\"dofs\": [\"a\", \"b\"], \"modes\": [{\"freq_hz\": 3,\n \"shape\": [{\"dof\": \"a\", "
         "\"re\": \"x\"}]}]}\n",
         "not a finite number", "modes[1].shape[1].re", 2},
        {"{\"dofs\": [\"a\", \"b\"], \"modes\": [{\"freq_hz\": 3, \"shape\": [{\"dof\": \"a\", "
         "\"re\": 1}, {\"dof\": \"a\", \"re\": 2}]}]}\n",
         "twice", "modes[1].shape[2].dof", 1},
        {"{\"dofs\": [\"a\"], \"modes\": [], \"extra\": 1}\n", "unknown key 'extra'", "extra", 1},
        {"{\"dofs\": [\"a\"], \"modes\": [\n", "", "", 0}, /* syntax */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *path = write_temp(cases[i].text, ".json");
        vb_id_modes m;
        vb_error err;
        vb_error_clear(&err);
        int s = vb_id_modes_read(path, &m, &err);
        cr_assert(s == VB_EMODEL || s == VB_EPARSE, "case %zu: status %d", i, s);
        cr_assert(strstr(err.message, cases[i].want), "case %zu: '%s' lacks '%s'", i, err.message,
                  cases[i].want);
        cr_assert_str_eq(err.file, path, "case %zu", i);
        if (cases[i].key[0]) cr_assert_str_eq(err.key, cases[i].key, "case %zu", i);
        if (cases[i].line) cr_assert_eq(err.line, cases[i].line, "case %zu: line %ld", i, err.line);
        cr_assert_eq(m.n_modes, 0);
        remove(path);
        free(path);
    }
    vb_id_modes m;
    vb_error err;
    cr_assert_eq(vb_id_modes_read("/nonexistent/modes.json", &m, &err), VB_EIO);
}

Test(modes_json, fault_injection)
{
    char *path = write_temp(good, ".json");
    for (long n = 1; n < 200; n++) {
        vb_id_modes m;
        vb_error err;
        vb_alloc_fail_at(n, 0);
        int s = vb_id_modes_read(path, &m, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (s == VB_OK) {
            vb_id_modes_free(&m);
            if (!failed) break;
            continue;
        }
        cr_assert_eq(s, VB_ENOMEM, "allocation %ld: %d %s", n, s, err.message);
    }
    remove(path);
    free(path);
}

static vb_model *three_dofs(void)
{
    vb_model *model = vb_model_create("m");
    const char *names[3] = {"floor1", "floor2", "roof"};
    for (int i = 0; i < 3; i++)
        cr_assert_eq(vb_model_add_dof(model, names[i], VB_DOF_TRANSLATION, 1.0, 0, NULL, NULL), 0);
    return model;
}

Test(point_map, reads_signs_and_refuses_unknown_dofs)
{
    vb_model *model = three_dofs();
    char *path = write_temp("map:\n  - {dof: \"1+Z\", model: floor1}\n"
                            "  - {dof: \"2-Z\", model: roof, sign: -1}\n",
                            ".yaml");
    vb_point_map map;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_point_map_read(path, model, &map, &err), 0, "%s", err.message);
    cr_assert_eq(map.n, 2);
    cr_assert_str_eq(map.entry[1].dof, "2-Z");
    cr_assert_eq(map.entry[1].model_dof, 2);
    check_close(map.entry[0].sign, 1, 0, 0);
    check_close(map.entry[1].sign, -1, 0, 0);
    cr_assert_eq(map.entry[1].line, 3);
    vb_point_map_free(&map);
    remove(path);
    free(path);
    static const bad_case cases[] = {
        {"map:\n  - {dof: a, model: flor2}\n", "did you mean 'floor2'", "map[1].model", 2},
        {"map:\n  - {dof: a, model: basement}\n", "no DOF 'basement'", "map[1].model", 2},
        {"map:\n  - {dof: a, model: roof, sign: 2}\n", "1 or -1", "map[1].sign", 2},
        {"map:\n  - {dof: a, model: roof}\n  - {dof: a, model: floor1}\n", "mapped twice",
         "map[2]", 3},
        {"map:\n  - {dof: a, model: roof}\n  - {dof: b, model: roof}\n", "mapped twice", "map[2]",
         3},
        {"map:\n  - {dof: a, modle: roof}\n", "did you mean 'model'", "map[1].modle", 2},
        {"map:\n  - {dof: a}\n", "missing key", "map[1].model", 2},
        {"map: []\n", "no entries", "map", 1},
        {"points: []\n", "unknown key", "points", 1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *p = write_temp(cases[i].text, ".yaml");
        vb_error_clear(&err);
        int s = vb_point_map_read(p, model, &map, &err);
        cr_assert_eq(s, VB_EMODEL, "case %zu: status %d %s", i, s, err.message);
        cr_assert(strstr(err.message, cases[i].want), "case %zu: '%s' lacks '%s'", i, err.message,
                  cases[i].want);
        cr_assert_str_eq(err.key, cases[i].key, "case %zu: key '%s'", i, err.key);
        cr_assert_eq(err.line, cases[i].line, "case %zu: line %ld", i, err.line);
        cr_assert_eq(map.n, 0);
        remove(p);
        free(p);
    }
    vb_model_free(model);
}
