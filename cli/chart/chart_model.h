/* The chart model behind the opaque `chart` of chart.h, shared by the builders (chart.c) and the layout
 * (chart_layout.c); private to cli/chart. docs/charts.md. */
#ifndef FAIRWAY_CLI_CHART_MODEL_H
#define FAIRWAY_CLI_CHART_MODEL_H

#include "chart/chart.h"

#define MAX_TICKS 64   /* ticks of an axis, and category labels */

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

/* A copy of s ("" for NULL), or NULL without memory. */
char *chart_dup(const char *s);
/* A copy of the n numbers v, or NULL without memory. */
double *chart_copy(const double *v, size_t n);

#endif
