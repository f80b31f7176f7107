/* fairway spectrum CASE.json — a parametric wave spectrum on a grid and its moments. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "case/case.h"

static const char spectrum_help[] =
    "usage: fairway spectrum CASE.json [-o FILE] [--summary]\n"
    "\n"
    "Evaluate the wave spectrum of the case's `sea` object on a frequency grid and\n"
    "print JSON with omega_rad_s, s_m2_s_per_rad, the moments m_minus1, m0, m1, m2,\n"
    "m4 (trapezoid rule on the grid) and hm0_m = 4 sqrt(m0), tz_s = 2 pi sqrt(m0/m2),\n"
    "t01_s, te_s and tp_s (the spectral peak period).\n"
    "\n"
    "  sea          {\"spectrum\": \"pm-modified\"|\"bretschneider\"|\"jonswap\",\n"
    "                \"hs_m\": Hs, \"tz_s\": Tz or \"tp_s\": Tp, \"gamma\": JONSWAP only}\n"
    "  omega_rad_s  optional grid {\"min\": rad/s, \"max\": rad/s, \"n\": points}, uniform,\n"
    "               both ends included; default 400 points from 0.1 wp to 20 wp\n"
    "\n"
    "options:\n"
    "  -o FILE      write the JSON to FILE (atomically) instead of stdout\n"
    "  --summary    print a short text summary instead of JSON\n"
    "  -h, --help   this help\n"
    "\n"
    "Eq. 5.38 (pm-modified): S = 124 Hs^2 / (Tz^4 w^5) exp(-497 / (w Tz)^4).\n"
    "A warning is printed when the grid misses more than 1% of m0 or m2.\n";

int cmd_spectrum(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int summary = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            fputs(spectrum_help, stdout);
            return EXIT_OK;
        } else if (strcmp(argv[i], "-o") == 0) {
            if (++i >= argc) { cli_error("-o: missing file name"); return EXIT_USAGE; }
            out = argv[i];
        } else if (strcmp(argv[i], "--summary") == 0) {
            summary = 1;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            cli_error("spectrum: unknown option '%s' (see fairway spectrum --help)", argv[i]);
            return EXIT_USAGE;
        } else if (!in) {
            in = argv[i];
        } else {
            cli_error("spectrum: more than one case file given ('%s')", argv[i]);
            return EXIT_USAGE;
        }
    }
    if (!in) { cli_error("spectrum: missing CASE.json (see fairway spectrum --help)"); return EXIT_USAGE; }
    if (cli_check_output("-o", out, (const char *const[]){in, NULL})) return EXIT_USAGE;

    fw_spectrum spec;
    case_grid grid;
    double *s;
    fw_moments m;
    int rc = case_load_spectrum(in, &spec, &grid, &s, &m);
    if (rc) return rc;
    double tp = 2.0 * FW_PI / spec.wp_rad_s;
    double m0x = fw_spectrum_moment_exact(&spec, 0), m2x = fw_spectrum_moment_exact(&spec, 2);
    double miss0 = 1.0 - m.m0 / m0x, miss2 = 1.0 - m.m2 / m2x;
    char w0[160] = "", w2[160] = "";
    if (fabs(miss0) > 0.01)
        snprintf(w0, sizeof w0, "m0 on the frequency grid is %.2f%% of the spectrum's exact m0; refine or widen omega_rad_s", 100.0 * m.m0 / m0x);
    if (fabs(miss2) > 0.01)
        snprintf(w2, sizeof w2, "m2 on the frequency grid is %.2f%% of the spectrum's exact m2 (Tz is affected); refine or widen omega_rad_s", 100.0 * m.m2 / m2x);
    if (w0[0]) cli_warn("%s: %s", in, w0);
    if (w2[0]) cli_warn("%s: %s", in, w2);

    if (summary) {
        char text[1024];
        snprintf(text, sizeof text,
                 "spectrum  %s\n"
                 "grid      %zu points, %.4g..%.4g rad/s\n"
                 "m0        %.6g m^2      (exact over 0..inf: %.6g)\n"
                 "m2        %.6g m^2/s^2\n"
                 "Hm0       %.4f m\n"
                 "Tz        %.4f s\n"
                 "T01       %.4f s\n"
                 "Te        %.4f s\n"
                 "Tp        %.4f s\n",
                 case_spectrum_name(spec.kind), grid.n, grid.min, grid.max, m.m0, m0x, m.m2,
                 m.hm0_m, m.tz_s, m.t01_s, m.te_s, tp);
        rc = cli_write_output(out, text);
        free(s); case_grid_free(&grid);
        return rc;
    }

    cJSON *o = cJSON_CreateObject();
    int bad = !o;
    if (o) {
        cJSON_AddStringToObject(o, "spectrum", case_spectrum_name(spec.kind));
        bad |= cli_add_number(o, "hs_m", spec.hs_m);
        if (spec.kind == FW_SPECTRUM_JONSWAP) {
            bad |= cli_add_number(o, "gamma", spec.gamma);
            bad |= cli_add_number(o, "jonswap_normalisation", spec.norm);
        }
        bad |= !cli_add_array(o, "omega_rad_s", grid.omega, grid.n);
        bad |= !cli_add_array(o, "s_m2_s_per_rad", s, grid.n);
        bad |= cli_add_number(o, "m_minus1", m.m_1);
        bad |= cli_add_number(o, "m0", m.m0);
        bad |= cli_add_number(o, "m1", m.m1);
        bad |= cli_add_number(o, "m2", m.m2);
        bad |= cli_add_number(o, "m4", m.m4);
        bad |= cli_add_number(o, "hm0_m", m.hm0_m);
        bad |= cli_add_number(o, "tz_s", m.tz_s);
        bad |= cli_add_number(o, "t01_s", m.t01_s);
        bad |= cli_add_number(o, "te_s", m.te_s);
        bad |= cli_add_number(o, "tp_s", tp);
        bad |= cli_add_number(o, "m0_exact", m0x);
        cJSON *w = cJSON_AddArrayToObject(o, "warnings");
        if (w && w0[0]) cJSON_AddItemToArray(w, cJSON_CreateString(w0));
        if (w && w2[0]) cJSON_AddItemToArray(w, cJSON_CreateString(w2));
    }
    rc = bad ? EXIT_COMPUTE : cli_write_json(out, o);
    cJSON_Delete(o);
    free(s);
    case_grid_free(&grid);
    return rc;
}
