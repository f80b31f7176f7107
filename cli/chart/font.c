/* The chart font: glyphs of our own design as strokes on a 14-unit em grid.
 *
 * Each glyph is a little path program: "M x y" starts a stroke, "L x y" draws a
 * line to (x, y), "A cx cy rx ry a0 a1" continues the stroke along an
 * elliptical arc from angle a0 to a1 (degrees, anticlockwise when a1 > a0;
 * the arc starts a new stroke if none is open). Baseline y = 0, x-height 7,
 * cap height 10, descender -3; x runs from the left side bearing. */
#include "chart/font.h"

#include <math.h>
#include <string.h>

#include "fairway/common.h"

#define MAXPTS 256

typedef struct glyph {
    uint32_t cp;
    double adv;
    const char *path;
} glyph;

static const glyph glyphs[] = {
    {' ', 5.0, ""},
    {'!', 3.0, "M1.5 10 L1.5 3 M1.5 0 L1.5 0.4"},
    {'"', 5.5, "M1.5 10 L1.5 7 M4 10 L4 7"},
    {'#', 9.0, "M3 0 L4 10 M5.5 0 L6.5 10 M1 3.5 L8 3.5 M1.5 6.5 L8.5 6.5"},
    {'$', 8.0, "A4 7.5 3 2.5 30 270 A4 2.5 3 2.5 90 -150 M4 11 L4 -1"},
    {'%', 9.0, "A2.3 8 1.4 2 0 360 A6.7 2 1.4 2 0 360 M7.5 10 L1.5 0"},
    {'&', 9.0, "M8 0 L2.7 6.2 A3.9 8.3 1.5 1.7 215 -35 L1.6 3.2 A3.7 2.4 2.3 2.4 160 290 L7.5 3.5"},
    {'\'', 3.0, "M1.5 10 L1.5 7"},
    {'(', 5.0, "A5.5 4 4 7.5 120 240"},
    {')', 5.0, "A-0.5 4 4 7.5 60 -60"},
    {'*', 7.0, "M3.5 10 L3.5 5 M1.3 8.8 L5.7 6.2 M5.7 8.8 L1.3 6.2"},
    {'+', 8.0, "M1 4 L7 4 M4 1 L4 7"},
    {',', 3.5, "M1.8 0.5 L1.8 0 L1 -2"},
    {'-', 6.0, "M1 4 L5 4"},
    {'.', 3.0, "M1.5 0 L1.5 0.4"},
    {'/', 5.5, "M0.5 -1 L5 10.5"},
    {'0', 8.0, "A4 5 3 5 0 360"},
    {'1', 8.0, "M1.8 7.8 L4.5 10 L4.5 0 M2 0 L7 0"},
    {'2', 8.0, "A4 7 3 3 160 -40 L1 0 L7 0"},
    {'3', 8.0, "A4 7.5 2.8 2.5 150 -90 A4 2.6 3.1 2.6 90 -150"},
    {'4', 8.0, "M5.5 0 L5.5 10 L0.7 3 L7.3 3"},
    {'5', 8.0, "M6.5 10 L1.7 10 L1.3 5.6 A4 3.2 3 3.2 135 -150"},
    {'6', 8.0, "A4 3.2 3 3.2 0 360 M1 3.2 L1 5 A5 5 4 5 180 65"},
    {'7', 8.0, "M1 10 L7 10 L3 0"},
    {'8', 8.0, "A4 7.6 2.6 2.4 0 360 A4 2.7 3 2.7 0 360"},
    {'9', 8.0, "A4 6.8 3 3.2 0 360 M7 6.8 L7 5 A3 5 4 5 0 -115"},
    {':', 3.0, "M1.5 0 L1.5 0.4 M1.5 6 L1.5 6.4"},
    {';', 3.5, "M1.8 6 L1.8 6.4 M1.8 0.5 L1.8 0 L1 -2"},
    {'<', 8.0, "M7 7 L1 4 L7 1"},
    {'=', 8.0, "M1 5.5 L7 5.5 M1 2.5 L7 2.5"},
    {'>', 8.0, "M1 7 L7 4 L1 1"},
    {'?', 7.5, "A3.8 7.5 2.6 2.5 160 -60 L4 3 M4 0 L4 0.4"},
    {'@', 11.0, "A5.5 4.5 1.7 2.2 0 360 M7.2 6.7 L7.2 3.2 A8.4 3.2 1.2 1.5 180 360 A5.5 4.5 4.5 5.5 0 290"},
    {'A', 8.0, "M0.5 0 L4 10 L7.5 0 M1.8 3.5 L6.2 3.5"},
    {'B', 8.5, "M1 5.2 L4.6 5.2 A4.6 7.6 2.4 2.4 -90 90 L1 10 L1 0 L4.8 0 A4.8 2.6 2.6 2.6 -90 90"},
    {'C', 8.5, "A4.7 5 3.7 5 40 320"},
    {'D', 8.5, "M1 0 L1 10 L3.5 10 A3.5 5 3.8 5 90 -90 L1 0"},
    {'E', 7.5, "M6.5 10 L1 10 L1 0 L6.5 0 M1 5.2 L5.5 5.2"},
    {'F', 7.5, "M6.5 10 L1 10 L1 0 M1 5.2 L5.5 5.2"},
    {'G', 9.0, "A4.7 5 3.7 5 40 360 L7.9 3.5 M8.4 4.5 L5 4.5"},
    {'H', 8.5, "M1 0 L1 10 M7.5 0 L7.5 10 M1 5.2 L7.5 5.2"},
    {'I', 4.0, "M0.6 10 L3.4 10 M2 10 L2 0 M0.6 0 L3.4 0"},
    {'J', 7.0, "M5.5 10 L5.5 3 A3.3 3 2.2 3 0 -170"},
    {'K', 8.0, "M1 0 L1 10 M7 10 L1 3.8 M3.1 6 L7.2 0"},
    {'L', 7.0, "M1 10 L1 0 L6.5 0"},
    {'M', 10.0, "M1 0 L1 10 L5 1.5 L9 10 L9 0"},
    {'N', 8.5, "M1 0 L1 10 L7.5 0 L7.5 10"},
    {'O', 9.0, "A4.5 5 3.6 5 0 360"},
    {'P', 8.0, "M1 0 L1 10 L4.4 10 A4.4 7.3 2.7 2.7 90 -90 L1 4.6"},
    {'Q', 9.0, "A4.5 5 3.6 5 0 360 M5 2.5 L8 -0.6"},
    {'R', 8.0, "M1 0 L1 10 L4.4 10 A4.4 7.3 2.7 2.7 90 -90 L1 4.6 M4.2 4.6 L7.2 0"},
    {'S', 8.0, "A4 7.5 3 2.5 30 270 A4 2.5 3 2.5 90 -150"},
    {'T', 8.0, "M0.5 10 L7.5 10 M4 10 L4 0"},
    {'U', 8.5, "M1 10 L1 3.5 A4.25 3.5 3.25 3.5 180 360 L7.5 10"},
    {'V', 8.0, "M0.5 10 L4 0 L7.5 10"},
    {'W', 11.0, "M0.5 10 L3 0 L5.5 8 L8 0 L10.5 10"},
    {'X', 8.0, "M1 10 L7 0 M7 10 L1 0"},
    {'Y', 8.0, "M0.5 10 L4 5 L7.5 10 M4 5 L4 0"},
    {'Z', 8.0, "M1 10 L7 10 L1 0 L7 0"},
    {'[', 5.0, "M4 10.5 L1.5 10.5 L1.5 -2.5 L4 -2.5"},
    {'\\', 5.5, "M0.5 10.5 L5 -1"},
    {']', 5.0, "M1 10.5 L3.5 10.5 L3.5 -2.5 L1 -2.5"},
    {'^', 8.0, "M1 7 L4 10 L7 7"},
    {'_', 7.0, "M0 -2 L7 -2"},
    {'`', 4.5, "M1.5 10.5 L3 8.5"},
    {'a', 8.0, "A3.9 3.5 2.9 3.5 0 360 M6.8 7 L6.8 0"},
    {'b', 8.0, "M1 10 L1 0 A4.1 3.5 2.9 3.5 180 540"},
    {'c', 7.0, "A4 3.5 2.9 3.5 45 315"},
    {'d', 8.0, "A3.9 3.5 2.9 3.5 0 360 M6.8 10 L6.8 0"},
    {'e', 7.5, "M1.1 3.6 L6.8 3.6 A3.95 3.5 2.85 3.5 0 320"},
    {'f', 5.5, "M5.5 9.6 A4.2 8.5 1.4 1.5 50 180 L2.8 0 M1 7 L5 7"},
    {'g', 8.0, "A3.9 3.5 2.9 3.5 0 360 M6.8 7 L6.8 -1 A3.9 -1 2.9 2 0 -160"},
    {'h', 8.0, "M1 10 L1 0 M1 4 A3.9 4 2.9 3 180 0 L6.8 0"},
    {'i', 3.0, "M1.5 0 L1.5 7 M1.5 9.4 L1.5 9.8"},
    {'j', 4.5, "M3 7 L3 -1.5 A1.6 -1.5 1.4 1.5 0 -140 M3 9.4 L3 9.8"},
    {'k', 7.0, "M1 0 L1 10 M6 7 L1 2.6 M2.9 4.2 L6.4 0"},
    {'l', 3.5, "M1.5 10 L1.5 1.2 A2.7 1.2 1.2 1.2 180 270 L3 0"},
    {'m', 10.5, "M1 0 L1 7 M1 4.6 A3.2 4.6 2.2 2.4 180 0 L5.4 0 M5.4 4.6 A7.6 4.6 2.2 2.4 180 0 L9.8 0"},
    {'n', 8.0, "M1 0 L1 7 M1 4 A3.9 4 2.9 3 180 0 L6.8 0"},
    {'o', 8.0, "A4 3.5 3 3.5 0 360"},
    {'p', 8.0, "M1 7 L1 -3 A4.1 3.5 2.9 3.5 180 540"},
    {'q', 8.0, "A3.9 3.5 2.9 3.5 0 360 M6.8 7 L6.8 -3"},
    {'r', 5.5, "M1 0 L1 7 M1 4 A4 4 3 3 180 75"},
    {'s', 7.0, "A3.5 5.25 2.5 1.75 35 270 A3.5 1.75 2.5 1.75 90 -145"},
    {'t', 6.0, "M2.8 9.2 L2.8 1.2 A4.2 1.2 1.4 1.2 180 270 L5.4 0 M0.8 7 L5.2 7"},
    {'u', 8.0, "M1 7 L1 3 A3.9 3 2.9 3 180 360 M6.8 7 L6.8 0"},
    {'v', 7.0, "M0.5 7 L3.5 0 L6.5 7"},
    {'w', 9.5, "M0.5 7 L2.6 0 L4.75 5.6 L6.9 0 L9 7"},
    {'x', 7.0, "M1 7 L6 0 M6 7 L1 0"},
    {'y', 7.0, "M0.5 7 L3.6 0 M6.5 7 L2.6 -3 L1.4 -3"},
    {'z', 7.0, "M1 7 L6 7 L1 0 L6 0"},
    {'{', 6.0, "M4.8 10.5 A4.8 9 1.3 1.5 90 180 L3.5 5.4 L2 4 L3.5 2.6 L3.5 -1 A4.8 -1 1.3 1.5 180 270"},
    {'|', 4.0, "M2 10.5 L2 -2.5"},
    {'}', 6.0, "M1.2 10.5 A1.2 9 1.3 1.5 90 0 L2.5 5.4 L4 4 L2.5 2.6 L2.5 -1 A1.2 -1 1.3 1.5 0 -90"},
    {'~', 8.0, "M1 4 A2.5 4 1.5 1 180 0 A5.5 4 1.5 1 180 360"},
    {0x00B0, 5.0, "A2.5 8.5 1.5 1.5 0 360"},                 /* degree sign */
    {0x00B5, 8.0, "M1 -3 L1 7 M1 3 A3.9 3 2.9 3 180 360 M6.8 7 L6.8 0"}, /* micro */
    {0x00B7, 3.0, "M1.5 4 L1.5 4.4"},                          /* middle dot */
    {0x00D7, 8.0, "M1.5 1.5 L6.5 6.5 M6.5 1.5 L1.5 6.5"},    /* multiplication */
    {0x2212, 8.0, "M1 4 L7 4"},                                /* minus */
    {0x0394, 9.0, "M0.5 0 L4.5 10 L8.5 0 L0.5 0"},             /* Delta */
    {0x03B1, 8.5, "A3.6 3.5 2.6 3.5 20 340 M6.05 4.7 L7.6 0 M6.05 2.3 L7.4 7"}, /* alpha */
    {0x03B2, 7.5, "M1 -3 L1 7.6 A3.3 7.6 2.3 2.4 180 -90 L2.4 5.2 M3.3 5.2 A3.5 2.6 2.7 2.6 90 -100 L1 1"}, /* beta */
    {0x03B4, 8.0, "A4 3.2 3 3.2 0 360 M4 6.4 L2 8.4 L2.5 10 L6.5 10"}, /* delta */
    {0x03B7, 8.0, "M1 7 L1 0 M1 4 A3.9 4 2.9 3 180 0 L6.8 -3"},       /* eta */
    {0x03BC, 8.0, "M1 -3 L1 7 M1 3 A3.9 3 2.9 3 180 360 M6.8 7 L6.8 0"}, /* mu */
    {0x03C3, 9.0, "A3.9 3.3 2.9 3.3 0 360 M3.9 6.6 L8.4 6.6"},       /* sigma */
    {0x03C9, 10.0, "A3 3.5 2 3.5 120 360 A7 3.5 2 3.5 180 420"},     /* omega */
};

/* superscripts drawn as small raised base glyphs */
typedef struct sup {
    uint32_t cp, base;
} sup;
static const sup sups[] = {
    {0x2070, '0'}, {0x00B9, '1'}, {0x00B2, '2'}, {0x00B3, '3'}, {0x2074, '4'}, {0x2075, '5'},
    {0x2076, '6'}, {0x2077, '7'}, {0x2078, '8'}, {0x2079, '9'}, {0x207B, '-'}, {0x207A, '+'},
};
#define SUP_SCALE 0.72
#define SUP_RAISE 4.2

static const glyph box_glyph = {0xFFFD, 8.0, "M1 0 L1 10 L7 10 L7 0 L1 0"};

uint32_t font_utf8_next(const char **s)
{
    const unsigned char *p = (const unsigned char *)*s;
    if (!*p) return 0;
    uint32_t c = p[0];
    int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (!len) { (*s)++; return 0xFFFD; }
    if (len == 1) { (*s)++; return c; }
    c &= 0x3F >> (len - 1);
    for (int i = 1; i < len; i++) {
        if ((p[i] & 0xC0) != 0x80) { *s += i; return 0xFFFD; }
        c = (c << 6) | (p[i] & 0x3F);
    }
    *s += len;
    return c;
}

static const glyph *find_glyph(uint32_t cp)
{
    if (cp >= 32 && cp <= 126 && glyphs[cp - 32].cp == cp) return &glyphs[cp - 32];
    for (size_t i = 0; i < sizeof glyphs / sizeof glyphs[0]; i++)
        if (glyphs[i].cp == cp) return &glyphs[i];
    return NULL;
}

/* glyph, scale and raise for a code point (box for unknown ones) */
static const glyph *lookup(uint32_t cp, double *scale, double *raise)
{
    *scale = 1.0;
    *raise = 0.0;
    const glyph *g = find_glyph(cp);
    if (g) return g;
    for (size_t i = 0; i < sizeof sups / sizeof sups[0]; i++)
        if (sups[i].cp == cp) {
            *scale = SUP_SCALE;
            *raise = SUP_RAISE;
            return find_glyph(sups[i].base);
        }
    return &box_glyph;
}

int font_has_glyph(uint32_t cp)
{
    double s, r;
    return lookup(cp, &s, &r) != &box_glyph;
}

double font_text_width(const char *utf8, double size)
{
    double w = 0.0, s, r;
    uint32_t cp;
    while ((cp = font_utf8_next(&utf8)) != 0) w += lookup(cp, &s, &r)->adv * s;
    return w * size / FONT_UNITS_PER_EM;
}

double font_stroke_width(double size, int bold)
{
    double w = size * (bold ? 0.105 : 0.085);
    return w < 0.9 ? 0.9 : w;
}

/* locale-independent number parser for the glyph programs */
static double parse_num(const char **s)
{
    const char *p = *s;
    while (*p == ' ') p++;
    int neg = 0;
    if (*p == '-') { neg = 1; p++; }
    double v = 0.0, f = 0.1;
    while (*p >= '0' && *p <= '9') v = v * 10.0 + (*p++ - '0');
    if (*p == '.') {
        p++;
        while (*p >= '0' && *p <= '9') { v += f * (*p++ - '0'); f *= 0.1; }
    }
    *s = p;
    return neg ? -v : v;
}

typedef struct emitter {
    double ox, oy, u, pen, gscale, graise;
    int rotate;
    double pts[2 * MAXPTS];
    size_t n;
    font_stroke_fn fn;
    void *ctx;
} emitter;

static void put(emitter *e, double gx, double gy)
{
    if (e->n >= MAXPTS) return;
    gx = e->pen + gx * e->gscale;
    gy = gy * e->gscale + e->graise;
    double X, Y;
    if (e->rotate) { X = e->ox - gy * e->u; Y = e->oy - gx * e->u; }
    else { X = e->ox + gx * e->u; Y = e->oy - gy * e->u; }
    e->pts[2 * e->n] = X;
    e->pts[2 * e->n + 1] = Y;
    e->n++;
}

static void flush(emitter *e)
{
    if (e->n >= 2) e->fn(e->ctx, e->pts, e->n);
    e->n = 0;
}

static void run_glyph(emitter *e, const char *p)
{
    for (;;) {
        while (*p == ' ') p++;
        char op = *p;
        if (!op) break;
        p++;
        if (op == 'M') {
            flush(e);
            double x = parse_num(&p), y = parse_num(&p);
            put(e, x, y);
        } else if (op == 'L') {
            double x = parse_num(&p), y = parse_num(&p);
            put(e, x, y);
        } else if (op == 'A') {
            double cx = parse_num(&p), cy = parse_num(&p), rx = parse_num(&p), ry = parse_num(&p);
            double a0 = parse_num(&p), a1 = parse_num(&p);
            int k = (int)ceil(fabs(a1 - a0) / 12.0);
            if (k < 2) k = 2;
            for (int i = 0; i <= k; i++) {
                double a = (a0 + (a1 - a0) * i / k) * FW_PI / 180.0;
                put(e, cx + rx * cos(a), cy + ry * sin(a));
            }
        } else {
            break; /* malformed program: stop */
        }
    }
    flush(e);
}

void font_text_strokes(const char *utf8, double x, double y, double size, int rotate, font_stroke_fn fn,
                       void *ctx)
{
    emitter e;
    e.ox = x;
    e.oy = y;
    e.u = size / FONT_UNITS_PER_EM;
    e.pen = 0.0;
    e.rotate = rotate;
    e.n = 0;
    e.fn = fn;
    e.ctx = ctx;
    uint32_t cp;
    while ((cp = font_utf8_next(&utf8)) != 0) {
        const glyph *g = lookup(cp, &e.gscale, &e.graise);
        run_glyph(&e, g->path);
        e.pen += g->adv * e.gscale;
    }
}
