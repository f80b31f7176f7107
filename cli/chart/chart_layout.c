/* The layout of a chart (chart_layout): the scene of primitives in logical px that both renderers draw
 * (chart_svg.c, chart_png.c): ticks, plot area, series, frame, labels, colour bar, annotations, legend.
 * docs/charts.md. */
#include "chart/chart.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart/chart_model.h"
#include "chart/font.h"

/* sizes in logical px */
#define FS_TICK 11.0
#define FS_LABEL 12.5
#define FS_TITLE 15.0
#define FS_LEGEND 11.0
#define FS_ANNOT 11.0
#define PAD 10.0
#define TICK_LEN 5.0
#define MINOR_LEN 3.0

#define COL_TEXT 0x222222u
#define COL_AXIS 0x333333u
#define COL_GRID 0xDDDDDDu

/* ------------------------------------------------------------------ scene */

static chart_prim *prim(chart_scene *s, chart_prim_kind kind, uint32_t rgb, int clip)
{
    if (s->n == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 64;
        chart_prim *p = realloc(s->p, cap * sizeof *p);
        if (!p) return NULL;
        s->p = p;
        s->cap = cap;
    }
    chart_prim *p = &s->p[s->n++];
    memset(p, 0, sizeof *p);
    p->kind = kind;
    p->rgb = rgb;
    p->opacity = 1.0;
    p->clip = clip;
    return p;
}

static int add_path(chart_scene *s, const double *xy, size_t n, double w, uint32_t rgb, int dashed, int clip)
{
    if (n < 2) return 0;
    chart_prim *p = prim(s, CHART_PRIM_PATH, rgb, clip);
    if (!p) return -1;
    p->xy = chart_copy(xy, 2 * n);
    if (!p->xy) { s->n--; return -1; }
    p->n = n;
    p->w = w;
    p->dashed = dashed;
    return 0;
}

static int add_line2(chart_scene *s, double x0, double y0, double x1, double y1, double w, uint32_t rgb, int clip)
{
    double q[4] = {x0, y0, x1, y1};
    return add_path(s, q, 2, w, rgb, 0, clip);
}

static int add_rect(chart_scene *s, double x, double y, double w, double h, uint32_t rgb, double opacity, int clip)
{
    chart_prim *p = prim(s, CHART_PRIM_RECT, rgb, clip);
    if (!p) return -1;
    p->x = x; p->y = y; p->rw = w; p->rh = h;
    p->opacity = opacity;
    return 0;
}

static int add_circle(chart_scene *s, double x, double y, double r, uint32_t rgb, int clip)
{
    chart_prim *p = prim(s, CHART_PRIM_CIRCLE, rgb, clip);
    if (!p) return -1;
    p->x = x; p->y = y; p->r = r;
    return 0;
}

static int add_text(chart_scene *s, double x, double y, const char *text, double size, chart_anchor anchor, int rot,
                    int bold, uint32_t rgb)
{
    if (!text[0]) return 0;
    chart_prim *p = prim(s, CHART_PRIM_TEXT, rgb, 0);
    if (!p) return -1;
    p->text = chart_dup(text);
    if (!p->text) { s->n--; return -1; }
    p->x = x; p->y = y; p->size = size; p->anchor = anchor; p->rot = rot; p->bold = bold;
    return 0;
}

void chart_scene_free(chart_scene *s)
{
    if (!s) return;
    for (size_t i = 0; i < s->n; i++) { free(s->p[i].xy); free(s->p[i].text); }
    free(s->p);
    memset(s, 0, sizeof *s);
}

/* ------------------------------------------------------------------ ticks */

typedef struct ticks {
    double lo, hi;              /* axis range, in log10 units on a log axis */
    int log;
    size_t n, nminor;
    double v[MAX_TICKS];        /* major tick positions (axis units) */
    char lab[MAX_TICKS][32];    /* "" = unlabelled */
    double minor[4 * MAX_TICKS];
} ticks;

static double nice_step(double raw)
{
    double mag = pow(10.0, floor(log10(raw))), r = raw / mag;
    /* the 1-2-5 step nearest (geometrically) to the raw one */
    return (r < 1.4142 ? 1.0 : r < 3.1623 ? 2.0 : r < 7.0711 ? 5.0 : 10.0) * mag;
}

static void sup_int(char *buf, size_t len, long k)
{
    static const char *const sd[10] = {"\xE2\x81\xB0", "\xC2\xB9", "\xC2\xB2", "\xC2\xB3", "\xE2\x81\xB4",
                                       "\xE2\x81\xB5", "\xE2\x81\xB6", "\xE2\x81\xB7", "\xE2\x81\xB8", "\xE2\x81\xB9"};
    char d[24];
    snprintf(d, sizeof d, "%ld", k < 0 ? -k : k);
    snprintf(buf, len, "10%s", k < 0 ? "\xE2\x81\xBB" : "");
    for (const char *p = d; *p; p++) {
        size_t l = strlen(buf);
        snprintf(buf + l, len - l, "%s", sd[*p - '0']);
    }
}

/* Ticks for data extent [dmin, dmax] (already log10 on log axes when fixed),
 * about `target` labelled ticks; fixed keeps the range, else it is widened to ticks. */
static void make_ticks(ticks *t, int log, int fixed, double dmin, double dmax, double target)
{
    memset(t, 0, sizeof *t);
    t->log = log;
    if (target < 2) target = 2;
    if (!log) {
        if (!(dmax > dmin)) {
            double d = dmin != 0 ? fabs(dmin) * 0.1 : 1.0;
            dmin -= d;
            dmax += d;
        }
        double step = nice_step((dmax - dmin) / target);
        double lo = dmin, hi = dmax;
        if (!fixed) {
            lo = floor(dmin / step + 1e-9) * step;
            hi = ceil(dmax / step - 1e-9) * step;
        }
        t->lo = lo;
        t->hi = hi;
        int dec = step >= 1.0 ? 0 : (int)ceil(-log10(step) - 1e-9);
        for (double k = ceil(lo / step - 1e-9); k <= floor(hi / step + 1e-9) && t->n < MAX_TICKS; k++) {
            double v = k * step;
            if (fabs(v) < step * 1e-9) v = 0.0;
            t->v[t->n] = v;
            chart_fmt_fixed(t->lab[t->n], sizeof t->lab[0], v, dec);
            t->n++;
        }
        return;
    }
    double lo = dmin, hi = dmax;
    if (!fixed) {
        lo = floor(dmin + 1e-9);
        hi = ceil(dmax - 1e-9);
        if (hi <= lo) { lo -= 1; hi += 1; }
    }
    t->lo = lo;
    t->hi = hi;
    double ndec = floor(hi + 1e-9) - ceil(lo - 1e-9);
    long every = (long)ceil(ndec / target);
    if (every < 1) every = 1;
    for (double k = ceil(lo - 1e-9); k <= floor(hi + 1e-9) && t->n < MAX_TICKS; k++) {
        long ki = (long)k;
        t->v[t->n] = k;
        if (ki % every == 0) sup_int(t->lab[t->n], sizeof t->lab[0], ki);
        else t->lab[t->n][0] = '\0';
        t->n++;
    }
    if (hi - lo <= 8.0)
        for (double d = floor(lo); d < hi; d++)
            for (int j = 2; j <= 9 && t->nminor < 4 * MAX_TICKS; j++) {
                double v = d + log10((double)j);
                if (v >= lo - 1e-9 && v <= hi + 1e-9) t->minor[t->nminor++] = v;
            }
}

static double max_label_width(const ticks *t, double size)
{
    double w = 0.0;
    for (size_t i = 0; i < t->n; i++) w = fmax(w, font_text_width(t->lab[i], size));
    return w;
}

/* least labelled spacing in axis units */
static double label_spacing(const ticks *t)
{
    double prev = NAN, d = INFINITY;
    for (size_t i = 0; i < t->n; i++) {
        if (!t->lab[i][0]) continue;
        if (prev == prev) d = fmin(d, t->v[i] - prev);
        prev = t->v[i];
    }
    return d;
}

typedef struct map {
    double lo, hi, p0, p1;
    int log;
} map;

static int valid(const map *m, double v) { return isfinite(v) && (!m->log || v > 0); }
static double to_px(const map *m, double v)
{
    double u = m->log ? log10(v) : v;
    return m->p0 + (u - m->lo) / (m->hi - m->lo) * (m->p1 - m->p0);
}
static double unit_px(const map *m, double u) { return m->p0 + (u - m->lo) / (m->hi - m->lo) * (m->p1 - m->p0); }

/* The width of the bars of s in x units: its own, or 0.8 of the least spacing of its x (1 if none). */
static double bar_width(const series *s)
{
    double w = s->width;
    if (w <= 0) {
        w = INFINITY;
        for (size_t k = 1; k < s->n; k++) if (s->x[k] != s->x[k - 1]) w = fmin(w, fabs(s->x[k] - s->x[k - 1]));
        w = isfinite(w) ? 0.8 * w : 1.0;
    }
    return w;
}

/* data extent of an axis over all series; returns 0 if none */
static int extent(const chart *c, chart_axis_id a, double *mn, double *mx)
{
    int log = c->ax[a].scale == CHART_LOG10;
    double lo = INFINITY, hi = -INFINITY;
#define TAKE(v) do { double v_ = (v); if (isfinite(v_) && (!log || v_ > 0)) { lo = fmin(lo, v_); hi = fmax(hi, v_); } } while (0)
    for (size_t i = 0; i < c->ns; i++) {
        const series *s = &c->s[i];
        switch (s->kind) {
        case CHART_SERIES_LINE:
        case CHART_SERIES_POINTS:
        case CHART_SERIES_BARS:
            for (size_t k = 0; k < s->n; k++) {
                int ok = isfinite(s->x[k]) && isfinite(s->y[k]);
                if (ok) TAKE(a == CHART_X ? s->x[k] : s->y[k]);
            }
            if (s->kind == CHART_SERIES_BARS && a == CHART_Y && !log && s->n) TAKE(0.0);
            if (s->kind == CHART_SERIES_BARS && a == CHART_X && s->n) {
                double w = bar_width(s);
                for (size_t k = 0; k < s->n; k++) if (isfinite(s->y[k])) { TAKE(s->x[k] - w / 2); TAKE(s->x[k] + w / 2); }
            }
            break;
        case CHART_SERIES_HEATMAP:
            if (a == CHART_X) for (size_t k = 0; k <= s->nx; k++) TAKE(s->x[k]);
            else for (size_t k = 0; k <= s->ny; k++) TAKE(s->y[k]);
            break;
        case CHART_SERIES_HLINE:
            if (a == CHART_Y) TAKE(s->value);
            break;
        case CHART_SERIES_VLINE:
            if (a == CHART_X) TAKE(s->value);
            break;
        }
    }
#undef TAKE
    if (!(lo <= hi)) return 0;
    *mn = lo;
    *mx = hi;
    return 1;
}

static void axis_ticks(const chart *c, chart_axis_id a, double target, ticks *t)
{
    const axis_def *d = &c->ax[a];
    if (d->ncat) { /* categories: a labelled tick at each of 1..n, range 0.5..n + 0.5 */
        memset(t, 0, sizeof *t);
        t->lo = 0.5;
        t->hi = (double)d->ncat + 0.5;
        for (size_t i = 0; i < d->ncat; i++) {
            t->v[i] = (double)(i + 1);
            memcpy(t->lab[i], d->cat[i], sizeof t->lab[0]);
        }
        t->n = d->ncat;
        return;
    }
    int log = d->scale == CHART_LOG10;
    double mn, mx;
    if (d->fixed) {
        mn = log ? log10(d->min) : d->min;
        mx = log ? log10(d->max) : d->max;
    } else if (extent(c, a, &mn, &mx)) {
        if (log) { mn = log10(mn); mx = log10(mx); }
    } else {
        mn = log ? 0.0 : 0.0;
        mx = 1.0;
    }
    make_ticks(t, log, d->fixed, mn, mx, target);
}

static void axis_label(char *buf, size_t len, const char *q, const char *u)
{
    if (u && u[0]) snprintf(buf, len, "%s [%s]", q, u);
    else snprintf(buf, len, "%s", q);
}

/* Liang-Barsky: clip segment to rectangle; 1 if visible */
static int clip_seg(double r[4], double *x0, double *y0, double *x1, double *y1)
{
    double dx = *x1 - *x0, dy = *y1 - *y0, t0 = 0.0, t1 = 1.0;
    double p[4] = {-dx, dx, -dy, dy}, q[4] = {*x0 - r[0], r[2] - *x0, *y0 - r[1], r[3] - *y0};
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) { if (q[i] < 0) return 0; continue; }
        double t = q[i] / p[i];
        if (p[i] < 0) { if (t > t1) return 0; if (t > t0) t0 = t; }
        else { if (t < t0) return 0; if (t < t1) t1 = t; }
    }
    double ax = *x0 + t0 * dx, ay = *y0 + t0 * dy, bx = *x0 + t1 * dx, by = *y0 + t1 * dy;
    *x0 = ax; *y0 = ay; *x1 = bx; *y1 = by;
    return 1;
}

static int line_series(chart_scene *sc, const series *s, const map *mx, const map *my, double rect[4])
{
    double *buf = malloc((2 * s->n + 2) * 2 * sizeof *buf);
    if (!buf) return -1;
    size_t m = 0;
    int have = 0, rc = 0;
    double qx = 0, qy = 0;
    uint32_t col = chart_palette(s->colour);
    for (size_t i = 0; i < s->n && !rc; i++) {
        if (!valid(mx, s->x[i]) || !valid(my, s->y[i])) {
            rc = add_path(sc, buf, m, s->width, col, s->dashed, 1);
            m = 0;
            have = 0;
            continue;
        }
        double px = to_px(mx, s->x[i]), py = to_px(my, s->y[i]);
        if (have) {
            double ax = qx, ay = qy, bx = px, by = py;
            if (clip_seg(rect, &ax, &ay, &bx, &by)) {
                if (m == 0 || buf[2 * m - 2] != ax || buf[2 * m - 1] != ay) {
                    rc = add_path(sc, buf, m, s->width, col, s->dashed, 1);
                    m = 0;
                    buf[0] = ax; buf[1] = ay;
                    m = 1;
                }
                buf[2 * m] = bx; buf[2 * m + 1] = by;
                m++;
            } else {
                rc = add_path(sc, buf, m, s->width, col, s->dashed, 1);
                m = 0;
            }
        }
        qx = px; qy = py;
        have = 1;
    }
    if (!rc) rc = add_path(sc, buf, m, s->width, col, s->dashed, 1);
    free(buf);
    return rc;
}

/* heat map colour range over all heat maps */
static int z_extent(const chart *c, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    int any = 0;
    for (size_t i = 0; i < c->ns; i++)
        if (c->s[i].kind == CHART_SERIES_HEATMAP) {
            any = 1;
            for (size_t k = 0; k < c->s[i].nx * c->s[i].ny; k++)
                if (isfinite(c->s[i].z[k])) { *lo = fmin(*lo, c->s[i].z[k]); *hi = fmax(*hi, c->s[i].z[k]); }
        }
    if (any && !(*lo <= *hi)) { *lo = 0; *hi = 1; }
    return any;
}

static int legend_box(chart_scene *sc, const chart *c)
{
    if (c->legend == CHART_LEGEND_NONE) return 0;
    size_t n = 0;
    double tw = 0.0;
    for (size_t i = 0; i < c->ns; i++)
        if (c->s[i].kind != CHART_SERIES_HEATMAP && c->s[i].label[0]) {
            n++;
            tw = fmax(tw, font_text_width(c->s[i].label, FS_LEGEND));
        }
    if (!n) return 0;
    double row = FS_LEGEND * 1.5, sw = 24.0, w = 8 + sw + 6 + tw + 8, h = 6 + row * n + 2;
    double x = c->legend == CHART_LEGEND_TOP_LEFT || c->legend == CHART_LEGEND_BOTTOM_LEFT ? sc->px0 + 8 : sc->px1 - 8 - w;
    double y = c->legend == CHART_LEGEND_TOP_LEFT || c->legend == CHART_LEGEND_TOP_RIGHT ? sc->py0 + 8 : sc->py1 - 8 - h;
    x = floor(x) + 0.5;
    y = floor(y) + 0.5;
    if (add_rect(sc, x, y, w, h, 0xFFFFFF, 0.9, 0)) return -1;
    double fr[10] = {x, y, x + w, y, x + w, y + h, x, y + h, x, y};
    if (add_path(sc, fr, 5, 1.0, 0xAAAAAA, 0, 0)) return -1;
    size_t k = 0;
    for (size_t i = 0; i < c->ns; i++) {
        const series *s = &c->s[i];
        if (s->kind == CHART_SERIES_HEATMAP || !s->label[0]) continue;
        double cy = y + 6 + row * (k + 0.5), x0 = x + 8;
        uint32_t col = chart_palette(s->colour);
        int rc = 0;
        if (s->kind == CHART_SERIES_POINTS) rc = add_circle(sc, x0 + sw / 2, cy, 3.0, col, 0);
        else if (s->kind == CHART_SERIES_BARS) rc = add_rect(sc, x0 + sw / 2 - 5, cy - 5, 10, 10, col, 1.0, 0);
        else {
            double q[4] = {x0, cy, x0 + sw, cy};
            rc = add_path(sc, q, 2, fmax(s->width, 1.5), col, s->dashed, 0);
        }
        if (rc || add_text(sc, x0 + sw + 6, cy + FS_LEGEND * FONT_CAP_HEIGHT / 2, s->label, FS_LEGEND,
                           CHART_ANCHOR_START, 0, 0, COL_TEXT))
            return -1;
        k++;
    }
    return 0;
}

/* ------------------------------------------------------------------ layout */

/* What the steps of chart_layout share: the canvas, the plot area, the ticks and their maps to px. */
typedef struct frame {
    double W, H, cap_t, cap_l, tsize;
    double px0, py0, px1, py1;
    ticks xt, yt, zt;
    map mx, my;
    int heat;
    char zlabel[256];
} frame;

/* The title size, the margins (the colour bar's on the right), the ticks of both axes (fewer x ticks until
 * their labels fit) and the plot area. -1 if the canvas leaves no room for a plot. */
static int layout_frame(const chart *c, int width, int height, frame *f)
{
    double W = width, H = height;
    f->W = W;
    f->H = H;
    f->cap_t = FS_TICK * FONT_CAP_HEIGHT;
    f->cap_l = FS_LABEL * FONT_CAP_HEIGHT;
    double cap_t = f->cap_t, cap_l = f->cap_l;

    /* title, shrunk to fit */
    double tsize = FS_TITLE, tw = font_text_width(c->title, tsize);
    if (tw > W - 2 * PAD && tw > 0) tsize = fmax(8.0, tsize * (W - 2 * PAD) / tw);
    f->tsize = tsize;
    double top = c->title[0] ? PAD + tsize * FONT_CAP_HEIGHT + 12.0 : PAD + 4.0;
    double bottom = TICK_LEN + 4 + cap_t + 3 + 9 + cap_l + FS_LABEL * FONT_DESCENT + PAD;
    double py0 = floor(top), py1 = floor(H - bottom);

    double zlo = 0, zhi = 1;
    f->heat = z_extent(c, &zlo, &zhi);
    double right = PAD + 14.0;
    f->zlabel[0] = '\0';
    if (f->heat) {
        make_ticks(&f->zt, 0, 0, zlo, zhi, (py1 - py0) / 45.0);
        for (size_t i = 0; i < c->ns; i++)
            if (c->s[i].kind == CHART_SERIES_HEATMAP) {
                axis_label(f->zlabel, sizeof f->zlabel, c->s[i].label, c->s[i].unit);
                break;
            }
        right = 14 + 14 + TICK_LEN + 4 + max_label_width(&f->zt, FS_TICK) + 10 +
                FS_LABEL * (FONT_CAP_HEIGHT + FONT_DESCENT) + PAD;
    }

    axis_ticks(c, CHART_Y, (py1 - py0) / 45.0, &f->yt);
    double ylw = max_label_width(&f->yt, FS_TICK);
    double left = PAD + FS_LABEL * (FONT_CAP_HEIGHT + FONT_DESCENT) + 8 + ylw + 4 + TICK_LEN;
    double px0 = floor(left), px1 = floor(W - right);
    if (px1 - px0 < 20 || py1 - py0 < 20) return -1;
    double target = (px1 - px0) / 90.0;
    for (int tries = 0; tries < 6; tries++) {
        axis_ticks(c, CHART_X, target, &f->xt);
        double sp = label_spacing(&f->xt), pxper = (px1 - px0) / (f->xt.hi - f->xt.lo);
        if (!isfinite(sp) || sp * pxper >= max_label_width(&f->xt, FS_TICK) + 12) break;
        target *= 0.6;
    }
    f->px0 = px0; f->py0 = py0; f->px1 = px1; f->py1 = py1;
    f->mx = (map){f->xt.lo, f->xt.hi, px0, px1, f->xt.log};
    f->my = (map){f->yt.lo, f->yt.hi, py1, py0, f->yt.log};
    return 0;
}

/* The white plot area and the grid lines at the major ticks (none across categories). */
static int draw_grid(chart_scene *sc, const chart *c, const frame *f)
{
    double px0 = f->px0, py0 = f->py0, px1 = f->px1, py1 = f->py1;
    if (add_rect(sc, px0, py0, px1 - px0, py1 - py0, 0xFFFFFF, 1.0, 0)) return -1;
    for (size_t i = 0; i < f->xt.n && !c->ax[CHART_X].ncat; i++) {
        double x = floor(unit_px(&f->mx, f->xt.v[i])) + 0.5;
        if (x <= px0 + 1 || x >= px1 - 1) continue;
        if (add_line2(sc, x, py0, x, py1, 1.0, COL_GRID, 0)) return -1;
    }
    for (size_t i = 0; i < f->yt.n; i++) {
        double y = floor(unit_px(&f->my, f->yt.v[i])) + 0.5;
        if (y <= py0 + 1 || y >= py1 - 1) continue;
        if (add_line2(sc, px0, y, px1, y, 1.0, COL_GRID, 0)) return -1;
    }
    return 0;
}

static int points_series(chart_scene *sc, const series *s, const frame *f)
{
    uint32_t col = chart_palette(s->colour);
    for (size_t k = 0; k < s->n; k++) {
        if (!valid(&f->mx, s->x[k]) || !valid(&f->my, s->y[k])) continue;
        double x = to_px(&f->mx, s->x[k]), y = to_px(&f->my, s->y[k]);
        if (x < f->px0 - 0.5 || x > f->px1 + 0.5 || y < f->py0 - 0.5 || y > f->py1 + 0.5) continue;
        if (add_circle(sc, x, y, 3.0, col, 1)) return -1;
    }
    return 0;
}

static int bars_series(chart_scene *sc, const series *s, const frame *f)
{
    const map *mx = &f->mx, *my = &f->my;
    double px0 = f->px0, py0 = f->py0, px1 = f->px1, py1 = f->py1;
    uint32_t col = chart_palette(s->colour);
    double w = bar_width(s);
    double base = my->log ? py1 : fmin(py1, fmax(py0, to_px(my, 0.0)));
    for (size_t k = 0; k < s->n; k++) {
        if (!valid(mx, s->x[k] - w / 2) || !valid(mx, s->x[k] + w / 2) || !valid(my, s->y[k])) continue;
        double xa = fmax(px0, to_px(mx, s->x[k] - w / 2)), xb = fmin(px1, to_px(mx, s->x[k] + w / 2));
        double ya = fmin(py1, fmax(py0, to_px(my, s->y[k])));
        double y0 = fmin(ya, base), y1 = fmax(ya, base);
        if (xb > xa && y1 > y0 && add_rect(sc, xa, y0, xb - xa, y1 - y0, col, 1.0, 1)) return -1;
    }
    return 0;
}

static int heatmap_series(chart_scene *sc, const series *s, const frame *f)
{
    const map *mx = &f->mx, *my = &f->my;
    for (size_t j = 0; j < s->ny; j++)
        for (size_t k = 0; k < s->nx; k++) {
            double z = s->z[j * s->nx + k];
            if (!isfinite(z) || !valid(mx, s->x[k]) || !valid(mx, s->x[k + 1]) || !valid(my, s->y[j]) ||
                !valid(my, s->y[j + 1]))
                continue;
            double xa = to_px(mx, s->x[k]), xb = to_px(mx, s->x[k + 1]);
            double ya = to_px(my, s->y[j + 1]), yb = to_px(my, s->y[j]);
            double x0 = fmax(f->px0, fmin(xa, xb)), x1 = fmin(f->px1, fmax(xa, xb));
            double y0 = fmax(f->py0, fmin(ya, yb)), y1 = fmin(f->py1, fmax(ya, yb));
            double t = (z - f->zt.lo) / (f->zt.hi - f->zt.lo);
            if (x1 > x0 && y1 > y0 && add_rect(sc, x0, y0, x1 - x0, y1 - y0, chart_colour_scale(t), 1.0, 1)) return -1;
        }
    return 0;
}

/* A horizontal (HLINE) or vertical (VLINE) reference line across the plot area. */
static int ref_series(chart_scene *sc, const series *s, const frame *f)
{
    uint32_t col = chart_palette(s->colour);
    if (s->kind == CHART_SERIES_HLINE) {
        if (!valid(&f->my, s->value)) return 0;
        double y = to_px(&f->my, s->value);
        double q[4] = {f->px0, y, f->px1, y};
        if (y >= f->py0 && y <= f->py1 && add_path(sc, q, 2, s->width, col, s->dashed, 1)) return -1;
    } else {
        if (!valid(&f->mx, s->value)) return 0;
        double x = to_px(&f->mx, s->value);
        double q[4] = {x, f->py0, x, f->py1};
        if (x >= f->px0 && x <= f->px1 && add_path(sc, q, 2, s->width, col, s->dashed, 1)) return -1;
    }
    return 0;
}

/* Every series in the order given, clipped to the plot area. */
static int draw_series(chart_scene *sc, const chart *c, const frame *f)
{
    double rect[4] = {f->px0 - 2, f->py0 - 2, f->px1 + 2, f->py1 + 2};
    for (size_t i = 0; i < c->ns; i++) {
        const series *s = &c->s[i];
        int rc = 0;
        switch (s->kind) {
        case CHART_SERIES_LINE: rc = line_series(sc, s, &f->mx, &f->my, rect); break;
        case CHART_SERIES_POINTS: rc = points_series(sc, s, f); break;
        case CHART_SERIES_BARS: rc = bars_series(sc, s, f); break;
        case CHART_SERIES_HEATMAP: rc = heatmap_series(sc, s, f); break;
        case CHART_SERIES_HLINE:
        case CHART_SERIES_VLINE: rc = ref_series(sc, s, f); break;
        }
        if (rc) return -1;
    }
    return 0;
}

/* The frame of the plot area, the major and minor ticks of both axes, and the tick labels. */
static int draw_axes(chart_scene *sc, const frame *f)
{
    double px0 = f->px0, py0 = f->py0, px1 = f->px1, py1 = f->py1, cap_t = f->cap_t;
    const ticks *xt = &f->xt, *yt = &f->yt;
    {
        double a = px0 + 0.5, b = px1 - 0.5, t = py0 + 0.5, u = py1 - 0.5;
        double fr[10] = {a, t, b, t, b, u, a, u, a, t};
        if (add_path(sc, fr, 5, 1.0, COL_AXIS, 0, 0)) return -1;
    }
    for (size_t i = 0; i < xt->n; i++) {
        double x = floor(unit_px(&f->mx, xt->v[i])) + 0.5;
        if (add_line2(sc, x, py1, x, py1 + TICK_LEN, 1.0, COL_AXIS, 0)) return -1;
        if (add_text(sc, unit_px(&f->mx, xt->v[i]), py1 + TICK_LEN + 4 + cap_t, xt->lab[i], FS_TICK,
                     CHART_ANCHOR_MIDDLE, 0, 0, COL_TEXT))
            return -1;
    }
    for (size_t i = 0; i < xt->nminor; i++) {
        double x = floor(unit_px(&f->mx, xt->minor[i])) + 0.5;
        if (add_line2(sc, x, py1, x, py1 + MINOR_LEN, 1.0, COL_AXIS, 0)) return -1;
    }
    for (size_t i = 0; i < yt->n; i++) {
        double y = floor(unit_px(&f->my, yt->v[i])) + 0.5;
        if (add_line2(sc, px0 - TICK_LEN, y, px0, y, 1.0, COL_AXIS, 0)) return -1;
        if (add_text(sc, px0 - TICK_LEN - 4, unit_px(&f->my, yt->v[i]) + cap_t / 2, yt->lab[i], FS_TICK,
                     CHART_ANCHOR_END, 0, 0, COL_TEXT))
            return -1;
    }
    for (size_t i = 0; i < yt->nminor; i++) {
        double y = floor(unit_px(&f->my, yt->minor[i])) + 0.5;
        if (add_line2(sc, px0 - MINOR_LEN, y, px0, y, 1.0, COL_AXIS, 0)) return -1;
    }
    return 0;
}

/* The axis labels "quantity [unit]" (the y label rotated) and the title. */
static int draw_labels(chart_scene *sc, const chart *c, const frame *f)
{
    char lab[256];
    axis_label(lab, sizeof lab, c->ax[0].quantity, c->ax[0].unit);
    if (add_text(sc, (f->px0 + f->px1) / 2, f->py1 + TICK_LEN + 4 + f->cap_t + 3 + 9 + f->cap_l, lab, FS_LABEL,
                 CHART_ANCHOR_MIDDLE, 0, 0, COL_TEXT))
        return -1;
    axis_label(lab, sizeof lab, c->ax[1].quantity, c->ax[1].unit);
    if (add_text(sc, PAD + f->cap_l, (f->py0 + f->py1) / 2, lab, FS_LABEL, CHART_ANCHOR_MIDDLE, 1, 0, COL_TEXT))
        return -1;
    if (add_text(sc, f->W / 2, PAD + f->tsize * FONT_CAP_HEIGHT, c->title, f->tsize, CHART_ANCHOR_MIDDLE, 0, 1,
                 COL_TEXT))
        return -1;
    return 0;
}

/* The colour bar of a heat map right of the plot area: 64 strips, frame, ticks and its label. */
static int draw_colour_bar(chart_scene *sc, const frame *f)
{
    double px1 = f->px1, py0 = f->py0, py1 = f->py1;
    double bx = px1 + 14, bw = 14;
    int nstrip = 64;
    for (int i = 0; i < nstrip; i++) {
        double ya = py0 + (py1 - py0) * i / nstrip, yb = py0 + (py1 - py0) * (i + 1) / nstrip;
        if (add_rect(sc, bx, ya, bw, yb - ya, chart_colour_scale(1.0 - (i + 0.5) / nstrip), 1.0, 0)) return -1;
    }
    double fr[10] = {bx + 0.5, py0 + 0.5, bx + bw - 0.5, py0 + 0.5, bx + bw - 0.5,
                     py1 - 0.5, bx + 0.5, py1 - 0.5, bx + 0.5, py0 + 0.5};
    if (add_path(sc, fr, 5, 1.0, COL_AXIS, 0, 0)) return -1;
    map mz = {f->zt.lo, f->zt.hi, py1, py0, 0};
    for (size_t i = 0; i < f->zt.n; i++) {
        double y = floor(unit_px(&mz, f->zt.v[i])) + 0.5;
        if (add_line2(sc, bx + bw, y, bx + bw + TICK_LEN, y, 1.0, COL_AXIS, 0)) return -1;
        if (add_text(sc, bx + bw + TICK_LEN + 4, unit_px(&mz, f->zt.v[i]) + f->cap_t / 2, f->zt.lab[i], FS_TICK,
                     CHART_ANCHOR_START, 0, 0, COL_TEXT))
            return -1;
    }
    double lx = f->W - PAD - FS_LABEL * FONT_DESCENT;
    if (add_text(sc, lx, (py0 + py1) / 2, f->zlabel, FS_LABEL, CHART_ANCHOR_MIDDLE, 1, 0, COL_TEXT)) return -1;
    return 0;
}

/* The annotations, one text per line of each ('\n' breaks lines). */
static int draw_notes(chart_scene *sc, const chart *c, const frame *f)
{
    for (size_t i = 0; i < c->na; i++) {
        const note *a = &c->a[i];
        if (!valid(&f->mx, a->x) || !valid(&f->my, a->y)) continue;
        double x = to_px(&f->mx, a->x), y = to_px(&f->my, a->y) + FS_ANNOT * FONT_CAP_HEIGHT;
        const char *p = a->text;
        char line[256];
        for (;;) {
            const char *e = strchr(p, '\n');
            size_t l = e ? (size_t)(e - p) : strlen(p);
            if (l >= sizeof line) l = sizeof line - 1;
            memcpy(line, p, l);
            line[l] = '\0';
            if (add_text(sc, x, y, line, FS_ANNOT, a->anchor, 0, 0, COL_TEXT)) return -1;
            y += FS_ANNOT * 1.4;
            if (!e) break;
            p = e + 1;
        }
    }
    return 0;
}

int chart_layout(const chart *c, int width, int height, chart_scene *sc)
{
    memset(sc, 0, sizeof *sc);
    if (!c || width < 100 || height < 80 || width > 10000 || height > 10000) return -1;
    sc->width = width;
    sc->height = height;
    frame *f = malloc(sizeof *f);
    if (!f) return -1;
    int rc = layout_frame(c, width, height, f);
    if (!rc) {
        sc->px0 = f->px0; sc->py0 = f->py0; sc->px1 = f->px1; sc->py1 = f->py1;
        rc = draw_grid(sc, c, f) || draw_series(sc, c, f) || draw_axes(sc, f) || draw_labels(sc, c, f) ||
             (f->heat && draw_colour_bar(sc, f)) || draw_notes(sc, c, f) || legend_box(sc, c) ? -1 : 0;
        if (rc) chart_scene_free(sc);
    }
    free(f);
    return rc;
}
