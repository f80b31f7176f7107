/* The computation of `fairway guideline CASE.json` as a function (docs/architecture.md, cli/result): the
 * methods selected by a parsed case, their warnings, and the JSON the command writes. */
#ifndef FAIRWAY_CLI_RESULT_GUIDELINE_H
#define FAIRWAY_CLI_RESULT_GUIDELINE_H

#include "case/guideline_case.h"

/* The results of the selected methods: res[q][m] is valid when have[q][m] (q 0 width, 1 depth). */
typedef struct guideline_outcome {
    fw_gl_result res[2][FW_GL_NMETHODS];
    int have[2][FW_GL_NMETHODS];
    char warn[64][FW_GL_TEXT_MAX + 64];
    size_t nwarn;
} guideline_outcome;

/* The methods selected by the parsed case g (read from `in`), with the tables tab, into o (zeroed by the
 * caller); warnings are kept in o and printed on stderr. 0 or an exit status (message printed). */
int result_guideline_compute(const char *in, const guideline_case *g, guideline_outcome *o,
                             const fw_gl_tables *tab);

/* The JSON of the command (width, depth, warnings); *bad is set when a number was not finite or an
 * allocation failed. The caller owns the result (cJSON_Delete). */
cJSON *result_guideline_json(const guideline_case *g, const guideline_outcome *o, int *bad);

/* The JSON that `fairway guideline CASE.json` writes, computed from the case file (warnings printed on
 * stderr); *out is the caller's (cJSON_Delete). 0 or an exit status (message printed). */
int result_guideline(const char *case_file, cJSON **out);

#endif
