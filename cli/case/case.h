/* Case-file objects shared by commands (see docs/formats.md). */
#ifndef FAIRWAY_CLI_CASE_H
#define FAIRWAY_CLI_CASE_H

#include "util.h"

typedef struct case_grid {
    double min, max;
    size_t n;
    int given;      /* 1 if the case gave omega_rad_s, 0 for the default */
    double *omega;  /* n values, malloc'ed */
} case_grid;

/* Parse and validate root.sea into a spectrum; 0 or an exit status (message printed). */
int case_parse_sea(const char *file, const cJSON *root, fw_spectrum *spec, fw_sea_params *params);
/* Parse the optional root.omega_rad_s grid (default from the spectrum's peak). */
int case_parse_grid(const char *file, const cJSON *root, const fw_spectrum *spec, case_grid *g);
void case_grid_free(case_grid *g);
/* Load file's sea and grid, evaluate the spectrum on the grid into *s (malloc'ed) and its
 * moments into *m; 0, or an exit status with the message printed (nothing to free). */
int case_load_spectrum(const char *file, fw_spectrum *spec, case_grid *grid, double **s, fw_moments *m);
const char *case_spectrum_name(fw_spectrum_kind k);

#endif
