/* The guideline and criterion commands (thesis Ch. 2.2, Eq. 2.6; docs/guidelines.md). */
#ifndef FAIRWAY_CLI_GUIDELINE_CMDS_H
#define FAIRWAY_CLI_GUIDELINE_CMDS_H

#include <stddef.h>

#include "cli.h"

/* fairway guideline CASE.json [--format json|table] [--tables] [-o FILE] */
int cmd_guideline(int argc, char **argv);
/* The JSON that `fairway guideline CASE.json` writes, computed from the case file `in` (warnings printed on
 * stderr); *out is the caller's (cJSON_Delete). 0 or an exit status (message printed). */
int guideline_result_json(const char *in, cJSON **out);
/* fairway criterion --probability P | --per-transit p | --intensity L --years N
 *                   --transits-per-year n [--events K] [--exactly] [--format json|table] [-o FILE] */
int cmd_criterion(int argc, char **argv);

/* A growable text buffer for the aligned-text outputs of these commands. */
typedef struct gl_text {
    char *s;
    size_t n, cap;
    int oom;
} gl_text;

void gl_text_printf(gl_text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void gl_text_free(gl_text *t);

#endif
