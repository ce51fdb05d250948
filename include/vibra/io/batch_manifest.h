/*
 * vibra/io/batch_manifest.h: the task list of `vibra batch` (docs/batch.md):
 * a CSV or YAML manifest read into tasks, parameter studies sampled on a grid,
 * by Latin hypercube or by Monte Carlo, and numbers picked out of a command's
 * JSON output by a path such as modes[0].freq_hz.
 *
 * CSV manifest: a header `id,command,input,options` (RFC 4180 quoting), one
 * task a record. YAML manifest: `tasks: [{id, command, input, options}]`
 * (options a string or a list of strings) and/or `study: {...}` (one study, or
 * a list of them). Input paths are made relative to the manifest's folder
 * (absolute paths and "-" are kept). An options string is split as a POSIX
 * shell splits words: blanks separate, single quotes keep everything, double
 * quotes keep everything but backslash escapes of " \ $ ` and newline, a
 * backslash outside quotes escapes the next character; nothing is expanded
 * or globbed.
 *
 * Study: parameters {name: {min, max} | {min, max, n} | {values: [...]}};
 * grid takes the Cartesian product (min..max in n evenly spaced points, or
 * the values; the first parameter varies slowest); lhs and monte-carlo draw
 * `samples` points in [min, max] from xoshiro256** seeded through splitmix64
 * (both written out in batch_manifest.c), so a seed gives the same samples on
 * every machine. Latin hypercube: for each parameter a Fisher-Yates
 * permutation p of 0..N-1 and x_i = min + (max-min) (p_i + u_i)/N, so each of
 * the N equal strata holds exactly one sample; the parameters are drawn in
 * their order in the file, all strata permutations first, then the offsets.
 *
 * Ownership: vb_batch_manifest_read fills a manifest the caller frees with
 * vb_batch_manifest_free; vb_batch_split_options returns an array the caller
 * frees with vb_batch_args_free.
 *
 * Validated (tests/io/test_batch_manifest.c) against: hand-split shell words,
 * the published first outputs of splitmix64 and xoshiro256**, the stratum
 * property of LHS, grid counts, and every error with its line and key.
 */
#ifndef VIBRA_IO_BATCH_MANIFEST_H
#define VIBRA_IO_BATCH_MANIFEST_H

#include <stddef.h>
#include <stdint.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Limits that keep a short manifest from filling the memory: tasks in one
 * manifest (plain ones and every study's samples together; about 200 bytes
 * each once read), and samples times parameters in one study. At both
 * limits a manifest reads in a few seconds and a few hundred MB. */
#define VB_BATCH_MAX_TASKS  1000000
#define VB_BATCH_MAX_VALUES 10000000

typedef enum vb_batch_sampling {
    VB_BATCH_GRID,
    VB_BATCH_LHS,
    VB_BATCH_MONTE_CARLO
} vb_batch_sampling;

typedef struct vb_batch_param {
    char *name; /* [A-Za-z_][A-Za-z0-9_]*, the ${name} of the template */
    double min, max;
    size_t n;       /* grid points for {min, max, n}; 0 when values are given */
    double *values; /* {values: [...]} (grid only), NULL otherwise */
    size_t n_values;
} vb_batch_param;

typedef struct vb_batch_collect {
    char *name; /* output column */
    char *path; /* JSON path, e.g. modes[0].freq_hz */
} vb_batch_collect;

typedef struct vb_batch_study {
    char *id;
    char *command;
    char *template_path; /* resolved against the manifest's folder */
    char **args;         /* the command's options, split */
    size_t n_args;
    vb_batch_param *params;
    size_t n_params;
    vb_batch_sampling sampling;
    uint64_t seed;
    size_t n_samples;
    double *samples; /* n_samples x n_params, row i = sample i */
    vb_batch_collect *collect;
    size_t n_collect;
    long line; /* of the study in the manifest */
} vb_batch_study;

typedef struct vb_batch_task {
    char *id;
    char *command;
    char *input; /* resolved path; "" when the row gave none */
    char **args; /* the command's options, split (plain tasks) */
    size_t n_args;
    long line;     /* 1-based line of the task in the manifest */
    int study;     /* index into studies, -1 for a plain task */
    size_t sample; /* row of the study's samples */
} vb_batch_task;

typedef struct vb_batch_manifest {
    vb_batch_task *tasks;
    size_t n_tasks;
    vb_batch_study *studies;
    size_t n_studies;
} vb_batch_manifest;

/* Read a manifest (".yaml"/".yml": YAML, anything else CSV). Every study is
 * sampled and expanded into tasks `<study-id>-<index>` (index from 0).
 * Errors (VB_EPARSE, VB_EMODEL with file, line and key): a missing column,
 * an unknown key (with the nearest allowed one), an empty or duplicate id
 * (naming both lines), a bad options string, a bad parameter, more than
 * VB_BATCH_MAX_TASKS tasks (studies are counted before any is sampled). */
int vb_batch_manifest_read(const char *path, vb_batch_manifest *m, vb_error *err);
void vb_batch_manifest_free(vb_batch_manifest *m);

/* Split an options string into words as described above. VB_EPARSE on an
 * unterminated quote or a trailing backslash. */
int vb_batch_split_options(const char *s, char ***words, size_t *n, vb_error *err);
void vb_batch_args_free(char **words, size_t n);

/* Draw the samples of a study whose params, sampling, seed and n_samples are
 * set (grid: n_samples is computed). Fills s->samples. VB_ERANGE when the
 * grid has more than VB_BATCH_MAX_TASKS points or samples times parameters
 * exceeds VB_BATCH_MAX_VALUES. */
int vb_batch_study_sample(vb_batch_study *s, vb_error *err);

/* The seeded generator: state from splitmix64(seed), then xoshiro256**. */
typedef struct vb_batch_rng {
    uint64_t s[4];
} vb_batch_rng;
void vb_batch_rng_init(vb_batch_rng *r, uint64_t seed);
uint64_t vb_batch_rng_next(vb_batch_rng *r);
/* Uniform in [0, 1): the top 53 bits times 2^-53. */
double vb_batch_rng_uniform(vb_batch_rng *r);

/* The number at path in a JSON text: keys separated by '.', array indices in
 * brackets ("modes[0].freq_hz", "peaks[2].amplitude", "pga_m_s2"). VB_EINVAL
 * naming the path when a step is missing or the value is not a number. */
int vb_batch_json_number(const char *json, size_t len, const char *path, double *out,
                         vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
