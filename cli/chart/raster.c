/* Anti-aliased polygon rasteriser: non-zero fill, exact coverage along x,
 * SUB sub-scanlines along y, active edge list. */
#include "chart/raster.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/common.h"

#define SUB 16

raster *raster_new(int w, int h, uint32_t rgb)
{
    if (w <= 0 || h <= 0 || w > 20000 || h > 20000) return NULL;
    raster *r = malloc(sizeof *r);
    if (!r) return NULL;
    r->w = w;
    r->h = h;
    r->px = malloc((size_t)w * (size_t)h * 3);
    if (!r->px) { free(r); return NULL; }
    uint8_t c[3] = {(uint8_t)(rgb >> 16), (uint8_t)(rgb >> 8), (uint8_t)rgb};
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++) memcpy(r->px + 3 * i, c, 3);
    return r;
}

void raster_free(raster *r)
{
    if (!r) return;
    free(r->px);
    free(r);
}

void raster_path_init(raster_path *p) { memset(p, 0, sizeof *p); }

void raster_path_free(raster_path *p)
{
    free(p->xy);
    free(p->start);
    raster_path_init(p);
}

void raster_path_clear(raster_path *p)
{
    p->n = 0;
    p->ns = 0;
}

static int reserve(raster_path *p, size_t npts)
{
    if (p->oom) return -1;
    if (p->n + npts > p->cap) {
        size_t c = p->cap ? p->cap : 256;
        while (c < p->n + npts) c *= 2;
        double *q = realloc(p->xy, c * 2 * sizeof *q);
        if (!q) { p->oom = 1; return -1; }
        p->xy = q;
        p->cap = c;
    }
    if (p->ns + 1 > p->scap) {
        size_t c = p->scap ? p->scap * 2 : 64;
        size_t *q = realloc(p->start, c * sizeof *q);
        if (!q) { p->oom = 1; return -1; }
        p->start = q;
        p->scap = c;
    }
    return 0;
}

void raster_path_polygon(raster_path *p, const double *xy, size_t n)
{
    if (n < 3 || reserve(p, n)) return;
    double a = 0.0;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        a += xy[2 * i] * xy[2 * j + 1] - xy[2 * j] * xy[2 * i + 1];
    }
    if (!(a == a)) return; /* NaN coordinates */
    p->start[p->ns++] = p->n;
    for (size_t i = 0; i < n; i++) {
        size_t k = a >= 0 ? i : n - 1 - i;
        p->xy[2 * p->n] = xy[2 * k];
        p->xy[2 * p->n + 1] = xy[2 * k + 1];
        p->n++;
    }
}

void raster_path_rect(raster_path *p, double x, double y, double w, double h)
{
    double q[8] = {x, y, x + w, y, x + w, y + h, x, y + h};
    raster_path_polygon(p, q, 4);
}

void raster_path_circle(raster_path *p, double cx, double cy, double r)
{
    double q[2 * 64];
    int k = (int)ceil(r * 6.0);
    if (k < 8) k = 8;
    if (k > 64) k = 64;
    for (int i = 0; i < k; i++) {
        double a = 2.0 * FW_PI * i / k;
        q[2 * i] = cx + r * cos(a);
        q[2 * i + 1] = cy + r * sin(a);
    }
    raster_path_polygon(p, q, (size_t)k);
}

static void segment(raster_path *p, double x0, double y0, double x1, double y1, double hw, int ext0, int ext1)
{
    double dx = x1 - x0, dy = y1 - y0, len = sqrt(dx * dx + dy * dy);
    if (!(len > 1e-12)) return;
    double ux = dx / len, uy = dy / len, nx = -uy * hw, ny = ux * hw;
    if (ext0) { x0 -= ux * hw; y0 -= uy * hw; }
    if (ext1) { x1 += ux * hw; y1 += uy * hw; }
    double q[8] = {x0 + nx, y0 + ny, x1 + nx, y1 + ny, x1 - nx, y1 - ny, x0 - nx, y0 - ny};
    raster_path_polygon(p, q, 4);
}

void raster_path_stroke(raster_path *p, const double *xy, size_t n, double w, raster_cap cap)
{
    if (n == 0 || !(w > 0)) return;
    double hw = 0.5 * w;
    if (n == 1) {
        if (cap == RASTER_CAP_ROUND) raster_path_circle(p, xy[0], xy[1], hw);
        return;
    }
    for (size_t i = 0; i + 1 < n; i++)
        segment(p, xy[2 * i], xy[2 * i + 1], xy[2 * i + 2], xy[2 * i + 3], hw,
                i == 0 && cap == RASTER_CAP_SQUARE, i + 2 == n && cap == RASTER_CAP_SQUARE);
    for (size_t i = 1; i + 1 < n; i++) raster_path_circle(p, xy[2 * i], xy[2 * i + 1], hw);
    if (cap == RASTER_CAP_ROUND) {
        raster_path_circle(p, xy[0], xy[1], hw);
        raster_path_circle(p, xy[2 * n - 2], xy[2 * n - 1], hw);
    }
}

void raster_path_stroke_dashed(raster_path *p, const double *xy, size_t n, double w, raster_cap cap, double on,
                               double off)
{
    if (!(on > 0) || !(off > 0)) { raster_path_stroke(p, xy, n, w, cap); return; }
    double buf[2 * 256];
    size_t m = 0;
    double phase = 0.0; /* distance into the current dash or gap */
    int drawing = 1;
    buf[0] = xy[0];
    buf[1] = xy[1];
    m = 1;
    for (size_t i = 0; i + 1 < n; i++) {
        double x0 = xy[2 * i], y0 = xy[2 * i + 1], x1 = xy[2 * i + 2], y1 = xy[2 * i + 3];
        double len = hypot(x1 - x0, y1 - y0), t = 0.0;
        while (len > 0 && t < len) {
            double left = (drawing ? on : off) - phase, step = fmin(left, len - t);
            t += step;
            phase += step;
            double x = x0 + (x1 - x0) * t / len, y = y0 + (y1 - y0) * t / len;
            if (drawing && m < 256) { buf[2 * m] = x; buf[2 * m + 1] = y; m++; }
            if (phase >= (drawing ? on : off) - 1e-12) {
                if (drawing) raster_path_stroke(p, buf, m, w, cap);
                drawing = !drawing;
                phase = 0.0;
                m = 0;
                if (drawing) { buf[0] = x; buf[1] = y; m = 1; }
            }
        }
    }
    if (drawing && m >= 2) raster_path_stroke(p, buf, m, w, cap);
}

typedef struct edge {
    double x0, y0, x1, y1, slope; /* y0 < y1 */
    int dir;
} edge;

typedef struct xing {
    double x;
    int dir;
} xing;

static int cmp_edge(const void *a, const void *b)
{
    double d = ((const edge *)a)->y0 - ((const edge *)b)->y0;
    return d < 0 ? -1 : d > 0;
}

static void sort_xings(xing *x, size_t n)
{
    for (size_t i = 1; i < n; i++) {
        xing v = x[i];
        size_t j = i;
        while (j > 0 && x[j - 1].x > v.x) { x[j] = x[j - 1]; j--; }
        x[j] = v;
    }
}

static void add_span(double *cov, double a, double b, double wgt)
{
    if (!(b > a)) return;
    long ia = (long)floor(a), ib = (long)floor(b);
    if (ia == ib) { cov[ia] += (b - a) * wgt; return; }
    cov[ia] += ((double)(ia + 1) - a) * wgt;
    for (long k = ia + 1; k < ib; k++) cov[k] += wgt;
    cov[ib] += (b - (double)ib) * wgt;
}

int raster_fill(raster *r, const raster_path *p, uint32_t rgba, const raster_clip *clip)
{
    if (p->oom) return -1;
    if (p->n == 0) return 0;
    double cx0 = 0, cy0 = 0, cx1 = r->w, cy1 = r->h;
    if (clip) {
        cx0 = fmax(cx0, clip->x0); cy0 = fmax(cy0, clip->y0);
        cx1 = fmin(cx1, clip->x1); cy1 = fmin(cy1, clip->y1);
    }
    double bx0 = INFINITY, by0 = INFINITY, bx1 = -INFINITY, by1 = -INFINITY;
    size_t ne = 0;
    for (size_t i = 0; i < p->n; i++) {
        bx0 = fmin(bx0, p->xy[2 * i]); bx1 = fmax(bx1, p->xy[2 * i]);
        by0 = fmin(by0, p->xy[2 * i + 1]); by1 = fmax(by1, p->xy[2 * i + 1]);
    }
    bx0 = fmax(bx0, cx0); by0 = fmax(by0, cy0); bx1 = fmin(bx1, cx1); by1 = fmin(by1, cy1);
    if (!(bx1 > bx0) || !(by1 > by0)) return 0;
    edge *e = malloc(p->n * sizeof *e);
    xing *xs = malloc(p->n * sizeof *xs);
    size_t *act = malloc(p->n * sizeof *act);
    int ix0 = (int)floor(bx0), ix1 = (int)ceil(bx1), iy0 = (int)floor(by0), iy1 = (int)ceil(by1);
    int W = ix1 - ix0;
    double *cov = calloc((size_t)W + 2, sizeof *cov);
    if (!e || !xs || !act || !cov) { free(e); free(xs); free(act); free(cov); return -1; }
    for (size_t s = 0; s < p->ns; s++) {
        size_t a = p->start[s], b = s + 1 < p->ns ? p->start[s + 1] : p->n;
        for (size_t i = a; i < b; i++) {
            size_t j = i + 1 < b ? i + 1 : a;
            double x0 = p->xy[2 * i], y0 = p->xy[2 * i + 1], x1 = p->xy[2 * j], y1 = p->xy[2 * j + 1];
            if (y0 == y1) continue;
            edge g;
            g.dir = y1 > y0 ? 1 : -1;
            if (y0 > y1) { double t = x0; x0 = x1; x1 = t; t = y0; y0 = y1; y1 = t; }
            g.x0 = x0; g.y0 = y0; g.x1 = x1; g.y1 = y1;
            g.slope = (x1 - x0) / (y1 - y0);
            e[ne++] = g;
        }
    }
    qsort(e, ne, sizeof *e, cmp_edge);
    size_t next = 0, nact = 0;
    double R = (double)(rgba >> 24), G = (double)((rgba >> 16) & 255), B = (double)((rgba >> 8) & 255);
    double A = (double)(rgba & 255) / 255.0;
    for (int py = iy0; py < iy1; py++) {
        memset(cov, 0, ((size_t)W + 2) * sizeof *cov);
        int any = 0;
        for (int k = 0; k < SUB; k++) {
            double sy = py + (k + 0.5) / SUB;
            if (sy < cy0 || sy >= cy1) continue;
            while (next < ne && e[next].y0 <= sy) act[nact++] = next++;
            size_t nx = 0, keep = 0;
            for (size_t i = 0; i < nact; i++) {
                const edge *g = &e[act[i]];
                if (g->y1 <= sy) continue;
                act[keep++] = act[i];
                if (g->y0 <= sy) {
                    xs[nx].x = g->x0 + (sy - g->y0) * g->slope;
                    xs[nx].dir = g->dir;
                    nx++;
                }
            }
            nact = keep;
            sort_xings(xs, nx);
            int wind = 0;
            double from = 0.0;
            for (size_t i = 0; i < nx; i++) {
                int prev = wind;
                wind += xs[i].dir;
                if (prev == 0 && wind != 0) from = xs[i].x;
                else if (prev != 0 && wind == 0) {
                    double a = fmax(from, fmax(cx0, (double)ix0)), b = fmin(xs[i].x, fmin(cx1, (double)ix1));
                    if (b > a) { add_span(cov, a - ix0, b - ix0, 1.0 / SUB); any = 1; }
                }
            }
        }
        if (!any) continue;
        uint8_t *row = r->px + ((size_t)py * (size_t)r->w + (size_t)ix0) * 3;
        for (int x = 0; x < W; x++) {
            double c = cov[x];
            if (c <= 0.0) continue;
            if (c > 1.0) c = 1.0;
            double a = c * A;
            uint8_t *q = row + 3 * x;
            q[0] = (uint8_t)lrint(q[0] + (R - q[0]) * a);
            q[1] = (uint8_t)lrint(q[1] + (G - q[1]) * a);
            q[2] = (uint8_t)lrint(q[2] + (B - q[2]) * a);
        }
    }
    free(e); free(xs); free(act); free(cov);
    return 0;
}
