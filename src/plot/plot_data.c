/*
 * plot_data.c: vb_plot_write_data, the numbers a figure draws, as CSV.
 *
 * One row per point: panel and series (1-based), the series label, x and y
 * in drawn units (dB for a dB axis, data units otherwise; log axes keep the
 * data values, since a log axis only changes where they are drawn), and z
 * only for colour-map cells (series "map"). 17 significant digits, so the
 * numbers round-trip; the same checks as vb_plot_write run first, so no NaN
 * is ever written.
 */
#include <string.h>

#include "plot/plot_impl.h"
#include "vibra/write/outfile.h"

static void csv_text(FILE *f, const char *s)
{
    if (!s) return;
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (const char *p = s; *p; p++) {
        if (*p == '"') fputc('"', f);
        fputc(*p, f);
    }
    fputc('"', f);
}

/* y as drawn: dB values on a dB axis, data values otherwise. */
static double drawn_y(const vb_axis *a, double y)
{
    return a->scale == VB_AXIS_DB ? vb_plot_to_axis(a, y) : y;
}

static void write_series(FILE *f, const vb_panel *pn, size_t p, size_t k)
{
    const vb_series *s = &pn->series[k];
    for (size_t i = 0; i < s->n; i++) {
        fprintf(f, "%zu,%zu,", p + 1, k + 1);
        csv_text(f, s->label);
        fprintf(f, ",%.17g,%.17g,\n", vb_plot_series_x(s, i), drawn_y(&pn->y, s->y[i]));
    }
}

static void write_map(FILE *f, const vb_colormap *m, size_t p)
{
    for (size_t j = 0; j < m->ny; j++)
        for (size_t i = 0; i < m->nx; i++) {
            fprintf(f, "%zu,map,", p + 1);
            csv_text(f, m->label);
            fprintf(f, ",%.17g,%.17g,%.17g\n", m->x[i], m->y[j], m->z[i + m->nx * j]);
        }
}

int vb_plot_write_data(const vb_figure *fig, const char *path, vb_error *err)
{
    int s = vb_plot_check(fig, err);
    if (s) return s;
    vb_outfile o;
    if ((s = vb_outfile_open(&o, path, err))) return s;
    fputs("panel,series,label,x,y,z\n", o.f);
    for (size_t p = 0; p < fig->n_panels; p++) {
        const vb_panel *pn = &fig->panels[p];
        for (size_t k = 0; k < pn->n_series; k++)
            write_series(o.f, pn, p, k);
        if (pn->map) write_map(o.f, pn->map, p);
    }
    return vb_outfile_commit(&o, err);
}
