/* The chart model and its builders (chart.h); the layout is in chart_layout.c. docs/charts.md. */
#include "chart/chart.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart/chart_model.h"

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

char *chart_dup(const char *s)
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
    c->title = chart_dup(title);
    c->ax[0].quantity = chart_dup("x");
    c->ax[0].unit = chart_dup("");
    c->ax[1].quantity = chart_dup("y");
    c->ax[1].unit = chart_dup("");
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
    char *q = chart_dup(quantity), *u = chart_dup(unit);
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

double *chart_copy(const double *v, size_t n)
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
    s->label = chart_dup(label);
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
    s->x = chart_copy(x, n);
    s->y = chart_copy(y, n);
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
    s->unit = chart_dup(unit);
    s->x = chart_copy(xe, nx + 1);
    s->y = chart_copy(ye, ny + 1);
    s->z = chart_copy(z, nx * ny);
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
    a->text = chart_dup(text);
    if (!a->text) return -1;
    c->na++;
    return 0;
}
