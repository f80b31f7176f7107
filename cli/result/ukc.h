/* The computation of fairway ukc as a function (thesis Eq. 5.1, 5.24-5.28, 5.29-5.37, 5.39, 6.4-6.6;
 * docs/formats.md): a transit case file in, the JSON the command writes out. */
#ifndef FAIRWAY_CLI_RESULT_UKC_H
#define FAIRWAY_CLI_RESULT_UKC_H

#include <stddef.h>

#include <cJSON.h>

#include "case/transit_case.h"

/* The JSON of `fairway ukc CASE.json`: 0 and *out (owned by the caller), or an exit status with the
 * message printed (then *out is NULL). The case's warnings are printed on stderr as they arise. */
int result_ukc(const char *case_file, cJSON **out);
/* The same with `--simulate nsim --seed seed` (nsim 0: no simulation). */
int result_ukc_ex(const char *case_file, size_t nsim, unsigned long long seed, cJSON **out);

/* The warnings where the closed-form transfer functions are known to fail (docs/motion_validation.md):
 * shallow water (h/T < 3) and motion from waves near the ship's length. Also used by fairway motion. */
void result_closed_form_warnings(transit_case *c, double h_over_t, double resonance_share);

#endif
