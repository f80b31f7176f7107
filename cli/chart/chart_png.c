/* PNG renderer of the chart scene: our rasteriser and stroke font, written with libpng. */
#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "chart/chart.h"
#include "chart/font.h"
#include "chart/raster.h"
#include "outfile.h"

typedef struct text_ctx {
    raster_path *path;
    double w;
} text_ctx;

static void text_stroke(void *ctx, const double *xy, size_t n)
{
    text_ctx *t = ctx;
    raster_path_stroke(t->path, xy, n, t->w, RASTER_CAP_ROUND);
}

static uint32_t rgba(uint32_t rgb, double opacity)
{
    double a = opacity < 0 ? 0 : opacity > 1 ? 1 : opacity;
    return (rgb << 8) | (uint32_t)lrint(a * 255.0);
}

static int draw(raster *r, const chart_scene *sc, double s)
{
    raster_path p;
    raster_path_init(&p);
    raster_clip plot = {sc->px0 * s, sc->py0 * s, sc->px1 * s, sc->py1 * s};
    int rc = 0;
    double *buf = NULL;
    size_t bufn = 0;
    for (size_t i = 0; i < sc->n && !rc; i++) {
        const chart_prim *q = &sc->p[i];
        raster_path_clear(&p);
        switch (q->kind) {
        case CHART_PRIM_PATH: {
            if (q->n > bufn) {
                double *nb = realloc(buf, 2 * q->n * sizeof *nb);
                if (!nb) { rc = -1; break; }
                buf = nb;
                bufn = q->n;
            }
            for (size_t k = 0; k < 2 * q->n; k++) buf[k] = q->xy[k] * s;
            if (q->dashed)
                raster_path_stroke_dashed(&p, buf, q->n, q->w * s, RASTER_CAP_BUTT, 6.0 * s, 4.0 * s);
            else
                raster_path_stroke(&p, buf, q->n, q->w * s, q->w <= 1.0 ? RASTER_CAP_SQUARE : RASTER_CAP_ROUND);
            break;
        }
        case CHART_PRIM_RECT:
        { /* snapped to device pixels: adjacent cells share edges without seams */
            double x0 = round(q->x * s), y0 = round(q->y * s), x1 = round((q->x + q->rw) * s), y1 = round((q->y + q->rh) * s);
            if (x1 > x0 && y1 > y0) raster_path_rect(&p, x0, y0, x1 - x0, y1 - y0);
        }
            break;
        case CHART_PRIM_CIRCLE:
            raster_path_circle(&p, q->x * s, q->y * s, q->r * s);
            break;
        case CHART_PRIM_TEXT: {
            double size = q->size * s, w = font_text_width(q->text, size) * (double)q->anchor / 2.0;
            double x = q->x * s, y = q->y * s;
            if (q->rot) y += w;
            else x -= w;
            text_ctx t = {&p, font_stroke_width(size, q->bold)};
            font_text_strokes(q->text, x, y, size, q->rot, text_stroke, &t);
            break;
        }
        }
        if (!rc) rc = raster_fill(r, &p, rgba(q->rgb, q->opacity), q->clip ? &plot : NULL);
    }
    free(buf);
    raster_path_free(&p);
    return rc;
}

static int write_png(FILE *f, const raster *r)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    if (!png) return -1;
    png_infop info = png_create_info_struct(png);
    if (!info) { png_destroy_write_struct(&png, NULL); return -1; }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)r->w, (png_uint_32)r->h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < r->h; y++) png_write_row(png, r->px + (size_t)y * (size_t)r->w * 3);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int chart_render_png(const chart *c, int width, int height, double scale, const char *path)
{
    if (!c || !path || !(scale >= 0.25 && scale <= 8.0)) { errno = EINVAL; return -1; }
    chart_scene sc;
    if (chart_layout(c, width, height, &sc)) { errno = EINVAL; return -1; }
    int pw = (int)lrint(width * scale), ph = (int)lrint(height * scale);
    raster *r = raster_new(pw, ph, 0xFFFFFF);
    if (!r) { chart_scene_free(&sc); errno = ENOMEM; return -1; }
    int rc = draw(r, &sc, scale);
    chart_scene_free(&sc);
    if (rc) { raster_free(r); errno = ENOMEM; return -1; }

    cli_outfile o;
    if (!cli_outfile_open(&o, path)) { int e = errno; raster_free(r); errno = e; return -1; }
    int bad = write_png(o.f, r);
    int e = bad ? EIO : 0;
    if (cli_outfile_close(&o, !bad) != 0 && !bad) { bad = 1; e = errno; }
    raster_free(r);
    if (bad) { errno = e; return -1; }
    return 0;
}
