/* The charts of the report (docs/report.md): each made once, in-process, from the project's cases or from the
 * results already gathered, drawn as SVG (inline in the page and charts/NAME.svg) and PNG (charts/NAME.png,
 * scale 2); results.charts lists them. */
#ifndef FAIRWAY_CLI_REPORT_CHARTS_H
#define FAIRWAY_CLI_REPORT_CHARTS_H

#include <cJSON.h>

#include "case/project.h"
#include "util.h"

/* Draw every chart the project has data for into the folder `dir`, append their figures to figs and the
 * list to results.charts. results holds ukc, and optimize / simulate when the project has a simulation.
 * 0 or an exit status (message printed). */
int report_charts(const project *p, cJSON *results, const char *dir, cli_text *figs);

#endif
