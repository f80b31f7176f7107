/* The report page (docs/report.md): the template web/index.html with its placeholders filled (title, CSS, the
 * results JSON, the figures, the WebAssembly module and the scripts), each escaped for where it goes. */
#ifndef FAIRWAY_CLI_REPORT_PAGE_H
#define FAIRWAY_CLI_REPORT_PAGE_H

#include <stddef.h>

#include "util.h"

/* Text safe inside an HTML element or attribute. */
void page_html(cli_text *b, const char *s);

/* Append the figure of one chart: its inline SVG (the text from "<svg" on; the clip path id made unique per
 * chart), the caption and links to charts/NAME.png and .svg. */
void page_figure(cli_text *figs, const char *section, const char *name, const char *svg, const char *caption);

/* The page: the template with {{TITLE}}, {{CSS}}, {{RESULTS}} (results_json), {{CHARTS}} (figures),
 * {{WASM}}, {{API}}, {{JS}}, {{WHATIF}} substituted. 0 or EXIT_COMPUTE (message printed). */
int page_build(cli_text *b, const char *title, const char *results_json, const cli_text *figures, const char *wasm,
               size_t wasm_n);

#endif
