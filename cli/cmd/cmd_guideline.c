/* fairway guideline CASE.json — channel width and depth by the design guidelines (thesis Ch. 2.2, App. A). */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/guidelines.h"
#include "cli.h"

static const char guideline_help[] =
    "usage: fairway guideline CASE.json [--format json|table] [-o FILE]\n"
    "       fairway guideline --tables [CASE.json] [--format json|table] [-o FILE]\n"
    "\n"
    "Width and depth of a straight approach channel by the design guidelines of\n"
    "thesis Ch. 2.2 and Appendix A, side by side and itemised (docs/guidelines.md):\n"
    "  pianc1997  width Eq. 2.1 with Tables A.1-A.3 (one- or two-way); depth Eq. 2.4\n"
    "             and the lumped depth/draft ratios 1.1 / 1.3 / 1.5\n"
    "  usace      width range 3.5-5.0 B; depth = draft + 1.2 Hs (0.5 Hs shallow\n"
    "             draft) + squat + other allowances\n"
    "  thoresen   width range 3.1-4.5 B; clearance 25% (exposed) / 15% (protected)\n"
    "  vietnam    width Eq. 2.2-2.3 with Tables 2.2-2.3; depth Eq. 2.5 with Tables\n"
    "             A.4-A.6 and Eq. A.1, and the lumped ratios 1.35 / 1.15\n"
    "Each allowance is given in metres and in beams (width) or as a fraction of the\n"
    "draft (depth), with the table row used.\n"
    "\n"
    "The case file has the objects ship, channel, environment, and width and/or\n"
    "depth (which quantities to compute, with the methods' own inputs), and an\n"
    "optional tables object that overrides table cells:\n"
    "  \"tables\": {\"pianc1997.cross_wind\": {\"moderate.slow\": {\"outer\": 0.6}}}\n"
    "(a warning names every overridden cell). See docs/guidelines.md for the fields.\n"
    "\n"
    "options:\n"
    "  --format F   json (default) or table (aligned text like thesis Tables 2.5, 2.6)\n"
    "  --tables     print the allowance tables (as overridden by CASE.json if given);\n"
    "               aligned text unless --format json\n"
    "  -o FILE      write to FILE (atomically) instead of stdout\n"
    "  -h, --help   this help\n";

/* ------------------------------------------------------------------ parse */

typedef struct gcase {
    fw_gl_case c;
    int want[2];           /* [0] width, [1] depth */
    int sel[2][FW_GL_NMETHODS];
    int explicit_sel[2];
} gcase;

static int get_class(const char *file, const cJSON *obj, const char *where, const char *key, fw_gl_class_kind kind,
                     int *out)
{
    const char *s = NULL;
    int rc = cli_get_string(file, obj, where, key, 0, &s);
    if (rc || !s) return rc;
    fw_error e = {0};
    if (fw_gl_class_parse(kind, s, out, &e) != FW_OK) {
        cli_error("%s: %s.%s: %s", file, where, key, e.message);
        return EXIT_USAGE;
    }
    return 0;
}

static int get_methods(const char *file, const cJSON *obj, const char *where, int *sel, int *explicit_sel)
{
    const cJSON *m = cJSON_GetObjectItemCaseSensitive(obj, "methods");
    for (int i = 0; i < FW_GL_NMETHODS; i++) sel[i] = 1;
    *explicit_sel = 0;
    if (!m) return 0;
    if (!cJSON_IsArray(m) || cJSON_GetArraySize(m) == 0) {
        cli_error("%s: %s.methods: expected a non-empty array of method names (pianc1997, usace, thoresen, vietnam)",
                  file, where);
        return EXIT_USAGE;
    }
    for (int i = 0; i < FW_GL_NMETHODS; i++) sel[i] = 0;
    int idx = 0;
    for (const cJSON *e = m->child; e; e = e->next, idx++) {
        fw_gl_method meth;
        if (!cJSON_IsString(e) || fw_gl_method_parse(e->valuestring, &meth) != FW_OK) {
            cli_error("%s: %s.methods[%d]: unknown method %s%s%s (expected pianc1997, usace, thoresen or vietnam)", file,
                      where, idx, cJSON_IsString(e) ? "'" : "", cJSON_IsString(e) ? e->valuestring : "(not a string)",
                      cJSON_IsString(e) ? "'" : "");
            return EXIT_USAGE;
        }
        if (sel[meth]) {
            cli_error("%s: %s.methods[%d]: '%s' is listed twice", file, where, idx, e->valuestring);
            return EXIT_USAGE;
        }
        sel[meth] = 1;
    }
    *explicit_sel = 1;
    return 0;
}

static int parse_ship(const char *file, const cJSON *root, fw_gl_ship *s)
{
    const cJSON *o = NULL;
    int rc = cli_get_object(file, root, "", "ship", 1, &o);
    if (rc) return rc;
    static const char *const keys[] = {"length_m", "beam_m", "draft_m", "speed_kn", "manoeuvrability", "type",
                                       "dwt_t", NULL};
    if ((rc = cli_check_keys(file, o, "ship", keys))) return rc;
    if ((rc = cli_get_number(file, o, "ship", "length_m", 0, &s->length_m, NULL))) return rc;
    if ((rc = cli_get_number(file, o, "ship", "beam_m", 1, &s->beam_m, NULL))) return rc;
    if ((rc = cli_get_number(file, o, "ship", "draft_m", 1, &s->draft_m, NULL))) return rc;
    if ((rc = cli_get_number(file, o, "ship", "speed_kn", 1, &s->speed_kn, NULL))) return rc;
    if ((rc = get_class(file, o, "ship", "manoeuvrability", FW_GL_KIND_MANOEUVRABILITY, &s->manoeuvrability))) return rc;
    if ((rc = get_class(file, o, "ship", "type", FW_GL_KIND_SHIP_TYPE, &s->type))) return rc;
    if ((rc = cli_get_number(file, o, "ship", "dwt_t", 0, &s->dwt_t, NULL))) return rc;
    return 0;
}

static int parse_channel(const char *file, const cJSON *root, fw_gl_channel *ch)
{
    const cJSON *o = NULL;
    int rc = cli_get_object(file, root, "", "channel", 1, &o);
    if (rc) return rc;
    static const char *const keys[] = {"type", "lanes", "traffic", "depth_m", "bank", "bank_red", "bank_green",
                                       "bottom_surface", "aids", "cargo_hazard", NULL};
    if ((rc = cli_check_keys(file, o, "channel", keys))) return rc;
    const char *t = NULL;
    if ((rc = cli_get_string(file, o, "channel", "type", 1, &t))) return rc;
    if ((rc = get_class(file, o, "channel", "type", FW_GL_KIND_CHANNEL, &ch->type))) return rc;
    size_t lanes = 1;
    int has = 0;
    if ((rc = cli_get_count(file, o, "channel", "lanes", 0, 1, 2, &lanes, &has))) return rc;
    ch->lanes = (int)lanes;
    if ((rc = get_class(file, o, "channel", "traffic", FW_GL_KIND_TRAFFIC, &ch->traffic))) return rc;
    if ((rc = cli_get_number(file, o, "channel", "depth_m", 0, &ch->depth_m, NULL))) return rc;
    int bank = -1;
    if ((rc = get_class(file, o, "channel", "bank", FW_GL_KIND_BANK, &bank))) return rc;
    if (bank >= 0) ch->bank_red = ch->bank_green = bank;
    if ((rc = get_class(file, o, "channel", "bank_red", FW_GL_KIND_BANK, &ch->bank_red))) return rc;
    if ((rc = get_class(file, o, "channel", "bank_green", FW_GL_KIND_BANK, &ch->bank_green))) return rc;
    if ((rc = get_class(file, o, "channel", "bottom_surface", FW_GL_KIND_BOTTOM_SURFACE, &ch->bottom_surface)))
        return rc;
    if ((rc = get_class(file, o, "channel", "aids", FW_GL_KIND_AIDS, &ch->aids))) return rc;
    if ((rc = get_class(file, o, "channel", "cargo_hazard", FW_GL_KIND_CARGO_HAZARD, &ch->cargo_hazard))) return rc;
    return 0;
}

static int parse_env(const char *file, const cJSON *root, fw_gl_env *e)
{
    const cJSON *o = NULL;
    int rc = cli_get_object(file, root, "", "environment", 0, &o);
    if (rc || !o) return rc;
    static const char *const keys[] = {"cross_wind_kn", "cross_wind_beaufort", "cross_current_kn",
                                       "longitudinal_current_kn", "hs_m", NULL};
    if ((rc = cli_check_keys(file, o, "environment", keys))) return rc;
    int has_kn = 0, has_bft = 0;
    if ((rc = cli_get_number(file, o, "environment", "cross_wind_kn", 0, &e->cross_wind_kn, &has_kn))) return rc;
    size_t b = 0;
    if ((rc = cli_get_count(file, o, "environment", "cross_wind_beaufort", 0, 0, 12, &b, &has_bft))) return rc;
    if (has_kn && has_bft) {
        cli_error("%s: environment.cross_wind_beaufort: give the cross wind in knots or in Beaufort, not both", file);
        return EXIT_USAGE;
    }
    if (has_bft) e->cross_wind_beaufort = (int)b;
    if ((rc = cli_get_number(file, o, "environment", "cross_current_kn", 0, &e->cross_current_kn, NULL))) return rc;
    if ((rc = cli_get_number(file, o, "environment", "longitudinal_current_kn", 0, &e->longitudinal_current_kn, NULL)))
        return rc;
    if ((rc = cli_get_number(file, o, "environment", "hs_m", 0, &e->hs_m, NULL))) return rc;
    return 0;
}

/* An optional sub-object `key` of obj whose keys must be in `allowed`. */
static int sub(const char *file, const cJSON *obj, const char *where, const char *key, const char *const *allowed,
               const cJSON **out, char *path, size_t npath)
{
    *out = NULL;
    snprintf(path, npath, "%s.%s", where, key);
    int rc = cli_get_object(file, obj, where, key, 0, out);
    if (rc || !*out) return rc;
    return cli_check_keys(file, *out, path, allowed);
}

static int parse_width(const char *file, const cJSON *root, gcase *g)
{
    const cJSON *o = NULL, *s = NULL;
    char p[64];
    int rc = cli_get_object(file, root, "", "width", 0, &o);
    if (rc || !o) return rc;
    g->want[0] = 1;
    static const char *const keys[] = {"methods", "usace", "thoresen", "vietnam", NULL};
    if ((rc = cli_check_keys(file, o, "width", keys))) return rc;
    if ((rc = get_methods(file, o, "width", g->sel[0], &g->explicit_sel[0]))) return rc;
    fw_gl_width_opts *w = &g->c.width;
    static const char *const ku[] = {"beams", NULL};
    if ((rc = sub(file, o, "width", "usace", ku, &s, p, sizeof p))) return rc;
    if (s && (rc = cli_get_number(file, s, p, "beams", 0, &w->usace_beams, NULL))) return rc;
    if ((rc = sub(file, o, "width", "thoresen", ku, &s, p, sizeof p))) return rc;
    if (s && (rc = cli_get_number(file, s, p, "beams", 0, &w->thoresen_beams, NULL))) return rc;
    static const char *const kv[] = {"current_kn", "current_angle_deg", "wind_kn", "wind_angle_deg",
                                     "drift_distance_m", "bank_clearance_m", "maintenance_m", NULL};
    if ((rc = sub(file, o, "width", "vietnam", kv, &s, p, sizeof p))) return rc;
    if (s) {
        if ((rc = cli_get_number(file, s, p, "current_kn", 0, &w->vn_current_kn, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "current_angle_deg", 0, &w->vn_current_angle_deg, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "wind_kn", 0, &w->vn_wind_kn, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "wind_angle_deg", 0, &w->vn_wind_angle_deg, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "drift_distance_m", 0, &w->vn_drift_distance_m, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "bank_clearance_m", 0, &w->vn_bank_clearance_m, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "maintenance_m", 0, &w->vn_maintenance_m, NULL))) return rc;
    }
    return 0;
}

static int parse_depth(const char *file, const cJSON *root, gcase *g)
{
    const cJSON *o = NULL, *s = NULL;
    char p[64];
    int rc = cli_get_object(file, root, "", "depth", 0, &o);
    if (rc || !o) return rc;
    g->want[1] = 1;
    static const char *const keys[] = {"methods", "squat_m", "pianc1997", "usace", "vietnam", NULL};
    if ((rc = cli_check_keys(file, o, "depth", keys))) return rc;
    if ((rc = get_methods(file, o, "depth", g->sel[1], &g->explicit_sel[1]))) return rc;
    fw_gl_depth_opts *d = &g->c.depth;
    if ((rc = cli_get_number(file, o, "depth", "squat_m", 0, &d->squat_m, NULL))) return rc;
    static const char *const kp[] = {"rao", "wave_response_m", "bottom", "margin_m", "tide_m", NULL};
    if ((rc = sub(file, o, "depth", "pianc1997", kp, &s, p, sizeof p))) return rc;
    if (s) {
        if ((rc = cli_get_number(file, s, p, "rao", 0, &d->rao, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "wave_response_m", 0, &d->wave_response_m, NULL))) return rc;
        if ((rc = get_class(file, s, p, "bottom", FW_GL_KIND_PIANC_BOTTOM, &d->pianc_bottom))) return rc;
        if ((rc = cli_get_number(file, s, p, "margin_m", 0, &d->pianc_margin_m, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "tide_m", 0, &d->tide_m, NULL))) return rc;
    }
    static const char *const ku[] = {"other_m", "draft_class", NULL};
    if ((rc = sub(file, o, "depth", "usace", ku, &s, p, sizeof p))) return rc;
    if (s) {
        if ((rc = cli_get_number(file, s, p, "other_m", 0, &d->usace_other_m, NULL))) return rc;
        if ((rc = get_class(file, s, p, "draft_class", FW_GL_KIND_DRAFT_CLASS, &d->usace_draft_class))) return rc;
    }
    static const char *const kv[] = {"soil", "channel", "squat_pick", "h3_m", "wave_angle_deg", "siltation_m",
                                     "heel_deg", NULL};
    if ((rc = sub(file, o, "depth", "vietnam", kv, &s, p, sizeof p))) return rc;
    if (s) {
        if ((rc = get_class(file, s, p, "soil", FW_GL_KIND_VN_SOIL, &d->vn_soil))) return rc;
        if ((rc = get_class(file, s, p, "channel", FW_GL_KIND_VN_CHANNEL, &d->vn_channel))) return rc;
        if ((rc = get_class(file, s, p, "squat_pick", FW_GL_KIND_PICK, &d->vn_squat_pick))) return rc;
        if ((rc = cli_get_number(file, s, p, "h3_m", 0, &d->vn_h3_m, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "wave_angle_deg", 0, &d->vn_wave_angle_deg, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "siltation_m", 0, &d->vn_siltation_m, NULL))) return rc;
        if ((rc = cli_get_number(file, s, p, "heel_deg", 0, &d->vn_heel_deg, NULL))) return rc;
    }
    return 0;
}

static int dup_key(const cJSON *obj, const cJSON *c)
{
    for (const cJSON *d = obj->child; d != c; d = d->next)
        if (strcmp(d->string, c->string) == 0) return 1;
    return 0;
}

/* tables: {ID: {ROW: {COL: number|null}}} */
static int parse_tables(const char *file, const cJSON *root, fw_gl_tables *t)
{
    const cJSON *o = NULL;
    int rc = cli_get_object(file, root, "", "tables", 0, &o);
    if (rc || !o) return rc;
    fw_error e = {0};
    for (const cJSON *tb = o->child; tb; tb = tb->next) {
        if (dup_key(o, tb)) { cli_error("%s: tables.%s: duplicate field", file, tb->string); return EXIT_USAGE; }
        if (fw_gl_table_find(tb->string, NULL, NULL, NULL, NULL, NULL, &e) != FW_OK) {
            cli_error("%s: tables.%s: %s", file, tb->string, e.message);
            return EXIT_USAGE;
        }
        if (!cJSON_IsObject(tb)) {
            cli_error("%s: tables.%s: expected an object of rows", file, tb->string);
            return EXIT_USAGE;
        }
        for (const cJSON *rw = tb->child; rw; rw = rw->next) {
            if (dup_key(tb, rw)) {
                cli_error("%s: tables.%s.%s: duplicate field", file, tb->string, rw->string);
                return EXIT_USAGE;
            }
            if (fw_gl_table_find(tb->string, rw->string, NULL, NULL, NULL, NULL, &e) != FW_OK) {
                cli_error("%s: tables.%s.%s: %s", file, tb->string, rw->string, e.message);
                return EXIT_USAGE;
            }
            if (!cJSON_IsObject(rw)) {
                cli_error("%s: tables.%s.%s: expected an object of columns", file, tb->string, rw->string);
                return EXIT_USAGE;
            }
            for (const cJSON *cl = rw->child; cl; cl = cl->next) {
                if (dup_key(rw, cl)) {
                    cli_error("%s: tables.%s.%s.%s: duplicate field", file, tb->string, rw->string, cl->string);
                    return EXIT_USAGE;
                }
                double v;
                if (cJSON_IsNull(cl)) v = NAN;
                else if (cJSON_IsNumber(cl) && isfinite(cl->valuedouble)) v = cl->valuedouble;
                else {
                    cli_error("%s: tables.%s.%s.%s: expected a number (or null for not applicable)", file, tb->string,
                              rw->string, cl->string);
                    return EXIT_USAGE;
                }
                if (fw_gl_tables_set(t, tb->string, rw->string, cl->string, v, &e) != FW_OK) {
                    cli_error("%s: tables.%s.%s.%s: %s", file, tb->string, rw->string, cl->string, e.message);
                    return EXIT_USAGE;
                }
            }
        }
    }
    return 0;
}

static int parse_case(const char *file, const cJSON *root, gcase *g, fw_gl_tables *t)
{
    static const char *const keys[] = {"description", "ship", "channel", "environment", "width", "depth", "tables",
                                       NULL};
    int rc;
    memset(g, 0, sizeof *g);
    fw_gl_case_init(&g->c);
    if ((rc = cli_check_keys(file, root, "", keys))) return rc;
    const char *desc = NULL;
    if ((rc = cli_get_string(file, root, "", "description", 0, &desc))) return rc;
    if ((rc = parse_ship(file, root, &g->c.ship))) return rc;
    if ((rc = parse_channel(file, root, &g->c.channel))) return rc;
    if ((rc = parse_env(file, root, &g->c.env))) return rc;
    if ((rc = parse_width(file, root, g))) return rc;
    if ((rc = parse_depth(file, root, g))) return rc;
    if (t && (rc = parse_tables(file, root, t))) return rc;
    return 0;
}

/* ---------------------------------------------------------------- output */

typedef struct outset {
    fw_gl_result res[2][FW_GL_NMETHODS];
    int have[2][FW_GL_NMETHODS];
    char warn[64][FW_GL_TEXT_MAX + 64];
    size_t nwarn;
} outset;

static void add_warning(outset *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void add_warning(outset *o, const char *fmt, ...)
{
    if (o->nwarn >= sizeof o->warn / sizeof o->warn[0]) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(o->warn[o->nwarn++], sizeof o->warn[0], fmt, ap);
    va_end(ap);
}

static void override_warnings(const fw_gl_tables *t, outset *o)
{
    for (size_t i = 0; i < fw_gl_table_count(); i++) {
        const fw_gl_table_info *info = fw_gl_table_at(i);
        for (size_t r = 0; r < info->nrows; r++)
            for (size_t c = 0; c < info->ncols; c++) {
                if (!fw_gl_tables_is_overridden(t, i, r, c)) continue;
                double v = fw_gl_tables_get(t, i, r, c), d = info->values[r][c];
                char vs[32], ds[32];
                if (isnan(v)) snprintf(vs, sizeof vs, "-"); else snprintf(vs, sizeof vs, "%g", v);
                if (isnan(d)) snprintf(ds, sizeof ds, "-"); else snprintf(ds, sizeof ds, "%g", d);
                add_warning(o, "table %s, row %s, column %s overridden: %s %s (default %s)", info->id, info->rows[r],
                            info->cols[c], vs, info->unit, ds);
            }
    }
}

static int add_item_json(cJSON *arr, const fw_gl_item *it, int is_depth, double unit)
{
    cJSON *o = cJSON_CreateObject();
    if (!o) return 1;
    cJSON_AddItemToArray(arr, o);
    int bad = 0;
    cJSON_AddStringToObject(o, "key", it->key);
    cJSON_AddStringToObject(o, "name", it->name);
    bad |= cli_add_number(o, "value_m", it->value_m);
    bad |= cli_add_number(o, is_depth ? "fraction" : "value_beams", it->per_unit);
    if (it->is_range) {
        bad |= cli_add_number(o, "min_m", it->min_m);
        bad |= cli_add_number(o, "max_m", it->max_m);
        bad |= cli_add_number(o, is_depth ? "min_fraction" : "min_beams", it->min_m / unit);
        bad |= cli_add_number(o, is_depth ? "max_fraction" : "max_beams", it->max_m / unit);
    }
    cJSON_AddStringToObject(o, "table_row", it->table_row);
    return bad;
}

static int add_result_json(cJSON *parent, const fw_gl_result *r)
{
    cJSON *o = cJSON_AddObjectToObject(parent, fw_gl_method_name(r->method));
    if (!o) return 1;
    int bad = 0;
    bad |= cli_add_number(o, "total_m", r->total_m);
    bad |= cli_add_number(o, "ratio", r->ratio);
    if (r->is_range) {
        cJSON *g = cJSON_AddObjectToObject(o, "range");
        bad |= !g;
        if (g) {
            bad |= cli_add_number(g, "min_m", r->min_m);
            bad |= cli_add_number(g, "max_m", r->max_m);
            bad |= cli_add_number(g, "min_ratio", r->min_m / r->unit_m);
            bad |= cli_add_number(g, "max_ratio", r->max_m / r->unit_m);
        }
        cJSON_AddBoolToObject(o, "selected", r->selected);
    }
    cJSON *items = cJSON_AddArrayToObject(o, "items");
    bad |= !items;
    for (size_t i = 0; items && i < r->nitems; i++) bad |= add_item_json(items, &r->items[i], r->is_depth, r->unit_m);
    if (r->has_lumped) {
        cJSON *l = cJSON_AddObjectToObject(o, "lumped");
        bad |= !l;
        if (l) {
            bad |= cli_add_number(l, "ratio", r->lumped_ratio);
            bad |= cli_add_number(l, "total_m", r->lumped_m);
            cJSON_AddStringToObject(l, "table_row", r->lumped_row);
        }
    }
    return bad;
}

static cJSON *build_json(const gcase *g, const outset *o, int *bad_)
{
    cJSON *root = cJSON_CreateObject();
    int bad = !root;
    for (int q = 0; root && q < 2; q++) {
        if (!g->want[q]) continue;
        cJSON *s = cJSON_AddObjectToObject(root, q ? "depth" : "width");
        bad |= !s;
        if (!s) break;
        if (q == 0) {
            bad |= cli_add_number(s, "lanes", g->c.channel.lanes);
            bad |= cli_add_number(s, "beam_m", g->c.ship.beam_m);
        } else {
            bad |= cli_add_number(s, "draft_m", g->c.ship.draft_m);
        }
        for (int m = 0; m < FW_GL_NMETHODS; m++)
            if (o->have[q][m]) bad |= add_result_json(s, &o->res[q][m]);
    }
    if (root) {
        cJSON *w = cJSON_AddArrayToObject(root, "warnings");
        for (size_t i = 0; w && i < o->nwarn; i++) cJSON_AddItemToArray(w, cJSON_CreateString(o->warn[i]));
    }
    *bad_ = bad;
    return root;
}

static int write_json(const char *out, const gcase *g, const outset *o)
{
    int bad = 0;
    cJSON *root = build_json(g, o, &bad);
    int rc = bad ? EXIT_COMPUTE : cli_write_json(out, root);
    if (bad) cli_error("out of memory building the result");
    cJSON_Delete(root);
    return rc;
}

/* Round half away from zero to `dec` decimals for display, so that values
 * like 1.15 x 13.5 = 15.524999... print as the decimal computation 15.53
 * does (the thesis's tables round that way). */
static double disp(double x, int dec)
{
    double s = pow(10.0, dec), y = x * s;
    y = y >= 0.0 ? floor(y + 0.5 + 1e-9) : -floor(-y + 0.5 + 1e-9);
    return y / s + 0.0;
}

/* Lines of the aligned tables are assembled here and written without trailing blanks. */
typedef struct line {
    char s[1024];
    size_t n;
} line;

static void line_add(line *l, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void line_add(line *l, const char *fmt, ...)
{
    if (l->n >= sizeof l->s - 1) return;
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(l->s + l->n, sizeof l->s - l->n, fmt, ap);
    va_end(ap);
    if (k > 0) l->n = l->n + (size_t)k < sizeof l->s ? l->n + (size_t)k : sizeof l->s - 1;
}

static void line_flush(cli_text *t, line *l)
{
    while (l->n > 0 && l->s[l->n - 1] == ' ') l->n--;
    l->s[l->n] = '\0';
    cli_text_printf(t, "%s\n", l->s);
    l->n = 0;
    l->s[0] = '\0';
}

/* "1.30 B", "1.60-2.00 B" */
static void fmt_beams(char *buf, size_t n, double lo, double v, double hi, int range, int selected)
{
    if (range && !selected) snprintf(buf, n, "%.2f-%.2f", disp(lo, 2), disp(hi, 2));
    else snprintf(buf, n, "%.2f", disp(v, 2));
}

static const char *const method_title[FW_GL_NMETHODS] = {"PIANC 1997", "USACE", "Thoresen", "Vietnam"};

static void text_width(cli_text *t, const gcase *g, const outset *o)
{
    const double B = g->c.ship.beam_m;
    /* union of item keys, in order of first appearance */
    const char *keys[64], *names[64];
    size_t nk = 0;
    for (int m = 0; m < FW_GL_NMETHODS; m++) {
        if (!o->have[0][m]) continue;
        const fw_gl_result *r = &o->res[0][m];
        for (size_t i = 0; i < r->nitems; i++) {
            size_t k = 0;
            while (k < nk && strcmp(keys[k], r->items[i].key) != 0) k++;
            if (k == nk && nk < 64) {
                keys[nk] = r->items[i].key;
                names[nk++] = r->items[i].name;
            }
        }
    }
    cli_text_printf(t, "Width of a %s straight channel, beam B = %.2f m (%s channel)\n",
                   g->c.channel.lanes == 2 ? "two-way" : "one-way", B,
                   fw_gl_class_name(FW_GL_KIND_CHANNEL, g->c.channel.type));
    line l = {.n = 0};
    line_add(&l, "%-36s", "allowance [B]");
    for (int m = 0; m < FW_GL_NMETHODS; m++)
        if (o->have[0][m]) line_add(&l, "  %-12s", method_title[m]);
    line_flush(t, &l);
    for (size_t k = 0; k < nk; k++) {
        line_add(&l, "%-36s", names[k]);
        for (int m = 0; m < FW_GL_NMETHODS; m++) {
            if (!o->have[0][m]) continue;
            const fw_gl_result *r = &o->res[0][m];
            char cellb[40] = "";
            for (size_t i = 0; i < r->nitems; i++)
                if (strcmp(r->items[i].key, keys[k]) == 0) {
                    const fw_gl_item *it = &r->items[i];
                    fmt_beams(cellb, sizeof cellb, it->min_m / B, it->value_m / B, it->max_m / B, it->is_range,
                              r->selected && r->nitems == 1);
                }
            line_add(&l, "  %-12s", cellb);
        }
        line_flush(t, &l);
    }
    for (int pass = 0; pass < 2; pass++) {
        line_add(&l, "%-36s", pass ? "total [m]" : "total [B]");
        for (int m = 0; m < FW_GL_NMETHODS; m++) {
            if (!o->have[0][m]) continue;
            const fw_gl_result *r = &o->res[0][m];
            char cellb[40];
            double u = pass ? 1.0 : B;
            fmt_beams(cellb, sizeof cellb, r->min_m / u, r->total_m / u, r->max_m / u, r->is_range, r->selected);
            line_add(&l, "  %-12s", cellb);
        }
        line_flush(t, &l);
    }
    for (int m = 0; m < FW_GL_NMETHODS; m++) {
        if (!o->have[0][m]) continue;
        const fw_gl_result *r = &o->res[0][m];
        cli_text_printf(t, "\n%s width, itemised%s:\n", method_title[m],
                       r->is_range ? (r->selected ? " (range; value chosen in the case)" : " (range; total = upper end)")
                                   : "");
        for (size_t i = 0; i < r->nitems; i++) {
            const fw_gl_item *it = &r->items[i];
            char mb[40], bb[40];
            if (it->is_range) {
                snprintf(mb, sizeof mb, "%.2f-%.2f m", disp(it->min_m, 2), disp(it->max_m, 2));
                snprintf(bb, sizeof bb, "%.2f-%.2f B", disp(it->min_m / B, 2), disp(it->max_m / B, 2));
            } else {
                snprintf(mb, sizeof mb, "%.2f m", disp(it->value_m, 2));
                snprintf(bb, sizeof bb, "%.2f B", disp(it->per_unit, 2));
            }
            cli_text_printf(t, "  %-34s %15s %12s  %s\n", it->name, mb, bb, it->table_row);
        }
    }
}

static void text_depth(cli_text *t, const gcase *g, const outset *o)
{
    const double T = g->c.ship.draft_m;
    cli_text_printf(t, "Depth, draft T = %.2f m (%s channel)\n", T, fw_gl_class_name(FW_GL_KIND_CHANNEL, g->c.channel.type));
    cli_text_printf(t, "%-36s  %18s  %11s\n", "method", "required depth [m]", "depth/draft");
    static const char *const eq[FW_GL_NMETHODS] = {" (Eq. 2.4)", "", "", " (Eq. 2.5)"};
    for (int m = 0; m < FW_GL_NMETHODS; m++) {
        if (!o->have[1][m]) continue;
        const fw_gl_result *r = &o->res[1][m];
        char name[64];
        snprintf(name, sizeof name, "%s%s", method_title[m], eq[m]);
        cli_text_printf(t, "%-36s  %18.2f  %11.2f\n", name, disp(r->total_m, 2), disp(r->ratio, 2));
        if (r->has_lumped) {
            snprintf(name, sizeof name, "%s, lumped ratio", method_title[m]);
            cli_text_printf(t, "%-36s  %18.2f  %11.2f\n", name, disp(r->lumped_m, 2), disp(r->lumped_ratio, 2));
        }
    }
    for (int m = 0; m < FW_GL_NMETHODS; m++) {
        if (!o->have[1][m]) continue;
        const fw_gl_result *r = &o->res[1][m];
        cli_text_printf(t, "\n%s depth, itemised (depth = draft + allowances):\n", method_title[m]);
        for (size_t i = 0; i < r->nitems; i++) {
            const fw_gl_item *it = &r->items[i];
            char mb[40], fb[40];
            snprintf(mb, sizeof mb, "%.3f m", disp(it->value_m, 3));
            snprintf(fb, sizeof fb, "%.4f T", disp(it->per_unit, 4));
            cli_text_printf(t, "  %-34s %10s %9s  %s\n", it->name, mb, fb, it->table_row);
        }
        if (r->has_lumped)
            cli_text_printf(t, "  %-34s %10.2f %9s  %s\n", "lumped depth/draft ratio", disp(r->lumped_ratio, 2), "",
                           r->lumped_row);
    }
}

static int write_text(const char *out, const gcase *g, const outset *o)
{
    cli_text t = {0};
    if (g->want[0]) text_width(&t, g, o);
    if (g->want[0] && g->want[1]) cli_text_printf(&t, "\n");
    if (g->want[1]) text_depth(&t, g, o);
    if (o->nwarn) {
        cli_text_printf(&t, "\nwarnings:\n");
        for (size_t i = 0; i < o->nwarn; i++) cli_text_printf(&t, "  %s\n", o->warn[i]);
    }
    int rc;
    if (t.oom) {
        cli_error("out of memory formatting the result");
        rc = EXIT_COMPUTE;
    } else {
        rc = cli_write_output(out, t.s ? t.s : "");
    }
    cli_text_free(&t);
    return rc;
}

/* ---------------------------------------------------------------- tables */

static int write_tables(const char *out, const fw_gl_tables *tab, int json)
{
    size_t nt = fw_gl_table_count();
    if (json) {
        cJSON *root = cJSON_CreateObject();
        cJSON *arr = root ? cJSON_AddArrayToObject(root, "tables") : NULL;
        int bad = !arr;
        for (size_t i = 0; arr && i < nt; i++) {
            const fw_gl_table_info *info = fw_gl_table_at(i);
            cJSON *o = cJSON_CreateObject();
            if (!o) { bad = 1; break; }
            cJSON_AddItemToArray(arr, o);
            cJSON_AddStringToObject(o, "id", info->id);
            cJSON_AddStringToObject(o, "title", info->title);
            cJSON_AddStringToObject(o, "unit", info->unit);
            cJSON_AddStringToObject(o, "source", info->source);
            cJSON *cols = cJSON_AddArrayToObject(o, "columns");
            for (size_t c = 0; cols && c < info->ncols; c++) cJSON_AddItemToArray(cols, cJSON_CreateString(info->cols[c]));
            cJSON *rows = cJSON_AddArrayToObject(o, "rows");
            for (size_t r = 0; rows && r < info->nrows; r++) {
                cJSON *ro = cJSON_CreateObject();
                if (!ro) { bad = 1; break; }
                cJSON_AddItemToArray(rows, ro);
                cJSON_AddStringToObject(ro, "key", info->rows[r]);
                cJSON_AddStringToObject(ro, "label", info->row_labels[r]);
                cJSON *vals = cJSON_AddArrayToObject(ro, "values");
                cJSON *ov = NULL;
                for (size_t c = 0; vals && c < info->ncols; c++) {
                    double v = fw_gl_tables_get(tab, i, r, c);
                    cJSON_AddItemToArray(vals, isnan(v) ? cJSON_CreateNull() : cJSON_CreateNumber(v));
                    if (fw_gl_tables_is_overridden(tab, i, r, c)) {
                        if (!ov) ov = cJSON_AddArrayToObject(ro, "overridden");
                        if (ov) cJSON_AddItemToArray(ov, cJSON_CreateString(info->cols[c]));
                    }
                }
            }
        }
        int rc = bad ? EXIT_COMPUTE : cli_write_json(out, root);
        if (bad) cli_error("out of memory building the tables");
        cJSON_Delete(root);
        return rc;
    }
    cli_text t = {0};
    for (size_t i = 0; i < nt; i++) {
        const fw_gl_table_info *info = fw_gl_table_at(i);
        size_t wrow = 4;
        for (size_t r = 0; r < info->nrows; r++) wrow = strlen(info->rows[r]) > wrow ? strlen(info->rows[r]) : wrow;
        cli_text_printf(&t, "%s%s: %s [%s]\n  source: %s\n", i ? "\n" : "", info->id, info->title, info->unit,
                       info->source);
        cli_text_printf(&t, "  %-*s", (int)wrow, "row");
        for (size_t c = 0; c < info->ncols; c++) cli_text_printf(&t, " %11s", info->cols[c]);
        cli_text_printf(&t, "  description\n");
        for (size_t r = 0; r < info->nrows; r++) {
            cli_text_printf(&t, "  %-*s", (int)wrow, info->rows[r]);
            for (size_t c = 0; c < info->ncols; c++) {
                double v = fw_gl_tables_get(tab, i, r, c);
                char cb[40];
                if (isnan(v)) snprintf(cb, sizeof cb, "-");
                else snprintf(cb, sizeof cb, "%g", v);
                if (fw_gl_tables_is_overridden(tab, i, r, c)) strncat(cb, "*", sizeof cb - strlen(cb) - 1);
                cli_text_printf(&t, " %11s", cb);
            }
            cli_text_printf(&t, "  %s\n", info->row_labels[r]);
        }
    }
    if (fw_gl_tables_override_count(tab)) cli_text_printf(&t, "\n* overridden by the case file\n");
    int rc;
    if (t.oom) {
        cli_error("out of memory formatting the tables");
        rc = EXIT_COMPUTE;
    } else {
        rc = cli_write_output(out, t.s ? t.s : "");
    }
    cli_text_free(&t);
    return rc;
}

/* ------------------------------------------------------------------ main */

static int compute(const char *in, gcase *g, outset *o, fw_gl_tables *tab);

int cmd_guideline(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int json = 1, tables = 0, format_given = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            fputs(guideline_help, stdout);
            return EXIT_OK;
        } else if (strcmp(a, "-o") == 0) {
            if (++i >= argc) { cli_error("-o: missing file name"); return EXIT_USAGE; }
            out = argv[i];
        } else if (strcmp(a, "--format") == 0) {
            if (++i >= argc) { cli_error("--format: missing value (json or table)"); return EXIT_USAGE; }
            if (strcmp(argv[i], "json") == 0) json = 1;
            else if (strcmp(argv[i], "table") == 0) json = 0;
            else { cli_error("--format: unknown format '%s' (expected json or table)", argv[i]); return EXIT_USAGE; }
            format_given = 1;
        } else if (strcmp(a, "--tables") == 0) {
            tables = 1;
        } else if (a[0] == '-' && a[1] != '\0') {
            cli_error("guideline: unknown option '%s' (see fairway guideline --help)", a);
            return EXIT_USAGE;
        } else if (!in) {
            in = a;
        } else {
            cli_error("guideline: more than one case file given ('%s')", a);
            return EXIT_USAGE;
        }
    }
    if (!in && !tables) { cli_error("guideline: missing CASE.json (see fairway guideline --help)"); return EXIT_USAGE; }

    fw_gl_tables *tab = fw_gl_tables_new();
    if (!tab) { cli_error("out of memory"); return EXIT_COMPUTE; }
    gcase *g = calloc(1, sizeof *g);
    outset *o = calloc(1, sizeof *o);
    int rc = 0;
    if (!g || !o) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
    if (in) {
        cJSON *root = cli_load_json(in);
        if (!root) { rc = EXIT_USAGE; goto done; }
        rc = parse_case(in, root, g, tab);
        cJSON_Delete(root);
        if (rc) goto done;
    }
    if (tables) {
        rc = write_tables(out, tab, format_given ? json : 0);
        goto done;
    }
    if ((rc = compute(in, g, o, tab))) goto done;
    rc = json ? write_json(out, g, o) : write_text(out, g, o);
done:
    free(o);
    free(g);
    fw_gl_tables_free(tab);
    return rc;
}

/* The methods selected by the parsed case g, into o (warnings printed). 0 or an exit status. */
static int compute(const char *in, gcase *g, outset *o, fw_gl_tables *tab)
{
    int rc = 0;
    if (!g->want[0] && !g->want[1]) {
        cli_error("%s: width: missing (give a width and/or a depth object; nothing to compute)", in);
        return EXIT_USAGE;
    }
    {
        fw_error err = {0};
        if (fw_gl_case_check(&g->c, &err) != FW_OK) return cli_core_error(in, "", &err);
    }
    override_warnings(tab, o);
    for (int q = 0; q < 2; q++) {
        if (!g->want[q]) continue;
        for (int m = 0; m < FW_GL_NMETHODS; m++) {
            if (!g->sel[q][m]) continue;
            if (q == 0 && m != FW_GL_PIANC1997 && g->c.channel.lanes == 2 && !g->explicit_sel[0]) {
                add_warning(o, "%s width skipped: the thesis gives it for one-way channels only",
                            fw_gl_method_name((fw_gl_method)m));
                continue;
            }
            fw_error err = {0};
            fw_gl_result *r = &o->res[q][m];
            int st = q ? fw_gl_depth(tab, &g->c, (fw_gl_method)m, r, &err)
                       : fw_gl_width(tab, &g->c, (fw_gl_method)m, r, &err);
            if (st != FW_OK) return cli_core_error(in, "", &err);
            o->have[q][m] = 1;
            for (size_t k = 0; k < r->nnotes; k++)
                add_warning(o, "%s %s: %s", fw_gl_method_name((fw_gl_method)m), q ? "depth" : "width", r->notes[k]);
        }
    }
    for (size_t k = 0; k < o->nwarn; k++) cli_warn("%s: %s", in, o->warn[k]);
    return rc;
}

int guideline_result_json(const char *in, cJSON **out)
{
    *out = NULL;
    fw_gl_tables *tab = fw_gl_tables_new();
    gcase *g = calloc(1, sizeof *g);
    outset *o = calloc(1, sizeof *o);
    int rc = 0;
    if (!tab || !g || !o) { cli_error("out of memory"); rc = EXIT_COMPUTE; }
    cJSON *root = rc ? NULL : cli_load_json(in);
    if (!rc && !root) rc = EXIT_USAGE;
    if (!rc) rc = parse_case(in, root, g, tab);
    cJSON_Delete(root);
    if (!rc) rc = compute(in, g, o, tab);
    if (!rc) {
        int bad = 0;
        *out = build_json(g, o, &bad);
        if (bad) { cJSON_Delete(*out); *out = NULL; cli_error("out of memory building the result"); rc = EXIT_COMPUTE; }
    }
    free(o);
    free(g);
    fw_gl_tables_free(tab);
    return rc;
}
