/* fairway policy CASE.json — the entrance policy over Hs x Tz (thesis Ch. 5.4.1, Table 5.2): the options,
 * result/policy.h computes, the JSON or the text tables are written here. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "result/policy.h"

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

static void fmt_cell(char *buf, size_t n, double v, const char *f)
{
    if (isfinite(v)) snprintf(buf, n, f, v);
    else snprintf(buf, n, "-");
}

/* The text tables like Table 5.2 (--format table), malloc'ed; NULL with "out of memory" printed. */
static char *policy_table(const result_policy_run *r)
{
    const transit_case *c = &r->c;
    const fw_policy_grid *g = &r->g;
    size_t nh = r->nh, nt = r->nt, nd = r->nd, nhead = nd ? nd : 1;
    size_t cap = 256 + r->ncell * 64 + nhead * 4 * (nh + 4) * (16 + nt * 10);
    char *text = malloc(cap), *p = text;
    if (!text) { cli_error("out of memory"); return NULL; }
    p += sprintf(p, "Entrance policy: %s, draft %.2f m, %.1f kn, water level %.2f m, alpha = %g\n",
                 c->rao_name, c->tc.ship.draft_m, c->tc.speed_m_s / FW_KNOT_M_S, c->tc.water_level_m, c->alpha);
    static const char *const titles[4] = {"required depth/draft ratio (PIANC lumped ratio in the last column)",
                                          "largest admissible draft [m] (>= : allowed over the whole search range)", "beta / Hs (USACE: 1.2)",
                                          "allowed at the case's draft and level (Y/N)"};
    for (size_t ih = 0; ih < nhead; ih++)
        for (int q = 0; q < 4; q++) {
            double head = nd ? r->hd[ih] * 180.0 / FW_PI : c->heading_deg;
            p += sprintf(p, "\n%s, heading %.0f deg\n  Hs [m] \\ Tz [s]", titles[q], head);
            for (size_t j = 0; j < nt; j++) p += sprintf(p, " %8.1f", r->tz[j]);
            if (q == 0) p += sprintf(p, "    PIANC");
            p += sprintf(p, "\n");
            for (size_t i = 0; i < nh; i++) {
                p += sprintf(p, "  %14.2f", r->hs[i]);
                for (size_t j = 0; j < nt; j++) {
                    const fw_policy_cell *k = &r->cells[fw_policy_cell_index(g, i, j, ih)];
                    char b[32];
                    if (q == 0) fmt_cell(b, sizeof b, k->required_depth_ratio, "%.3f");
                    else if (q == 1) fmt_cell(b, sizeof b, k->max_draft_m, (k->flags & FW_POLICY_DRAFT_ALL_ALLOWED) ? ">=%.2f" : "%.2f");
                    else if (q == 2) fmt_cell(b, sizeof b, k->beta_over_hs, "%.3f");
                    else snprintf(b, sizeof b, "%s", k->allowed ? "Y" : "N");
                    p += sprintf(p, " %8s", b);
                }
                if (q == 0) p += sprintf(p, " %8.2f", r->cells[fw_policy_cell_index(g, i, 0, ih)].pianc_depth_ratio);
                p += sprintf(p, "\n");
            }
        }
    return text;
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
    if (cli_check_output("-o", out, (const char *const[]){in, NULL})) return EXIT_USAGE;
    result_policy_run r;
    int rc = result_policy_compute(in, &r);
    if (rc) return rc;
    if (table) {
        char *text = policy_table(&r);
        rc = text ? cli_write_output(out, text) : EXIT_COMPUTE;
        free(text);
    } else {
        cJSON *o = result_policy_json(&r);
        rc = o ? cli_write_json(out, o) : EXIT_COMPUTE;
        cJSON_Delete(o);
    }
    result_policy_free(&r);
    return rc;
}
