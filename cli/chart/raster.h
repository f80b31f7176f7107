/* Our anti-aliased rasteriser for the PNG charts: paths of closed polygons
 * filled with the non-zero rule into an RGB buffer, with exact horizontal
 * coverage and 16 sub-scanlines per pixel row, alpha blended; strokes are
 * built as polygons (segment quads, round joins, round/butt/square caps). */
#ifndef FAIRWAY_CLI_RASTER_H
#define FAIRWAY_CLI_RASTER_H

#include <stddef.h>
#include <stdint.h>

typedef struct raster {
    int w, h;
    uint8_t *px;   /* w*h*3 bytes, RGB, rows top to bottom */
} raster;

/* A w x h image filled with background colour 0xRRGGBB; NULL on bad size or no memory. */
raster *raster_new(int w, int h, uint32_t rgb);
void raster_free(raster *r);

typedef enum { RASTER_CAP_BUTT = 0, RASTER_CAP_ROUND = 1, RASTER_CAP_SQUARE = 2 } raster_cap;

/* A set of closed subpaths (each normalised to the same orientation, so
 * overlapping subpaths unite under the non-zero rule). */
typedef struct raster_path {
    double *xy;
    size_t n, cap;          /* points */
    size_t *start;
    size_t ns, scap;        /* subpaths: first point index */
    int oom;                /* an allocation failed; raster_fill then fails */
} raster_path;

void raster_path_init(raster_path *p);
void raster_path_free(raster_path *p);
void raster_path_clear(raster_path *p);
/* Add a closed polygon of n points. */
void raster_path_polygon(raster_path *p, const double *xy, size_t n);
void raster_path_rect(raster_path *p, double x, double y, double w, double h);
void raster_path_circle(raster_path *p, double cx, double cy, double r);
/* Add the outline of a polyline of n points stroked with width w (round joins). */
void raster_path_stroke(raster_path *p, const double *xy, size_t n, double w, raster_cap cap);
/* As raster_path_stroke, dashed: on, off lengths (pattern restarts at xy[0]). */
void raster_path_stroke_dashed(raster_path *p, const double *xy, size_t n, double w, raster_cap cap, double on,
                               double off);

typedef struct raster_clip {
    double x0, y0, x1, y1;
} raster_clip;

/* Fill p with colour 0xRRGGBBAA, limited to clip (NULL: the whole image).
 * Returns 0, or -1 when out of memory. */
int raster_fill(raster *r, const raster_path *p, uint32_t rgba, const raster_clip *clip);

#endif
