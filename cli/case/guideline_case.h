/* The reader of a guideline case file (`fairway guideline CASE.json`, docs/guidelines.md): ship, channel,
 * environment, the width and depth objects with the methods' own inputs, and the table overrides. */
#ifndef FAIRWAY_CLI_GUIDELINE_CASE_H
#define FAIRWAY_CLI_GUIDELINE_CASE_H

#include "fairway/guidelines.h"
#include "util.h"

/* A parsed guideline case: the core case and which quantities and methods to compute. */
typedef struct guideline_case {
    fw_gl_case c;
    int want[2];           /* [0] width, [1] depth */
    int sel[2][FW_GL_NMETHODS];
    int explicit_sel[2];   /* the case named the methods of width [0] / depth [1] */
} guideline_case;

/* Parse the case `root` read from `file` into g and, when t is not NULL, its table overrides into t.
 * 0, or EXIT_USAGE with the bad field named. */
int guideline_case_parse(const char *file, const cJSON *root, guideline_case *g, fw_gl_tables *t);

#endif
