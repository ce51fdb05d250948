/*
 * fuzz_batch_manifest.c: the task list of `vibra batch` (vb_batch_manifest_read)
 * through temporary files, the same bytes once as a CSV and once as a YAML
 * manifest; then the options splitter (vb_batch_split_options) on the bytes up
 * to the first NUL, and the JSON path lookup of `collect:`
 * (vb_batch_json_number) on the bytes as a command's JSON output.
 *
 * On success a manifest must hold at least one task, every task an id that is
 * non-empty, unique and free of '/' and control characters, a command, an
 * input, and (for a study's task) a valid study and sample index; a study's
 * samples must be finite and, for lhs and monte-carlo, inside [min, max].
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "vibra/io/batch_manifest.h"

static void bad(const char *what, size_t i)
{
    fprintf(stderr, "fuzz: batch manifest: %s (task %zu)\n", what, i);
    abort();
}

static void check_study(const vb_batch_study *s)
{
    size_t np = s->n_params;
    if (!s->id || !s->command || !s->template_path || np == 0) bad("study without its fields", 0);
    fuzz_check_finite("study samples", s->samples, s->n_samples * np);
    if (s->sampling == VB_BATCH_GRID) return;
    for (size_t i = 0; i < s->n_samples; i++)
        for (size_t j = 0; j < np; j++) {
            double x = s->samples[i * np + j];
            if (!(x >= s->params[j].min && x <= s->params[j].max))
                bad("a sample outside [min, max]", i);
        }
}

static int by_id(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void check_manifest(const vb_batch_manifest *m)
{
    if (m->n_tasks == 0) bad("success with no tasks", 0);
    for (size_t k = 0; k < m->n_studies; k++)
        check_study(&m->studies[k]);
    char **ids = malloc(m->n_tasks * sizeof *ids);
    if (!ids) abort();
    for (size_t i = 0; i < m->n_tasks; i++) {
        const vb_batch_task *t = &m->tasks[i];
        if (!t->id || !t->id[0] || !t->command || !t->input) bad("a task without its fields", i);
        for (const char *c = t->id; *c; c++)
            if (*c == '/' || (unsigned char)*c < 0x20)
                bad("an id with '/' or a control character", i);
        if (t->n_args && !t->args) bad("n_args without args", i);
        for (size_t a = 0; a < t->n_args; a++)
            if (!t->args[a]) bad("a NULL word", i);
        if (t->study >= 0 &&
            ((size_t)t->study >= m->n_studies || t->sample >= m->studies[t->study].n_samples))
            bad("a study task out of range", i);
        ids[i] = t->id;
    }
    qsort(ids, m->n_tasks, sizeof *ids, by_id);
    for (size_t i = 1; i < m->n_tasks; i++)
        if (strcmp(ids[i - 1], ids[i]) == 0) bad("a duplicate id", i);
    free(ids);
}

static void read_as(const uint8_t *data, size_t size, const char *suffix)
{
    const char *path = fuzz_temp_file(data, size, suffix);
    vb_batch_manifest m;
    vb_error err;
    int s = vb_batch_manifest_read(path, &m, &err);
    fuzz_check_status("vb_batch_manifest_read", s);
    if (s) return;
    check_manifest(&m);
    vb_batch_manifest_free(&m);
}

static void split(const uint8_t *data, size_t size)
{
    const uint8_t *nul = memchr(data, 0, size);
    size_t n = nul ? (size_t)(nul - data) : size;
    char *s = malloc(n + 1);
    if (!s) abort();
    memcpy(s, data, n);
    s[n] = '\0';
    char **words = NULL;
    size_t nw = 0;
    vb_error err;
    int st = vb_batch_split_options(s, &words, &nw, &err);
    fuzz_check_status("vb_batch_split_options", st);
    if (st == 0) {
        size_t total = 0;
        for (size_t i = 0; i < nw; i++)
            total += strlen(words[i]);
        if (total > n) bad("the words are longer than the options string", 0);
        vb_batch_args_free(words, nw);
    }
    free(s);
}

static void json_paths(const uint8_t *data, size_t size)
{
    static const char *const paths[] = {"modes[0].freq_hz", "a.b[2]", "[1]", "x", "[4294967296]"};
    for (size_t i = 0; i < sizeof paths / sizeof paths[0]; i++) {
        double v = 0;
        vb_error err;
        int st = vb_batch_json_number((const char *)data, size, paths[i], &v, &err);
        fuzz_check_status("vb_batch_json_number", st);
        if (st == 0) fuzz_check_finite("a collected number", &v, 1);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    read_as(data, size, "-manifest.csv");
    read_as(data, size, "-manifest.yaml");
    split(data, size);
    json_paths(data, size);
    return 0;
}
