/* Parsing of the case-file objects shared by several commands: sea, frequency grid. */
#include "case/case.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int case_parse_sea(const char *file, const cJSON *root, fw_spectrum *spec, fw_sea_params *params)
{
    const cJSON *sea = NULL;
    int rc = cli_get_object(file, root, "", "sea", 1, &sea);
    if (rc) return rc;
    static const char *const keys[] = {"spectrum", "hs_m", "tz_s", "tp_s", "gamma", "heading_deg", "direction_deg", NULL};
    if ((rc = cli_check_keys(file, sea, "sea", keys))) return rc;
    const char *name = NULL;
    if ((rc = cli_get_string(file, sea, "sea", "spectrum", 1, &name))) return rc;
    fw_sea_params p;
    memset(&p, 0, sizeof p);
    if (strcmp(name, "pm-modified") == 0) p.kind = FW_SPECTRUM_PM_MODIFIED;
    else if (strcmp(name, "bretschneider") == 0) p.kind = FW_SPECTRUM_BRETSCHNEIDER;
    else if (strcmp(name, "jonswap") == 0) p.kind = FW_SPECTRUM_JONSWAP;
    else {
        cli_error("%s: sea.spectrum: unknown spectrum '%s' (expected pm-modified, bretschneider or jonswap)", file, name);
        return EXIT_USAGE;
    }
    int has_tz = 0, has_tp = 0, has_gamma = 0;
    if ((rc = cli_get_number(file, sea, "sea", "hs_m", 1, &p.hs_m, NULL))) return rc;
    if ((rc = cli_get_number(file, sea, "sea", "tz_s", 0, &p.tz_s, &has_tz))) return rc;
    if ((rc = cli_get_number(file, sea, "sea", "tp_s", 0, &p.tp_s, &has_tp))) return rc;
    if ((rc = cli_get_number(file, sea, "sea", "gamma", 0, &p.gamma, &has_gamma))) return rc;
    if (has_gamma && p.kind != FW_SPECTRUM_JONSWAP) {
        cli_error("%s: sea.gamma: only the jonswap spectrum takes gamma", file);
        return EXIT_USAGE;
    }
    /* A period given as 0 must not read as "absent" in the core. */
    if (has_tz && !(p.tz_s > 0.0)) {
        cli_error("%s: sea.tz_s: must be a positive number of seconds, got %g", file, p.tz_s);
        return EXIT_USAGE;
    }
    if (has_tp && !(p.tp_s > 0.0)) {
        cli_error("%s: sea.tp_s: must be a positive number of seconds, got %g", file, p.tp_s);
        return EXIT_USAGE;
    }
    if (has_gamma && p.gamma == 0.0) { /* 0 means "default" inside the core */
        cli_error("%s: sea.gamma: must be in 1..20, got 0", file);
        return EXIT_USAGE;
    }
    fw_error err = {0};
    if (fw_spectrum_init(spec, &p, &err) != FW_OK) return cli_core_error(file, "sea", &err);
    if (params) *params = p;
    return 0;
}

int case_parse_grid(const char *file, const cJSON *root, const fw_spectrum *spec, case_grid *g)
{
    const cJSON *grid = NULL;
    int rc = cli_get_object(file, root, "", "omega_rad_s", 0, &grid);
    if (rc) return rc;
    /* Default: 400 points from 0.1 wp to 20 wp (at most 0.3% of m2 and 0.01%
     * of m0 beyond it for the PM-type tails). */
    g->min = 0.1 * spec->wp_rad_s;
    g->max = 20.0 * spec->wp_rad_s;
    g->n = 400;
    g->given = 0;
    if (grid) {
        static const char *const keys[] = {"min", "max", "n", NULL};
        if ((rc = cli_check_keys(file, grid, "omega_rad_s", keys))) return rc;
        if ((rc = cli_get_number(file, grid, "omega_rad_s", "min", 1, &g->min, NULL))) return rc;
        if ((rc = cli_get_number(file, grid, "omega_rad_s", "max", 1, &g->max, NULL))) return rc;
        if ((rc = cli_get_count(file, grid, "omega_rad_s", "n", 1, 2, 1000000, &g->n, NULL))) return rc;
        if (g->min < 0.0) {
            cli_error("%s: omega_rad_s.min: must be >= 0 rad/s, got %g", file, g->min);
            return EXIT_USAGE;
        }
        if (!(g->max > g->min)) {
            cli_error("%s: omega_rad_s.max: must be greater than omega_rad_s.min (%g), got %g", file, g->min, g->max);
            return EXIT_USAGE;
        }
        if (g->max > 100.0) {
            cli_error("%s: omega_rad_s.max: %g rad/s is above the supported 100 rad/s", file, g->max);
            return EXIT_USAGE;
        }
        g->given = 1;
    }
    g->omega = malloc(g->n * sizeof *g->omega);
    if (!g->omega) { cli_error("out of memory"); return EXIT_COMPUTE; }
    fw_error err = {0};
    if (fw_grid_uniform(g->min, g->max, g->n, g->omega, &err) != FW_OK) {
        free(g->omega);
        g->omega = NULL;
        return cli_core_error(file, "omega_rad_s", &err);
    }
    return 0;
}

void case_grid_free(case_grid *g)
{
    if (g) {
        free(g->omega);
        g->omega = NULL;
    }
}

const char *case_spectrum_name(fw_spectrum_kind k)
{
    switch (k) {
    case FW_SPECTRUM_PM_MODIFIED: return "pm-modified";
    case FW_SPECTRUM_BRETSCHNEIDER: return "bretschneider";
    case FW_SPECTRUM_JONSWAP: return "jonswap";
    default: return "unknown";
    }
}

int case_load_spectrum(const char *file, fw_spectrum *spec, case_grid *grid, double **s, fw_moments *m)
{
    cJSON *root = cli_load_json(file);
    if (!root) return EXIT_USAGE;
    memset(grid, 0, sizeof *grid);
    *s = NULL;
    int rc = case_parse_sea(file, root, spec, NULL);
    if (!rc) rc = case_parse_grid(file, root, spec, grid);
    cJSON_Delete(root);
    if (rc) return rc;
    *s = malloc(grid->n * sizeof **s);
    if (!*s) { case_grid_free(grid); cli_error("out of memory"); return EXIT_COMPUTE; }
    fw_spectrum_eval_n(spec, grid->omega, *s, grid->n);
    fw_error err = {0};
    if (fw_moments_sampled(grid->omega, *s, grid->n, 0, m, &err) != FW_OK) {
        rc = cli_core_error(file, "", &err);
        free(*s);
        *s = NULL;
        case_grid_free(grid);
        return rc;
    }
    return 0;
}
