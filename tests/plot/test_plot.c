/*
 * test_plot.c: figures written as SVG, PNG and PDF; data checks; atomic output.
 *
 * Each plot kind is drawn to SVG and the file is checked with xmllint (it
 * must parse as XML) and by counting the paths drawn in each series' colour:
 * the cairo SVG surface writes one <path> per stroked polyline (PLplot splits
 * polylines longer than 256 points, so the series here are shorter) and one
 * per filled polygon (dots, bars). PNGs are checked for the requested pixel
 * size (IHDR), PDFs for the %PDF signature. Bad data must give VB_EINVAL and
 * leave no file, and a failed plot must not disturb an existing file.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include <criterion/redirect.h>
#include "vibra/modal/modal.h"
#include "vibra/io/model_io.h"
#include "vibra/plot/plot.h"

/* Okabe–Ito blue (0,114,178), vermillion (213,94,0), bluish green (0,158,115)
 * as the cairo SVG surface writes them. */
static const char *const rgb[3] = {"rgb(0%,44.705882%,69.803922%)", "rgb(83.529412%,36.862745%,0%)",
                                   "rgb(0%,61.960784%,45.098039%)"};

static char dir[64];

static void make_dir(void)
{
    snprintf(dir, sizeof dir, "/tmp/vibra-plot-XXXXXX");
    cr_assert(mkdtemp(dir));
}

static void remove_dir(void)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char p[512];
    while (d && (e = readdir(d)))
        if (e->d_name[0] != '.') {
            snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
            remove(p);
        }
    if (d) closedir(d);
    rmdir(dir);
}

TestSuite(plot, .init = make_dir, .fini = remove_dir);

static const char *in_dir(const char *name)
{
    static char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return p;
}

static size_t files_in_dir(void)
{
    size_t n = 0;
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)))
        n += e->d_name[0] != '.';
    if (d) closedir(d);
    return n;
}

/* <path> lines in svg whose style has all of a and b (b may be NULL). */
static size_t count_paths(const char *svg, const char *a, const char *b)
{
    size_t n = 0;
    for (const char *p = strstr(svg, "<path"); p; p = strstr(p + 1, "<path")) {
        const char *end = strchr(p, '\n');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        char *line = strndup(p, len);
        if (strstr(line, a) && (!b || strstr(line, b))) n++;
        free(line);
    }
    return n;
}

static size_t stroked(const char *svg, int color)
{
    return count_paths(svg, "fill:none", rgb[color]);
}

static size_t filled(const char *svg, int color)
{
    char fill[64];
    snprintf(fill, sizeof fill, "fill:%s", rgb[color]);
    return count_paths(svg, fill, NULL);
}

static int xml_ok(const char *path)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "xmllint --noout '%s' 2>/dev/null", path);
    return system(cmd) == 0;
}

static char *write_svg(const vb_figure *fig, const char *name)
{
    vb_error err;
    vb_error_clear(&err);
    int s = vb_plot_write(fig, in_dir(name), &err);
    cr_assert_eq(s, VB_OK, "vb_plot_write: %s", err.message);
    cr_assert(xml_ok(in_dir(name)), "%s does not parse as XML", name);
    return read_text(in_dir(name), NULL);
}

#define NPTS 100
static double xs[NPTS], ys[3][NPTS];

static void fill_data(void)
{
    for (int i = 0; i < NPTS; i++) {
        xs[i] = 1.0 + 99.0 * i / (NPTS - 1.0);
        for (int k = 0; k < 3; k++)
            ys[k][i] = (k + 1.0) * (1.0 + sin(0.1 * i + k)) + 0.1;
    }
}

Test(plot, line_svg_has_one_path_per_series_and_legend)
{
    fill_data();
    vb_series s[3] = {{.label = "a", .n = NPTS, .x = xs, .y = ys[0], .color = -1},
                      {.label = "b", .n = NPTS, .x = xs, .y = ys[1], .color = -1},
                      {.label = "c", .n = NPTS, .x = xs, .y = ys[2], .color = -1}};
    vb_panel p = {.x = {.label = "frequency (Hz)", .scale = VB_AXIS_LOG},
                  .y = {.label = "amplitude (m)", .scale = VB_AXIS_LOG},
                  .n_series = 3,
                  .series = s};
    vb_figure fig = {.title = "three series", .n_panels = 1, .panels = &p};
    char *svg = write_svg(&fig, "line.svg");
    for (int k = 0; k < 3; k++)
        cr_assert_eq(stroked(svg, k), 2, "series %d: %zu paths, want line + legend sample", k,
                     stroked(svg, k));
    free(svg);
}

Test(plot, single_series_has_no_legend)
{
    fill_data();
    vb_series s = {.label = "only", .n = NPTS, .x = xs, .y = ys[0], .color = -1};
    vb_panel p = {.x = {.label = "t (s)"}, .y = {.label = "x (m)"}, .n_series = 1, .series = &s};
    vb_figure fig = {.n_panels = 1, .panels = &p};
    char *svg = write_svg(&fig, "one.svg");
    cr_assert_eq(stroked(svg, 0), 1);
    free(svg);
}

Test(plot, stacked_bode_panels)
{
    fill_data();
    vb_series m[2] = {{.label = "a", .n = NPTS, .x = xs, .y = ys[0], .color = -1},
                      {.label = "b", .n = NPTS, .x = xs, .y = ys[1], .color = -1}};
    vb_series ph[2] = {{.label = "a", .n = NPTS, .x = xs, .y = ys[1], .color = -1},
                       {.label = "b", .n = NPTS, .x = xs, .y = ys[2], .color = -1}};
    vb_panel p[2] = {{.x = {.scale = VB_AXIS_LOG},
                      .y = {.label = "|H| (dB)", .scale = VB_AXIS_DB},
                      .n_series = 2,
                      .series = m},
                     {.x = {.label = "f (Hz)", .scale = VB_AXIS_LOG},
                      .y = {.label = "phase (°)"},
                      .n_series = 2,
                      .series = ph,
                      .legend = VB_LEGEND_NONE}};
    vb_figure fig = {.n_panels = 2, .panels = p, .share_x = 1};
    char *svg = write_svg(&fig, "bode.svg");
    for (int k = 0; k < 2; k++)
        cr_assert_eq(stroked(svg, k), 3, "two panels + one legend");
    free(svg);
}

Test(plot, stems_bars_scatter_draw_one_shape_per_point)
{
    double x[10], y[10];
    for (int i = 0; i < 10; i++) {
        x[i] = 10.0 * (i + 1);
        y[i] = 1.0 / (i + 1.0);
    }
    vb_series stem = {.n = 10, .x = x, .y = y, .style = VB_SERIES_STEM, .color = 0};
    vb_series bar = {.n = 4, .x = x, .y = y, .style = VB_SERIES_BAR, .color = 1};
    vb_series dots = {.n = 7, .x = x, .y = y, .style = VB_SERIES_SCATTER, .color = 2};
    vb_panel p[3] = {
        {.x = {.label = "f (Hz)"}, .y = {.label = "A (m)"}, .n_series = 1, .series = &stem},
        {.x = {.label = "mode"}, .y = {.label = "m (kg)"}, .n_series = 1, .series = &bar},
        {.x = {.label = "F (N)"}, .y = {.label = "x (m)"}, .n_series = 1, .series = &dots}};
    vb_figure fig = {.n_panels = 3, .panels = p, .n_cols = 3};
    char *svg = write_svg(&fig, "kinds.svg");
    cr_assert_eq(stroked(svg, 0), 10, "one stem line per point");
    cr_assert_eq(filled(svg, 0), 10, "one stem head per point");
    cr_assert_eq(filled(svg, 1), 4, "one bar per point");
    cr_assert_eq(filled(svg, 2), 7, "one dot per point");
    free(svg);
}

Test(plot, markers_and_colour_map)
{
    enum { NX = 20, NY = 15 };
    double x[NX], y[NY], z[NX * NY];
    for (int i = 0; i < NX; i++)
        x[i] = i * 0.5;
    for (int j = 0; j < NY; j++)
        y[j] = j * 2.0;
    for (int i = 0; i < NX * NY; i++)
        z[i] = sin(0.3 * i);
    vb_colormap m = {.nx = NX, .ny = NY, .x = x, .y = y, .z = z, .label = "PSD (dB)"};
    vb_marker mk[2] = {{.x = 2.0, .label = "1x"}, {.x = 4.0, .label = "2x"}};
    vb_panel p = {.x = {.label = "t (s)"},
                  .y = {.label = "f (Hz)"},
                  .map = &m,
                  .n_markers = 2,
                  .markers = mk};
    vb_figure fig = {.n_panels = 1, .panels = &p};
    char *svg = write_svg(&fig, "map.svg");
    size_t images = 0;
    for (const char *q = strstr(svg, "<image"); q; q = strstr(q + 1, "<image"))
        images++;
    cr_assert_eq(images, 2, "map and colour bar");
    cr_assert(count_paths(svg, "fill:none", "rgb(43.137255%,43.137255%,43.137255%)") >= 2,
              "dashed marker lines");
    free(svg);
}

Test(plot, png_has_requested_size_and_pdf_signature)
{
    fill_data();
    vb_series s = {.n = NPTS, .x = xs, .y = ys[0], .color = -1};
    vb_panel p = {.x = {.label = "t (s)"}, .y = {.label = "x (m)"}, .n_series = 1, .series = &s};
    vb_figure fig = {.n_panels = 1, .panels = &p, .width_px = 640, .height_px = 410};
    cr_assert_eq(vb_plot_write(&fig, in_dir("a.png"), NULL), VB_OK);
    size_t len;
    unsigned char *png = (unsigned char *)read_text(in_dir("a.png"), &len);
    cr_assert(len > 24 && memcmp(png, "\x89PNG\r\n\x1a\n", 8) == 0 &&
              memcmp(png + 12, "IHDR", 4) == 0);
    unsigned w = (unsigned)png[16] << 24 | png[17] << 16 | png[18] << 8 | png[19];
    unsigned h = (unsigned)png[20] << 24 | png[21] << 16 | png[22] << 8 | png[23];
    cr_assert_eq(w, 640);
    cr_assert_eq(h, 410);
    free(png);
    cr_assert_eq(vb_plot_write(&fig, in_dir("a.PDF"), NULL), VB_OK, "extension is case-blind");
    char *pdf = read_text(in_dir("a.PDF"), &len);
    cr_assert(len > 100 && strncmp(pdf, "%PDF", 4) == 0);
    free(pdf);
}

static vb_figure one_series(vb_panel *p, vb_series *s)
{
    memset(p, 0, sizeof *p);
    p->n_series = 1;
    p->series = s;
    vb_figure fig = {.n_panels = 1, .panels = p};
    return fig;
}

static void expect_rejected(const vb_figure *fig, const char *name, const char *why)
{
    vb_error err;
    vb_error_clear(&err);
    cr_assert_eq(vb_plot_write(fig, in_dir(name), &err), VB_EINVAL);
    cr_assert(strstr(err.message, why), "message '%s' lacks '%s'", err.message, why);
    struct stat st;
    cr_assert(stat(in_dir(name), &st) != 0, "%s exists after a failed plot", name);
    cr_assert_eq(files_in_dir(), 0, "a temporary file was left behind");
}

Test(plot, nan_inf_and_nonpositive_log_data_are_rejected)
{
    double x[4] = {1, 2, 3, 4}, y[4] = {1, 2, NAN, 4};
    vb_panel p;
    vb_series s = {.label = "v", .n = 4, .x = x, .y = y, .color = -1};
    vb_figure fig = one_series(&p, &s);
    expect_rejected(&fig, "nan.svg", "point 3: y is NaN");
    y[2] = 3;
    x[1] = INFINITY;
    expect_rejected(&fig, "inf.png", "point 2: x is infinite");
    x[1] = 2;
    y[0] = 0;
    p.y.scale = VB_AXIS_LOG;
    expect_rejected(&fig, "log.pdf", "point 1: y is <= 0 on a log axis");
    p.y.scale = VB_AXIS_DB;
    expect_rejected(&fig, "db.svg", "0 on a dB axis");
    p.y.scale = VB_AXIS_LINEAR;
    s.n = 0;
    expect_rejected(&fig, "empty.svg", "no data");
}

Test(plot, unknown_extension_is_eunsupported)
{
    double y[2] = {1, 2};
    vb_panel p;
    vb_series s = {.n = 2, .y = y, .color = -1};
    vb_figure fig = one_series(&p, &s);
    vb_error err;
    cr_assert_eq(vb_plot_write(&fig, in_dir("fig.jpg"), &err), VB_EUNSUPPORTED);
    cr_assert_eq(vb_status_exit_code(err.status), 2);
    cr_assert_eq(vb_plot_write(&fig, in_dir("noext"), NULL), VB_EUNSUPPORTED);
    cr_assert_eq(files_in_dir(), 0);
    cr_assert(!vb_plot_format_ok("a.svg.txt") && vb_plot_format_ok("dir.x/a.Svg"));
}

Test(plot, failed_plot_keeps_the_old_file)
{
    double y[3] = {1, 2, 3};
    vb_panel p;
    vb_series s = {.n = 3, .y = y, .color = -1};
    vb_figure fig = one_series(&p, &s);
    cr_assert_eq(vb_plot_write(&fig, in_dir("keep.svg"), NULL), VB_OK);
    size_t n0;
    char *before = read_text(in_dir("keep.svg"), &n0);
    y[1] = NAN;
    cr_assert_eq(vb_plot_write(&fig, in_dir("keep.svg"), NULL), VB_EINVAL);
    size_t n1;
    char *after = read_text(in_dir("keep.svg"), &n1);
    cr_assert(n0 == n1 && memcmp(before, after, n0) == 0, "old file changed");
    cr_assert_eq(files_in_dir(), 1, "only the old file remains");
    free(before);
    free(after);
    y[1] = 2;
    cr_assert_eq(vb_plot_write(&fig, "/nonexistent-dir/x.svg", NULL), VB_EIO);
}

Test(plot, svg_string_and_repeatable_output)
{
    fill_data();
    vb_series s = {.label = "a", .n = NPTS, .x = xs, .y = ys[0], .color = -1};
    vb_panel p = {.x = {.label = "t (s)"}, .y = {.label = "x (m)"}, .n_series = 1, .series = &s};
    vb_figure fig = {.n_panels = 1, .panels = &p};
    char *a = NULL, *b = NULL;
    size_t na = 0, nb = 0;
    cr_assert_eq(vb_plot_svg(&fig, &a, &na, NULL), VB_OK);
    cr_assert_eq(vb_plot_svg(&fig, &b, &nb, NULL), VB_OK);
    cr_assert(strstr(a, "<svg") && na == strlen(a));
    /* cairo numbers its surfaces process-wide: blank out id="surfaceN" */
    for (char *t = a; (t = strstr(t, "id=\"surface")); t++)
        for (char *d = t + 11; *d >= '0' && *d <= '9'; d++)
            *d = '0';
    for (char *t = b; (t = strstr(t, "id=\"surface")); t++)
        for (char *d = t + 11; *d >= '0' && *d <= '9'; d++)
            *d = '0';
    cr_assert(na == nb && memcmp(a, b, na) == 0, "same figure, same SVG: streams end cleanly");
    free(a);
    free(b);
}

Test(plot, data_csv_is_what_is_drawn)
{
    double x[3] = {1, 2, 3}, y[3] = {1, 10, 0.1};
    vb_series s[2] = {{.label = "H, driving point", .n = 3, .x = x, .y = y, .color = -1},
                      {.label = "b", .n = 2, .x = x, .y = y, .color = -1}};
    vb_panel p = {.y = {.scale = VB_AXIS_DB}, .n_series = 2, .series = s};
    vb_figure fig = {.n_panels = 1, .panels = &p};
    cr_assert_eq(vb_plot_write_data(&fig, in_dir("d.csv"), NULL), VB_OK);
    char *csv = read_text(in_dir("d.csv"), NULL);
    cr_assert(strncmp(csv, "panel,series,label,x,y,z\n", 25) == 0);
    size_t rows = 0;
    for (const char *q = csv; *q; q++)
        rows += *q == '\n';
    cr_assert_eq(rows, 1 + 3 + 2);
    /* second row: 20 log10(10) = 20 dB, label quoted for its comma */
    const char *row2 = strchr(strchr(csv, '\n') + 1, '\n') + 1;
    const char *want = "1,1,\"H, driving point\",2,";
    cr_assert(strncmp(row2, want, strlen(want)) == 0, "row: %.40s", row2);
    check_close(strtod(row2 + strlen(want), NULL), 20.0, 1e-15, 0);
    free(csv);
}

Test(plot, mode_shape_figure_of_three_storey_building)
{
    vb_model *model = NULL;
    vb_system sys;
    vb_modes modes;
    vb_error err;
    load_modes("examples/three-storey.yaml", &model, &sys, &modes);
    vb_figure *fig = NULL;
    cr_assert_eq(vb_plot_modes_figure(model, &modes, NULL, &fig, &err), VB_OK);
    cr_assert_eq(fig->n_panels, 3);
    for (size_t m = 0; m < 3; m++) {
        const vb_series *s = &fig->panels[m].series[0];
        cr_assert_eq(s->n, 4, "ground + three floors");
        check_close(s->x[0], 0.0, 0, 0);
        double big = 0;
        for (size_t i = 0; i < s->n; i++) {
            big = fmax(big, fabs(s->x[i]));
            check_close(s->y[i], (double)i, 0, 0);
        }
        check_close(big, 1.0, 1e-15, 0);
        /* shape is proportional to the mass-normalised mode */
        double ratio = s->x[3] / modes.shape_full[2 + 3 * m];
        for (size_t d = 0; d < 3; d++)
            check_close(s->x[d + 1], ratio * modes.shape_full[d + 3 * m], 1e-14, 1e-15);
        char want[64];
        snprintf(want, sizeof want, "mode %zu · %.4g Hz", m + 1, modes.freq_hz[m]);
        cr_assert_str_eq(fig->panels[m].title, want);
    }
    char *svg = write_svg(fig, "modes.svg");
    cr_assert_eq(stroked(svg, 0), 3, "one shape line per mode");
    cr_assert_eq(filled(svg, 0), 12, "a dot per level and mode");
    free(svg);
    vb_figure_free(fig);
    vb_modes_free(&modes);
    vb_system_free(&sys);
    vb_model_free(model);
}

/* Seeded random figures (kinds, scales, ranges, sizes, sometimes bad data):
 * every call returns VB_OK or VB_EINVAL, valid ones give an SVG, and PLplot
 * never writes to stderr (all its complaints are caught by our checks). */
static void random_series(vb_series *s, double *x, double *y, size_t n, unsigned long long *seed,
                          int logx, int logy)
{
    double base = 1e-3 + 1e3 * test_rand(seed);
    for (size_t i = 0; i < n; i++) {
        x[i] = logx ? base * pow(10.0, 4.0 * (double)i / (double)n) : -5 + 10 * test_rand(seed);
        y[i] = logy ? pow(10.0, -6 + 12 * test_rand(seed)) : -1e3 + 2e3 * test_rand(seed);
    }
    if (test_rand(seed) < 0.1) y[n / 2] = test_rand(seed) < 0.5 ? NAN : 0.0;
    s->n = n;
    s->x = x;
    s->y = y;
    s->style = (vb_series_style)(test_rand(seed) * 5);
    s->color = -1;
    s->label = test_rand(seed) < 0.7 ? "series #1 <a&b>" : NULL;
}

Test(plot, random_figures_never_break_plplot, .init = cr_redirect_stderr)
{
    unsigned long long seed = 2385;
    enum { N = 40 };
    static double x[3][N], y[3][N];
    size_t good = 0, refused = 0;
    for (int trial = 0; trial < 60; trial++) {
        vb_series s[3];
        vb_panel p[2];
        memset(s, 0, sizeof s);
        memset(p, 0, sizeof p);
        size_t np = 1 + (test_rand(&seed) < 0.5);
        int logx = test_rand(&seed) < 0.5, logy = test_rand(&seed) < 0.4;
        for (size_t k = 0; k < np; k++) {
            p[k].x.scale = logx ? VB_AXIS_LOG : VB_AXIS_LINEAR;
            p[k].y.scale = logy                     ? VB_AXIS_LOG
                           : test_rand(&seed) < 0.3 ? VB_AXIS_DB
                                                    : VB_AXIS_LINEAR;
            p[k].x.label = "x (m)";
            p[k].y.label = "y (#)";
            size_t ns = 1 + (size_t)(test_rand(&seed) * 2.99);
            if (k == 1) ns = 1;
            for (size_t j = 0; j < ns; j++)
                random_series(&s[k + j], x[k + j], y[k + j],
                              1 + (size_t)(test_rand(&seed) * (N - 1)), &seed, logx, logy);
            p[k].n_series = ns;
            p[k].series = &s[k];
        }
        vb_figure fig = {.title = "random",
                         .n_panels = np,
                         .panels = p,
                         .share_x = test_rand(&seed) < 0.5,
                         .width_px = 100 + (int)(test_rand(&seed) * 1000)};
        char *svg = NULL;
        size_t len = 0;
        vb_error err;
        int st = vb_plot_svg(&fig, &svg, &len, &err);
        cr_assert(st == VB_OK || st == VB_EINVAL, "trial %d: status %d (%s)", trial, st,
                  err.message);
        cr_assert(st != VB_OK || (svg && strstr(svg, "</svg>")), "trial %d: no SVG", trial);
        free(svg);
        good += st == VB_OK;
        refused += st == VB_EINVAL;
    }
    cr_assert(good >= 20 && refused >= 3, "%zu drawn, %zu refused: both paths exercised", good,
              refused);
    fflush(stderr);
    cr_assert_stderr_eq_str("", "PLplot printed something");
}
