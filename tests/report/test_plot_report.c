/*
 * test_plot_report.c: the HTML report: sections, escaping, tables, inline
 * figures with ids kept apart, the model and modes sections, atomic output.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "vibra/modal/modal.h"
#include "vibra/io/model_io.h"
#include "vibra/report/report.h"

static size_t count(const char *s, const char *what)
{
    size_t n = 0;
    for (const char *p = strstr(s, what); p; p = strstr(p + 1, what))
        n++;
    return n;
}

/* 1 if some id="..." value occurs twice in html. */
static int duplicate_ids(const char *html)
{
    for (const char *p = strstr(html, " id=\""); p; p = strstr(p + 1, " id=\"")) {
        const char *v = p + 5, *end = strchr(v, '"');
        char needle[160];
        snprintf(needle, sizeof needle, " id=\"%.*s\"", (int)(end - v), v);
        if (strstr(end, needle)) return 1;
    }
    return 0;
}

static char *temp_html(void)
{
    char *path = write_temp("", ".html");
    cr_assert(path);
    return path;
}

Test(report, sections_tables_figures_and_escaping)
{
    vb_report *rep = NULL;
    vb_error err;
    cr_assert_eq(vb_report_create("Rotor <A> & B", "run 1", &rep, &err), VB_OK);
    cr_assert_eq(vb_report_section(rep, "Frequency response", &err), VB_OK);
    cr_assert_eq(vb_report_paragraph(rep, "k < 2 & m > 1", &err), VB_OK);
    const char *header[2] = {"f (Hz)", "|H| (m/N)"};
    const char *cells[4] = {"1.5", "2e-6", "3", NULL};
    const int numeric[2] = {1, 1};
    vb_report_table t = {.caption = "peaks",
                         .n_cols = 2,
                         .n_rows = 2,
                         .header = header,
                         .cells = cells,
                         .numeric = numeric};
    cr_assert_eq(vb_report_table_add(rep, &t, &err), VB_OK);
    double y[3] = {1, 3, 2};
    vb_series s = {.label = "a", .n = 3, .y = y, .color = -1};
    vb_panel p = {.x = {.label = "t (s)"}, .y = {.label = "x (m)"}, .n_series = 1, .series = &s};
    vb_figure fig = {.title = "first", .n_panels = 1, .panels = &p};
    cr_assert_eq(vb_report_figure(rep, &fig, "one", &err), VB_OK);
    cr_assert_eq(vb_report_section(rep, "Spectra", &err), VB_OK);
    cr_assert_eq(vb_report_figure(rep, &fig, "two", &err), VB_OK);
    y[1] = 1.0 / 0.0;
    cr_assert_eq(vb_report_figure(rep, &fig, "bad", &err), VB_EINVAL, "bad data is refused");
    char *path = temp_html();
    cr_assert_eq(vb_report_write(rep, path, &err), VB_OK);
    vb_report_free(rep);
    char *html = read_text(path, NULL);
    cr_assert(strncmp(html, "<!DOCTYPE html>", 15) == 0);
    cr_assert(strstr(html, "<title>Rotor &lt;A&gt; &amp; B</title>"));
    cr_assert(strstr(html, "<p>k &lt; 2 &amp; m &gt; 1</p>"));
    cr_assert(strstr(html, "<a href=\"#s2\">Spectra</a>"), "contents list the sections");
    cr_assert(strstr(html, "<td class=\"num\">2e-6</td>"));
    cr_assert_eq(count(html, "<svg"), 2, "two inline figures, the bad one left out");
    cr_assert_eq(count(html, "<?xml"), 0, "XML declarations stripped");
    cr_assert(strstr(html, "role=\"img\"><title>one</title>"), "figure titled by its caption");
    cr_assert(strstr(html, "id=\"f1-glyph") && strstr(html, "id=\"f2-glyph"));
    cr_assert(!duplicate_ids(html), "ids of the two figures collide");
    cr_assert_eq(count(html, "xlink:href=\"#glyph"), 0, "every glyph reference prefixed");
    cr_assert_eq(count(html, "<script"), 0);
    free(html);
    remove(path);
    free(path);
}

Test(report, model_and_modes_sections_of_three_storey)
{
    vb_model *model = NULL;
    vb_system sys;
    vb_modes modes;
    vb_error err;
    load_modes("examples/three-storey.yaml", &model, &sys, &modes);
    vb_report *rep = NULL;
    cr_assert_eq(vb_report_create(model->name, NULL, &rep, &err), VB_OK);
    cr_assert_eq(vb_report_model(rep, model, &sys, &err), VB_OK);
    cr_assert_eq(vb_report_modes(rep, model, &modes, &err), VB_OK);
    char *path = temp_html();
    cr_assert_eq(vb_report_write(rep, path, &err), VB_OK);
    char *html = read_text(path, NULL);
    /* total mass 2e5 + 2e5 + 1e5 kg; first frequency as the modal solver gives it */
    cr_assert(strstr(html, "<dd>500\xe2\x80\xaf"
                           "000 kg</dd>"),
              "total mass, narrow space");
    cr_assert(strstr(html, "1.8×10⁸ N/m"), "storey stiffness with unit");
    char f1[32];
    snprintf(f1, sizeof f1, "<td class=\"num\">%.4g</td>", modes.freq_hz[0]);
    cr_assert(strstr(html, f1), "mode 1 frequency %s", f1);
    cr_assert(strstr(html, "<th scope=\"col\" class=\"num\">f (Hz)</th>"));
    cr_assert_eq(count(html, "<svg"), 1);
    /* mode 2 of this building is (-1/2, -1/2, 1) in closed form: with storey
     * stiffnesses 3k, 2k, k and masses 2m, 2m, m, K phi = 1.5 (k/m) M phi */
    cr_assert_eq(count(html, ">−0.5000<"), 2, "mode-2 shape in the shape table");
    cr_assert(strstr(html, "Mode shapes"));
    free(html);
    /* an unwritable place is an I/O error */
    cr_assert_eq(vb_report_write(rep, "/nonexistent-dir/r.html", &err), VB_EIO);
    vb_report_free(rep);
    remove(path);
    free(path);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}
