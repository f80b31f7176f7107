/* Chart tests: exact SVG against a golden file; PNG decoded back with libpng
 * (size, line pixels in the plot area, title ink, identical bytes twice);
 * heat map, log axis, bad values, number formatting, font coverage.
 * usage: test_chart GOLDEN_DIR SCRATCH_DIR [--update] */
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chart/chart.h"
#include "chart/font.h"

static int failures = 0;
#define CHECK(cond, ...) do { if (!(cond)) { failures++; fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
    fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); } } while (0)

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, n = 0;
    char *b = malloc(cap + 1);
    size_t k;
    while (b && (k = fread(b + n, 1, cap - n, f)) > 0) {
        n += k;
        if (n == cap) { char *nb = realloc(b, 2 * cap + 1); if (!nb) { free(b); b = NULL; break; } b = nb; cap *= 2; }
    }
    fclose(f);
    if (!b) return NULL;
    b[n] = '\0';
    if (len) *len = n;
    return b;
}

/* the fixed small chart of the golden file */
static chart *line_chart(void)
{
    double x[11], y[11];
    for (int i = 0; i <= 10; i++) { x[i] = i; y[i] = i; }
    y[5] = NAN; /* breaks the line, never written */
    chart *c = chart_new("Test: y = x");
    chart_axis(c, CHART_X, "time t", "s", CHART_LINEAR);
    chart_axis(c, CHART_Y, "level \xCE\xB7", "m", CHART_LINEAR);
    chart_axis_range(c, CHART_X, 0, 10);
    chart_axis_range(c, CHART_Y, 0, 10);
    chart_add_line(c, "y = x", x, y, 11);
    double px[3] = {2, 4, 8}, py[3] = {6, 7, INFINITY};
    chart_add_points(c, "points", px, py, 3);
    chart_add_hline(c, "limit", 8.0);
    chart_annotate(c, 6, 3, "note <&>\nsecond line", CHART_ANCHOR_START);
    chart_legend(c, CHART_LEGEND_TOP_LEFT);
    return c;
}

typedef struct image {
    int w, h;
    unsigned char *px;
} image;

static int read_png(const char *path, image *im)
{
    png_image p;
    memset(&p, 0, sizeof p);
    p.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&p, path)) return -1;
    p.format = PNG_FORMAT_RGB;
    im->w = (int)p.width;
    im->h = (int)p.height;
    im->px = malloc(PNG_IMAGE_SIZE(p));
    if (!im->px || !png_image_finish_read(&p, NULL, im->px, 0, NULL)) { png_image_free(&p); free(im->px); return -1; }
    return 0;
}

static int ink(const image *im, int x, int y)
{
    if (x < 0 || y < 0 || x >= im->w || y >= im->h) return 0;
    const unsigned char *q = im->px + 3 * ((size_t)y * im->w + x);
    return q[0] < 200 || q[1] < 200 || q[2] < 200;
}

/* a pixel near (x, y) that is bluish (the first palette colour, 0x0072B2) */
static int blue_near(const image *im, double x, double y, int r)
{
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++) {
            int X = (int)floor(x) + dx, Y = (int)floor(y) + dy;
            if (X < 0 || Y < 0 || X >= im->w || Y >= im->h) continue;
            const unsigned char *q = im->px + 3 * ((size_t)Y * im->w + X);
            if (q[2] > 120 && q[0] < 90 && q[2] > q[0] + 60) return 1;
        }
    return 0;
}

static void test_svg(const char *golden_dir, int update)
{
    chart *c = line_chart();
    char *svg = NULL;
    CHECK(chart_render_svg(c, 400, 300, &svg) == 0, "render svg");
    char path[4096];
    snprintf(path, sizeof path, "%s/golden_line.svg", golden_dir);
    if (update) {
        FILE *f = fopen(path, "wb");
        CHECK(f && fputs(svg, f) != EOF && fclose(f) == 0, "write %s", path);
    } else {
        char *want = slurp(path, NULL);
        CHECK(want != NULL, "read %s", path);
        CHECK(want && strcmp(want, svg) == 0, "SVG differs from %s (rerun with --update after checking)", path);
        free(want);
    }
    CHECK(svg && !strstr(svg, "nan") && !strstr(svg, "inf"), "non-finite number in SVG");
    CHECK(svg && strstr(svg, "note &lt;&amp;&gt;"), "text not escaped");
    CHECK(svg && strstr(svg, "clip-path=\"url(#fw-plot)\""), "no clip path");
    CHECK(svg && strstr(svg, ">level \xCE\xB7 [m]</text>"), "axis label");
    /* the NaN breaks the line into two polylines */
    size_t nl = 0;
    for (const char *p = svg; p && (p = strstr(p, "stroke=\"#0072B2\" stroke-width=\"1.75\"")); p++) nl++;
    CHECK(nl == 3, "expected 2 line pieces + legend swatch, got %zu", nl);
    char *again = NULL;
    chart_render_svg(c, 400, 300, &again);
    CHECK(again && svg && strcmp(svg, again) == 0, "SVG not deterministic");
    free(again);
    free(svg);
    chart_free(c);
}

static void test_png(const char *dir)
{
    chart *c = line_chart();
    char p1[4096], p2[4096], p3[4096];
    snprintf(p1, sizeof p1, "%s/a.png", dir);
    snprintf(p2, sizeof p2, "%s/b.png", dir);
    snprintf(p3, sizeof p3, "%s/c.png", dir);
    CHECK(chart_render_png(c, 400, 300, 1.0, p1) == 0, "render png");
    CHECK(chart_render_png(c, 400, 300, 1.0, p2) == 0, "render png twice");
    size_t n1 = 0, n2 = 0;
    char *a = slurp(p1, &n1), *b = slurp(p2, &n2);
    CHECK(a && b && n1 == n2 && memcmp(a, b, n1) == 0, "PNG bytes differ between two renderings");
    free(a);
    free(b);
    image im;
    CHECK(read_png(p1, &im) == 0, "decode %s", p1);
    if (!failures) {
        CHECK(im.w == 400 && im.h == 300, "size %dx%d", im.w, im.h);
        chart_scene sc;
        CHECK(chart_layout(c, 400, 300, &sc) == 0, "layout");
        /* along y = x (both axes 0..10), away from the NaN gap at 4..6 */
        double t[] = {0.5, 1.5, 2.5, 3.5, 6.5, 7.5, 8.5, 9.5};
        for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
            double X = sc.px0 + t[i] / 10 * (sc.px1 - sc.px0), Y = sc.py1 - t[i] / 10 * (sc.py1 - sc.py0);
            CHECK(blue_near(&im, X, Y, 1), "no line pixel at data (%g, %g) = px (%.1f, %.1f)", t[i], t[i], X, Y);
        }
        /* the gap: nothing blue at (5, 5) */
        double X = sc.px0 + 0.5 * (sc.px1 - sc.px0), Y = sc.py1 - 0.5 * (sc.py1 - sc.py0);
        CHECK(!blue_near(&im, X, Y, 2), "line drawn across the NaN gap");
        /* title: ink in the band above the plot, around the centre */
        int title = 0;
        for (int y = 0; y < (int)sc.py0; y++)
            for (int x = 150; x < 250; x++) title += ink(&im, x, y);
        CHECK(title > 40, "title area nearly empty (%d ink pixels)", title);
        /* plot area corner outside the data stays white */
        CHECK(!ink(&im, (int)sc.px1 - 20, (int)sc.py1 - 20), "unexpected ink in empty plot area");
        chart_scene_free(&sc);
        free(im.px);
    }
    CHECK(chart_render_png(c, 400, 300, 2.0, p3) == 0, "render png at 2x");
    if (read_png(p3, &im) == 0) {
        CHECK(im.w == 800 && im.h == 600, "2x size %dx%d", im.w, im.h);
        free(im.px);
    }
    CHECK(chart_render_png(c, 400, 300, 0.0, p3) != 0, "scale 0 accepted");
    CHECK(chart_render_png(c, 10, 10, 1.0, p3) != 0, "tiny size accepted");
    chart_free(c);
}

static void test_heatmap_log(const char *dir)
{
    double xe[4] = {0, 1, 2, 3}, ye[3] = {1, 10, 100}, z[6] = {0, 1, 2, 3, NAN, 5};
    chart *c = chart_new("heat");
    chart_axis(c, CHART_X, "Tz", "s", CHART_LINEAR);
    chart_axis(c, CHART_Y, "Hs", "m", CHART_LOG10);
    CHECK(chart_add_heatmap(c, "P", "", xe, 3, ye, 2, z) >= 0, "add heat map");
    double lx[4] = {0.5, 1, 2, 3}, ly[4] = {-1, 0, 5, 50}; /* <= 0 skipped on the log axis */
    chart_add_line(c, "l", lx, ly, 4);
    char *svg = NULL;
    CHECK(chart_render_svg(c, 500, 300, &svg) == 0, "heat map svg");
    CHECK(svg && !strstr(svg, "nan") && !strstr(svg, "inf"), "non-finite in heat map SVG");
    CHECK(svg && strstr(svg, "10\xC2\xB9"), "log decade label 10^1");
    free(svg);
    char p[4096];
    snprintf(p, sizeof p, "%s/h.png", dir);
    CHECK(chart_render_png(c, 500, 300, 1.0, p) == 0, "heat map png");
    chart_free(c);
    c = chart_new("bad");
    CHECK(chart_axis_range(c, CHART_X, 1, 1) != 0, "empty range accepted");
    chart_axis(c, CHART_Y, "y", "", CHART_LOG10);
    CHECK(chart_axis_range(c, CHART_Y, 0, 1) != 0, "log range from 0 accepted");
    CHECK(chart_add_hline(c, "x", NAN) < 0, "NaN reference line accepted");
    chart_free(c);
}

/* A categorical x axis (chart_axis_categories): labels at 1..n, bars at x = 1..n, no vertical grid. Expected
 * pixels from the scene's own plot area and the stated range 0.5..n + 0.5 (linear map). */
static void test_categories(const char *dir)
{
    static const char *const cats[3] = {"first", "second", "third"};
    double x[3] = {1, 2, 3}, y[3] = {1, 2, 3};
    chart *c = chart_new("categories");
    chart_axis(c, CHART_X, "method", "", CHART_LINEAR);
    chart_axis(c, CHART_Y, "width", "m", CHART_LINEAR);
    CHECK(chart_axis_categories(c, CHART_X, cats, 3) == 0, "categories refused");
    chart_axis_range(c, CHART_Y, 0, 4);
    CHECK(chart_add_bars(c, "bars", x, y, 3, 0.5) >= 0, "bars");
    char *svg = NULL;
    CHECK(chart_render_svg(c, 500, 300, &svg) == 0, "categories svg");
    CHECK(svg && strstr(svg, ">first<") && strstr(svg, ">second<") && strstr(svg, ">third<"), "category labels in SVG");
    free(svg);
    chart_scene sc;
    memset(&sc, 0, sizeof sc);
    CHECK(chart_layout(c, 500, 300, &sc) == 0, "layout");
    char p[4096];
    snprintf(p, sizeof p, "%s/cat.png", dir);
    CHECK(chart_render_png(c, 500, 300, 1.0, p) == 0, "categories png");
    image im;
    if (read_png(p, &im) == 0) {
        double sx = (sc.px1 - sc.px0) / 3.0, sy = (sc.py1 - sc.py0) / 4.0;
        /* inside bar 3 (x = 3, y = 1.5) blue; above bar 2 at its centre (x = 2, y = 3.5) pure white: no grid */
        CHECK(blue_near(&im, sc.px0 + (3 - 0.5) * sx, sc.py1 - 1.5 * sy, 1), "bar 3 not drawn");
        int X = (int)floor(sc.px0 + (2 - 0.5) * sx), Y = (int)floor(sc.py1 - 3.5 * sy);
        const unsigned char *q = im.px + 3 * ((size_t)Y * im.w + X);
        CHECK(q[0] == 255 && q[1] == 255 && q[2] == 255, "vertical grid or ink above bar 2: %d %d %d", q[0], q[1], q[2]);
        /* between bars 1 and 2 (x = 1.5, y = 0.5) no bar: width 0.5 leaves 1.25..1.75 empty */
        CHECK(!blue_near(&im, sc.px0 + (1.5 - 0.5) * sx, sc.py1 - 0.5 * sy, 1), "bar drawn between categories");
        free(im.px);
    } else {
        CHECK(0, "decode %s", p);
    }
    chart_scene_free(&sc);
    chart_free(c);
    c = chart_new("bad");
    CHECK(chart_axis_categories(c, CHART_X, cats, 0) != 0, "0 categories accepted");
    chart_axis(c, CHART_Y, "y", "", CHART_LOG10);
    CHECK(chart_axis_categories(c, CHART_Y, cats, 3) != 0, "categories on a log axis accepted");
    chart_free(c);
}

static void test_format_font(void)
{
    char b[64];
    chart_fmt_fixed(b, sizeof b, -0.001, 2);
    CHECK(!strcmp(b, "0.00"), "-0.001 -> %s", b);
    chart_fmt_fixed(b, sizeof b, -1.5, 2);
    CHECK(!strcmp(b, "-1.50"), "-1.5 -> %s", b);
    chart_fmt_fixed(b, sizeof b, 1234567.891, 3);
    CHECK(!strcmp(b, "1234567.891"), "-> %s", b);
    chart_fmt_fixed(b, sizeof b, 42, 0);
    CHECK(!strcmp(b, "42"), "-> %s", b);
    for (uint32_t cp = 32; cp <= 126; cp++) CHECK(font_has_glyph(cp), "no glyph for %u", (unsigned)cp);
    uint32_t extra[] = {0xB0, 0xB2, 0xB5, 0xB7, 0x3B1, 0x3B2, 0x3B7, 0x3C3, 0x3C9, 0x394, 0x2212};
    for (size_t i = 0; i < sizeof extra / sizeof extra[0]; i++) CHECK(font_has_glyph(extra[i]), "no glyph U+%04X", (unsigned)extra[i]);
    CHECK(!font_has_glyph(0x4E00), "unexpected CJK glyph");
    CHECK(fabs(font_text_width("00", 14) - 16.0) < 1e-12, "digit advance");
}

/* Charts drawn by `fairway chart` (run.sh): the plot holds data. Series are drawn in the palette's
 * saturated colours, while frame, grid, ticks and text are grey or black; the legend's swatches are
 * short (about 24 x 2 px per entry at scale 1). So a chart with data has far more saturated pixels
 * than its legend could give: at least 1000 per unit of scale squared (one line across a 720 px
 * plot gives about 1300). A chart whose series were all lost (NaN, clipped away, empty) fails. */
static int saturated(const unsigned char *q)
{
    int mx = q[0] > q[1] ? (q[0] > q[2] ? q[0] : q[2]) : (q[1] > q[2] ? q[1] : q[2]);
    int mn = q[0] < q[1] ? (q[0] < q[2] ? q[0] : q[2]) : (q[1] < q[2] ? q[1] : q[2]);
    return mx - mn > 60;
}

static void test_cli_pngs(int n, char **files)
{
    for (int i = 0; i < n; i++) {
        image im;
        if (read_png(files[i], &im) != 0) { CHECK(0, "decode %s", files[i]); continue; }
        double scale = im.w / 720.0; /* fairway chart's default width 720 px */
        size_t count = 0;
        for (size_t k = 0; k < (size_t)im.w * im.h; k++) count += saturated(im.px + 3 * k);
        CHECK(count >= 1000.0 * scale * scale, "%s: only %zu saturated pixels: no data drawn?", files[i], count);
        printf("  %s: %dx%d, %zu data-coloured pixels\n", files[i], im.w, im.h, count);
        free(im.px);
    }
}

int main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "--cli-pngs")) {
        test_cli_pngs(argc - 2, argv + 2);
        if (failures) { fprintf(stderr, "chart: %d failure(s)\n", failures); return 1; }
        printf("chart: the CLI's PNG charts hold data\n");
        return 0;
    }
    if (argc < 3) { fprintf(stderr, "usage: test_chart GOLDEN_DIR SCRATCH_DIR [--update] | --cli-pngs FILE.png...\n"); return 2; }
    int update = argc > 3 && !strcmp(argv[3], "--update");
    test_format_font();
    test_svg(argv[1], update);
    test_png(argv[2]);
    test_heatmap_log(argv[2]);
    test_categories(argv[2]);
    if (failures) { fprintf(stderr, "chart: %d failure(s)\n", failures); return 1; }
    printf("chart: all tests passed\n");
    return 0;
}
