/* fairway rao CASE.json -o FILE — the case's transfer functions as a fairway table (docs/strip_theory.md). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli.h"
#include "chart/chart.h"
#include "case/transit_case.h"

#define LIST_MAX 64

int cmd_rao(int argc, char **argv);

static const char rao_help[] =
    "usage: fairway rao CASE.json -o FILE [--format csv|json] [--speeds-kn LIST]\n"
    "                   [--headings-deg LIST] [--depth-m LIST] [--chart FILE.png|svg]\n"
    "\n"
    "Computes the heave and pitch transfer functions of the case's ship (its rao\n"
    "source: strip theory for {\"source\": \"strip\"}, else the case's closed form or\n"
    "table evaluated on the grid) and writes them as a fairway CSV table\n"
    "(docs/rao_tables.md), which a case can use again as {\"source\": \"table\",\n"
    "\"file\": FILE}, or as JSON. Conventions: heading 180 = head seas; heave up;\n"
    "pitch bow down; phases relative to the wave at x_ref_m (the LCG for strip).\n"
    "\n"
    "Grid: the case's speed, its wave heading and the water depths of its channel\n"
    "segments at its water level; frequencies: rao.omega_rad_s of a strip case\n"
    "(default 0.1..2.5 rad/s, 48 values), else the case's grid.\n"
    "\n"
    "The strip source of a case: \"rao\": {\"source\": \"strip\", \"hull\":\n"
    "\"particulars\" (generated from the ship block's L, B, T, C_B [, C_M, C_WP]) or\n"
    "{\"offsets_csv\": \"offsets.csv\"} (docs/strip_hull.md), \"n_stations\" (resample; default:\n"
    "41 when the hull has fewer than 30), \"kyy_m\" (pitch radius of gyration,\n"
    "default 0.25 Lpp), \"lcg_m\" (from midships, + forward; default the LCB),\n"
    "\"vcg_m\" (above base; default the draft), \"n_panels\" (per half section;\n"
    "default 24), \"omega_rad_s\": {\"min\", \"max\", \"n\"}}. The mass is the\n"
    "displacement of the hull at the ship's draft.\n"
    "\n"
    "options:\n"
    "  -o FILE            output table (atomically; '-' = stdout)\n"
    "  --format csv|json  default csv\n"
    "  --speeds-kn LIST   comma-separated speeds [kn] (increasing), instead of the case's\n"
    "  --headings-deg LIST  headings 0..180 [deg] (increasing), instead of the case's\n"
    "  --depth-m LIST     water depths [m] (increasing; 'deep' for deep water, last)\n"
    "  --chart FILE       also chart |heave| [m/m] and |pitch| [deg/m] against omega\n"
    "                     for every speed and heading at the first depth (.png or .svg)\n"
    "  -h, --help         this help\n";

static int parse_list(const char *opt, const char *s, double lo, double hi, double scale, int allow_deep, double *v,
                      size_t *n)
{
    if (!s) { cli_error("%s: missing value", opt); return EXIT_USAGE; }
    *n = 0;
    const char *p = s;
    while (*p) {
        if (*n >= LIST_MAX) { cli_error("%s: more than %d values", opt, LIST_MAX); return EXIT_USAGE; }
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        char buf[64];
        if (len == 0 || len >= sizeof buf) { cli_error("%s: empty or too long value in '%s'", opt, s); return EXIT_USAGE; }
        memcpy(buf, p, len);
        buf[len] = '\0';
        double x;
        if (allow_deep && (!strcmp(buf, "deep") || !strcmp(buf, "inf"))) x = INFINITY;
        else {
            char *end;
            errno = 0;
            x = strtod(buf, &end);
            if (end == buf || *end || errno || !isfinite(x)) { cli_error("%s: expected a number, got '%s'", opt, buf); return EXIT_USAGE; }
            if (!(x >= lo && x <= hi)) { cli_error("%s: %g is outside %g..%g", opt, x, lo, hi); return EXIT_USAGE; }
        }
        if (*n > 0 && !(x * scale > v[*n - 1])) { cli_error("%s: values must be increasing ('%s')", opt, s); return EXIT_USAGE; }
        v[(*n)++] = x * scale;
        p = e ? e + 1 : p + len;
        if (e && !*p) { cli_error("%s: trailing comma in '%s'", opt, s); return EXIT_USAGE; }
    }
    if (*n == 0) { cli_error("%s: no values", opt); return EXIT_USAGE; }
    return 0;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Evaluate a non-strip source on the grid into a table. */
static int table_from_source(const transit_case *c, const double *sp, size_t ns, const double *hd, size_t nh,
                             const double *dp, size_t nd, fw_rao_table **out, fw_error *err)
{
    const double *om = c->grid.omega;
    size_t nw = c->grid.n;
    fw_rao_table *t = fw_rao_table_new(ns, nh, nw, nd, err);
    if (!t) return err->code;
    memcpy(t->speed_m_s, sp, ns * sizeof *sp);
    memcpy(t->heading_rad, hd, nh * sizeof *hd);
    memcpy(t->omega_rad_s, om, nw * sizeof *om);
    memcpy(t->depth_m, dp, nd * sizeof *dp);
    t->x_ref_m = c->src->x_ref_m;
    snprintf(t->source, sizeof t->source, "%s", c->src->name ? c->src->name : "table");
    t->lpp_m = c->tc.ship.lpp_m;
    t->beam_m = c->tc.ship.beam_m;
    t->draft_m = c->tc.ship.draft_m;
    for (size_t id = 0; id < nd; id++)
        for (size_t is = 0; is < ns; is++)
            for (size_t ih = 0; ih < nh; ih++) {
                fw_rao_query q = {sp[is], hd[ih], dp[id]};
                size_t i = fw_rao_table_index(t, id, is, ih, 0);
                int rc = c->src->eval(c->src->ctx, &q, om, nw, &t->heave[i], &t->pitch[i], NULL, err);
                if (rc) { fw_rao_table_free(t); return rc; }
            }
    *out = t;
    return FW_OK;
}

static cJSON *json_table(const transit_case *c, const fw_rao_table *t, const int *flags, const fw_strip_info *info)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "rao_source", c->rao_name);
    cJSON_AddNumberToObject(o, "x_ref_m", t->x_ref_m);
    cJSON_AddNumberToObject(o, "lpp_m", t->lpp_m);
    cJSON_AddNumberToObject(o, "draft_m", t->draft_m);
    if (info) {
        cJSON *s = cJSON_AddObjectToObject(o, "strip");
        cJSON_AddNumberToObject(s, "mass_kg", info->mass_kg);
        cJSON_AddNumberToObject(s, "lcg_m", info->lcg_m);
        cJSON_AddNumberToObject(s, "vcg_m", info->vcg_m);
        cJSON_AddNumberToObject(s, "kyy_m", info->kyy_m);
        cJSON_AddNumberToObject(s, "volume_m3", info->volume_m3);
        cJSON_AddNumberToObject(s, "n_stations", (double)info->n_station);
        cJSON_AddNumberToObject(s, "n_regularised", (double)info->n_regularised);
        cJSON_AddNumberToObject(s, "omega_reg_rad_s", info->omega_reg_rad_s);
    }
    cJSON *pts = cJSON_AddArrayToObject(o, "points");
    size_t nw = t->n_omega;
    double *ha = malloc(4 * nw * sizeof *ha);
    if (!ha) { cJSON_Delete(o); return NULL; }
    double *hp = ha + nw, *pa = ha + 2 * nw, *pp = ha + 3 * nw;
    for (size_t id = 0; id < t->n_depth; id++)
        for (size_t is = 0; is < t->n_speed; is++)
            for (size_t ih = 0; ih < t->n_heading; ih++) {
                cJSON *p = cJSON_CreateObject();
                if (isinf(t->depth_m[id])) cJSON_AddStringToObject(p, "depth_m", "deep");
                else cJSON_AddNumberToObject(p, "depth_m", t->depth_m[id]);
                cJSON_AddNumberToObject(p, "speed_kn", t->speed_m_s[is] / FW_KNOT_M_S);
                cJSON_AddNumberToObject(p, "heading_deg", t->heading_rad[ih] * 180.0 / FW_PI);
                size_t i0 = fw_rao_table_index(t, id, is, ih, 0);
                cJSON *rg = flags ? cJSON_CreateArray() : NULL;
                for (size_t w = 0; w < nw; w++) {
                    fw_complex h = t->heave[i0 + w], q = t->pitch[i0 + w];
                    ha[w] = hypot(h.re, h.im);
                    hp[w] = atan2(h.im, h.re) * 180.0 / FW_PI;
                    pa[w] = hypot(q.re, q.im);
                    pp[w] = atan2(q.im, q.re) * 180.0 / FW_PI;
                    if (rg) cJSON_AddItemToArray(rg, cJSON_CreateBool(flags[i0 + w] & FW_STRIP_REGULARISED));
                }
                cli_add_array(p, "omega_rad_s", t->omega_rad_s, nw);
                cli_add_array(p, "heave_amp_m_per_m", ha, nw);
                cli_add_array(p, "heave_phase_deg", hp, nw);
                cli_add_array(p, "pitch_amp_rad_per_m", pa, nw);
                cli_add_array(p, "pitch_phase_deg", pp, nw);
                if (rg) cJSON_AddItemToObject(p, "regularised", rg);
                cJSON_AddItemToArray(pts, p);
            }
    free(ha);
    transit_case_warnings_json(c, cJSON_AddArrayToObject(o, "warnings"));
    return o;
}

static int write_chart(const char *path, const transit_case *c, const fw_rao_table *t)
{
    const char *ext = cli_path_ext(path);
    int svg = !strcasecmp(ext, ".svg"), png = !strcasecmp(ext, ".png");
    char title[160];
    if (isinf(t->depth_m[0])) snprintf(title, sizeof title, "Transfer functions (%s), deep water", c->rao_name);
    else snprintf(title, sizeof title, "Transfer functions (%s), depth %.2f m (h/T = %.2f)", c->rao_name, t->depth_m[0],
                  t->depth_m[0] / c->tc.ship.draft_m);
    chart *ch = chart_new(title);
    int bad = !ch;
    size_t nw = t->n_omega;
    double *y = malloc(nw * sizeof *y);
    bad = bad || !y;
    bad = bad || chart_axis(ch, CHART_X, "\xCF\x89", "rad/s", CHART_LINEAR);
    bad = bad || chart_axis(ch, CHART_Y, "amplitude", "m/m, deg/m", CHART_LINEAR);
    size_t k = 0;
    for (size_t is = 0; is < t->n_speed && !bad; is++)
        for (size_t ih = 0; ih < t->n_heading && !bad; ih++, k++) {
            size_t i0 = fw_rao_table_index(t, 0, is, ih, 0);
            char lab[96];
            for (int q = 0; q < 2 && !bad; q++) {
                for (size_t w = 0; w < nw; w++) {
                    fw_complex v = q ? t->pitch[i0 + w] : t->heave[i0 + w];
                    y[w] = hypot(v.re, v.im) * (q ? 180.0 / FW_PI : 1.0);
                }
                snprintf(lab, sizeof lab, "%s %.0f kn %.0f\xC2\xB0", q ? "|pitch|" : "|heave|", t->speed_m_s[is] / FW_KNOT_M_S,
                         t->heading_rad[ih] * 180.0 / FW_PI);
                int sid = chart_add_line(ch, lab, t->omega_rad_s, y, nw);
                bad = sid < 0 || chart_series_style(ch, sid, k, q, 1.5) < 0;
            }
        }
    free(y);
    int rc = 0;
    if (bad) { cli_error("out of memory"); rc = EXIT_COMPUTE; }
    else if (svg) {
        char *text = NULL;
        if (chart_render_svg(ch, 720, 450, &text)) { cli_error("%s: cannot draw the chart: %s", path, strerror(errno)); rc = EXIT_COMPUTE; }
        else rc = cli_write_output(path, text);
        free(text);
    } else if (png) {
        if (chart_render_png(ch, 720, 450, 1.0, path)) { cli_error("%s: cannot write: %s", path, strerror(errno)); rc = EXIT_COMPUTE; }
    }
    chart_free(ch);
    return rc;
}

int cmd_rao(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *fmt = "csv", *chart_path = NULL;
    const char *l_sp = NULL, *l_hd = NULL, *l_dp = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) { fputs(rao_help, stdout); return EXIT_OK; }
        const char **dst = !strcmp(a, "-o") ? &out : !strcmp(a, "--format") ? &fmt : !strcmp(a, "--chart") ? &chart_path
                         : !strcmp(a, "--speeds-kn") ? &l_sp : !strcmp(a, "--headings-deg") ? &l_hd
                         : !strcmp(a, "--depth-m") ? &l_dp : NULL;
        if (dst) {
            if (!v) { cli_error("%s: missing value", a); return EXIT_USAGE; }
            *dst = v;
            i++;
        } else if (a[0] == '-' && a[1]) { cli_error("rao: unknown option '%s' (see fairway rao --help)", a); return EXIT_USAGE; }
        else if (!in) in = a;
        else { cli_error("rao: more than one case file given ('%s')", a); return EXIT_USAGE; }
    }
    if (!in) { cli_error("rao: missing CASE.json (see fairway rao --help)"); return EXIT_USAGE; }
    if (!out) { cli_error("-o: missing, give the output FILE (.csv or .json, '-' for stdout)"); return EXIT_USAGE; }
    if (cli_check_output("-o", out, (const char *const[]){in, NULL}) || cli_check_output("--chart", chart_path, (const char *const[]){in, NULL})) return EXIT_USAGE;
    int json = 0;
    if (!strcmp(fmt, "json")) json = 1;
    else if (strcmp(fmt, "csv")) { cli_error("--format: expected csv or json, got '%s'", fmt); return EXIT_USAGE; }
    if (chart_path) {
        const char *ext = cli_path_ext(chart_path);
        if (strcasecmp(ext, ".svg") && strcasecmp(ext, ".png")) {
            cli_error("--chart: unknown extension '%s' of '%s' (use .png or .svg)", ext, chart_path);
            return EXIT_USAGE;
        }
    }
    double sp[LIST_MAX], hd[LIST_MAX], dp[LIST_MAX];
    size_t ns = 0, nh = 0, nd = 0;
    if (l_sp && parse_list("--speeds-kn", l_sp, 0.0, 30.0, FW_KNOT_M_S, 0, sp, &ns)) return EXIT_USAGE;
    if (l_hd && parse_list("--headings-deg", l_hd, 0.0, 180.0, FW_PI / 180.0, 0, hd, &nh)) return EXIT_USAGE;
    if (l_dp && parse_list("--depth-m", l_dp, 1e-3, 1e6, 1.0, 1, dp, &nd)) return EXIT_USAGE;

    transit_case c;
    int rc = transit_case_load_ex(in, &c, TC_LOAD_NO_STRIP_TABLE);
    if (rc) return rc;
    if (!ns) { sp[0] = c.tc.speed_m_s; ns = 1; }
    if (!nh) { hd[0] = c.tc.heading_rad; nh = 1; }
    if (!nd) {
        for (size_t i = 0; i < c.nseg && i < LIST_MAX; i++) dp[i] = c.segs[i].depth_below_datum_m + c.tc.water_level_m;
        nd = c.nseg < LIST_MAX ? c.nseg : LIST_MAX;
        qsort(dp, nd, sizeof *dp, cmp_d);
        size_t m = 0;
        for (size_t i = 0; i < nd; i++)
            if (!m || dp[i] != dp[m - 1]) dp[m++] = dp[i];
        nd = m;
    }
    fw_error err = {0};
    fw_rao_table *t = NULL;
    int *flags = NULL;
    fw_strip_info info;
    char *text = NULL;
    if (c.is_strip) {
        fw_strip_grid g = {sp, ns, hd, nh, c.strip_omega, c.strip_n_omega, dp, nd};
        flags = malloc(ns * nh * nd * c.strip_n_omega * sizeof *flags);
        if (!flags) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
        if (fw_strip_compute(&c.strip_ship, &g, &t, flags, &info, &err) != FW_OK) {
            const char *f = err.field;
            if (!strcmp(f, "draft_m")) rc = cli_core_error(in, "ship", &err);
            else if (!strcmp(f, "depth_m")) { cli_error("%s: depth_m: %s", in, err.message); rc = EXIT_USAGE; }
            else if (!strcmp(f, "speed_kn") || !strcmp(f, "heading_deg")) rc = cli_core_error(in, "", &err);
            else rc = cli_core_error(in, "rao", &err);
            goto done;
        }
        if (info.n_regularised)
            transit_case_warn(&c, "strip: %zu of %zu points have |omega_e| < 2U/L = %.3g rad/s and were solved at that encounter frequency (regularised)",
                              info.n_regularised, info.n_points, info.omega_reg_rad_s);
        if (info.n_near_irregular)
            transit_case_warn(&c, "strip: %zu section solutions lie near an irregular frequency", info.n_near_irregular);
    } else if (table_from_source(&c, sp, ns, hd, nh, dp, nd, &t, &err) != FW_OK) {
        rc = transit_case_core_error(&c, &err);
        goto done;
    }
    {
        const char *b = strrchr(c.file, '/');
        snprintf(t->ship, sizeof t->ship, "%s", b ? b + 1 : c.file);
    }
    if (json) {
        cJSON *o = json_table(&c, t, flags, c.is_strip ? &info : NULL);
        if (!o) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
        rc = cli_write_json(out, o);
        cJSON_Delete(o);
    } else {
        size_t len = 0;
        if (fw_rao_table_write_csv(t, &text, &len, &err) != FW_OK) { rc = cli_core_error(in, "", &err); goto done; }
        rc = cli_write_output(out, text);
    }
    if (!rc && chart_path) rc = write_chart(chart_path, &c, t);
done:
    free(text);
    free(flags);
    fw_rao_table_free(t);
    transit_case_free(&c);
    return rc;
}
