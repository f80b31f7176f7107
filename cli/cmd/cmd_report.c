/* fairway report PROJECT.json -o DIR — the static HTML report of a project (docs/report.md). */
#include "cli.h"
#include "cmd/web_assets.h"
#include "case/transit_case.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static const char report_help[] =
    "usage: fairway report PROJECT.json -o DIR [--replications N] [--threads T]\n"
    "                      [--wasm FILE | --no-whatif] [--no-simulation] [--quiet]\n"
    "\n"
    "Write the static HTML report of a project: DIR/index.html (self-contained:\n"
    "CSS, JavaScript, the WebAssembly what-if module and the charts are inline,\n"
    "so the page opens from file:// with no server and no network), DIR/results.json\n"
    "(every number the page shows) and DIR/charts/*.png and *.svg.\n"
    "\n"
    "PROJECT.json names (a path relative to it) or embeds (an object) the case\n"
    "files: {\"title\", \"note\", \"transit\" (required: a case of fairway ukc),\n"
    "\"policy\" (a case of fairway policy; default the transit case), \"guideline\"\n"
    "(a case of fairway guideline), \"simulation\" (a case of fairway optimize),\n"
    "\"simulation_options\": {\"replications\", \"threads\"}, \"whatif_grid\": {\"speeds_kn\",\n"
    "\"headings_deg\", \"depth_draft_ratios\"} (the what-if table of a strip transit case;\n"
    "default 5-15 kn, 90-180 deg, h/T 1.01-2)}. See docs/formats.md\n"
    "(Report project) and docs/report.md.\n"
    "\n"
    "The page has the project (ship, channel, climate, tide, criteria), the\n"
    "guideline comparison, the single-transit risk at the design condition, the\n"
    "entrance policy, the lifetime simulation with costs and optimum, a what-if\n"
    "panel computed in the browser by the same core (WebAssembly), and the\n"
    "methods, assumptions and warnings with their thesis equations.\n"
    "\n"
    "The output is built in a temporary directory beside DIR and renamed: no\n"
    "partial output on error. An existing DIR is replaced only if it is empty or\n"
    "an earlier fairway report.\n"
    "\n"
    "options:\n"
    "  -o DIR            output directory (required)\n"
    "  --replications N  replications per simulation scenario (default: the\n"
    "                    project's simulation_options, else the case's)\n"
    "  --threads T       simulation worker threads (default: the project's, else 1)\n"
    "  --wasm FILE       the single-file WebAssembly module of `make wasm`\n"
    "                    (default: $FAIRWAY_WASM, else build/wasm/fairway.js)\n"
    "  --no-whatif       leave the WebAssembly module and the what-if panel out\n"
    "                    (for a machine without `make wasm`)\n"
    "  --no-simulation   skip the lifetime simulation even if the project has one\n"
    "  --quiet           no progress lines on stderr\n"
    "  -h, --help        this help\n";

/* Text safe inside an HTML element or attribute. */
static void rb_html(cli_text *b, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '<': cli_text_str(b, "&lt;"); break;
        case '>': cli_text_str(b, "&gt;"); break;
        case '&': cli_text_str(b, "&amp;"); break;
        case '"': cli_text_str(b, "&quot;"); break;
        case '\'': cli_text_str(b, "&#39;"); break;
        default: cli_text_put(b, s, 1);
        }
    }
}

/* Text safe inside a <script> element: no "</" (so no "</script>") and no "<!--". */
static void rb_script(cli_text *b, const char *s, size_t n)
{
    size_t from = 0;
    for (size_t i = 0; i + 1 < n; i++)
        if (s[i] == '<' && (s[i + 1] == '/' || s[i + 1] == '!')) {
            cli_text_put(b, s + from, i - from);
            cli_text_str(b, "<\\");
            from = i + 1;
        }
    cli_text_put(b, s + from, n - from);
}

/* Append text with every occurrence of `from` replaced by `to`. */
static void rb_replace(cli_text *b, const char *text, const char *from, const char *to)
{
    size_t n = strlen(from);
    const char *s = text, *q;
    while ((q = strstr(s, from))) {
        cli_text_put(b, s, (size_t)(q - s));
        cli_text_str(b, to);
        s = q + n;
    }
    cli_text_str(b, s);
}

/* JSON safe inside a <script> element: '<' (only ever inside strings) as \u003c. */
static void rb_json(cli_text *b, const char *s)
{
    const char *from = s;
    for (; *s; s++)
        if (*s == '<') {
            cli_text_put(b, from, (size_t)(s - from));
            cli_text_str(b, "\\u003c");
            from = s + 1;
        }
    cli_text_put(b, from, (size_t)(s - from));
}

/* ------------------------------------------------------------ files */

static char *path_join(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p) snprintf(p, n, "%s/%s", dir, name);
    return p;
}

/* The directory part of a path ("." if none). */
static char *dir_of(const char *path)
{
    const char *s = strrchr(path, '/');
    if (!s) return strdup(".");
    if (s == path) return strdup("/");
    char *d = malloc((size_t)(s - path) + 1);
    if (d) { memcpy(d, path, (size_t)(s - path)); d[s - path] = '\0'; }
    return d;
}

/* Remove a directory tree made by this command (plain files and directories). */
static void rm_tree(const char *path)
{
    DIR *d = opendir(path);
    if (d) {
        struct dirent *e;
        while ((e = readdir(d))) {
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
            char *p = path_join(path, e->d_name);
            if (!p) continue;
            struct stat st;
            if (lstat(p, &st) == 0 && S_ISDIR(st.st_mode)) rm_tree(p);
            else unlink(p);
            free(p);
        }
        closedir(d);
    }
    rmdir(path);
}

static int write_text(const char *path, const char *text, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f) { cli_error("%s: cannot create: %s", path, strerror(errno)); return EXIT_COMPUTE; }
    int bad = fwrite(text, 1, n, f) != n;
    bad |= fclose(f) != 0;
    if (bad) { cli_error("%s: write error: %s", path, strerror(errno)); return EXIT_COMPUTE; }
    return 0;
}

/* ------------------------------------------------------------ project */

enum { SRC_TRANSIT = 0, SRC_POLICY, SRC_GUIDELINE, SRC_SIMULATION, SRC_N };
/* Charts drawn from a command's results rather than from a case (chart_spec.source). */
enum { SRC_OPTIMIZE_JSON = SRC_N, SRC_SIMULATE_JSON };
static const char *const src_key[SRC_N] = {"transit", "policy", "guideline", "simulation"};

typedef struct project {
    const char *file;
    cJSON *root;
    const char *title, *note;
    char *path[SRC_N];   /* the case file of each source (NULL: none) */
    int embedded[SRC_N]; /* the object was written by us into the work dir */
    size_t replications; /* 0 = the case's */
    size_t threads;
    /* the what-if table's grid of a strip transit case (whatif_grid; n = 0: the defaults wi_*) */
    double wg_speed_kn[16], wg_heading_deg[16], wg_ratio[16];
    size_t wg_n_speed, wg_n_heading, wg_n_ratio;
} project;

/* An array of 1..16 increasing numbers within lo..hi: whatif_grid.KEY. */
static int get_list(const char *file, const cJSON *o, const char *key, double lo, double hi, double *v, size_t *n)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(o, key);
    *n = 0;
    if (!a) return 0;
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) < 1 || cJSON_GetArraySize(a) > 16) {
        cli_error("%s: whatif_grid.%s: expected an array of 1..16 numbers", file, key);
        return EXIT_USAGE;
    }
    for (const cJSON *e = a->child; e; e = e->next) {
        if (!cJSON_IsNumber(e) || !(e->valuedouble >= lo && e->valuedouble <= hi)) {
            cli_error("%s: whatif_grid.%s[%zu]: expected a number in %g..%g", file, key, *n, lo, hi);
            return EXIT_USAGE;
        }
        if (*n && !(e->valuedouble > v[*n - 1])) {
            cli_error("%s: whatif_grid.%s[%zu]: the values must be increasing", file, key, *n);
            return EXIT_USAGE;
        }
        v[(*n)++] = e->valuedouble;
    }
    return 0;
}

static void project_free(project *p)
{
    cJSON_Delete(p->root);
    for (int i = 0; i < SRC_N; i++) free(p->path[i]);
}

/* Resolve one source: a path relative to the project file, or an embedded object written to work/inputs. */
static int project_source(project *p, int k, const char *work)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(p->root, src_key[k]);
    if (!v || cJSON_IsNull(v)) {
        if (k == SRC_TRANSIT) { cli_error("%s: transit: missing (a transit case file or object is required)", p->file); return EXIT_USAGE; }
        return 0;
    }
    if (cJSON_IsString(v)) {
        const char *s = v->valuestring;
        if (!s[0]) { cli_error("%s: %s: empty file name", p->file, src_key[k]); return EXIT_USAGE; }
        if (s[0] == '/') p->path[k] = strdup(s);
        else {
            char *d = dir_of(p->file);
            p->path[k] = d ? path_join(d, s) : NULL;
            free(d);
        }
        if (!p->path[k]) { cli_error("out of memory"); return EXIT_COMPUTE; }
        if (access(p->path[k], R_OK) != 0) {
            cli_error("%s: %s: cannot read '%s': %s", p->file, src_key[k], p->path[k], strerror(errno));
            return EXIT_USAGE;
        }
        return 0;
    }
    if (cJSON_IsObject(v)) {
        if (!work) return 0; /* checked only: written once the work directory exists */
        char name[64];
        snprintf(name, sizeof name, "inputs/%s.json", src_key[k]);
        p->path[k] = path_join(work, name);
        char *text = cJSON_Print(v);
        if (!p->path[k] || !text) { free(text); cli_error("out of memory"); return EXIT_COMPUTE; }
        int rc = write_text(p->path[k], text, strlen(text));
        free(text);
        p->embedded[k] = 1;
        return rc;
    }
    cli_error("%s: %s: expected a file name (string) or an embedded case (object)", p->file, src_key[k]);
    return EXIT_USAGE;
}

static int project_load(const char *file, project *p)
{
    memset(p, 0, sizeof *p);
    p->file = file;
    p->root = cli_load_json(file);
    if (!p->root) return EXIT_USAGE;
    if (!cJSON_IsObject(p->root)) { cli_error("%s: expected a JSON object", file); return EXIT_USAGE; }
    static const char *const keys[] = {"title", "note", "transit", "policy", "guideline", "simulation",
                                       "simulation_options", "whatif_grid", NULL};
    int rc = cli_check_keys(file, p->root, "", keys);
    if (!rc) rc = cli_get_string(file, p->root, "", "title", 0, &p->title);
    if (!rc) rc = cli_get_string(file, p->root, "", "note", 0, &p->note);
    const cJSON *so = NULL;
    if (!rc) rc = cli_get_object(file, p->root, "", "simulation_options", 0, &so);
    if (!rc && so) {
        static const char *const skeys[] = {"replications", "threads", NULL};
        rc = cli_check_keys(file, so, "simulation_options", skeys);
        if (!rc) rc = cli_get_count(file, so, "simulation_options", "replications", 0, 1, 100000, &p->replications, NULL);
        if (!rc) rc = cli_get_count(file, so, "simulation_options", "threads", 0, 1, 64, &p->threads, NULL);
    }
    const cJSON *wg = NULL;
    if (!rc) rc = cli_get_object(file, p->root, "", "whatif_grid", 0, &wg);
    if (!rc && wg) {
        static const char *const wkeys[] = {"speeds_kn", "headings_deg", "depth_draft_ratios", NULL};
        rc = cli_check_keys(file, wg, "whatif_grid", wkeys);
        if (!rc) rc = get_list(file, wg, "speeds_kn", 0.0, 30.0, p->wg_speed_kn, &p->wg_n_speed);
        if (!rc) rc = get_list(file, wg, "headings_deg", 0.0, 180.0, p->wg_heading_deg, &p->wg_n_heading);
        if (!rc) rc = get_list(file, wg, "depth_draft_ratios", 1.0001, 100.0, p->wg_ratio, &p->wg_n_ratio);
    }
    for (int k = 0; k < SRC_N && !rc; k++) rc = project_source(p, k, NULL);
    if (!rc && !p->title) p->title = "fairway report";
    return rc;
}

/* ------------------------------------------------------------ charts */

/* One line per chart: kind of `fairway chart`, the source case, the page section, the caption.
 * More kinds (simulation, guideline) are added here. */
typedef struct chart_spec {
    const char *kind;
    const char *name;  /* file name and id (NULL: the kind) */
    const char *opt;   /* one extra option of fairway chart (NULL: none) */
    int source;
    const char *section;
    const char *caption;
    int zoom_beta; /* ptouch: sweep kc from 0 to about 3 beta when beta is small against kc */
} chart_spec;

static const chart_spec charts[] = {
    {"spectrum", NULL, NULL, SRC_TRANSIT, "transit", "Wave spectrum of the design sea state (modified Pierson-Moskowitz, Eq. 5.38)", 0},
    {"response", NULL, NULL, SRC_TRANSIT, "transit", "Wave spectrum and response spectrum |H_z|^2 S of the critical point (Eq. 5.4-5.7)", 0},
    {"ptouch", NULL, NULL, SRC_TRANSIT, "transit", "P(touch) of the critical segment against the clearance (Eq. 5.24-5.25, 6.4-6.6)", 1},
    {"policy", NULL, NULL, SRC_POLICY, "policy", "Entrance policy over Hs x Tz (Ch. 5.4.1, Table 5.2)", 0},
    {"beta-hs", NULL, NULL, SRC_POLICY, "policy", "Minimum safe clearance beta / Hs against Tz (Fig. 5.16)", 0},
    {"depth-ratio", NULL, NULL, SRC_POLICY, "policy", "Required water depth / draft against Tz (Fig. 5.15)", 0},
    {"guideline-width", NULL, NULL, SRC_GUIDELINE, "guidelines", "Channel width by guideline method (Ch. 2.3)", 0},
    {"guideline-depth", NULL, NULL, SRC_GUIDELINE, "guidelines", "Channel depth by guideline method (Ch. 2.3)", 0},
    {"sim-waiting", NULL, NULL, SRC_OPTIMIZE_JSON, "simulation", "Mean waiting time per ship against ships per year, a line per bed level, at the largest speed (Fig. 6.10)", 0},
    {"sim-opcost", NULL, NULL, SRC_OPTIMIZE_JSON, "simulation", "Operation cost (waiting + top-up loading) against ships per year, at the largest speed (Fig. 6.11)", 0},
    {"sim-cost", NULL, NULL, SRC_OPTIMIZE_JSON, "simulation", "Total cost of one simulated period against bed level, a line per traffic level, at the largest speed (Fig. 6.12)", 0},
    {"sim-cost", "sim-cost-npv", "--npv", SRC_OPTIMIZE_JSON, "simulation", "Present value of dredging and operation over the project life against bed level, at the largest speed", 0},
    {"sim-tide", NULL, NULL, SRC_OPTIMIZE_JSON, "simulation", "Generated water levels against the tide statistics of Table 6.1 (Ch. 6.3.3)", 0},
    {"sim-convergence", NULL, NULL, SRC_SIMULATE_JSON, "simulation", "Running mean of the waiting time against the number of replications, the case's scenario (Fig. 6.9)", 0},
};

/* ------------------------------------------------------------ the command */

static int run(int (*fn)(int, char **), int argc, const char **argv)
{
    return fn(argc, (char **)argv);
}

/* Load a JSON output of a sub-command and attach it to results under key. */
static int attach_json(cJSON *results, const char *key, const char *path)
{
    cJSON *j = cli_load_json(path);
    if (!j) return EXIT_COMPUTE;
    cJSON_AddItemToObject(results, key, j);
    return 0;
}

/* The simulation case's tide and waves files (relative to the case), for the project section. */
static void attach_climate(cJSON *results, const char *simfile)
{
    cJSON *sc = cJSON_GetObjectItemCaseSensitive(results, "simulation_case");
    if (!sc) return;
    static const char *const keys[] = {"tide", "waves"};
    for (int i = 0; i < 2; i++) {
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(sc, keys[i]);
        if (!cJSON_IsString(v)) continue;
        char *d = dir_of(simfile), *p = NULL;
        if (d) p = v->valuestring[0] == '/' ? strdup(v->valuestring) : path_join(d, v->valuestring);
        free(d);
        if (p) {
            cJSON *j = cli_load_json(p);
            if (j) cJSON_AddItemToObject(results, i ? "simulation_waves" : "simulation_tide", j);
        }
        free(p);
    }
}

static void progress(int quiet, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void progress(int quiet, const char *fmt, ...)
{
    if (quiet) return;
    va_list ap;
    fputs("report: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

/* ------------------------------------------------------------ the what-if table (docs/report.md) */

/* The grid of the what-if table of a strip case: speeds [kn], headings [deg] and depth/draft ratios of the
 * design draft. The case's own speed and heading are added as nodes. */
static const double wi_speeds_kn[] = {5.0, 7.5, 10.0, 12.5, 15.0};
static const double wi_headings_deg[] = {90.0, 120.0, 150.0, 180.0};
static const double wi_ratios[] = {1.01, 1.05, 1.1, 1.2, 1.35, 1.55, 2.0};



/* Strip theory on the what-if grid, the (speed, depth) pairs shared out over threads; one merged table. */
static int wi_strip_table(const transit_case *c, const project *pj, size_t threads, fw_rao_table **out, size_t *n_regularised)
{
    double sp[20], hd[20], dp[20];
    size_t ns = 0, nh = 0, nd = 0;
    const double *ls = pj->wg_n_speed ? pj->wg_speed_kn : wi_speeds_kn, *lh = pj->wg_n_heading ? pj->wg_heading_deg : wi_headings_deg;
    const double *lr = pj->wg_n_ratio ? pj->wg_ratio : wi_ratios;
    size_t n1 = pj->wg_n_speed ? pj->wg_n_speed : sizeof wi_speeds_kn / sizeof wi_speeds_kn[0];
    size_t n2 = pj->wg_n_heading ? pj->wg_n_heading : sizeof wi_headings_deg / sizeof wi_headings_deg[0];
    size_t n3 = pj->wg_n_ratio ? pj->wg_n_ratio : sizeof wi_ratios / sizeof wi_ratios[0];
    for (size_t i = 0; i < n1; i++) sp[ns++] = ls[i] * FW_KNOT_M_S;
    if (c->tc.speed_m_s > 0.0) sp[ns++] = c->tc.speed_m_s;
    for (size_t i = 0; i < n2; i++) hd[nh++] = lh[i] * 3.14159265358979323846 / 180.0;
    hd[nh++] = c->tc.heading_rad;
    for (size_t i = 0; i < n3; i++) dp[nd++] = lr[i] * c->tc.ship.draft_m;
    ns = cli_sort_uniq(sp, ns);
    nh = cli_sort_uniq(hd, nh);
    nd = cli_sort_uniq(dp, nd);
    fw_strip_grid g = {sp, ns, hd, nh, c->strip_omega, c->strip_n_omega, dp, nd};
    fw_strip_info info;
    fw_error err = {0};
    fw_rao_table *t = NULL;
    if (transit_case_strip_compute(&c->strip_ship, &g, threads, &t, &info, &err) != FW_OK)
        return cli_core_error(c->file, "rao", &err);
    snprintf(t->source, sizeof t->source, "strip");
    *n_regularised = info.n_regularised;
    *out = t;
    return 0;
}

static void wi_range(cJSON *o, const char *key, double lo, double hi)
{
    cJSON *r = cJSON_AddObjectToObject(o, key);
    if (isfinite(lo)) cJSON_AddNumberToObject(r, "min", lo); else cJSON_AddNullToObject(r, "min");
    if (isfinite(hi)) cJSON_AddNumberToObject(r, "max", hi); else cJSON_AddNullToObject(r, "max");
}

/* results.whatif_rao: the transfer-function table the what-if panel needs when the transit case's source is a
 * table (as read) or strip (computed here on the what-if grid, the case's strip settings). Nothing for the
 * closed form. */
static int whatif_table(const char *file, const project *pj, size_t threads, int quiet, cJSON *results)
{
    transit_case c;
    int rc = transit_case_load_ex(file, &c, TC_LOAD_NO_STRIP_TABLE);
    if (rc) return rc;
    if (c.rao_kind != TC_RAO_TABLE) { transit_case_free(&c); return 0; }
    fw_rao_table *t = NULL;
    size_t nreg = 0;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (c.is_strip) {
        progress(quiet, "what-if transfer functions (strip theory, %zu threads)", threads);
        rc = wi_strip_table(&c, pj, threads, &t, &nreg);
    } else {
        fw_error err = {0};
        t = fw_rao_table_copy(c.table, &err);
        if (!t) rc = cli_core_error(file, "rao", &err);
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (rc) { transit_case_free(&c); return rc; }
    cJSON *o = cJSON_AddObjectToObject(results, "whatif_rao");
    cJSON_AddStringToObject(o, "source", c.rao_name);
    cli_add_array(o, "speed_m_s", t->speed_m_s, t->n_speed);
    cli_add_array(o, "heading_rad", t->heading_rad, t->n_heading);
    cli_add_array(o, "omega_rad_s", t->omega_rad_s, t->n_omega);
    cJSON *d = cJSON_AddArrayToObject(o, "depth_m");
    for (size_t i = 0; i < t->n_depth; i++)
        cJSON_AddItemToArray(d, isfinite(t->depth_m[i]) ? cJSON_CreateNumber(t->depth_m[i]) : cJSON_CreateNull());
    size_t nv = (t->n_depth ? t->n_depth : 1) * t->n_speed * t->n_heading * t->n_omega;
    double *v = malloc(nv * sizeof *v);
    if (!v) { cli_error("out of memory"); fw_rao_table_free(t); transit_case_free(&c); return EXIT_COMPUTE; }
    static const char *const keys[] = {"heave_re", "heave_im", "pitch_re", "pitch_im"};
    for (int k = 0; k < 4; k++) {
        const fw_complex *z = k < 2 ? t->heave : t->pitch;
        for (size_t i = 0; i < nv; i++) v[i] = k & 1 ? z[i].im : z[i].re;
        cli_add_array(o, keys[k], v, nv);
    }
    free(v);
    cJSON_AddNumberToObject(o, "x_ref_m", t->x_ref_m);
    cJSON_AddNumberToObject(o, "draft_m", c.tc.ship.draft_m);
    cJSON_AddStringToObject(o, "index", "((depth * n_speed + speed) * n_heading + heading) * n_omega + omega");
    cJSON *rg = cJSON_AddObjectToObject(o, "ranges");
    wi_range(rg, "speed_kn", t->speed_m_s[0] / FW_KNOT_M_S, t->speed_m_s[t->n_speed - 1] / FW_KNOT_M_S);
    wi_range(rg, "heading_deg", t->heading_rad[0] * 180.0 / 3.14159265358979323846,
             t->heading_rad[t->n_heading - 1] * 180.0 / 3.14159265358979323846);
    wi_range(rg, "omega_rad_s", t->omega_rad_s[0], t->omega_rad_s[t->n_omega - 1]);
    if (t->n_depth) {
        wi_range(rg, "depth_m", t->depth_m[0], t->depth_m[t->n_depth - 1]);
        wi_range(rg, "depth_draft_ratio", t->depth_m[0] / c.tc.ship.draft_m, t->depth_m[t->n_depth - 1] / c.tc.ship.draft_m);
    }
    if (c.is_strip) {
        cJSON *s = cJSON_AddObjectToObject(o, "strip");
        cJSON_AddNumberToObject(s, "n_stations", (double)fw_hull_n_stations(c.hull));
        if (c.strip_ship.n_panels) cJSON_AddNumberToObject(s, "n_panels", (double)c.strip_ship.n_panels);
        else cJSON_AddStringToObject(s, "n_panels", "default");
        cJSON_AddNumberToObject(s, "n_omega", (double)c.strip_n_omega);
        cJSON_AddNumberToObject(s, "n_points", (double)nv);
        cJSON_AddNumberToObject(s, "n_regularised", (double)nreg);
        cJSON_AddNumberToObject(s, "threads", (double)threads);
        cJSON_AddNumberToObject(s, "compute_s", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    }
    fw_rao_table_free(t);
    transit_case_free(&c);
    return 0;
}

/* The case of a source uses a transfer-function table (rao.source other than closed-form). */
static int case_has_table(const cJSON *results, int source)
{
    const char *key = source == SRC_TRANSIT ? "transit_case" : source == SRC_POLICY ? "policy_case" : NULL;
    const cJSON *c = key ? cJSON_GetObjectItemCaseSensitive(results, key) : NULL;
    const cJSON *r = cJSON_GetObjectItemCaseSensitive(c, "rao");
    const cJSON *s = cJSON_GetObjectItemCaseSensitive(r, "source");
    /* strip theory is computed at any speed (a table per swept speed); a stored table has its own speeds only */
    return cJSON_IsString(s) && strcmp(s->valuestring, "closed-form") != 0 && strcmp(s->valuestring, "strip") != 0;
}

/* Substitute the placeholders {{NAME}} of the template. */
static int build_page(cli_text *b, const project *p, const char *results_json, const cli_text *figures, const char *wasm,
                      size_t wasm_n)
{
    const char *t = (const char *)fw_web_index_html;
    size_t n = fw_web_index_html_len;
    size_t i = 0;
    while (i < n) {
        const char *o = strstr(t + i, "{{");
        if (!o || (size_t)(o - t) >= n) { cli_text_put(b, t + i, n - i); break; }
        cli_text_put(b, t + i, (size_t)(o - t) - i);
        const char *c = strstr(o, "}}");
        if (!c) { cli_error("web/index.html: unterminated placeholder"); return EXIT_COMPUTE; }
        size_t k = (size_t)(c - o - 2);
        const char *name = o + 2;
        if (k == 5 && !strncmp(name, "TITLE", 5)) rb_html(b, p->title);
        else if (k == 3 && !strncmp(name, "CSS", 3)) cli_text_put(b, (const char *)fw_web_report_css, fw_web_report_css_len);
        else if (k == 7 && !strncmp(name, "RESULTS", 7)) rb_json(b, results_json);
        else if (k == 6 && !strncmp(name, "CHARTS", 6)) cli_text_put(b, figures->s ? figures->s : "", figures->n);
        else if (k == 4 && !strncmp(name, "WASM", 4)) rb_script(b, wasm, wasm_n);
        else if (k == 3 && !strncmp(name, "API", 3)) rb_script(b, (const char *)fw_web_api_js, fw_web_api_js_len);
        else if (k == 2 && !strncmp(name, "JS", 2)) rb_script(b, (const char *)fw_web_report_js, fw_web_report_js_len);
        else { cli_error("web/index.html: unknown placeholder {{%.*s}}", (int)k, name); return EXIT_COMPUTE; }
        i = (size_t)(c - t) + 2;
    }
    if (b->oom) { cli_error("out of memory"); return EXIT_COMPUTE; }
    return 0;
}

/* Replace DIR by the finished work directory. */
static int install_dir(const char *work, const char *out)
{
    struct stat st;
    if (stat(out, &st) != 0) {
        if (rename(work, out) != 0) { cli_error("-o: cannot create '%s': %s", out, strerror(errno)); return EXIT_COMPUTE; }
        return 0;
    }
    size_t n = strlen(out) + 16;
    char *old = malloc(n);
    if (!old) { cli_error("out of memory"); return EXIT_COMPUTE; }
    snprintf(old, n, "%s.oldXXXXXX", out);
    if (!mkdtemp(old) || rmdir(old) != 0 || rename(out, old) != 0) {
        cli_error("-o: cannot replace '%s': %s", out, strerror(errno));
        free(old);
        return EXIT_COMPUTE;
    }
    if (rename(work, out) != 0) {
        cli_error("-o: cannot create '%s': %s", out, strerror(errno));
        rename(old, out);
        free(old);
        return EXIT_COMPUTE;
    }
    rm_tree(old);
    free(old);
    return 0;
}

/* An existing DIR must be a directory that is empty or holds an earlier report. */
static int check_out(const char *out)
{
    struct stat st;
    if (stat(out, &st) != 0) return 0;
    if (!S_ISDIR(st.st_mode)) { cli_error("-o: '%s' exists and is not a directory", out); return EXIT_USAGE; }
    char *m = path_join(out, ".fairway-report");
    int ok = m && access(m, F_OK) == 0;
    free(m);
    if (ok) return 0;
    DIR *d = opendir(out);
    int empty = 1;
    if (d) {
        struct dirent *e;
        while ((e = readdir(d)))
            if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) { empty = 0; break; }
        closedir(d);
    }
    if (!empty) {
        cli_error("-o: '%s' is not empty and not a fairway report: refusing to replace it", out);
        return EXIT_USAGE;
    }
    return 0;
}

int cmd_report(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *wasm_file = NULL;
    size_t reps = 0, threads = 0;
    int quiet = 0, nosim = 0, nowhatif = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) { fputs(report_help, stdout); return EXIT_OK; }
        else if (!strcmp(a, "-o")) { if (!v) { cli_error("-o: missing directory name"); return EXIT_USAGE; } out = v; i++; }
        else if (!strcmp(a, "--wasm")) { if (!v) { cli_error("--wasm: missing file name"); return EXIT_USAGE; } wasm_file = v; i++; }
        else if (!strcmp(a, "--replications")) {
            if (cli_parse_size(a, v, &reps)) return EXIT_USAGE;
            if (reps < 1 || reps > 100000) { cli_error("--replications: must be in 1..100000, got %zu", reps); return EXIT_USAGE; }
            i++;
        } else if (!strcmp(a, "--threads")) {
            if (cli_parse_size(a, v, &threads)) return EXIT_USAGE;
            if (threads < 1 || threads > 64) { cli_error("--threads: must be in 1..64, got %zu", threads); return EXIT_USAGE; }
            i++;
        } else if (!strcmp(a, "--quiet")) quiet = 1;
        else if (!strcmp(a, "--no-simulation")) nosim = 1;
        else if (!strcmp(a, "--no-whatif")) nowhatif = 1;
        else if (a[0] == '-' && a[1]) { cli_error("report: unknown option '%s' (see fairway report --help)", a); return EXIT_USAGE; }
        else if (!in) in = a;
        else { cli_error("report: more than one project file given ('%s')", a); return EXIT_USAGE; }
    }
    if (!in) { cli_error("report: missing PROJECT.json (see fairway report --help)"); return EXIT_USAGE; }
    if (!out || !out[0]) { cli_error("-o: missing, give the output DIR"); return EXIT_USAGE; }

    project p;
    int rc = project_load(in, &p);
    if (rc) { project_free(&p); return rc; }
    if (nosim) { free(p.path[SRC_SIMULATION]); p.path[SRC_SIMULATION] = NULL; }
    if (!reps) reps = p.replications;
    if (!threads) threads = p.threads ? p.threads : 1;

    if (nowhatif && wasm_file) { cli_error("--wasm: not with --no-whatif"); project_free(&p); return EXIT_USAGE; }
    if (!wasm_file) wasm_file = getenv("FAIRWAY_WASM");
    if (!wasm_file || !wasm_file[0]) wasm_file = "build/wasm/fairway.js";
    if (!nowhatif && access(wasm_file, R_OK) != 0) {
        cli_error("--wasm: cannot read the WebAssembly module '%s': %s (run `make wasm`, or give --wasm FILE)", wasm_file,
                  strerror(errno));
        project_free(&p);
        return EXIT_USAGE;
    }
    if ((rc = check_out(out))) { project_free(&p); return rc; }

    /* the work directory beside DIR */
    size_t on = strlen(out);
    while (on > 1 && out[on - 1] == '/') on--; /* no trailing slash before the suffix */
    char *work = malloc(on + 16), *wdata = NULL, *wcharts = NULL, *winputs = NULL;
    char *wasm = NULL;
    size_t wasm_n = 0;
    cJSON *results = NULL;
    char *rjson = NULL;
    cli_text figs = {0}, page = {0};
    if (!work) { cli_error("out of memory"); project_free(&p); return EXIT_COMPUTE; }
    snprintf(work, on + 16, "%.*s.fairway-tmp", (int)on, out);
    {
        /* a work directory left by an interrupted run is ours to remove (it has the marker) */
        struct stat st;
        char *mk = path_join(work, ".fairway-work");
        if (mk && stat(work, &st) == 0) {
            if (access(mk, F_OK) == 0) rm_tree(work);
            else {
                cli_error("-o: '%s' exists and is not a fairway work directory: remove it", work);
                free(mk);
                free(work);
                project_free(&p);
                return EXIT_USAGE;
            }
        }
        if (!mk || mkdir(work, 0777) != 0 || write_text(mk, "", 0) != 0) {
            if (mk) cli_error("-o: cannot create '%s': %s", work, strerror(errno));
            else cli_error("out of memory");
            if (mk) rm_tree(work);
            free(mk);
            free(work);
            project_free(&p);
            return EXIT_COMPUTE;
        }
        free(mk);
    }
    wdata = path_join(work, ".work");
    wcharts = path_join(work, "charts");
    winputs = path_join(work, "inputs");
    if (!wdata || !wcharts || !winputs || mkdir(wdata, 0777) || mkdir(wcharts, 0777) || mkdir(winputs, 0777)) {
        cli_error("%s: cannot create: %s", work, strerror(errno));
        rc = EXIT_COMPUTE;
        goto fail;
    }
    for (int k = 0; k < SRC_N && !rc; k++)
        if (!p.path[k] && !(k == SRC_SIMULATION && nosim)) rc = project_source(&p, k, work);
    if (rc) goto fail;
    if (!p.path[SRC_POLICY]) {
        p.path[SRC_POLICY] = strdup(p.path[SRC_TRANSIT]);
        if (!p.path[SRC_POLICY]) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto fail; }
    }
    if (nowhatif) {
        wasm = strdup("/* fairway report --no-whatif: no WebAssembly module */");
        wasm_n = wasm ? strlen(wasm) : 0;
    } else {
        wasm = cli_read_file(wasm_file, &wasm_n);
    }
    if (!wasm) { rc = EXIT_USAGE; goto fail; }

    results = cJSON_CreateObject();
    cJSON_AddStringToObject(results, "fairway_version", fw_version());
    cJSON_AddBoolToObject(results, "whatif", !nowhatif);
    {
        cJSON *pj = cJSON_AddObjectToObject(results, "project");
        cJSON_AddStringToObject(pj, "title", p.title);
        if (p.note) cJSON_AddStringToObject(pj, "note", p.note);
        cJSON_AddStringToObject(pj, "file", in);
        cJSON *files = cJSON_AddObjectToObject(pj, "files");
        for (int k = 0; k < SRC_N; k++)
            if (p.path[k]) cJSON_AddStringToObject(files, src_key[k], p.embedded[k] ? "(embedded)" : p.path[k]);
    }

    /* the computations: the CLI's own commands, their JSON gathered into results.json */
    char f_ukc[1024], f_pol[1024], f_gl[1024], f_opt[1024], f_sim[1024];
    snprintf(f_sim, sizeof f_sim, "%s/simulate.json", wdata);
    snprintf(f_ukc, sizeof f_ukc, "%s/ukc.json", wdata);
    snprintf(f_pol, sizeof f_pol, "%s/policy.json", wdata);
    snprintf(f_gl, sizeof f_gl, "%s/guideline.json", wdata);
    snprintf(f_opt, sizeof f_opt, "%s/optimize.json", wdata);

    progress(quiet, "single transit (fairway ukc %s)", p.path[SRC_TRANSIT]);
    {
        const char *a[] = {"ukc", p.path[SRC_TRANSIT], "-o", f_ukc};
        if ((rc = run(cmd_ukc, 4, a))) goto fail;
        if ((rc = attach_json(results, "transit_case", p.path[SRC_TRANSIT])) || (rc = attach_json(results, "ukc", f_ukc)))
            goto fail;
        if (!nowhatif && (rc = whatif_table(p.path[SRC_TRANSIT], &p, threads, quiet, results))) goto fail;
    }
    progress(quiet, "entrance policy (fairway policy %s)", p.path[SRC_POLICY]);
    {
        const char *a[] = {"policy", p.path[SRC_POLICY], "-o", f_pol};
        if ((rc = run(cmd_policy, 4, a)) || (rc = attach_json(results, "policy_case", p.path[SRC_POLICY])) ||
            (rc = attach_json(results, "policy", f_pol)))
            goto fail;
    }
    if (p.path[SRC_GUIDELINE]) {
        progress(quiet, "guidelines (fairway guideline %s)", p.path[SRC_GUIDELINE]);
        const char *a[] = {"guideline", p.path[SRC_GUIDELINE], "-o", f_gl};
        if ((rc = run(cmd_guideline, 4, a))) goto fail;
        if ((rc = attach_json(results, "guideline_case", p.path[SRC_GUIDELINE])) || (rc = attach_json(results, "guideline", f_gl)))
            goto fail;
    }
    if (p.path[SRC_SIMULATION]) {
        char sreps[32], sthr[32];
        snprintf(sthr, sizeof sthr, "%zu", threads);
        snprintf(sreps, sizeof sreps, "%zu", reps);
        progress(quiet, "lifetime simulation (fairway optimize %s, %s replications, %zu threads)", p.path[SRC_SIMULATION],
                 reps ? sreps : "the case's", threads);
        const char *a[] = {"optimize", p.path[SRC_SIMULATION], "-o", f_opt, "--quiet", "--threads", sthr, "--replications", sreps};
        if ((rc = run(cmd_optimize, reps ? 9 : 7, a))) goto fail;
        if ((rc = attach_json(results, "simulation_case", p.path[SRC_SIMULATION])) || (rc = attach_json(results, "optimize", f_opt)))
            goto fail;
        progress(quiet, "the case's scenario and its convergence (fairway simulate %s)", p.path[SRC_SIMULATION]);
        const char *b[] = {"simulate", p.path[SRC_SIMULATION], "-o", f_sim, "--quiet", "--threads", sthr, "--replications", sreps};
        if ((rc = run(cmd_simulate, reps ? 9 : 7, b)) || (rc = attach_json(results, "simulate", f_sim))) goto fail;
        attach_climate(results, p.path[SRC_SIMULATION]);
    }

    /* charts: SVG inline in the page, PNG and SVG files */
    progress(quiet, "charts");
    {
        cJSON *cl = cJSON_AddArrayToObject(results, "charts");
        for (size_t i = 0; i < sizeof charts / sizeof charts[0]; i++) {
            const chart_spec *c = &charts[i];
            const char *src = c->source < SRC_N          ? p.path[c->source]
                              : c->source == SRC_OPTIMIZE_JSON ? (p.path[SRC_SIMULATION] ? f_opt : NULL)
                                                               : (p.path[SRC_SIMULATION] ? f_sim : NULL);
            const char *name = c->name ? c->name : c->kind;
            if (!src) continue;
            if (!strcmp(c->kind, "beta-hs") && c->source < SRC_N && case_has_table(results, c->source)) {
                /* fairway chart beta-hs sweeps the speeds 5..12.5 kn; a stored table holds its own speeds only */
                cJSON *e = cJSON_CreateObject();
                cJSON_AddStringToObject(e, "kind", c->kind);
                cJSON_AddStringToObject(e, "name", name);
                cJSON_AddStringToObject(e, "section", c->section);
                cJSON_AddStringToObject(e, "skipped", "the chart sweeps the speeds 5-12.5 kn, which the case's transfer-function table may not cover");
                cJSON_AddItemToArray(cl, e);
                continue;
            }
            char svg[1024], png[1024];
            snprintf(svg, sizeof svg, "%s/%s.svg", wcharts, name);
            snprintf(png, sizeof png, "%s/%s.png", wcharts, name);
            char kcmax[32] = "", caption[512];
            snprintf(caption, sizeof caption, "%s", c->caption);
            if (c->zoom_beta) {
                const cJSON *u = cJSON_GetObjectItemCaseSensitive(results, "ukc");
                const cJSON *b = cJSON_GetObjectItemCaseSensitive(u, "ukc_required_m");
                const cJSON *k = cJSON_GetObjectItemCaseSensitive(u, "ukc_available_m");
                if (cJSON_IsNumber(b) && cJSON_IsNumber(k) && b->valuedouble > 0 && 3.0 * b->valuedouble < 2.0 * k->valuedouble) {
                    double m = ceil(300.0 * b->valuedouble) / 100.0;
                    snprintf(kcmax, sizeof kcmax, "%.2f", m);
                    snprintf(caption, sizeof caption, "%s, zoomed on beta: kc from 0 to %.2f m (the available clearance %.2f m is beyond)",
                             c->caption, m, k->valuedouble);
                }
            }
            const char *a1[8] = {"chart", c->kind, src, "-o", svg}, *a2[10] = {"chart", c->kind, src, "-o", png, "--scale", "2"};
            int n1 = 5, n2 = 7;
            if (kcmax[0]) { a1[n1++] = a2[n2++] = "--kc-max"; a1[n1++] = a2[n2++] = kcmax; }
            if (c->opt) a1[n1++] = a2[n2++] = c->opt;
            if ((rc = run(cmd_chart, n1, a1)) || (rc = run(cmd_chart, n2, a2))) goto fail;
            char *text = cli_read_file(svg, NULL);
            if (!text) { rc = EXIT_COMPUTE; goto fail; }
            const char *s = strstr(text, "<svg");
            cli_text_str(&figs, "<figure class=\"chart\" data-section=\"");
            rb_html(&figs, c->section);
            cli_text_str(&figs, "\" id=\"chart-");
            rb_html(&figs, name);
            cli_text_str(&figs, "\">");
            /* ids are per document: the clip path of each inline chart gets its own */
            char clip[96];
            snprintf(clip, sizeof clip, "fw-plot-%s", name);
            rb_replace(&figs, s ? s : text, "fw-plot", clip);
            cli_text_str(&figs, "<figcaption>");
            rb_html(&figs, caption);
            cli_text_str(&figs, " <a href=\"charts/");
            rb_html(&figs, name);
            cli_text_str(&figs, ".png\">PNG</a> <a href=\"charts/");
            rb_html(&figs, name);
            cli_text_str(&figs, ".svg\">SVG</a></figcaption></figure>\n");
            free(text);
            cJSON *e = cJSON_CreateObject();
            cJSON_AddStringToObject(e, "kind", c->kind);
            cJSON_AddStringToObject(e, "name", name);
            cJSON_AddStringToObject(e, "section", c->section);
            cJSON_AddStringToObject(e, "caption", caption);
            if (kcmax[0]) cJSON_AddNumberToObject(e, "kc_max_m", atof(kcmax));
            cJSON_AddStringToObject(e, "source", c->source < SRC_N ? src_key[c->source]
                                                 : c->source == SRC_OPTIMIZE_JSON ? "optimize" : "simulate");
            cJSON_AddItemToArray(cl, e);
        }
    }

    /* results.json, then the page with the same data inline */
    rjson = cJSON_Print(results);
    if (!rjson || figs.oom) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto fail; }
    {
        char *f = path_join(work, "results.json");
        rc = f ? write_text(f, rjson, strlen(rjson)) : EXIT_COMPUTE;
        free(f);
        if (rc) goto fail;
        char *compact = cJSON_PrintUnformatted(results);
        if (!compact) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto fail; }
        rc = build_page(&page, &p, compact, &figs, wasm, wasm_n);
        free(compact);
        if (rc) goto fail;
        f = path_join(work, "index.html");
        rc = f ? write_text(f, page.s, page.n) : EXIT_COMPUTE;
        free(f);
        if (rc) goto fail;
        f = path_join(work, ".fairway-report");
        rc = f ? write_text(f, "fairway report\n", 15) : EXIT_COMPUTE;
        free(f);
        if (rc) goto fail;
    }
    rm_tree(wdata);
    {
        char *mk = path_join(work, ".fairway-work");
        if (mk) unlink(mk);
        free(mk);
    }
    if (!p.embedded[SRC_TRANSIT] && !p.embedded[SRC_POLICY] && !p.embedded[SRC_GUIDELINE] && !p.embedded[SRC_SIMULATION])
        rmdir(winputs);
    if ((rc = install_dir(work, out))) goto fail;
    progress(quiet, "wrote %s/index.html, %s/results.json, %s/charts/", out, out, out);
    goto done;
fail:
    rm_tree(work);
done:
    free(work);
    free(wdata);
    free(wcharts);
    free(winputs);
    free(wasm);
    free(rjson);
    free(figs.s);
    free(page.s);
    cJSON_Delete(results);
    project_free(&p);
    return rc;
}
