/* Tide and wave-climate JSON files of the lifetime simulation (docs/environment.md, docs/simulation.md). */
#ifndef FAIRWAY_CLI_ENV_JSON_H
#define FAIRWAY_CLI_ENV_JSON_H

#include "util.h"

/* `node` is a file name (relative to the case file `file`) or an inline object. 0 or an exit status
 * (message printed, naming the file and the field). */
int env_load_tide(const char *file, const cJSON *node, const char *where, fw_tide *out);
/* The waves file: *out is a new climate (fw_climate_free), *info its sums. Directions optional. */
int env_load_climate(const char *file, const cJSON *node, const char *where, fw_climate **out,
                     fw_climate_info *info);
/* Resolve `rel` against the directory of `casefile` (malloc'ed; NULL on no memory). */
char *env_path_join(const char *casefile, const char *rel);

#endif
