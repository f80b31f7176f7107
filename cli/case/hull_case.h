/* The hull of a case (docs/strip_hull.md, docs/formats.md "Hull"): section offsets from a CSV
 * file, or a hull generated from main particulars. */
#ifndef FAIRWAY_CLI_HULL_CASE_H
#define FAIRWAY_CLI_HULL_CASE_H

#include "util.h"
#include "fairway/hull.h"

/* Build the hull described by the JSON value hull_obj, found at the dotted path `where` of
 * case_file (NULL = "hull"):
 *   "particulars"                                   the ship block's lpp_m, beam_m, draft_m,
 *                                                   block_coefficient (and midship_/waterplane_
 *                                                   coefficient when given)
 *   {"offsets_csv": "FILE.csv", "lpp_m": L}         offsets; FILE relative to the case file's
 *                                                   directory; lpp_m defaults to ship.lpp_m
 *   {"from_particulars": {"lpp_m", "beam_m", "draft_m", "cb", "cm", "cwp", "lcb_m",
 *                         "n_stations"}}            missing lpp_m/beam_m/draft_m/cb are the ship's
 * ship may be NULL (then nothing is taken from it); when given, its draft must lie within the
 * offsets. On success *out is the new hull (caller frees) and 0 is returned; otherwise a one-line
 * error naming the field is printed and EXIT_USAGE (bad input) or EXIT_COMPUTE is returned. */
int hull_case_load(const char *case_file, const char *where, const cJSON *hull_obj, const fw_ship *ship,
                   fw_hull **out);


#endif
