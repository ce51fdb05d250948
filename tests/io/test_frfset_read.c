/*
 * test_frfset_read.c: the FRF-set readers (vibra/io/frfset_io.h) and the
 * geometry reader (vibra/io/geometry_io.h): CSV in both flavours, UFF 58
 * ASCII and 58b binary written here, manifests, geometry YAML and UFF, and
 * every refusal with its file, line and key. Real files from
 * ../shared/refdata/pyuff (tests/data/README.md, "Experimental modal
 * analysis"): the PSD sample is refused as holding no FRF; the TestLab
 * geometry's nodes and trace lines are checked against the file.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "refdata.h"
#include "vibra/base/alloc.h"
#include "vibra/io/frfset_io.h"
#include "vibra/io/geometry_io.h"

static char tdir[64];

static void make_dir(void)
{
    snprintf(tdir, sizeof tdir, "/tmp/vibra-frfset-XXXXXX");
    cr_assert_not_null(mkdtemp(tdir));
}

static const char *put(const char *name, const char *text)
{
    static char path[8][160];
    static int k;
    char *p = path[k++ % 8];
    snprintf(p, 160, "%s/%s", tdir, name);
    FILE *f = fopen(p, "wb");
    cr_assert_not_null(f);
    fputs(text, f);
    fclose(f);
    return p;
}

static void cleanup(void)
{
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tdir);
    cr_assert_eq(system(cmd), 0);
}

/* A CSV like `vibra frf --no-refine`: H = 1 / (k - m w^2 + i c w) at 0.5 Hz steps. */
static char *frf_csv(double f0, double df, size_t n, const char *extra_header)
{
    size_t cap = 200 + n * 120;
    char *t = malloc(cap);
    size_t len = (size_t)snprintf(t, cap,
                                  "# receptance, input p1, output p2, method direct\n"
                                  "# abs in m/N, phase_deg in degrees\n%s"
                                  "freq_hz,re,im,abs,phase_deg\n",
                                  extra_header);
    for (size_t k = 0; k < n; k++) {
        double f = f0 + (double)k * df, w = 2 * 3.14159265358979 * f;
        double dr = 4000 - 2.5 * w * w, di = 3.1 * w, d = dr * dr + di * di;
        double re = dr / d, im = -di / d;
        len += (size_t)snprintf(t + len, cap - len, "%.17g,%.17g,%.17g,%.17g,%.17g\n", f, re, im,
                                hypot(re, im), atan2(im, re) * 57.29577951308232);
    }
    return t;
}

static int read_set(const char *path, vb_frfset **s, vb_error *err)
{
    vb_frfset_read_opts o = vb_frfset_read_opts_default();
    vb_error_clear(err);
    return vb_frfset_read(path, &o, s, NULL, err);
}

Test(frfset_csv, vibra_frf_flavour_with_labels_and_kind)
{
    make_dir();
    char *t = frf_csv(0, 0.5, 41, "");
    const char *p = put("h.csv", t);
    free(t);
    vb_frfset *s = NULL;
    vb_error err;
    cr_assert_eq(read_set(p, &s, &err), VB_OK, "%s", err.message);
    cr_assert_eq(s->n_freq, 41);
    cr_assert_str_eq(s->out[0].point, "p2");
    cr_assert_str_eq(s->ref[0].point, "p1");
    cr_assert_eq(s->kind, VB_FRF_KIND_RECEPTANCE);
    cr_assert_str_eq(s->unit, "m/N");
    check_close(s->freq_hz[40], 20, 1e-15, 0);
    double w = 2 * 3.14159265358979 * 20, dr = 4000 - 2.5 * w * w, di = 3.1 * w;
    check_close(s->re[40], dr / (dr * dr + di * di), 1e-15, 0);
    cr_assert_null(s->coherence);
    vb_frfset_free(s);
    cleanup();
}

Test(frfset_csv, frf_estimate_flavour_with_coherence)
{
    make_dir();
    const char *p = put(
        "est.csv", "# vibra frf-estimate: H1 = Gxy/Gxx in (m/s^2)/(N), 8 averages, df 1 Hz\n"
                   "freq_hz,h1_re,h1_im,h1_mag,h1_phase_deg,coherence\n"
                   "0,1,0,1,0,0.5\n1,2,1,2.2,26,0.9\n2,3,-1,3.1,-18,0.95\n3,1.5,0.5,1.6,18,0.97\n");
    vb_frfset_read_opts o = vb_frfset_read_opts_default();
    o.response = "12+Z";
    o.reference = "3-Y";
    vb_frfset *s = NULL;
    vb_error err;
    cr_assert_eq(vb_frfset_read_csv(p, &o, &s, &err), VB_OK, "%s", err.message);
    cr_assert_eq(s->kind, VB_FRF_KIND_ACCELERANCE);
    cr_assert_str_eq(s->out[0].point, "12");
    cr_assert_eq(s->out[0].dir, 3);
    cr_assert_str_eq(s->ref[0].point, "3");
    cr_assert_eq(s->ref[0].dir, -2);
    cr_assert_not_null(s->coherence);
    check_close(s->coherence[2], 0.95, 0, 0);
    check_close(s->im[1], 1, 0, 0);
    vb_frfset_free(s);
    cleanup();
}

static void csv_fails(const char *text, const char *want, long line, int status)
{
    make_dir();
    const char *p = put("bad.csv", text);
    vb_frfset *s = NULL;
    vb_error err;
    int rc = read_set(p, &s, &err);
    cr_assert_eq(rc, status, "status %d (%s)", rc, err.message);
    cr_assert(strstr(err.message, want), "message '%s' lacks '%s'", err.message, want);
    cr_assert_eq(err.line, line, "line %ld, want %ld (%s)", err.line, line, err.message);
    cr_assert(strstr(err.file, "bad.csv"), "file '%s'", err.file);
    cr_assert_null(s);
    cleanup();
}

Test(frfset_csv, refusals)
{
    csv_fails("# receptance\nfreq_hz,re,im\n0,1,0\n1,1,0\n2.07,1,0\n3,1,0\n", "--no-refine", 5,
              VB_EINVAL);
    csv_fails("freq_hz,re,im\n0,1,0\n1,1,0\n1,1,0\n", "does not increase", 4, VB_EINVAL);
    csv_fails("freq_hz,abs,phase_deg\n0,1,0\n1,1,0\n", "header row must name", 1, VB_EPARSE);
    csv_fails("freq_hz,re,im\n0,1,0\n1,1x,0\n", "'1x' is not a finite number", 3, VB_EPARSE);
    csv_fails("freq_hz,re,im\n0,1,0\n1,1\n", "2 values where the header names 3", 3, VB_EPARSE);
    csv_fails("freq_hz,re,im\n0,1,0\n", "at least 2", 0, VB_EPARSE);
    csv_fails("# nothing\n", "no header row", 0, VB_EPARSE);
}

Test(frfset_csv, dof_labels_and_kinds)
{
    vb_dof_label d;
    vb_error err;
    cr_assert_eq(vb_dof_label_parse("tip-RX", &d, &err), VB_OK);
    cr_assert_str_eq(d.point, "tip");
    cr_assert_eq(d.dir, -4);
    cr_assert_eq(vb_dof_label_parse("a-b", &d, &err), VB_OK); /* "-b" is no direction */
    cr_assert_str_eq(d.point, "a-b");
    cr_assert_eq(d.dir, 0);
    cr_assert_eq(vb_dof_label_parse("+Z", &d, &err), VB_EINVAL);
    cr_assert_eq(vb_frf_kind_from_text("(m/s)/(N)"), VB_FRF_KIND_MOBILITY);
    cr_assert_eq(vb_frf_kind_from_text("g/N"), VB_FRF_KIND_ACCELERANCE);
    cr_assert_eq(vb_frf_kind_from_text("Inertance"), VB_FRF_KIND_ACCELERANCE);
    cr_assert_eq(vb_frf_kind_from_text("Pa/V"), VB_FRF_KIND_UNKNOWN);
}

/* ---- UFF ---- */

static void uff_header(FILE *f, const char *name, const char *node, int dir, const char *ref,
                       int rdir, int ord, size_t n, double x0, double dx, int num)
{
    fprintf(f, "%-80s\n%-80s\n%-80s\n%-80s\n%-80s\n", name, "NONE", "NONE", "NONE", "NONE");
    fprintf(f, "%5d%10d%5d%10d %-10s%10s%4d %-10s%10s%4d\n", 4, 1, 0, 0, "NONE", node, dir, "NONE",
            ref, rdir);
    fprintf(f, "%10d%10zu%10d%13.5e%13.5e%13.5e\n", ord, n, 1, x0, dx, 0.0);
    fprintf(f, "%10d%5d%5d%5d  %-20s %-20s\n", 18, 0, 0, 0, "Frequency", "Hz");
    fprintf(f, "%10d%5d%5d%5d  %-20s %-20s\n", num, 0, 0, 0, "Acceleration", "m/s^2");
    fprintf(f, "%10d%5d%5d%5d  %-20s %-20s\n", 13, 0, 0, 0, "Force", "N");
    fprintf(f, "%10d%5d%5d%5d  %-20s %-20s\n", 0, 0, 0, 0, "NONE", "NONE");
}

static double val(size_t o, size_t r, size_t k, int im)
{
    return (im ? -0.3 : 1.0) * (1.0 + (double)o) * (2.0 + (double)r) + 0.01 * (double)k;
}

/* n_out x n_ref FRFs, ASCII (type 6) or binary 58b (type 5, little endian); a time record first. */
static const char *write_uff(const char *name, size_t no, size_t nr, size_t n, int binary,
                             int skip_pair)
{
    static char path[160];
    snprintf(path, sizeof path, "%s/%s", tdir, name);
    FILE *f = fopen(path, "wb");
    fprintf(f, "    -1\n    58\n");
    fprintf(f, "%-80s\n%-80s\n%-80s\n%-80s\n%-80s\n", "time", "NONE", "NONE", "NONE", "NONE");
    fprintf(f, "%5d%10d%5d%10d %-10s%10s%4d %-10s%10s%4d\n", 1, 1, 0, 0, "NONE", "1", 3, "NONE",
            "1", 3);
    fprintf(f, "%10d%10d%10d%13.5e%13.5e%13.5e\n", 2, 2, 1, 0.0, 0.001, 0.0);
    for (int i = 0; i < 4; i++)
        fprintf(f, "%10d%5d%5d%5d  %-20s %-20s\n", 0, 0, 0, 0, "NONE", "NONE");
    fprintf(f, "  1.00000E+00  2.00000E+00\n    -1\n");
    for (size_t r = 0; r < nr; r++)
        for (size_t o = 0; o < no; o++) {
            if (skip_pair && r == nr - 1 && o == no - 1) continue;
            char node[16], ref[16], nm[32];
            snprintf(node, sizeof node, "%zu", o + 1);
            snprintf(ref, sizeof ref, "%zu", 10 + r);
            snprintf(nm, sizeof nm, "H%zu_%zu", o + 1, r + 1);
            if (binary)
                fprintf(f,
                        "    -1\n    58b     1     2          11%12zu     0     0           0      "
                        "     0\n",
                        2 * n * 4);
            else
                fprintf(f, "    -1\n    58\n");
            uff_header(f, nm, node, 3, ref, -3, binary ? 5 : 6, n, 1.0, 0.25, 12);
            for (size_t k = 0; k < n; k++) {
                double re = val(o, r, k, 0), im = val(o, r, k, 1);
                if (binary) {
                    float v[2] = {(float)re, (float)im};
                    fwrite(v, sizeof(float), 2, f);
                } else
                    fprintf(f, "%20.12E%20.12E%s", re, im, k % 2 == 1 || k + 1 == n ? "\n" : "");
            }
            fprintf(f, "%s    -1\n", binary ? "\n" : "");
        }
    fclose(f);
    return path;
}

static void uff_case(int binary)
{
    make_dir();
    const char *p = write_uff(binary ? "b.uff" : "a.uff", 3, 2, 9, binary, 0);
    vb_frfset *s = NULL;
    vb_frfset_read_info info;
    vb_frfset_read_opts o = vb_frfset_read_opts_default();
    vb_error err;
    cr_assert_eq(vb_frfset_read(p, &o, &s, &info, &err), VB_OK, "%s (line %ld)", err.message,
                 err.line);
    cr_assert_eq(info.n_skipped, 1);
    cr_assert_eq(info.skipped_type, 1);
    cr_assert_eq(s->n_out, 3);
    cr_assert_eq(s->n_ref, 2);
    cr_assert_eq(s->n_freq, 9);
    cr_assert_eq(s->kind, VB_FRF_KIND_ACCELERANCE);
    cr_assert_str_eq(s->ref[1].point, "11");
    cr_assert_eq(s->ref[1].dir, -3);
    cr_assert_eq(s->out[2].dir, 3);
    check_close(s->freq_hz[8], 3, 1e-12, 0);
    double tol = binary ? 1e-7 : 1e-12;
    for (size_t r = 0; r < 2; r++)
        for (size_t q = 0; q < 3; q++)
            for (size_t k = 0; k < 9; k++) {
                size_t i = vb_frfset_index(s, q, r) + k;
                check_close(s->re[i], val(q, r, k, 0), tol, 0);
                check_close(s->im[i], val(q, r, k, 1), tol, 0);
            }
    vb_frfset_free(s);
    cleanup();
}

Test(frfset_uff, ascii_type6)
{
    uff_case(0);
}
Test(frfset_uff, binary_58b_type5)
{
    uff_case(1);
}

Test(frfset_uff, not_rectangular_lists_missing)
{
    make_dir();
    const char *p = write_uff("c.uff", 2, 2, 5, 0, 1);
    vb_frfset *s = NULL;
    vb_error err;
    cr_assert_eq(read_set(p, &s, &err), VB_EINVAL);
    cr_assert(strstr(err.message, "not rectangular"), "%s", err.message);
    cr_assert(strstr(err.message, "2+Z/11-Z"), "%s", err.message);
    cleanup();
}

Test(frfset_uff, real_record_refused)
{
    make_dir();
    FILE *f = fopen(put("r.uff", ""), "w");
    fprintf(f, "    -1\n    58\n");
    uff_header(f, "real", "1", 3, "1", 3, 4, 2, 0, 1, 12);
    fprintf(f, "%20.12E%20.12E\n    -1\n", 1.0, 2.0);
    fclose(f);
    vb_frfset *s = NULL;
    vb_error err;
    char path[160];
    snprintf(path, sizeof path, "%s/r.uff", tdir);
    cr_assert_eq(read_set(path, &s, &err), VB_EUNSUPPORTED);
    cr_assert(strstr(err.message, "complex"), "%s", err.message);
    cr_assert_eq(err.line, 9, "line %ld", err.line); /* record 7 */
    cleanup();
}

Test(frfset_uff, pyuff_psd_refused)
{
    REFDATA_OR_SKIP(p, "pyuff/sample_dataset58_psd.uff");
    vb_frfset *s = NULL;
    vb_error err;
    cr_assert_eq(read_set(p, &s, &err), VB_EUNSUPPORTED);
    cr_assert(strstr(err.message, "no FRF (function type 4)"), "%s", err.message);
    cr_assert(strstr(err.message, "PSD (function type 9)"), "%s", err.message);
}

Test(frfset_uff, pyuff_time_records_refused)
{
    REFDATA_OR_SKIP(p, "pyuff/Sample_UFF58b_bin.uff");
    vb_frfset *s = NULL;
    vb_error err;
    cr_assert_eq(read_set(p, &s, &err), VB_EUNSUPPORTED);
    cr_assert(strstr(err.message, "time response (function type 1)"), "%s", err.message);
}

/* ---- manifest ---- */

static void manifest_dir(void)
{
    make_dir();
    char *a = frf_csv(0, 0.5, 21, ""), *b = frf_csv(0, 0.25, 21, "");
    put("a.csv", a);
    put("b.csv", a);
    put("c.csv", a);
    put("d.csv", a);
    put("coarse.csv", b);
    free(a);
    free(b);
}

static int read_manifest(const char *text, vb_frfset **s, vb_error *err)
{
    const char *p = put("m.yaml", text);
    return read_set(p, s, err);
}

Test(frfset_manifest, two_references_rectangular)
{
    manifest_dir();
    vb_frfset *s = NULL;
    vb_error err;
    int rc = read_manifest("quantity: mobility\nfrfs:\n"
                           "  - {file: a.csv, point: 1, direction: +Z, reference: 1}\n"
                           "  - {file: b.csv, point: 2, direction: +Z, reference: 1}\n"
                           "  - {file: c.csv, point: 1, direction: +Z, reference: 2, "
                           "reference_direction: -Y}\n"
                           "  - {file: d.csv, point: 2, direction: +Z, reference: 2, "
                           "reference_direction: -Y}\n",
                           &s, &err);
    cr_assert_eq(rc, VB_OK, "%s (%s line %ld)", err.message, err.file, err.line);
    cr_assert_eq(s->n_out, 2);
    cr_assert_eq(s->n_ref, 2);
    cr_assert_eq(s->kind, VB_FRF_KIND_MOBILITY);
    cr_assert_eq(s->ref[0].dir, 3); /* reference_direction defaults to direction */
    cr_assert_eq(s->ref[1].dir, -2);
    check_close(s->re[vb_frfset_index(s, 1, 1) + 7], s->re[7], 0, 0);
    vb_frfset_free(s);
    cleanup();
}

static void manifest_fails(const char *text, const char *want, long line, const char *key)
{
    manifest_dir();
    vb_frfset *s = NULL;
    vb_error err;
    int rc = read_manifest(text, &s, &err);
    cr_assert_neq(rc, VB_OK);
    cr_assert(strstr(err.message, want) || strstr(err.file, want), "message '%s' lacks '%s'",
              err.message, want);
    if (line >= 0)
        cr_assert_eq(err.line, line, "line %ld, want %ld (%s)", err.line, line, err.message);
    if (key) cr_assert(strstr(err.key, key), "key '%s', want '%s'", err.key, key);
    cr_assert(strstr(err.file, "m.yaml") || strstr(err.file, ".csv"), "file '%s'", err.file);
    cr_assert_null(s);
    cleanup();
}

Test(frfset_manifest, refusals)
{
    manifest_fails("frfs:\n  - {file: a.csv, point: 1, reference: 1}\n"
                   "  - {file: coarse.csv, point: 2, reference: 1}\n",
                   "coarse.csv' line 5 has 0.25 Hz where", 3, "file");
    manifest_fails("frfs:\n  - {file: a.csv, point: 1, reference: 1}\n"
                   "  - {file: b.csv, point: 2, reference: 1}\n"
                   "  - {file: c.csv, point: 1, reference: 2}\n",
                   "missing (response/reference): 2/2", 0, "frfs");
    manifest_fails("frfs:\n  - {file: a.csv, point: 1, reference: 1}\n"
                   "  - {file: b.csv, point: 1, reference: 1}\n",
                   "listed twice", 3, NULL);
    manifest_fails("frfs:\n  - {file: a.csv, pont: 1, reference: 1}\n", "pont", 2, NULL);
    manifest_fails("frfs:\n  - {file: a.csv, reference: 1}\n", "missing key 'point'", 2, NULL);
    manifest_fails("frfs:\n  - {file: a.csv, point: 1, direction: sideways, reference: 1}\n",
                   "direction 'sideways'", 2, "direction");
    manifest_fails("quantity: stiffness\nfrfs:\n  - {file: a.csv, point: 1, reference: 1}\n",
                   "quantity 'stiffness'", 1, "quantity");
    manifest_fails("frfs: []\n", "lists no file", -1, "frfs");
    manifest_fails("{}\n", "missing key 'frfs'", -1, NULL);
    manifest_fails("frfs:\n  - {file: none.csv, point: 1, reference: 1}\n", "none.csv", -1, NULL);
}

Test(frfset_manifest, kinds_must_agree)
{
    make_dir();
    char *a = frf_csv(0, 0.5, 11, "");
    put("a.csv", a);
    for (char *p = strstr(a, "receptance"); p; p = NULL)
        memcpy(p, "mobility  ", 10);
    put("b.csv", a);
    free(a);
    vb_frfset *s = NULL;
    vb_error err;
    int rc = read_manifest("frfs:\n  - {file: a.csv, point: 1, reference: 1}\n"
                           "  - {file: b.csv, point: 2, reference: 1}\n",
                           &s, &err);
    cr_assert_eq(rc, VB_EINVAL);
    cr_assert(strstr(err.message, "is a mobility where"), "%s", err.message);
    cr_assert_eq(err.line, 3);
    cleanup();
}

/* ---- geometry ---- */

Test(geometry, yaml_points_and_lines)
{
    make_dir();
    const char *p = put("g.yaml", "points:\n  - {name: a, x: 0, y: 0}\n  - {name: b, x: 1.5, y: 0, "
                                  "z: 2.25}\nlines:\n  - [a, b]\n");
    vb_geometry *g = NULL;
    vb_error err;
    cr_assert_eq(vb_geometry_read(p, &g, &err), VB_OK, "%s", err.message);
    cr_assert_eq(g->n_points, 2);
    cr_assert_eq(g->n_lines, 1);
    check_close(g->xyz[5], 2.25, 0, 0);
    cr_assert_eq(vb_geometry_find(g, "b"), 1);
    cr_assert_eq(vb_geometry_find(g, "c"), (size_t)-1);
    vb_geometry_free(g);
    const char *bad[][3] = {
        {"points:\n  - {name: a, x: 0}\n", "missing key 'y'", "2"},
        {"points:\n  - {name: a, x: 0, y: 0}\nlines:\n  - [a, q]\n", "'q' is not one of the points",
         "4"},
        {"points:\n  - {name: a, x: 0, y: 0}\n  - {name: a, x: 1, y: 0}\n", "defined twice", "3"},
        {"points:\n  - {name: a, x: 0, y: 0, w: 1}\n", "w", "2"},
        {"lines: []\n", "missing key 'points'", "1"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        p = put("bad.yaml", bad[i][0]);
        vb_error_clear(&err);
        cr_assert_neq(vb_geometry_read(p, &g, &err), VB_OK, "case %zu", i);
        cr_assert(strstr(err.message, bad[i][1]) || strstr(err.key, bad[i][1]),
                  "case %zu: '%s' lacks '%s'", i, err.message, bad[i][1]);
        cr_assert_eq(err.line, atol(bad[i][2]), "case %zu: line %ld (%s)", i, err.line,
                     err.message);
        cr_assert_null(g);
    }
    cleanup();
}

Test(geometry, uff_2411_and_82)
{
    make_dir();
    const char *p =
        put("g.unv", "    -1\n  2411\n         1         0         0        11\n"
                     "   1.5000000000000000E+00   2.0000000000000000E+00   0.0000000000000000E+00\n"
                     "         2         0         0        11\n"
                     "  -1.0000000000000000E+00   0.0000000000000000E+00   3.2500000000000000E+00\n"
                     "    -1\n    -1\n    82\n         1         3         8\nframe\n"
                     "         1         2         1\n    -1\n");
    vb_geometry *g = NULL;
    vb_error err;
    cr_assert_eq(vb_geometry_read(p, &g, &err), VB_OK, "%s", err.message);
    cr_assert_eq(g->n_points, 2);
    check_close(g->xyz[5], 3.25, 0, 0);
    cr_assert_eq(g->n_lines, 2);
    vb_geometry_free(g);
    p = put(
        "h.unv",
        "    -1\n    82\n         1         2         8\nframe\n         1         2\n    -1\n");
    cr_assert_eq(vb_geometry_read(p, &g, &err), VB_EPARSE);
    cr_assert(strstr(err.message, "no node dataset"), "%s", err.message);
    cleanup();
}

/* TestLab export: dataset 15 nodes and three dataset 82 trace lines. Node
 * values read here line by line from the file's dataset 15 block (an
 * independent parse); the trace-line segments counted by hand from the file:
 * Massif 2 5 6 3 4 1 2 3 0 (7), Stator 32 labels in 8 runs (16), Dalle
 * 34 33 36 35 32 31 34 0 33 32 0 (7): 30. */
Test(geometry, pyuff_testlab_nodes_and_lines)
{
    REFDATA_OR_SKIP(p, "pyuff/TestLab_161_164_18_15_82.uff");
    vb_geometry *g = NULL;
    vb_error err;
    cr_assert_eq(vb_geometry_read(p, &g, &err), VB_OK, "%s", err.message);
    cr_assert_eq(g->n_points, 36);
    cr_assert_eq(g->n_lines, 30);
    FILE *f = fopen(p, "r");
    char line[256];
    int in15 = 0, prev_delim = 0;
    size_t seen = 0;
    while (fgets(line, sizeof line, f)) {
        int delim = strncmp(line, "    -1", 6) == 0;
        if (prev_delim && strncmp(line, "    15", 6) == 0)
            in15 = 1;
        else if (in15 && delim)
            in15 = 0;
        else if (in15) {
            long label, a, b, c;
            double x, y, z;
            cr_assert_eq(
                sscanf(line, "%ld %ld %ld %ld %lf %lf %lf", &label, &a, &b, &c, &x, &y, &z), 7);
            char name[16];
            snprintf(name, sizeof name, "%ld", label);
            size_t i = vb_geometry_find(g, name);
            cr_assert_neq(i, (size_t)-1, "node %s", name);
            check_close(g->xyz[3 * i], x, 0, 0);
            check_close(g->xyz[3 * i + 1], y, 0, 0);
            check_close(g->xyz[3 * i + 2], z, 0, 0);
            seen++;
        }
        prev_delim = delim;
    }
    fclose(f);
    cr_assert_eq(seen, 36);
    size_t a = vb_geometry_find(g, "2"), b = vb_geometry_find(g, "5");
    cr_assert(g->line[0] == a && g->line[1] == b, "first segment %zu-%zu", g->line[0], g->line[1]);
    vb_geometry_free(g);
}

/* Every allocation made to fail in turn: VB_ENOMEM, nothing leaked (ASan build). */
static void inject(const char *path)
{
    for (long n = 1;; n++) {
        vb_frfset *s = NULL;
        vb_error err;
        vb_alloc_fail_at(n, 0);
        int rc = read_set(path, &s, &err);
        long failed = vb_alloc_failed();
        vb_alloc_fail_at(0, 0);
        if (!failed) {
            cr_assert_eq(rc, VB_OK, "%s", err.message);
            vb_frfset_free(s);
            break;
        }
        cr_assert_eq(rc, VB_ENOMEM, "allocation %ld: status %d (%s)", n, rc, err.message);
        cr_assert_null(s);
    }
}

Test(frfset_manifest, fault_injection)
{
    manifest_dir();
    const char *p = put("m.yaml", "frfs:\n  - {file: a.csv, point: 1, reference: 1}\n"
                                  "  - {file: b.csv, point: 2, reference: 1}\n");
    char path[160];
    snprintf(path, sizeof path, "%s", p);
    inject(path);
    const char *u = write_uff("f.uff", 2, 2, 7, 1, 0);
    snprintf(path, sizeof path, "%s", u);
    inject(path);
    cleanup();
}
