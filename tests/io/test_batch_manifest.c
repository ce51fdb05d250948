/*
 * test_batch_manifest.c: the manifest of `vibra batch` (vibra/io/batch_manifest.h):
 * shell-like option splitting, CSV and YAML manifests, ids, the seeded
 * generator against its published outputs, grid / LHS / Monte Carlo samples
 * by their defining properties, JSON paths, and allocation failures.
 *
 * Sources of the reference values: tests/data/README.md, "Batch manifests (issue 15)".
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "vibra/vibra.h"

static void split_is(const char *s, size_t n, const char *const *want)
{
    char **w = NULL;
    size_t k = 0;
    vb_error err;
    cr_assert_eq(vb_batch_split_options(s, &w, &k, &err), VB_OK, "%s: %s", s, err.message);
    cr_assert_eq(k, n, "%s: %zu words, want %zu", s, k, n);
    for (size_t i = 0; i < n; i++)
        cr_assert_str_eq(w[i], want[i], "%s: word %zu", s, i);
    vb_batch_args_free(w, k);
}

Test(batch_manifest, split_like_a_shell)
{
    split_is("", 0, NULL);
    split_is("  \t ", 0, NULL);
    split_is("--periods 0.1:2:3  --damping 0.02,0.05", 4,
             (const char *const[]){"--periods", "0.1:2:3", "--damping", "0.02,0.05"});
    split_is("--title 'two words' x", 3, (const char *const[]){"--title", "two words", "x"});
    split_is("\"a \\\"b\\\" \\\\ $c\"", 1, (const char *const[]){"a \"b\" \\ $c"});
    split_is("\"keep \\n\"", 1, (const char *const[]){"keep \\n"});
    split_is("a\\ b 'it'\\''s' \"\"", 3, (const char *const[]){"a b", "it's", ""});
    split_is("x'y'\"z\"", 1, (const char *const[]){"xyz"});
    split_is("*.csv $HOME ~", 3, (const char *const[]){"*.csv", "$HOME", "~"});
}

Test(batch_manifest, split_errors)
{
    const char *bad[] = {"'open", "\"open", "end\\", "a 'b"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char **w = (char **)1;
        size_t n = 7;
        vb_error err;
        vb_error_clear(&err);
        cr_assert_eq(vb_batch_split_options(bad[i], &w, &n, &err), VB_EPARSE, "%s", bad[i]);
        cr_assert_null(w);
        cr_assert_eq(n, 0);
        cr_assert(strlen(err.message) > 0);
    }
}

Test(batch_manifest, csv_tasks_and_paths)
{
    char *path = write_temp("id,command,input,options\r\n"
                            "r1,rspec,rec.at2,--periods 0.1:2:3\r\n"
                            "\n"
                            "\"q,1\",gm,/abs/rec.csv,\"--units \"\"g\"\"\"\n"
                            "n,sdof,,\"--m 2.385\n--k 10\"\n"
                            "s,levels,-,\n",
                            ".csv");
    vb_batch_manifest m;
    vb_error err;
    cr_assert_eq(vb_batch_manifest_read(path, &m, &err), VB_OK, "%s", err.message);
    cr_assert_eq(m.n_tasks, 4);
    const char *slash = strrchr(path, '/');
    char want[4096];
    snprintf(want, sizeof want, "%.*srec.at2", (int)(slash - path + 1), path);
    cr_assert_str_eq(m.tasks[0].input, want);
    cr_assert_eq(m.tasks[0].line, 2);
    cr_assert_eq(m.tasks[0].n_args, 2);
    cr_assert_str_eq(m.tasks[1].id, "q,1");
    cr_assert_str_eq(m.tasks[1].input, "/abs/rec.csv");
    cr_assert_str_eq(m.tasks[1].args[1], "g"); /* CSV un-doubles, the shell split unquotes */
    cr_assert_eq(m.tasks[1].line, 4);
    cr_assert_str_eq(m.tasks[2].input, "");
    cr_assert_eq(m.tasks[2].n_args, 4);
    cr_assert_str_eq(m.tasks[3].input, "-");
    cr_assert_eq(m.tasks[3].line, 7);
    cr_assert_eq(m.tasks[3].study, -1);
    vb_batch_manifest_free(&m);
    unlink(path);
    free(path);
}

static void read_fails(const char *text, const char *suffix, int status, long line,
                       const char *needle)
{
    char *path = write_temp(text, suffix);
    vb_batch_manifest m;
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_batch_manifest_read(path, &m, &err), status, "%s: got %d (%s)", text,
                 err.status, err.message);
    cr_assert_eq(err.line, line, "%s: line %ld, want %ld (%s)", text, err.line, line, err.message);
    char buf[1024];
    vb_error_format(&err, buf, sizeof buf);
    cr_assert(strstr(buf, needle), "'%s' lacks '%s'", buf, needle);
    cr_assert_eq(m.n_tasks, 0);
    unlink(path);
    free(path);
}

Test(batch_manifest, errors_name_line_and_key)
{
    read_fails("id,command,input\n", ".csv", VB_EPARSE, 1, "header must be");
    read_fails("", ".csv", VB_EPARSE, 1, "header must be");
    read_fails("id,command,input,options\na,gm,x\n", ".csv", VB_EPARSE, 2, "3 fields, want 4");
    read_fails("id,command,input,options\n", ".csv", VB_EMODEL, 1, "no tasks");
    read_fails("id,command,input,options\na,gm,x,\nb,gm,x,\na,gm,y,\n", ".csv", VB_EMODEL, 4,
               "duplicate task id 'a' (first on line 2)");
    read_fails("id,command,input,options\n,gm,x,\n", ".csv", VB_EMODEL, 2, "empty");
    read_fails("id,command,input,options\na/b,gm,x,\n", ".csv", VB_EMODEL, 2, "'/'");
    read_fails("tasks:\n  - {id: a, command: gm, inptu: x}\n", ".yaml", VB_EMODEL, 2,
               "did you mean 'input'?");
    read_fails("task: []\n", ".yaml", VB_EMODEL, 1, "did you mean 'tasks'?");
    read_fails("tasks:\n  - {id: a, input: x}\n", ".yaml", VB_EMODEL, 2, "missing key 'command'");
    read_fails("study:\n  id: s\n  command: modes\n  template: t.yaml\n"
               "  parameters: {k: {min: 1, max: 2}}\n",
               ".yaml", VB_EMODEL, 5, "grid sampling needs n");
    read_fails("study:\n  id: s\n  command: modes\n  template: t.yaml\n"
               "  parameters: {k: {values: [1, 2]}}\n  sampling: lhs\n  samples: 3\n",
               ".yaml", VB_EMODEL, 5, "values: is for grid");
    read_fails("study:\n  id: s\n  command: modes\n  template: t.yaml\n"
               "  parameters: {k-2: {min: 1, max: 2, n: 2}}\n",
               ".yaml", VB_EMODEL, 5, "parameter name");
    read_fails("study:\n  id: s\n  command: modes\n  template: t.yaml\n"
               "  sampling: latin\n  parameters: {k: {min: 1, max: 2, n: 2}}\n",
               ".yaml", VB_EMODEL, 5, "grid, lhs or monte-carlo");
    read_fails("tasks:\n  - {id: s-1, command: gm, input: x}\nstudy:\n  id: s\n  command: modes\n"
               "  template: t.yaml\n  parameters: {k: {min: 1, max: 2, n: 2}}\n",
               ".yaml", VB_EMODEL, 4, "duplicate task id 's-1' (first on line 2)");
}

Test(batch_manifest, generator_published_outputs)
{
    /* splitmix64 from state 0 and xoshiro256** from state {1, 2, 3, 4}: the first outputs
     * of the reference C code (tests/data/README.md). */
    vb_batch_rng r;
    vb_batch_rng_init(&r, 0);
    cr_assert_eq(r.s[0], 0xe220a8397b1dcdafULL);
    cr_assert_eq(r.s[1], 0x6e789e6aa1b965f4ULL);
    cr_assert_eq(r.s[2], 0x06c45d188009454fULL);
    r.s[0] = 1, r.s[1] = 2, r.s[2] = 3, r.s[3] = 4;
    const uint64_t want[] = {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL};
    for (int i = 0; i < 4; i++)
        cr_assert_eq(vb_batch_rng_next(&r), want[i], "output %d", i);
    vb_batch_rng_init(&r, 2385);
    double sum = 0;
    for (int i = 0; i < 100000; i++) {
        double u = vb_batch_rng_uniform(&r);
        cr_assert(u >= 0 && u < 1);
        sum += u;
    }
    check_close(sum / 100000, 0.5, 0, 4 * sqrt(1.0 / 12 / 100000)); /* 4 sigma */
}

static vb_batch_study study2(vb_batch_sampling s, size_t n, uint64_t seed)
{
    static vb_batch_param p[2];
    p[0] = (vb_batch_param){.name = "k", .min = 80, .max = 120.5};
    p[1] = (vb_batch_param){.name = "m", .min = -0.5, .max = 2.385};
    return (vb_batch_study){
        .params = p, .n_params = 2, .sampling = s, .n_samples = n, .seed = seed};
}

Test(batch_manifest, lhs_one_sample_per_stratum_and_seeded)
{
    for (size_t n = 1; n <= 64; n += 9) {
        vb_batch_study s = study2(VB_BATCH_LHS, n, 77 + n), t = study2(VB_BATCH_LHS, n, 77 + n);
        vb_error err;
        cr_assert_eq(vb_batch_study_sample(&s, &err), VB_OK);
        cr_assert_eq(vb_batch_study_sample(&t, &err), VB_OK);
        cr_assert_eq(memcmp(s.samples, t.samples, n * 2 * sizeof(double)), 0,
                     "same seed, same samples");
        for (size_t j = 0; j < 2; j++) {
            int *seen = calloc(n, sizeof *seen);
            for (size_t i = 0; i < n; i++) {
                double x = s.samples[i * 2 + j], lo = s.params[j].min, hi = s.params[j].max;
                cr_assert(x >= lo && x <= hi);
                size_t k = (size_t)((x - lo) / (hi - lo) * (double)n);
                if (k == n) k = n - 1;
                seen[k]++;
            }
            for (size_t k = 0; k < n; k++)
                cr_assert_eq(seen[k], 1, "n %zu param %zu stratum %zu", n, j, k);
            free(seen);
        }
        free(s.samples);
        free(t.samples);
    }
}

Test(batch_manifest, monte_carlo_in_range_and_seed_matters)
{
    vb_batch_study a = study2(VB_BATCH_MONTE_CARLO, 5000, 1),
                   b = study2(VB_BATCH_MONTE_CARLO, 5000, 2);
    cr_assert_eq(vb_batch_study_sample(&a, NULL), VB_OK);
    cr_assert_eq(vb_batch_study_sample(&b, NULL), VB_OK);
    double mean = 0;
    for (size_t i = 0; i < 5000; i++) {
        cr_assert(a.samples[2 * i] >= 80 && a.samples[2 * i] < 120.5);
        mean += a.samples[2 * i + 1] / 5000;
    }
    double sd = (2.385 + 0.5) / sqrt(12.0 * 5000);
    check_close(mean, (2.385 - 0.5) / 2, 0, 4 * sd);
    cr_assert_neq(memcmp(a.samples, b.samples, 10 * sizeof(double)), 0);
    free(a.samples);
    free(b.samples);
}

Test(batch_manifest, grid_product_last_fastest)
{
    double vals[] = {1, 2.385};
    vb_batch_param p[2] = {{.name = "k", .min = 50, .max = 150, .n = 3},
                           {.name = "m", .values = vals, .n_values = 2}};
    vb_batch_study s = {.params = p, .n_params = 2, .sampling = VB_BATCH_GRID};
    cr_assert_eq(vb_batch_study_sample(&s, NULL), VB_OK);
    cr_assert_eq(s.n_samples, 6);
    const double want[6][2] = {{50, 1},      {50, 2.385}, {100, 1},
                               {100, 2.385}, {150, 1},    {150, 2.385}};
    for (size_t i = 0; i < 6; i++)
        for (size_t j = 0; j < 2; j++)
            cr_assert_eq(s.samples[2 * i + j], want[i][j], "%zu %zu", i, j);
    free(s.samples);
}

Test(batch_manifest, yaml_study_expands_to_tasks)
{
    char *path =
        write_temp("tasks:\n"
                   "  - {id: a, command: rspec, input: r.csv, options: [--periods, \"1:2:2\"]}\n"
                   "study:\n"
                   "  - id: s\n"
                   "    command: modes\n"
                   "    template: t.yaml\n"
                   "    options: --damped\n"
                   "    parameters: {k: {min: 1, max: 2}, m: {min: 3, max: 4}}\n"
                   "    sampling: lhs\n"
                   "    samples: 4\n"
                   "    seed: 11\n"
                   "    collect: {f1: \"modes[0].freq_hz\"}\n",
                   ".yaml");
    vb_batch_manifest m;
    vb_error err;
    cr_assert_eq(vb_batch_manifest_read(path, &m, &err), VB_OK, "%s", err.message);
    cr_assert_eq(m.n_tasks, 5);
    cr_assert_eq(m.n_studies, 1);
    cr_assert_str_eq(m.tasks[0].args[1], "1:2:2");
    cr_assert_str_eq(m.tasks[4].id, "s-3");
    cr_assert_eq(m.tasks[4].study, 0);
    cr_assert_eq(m.tasks[4].sample, 3);
    cr_assert_eq(m.studies[0].n_args, 1);
    cr_assert_str_eq(m.studies[0].collect[0].path, "modes[0].freq_hz");
    cr_assert(strstr(m.studies[0].template_path, "/t.yaml"));
    vb_batch_study again = study2(VB_BATCH_LHS, 4, 11);
    again.params[0].min = 1, again.params[0].max = 2, again.params[1].min = 3,
    again.params[1].max = 4;
    cr_assert_eq(vb_batch_study_sample(&again, NULL), VB_OK);
    cr_assert_eq(memcmp(again.samples, m.studies[0].samples, 8 * sizeof(double)), 0);
    free(again.samples);
    vb_batch_manifest_free(&m);
    unlink(path);
    free(path);
}

Test(batch_manifest, json_paths)
{
    const char *j = "{\"a\": 2.385, \"modes\": [{\"freq_hz\": 1.5}, {\"freq_hz\": 2.75, "
                    "\"shape\": {\"x1\": -0.5}}], \"s\": \"text\", \"n\": null}";
    size_t n = strlen(j);
    double v = 0;
    vb_error err;
    cr_assert_eq(vb_batch_json_number(j, n, "a", &v, &err), VB_OK);
    cr_assert_eq(v, 2.385);
    cr_assert_eq(vb_batch_json_number(j, n, "modes[1].freq_hz", &v, &err), VB_OK);
    cr_assert_eq(v, 2.75);
    cr_assert_eq(vb_batch_json_number(j, n, "modes[1].shape.x1", &v, &err), VB_OK);
    cr_assert_eq(v, -0.5);
    const char *bad[] = {"modes[2].freq_hz", "modes.freq_hz", "b", "s", "n", "modes", "a[0]",
                         "modes[x]"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        vb_error_clear(&err);
        cr_assert_neq(vb_batch_json_number(j, n, bad[i], &v, &err), VB_OK, "%s", bad[i]);
        cr_assert(strstr(err.message, bad[i]), "%s: %s", bad[i], err.message);
    }
}

Test(batch_manifest, allocation_failures)
{
    char *path =
        write_temp("tasks:\n  - {id: a, command: gm, input: r.csv, options: \"--units g\"}\n"
                   "study:\n  id: s\n  command: modes\n  template: t.yaml\n"
                   "  parameters: {k: {min: 1, max: 2, n: 3}, m: {values: [1, 2]}}\n"
                   "  collect: {f: \"modes[0].freq_hz\"}\n",
                   ".yaml");
    int ok = 0;
    for (long n = 1; n < 400 && !ok; n++) {
        vb_alloc_fail_at(n, 0);
        vb_batch_manifest m;
        int s = vb_batch_manifest_read(path, &m, NULL);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(s, VB_OK);
            cr_assert_eq(m.n_tasks, 7);
            ok = 1;
        } else {
            cr_assert_neq(s, VB_OK, "allocation %ld failed but the reader succeeded", n);
            cr_assert_eq(m.n_tasks, 0);
        }
        vb_batch_manifest_free(&m);
    }
    cr_assert(ok);
    unlink(path);
    free(path);
}
