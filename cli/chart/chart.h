/* A chart described once (title, axes, series, legend, annotations) and drawn
 * by two renderers: chart_render_svg (deterministic text) and
 * chart_render_png (our rasteriser and font, through libpng). Both draw the
 * same scene, laid out by chart_layout. See docs/charts.md. */
#ifndef FAIRWAY_CLI_CHART_H
#define FAIRWAY_CLI_CHART_H

#include <stddef.h>
#include <stdint.h>

typedef struct chart chart;

typedef enum { CHART_X = 0, CHART_Y = 1 } chart_axis_id;
typedef enum { CHART_LINEAR = 0, CHART_LOG10 = 1 } chart_scale;
typedef enum {
    CHART_SERIES_LINE,
    CHART_SERIES_POINTS,
    CHART_SERIES_BARS,
    CHART_SERIES_HEATMAP,
    CHART_SERIES_HLINE,   /* horizontal reference line at a y value */
    CHART_SERIES_VLINE    /* vertical reference line at an x value */
} chart_series_kind;
typedef enum { CHART_LEGEND_TOP_RIGHT, CHART_LEGEND_TOP_LEFT, CHART_LEGEND_BOTTOM_RIGHT,
               CHART_LEGEND_BOTTOM_LEFT, CHART_LEGEND_NONE } chart_legend_pos;
typedef enum { CHART_ANCHOR_START, CHART_ANCHOR_MIDDLE, CHART_ANCHOR_END } chart_anchor;

/* The colour-blind-safe palette (Okabe & Ito): series i gets colour i mod CHART_PALETTE_N. */
#define CHART_PALETTE_N 8
uint32_t chart_palette(size_t i);   /* 0xRRGGBB */
/* The sequential colour scale of heat maps (viridis-like), t in [0, 1]. */
uint32_t chart_colour_scale(double t);

/* Builders. Text is UTF-8 and copied; data are copied. Functions returning
 * int give the series index (>= 0) or -1 (bad arguments or no memory). */
chart *chart_new(const char *title);
void chart_free(chart *c);
/* Quantity name and unit ("" for none): the axis label is "quantity [unit]". */
int chart_axis(chart *c, chart_axis_id a, const char *quantity, const char *unit, chart_scale scale);
/* A categorical linear axis: labelled ticks at 1..n (labels truncated to 31 bytes, n <= 64), range
 * 0.5..n + 0.5; place bars or points at x = 1..n. */
int chart_axis_categories(chart *c, chart_axis_id a, const char *const *labels, size_t n);
/* Fixed range instead of the automatic nice one; min < max (> 0 on a log axis). */
int chart_axis_range(chart *c, chart_axis_id a, double min, double max);
int chart_add_line(chart *c, const char *label, const double *x, const double *y, size_t n);
int chart_add_points(chart *c, const char *label, const double *x, const double *y, size_t n);
/* Bars centred on x of the given width in x units (0: 0.8 of the least spacing). */
int chart_add_bars(chart *c, const char *label, const double *x, const double *y, size_t n, double width);
/* nx x ny cells between edges xe[0..nx] and ye[0..ny]; z[j * nx + i] is the cell
 * (xe[i]..xe[i+1], ye[j]..ye[j+1]). Non-finite z leaves a cell empty. The colour
 * bar is labelled "quantity [unit]". */
int chart_add_heatmap(chart *c, const char *quantity, const char *unit, const double *xe, size_t nx,
                      const double *ye, size_t ny, const double *z);
int chart_add_hline(chart *c, const char *label, double y);
int chart_add_vline(chart *c, const char *label, double x);
/* Per-series style: palette colour index, dashed line, line width in px. */
int chart_series_style(chart *c, int series, size_t colour, int dashed, double width);
/* Text at data coordinates (x, y); '\n' breaks lines. */
int chart_annotate(chart *c, double x, double y, const char *text, chart_anchor anchor);
void chart_legend(chart *c, chart_legend_pos pos);

/* ---- the laid-out scene, shared by the renderers (logical px, y down) ---- */

typedef enum { CHART_PRIM_PATH, CHART_PRIM_RECT, CHART_PRIM_CIRCLE, CHART_PRIM_TEXT } chart_prim_kind;

typedef struct chart_prim {
    chart_prim_kind kind;
    uint32_t rgb;          /* colour 0xRRGGBB */
    double opacity;        /* 0..1 */
    int clip;              /* clipped to the plot area */
    /* path: polyline of n points (open), stroke width w, dashed */
    double *xy;
    size_t n;
    double w;
    int dashed;
    /* rect: x, y, rw, rh (filled); circle: x, y, r (filled) */
    double x, y, rw, rh, r;
    /* text: baseline start/middle/end at (x, y), size px, rotated 90 degrees anticlockwise if rot */
    char *text;
    double size;
    chart_anchor anchor;
    int rot, bold;
} chart_prim;

typedef struct chart_scene {
    double width, height;
    double px0, py0, px1, py1;  /* plot area */
    chart_prim *p;
    size_t n, cap;
} chart_scene;

/* Lay the chart out on a width x height canvas (logical px). 0, or -1 (no memory, bad size). */
int chart_layout(const chart *c, int width, int height, chart_scene *s);
void chart_scene_free(chart_scene *s);

/* Format v with `decimals` digits after the point, locale-independently, never "-0". */
void chart_fmt_fixed(char *buf, size_t len, double v, int decimals);

/* Renderers. 0 on success; -1 bad arguments (errno EINVAL), no memory (ENOMEM)
 * or an I/O error (errno set). The SVG is malloc'ed into *out. The PNG has
 * width*scale x height*scale pixels and is written atomically (temporary file
 * + rename); `scale` multiplies all sizes. */
int chart_render_svg(const chart *c, int width, int height, char **out);
int chart_render_png(const chart *c, int width, int height, double scale, const char *path);

#endif
