/* Chart kinds drawn from a transit case (as fairway ukc and fairway policy read it) or from the sea of a
 * case: spectrum, ptouch, response, beta-hs, depth-ratio, policy. docs/charts.md. */
#ifndef FAIRWAY_CLI_CHART_CASE_H
#define FAIRWAY_CLI_CHART_CASE_H

#include "chart/chart.h"

/* Options of these kinds. */
typedef struct chart_case_opts {
    double kc_max; /* ptouch: the largest clearance of the sweep [m]; 0: twice the available clearance */
} chart_case_opts;

/* 1 if KIND is one of these kinds. */
int chart_case_has(const char *kind);
/* Build the chart of KIND from the case file `in`; 0 or an exit status (message printed). */
int chart_case_make(const char *kind, const char *in, const chart_case_opts *o, chart **out);

#endif
