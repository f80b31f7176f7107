/* The chart font: a vector stroke font of our own design (see docs/charts.md).
 *
 * Glyphs are polylines and elliptical arcs on a grid of 14 units per em:
 * baseline 0, x-height 7, cap height 10, descender -3. A text of size S px
 * (the em) is drawn with strokes of width font_stroke_width(S) and round
 * caps and joins. Covers ASCII 32-126, the degree sign, superscript digits
 * and minus, the middle dot, micro, multiplication and minus signs, and the
 * Greek letters alpha, beta, delta, Delta, eta, mu, sigma, omega. Text is
 * UTF-8; a code point without a glyph is drawn as a box. */
#ifndef FAIRWAY_CLI_FONT_H
#define FAIRWAY_CLI_FONT_H

#include <stddef.h>
#include <stdint.h>

#define FONT_UNITS_PER_EM 14.0
#define FONT_CAP_HEIGHT (10.0 / FONT_UNITS_PER_EM)   /* in em */
#define FONT_X_HEIGHT (7.0 / FONT_UNITS_PER_EM)
#define FONT_DESCENT (3.0 / FONT_UNITS_PER_EM)

/* Receives one stroke (a polyline of n points, xy interleaved) in output coordinates. */
typedef void (*font_stroke_fn)(void *ctx, const double *xy, size_t n);

/* Decode the next UTF-8 code point of *s and advance *s (U+FFFD for bad bytes; 0 at the end). */
uint32_t font_utf8_next(const char **s);
/* 1 if the font has a glyph for cp. */
int font_has_glyph(uint32_t cp);
/* Advance width of a text at size px. */
double font_text_width(const char *utf8, double size);
/* Stroke width used for text at size px (bold: heavier). */
double font_stroke_width(double size, int bold);
/* Emit the strokes of a text whose baseline starts at (x, y) (y down). rotate = 0:
 * horizontal; rotate = 1: turned 90 degrees anticlockwise (reads bottom to top). */
void font_text_strokes(const char *utf8, double x, double y, double size, int rotate, font_stroke_fn fn,
                       void *ctx);

#endif
