/* The chart model, its builders, and the layout shared by the SVG and PNG renderers. */
#include "chart/chart.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
#define MAX_TICKS 64

#define COL_TEXT 0x222222u
#define COL_AXIS 0x333333u
#define COL_GRID 0xDDDDDDu

typedef struct axis_def {
    char *quantity, *unit;
    chart_scale scale;
    int fixed;
    double min, max;
    char cat[MAX_TICKS][32];     /* category labels at 1..ncat (chart_axis_categories) */
    size_t ncat;
} axis_def;

typedef struct series {
    chart_series_kind kind;
    char *label, *unit;          /* unit: heat map colour bar only */
    size_t colour;
    int dashed;
    double width;                /* line width px, or bar width in x units */
    double *x, *y, *z;
    size_t n, nx, ny;
    double value;
} series;

typedef struct note {
    double x, y;
    char *text;
    chart_anchor anchor;
} note;

struct chart {
    char *title;
    axis_def ax[2];
    series *s;
    size_t ns, scap;
    note *a;
    size_t na, acap;
    chart_legend_pos legend;
};

static const uint32_t palette[CHART_PALETTE_N] = {
    0x0072B2, /* blue */
    0xD55E00, /* vermillion */
    0x009E73, /* bluish green */
    0xCC79A7, /* reddish purple */
    0xE69F00, /* orange */
    0x56B4E9, /* sky blue */
    0x000000, /* black */
    0xF0E442, /* yellow (last: weak on white) */
};

uint32_t chart_palette(size_t i) { return palette[i % CHART_PALETTE_N]; }

uint32_t chart_colour_scale(double t)
{
    static const unsigned char k[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                          {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                          {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
    if (!(t >= 0.0)) t = 0.0;
    if (t > 1.0) t = 1.0;
    double f = t * 8.0;
    int i = (int)f;
    if (i >= 8) i = 7;
    f -= i;
    uint32_t c = 0;
    for (int j = 0; j < 3; j++) c = (c << 8) | (uint32_t)lrint(k[i][j] + (k[i + 1][j] - k[i][j]) * f);
    return c;
}

void chart_fmt_fixed(char *buf, size_t len, double v, int decimals)
{
    if (!isfinite(v)) { snprintf(buf, len, "%s", v != v ? "nan" : v > 0 ? "inf" : "-inf"); return; }
    if (decimals < 0) decimals = 0;
    if (decimals > 9) decimals = 9;
    unsigned long long p = 1;
    for (int i = 0; i < decimals; i++) p *= 10;
    double r = round(fabs(v) * (double)p);
    if (r > 9.0e15) { snprintf(buf, len, "%.6e", v); return; }
    unsigned long long k = (unsigned long long)r;
    const char *sign = v < 0 && k != 0 ? "-" : "";
    if (decimals == 0) snprintf(buf, len, "%s%llu", sign, k);
    else snprintf(buf, len, "%s%llu.%0*llu", sign, k / p, decimals, k % p);
}

static char *dup(const char *s)
{
    if (!s) s = "";
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

chart *chart_new(const char *title)
{
    chart *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->title = dup(title);
    c->ax[0].quantity = dup("x");
    c->ax[0].unit = dup("");
    c->ax[1].quantity = dup("y");
    c->ax[1].unit = dup("");
    if (!c->title || !c->ax[0].quantity || !c->ax[0].unit || !c->ax[1].quantity || !c->ax[1].unit) {
        chart_free(c);
        return NULL;
    }
    return c;
}

void chart_free(chart *c)
{
    if (!c) return;
    free(c->title);
    for (int i = 0; i < 2; i++) { free(c->ax[i].quantity); free(c->ax[i].unit); }
    for (size_t i = 0; i < c->ns; i++) {
        free(c->s[i].label); free(c->s[i].unit);
        free(c->s[i].x); free(c->s[i].y); free(c->s[i].z);
    }
    free(c->s);
    for (size_t i = 0; i < c->na; i++) free(c->a[i].text);
    free(c->a);
    free(c);
}

int chart_axis(chart *c, chart_axis_id a, const char *quantity, const char *unit, chart_scale scale)
{
    if (!c || (a != CHART_X && a != CHART_Y) || (scale != CHART_LINEAR && scale != CHART_LOG10)) return -1;
    char *q = dup(quantity), *u = dup(unit);
    if (!q || !u) { free(q); free(u); return -1; }
    free(c->ax[a].quantity);
    free(c->ax[a].unit);
    c->ax[a].quantity = q;
    c->ax[a].unit = u;
    c->ax[a].scale = scale;
    return 0;
}

int chart_axis_categories(chart *c, chart_axis_id a, const char *const *labels, size_t n)
{
    if (!c || (a != CHART_X && a != CHART_Y) || !labels || n < 1 || n > MAX_TICKS || c->ax[a].scale != CHART_LINEAR)
        return -1;
    for (size_t i = 0; i < n; i++) snprintf(c->ax[a].cat[i], sizeof c->ax[a].cat[0], "%s", labels[i] ? labels[i] : "");
    c->ax[a].ncat = n;
    c->ax[a].fixed = 1;
    c->ax[a].min = 0.5;
    c->ax[a].max = (double)n + 0.5;
    return 0;
}

int chart_axis_range(chart *c, chart_axis_id a, double min, double max)
{
    if (!c || (a != CHART_X && a != CHART_Y) || !isfinite(min) || !isfinite(max) || !(min < max)) return -1;
    if (c->ax[a].scale == CHART_LOG10 && !(min > 0)) return -1;
    c->ax[a].fixed = 1;
    c->ax[a].min = min;
    c->ax[a].max = max;
    return 0;
}

void chart_legend(chart *c, chart_legend_pos pos)
{
    if (c) c->legend = pos;
}

static double *copy(const double *v, size_t n)
{
    double *d = malloc((n ? n : 1) * sizeof *d);
    if (d && n) memcpy(d, v, n * sizeof *d);
    return d;
}

static series *new_series(chart *c, chart_series_kind kind, const char *label)
{
    if (c->ns == c->scap) {
        size_t cap = c->scap ? 2 * c->scap : 8;
        series *s = realloc(c->s, cap * sizeof *s);
        if (!s) return NULL;
        c->s = s;
        c->scap = cap;
    }
    series *s = &c->s[c->ns];
    memset(s, 0, sizeof *s);
    s->kind = kind;
    s->label = dup(label);
    if (!s->label) return NULL;
    s->colour = c->ns;
    s->width = kind == CHART_SERIES_LINE ? 1.75 : kind == CHART_SERIES_BARS ? 0.0 : 1.25;
    s->dashed = kind == CHART_SERIES_HLINE || kind == CHART_SERIES_VLINE;
    return s;
}

static int add_xy(chart *c, chart_series_kind kind, const char *label, const double *x, const double *y, size_t n)
{
    if (!c || (n && (!x || !y))) return -1;
    series *s = new_series(c, kind, label);
    if (!s) return -1;
    s->x = copy(x, n);
    s->y = copy(y, n);
    s->n = n;
    if (!s->x || !s->y) { free(s->x); free(s->y); free(s->label); return -1; }
    return (int)c->ns++;
}

int chart_add_line(chart *c, const char *label, const double *x, const double *y, size_t n)
{
    return add_xy(c, CHART_SERIES_LINE, label, x, y, n);
}

int chart_add_points(chart *c, const char *label, const double *x, const double *y, size_t n)
{
    return add_xy(c, CHART_SERIES_POINTS, label, x, y, n);
}

int chart_add_bars(chart *c, const char *label, const double *x, const double *y, size_t n, double width)
{
    if (!(width >= 0) || !isfinite(width)) return -1;
    int i = add_xy(c, CHART_SERIES_BARS, label, x, y, n);
    if (i >= 0) c->s[i].width = width;
    return i;
}

int chart_add_heatmap(chart *c, const char *quantity, const char *unit, const double *xe, size_t nx,
                      const double *ye, size_t ny, const double *z)
{
    if (!c || !xe || !ye || !z || nx == 0 || ny == 0 || nx > 100000 || ny > 100000) return -1;
    series *s = new_series(c, CHART_SERIES_HEATMAP, quantity);
    if (!s) return -1;
    s->unit = dup(unit);
    s->x = copy(xe, nx + 1);
    s->y = copy(ye, ny + 1);
    s->z = copy(z, nx * ny);
    s->nx = nx;
    s->ny = ny;
    if (!s->unit || !s->x || !s->y || !s->z) {
        free(s->unit); free(s->x); free(s->y); free(s->z); free(s->label);
        return -1;
    }
    return (int)c->ns++;
}

static int add_ref(chart *c, chart_series_kind kind, const char *label, double v)
{
    if (!c || !isfinite(v)) return -1;
    series *s = new_series(c, kind, label);
    if (!s) return -1;
    s->value = v;
    return (int)c->ns++;
}

int chart_add_hline(chart *c, const char *label, double y) { return add_ref(c, CHART_SERIES_HLINE, label, y); }
int chart_add_vline(chart *c, const char *label, double x) { return add_ref(c, CHART_SERIES_VLINE, label, x); }

int chart_series_style(chart *c, int i, size_t colour, int dashed, double width)
{
    if (!c || i < 0 || (size_t)i >= c->ns || !(width > 0) || width > 50) return -1;
    c->s[i].colour = colour;
    c->s[i].dashed = dashed != 0;
    if (c->s[i].kind != CHART_SERIES_BARS && c->s[i].kind != CHART_SERIES_HEATMAP) c->s[i].width = width;
    return 0;
}

int chart_annotate(chart *c, double x, double y, const char *text, chart_anchor anchor)
{
    if (!c || !text || !isfinite(x) || !isfinite(y)) return -1;
    if (c->na == c->acap) {
        size_t cap = c->acap ? 2 * c->acap : 4;
        note *a = realloc(c->a, cap * sizeof *a);
        if (!a) return -1;
        c->a = a;
        c->acap = cap;
    }
    note *a = &c->a[c->na];
    a->x = x;
    a->y = y;
    a->anchor = anchor;
    a->text = dup(text);
    if (!a->text) return -1;
    c->na++;
    return 0;
}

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
    p->xy = copy(xy, 2 * n);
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
    p->text = dup(text);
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
                double w = s->width;
                if (w <= 0) {
                    w = INFINITY;
                    for (size_t k = 1; k < s->n; k++) if (s->x[k] != s->x[k - 1]) w = fmin(w, fabs(s->x[k] - s->x[k - 1]));
                    w = isfinite(w) ? 0.8 * w : 1.0;
                }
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

int chart_layout(const chart *c, int width, int height, chart_scene *sc)
{
    memset(sc, 0, sizeof *sc);
    if (!c || width < 100 || height < 80 || width > 10000 || height > 10000) return -1;
    sc->width = width;
    sc->height = height;
    double W = width, H = height;
    double cap_t = FS_TICK * FONT_CAP_HEIGHT, cap_l = FS_LABEL * FONT_CAP_HEIGHT;

    /* title, shrunk to fit */
    double tsize = FS_TITLE, tw = font_text_width(c->title, tsize);
    if (tw > W - 2 * PAD && tw > 0) tsize = fmax(8.0, tsize * (W - 2 * PAD) / tw);
    double top = c->title[0] ? PAD + tsize * FONT_CAP_HEIGHT + 12.0 : PAD + 4.0;
    double bottom = TICK_LEN + 4 + cap_t + 3 + 9 + cap_l + FS_LABEL * FONT_DESCENT + PAD;
    double py0 = floor(top), py1 = floor(H - bottom);

    double zlo = 0, zhi = 1;
    int heat = z_extent(c, &zlo, &zhi);
    ticks zt;
    double right = PAD + 14.0;
    char zlabel[256] = "";
    if (heat) {
        make_ticks(&zt, 0, 0, zlo, zhi, (py1 - py0) / 45.0);
        for (size_t i = 0; i < c->ns; i++)
            if (c->s[i].kind == CHART_SERIES_HEATMAP) { axis_label(zlabel, sizeof zlabel, c->s[i].label, c->s[i].unit); break; }
        right = 14 + 14 + TICK_LEN + 4 + max_label_width(&zt, FS_TICK) + 10 + FS_LABEL * (FONT_CAP_HEIGHT + FONT_DESCENT) + PAD;
    }

    ticks yt, xt;
    axis_ticks(c, CHART_Y, (py1 - py0) / 45.0, &yt);
    double ylw = max_label_width(&yt, FS_TICK);
    double left = PAD + FS_LABEL * (FONT_CAP_HEIGHT + FONT_DESCENT) + 8 + ylw + 4 + TICK_LEN;
    double px0 = floor(left), px1 = floor(W - right);
    if (px1 - px0 < 20 || py1 - py0 < 20) return -1;
    double target = (px1 - px0) / 90.0;
    for (int tries = 0; tries < 6; tries++) {
        axis_ticks(c, CHART_X, target, &xt);
        double sp = label_spacing(&xt), pxper = (px1 - px0) / (xt.hi - xt.lo);
        if (!isfinite(sp) || sp * pxper >= max_label_width(&xt, FS_TICK) + 12) break;
        target *= 0.6;
    }
    sc->px0 = px0; sc->py0 = py0; sc->px1 = px1; sc->py1 = py1;
    map mx = {xt.lo, xt.hi, px0, px1, xt.log}, my = {yt.lo, yt.hi, py1, py0, yt.log};

    /* background of the plot area, grid */
    if (add_rect(sc, px0, py0, px1 - px0, py1 - py0, 0xFFFFFF, 1.0, 0)) goto oom;
    for (size_t i = 0; i < xt.n && !c->ax[CHART_X].ncat; i++) { /* no grid across categories */
        double x = floor(unit_px(&mx, xt.v[i])) + 0.5;
        if (x <= px0 + 1 || x >= px1 - 1) continue;
        if (add_line2(sc, x, py0, x, py1, 1.0, COL_GRID, 0)) goto oom;
    }
    for (size_t i = 0; i < yt.n; i++) {
        double y = floor(unit_px(&my, yt.v[i])) + 0.5;
        if (y <= py0 + 1 || y >= py1 - 1) continue;
        if (add_line2(sc, px0, y, px1, y, 1.0, COL_GRID, 0)) goto oom;
    }

    /* series */
    double rect[4] = {px0 - 2, py0 - 2, px1 + 2, py1 + 2};
    for (size_t i = 0; i < c->ns; i++) {
        const series *s = &c->s[i];
        uint32_t col = chart_palette(s->colour);
        switch (s->kind) {
        case CHART_SERIES_LINE:
            if (line_series(sc, s, &mx, &my, rect)) goto oom;
            break;
        case CHART_SERIES_POINTS:
            for (size_t k = 0; k < s->n; k++) {
                if (!valid(&mx, s->x[k]) || !valid(&my, s->y[k])) continue;
                double x = to_px(&mx, s->x[k]), y = to_px(&my, s->y[k]);
                if (x < px0 - 0.5 || x > px1 + 0.5 || y < py0 - 0.5 || y > py1 + 0.5) continue;
                if (add_circle(sc, x, y, 3.0, col, 1)) goto oom;
            }
            break;
        case CHART_SERIES_BARS: {
            double w = s->width;
            if (w <= 0) {
                w = INFINITY;
                for (size_t k = 1; k < s->n; k++) if (s->x[k] != s->x[k - 1]) w = fmin(w, fabs(s->x[k] - s->x[k - 1]));
                w = isfinite(w) ? 0.8 * w : 1.0;
            }
            double base = my.log ? py1 : fmin(py1, fmax(py0, to_px(&my, 0.0)));
            for (size_t k = 0; k < s->n; k++) {
                if (!valid(&mx, s->x[k] - w / 2) || !valid(&mx, s->x[k] + w / 2) || !valid(&my, s->y[k])) continue;
                double xa = fmax(px0, to_px(&mx, s->x[k] - w / 2)), xb = fmin(px1, to_px(&mx, s->x[k] + w / 2));
                double ya = fmin(py1, fmax(py0, to_px(&my, s->y[k])));
                double y0 = fmin(ya, base), y1 = fmax(ya, base);
                if (xb > xa && y1 > y0 && add_rect(sc, xa, y0, xb - xa, y1 - y0, col, 1.0, 1)) goto oom;
            }
            break;
        }
        case CHART_SERIES_HEATMAP:
            for (size_t j = 0; j < s->ny; j++)
                for (size_t k = 0; k < s->nx; k++) {
                    double z = s->z[j * s->nx + k];
                    if (!isfinite(z) || !valid(&mx, s->x[k]) || !valid(&mx, s->x[k + 1]) || !valid(&my, s->y[j]) ||
                        !valid(&my, s->y[j + 1]))
                        continue;
                    double xa = to_px(&mx, s->x[k]), xb = to_px(&mx, s->x[k + 1]);
                    double ya = to_px(&my, s->y[j + 1]), yb = to_px(&my, s->y[j]);
                    double x0 = fmax(px0, fmin(xa, xb)), x1 = fmin(px1, fmax(xa, xb));
                    double y0 = fmax(py0, fmin(ya, yb)), y1 = fmin(py1, fmax(ya, yb));
                    double t = (z - zt.lo) / (zt.hi - zt.lo);
                    if (x1 > x0 && y1 > y0 && add_rect(sc, x0, y0, x1 - x0, y1 - y0, chart_colour_scale(t), 1.0, 1)) goto oom;
                }
            break;
        case CHART_SERIES_HLINE:
            if (valid(&my, s->value)) {
                double y = to_px(&my, s->value);
                double q[4] = {px0, y, px1, y};
                if (y >= py0 && y <= py1 && add_path(sc, q, 2, s->width, col, s->dashed, 1)) goto oom;
            }
            break;
        case CHART_SERIES_VLINE:
            if (valid(&mx, s->value)) {
                double x = to_px(&mx, s->value);
                double q[4] = {x, py0, x, py1};
                if (x >= px0 && x <= px1 && add_path(sc, q, 2, s->width, col, s->dashed, 1)) goto oom;
            }
            break;
        }
    }

    /* frame, ticks, tick labels */
    {
        double a = px0 + 0.5, b = px1 - 0.5, t = py0 + 0.5, u = py1 - 0.5;
        double fr[10] = {a, t, b, t, b, u, a, u, a, t};
        if (add_path(sc, fr, 5, 1.0, COL_AXIS, 0, 0)) goto oom;
    }
    for (size_t i = 0; i < xt.n; i++) {
        double x = floor(unit_px(&mx, xt.v[i])) + 0.5;
        if (add_line2(sc, x, py1, x, py1 + TICK_LEN, 1.0, COL_AXIS, 0)) goto oom;
        if (add_text(sc, unit_px(&mx, xt.v[i]), py1 + TICK_LEN + 4 + cap_t, xt.lab[i], FS_TICK, CHART_ANCHOR_MIDDLE, 0, 0,
                     COL_TEXT))
            goto oom;
    }
    for (size_t i = 0; i < xt.nminor; i++) {
        double x = floor(unit_px(&mx, xt.minor[i])) + 0.5;
        if (add_line2(sc, x, py1, x, py1 + MINOR_LEN, 1.0, COL_AXIS, 0)) goto oom;
    }
    for (size_t i = 0; i < yt.n; i++) {
        double y = floor(unit_px(&my, yt.v[i])) + 0.5;
        if (add_line2(sc, px0 - TICK_LEN, y, px0, y, 1.0, COL_AXIS, 0)) goto oom;
        if (add_text(sc, px0 - TICK_LEN - 4, unit_px(&my, yt.v[i]) + cap_t / 2, yt.lab[i], FS_TICK, CHART_ANCHOR_END, 0, 0,
                     COL_TEXT))
            goto oom;
    }
    for (size_t i = 0; i < yt.nminor; i++) {
        double y = floor(unit_px(&my, yt.minor[i])) + 0.5;
        if (add_line2(sc, px0 - MINOR_LEN, y, px0, y, 1.0, COL_AXIS, 0)) goto oom;
    }

    /* axis labels and title */
    {
        char lab[256];
        axis_label(lab, sizeof lab, c->ax[0].quantity, c->ax[0].unit);
        if (add_text(sc, (px0 + px1) / 2, py1 + TICK_LEN + 4 + cap_t + 3 + 9 + cap_l, lab, FS_LABEL, CHART_ANCHOR_MIDDLE, 0,
                     0, COL_TEXT))
            goto oom;
        axis_label(lab, sizeof lab, c->ax[1].quantity, c->ax[1].unit);
        if (add_text(sc, PAD + cap_l, (py0 + py1) / 2, lab, FS_LABEL, CHART_ANCHOR_MIDDLE, 1, 0, COL_TEXT)) goto oom;
        if (add_text(sc, W / 2, PAD + tsize * FONT_CAP_HEIGHT, c->title, tsize, CHART_ANCHOR_MIDDLE, 0, 1, COL_TEXT))
            goto oom;
    }

    /* colour bar */
    if (heat) {
        double bx = px1 + 14, bw = 14;
        int nstrip = 64;
        for (int i = 0; i < nstrip; i++) {
            double ya = py0 + (py1 - py0) * i / nstrip, yb = py0 + (py1 - py0) * (i + 1) / nstrip;
            if (add_rect(sc, bx, ya, bw, yb - ya, chart_colour_scale(1.0 - (i + 0.5) / nstrip), 1.0, 0)) goto oom;
        }
        double fr[10] = {bx + 0.5, py0 + 0.5, bx + bw - 0.5, py0 + 0.5, bx + bw - 0.5, py1 - 0.5, bx + 0.5, py1 - 0.5, bx + 0.5, py0 + 0.5};
        if (add_path(sc, fr, 5, 1.0, COL_AXIS, 0, 0)) goto oom;
        map mz = {zt.lo, zt.hi, py1, py0, 0};
        for (size_t i = 0; i < zt.n; i++) {
            double y = floor(unit_px(&mz, zt.v[i])) + 0.5;
            if (add_line2(sc, bx + bw, y, bx + bw + TICK_LEN, y, 1.0, COL_AXIS, 0)) goto oom;
            if (add_text(sc, bx + bw + TICK_LEN + 4, unit_px(&mz, zt.v[i]) + cap_t / 2, zt.lab[i], FS_TICK,
                         CHART_ANCHOR_START, 0, 0, COL_TEXT))
                goto oom;
        }
        double lx = W - PAD - FS_LABEL * FONT_DESCENT;
        if (add_text(sc, lx, (py0 + py1) / 2, zlabel, FS_LABEL, CHART_ANCHOR_MIDDLE, 1, 0, COL_TEXT)) goto oom;
    }

    /* annotations */
    for (size_t i = 0; i < c->na; i++) {
        const note *a = &c->a[i];
        if (!valid(&mx, a->x) || !valid(&my, a->y)) continue;
        double x = to_px(&mx, a->x), y = to_px(&my, a->y) + FS_ANNOT * FONT_CAP_HEIGHT;
        const char *p = a->text;
        char line[256];
        for (;;) {
            const char *e = strchr(p, '\n');
            size_t l = e ? (size_t)(e - p) : strlen(p);
            if (l >= sizeof line) l = sizeof line - 1;
            memcpy(line, p, l);
            line[l] = '\0';
            if (add_text(sc, x, y, line, FS_ANNOT, a->anchor, 0, 0, COL_TEXT)) goto oom;
            y += FS_ANNOT * 1.4;
            if (!e) break;
            p = e + 1;
        }
    }
    if (legend_box(sc, c)) goto oom;
    return 0;
oom:
    chart_scene_free(sc);
    return -1;
}
