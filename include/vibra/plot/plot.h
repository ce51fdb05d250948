/*
 * vibra/plot/plot.h: figures of results as SVG, PNG or PDF files (PLplot + cairo).
 *
 * A figure is plain data: a title and one or more panels laid out in a grid
 * (stacked panels sharing the x axis give a Bode plot: magnitude over phase).
 * Each panel has an x and a y axis (label with its unit, linear, logarithmic
 * or — for y — in dB, fixed or automatic range, optional custom ticks), a list
 * of series (line, scatter, stems, bars, line with points), vertical marker
 * lines with labels (resonances, operating speeds, fault frequencies) and an
 * optional 2-D colour map with a colour bar (spectrograms, stability maps).
 * Build a vb_figure on the stack, point it at your arrays and call
 * vb_plot_write; the library copies nothing and keeps nothing.
 *
 * Every figure uses one house theme: white background, the Okabe–Ito
 * colour-blind-safe palette in series order, light grid lines, a sans-serif
 * font, axis labels, a legend when a panel has more than one labelled series,
 * log decades labelled 10⁻², 10⁻¹, 10⁰, ...
 *
 * The output format comes from the file extension: ".svg", ".png" or ".pdf"
 * (case-insensitive); anything else is VB_EINVAL. Output goes through
 * vb_outfile, so a failed plot leaves no file behind. Data are checked before
 * PLplot sees them: NaN or Inf, a value <= 0 on a log axis, |y| = 0 on a dB
 * axis, an empty series or an empty range is VB_EINVAL naming the panel,
 * series and point, and nothing is written.
 *
 * The types here need nothing; the functions need PLplot and exist only when
 * the library was built with it (then VIBRA_HAVE_PLOT is defined), so code
 * can describe a figure unconditionally and draw it only #ifdef VIBRA_HAVE_PLOT.
 * Thread safety: PLplot keeps global stream state, so draw one figure at a
 * time (each call creates and ends its own PLplot stream).
 *
 * Tested (tests/test_plot.c, tests/test_plot_ticks.c): every plot kind written
 * as SVG parses as XML and has the expected paths per series colour; PNG has
 * the requested pixel size, PDF the %PDF signature; bad data is refused with
 * no file left and an older file untouched; tick labels for ranges of 1, 3,
 * 3.9, 8 and 20 decades match hand-written lists. See docs/plots.md.
 */
#ifndef VIBRA_PLOT_H
#define VIBRA_PLOT_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/modal/modal.h"
#include "vibra/model/model.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Number of colours in the series palette (Okabe–Ito without yellow on white:
 * blue, vermillion, bluish green, orange, reddish purple, sky blue, black, grey). */
#define VB_PLOT_PALETTE_SIZE 8

typedef enum vb_series_style {
    VB_SERIES_LINE = 0,   /* polyline through the points in order */
    VB_SERIES_SCATTER,    /* a dot at each point, no line (Poincaré, bifurcation) */
    VB_SERIES_STEM,       /* a vertical line from y = 0 (or the axis bottom) to each point */
    VB_SERIES_BAR,        /* a filled bar from y = 0 (or the axis bottom) at each x */
    VB_SERIES_LINE_POINTS /* polyline with a dot at each point (mode shapes) */
} vb_series_style;

/* One data series. x and y hold n finite values each (n >= 1); x may be NULL,
 * then the points are at x = 0, 1, ..., n-1. */
typedef struct vb_series {
    const char *label; /* legend text, with units if they differ per series; NULL: none */
    size_t n;
    const double *x;
    const double *y;
    vb_series_style style;
    int color;         /* palette index 0..VB_PLOT_PALETTE_SIZE-1, or -1 (automatic:
                          the series' position in its panel) */
    int dashed;        /* 1: dashed line */
    double line_width; /* line width in points; 0: the theme's (1.5) */
    double bar_width;  /* bars: width in x units (> 0); 0: 0.8 x the smallest spacing */
} vb_series;

/* A vertical line across the panel at x, with an optional label at its top. */
typedef struct vb_marker {
    double x;          /* in x-axis units; finite (> 0 on a log axis) */
    const char *label; /* e.g. "f1 = 1.23 Hz"; NULL: no label */
} vb_marker;

typedef enum vb_axis_scale {
    VB_AXIS_LINEAR = 0,
    VB_AXIS_LOG, /* log10; every value must be > 0; decades labelled 10ⁿ */
    VB_AXIS_DB   /* y only: draws 20 log10(|y| / db_ref) on a linear axis */
} vb_axis_scale;

typedef struct vb_axis {
    const char *label; /* quantity and unit, "frequency (Hz)"; NULL: none */
    vb_axis_scale scale;
    double db_ref;   /* VB_AXIS_DB reference (> 0); 0: 1 */
    double min, max; /* range in data units (in dB for a dB axis); min == max
                        (e.g. both 0): fitted to the data; else min < max */
    size_t n_ticks;  /* > 0: only these ticks, at tick_at[i] labelled tick_labels[i] */
    const double *tick_at;
    const char *const *tick_labels;
} vb_axis;

/* A 2-D colour map under the panel's series: cell (i, j) is centred at
 * (x[i], y[j]) and coloured by z[i + nx*j] (column-major, x varying fastest).
 * x and y are ascending and evenly spaced; linear panel axes only. */
typedef struct vb_colormap {
    size_t nx, ny; /* >= 2 each */
    const double *x, *y, *z;
    const char *label; /* colour-bar label with unit, "PSD (dB re 1 g²/Hz)" */
    double zmin, zmax; /* colour range; zmin == zmax: the data range */
} vb_colormap;

typedef enum vb_legend_mode {
    VB_LEGEND_AUTO = 0, /* when the panel has more than one labelled series */
    VB_LEGEND_NONE,
    VB_LEGEND_SHOW /* whenever a series has a label */
} vb_legend_mode;

typedef struct vb_panel {
    const char *title; /* above the panel; NULL: none */
    vb_axis x, y;
    size_t n_series;
    const vb_series *series;
    size_t n_markers;
    const vb_marker *markers;
    const vb_colormap *map; /* NULL: none */
    vb_legend_mode legend;
} vb_panel;

typedef struct vb_figure {
    const char *title;       /* above everything; NULL: none */
    size_t n_panels;         /* >= 1 */
    const vb_panel *panels;  /* laid out row by row */
    size_t n_cols;           /* panels per row; 0 or 1: one column */
    int share_x;             /* 1: every panel gets the x range of all panels, and only the
                                bottom row labels x (stacked Bode, displacement/velocity/...) */
    int share_y;             /* 1: every panel gets the y range of all panels, and only the
                                left column labels y (mode shapes side by side) */
    int width_px, height_px; /* PNG size in pixels, SVG/PDF size in points; 0: 800 x 500 */
} vb_figure;

/* Draw fig into path; the format comes from the extension (.svg .png .pdf).
 * Errors: VB_EUNSUPPORTED (an extension other than those), VB_EINVAL (data or
 * layout, naming what is wrong; nothing written), VB_EIO (the file; nothing
 * left behind), VB_ENOMEM. */
int vb_plot_write(const vb_figure *fig, const char *path, vb_error *err);

/* The figure as an SVG document in a malloc'ed NUL-terminated string the
 * caller frees (for inlining in HTML). Same checks as vb_plot_write. */
int vb_plot_svg(const vb_figure *fig, char **svg, size_t *len, vb_error *err);

/* Write exactly the data fig draws, as CSV through vb_outfile ("-" = stdout):
 * header "panel,series,label,x,y,z", one row per point; x and y in the units
 * drawn (dB values for a dB axis); z only for colour-map cells (series "map").
 * 17 significant digits. Same data checks as vb_plot_write. */
int vb_plot_write_data(const vb_figure *fig, const char *path, vb_error *err);

/* 1 if path ends in an extension vb_plot_write accepts. */
int vb_plot_format_ok(const char *path);

/* ---- axis ticks (pure functions, used by the renderer, testable alone) ---- */

#define VB_PLOT_TICK_LABEL_MAX 32
#define VB_PLOT_MAX_TICKS      64

typedef struct vb_tick {
    double value;                       /* in data units */
    int labelled;                       /* 1: major tick with a label; 0: minor tick */
    char label[VB_PLOT_TICK_LABEL_MAX]; /* UTF-8, e.g. "10⁻²", "0.5", "" for minor ticks */
} vb_tick;

/* Ticks of a log10 axis over [lo, hi], 0 < lo < hi, finite. Decades inside the
 * range are labelled "10ⁿ" (Unicode superscripts); beyond 10 decades every
 * k-th decade is labelled so at most 10 labels remain; minor ticks at
 * 2..9 x 10ⁿ when the range spans at most 6 decades. When the range spans
 * less than two decades, 1, 2 and 5 x 10ⁿ are labelled as plain numbers
 * ("0.2", "50"), and when that gives fewer than two labels the linear ticks
 * are used. Fills at most max ticks (VB_PLOT_MAX_TICKS is always enough) in
 * ascending order; *n gets the count. VB_EINVAL for a bad range. */
int vb_plot_log_ticks(double lo, double hi, vb_tick *ticks, size_t max, size_t *n, vb_error *err);

/* Ticks of a linear axis over [lo, hi], lo < hi, finite: about target (>= 2)
 * labelled ticks at a "nice" step of 1, 2 or 5 x 10ⁿ, with minor ticks between
 * them. Labels use the fewest decimals that tell the ticks apart. */
int vb_plot_linear_ticks(double lo, double hi, size_t target, vb_tick *ticks, size_t max, size_t *n,
                         vb_error *err);

/* ---- figures built by the library ---- */

typedef struct vb_modeshape_opts {
    size_t max_modes; /* draw modes 1..max_modes (elastic ones); 0: all, at most 6.
                         Default 0. */
    int vertical;     /* 1: DOFs up the y axis like floors, one panel per mode side by side
                         (buildings, chains); 0: DOFs along x, all modes in one panel with a
                         legend (shafts); -1: vertical unless every DOF is a rotation.
                         Default -1. */
    int ground;       /* 1: start each shape at a ground point of zero amplitude when
                         the model has an element to ground. Default 1. */
} vb_modeshape_opts;

vb_modeshape_opts vb_modeshape_opts_default(void);

/* A mode-shape figure of modes (shape_full, at every model DOF in model
 * order): each mode's amplitudes, scaled so the largest |amplitude| is 1,
 * joined in DOF order and labelled "mode j · f Hz". The figure and every array
 * it points to are owned by the caller: free with vb_figure_free (only for
 * figures made by this library). VB_EINVAL when there is no elastic mode. */
int vb_plot_modes_figure(const vb_model *model, const vb_modes *modes,
                         const vb_modeshape_opts *opts, vb_figure **fig, vb_error *err);
void vb_figure_free(vb_figure *fig);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
