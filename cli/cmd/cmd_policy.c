/* fairway policy CASE.json — the entrance policy over Hs x Tz (thesis Ch. 5.4.1, Table 5.2). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "case/transit_case.h"

#define PI 3.14159265358979323846

static const char policy_help[] =
    "usage: fairway policy CASE.json [--format json|table] [-o FILE]\n"
    "\n"
    "Entrance policy of the case's ship in its channel (thesis Ch. 5.4.1, 5.5.3,\n"
    "Table 5.2, Fig. 5.14-5.16): for every sea state of a grid of Hs x Tz (modified\n"
    "Pierson-Moskowitz, Eq. 5.38) and wave heading, whether the transit is allowed at\n"
    "the case's draft and water level (kc >= beta in every sub-passage for the\n"
    "criterion alpha), the minimum safe clearance beta and beta/Hs, the required\n"
    "water-depth/draft ratio, the largest admissible draft, and beside them the PIANC\n"
    "lumped depth/draft ratio and the USACE 1.2 Hs wave allowance. docs/policy.md\n"
    "defines every quantity.\n"
    "\n"
    "The case is that of fairway ukc (its sea gives the spectrum kind only) plus an\n"
    "optional object:\n"
    "  \"policy\": {\"hs_m\": [0.5, 1, ...], \"tz_s\": [5, 6, ...], \"heading_deg\": [180],\n"
    "             \"draft_min_m\": D1, \"draft_max_m\": D2, \"channel_type\": \"outer\"|\"inner\"}\n"
    "defaults: Hs 0.5-3.0 m by 0.5, Tz 5-15 s by 1, the case's heading, drafts from\n"
    "0.6 T to T, outer channel.\n"
    "\n"
    "options:\n"
    "  --format F   json (default) or table (aligned text grids like Table 5.2)\n"
    "  -o FILE      write to FILE (atomically) instead of stdout\n"
    "  -h, --help   this help\n";

static int number_list(const char *file, const cJSON *o, const char *key, double lo, double hi, double **out,
                       size_t *n)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!a) return 0;
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) < 1 || cJSON_GetArraySize(a) > 200) {
        cli_error("%s: policy.%s: expected an array of 1..200 numbers", file, key);
        return EXIT_USAGE;
    }
    size_t m = (size_t)cJSON_GetArraySize(a), i = 0;
    double *v = malloc(m * sizeof *v);
    if (!v) { cli_error("out of memory"); return EXIT_COMPUTE; }
    for (const cJSON *e = a->child; e; e = e->next, i++) {
        if (!cJSON_IsNumber(e) || !(e->valuedouble >= lo && e->valuedouble <= hi)) {
            cli_error("%s: policy.%s[%zu]: expected a number in %g..%g", file, key, i, lo, hi);
            free(v);
            return EXIT_USAGE;
        }
        v[i] = e->valuedouble;
        if (i && !(v[i] > v[i - 1])) {
            cli_error("%s: policy.%s[%zu]: values must be increasing", file, key, i);
            free(v);
            return EXIT_USAGE;
        }
    }
    free(*out);
    *out = v;
    *n = m;
    return 0;
}

static void add_or_null(cJSON *o, const char *key, double v)
{
    if (isfinite(v)) cJSON_AddNumberToObject(o, key, v);
    else cJSON_AddNullToObject(o, key);
}

static void fmt_cell(char *buf, size_t n, double v, const char *f)
{
    if (isfinite(v)) snprintf(buf, n, f, v);
    else snprintf(buf, n, "-");
}

int cmd_policy(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int table = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) { fputs(policy_help, stdout); return EXIT_OK; }
        else if (!strcmp(a, "-o")) { if (!v) { cli_error("-o: missing file name"); return EXIT_USAGE; } out = v; i++; }
        else if (!strcmp(a, "--format")) {
            if (!v || (strcmp(v, "json") && strcmp(v, "table"))) { cli_error("--format: expected json or table"); return EXIT_USAGE; }
            table = !strcmp(v, "table");
            i++;
        } else if (a[0] == '-' && a[1]) { cli_error("policy: unknown option '%s' (see fairway policy --help)", a); return EXIT_USAGE; }
        else if (!in) in = a;
        else { cli_error("policy: more than one case file given ('%s')", a); return EXIT_USAGE; }
    }
    if (!in) { cli_error("policy: missing CASE.json (see fairway policy --help)"); return EXIT_USAGE; }
    transit_case c;
    int rc = transit_case_load_ex(in, &c, TC_LOAD_NO_STRIP_TABLE);
    if (rc) return rc;
    if (c.sea_params.kind != FW_SPECTRUM_PM_MODIFIED)
        transit_case_warn(&c, "the policy grid uses the modified Pierson-Moskowitz spectrum (Eq. 5.38) whatever sea.spectrum says");
    size_t nh = 6, nt = 11, nd = 0;
    double *hs = malloc(nh * sizeof *hs), *tz = malloc(nt * sizeof *tz), *hd = NULL;
    fw_policy_cell *cells = NULL;
    cJSON *root = NULL;
    if (!hs || !tz) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
    for (size_t i = 0; i < nh; i++) hs[i] = 0.5 * (double)(i + 1);
    for (size_t i = 0; i < nt; i++) tz[i] = 5.0 + (double)i;
    fw_policy_grid g;
    memset(&g, 0, sizeof g);
    g.draft_min_m = 0.6 * c.tc.ship.draft_m;
    g.draft_max_m = c.tc.ship.draft_m;
    root = cli_load_json(in);
    if (!root) { rc = EXIT_USAGE; goto done; }
    const cJSON *po = NULL;
    if ((rc = cli_get_object(in, root, "", "policy", 0, &po))) goto done;
    if (po) {
        static const char *const keys[] = {"hs_m", "tz_s", "heading_deg", "draft_min_m", "draft_max_m", "channel_type", NULL};
        if ((rc = cli_check_keys(in, po, "policy", keys))) goto done;
        if ((rc = number_list(in, po, "hs_m", 0.01, 30.0, &hs, &nh))) goto done;
        if ((rc = number_list(in, po, "tz_s", 0.5, 40.0, &tz, &nt))) goto done;
        if ((rc = number_list(in, po, "heading_deg", 0.0, 180.0, &hd, &nd))) goto done;
        if ((rc = cli_get_number(in, po, "policy", "draft_min_m", 0, &g.draft_min_m, NULL))) goto done;
        if ((rc = cli_get_number(in, po, "policy", "draft_max_m", 0, &g.draft_max_m, NULL))) goto done;
        const char *ct = NULL;
        if ((rc = cli_get_string(in, po, "policy", "channel_type", 0, &ct))) goto done;
        if (ct && strcmp(ct, "outer") && strcmp(ct, "inner")) {
            cli_error("%s: policy.channel_type: expected outer or inner, got '%s'", in, ct);
            rc = EXIT_USAGE;
            goto done;
        }
        g.channel_type = (ct && !strcmp(ct, "inner")) ? FW_GL_INNER : FW_GL_OUTER;
        if (!(g.draft_min_m > 0.0 && g.draft_max_m > g.draft_min_m)) {
            cli_error("%s: policy.draft_max_m: need 0 < draft_min_m < draft_max_m (got %g, %g)", in, g.draft_min_m, g.draft_max_m);
            rc = EXIT_USAGE;
            goto done;
        }
    }
    for (size_t i = 0; i < nd; i++) hd[i] *= PI / 180.0;
    g.hs_m = hs;
    g.n_hs = nh;
    g.tz_s = tz;
    g.n_tz = nt;
    g.heading_rad = hd;
    g.n_heading = nd;
    size_t ncell = fw_policy_cell_count(&g);
    cells = calloc(ncell, sizeof *cells);
    if (!cells) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
    fw_error err = {0};
    int frc = transit_case_policy(&c, &c.tc, &g, c.alpha, cells, &err);
    if (frc != FW_OK) {
        if (!strcmp(err.field, "hs_m") || !strcmp(err.field, "tz_s") || !strcmp(err.field, "draft_min_m") ||
            !strcmp(err.field, "draft_max_m"))
            rc = cli_core_error(in, "policy", &err);
        else
            rc = transit_case_core_error(&c, &err);
        goto done;
    }
    if (c.rao_kind == TC_RAO_CLOSED) {
        double ht = INFINITY;
        for (size_t i = 0; i < c.nseg; i++) ht = fmin(ht, (c.segs[i].depth_below_datum_m + c.tc.water_level_m) / c.tc.ship.draft_m);
        if (ht < 3.0)
            transit_case_warn(&c, "the closed-form transfer functions are not valid in shallow water (h/T = %.2f < 3): see docs/motion_validation.md; use a table source", ht);
    }
    size_t nhead = nd ? nd : 1;
    if (table) {
        size_t cap = 256 + ncell * 64 + nhead * 4 * (nh + 4) * (16 + nt * 10);
        char *text = malloc(cap), *p = text;
        if (!text) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
        p += sprintf(p, "Entrance policy: %s, draft %.2f m, %.1f kn, water level %.2f m, alpha = %g\n",
                     c.rao_name, c.tc.ship.draft_m, c.tc.speed_m_s / FW_KNOT_M_S, c.tc.water_level_m, c.alpha);
        static const char *const titles[4] = {"required depth/draft ratio (PIANC lumped ratio in the last column)",
                                              "largest admissible draft [m] (>= : allowed over the whole search range)", "beta / Hs (USACE: 1.2)",
                                              "allowed at the case's draft and level (Y/N)"};
        for (size_t ih = 0; ih < nhead; ih++)
            for (int q = 0; q < 4; q++) {
                double head = nd ? hd[ih] * 180.0 / PI : c.heading_deg;
                p += sprintf(p, "\n%s, heading %.0f deg\n  Hs [m] \\ Tz [s]", titles[q], head);
                for (size_t j = 0; j < nt; j++) p += sprintf(p, " %8.1f", tz[j]);
                if (q == 0) p += sprintf(p, "    PIANC");
                p += sprintf(p, "\n");
                for (size_t i = 0; i < nh; i++) {
                    p += sprintf(p, "  %14.2f", hs[i]);
                    for (size_t j = 0; j < nt; j++) {
                        const fw_policy_cell *k = &cells[fw_policy_cell_index(&g, i, j, ih)];
                        char b[32];
                        if (q == 0) fmt_cell(b, sizeof b, k->required_depth_ratio, "%.3f");
                        else if (q == 1) fmt_cell(b, sizeof b, k->max_draft_m, (k->flags & FW_POLICY_DRAFT_ALL_ALLOWED) ? ">=%.2f" : "%.2f");
                        else if (q == 2) fmt_cell(b, sizeof b, k->beta_over_hs, "%.3f");
                        else snprintf(b, sizeof b, "%s", k->allowed ? "Y" : "N");
                        p += sprintf(p, " %8s", b);
                    }
                    if (q == 0) p += sprintf(p, " %8.2f", cells[fw_policy_cell_index(&g, i, 0, ih)].pianc_depth_ratio);
                    p += sprintf(p, "\n");
                }
            }
        rc = cli_write_output(out, text);
        free(text);
    } else {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "rao_source", c.rao_name);
        cJSON_AddNumberToObject(o, "draft_m", c.tc.ship.draft_m);
        cJSON_AddNumberToObject(o, "speed_kn", c.tc.speed_m_s / FW_KNOT_M_S);
        cJSON_AddNumberToObject(o, "water_level_m", c.tc.water_level_m);
        cJSON_AddNumberToObject(o, "alpha", c.alpha);
        cJSON_AddNumberToObject(o, "draft_min_m", g.draft_min_m);
        cJSON_AddNumberToObject(o, "draft_max_m", g.draft_max_m);
        cli_add_array(o, "hs_m", hs, nh);
        cli_add_array(o, "tz_s", tz, nt);
        cJSON *arr = cJSON_AddArrayToObject(o, "cells");
        for (size_t k = 0; k < ncell; k++) {
            const fw_policy_cell *e = &cells[k];
            cJSON *x = cJSON_CreateObject();
            cJSON_AddNumberToObject(x, "hs_m", e->hs_m);
            cJSON_AddNumberToObject(x, "tz_s", e->tz_s);
            cJSON_AddNumberToObject(x, "heading_deg", e->heading_rad * 180.0 / PI);
            cJSON_AddBoolToObject(x, "allowed", e->allowed);
            add_or_null(x, "p_touch", e->p_touch);
            cJSON_AddNumberToObject(x, "critical_segment", (double)e->critical_segment);
            add_or_null(x, "ukc_available_m", e->clearance_m);
            add_or_null(x, "ukc_required_m", e->beta_m);
            add_or_null(x, "beta_over_hs", e->beta_over_hs);
            add_or_null(x, "significant_motion_m", e->significant_motion_m);
            add_or_null(x, "required_depth_ratio", e->required_depth_ratio);
            add_or_null(x, "required_water_level_m", e->required_water_level_m);
            add_or_null(x, "max_draft_m", e->max_draft_m);
            add_or_null(x, "pianc_depth_ratio", e->pianc_depth_ratio);
            cJSON_AddBoolToObject(x, "pianc_allowed", e->pianc_allowed);
            add_or_null(x, "usace_allowance_m", e->usace_allowance_m);
            add_or_null(x, "usace_depth_ratio", e->usace_depth_ratio);
            cJSON_AddBoolToObject(x, "usace_allowed", e->usace_allowed);
            cJSON_AddNumberToObject(x, "flags", (double)e->flags);
            cJSON_AddItemToArray(arr, x);
        }
        transit_case_warnings_json(&c, cJSON_AddArrayToObject(o, "warnings"));
        rc = cli_write_json(out, o);
        cJSON_Delete(o);
    }
done:
    cJSON_Delete(root);
    free(cells);
    free(hs);
    free(tz);
    free(hd);
    transit_case_free(&c);
    return rc;
}
