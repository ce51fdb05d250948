/*
 * plot_impl.h: what the plot module's files share (not installed).
 *
 * plot_check.c validates a figure and maps data to drawn units (log10 for a
 * log axis, dB for a dB axis); plot_ticks.c makes tick labels; plot_draw.c
 * draws with PLplot; plot_data.c writes the drawn data as CSV.
 */
#ifndef VIBRA_PLOT_IMPL_H
#define VIBRA_PLOT_IMPL_H

#include <stddef.h>

#include "vibra/plot/plot.h"
#include "plot/plot_label_internal.h"

/* An axis range in drawn units (log10 of the data on a log axis, dB on a dB axis). */
typedef struct vb_plot_range {
    double lo, hi;
} vb_plot_range;

/* The page being drawn: size and character height, millimetres. */
typedef struct vb_plot_page {
    double w_mm, h_mm, ch_mm;
} vb_plot_page;

/* One panel's place on the page and what it shows. */
typedef struct vb_plot_frame {
    const vb_plot_page *page;
    double vx0, vx1, vy0, vy1; /* viewport, normalised device coordinates */
    vb_plot_range xr, yr;      /* window, drawn units */
    size_t x_target, y_target; /* wanted number of labelled linear ticks */
    int label_x, label_y;      /* draw tick labels and the axis label */
    double y_label_disp;       /* y label distance from the frame, character heights */
} vb_plot_frame;

/* Every check vb_plot_write promises; VB_EINVAL naming panel, series and point. */
int vb_plot_check(const vb_figure *fig, vb_error *err);

/* v in drawn units of axis a (the figure has passed vb_plot_check). */
double vb_plot_to_axis(const vb_axis *a, double v);

/* The x of point i of series s (i when s->x is NULL), in data units. */
double vb_plot_series_x(const vb_series *s, size_t i);

/* Ranges of every panel in drawn units, after vb_plot_check: fixed ranges as
 * given, fitted ones from the data with margins, shared ones merged. xr and yr
 * hold fig->n_panels entries. */
void vb_plot_ranges(const vb_figure *fig, vb_plot_range *xr, vb_plot_range *yr);

/* Colour range of a map in z units: zmin..zmax, or the data range. */
vb_plot_range vb_plot_map_zrange(const vb_colormap *m);

/* A figure made by the library with the memory it points into; fig comes
 * first, so vb_figure_free can find the rest. */
#define VB_PLOT_OWNED_BLOCKS 16
typedef struct vb_plot_owned {
    vb_figure fig;
    void *blocks[VB_PLOT_OWNED_BLOCKS];
    size_t n_blocks;
} vb_plot_owned;

/* n zeroed items of size bytes owned by o, or NULL (no memory, no slot left). */
void *vb_plot_owned_alloc(vb_plot_owned *o, size_t n, size_t size);

/* ---- plot_draw.c (PLplot) ---- */

/* s with PLplot's escape character '#' doubled, into buf of size n. */
void vb_plot_text(char *buf, size_t n, const char *s);
/* Approximate width of s drawn, in character heights. */
double vb_plot_text_width(const char *s);
/* Ticks of axis a over r, values in drawn units, inside r; t holds VB_PLOT_MAX_TICKS. */
size_t vb_plot_axis_ticks(const vb_axis *a, vb_plot_range r, size_t target, vb_tick *t);
/* Widest labelled tick, in character heights. */
double vb_plot_widest_label(const vb_tick *t, size_t n);
/* Set the house colours on the current stream (after plinit). */
void vb_plot_apply_theme(void);
/* Draw panel pn in frame f; buf holds 2 x the longest series. VB_ENOMEM possible. */
int vb_plot_draw_panel(const vb_plot_frame *f, const vb_panel *pn, double *buf);
/* The figure title at the top of the page. */
void vb_plot_title(const char *title);

#endif
