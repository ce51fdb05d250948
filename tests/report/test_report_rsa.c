/*
 * test_report_rsa.c: the report's response-spectrum section for the
 * three-storey example under a synthetic code-like spectrum: the section,
 * its facts (base shear equal to vb_rsa_solve's), one table row per mode,
 * the 90 %-mass warning only when it applies, the figure (its text is
 * drawn as glyphs, so the period labels are not searchable), and a spectrum too short for the modes
 * refused.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "report/report_impl.h"
#include "vibra/modal/modal.h"
#include "vibra/report/report_rsa.h"
#include "vibra/io/spectrum_read.h"
#include "vibra/write/spectra_write.h"

static size_t count(const char *s, const char *what)
{
    size_t n = 0;
    for (const char *p = strstr(s, what); p; p = strstr(p + 1, what))
        n++;
    return n;
}

/* A code-like PSA(T) (m/s²): rising to a plateau 2.5·ag at 0.1..0.5 s, then
 * falling as 1/T, ag = 2 m/s²; 0.02 .. 4 s, written as CSV with a comment. */
static char *spectrum_csv(void)
{
    char *text = malloc(8192);
    cr_assert(text);
    size_t len = (size_t)snprintf(text, 8192, "# synthetic design spectrum\nperiod_s,psa_m_s2\n");
    for (int i = 0; i <= 60; i++) {
        double T = 0.02 * pow(200.0, i / 60.0);
        double psa = T < 0.1 ? 2 * (1 + 1.5 * T / 0.1) : T <= 0.5 ? 5.0 : 5.0 * 0.5 / T;
        len += (size_t)snprintf(text + len, 8192 - len, "%.17g,%.17g\n", T, psa);
    }
    char *path = write_temp(text, ".csv");
    free(text);
    cr_assert(path);
    return path;
}

typedef struct fixture {
    vb_model *model;
    vb_system sys;
    vb_modes modes;
    double *t, *a;
    vb_design_spectrum sp;
    char *csv;
} fixture;

static void setup(fixture *f)
{
    vb_error err;
    load_modes("examples/three-storey.yaml", &f->model, &f->sys, &f->modes);
    f->csv = spectrum_csv();
    cr_assert_eq(vb_design_spectrum_read(f->csv, 0.05, &f->t, &f->a, &f->sp.n, &err), VB_OK, "%s",
                 err.message);
    f->sp.period_s = f->t, f->sp.psa_m_s2 = f->a;
}

static void teardown(fixture *f)
{
    remove(f->csv);
    free(f->csv), free(f->t), free(f->a);
    vb_modes_free(&f->modes);
    vb_system_free(&f->sys);
    vb_model_free(f->model);
}

/* The section's HTML for opts (written and read back); *r gets vb_rsa_solve's results. */
static char *section_html(fixture *f, const vb_rsa_opts *o, vb_rsa *r)
{
    vb_error err;
    vb_report *rep = NULL;
    cr_assert_eq(vb_report_create("rsa", NULL, &rep, &err), VB_OK);
    cr_assert_eq(vb_report_rsa(rep, f->model, &f->sys, &f->modes, &f->sp, "design.csv", o, &err),
                 VB_OK, "%s", err.message);
    char *path = write_temp("", ".html");
    cr_assert_eq(vb_report_write(rep, path, &err), VB_OK);
    vb_report_free(rep);
    char *html = read_text(path, NULL);
    remove(path);
    free(path);
    cr_assert_eq(vb_rsa_solve(f->model, &f->sys, &f->modes, &f->sp, o, r, &err), VB_OK);
    return html;
}

Test(report_rsa, section_facts_and_per_mode_rows)
{
    fixture f;
    setup(&f);
    vb_rsa_opts o = vb_rsa_opts_default();
    o.combine = VB_RSA_SRSS;
    vb_rsa r;
    char *html = section_html(&f, &o, &r);
    cr_assert(strstr(html, ">Response-spectrum analysis</h2>"));
    cr_assert(strstr(html, "<dd>design.csv</dd>"));
    cr_assert(strstr(html, "<dd>SRSS"));
    char want[128], q[VB_REPORT_CELL];
    vb_report_quantity(q, sizeof q, r.base_shear_n, "N");
    snprintf(want, sizeof want, "<dt>base shear</dt><dd>%s</dd>", q);
    cr_assert(strstr(html, want), "base shear %s (vb_rsa: %.17g N)", want, r.base_shear_n);
    cr_assert_eq(r.n_modes, 3);
    for (size_t j = 0; j < r.n_modes; j++) {
        char t[VB_REPORT_CELL];
        vb_report_quantity(t, sizeof t, r.period_s[j], "");
        snprintf(want, sizeof want, "<tr><td class=\"num\">%zu</td><td class=\"num\">%s</td>",
                 j + 1, t);
        cr_assert(strstr(html, want), "mode row %s", want);
    }
    cr_assert(strstr(html, "<td>floor2-floor3</td>"), "storey shear table names the springs");
    cr_assert_eq(count(html, "<svg"), 1);
    cr_assert(!strstr(html, "Warning:"), "all modes carry 100 %% of the mass");
    cr_assert(!strstr(html, ">nan<") && !strstr(html, ">inf<"));
    free(html);
    vb_rsa_free(&r);
    teardown(&f);
}

Test(report_rsa, mass_warning_with_one_mode)
{
    fixture f;
    setup(&f);
    vb_rsa_opts o = vb_rsa_opts_default();
    o.n_modes = 1;
    vb_rsa r;
    char *html = section_html(&f, &o, &r);
    cr_assert(r.mass_warning && r.mass_pct_included < 90);
    cr_assert(strstr(html, "Warning: the 1 modes included carry"));
    cr_assert(strstr(html, "<dd>CQC"));
    free(html);
    vb_rsa_free(&r);
    teardown(&f);
}

Test(report_rsa, spectrum_not_covering_the_modes_is_refused)
{
    fixture f;
    setup(&f);
    double t[2] = {1, 2}, a[2] = {3, 3};
    vb_design_spectrum sp = {2, t, a};
    vb_report *rep = NULL;
    vb_error err;
    cr_assert_eq(vb_report_create("rsa", NULL, &rep, &err), VB_OK);
    cr_assert_eq(vb_report_rsa(rep, f.model, &f.sys, &f.modes, &sp, NULL, NULL, &err), VB_ERANGE);
    vb_report_free(rep);
    teardown(&f);
}
