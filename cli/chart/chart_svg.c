/* SVG renderer of the chart scene: deterministic text, every number through
 * chart_fmt_fixed (2 decimals), no locale dependence. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart/chart.h"

typedef struct sbuf {
    char *s;
    size_t n, cap;
    int oom;
} sbuf;

static void sb_add(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sb_add(sbuf *b, const char *fmt, ...)
{
    if (b->oom) return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int k = vsnprintf(b->s + b->n, b->cap - b->n, fmt, ap);
        va_end(ap);
        if (k < 0) { b->oom = 1; return; }
        if ((size_t)k < b->cap - b->n) { b->n += (size_t)k; return; }
        size_t cap = b->cap * 2 + (size_t)k + 1;
        char *s = realloc(b->s, cap);
        if (!s) { b->oom = 1; return; }
        b->s = s;
        b->cap = cap;
    }
}

/* a number with 2 decimals (trailing zeros kept: fixed width is diff-friendly) */
typedef struct num {
    char s[40];
} num;
static num N(double v)
{
    num r;
    chart_fmt_fixed(r.s, sizeof r.s, v, 2);
    return r;
}

static void sb_text(sbuf *b, const char *t)
{
    for (; *t; t++) {
        switch (*t) {
        case '&': sb_add(b, "&amp;"); break;
        case '<': sb_add(b, "&lt;"); break;
        case '>': sb_add(b, "&gt;"); break;
        case '"': sb_add(b, "&quot;"); break;
        default:
            if ((unsigned char)*t < 0x20) break; /* control characters are not valid XML */
            sb_add(b, "%c", *t);
        }
    }
}

static void colour(sbuf *b, const char *attr, uint32_t rgb) { sb_add(b, " %s=\"#%06X\"", attr, (unsigned)(rgb & 0xFFFFFF)); }

int chart_render_svg(const chart *c, int width, int height, char **out)
{
    *out = NULL;
    chart_scene sc;
    if (chart_layout(c, width, height, &sc)) { errno = EINVAL; return -1; }
    sbuf b = {malloc(65536), 0, 65536, 0};
    if (!b.s) { chart_scene_free(&sc); errno = ENOMEM; return -1; }
    b.s[0] = '\0';
    sb_add(&b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    sb_add(&b, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" "
               "font-family=\"DejaVu Sans, Verdana, Arial, sans-serif\">\n", width, height, width, height);
    sb_add(&b, "<defs><clipPath id=\"fw-plot\"><rect x=\"%s\" y=\"%s\" width=\"%s\" height=\"%s\"/></clipPath></defs>\n",
           N(sc.px0).s, N(sc.py0).s, N(sc.px1 - sc.px0).s, N(sc.py1 - sc.py0).s);
    sb_add(&b, "<rect width=\"%d\" height=\"%d\" fill=\"#FFFFFF\"/>\n", width, height);
    for (size_t i = 0; i < sc.n; i++) {
        const chart_prim *p = &sc.p[i];
        const char *clip = p->clip ? " clip-path=\"url(#fw-plot)\"" : "";
        switch (p->kind) {
        case CHART_PRIM_PATH:
            sb_add(&b, "<polyline fill=\"none\"");
            colour(&b, "stroke", p->rgb);
            sb_add(&b, " stroke-width=\"%s\" stroke-linejoin=\"round\" stroke-linecap=\"%s\"%s%s points=\"", N(p->w).s,
                   p->dashed ? "butt" : "round", p->dashed ? " stroke-dasharray=\"6 4\"" : "", clip);
            for (size_t k = 0; k < p->n; k++)
                sb_add(&b, "%s%s,%s", k ? " " : "", N(p->xy[2 * k]).s, N(p->xy[2 * k + 1]).s);
            sb_add(&b, "\"/>\n");
            break;
        case CHART_PRIM_RECT:
            sb_add(&b, "<rect x=\"%s\" y=\"%s\" width=\"%s\" height=\"%s\"", N(p->x).s, N(p->y).s, N(p->rw).s, N(p->rh).s);
            colour(&b, "fill", p->rgb);
            if (p->opacity < 1.0) sb_add(&b, " fill-opacity=\"%s\"", N(p->opacity).s);
            else sb_add(&b, " shape-rendering=\"crispEdges\"");
            sb_add(&b, "%s/>\n", clip);
            break;
        case CHART_PRIM_CIRCLE:
            sb_add(&b, "<circle cx=\"%s\" cy=\"%s\" r=\"%s\"", N(p->x).s, N(p->y).s, N(p->r).s);
            colour(&b, "fill", p->rgb);
            sb_add(&b, "%s/>\n", clip);
            break;
        case CHART_PRIM_TEXT: {
            static const char *const anchor[] = {"start", "middle", "end"};
            sb_add(&b, "<text x=\"%s\" y=\"%s\" font-size=\"%s\" text-anchor=\"%s\"", N(p->x).s, N(p->y).s,
                   N(p->size).s, anchor[p->anchor]);
            if (p->bold) sb_add(&b, " font-weight=\"bold\"");
            if (p->rot) sb_add(&b, " transform=\"rotate(-90 %s %s)\"", N(p->x).s, N(p->y).s);
            colour(&b, "fill", p->rgb);
            sb_add(&b, ">");
            sb_text(&b, p->text);
            sb_add(&b, "</text>\n");
            break;
        }
        }
    }
    sb_add(&b, "</svg>\n");
    chart_scene_free(&sc);
    if (b.oom) { free(b.s); errno = ENOMEM; return -1; }
    *out = b.s;
    return 0;
}
