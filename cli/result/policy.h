/* The computation of fairway policy as a function: the entrance policy of a transit case over a grid of
 * Hs x Tz and headings (thesis Ch. 5.4.1, 5.5.3, Table 5.2; docs/policy.md). */
#ifndef FAIRWAY_CLI_RESULT_POLICY_H
#define FAIRWAY_CLI_RESULT_POLICY_H

#include <stddef.h>

#include <cJSON.h>

#include "case/transit_case.h"

/* A computed policy: the case, its grid and one cell per (Hs, Tz, heading) (fw_policy_cell_index). */
typedef struct result_policy_run {
    transit_case c;
    fw_policy_grid g;
    double *hs, *tz, *hd;  /* the grid's Hs [m], Tz [s], headings [rad] (nd 0: the case's heading) */
    size_t nh, nt, nd;
    fw_policy_cell *cells; /* ncell */
    size_t ncell;
} result_policy_run;

/* Load the case (and its policy object) and compute every cell; 0, or an exit status with the message
 * printed (nothing to free). Free a computed run with result_policy_free. */
int result_policy_compute(const char *case_file, result_policy_run *r);
/* The JSON of `fairway policy CASE.json` for a computed run; NULL with "out of memory" printed. */
cJSON *result_policy_json(const result_policy_run *r);
void result_policy_free(result_policy_run *r);

/* The JSON of `fairway policy CASE.json`: 0 and *out (owned by the caller), or an exit status with the
 * message printed (then *out is NULL). */
int result_policy(const char *case_file, cJSON **out);

#endif
