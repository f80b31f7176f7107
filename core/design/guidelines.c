/*
 * Deterministic channel width and depth after the design guidelines
 * (thesis Ch. 2.2, App. A). See fairway/guidelines.h and docs/guidelines.md.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guidelines_internal.h"

#define DEG (FW_PI / 180.0)

/* ------------------------------------------------------------ method names */

static const char *const method_names[FW_GL_NMETHODS] = {"pianc1997", "usace", "thoresen", "vietnam"};

const char *fw_gl_method_name(fw_gl_method m)
{
    if ((int)m < 0 || (int)m >= FW_GL_NMETHODS) return NULL;
    return method_names[m];
}

int fw_gl_method_parse(const char *name, fw_gl_method *m)
{
    for (int i = 0; name && i < FW_GL_NMETHODS; i++)
        if (strcmp(name, method_names[i]) == 0) {
            *m = (fw_gl_method)i;
            return FW_OK;
        }
    return FW_EINVAL;
}

/* ----------------------------------------------------------------- classes */

typedef struct class_names {
    int n;
    const char *names[6];
    const char *list;
} class_names;

static const class_names class_table[FW_GL_NKINDS] = {
    [FW_GL_KIND_CHANNEL] = {2, {"outer", "inner"}, "outer, inner"},
    [FW_GL_KIND_MANOEUVRABILITY] = {3, {"good", "moderate", "poor"}, "good, moderate, poor"},
    [FW_GL_KIND_AIDS] = {4,
                         {"excellent", "good", "moderate_infrequent_poor_visibility",
                          "moderate_frequent_poor_visibility"},
                         "excellent, good, moderate_infrequent_poor_visibility, moderate_frequent_poor_visibility"},
    [FW_GL_KIND_BOTTOM_SURFACE] = {3, {"smooth_soft", "smooth_or_sloping_hard", "rough_hard"},
                                   "smooth_soft, smooth_or_sloping_hard, rough_hard"},
    [FW_GL_KIND_CARGO_HAZARD] = {3, {"low", "medium", "high"}, "low, medium, high"},
    [FW_GL_KIND_BANK] = {2, {"sloping", "steep_hard"}, "sloping, steep_hard"},
    [FW_GL_KIND_TRAFFIC] = {3, {"light", "moderate", "heavy"}, "light, moderate, heavy"},
    [FW_GL_KIND_SHIP_TYPE] = {5, {"tanker", "general_cargo", "container", "bulk", "other"},
                              "tanker, general_cargo, container, bulk, other"},
    [FW_GL_KIND_PIANC_BOTTOM] = {3, {"soft_mud", "sand", "hard"}, "soft_mud, sand, hard"},
    [FW_GL_KIND_VN_SOIL] = {3, {"mud", "mixed", "hard"}, "mud, mixed, hard"},
    [FW_GL_KIND_VN_CHANNEL] = {2, {"dredged", "canal"}, "dredged, canal"},
    [FW_GL_KIND_DRAFT_CLASS] = {2, {"deep", "shallow"}, "deep, shallow"},
    [FW_GL_KIND_PICK] = {3, {"max", "mid", "min"}, "max, mid, min"},
};

int fw_gl_class_parse(fw_gl_class_kind kind, const char *name, int *value, fw_error *err)
{
    if ((int)kind < 0 || (int)kind >= FW_GL_NKINDS)
        return fw_error_set(err, FW_EINVAL, NULL, "invalid class kind %d", (int)kind);
    const class_names *c = &class_table[kind];
    for (int i = 0; name && i < c->n; i++)
        if (strcmp(name, c->names[i]) == 0) {
            *value = i;
            return FW_OK;
        }
    return fw_error_set(err, FW_EINVAL, NULL, "unknown class '%s' (expected one of: %s)", name ? name : "(null)",
                        c->list);
}

const char *fw_gl_class_name(fw_gl_class_kind kind, int value)
{
    if ((int)kind < 0 || (int)kind >= FW_GL_NKINDS) return NULL;
    if (value < 0 || value >= class_table[kind].n) return NULL;
    return class_table[kind].names[value];
}

const char *fw_gl_class_list(fw_gl_class_kind kind)
{
    if ((int)kind < 0 || (int)kind >= FW_GL_NKINDS) return NULL;
    return class_table[kind].list;
}

static int class_ok(fw_gl_class_kind kind, int v)
{
    return v >= 0 && v < class_table[kind].n;
}

/* ------------------------------------------------------------------ tables */

struct fw_gl_tables {
    double v[FW_GL_NTABLES][FW_GL_TABLE_MAX_ROWS][FW_GL_TABLE_MAX_COLS];
    unsigned char over[FW_GL_NTABLES][FW_GL_TABLE_MAX_ROWS][FW_GL_TABLE_MAX_COLS];
};

size_t fw_gl_table_count(void)
{
    return FW_GL_NTABLES;
}

const fw_gl_table_info *fw_gl_table_at(size_t i)
{
    return i < FW_GL_NTABLES ? &fw_gl_default_tables[i] : NULL;
}

int fw_gl_table_find(const char *id, const char *row, const char *col, size_t *ti, size_t *ri, size_t *ci,
                     fw_error *err)
{
    if (!id) return fw_error_set(err, FW_EINVAL, NULL, "no table name");
    for (size_t t = 0; t < FW_GL_NTABLES; t++) {
        const fw_gl_table_info *info = &fw_gl_default_tables[t];
        if (strcmp(info->id, id) != 0) continue;
        if (ti) *ti = t;
        if (row) {
            size_t r = 0;
            while (r < info->nrows && strcmp(info->rows[r], row) != 0) r++;
            if (r == info->nrows) {
                char list[512] = "";
                for (size_t k = 0; k < info->nrows; k++) {
                    if (k) strncat(list, ", ", sizeof list - strlen(list) - 1);
                    strncat(list, info->rows[k], sizeof list - strlen(list) - 1);
                }
                return fw_error_set(err, FW_EINVAL, NULL, "table %s has no row '%s' (rows: %s)", id, row, list);
            }
            if (ri) *ri = r;
        }
        if (col) {
            size_t c = 0;
            while (c < info->ncols && strcmp(info->cols[c], col) != 0) c++;
            if (c == info->ncols) {
                char list[256] = "";
                for (size_t k = 0; k < info->ncols; k++) {
                    if (k) strncat(list, ", ", sizeof list - strlen(list) - 1);
                    strncat(list, info->cols[k], sizeof list - strlen(list) - 1);
                }
                return fw_error_set(err, FW_EINVAL, NULL, "table %s has no column '%s' (columns: %s)", id, col,
                                    list);
            }
            if (ci) *ci = c;
        }
        return FW_OK;
    }
    return fw_error_set(err, FW_EINVAL, NULL, "unknown table '%s' (fairway guideline --tables lists them)", id);
}

void fw_gl_tables_reset(fw_gl_tables *t)
{
    if (!t) return;
    for (size_t i = 0; i < FW_GL_NTABLES; i++)
        for (size_t r = 0; r < FW_GL_TABLE_MAX_ROWS; r++)
            for (size_t c = 0; c < FW_GL_TABLE_MAX_COLS; c++) {
                const fw_gl_table_info *info = &fw_gl_default_tables[i];
                t->v[i][r][c] = (r < info->nrows && c < info->ncols) ? info->values[r][c] : NAN;
                t->over[i][r][c] = 0;
            }
}

fw_gl_tables *fw_gl_tables_new(void)
{
    fw_gl_tables *t = malloc(sizeof *t);
    if (t) fw_gl_tables_reset(t);
    return t;
}

fw_gl_tables *fw_gl_tables_copy(const fw_gl_tables *t)
{
    if (!t) return fw_gl_tables_new();
    fw_gl_tables *c = malloc(sizeof *c);
    if (c) memcpy(c, t, sizeof *c);
    return c;
}

void fw_gl_tables_free(fw_gl_tables *t)
{
    free(t);
}

double fw_gl_tables_get(const fw_gl_tables *t, size_t ti, size_t ri, size_t ci)
{
    if (ti >= FW_GL_NTABLES) return NAN;
    const fw_gl_table_info *info = &fw_gl_default_tables[ti];
    if (ri >= info->nrows || ci >= info->ncols) return NAN;
    return t ? t->v[ti][ri][ci] : info->values[ri][ci];
}

int fw_gl_tables_set(fw_gl_tables *t, const char *id, const char *row, const char *col, double value,
                     fw_error *err)
{
    size_t ti = 0, ri = 0, ci = 0;
    if (!t) return fw_error_set(err, FW_EINVAL, NULL, "no table set");
    if (!row || !col) return fw_error_set(err, FW_EINVAL, NULL, "a table cell needs a row and a column");
    int rc = fw_gl_table_find(id, row, col, &ti, &ri, &ci, err);
    if (rc) return rc;
    if (!isnan(value) && !(isfinite(value) && value >= 0.0))
        return fw_error_set(err, FW_EINVAL, NULL, "table %s, row %s, column %s: must be a finite number >= 0, got %g",
                            id, row, col, value);
    t->v[ti][ri][ci] = value;
    t->over[ti][ri][ci] = 1;
    return FW_OK;
}

int fw_gl_tables_is_overridden(const fw_gl_tables *t, size_t ti, size_t ri, size_t ci)
{
    if (!t || ti >= FW_GL_NTABLES || ri >= FW_GL_TABLE_MAX_ROWS || ci >= FW_GL_TABLE_MAX_COLS) return 0;
    return t->over[ti][ri][ci];
}

size_t fw_gl_tables_override_count(const fw_gl_tables *t)
{
    size_t n = 0;
    if (!t) return 0;
    for (size_t i = 0; i < FW_GL_NTABLES; i++)
        for (size_t r = 0; r < FW_GL_TABLE_MAX_ROWS; r++)
            for (size_t c = 0; c < FW_GL_TABLE_MAX_COLS; c++) n += t->over[i][r][c];
    return n;
}

/* ------------------------------------------------------------------- utils */

double fw_gl_rayleigh_ratio(double p)
{
    if (!(p > 0.0 && p < 1.0)) return NAN;
    return sqrt(-log(p) / 2.0);
}

double fw_gl_beaufort_upper_kn(int b)
{
    static const double upper[13] = {1, 3, 6, 10, 16, 21, 27, 33, 40, 47, 55, 63, 64};
    if (b < 0 || b > 12) return NAN;
    return upper[b];
}

void fw_gl_case_init(fw_gl_case *c)
{
    memset(c, 0, sizeof *c);
    c->ship.length_m = NAN;
    c->ship.beam_m = NAN;
    c->ship.draft_m = NAN;
    c->ship.speed_kn = NAN;
    c->ship.manoeuvrability = FW_GL_MANOEUVRABILITY_GOOD;
    c->ship.type = FW_GL_SHIP_GENERAL_CARGO;
    c->ship.dwt_t = NAN;
    c->channel.type = FW_GL_OUTER;
    c->channel.lanes = 1;
    c->channel.traffic = FW_GL_TRAFFIC_LIGHT;
    c->channel.depth_m = NAN;
    c->channel.bank_red = FW_GL_BANK_SLOPING;
    c->channel.bank_green = FW_GL_BANK_SLOPING;
    c->channel.bottom_surface = FW_GL_BOTTOM_SMOOTH_OR_SLOPING_HARD;
    c->channel.aids = FW_GL_AIDS_GOOD;
    c->channel.cargo_hazard = FW_GL_HAZARD_LOW;
    c->env.cross_wind_kn = 0.0;
    c->env.cross_wind_beaufort = -1;
    c->env.cross_current_kn = 0.0;
    c->env.longitudinal_current_kn = 0.0;
    c->env.hs_m = 0.0;
    c->width.usace_beams = NAN;
    c->width.thoresen_beams = NAN;
    c->width.vn_current_kn = NAN;
    c->width.vn_current_angle_deg = NAN;
    c->width.vn_wind_kn = NAN;
    c->width.vn_wind_angle_deg = NAN;
    c->width.vn_drift_distance_m = NAN;
    c->width.vn_bank_clearance_m = NAN;
    c->width.vn_maintenance_m = NAN;
    c->depth.squat_m = NAN;
    c->depth.tide_m = 0.0;
    c->depth.rao = NAN;
    c->depth.wave_response_m = NAN;
    c->depth.pianc_bottom = FW_GL_PIANC_SAND;
    c->depth.pianc_margin_m = NAN;
    c->depth.usace_other_m = NAN;
    c->depth.usace_draft_class = -1;
    c->depth.vn_soil = FW_GL_VN_SOIL_MIXED;
    c->depth.vn_channel = FW_GL_VN_DREDGED;
    c->depth.vn_squat_pick = FW_GL_PICK_MAX;
    c->depth.vn_h3_m = NAN;
    c->depth.vn_wave_angle_deg = NAN;
    c->depth.vn_siltation_m = NAN;
    c->depth.vn_heel_deg = NAN;
}

/* A given (non-NaN) value must be finite and >= lo (or > lo if strict). */
static int check_opt(double v, double lo, int strict, const char *field, const char *what, fw_error *err)
{
    if (isnan(v)) return FW_OK;
    if (!isfinite(v) || (strict ? !(v > lo) : !(v >= lo)))
        return fw_error_set(err, FW_EINVAL, field, "must be %s %g%s, got %g", strict ? "greater than" : "at least", lo,
                            what, v);
    return FW_OK;
}

static int check_req(double v, const char *field, const char *what, fw_error *err)
{
    if (isnan(v)) return fw_error_set(err, FW_EINVAL, field, "missing (expected %s)", what);
    if (!isfinite(v) || !(v > 0.0)) return fw_error_set(err, FW_EINVAL, field, "must be positive (%s), got %g", what, v);
    return FW_OK;
}

int fw_gl_case_check(const fw_gl_case *c, fw_error *err)
{
    int rc;
    if (!c) return fw_error_set(err, FW_EINVAL, NULL, "no case");
    if ((rc = check_req(c->ship.beam_m, "ship.beam_m", "the beam in metres", err))) return rc;
    if ((rc = check_req(c->ship.draft_m, "ship.draft_m", "the draft in metres", err))) return rc;
    if ((rc = check_req(c->ship.speed_kn, "ship.speed_kn", "the design speed in knots", err))) return rc;
    if ((rc = check_opt(c->ship.length_m, 0.0, 1, "ship.length_m", " m", err))) return rc;
    if ((rc = check_opt(c->ship.dwt_t, 0.0, 1, "ship.dwt_t", " t", err))) return rc;
    if (!isnan(c->ship.length_m) && c->ship.length_m < c->ship.beam_m)
        return fw_error_set(err, FW_EINVAL, "ship.length_m", "the length %g m is smaller than the beam %g m",
                            c->ship.length_m, c->ship.beam_m);
    if (!class_ok(FW_GL_KIND_MANOEUVRABILITY, c->ship.manoeuvrability))
        return fw_error_set(err, FW_EINVAL, "ship.manoeuvrability", "invalid class %d", c->ship.manoeuvrability);
    if (!class_ok(FW_GL_KIND_SHIP_TYPE, c->ship.type))
        return fw_error_set(err, FW_EINVAL, "ship.type", "invalid class %d", c->ship.type);
    if (!class_ok(FW_GL_KIND_CHANNEL, c->channel.type))
        return fw_error_set(err, FW_EINVAL, "channel.type", "invalid class %d", c->channel.type);
    if (c->channel.lanes != 1 && c->channel.lanes != 2)
        return fw_error_set(err, FW_EINVAL, "channel.lanes", "must be 1 (one-way) or 2 (two-way), got %d",
                            c->channel.lanes);
    if (!class_ok(FW_GL_KIND_TRAFFIC, c->channel.traffic))
        return fw_error_set(err, FW_EINVAL, "channel.traffic", "invalid class %d", c->channel.traffic);
    if (!class_ok(FW_GL_KIND_BANK, c->channel.bank_red))
        return fw_error_set(err, FW_EINVAL, "channel.bank_red", "invalid class %d", c->channel.bank_red);
    if (!class_ok(FW_GL_KIND_BANK, c->channel.bank_green))
        return fw_error_set(err, FW_EINVAL, "channel.bank_green", "invalid class %d", c->channel.bank_green);
    if (!class_ok(FW_GL_KIND_BOTTOM_SURFACE, c->channel.bottom_surface))
        return fw_error_set(err, FW_EINVAL, "channel.bottom_surface", "invalid class %d", c->channel.bottom_surface);
    if (!class_ok(FW_GL_KIND_AIDS, c->channel.aids))
        return fw_error_set(err, FW_EINVAL, "channel.aids", "invalid class %d", c->channel.aids);
    if (!class_ok(FW_GL_KIND_CARGO_HAZARD, c->channel.cargo_hazard))
        return fw_error_set(err, FW_EINVAL, "channel.cargo_hazard", "invalid class %d", c->channel.cargo_hazard);
    if ((rc = check_opt(c->channel.depth_m, 0.0, 1, "channel.depth_m", " m", err))) return rc;
    if (!isnan(c->channel.depth_m) && c->ship.draft_m > c->channel.depth_m)
        return fw_error_set(err, FW_EINVAL, "channel.depth_m", "the draft %g m is larger than the channel depth %g m",
                            c->ship.draft_m, c->channel.depth_m);
    if ((rc = check_opt(c->env.cross_wind_kn, 0.0, 0, "environment.cross_wind_kn", " kn", err))) return rc;
    if (c->env.cross_wind_beaufort < -1 || c->env.cross_wind_beaufort > 12)
        return fw_error_set(err, FW_EINVAL, "environment.cross_wind_beaufort", "must be a Beaufort number 0..12, got %d",
                            c->env.cross_wind_beaufort);
    if (c->env.cross_wind_beaufort < 0 && isnan(c->env.cross_wind_kn))
        return fw_error_set(err, FW_EINVAL, "environment.cross_wind_kn", "no cross wind given (knots or Beaufort)");
    if (isnan(c->env.cross_current_kn) || isnan(c->env.longitudinal_current_kn) || isnan(c->env.hs_m))
        return fw_error_set(err, FW_EINVAL, "environment", "the currents and hs_m must be numbers (0 if none)");
    if ((rc = check_opt(c->env.cross_current_kn, 0.0, 0, "environment.cross_current_kn", " kn", err))) return rc;
    if ((rc = check_opt(c->env.longitudinal_current_kn, 0.0, 0, "environment.longitudinal_current_kn", " kn", err)))
        return rc;
    if ((rc = check_opt(c->env.hs_m, 0.0, 0, "environment.hs_m", " m", err))) return rc;
    /* options */
    const fw_gl_width_opts *w = &c->width;
    if ((rc = check_opt(w->usace_beams, 0.0, 1, "width.usace.beams", " B", err))) return rc;
    if ((rc = check_opt(w->thoresen_beams, 0.0, 1, "width.thoresen.beams", " B", err))) return rc;
    if ((rc = check_opt(w->vn_current_kn, 0.0, 0, "width.vietnam.current_kn", " kn", err))) return rc;
    if ((rc = check_opt(w->vn_wind_kn, 0.0, 0, "width.vietnam.wind_kn", " kn", err))) return rc;
    if ((rc = check_opt(w->vn_drift_distance_m, 0.0, 0, "width.vietnam.drift_distance_m", " m", err))) return rc;
    if ((rc = check_opt(w->vn_bank_clearance_m, 0.0, 0, "width.vietnam.bank_clearance_m", " m", err))) return rc;
    if ((rc = check_opt(w->vn_maintenance_m, 0.0, 0, "width.vietnam.maintenance_m", " m", err))) return rc;
    if (!isnan(w->vn_current_angle_deg) && !(w->vn_current_angle_deg >= 0.0 && w->vn_current_angle_deg <= 180.0))
        return fw_error_set(err, FW_EINVAL, "width.vietnam.current_angle_deg", "must be in 0..180 deg, got %g",
                            w->vn_current_angle_deg);
    if (!isnan(w->vn_wind_angle_deg) && !(w->vn_wind_angle_deg >= 0.0 && w->vn_wind_angle_deg <= 180.0))
        return fw_error_set(err, FW_EINVAL, "width.vietnam.wind_angle_deg", "must be in 0..180 deg, got %g",
                            w->vn_wind_angle_deg);
    const fw_gl_depth_opts *d = &c->depth;
    if ((rc = check_opt(d->squat_m, 0.0, 0, "depth.squat_m", " m", err))) return rc;
    if (!isfinite(d->tide_m))
        return fw_error_set(err, FW_EINVAL, "depth.pianc1997.tide_m", "must be a finite number of metres");
    if ((rc = check_opt(d->rao, 0.0, 0, "depth.pianc1997.rao", "", err))) return rc;
    if ((rc = check_opt(d->wave_response_m, 0.0, 0, "depth.pianc1997.wave_response_m", " m", err))) return rc;
    if ((rc = check_opt(d->pianc_margin_m, 0.0, 0, "depth.pianc1997.margin_m", " m", err))) return rc;
    if ((rc = check_opt(d->usace_other_m, 0.0, 0, "depth.usace.other_m", " m", err))) return rc;
    if ((rc = check_opt(d->vn_h3_m, 0.0, 0, "depth.vietnam.h3_m", " m", err))) return rc;
    if ((rc = check_opt(d->vn_siltation_m, 0.0, 0, "depth.vietnam.siltation_m", " m", err))) return rc;
    if (!isnan(d->vn_heel_deg) && !(d->vn_heel_deg >= 0.0 && d->vn_heel_deg < 90.0))
        return fw_error_set(err, FW_EINVAL, "depth.vietnam.heel_deg", "must be in 0..90 deg, got %g", d->vn_heel_deg);
    if (!isnan(d->vn_wave_angle_deg) && !(d->vn_wave_angle_deg >= 0.0 && d->vn_wave_angle_deg <= 180.0))
        return fw_error_set(err, FW_EINVAL, "depth.vietnam.wave_angle_deg", "must be in 0..180 deg, got %g",
                            d->vn_wave_angle_deg);
    if (!class_ok(FW_GL_KIND_PIANC_BOTTOM, d->pianc_bottom))
        return fw_error_set(err, FW_EINVAL, "depth.pianc1997.bottom", "invalid class %d", d->pianc_bottom);
    if (d->usace_draft_class != -1 && !class_ok(FW_GL_KIND_DRAFT_CLASS, d->usace_draft_class))
        return fw_error_set(err, FW_EINVAL, "depth.usace.draft_class", "invalid class %d", d->usace_draft_class);
    if (!class_ok(FW_GL_KIND_VN_SOIL, d->vn_soil))
        return fw_error_set(err, FW_EINVAL, "depth.vietnam.soil", "invalid class %d", d->vn_soil);
    if (!class_ok(FW_GL_KIND_VN_CHANNEL, d->vn_channel))
        return fw_error_set(err, FW_EINVAL, "depth.vietnam.channel", "invalid class %d", d->vn_channel);
    if (!class_ok(FW_GL_KIND_PICK, d->vn_squat_pick))
        return fw_error_set(err, FW_EINVAL, "depth.vietnam.squat_pick", "invalid class %d", d->vn_squat_pick);
    return FW_OK;
}

/* ------------------------------------------------------- result building */

typedef struct ctx {
    const fw_gl_tables *t;
    const fw_gl_case *c;
    fw_gl_result *r;
    fw_error *err;
} ctx;

static void result_init(fw_gl_result *r, fw_gl_method m, int is_depth, double unit)
{
    memset(r, 0, sizeof *r);
    r->method = m;
    r->is_depth = is_depth;
    r->unit_m = unit;
    r->lumped_ratio = NAN;
    r->lumped_m = NAN;
}

static void vfmt(char *buf, size_t n, const char *fmt, va_list ap)
{
    vsnprintf(buf, n, fmt, ap);
}

/* snprintf that truncates silently (the texts are informative). */
static void sfmt(char *buf, size_t n, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static void sfmt(char *buf, size_t n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfmt(buf, n, fmt, ap);
    va_end(ap);
}

static void add_note(fw_gl_result *r, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void add_note(fw_gl_result *r, const char *fmt, ...)
{
    if (r->nnotes >= FW_GL_MAX_NOTES) return;
    va_list ap;
    va_start(ap, fmt);
    vfmt(r->notes[r->nnotes++], FW_GL_TEXT_MAX, fmt, ap);
    va_end(ap);
}

static fw_gl_item *add_item(fw_gl_result *r, const char *key, const char *name, double lo, double value,
                            double hi, const char *row)
{
    if (r->nitems >= FW_GL_MAX_ITEMS) return NULL; /* cannot happen: at most 13 items */
    fw_gl_item *it = &r->items[r->nitems++];
    sfmt(it->key, sizeof it->key, "%s", key);
    sfmt(it->name, sizeof it->name, "%s", name);
    it->value_m = value;
    it->min_m = lo;
    it->max_m = hi;
    it->is_range = lo != hi;
    it->per_unit = value / r->unit_m;
    sfmt(it->table_row, sizeof it->table_row, "%s", row);
    return it;
}

/* Cell of a table by names. Returns FW_OK with *v (NaN = not applicable), or
 * an internal error for a name that does not exist (a bug, caught by tests). */
static int cell(const ctx *x, const char *id, const char *row, const char *col, double *v, size_t *tio, size_t *rio)
{
    size_t ti, ri, ci;
    fw_error e = {0};
    if (fw_gl_table_find(id, row, col, &ti, &ri, &ci, &e) != FW_OK)
        return fw_error_set(x->err, FW_ERANGE, NULL, "internal: %s", e.message);
    *v = fw_gl_tables_get(x->t, ti, ri, ci);
    if (tio) *tio = ti;
    if (rio) *rio = ri;
    return FW_OK;
}

/* A table cell that must be applicable; its row text goes to `row_text`. */
static int need(const ctx *x, const char *id, const char *row, const char *col, const char *field, double *v,
                char *row_text, size_t nrow)
{
    size_t ti = 0, ri = 0;
    int rc = cell(x, id, row, col, v, &ti, &ri);
    if (rc) return rc;
    const fw_gl_table_info *info = &fw_gl_default_tables[ti];
    if (isnan(*v))
        return fw_error_set(x->err, FW_EDOMAIN, field, "%s gives no value for '%s'%s%s%s ('-': not applicable)",
                            info->title, info->row_labels[ri], info->ncols > 1 ? ", " : "",
                            info->ncols > 1 ? col : "",
                            (strcmp(col, "outer") == 0 || strcmp(col, "inner") == 0) ? " channel" : "");
    if (row_text) {
        if (info->ncols > 1 && strcmp(col, "outer") == 0)
            sfmt(row_text, nrow, "%s: %s, outer channel", info->title, info->row_labels[ri]);
        else if (info->ncols > 1 && strcmp(col, "inner") == 0)
            sfmt(row_text, nrow, "%s: %s, inner channel", info->title, info->row_labels[ri]);
        else
            sfmt(row_text, nrow, "%s: %s", info->title, info->row_labels[ri]);
    }
    return FW_OK;
}

/* The description of a row (the row key itself if unknown). */
static const char *row_label(const char *id, const char *row)
{
    size_t ti, ri;
    if (fw_gl_table_find(id, row, NULL, &ti, &ri, NULL, NULL) != FW_OK) return row;
    return fw_gl_default_tables[ti].row_labels[ri];
}

/* A class limit of pianc1997.class_limits (or another single-column table). */
static int limit(const ctx *x, const char *id, const char *row, double *v)
{
    int rc = cell(x, id, row, "value", v, NULL, NULL);
    if (rc) return rc;
    if (isnan(*v)) return fw_error_set(x->err, FW_EDOMAIN, NULL, "table %s, row %s is not applicable", id, row);
    return FW_OK;
}

static void finish(fw_gl_result *r)
{
    double s = 0.0, lo = 0.0, hi = 0.0;
    for (size_t i = 0; i < r->nitems; i++) {
        s += r->items[i].value_m;
        lo += r->items[i].min_m;
        hi += r->items[i].max_m;
    }
    if (r->is_depth) {
        r->total_m = r->unit_m + s;
        r->min_m = r->unit_m + lo;
        r->max_m = r->unit_m + hi;
    } else {
        r->total_m = s;
        r->min_m = lo;
        r->max_m = hi;
    }
    r->ratio = r->total_m / r->unit_m;
}

/* --------------------------------------------------------- interpolation */

/* Linear position of x on a monotone axis (ascending or descending) of n
 * points: indices i0, i1 and weight w of i1. x must lie inside the axis. */
static void axis_pos(const double *axis, size_t n, double x, size_t *i0, size_t *i1, double *w)
{
    int desc = n > 1 && axis[0] > axis[n - 1];
    for (size_t k = 0; k + 1 < n; k++) {
        double a = axis[k], b = axis[k + 1];
        double lo = desc ? b : a, hi = desc ? a : b;
        if (x >= lo && x <= hi) {
            *i0 = k;
            *i1 = k + 1;
            *w = (b == a) ? 0.0 : (x - a) / (b - a);
            return;
        }
    }
    *i0 = *i1 = 0;
    *w = 0.0;
}

static double axis_min(const double *axis, size_t n)
{
    double m = axis[0];
    for (size_t k = 1; k < n; k++) m = fmin(m, axis[k]);
    return m;
}

static double axis_max(const double *axis, size_t n)
{
    double m = axis[0];
    for (size_t k = 1; k < n; k++) m = fmax(m, axis[k]);
    return m;
}

/* Bilinear interpolation of table ti at (x on rows, y on columns), both
 * inside the axes. NaN if a cell used is not applicable. */
static double bilinear(const ctx *x, size_t ti, double xr, double yc)
{
    const fw_gl_table_info *info = &fw_gl_default_tables[ti];
    size_t r0, r1, c0, c1;
    double wr, wc;
    axis_pos(info->row_axis, info->nrows, xr, &r0, &r1, &wr);
    axis_pos(info->col_axis, info->ncols, yc, &c0, &c1, &wc);
    double v00 = fw_gl_tables_get(x->t, ti, r0, c0), v01 = fw_gl_tables_get(x->t, ti, r0, c1);
    double v10 = fw_gl_tables_get(x->t, ti, r1, c0), v11 = fw_gl_tables_get(x->t, ti, r1, c1);
    /* weights that are exactly zero must not propagate a NaN of an unused cell */
    double a = wc == 0.0 ? v00 : (wc == 1.0 ? v01 : (1.0 - wc) * v00 + wc * v01);
    double b = wc == 0.0 ? v10 : (wc == 1.0 ? v11 : (1.0 - wc) * v10 + wc * v11);
    return wr == 0.0 ? a : (wr == 1.0 ? b : (1.0 - wr) * a + wr * b);
}

/* Drift angle of Table 2.2 / 2.3: ratio below the smallest row scales
 * linearly to 0 at ratio 0; above the largest it is an error; the angle is
 * clamped to the columns (10..170 deg). */
static int drift_angle(const ctx *x, const char *id, double ratio, double angle, const char *field,
                       const char *what, double *alpha, int *clamped)
{
    size_t ti;
    int rc = fw_gl_table_find(id, NULL, NULL, &ti, NULL, NULL, NULL);
    if (rc) return fw_error_set(x->err, FW_ERANGE, NULL, "internal: no table %s", id);
    const fw_gl_table_info *info = &fw_gl_default_tables[ti];
    double rmin = axis_min(info->row_axis, info->nrows), rmax = axis_max(info->row_axis, info->nrows);
    double amin = axis_min(info->col_axis, info->ncols), amax = axis_max(info->col_axis, info->ncols);
    if (ratio > rmax)
        return fw_error_set(x->err, FW_EDOMAIN, field, "%s/ship speed ratio %.4g is beyond %s (largest %g)", what,
                            ratio, info->title, rmax);
    double a = angle;
    *clamped = 0;
    if (a < amin) { a = amin; *clamped = 1; }
    if (a > amax) { a = amax; *clamped = 1; }
    double v;
    if (ratio < rmin) v = bilinear(x, ti, rmin, a) * (ratio / rmin);
    else v = bilinear(x, ti, ratio, a);
    if (isnan(v))
        return fw_error_set(x->err, FW_EDOMAIN, field, "%s has a not-applicable cell at ratio %.4g, angle %g",
                            info->title, ratio, a);
    *alpha = v;
    return FW_OK;
}

/* ------------------------------------------------------------ PIANC width */

static const char *speed_class(const ctx *x, double v, int *rc)
{
    double mod, fast;
    if ((*rc = limit(x, "pianc1997.class_limits", "speed_moderate_above_kn", &mod))) return NULL;
    if ((*rc = limit(x, "pianc1997.class_limits", "speed_fast_above_kn", &fast))) return NULL;
    if (v > fast) return "fast";
    if (v > mod) return "moderate";
    return "slow";
}

static int pianc_width(const ctx *x)
{
    const fw_gl_case *c = x->c;
    fw_gl_result *r = x->r;
    const double B = c->ship.beam_m, T = c->ship.draft_m;
    const char *col = c->channel.type == FW_GL_OUTER ? "outer" : "inner";
    const double k = c->channel.lanes == 2 ? 2.0 : 1.0; /* Eq. 2.1 doubled for two lanes (PIANC 1997) */
    char rowname[64], text[FW_GL_TEXT_MAX], full[FW_GL_TEXT_MAX];
    double v, lim1, lim2, lim3, lim4;
    int rc = 0;

    const char *sp = speed_class(x, c->ship.speed_kn, &rc);
    if (rc) return rc;
    if (isnan(c->channel.depth_m))
        return fw_error_set(x->err, FW_EINVAL, "channel.depth_m",
                            "missing (the PIANC width needs the water depth for Table A.3 items 7 and 8)");

#define ITEM(KEY, NAME, TABLE, ROW, FIELD)                                                                           \
    do {                                                                                                             \
        if ((rc = need(x, TABLE, ROW, col, FIELD, &v, text, sizeof text))) return rc;                                \
        if (k == 2.0) sfmt(full, sizeof full, "2 x %s", text);                                                   \
        else sfmt(full, sizeof full, "%s", text);                                                                \
        add_item(r, KEY, NAME, k * v * B, k * v * B, k * v * B, full);                                               \
    } while (0)

    /* Table A.1 */
    {
        const char *m = fw_gl_class_name(FW_GL_KIND_MANOEUVRABILITY, c->ship.manoeuvrability);
        if ((rc = need(x, "pianc1997.basic_lane", m, "value", "ship.manoeuvrability", &v, text, sizeof text)))
            return rc;
        if (k == 2.0) sfmt(full, sizeof full, "2 x %s", text);
        else sfmt(full, sizeof full, "%s", text);
        add_item(r, "basic_lane", "basic manoeuvring lane", k * v * B, k * v * B, k * v * B, full);
    }
    /* Table A.3 (1) */
    if (c->ship.speed_kn < 5.0) add_note(r, "speed %.3g kn is below the slow class (5-8 kn) of Table A.3; taken as slow",
                                         c->ship.speed_kn);
    ITEM("speed", "vessel speed", "pianc1997.speed", sp, "ship.speed_kn");
    /* (2) cross wind */
    {
        const char *cls;
        const char *field;
        if (c->env.cross_wind_beaufort >= 0) {
            field = "environment.cross_wind_beaufort";
            if ((rc = limit(x, "pianc1997.class_limits", "wind_mild_max_beaufort", &lim1))) return rc;
            if ((rc = limit(x, "pianc1997.class_limits", "wind_moderate_max_beaufort", &lim2))) return rc;
            if ((rc = limit(x, "pianc1997.class_limits", "wind_severe_max_beaufort", &lim3))) return rc;
            double b = c->env.cross_wind_beaufort;
            if (b <= lim1) cls = "mild";
            else if (b <= lim2) cls = "moderate";
            else if (b <= lim3) cls = "severe";
            else
                return fw_error_set(x->err, FW_EDOMAIN, field,
                                    "Beaufort %d is beyond Table A.3 (2) (severe wind ends at Beaufort %g)",
                                    c->env.cross_wind_beaufort, lim3);
        } else {
            field = "environment.cross_wind_kn";
            if ((rc = limit(x, "pianc1997.class_limits", "wind_mild_max_kn", &lim1))) return rc;
            if ((rc = limit(x, "pianc1997.class_limits", "wind_moderate_max_kn", &lim2))) return rc;
            if ((rc = limit(x, "pianc1997.class_limits", "wind_severe_max_kn", &lim3))) return rc;
            double w = c->env.cross_wind_kn;
            if (w <= lim1) cls = "mild";
            else if (w <= lim2) cls = "moderate";
            else if (w <= lim3) cls = "severe";
            else
                return fw_error_set(x->err, FW_EDOMAIN, field,
                                    "%g kn is beyond Table A.3 (2) (severe wind ends at %g kn)", w, lim3);
        }
        sfmt(rowname, sizeof rowname, "%s.%s", cls, sp);
        ITEM("cross_wind", "cross wind", "pianc1997.cross_wind", rowname, strcmp(sp, "fast") == 0 ? "ship.speed_kn" : field);
    }
    /* (3) cross current */
    {
        const char *field = "environment.cross_current_kn", *cls;
        if ((rc = limit(x, "pianc1997.class_limits", "cross_current_negligible_below_kn", &lim1))) return rc;
        if ((rc = limit(x, "pianc1997.class_limits", "cross_current_low_max_kn", &lim2))) return rc;
        if ((rc = limit(x, "pianc1997.class_limits", "cross_current_moderate_max_kn", &lim3))) return rc;
        if ((rc = limit(x, "pianc1997.class_limits", "cross_current_strong_max_kn", &lim4))) return rc;
        double u = c->env.cross_current_kn;
        if (u < lim1) cls = "negligible";
        else if (u <= lim2) cls = "low";
        else if (u <= lim3) cls = "moderate";
        else if (u <= lim4) cls = "strong";
        else
            return fw_error_set(x->err, FW_EDOMAIN, field, "%g kn is beyond Table A.3 (3) (strong current ends at %g kn)",
                                u, lim4);
        sfmt(rowname, sizeof rowname, "%s.%s", cls, sp);
        ITEM("cross_current", "cross current", "pianc1997.cross_current", rowname,
             strcmp(cls, "strong") == 0 ? field : (strcmp(sp, "fast") == 0 ? "ship.speed_kn" : field));
    }
    /* (4) longitudinal current */
    {
        const char *cls;
        if ((rc = limit(x, "pianc1997.class_limits", "longitudinal_low_max_kn", &lim1))) return rc;
        if ((rc = limit(x, "pianc1997.class_limits", "longitudinal_moderate_max_kn", &lim2))) return rc;
        double u = c->env.longitudinal_current_kn;
        cls = u <= lim1 ? "low" : (u <= lim2 ? "moderate" : "strong");
        sfmt(rowname, sizeof rowname, "%s.%s", cls, sp);
        ITEM("longitudinal_current", "longitudinal current", "pianc1997.longitudinal_current", rowname,
             strcmp(sp, "fast") == 0 ? "ship.speed_kn" : "environment.longitudinal_current_kn");
    }
    /* (5) waves */
    {
        const char *cls;
        if ((rc = limit(x, "pianc1997.class_limits", "hs_low_max_m", &lim1))) return rc;
        if ((rc = limit(x, "pianc1997.class_limits", "hs_high_min_m", &lim2))) return rc;
        double h = c->env.hs_m;
        cls = h <= lim1 ? "low" : (h < lim2 ? "moderate" : "high");
        sfmt(rowname, sizeof rowname, "%s.%s", cls, sp);
        ITEM("waves", "waves", "pianc1997.waves", rowname, "environment.hs_m");
    }
    /* (6) aids to navigation */
    ITEM("aids", "aids to navigation", "pianc1997.aids", fw_gl_class_name(FW_GL_KIND_AIDS, c->channel.aids),
         "channel.aids");
    /* (7) bottom surface, (8) depth */
    {
        double deep, med;
        double ratio = c->channel.depth_m / T;
        if ((rc = limit(x, "pianc1997.class_limits", "depth_deep_min_ratio", &deep))) return rc;
        const char *bs = ratio >= deep ? "deep" : fw_gl_class_name(FW_GL_KIND_BOTTOM_SURFACE, c->channel.bottom_surface);
        ITEM("bottom_surface", "bottom surface", "pianc1997.bottom_surface", bs, "channel.bottom_surface");
        if ((rc = limit(x, "pianc1997.class_limits",
                        c->channel.type == FW_GL_OUTER ? "depth_outer_medium_min_ratio" : "depth_inner_medium_min_ratio",
                        &med)))
            return rc;
        const char *dc = ratio >= deep ? "deep" : (ratio >= med ? "medium" : "shallow");
        ITEM("depth", "depth of waterway", "pianc1997.depth", dc, "channel.depth_m");
        /* name the band of this channel type and the ratio that chose it */
        fw_gl_item *it = &r->items[r->nitems - 1];
        char band[64];
        if (ratio >= deep) sfmt(band, sizeof band, "depth >= %gT", deep);
        else if (ratio >= med) sfmt(band, sizeof band, "%gT <= depth < %gT", med, deep);
        else sfmt(band, sizeof band, "depth < %gT", med);
        sfmt(it->table_row, sizeof it->table_row, "%sTable A.3 (8): depth of waterway: %s, %s channel (d/T = %.3f)",
             k == 2.0 ? "2 x " : "", band, col, ratio);
    }
    /* (9) cargo hazard */
    ITEM("cargo_hazard", "cargo hazard", "pianc1997.cargo_hazard",
         fw_gl_class_name(FW_GL_KIND_CARGO_HAZARD, c->channel.cargo_hazard), "channel.cargo_hazard");
#undef ITEM
    /* Table A.2: bank clearance, red and green sides */
    {
        double vr, vg;
        char tr[FW_GL_TEXT_MAX], tg[FW_GL_TEXT_MAX];
        sfmt(rowname, sizeof rowname, "%s.%s", fw_gl_class_name(FW_GL_KIND_BANK, c->channel.bank_red), sp);
        if ((rc = need(x, "pianc1997.bank_clearance", rowname, col, "ship.speed_kn", &vr, tr, sizeof tr))) return rc;
        sfmt(rowname, sizeof rowname, "%s.%s", fw_gl_class_name(FW_GL_KIND_BANK, c->channel.bank_green), sp);
        if ((rc = need(x, "pianc1997.bank_clearance", rowname, col, "ship.speed_kn", &vg, tg, sizeof tg))) return rc;
        if (c->channel.bank_red == c->channel.bank_green) {
            sfmt(full, sizeof full, "2 x %s", tr);
        } else {
            char rn[64], gn[64];
            sfmt(rn, sizeof rn, "%s.%s", fw_gl_class_name(FW_GL_KIND_BANK, c->channel.bank_red), sp);
            sfmt(gn, sizeof gn, "%s.%s", fw_gl_class_name(FW_GL_KIND_BANK, c->channel.bank_green), sp);
            sfmt(full, sizeof full, "Table A.2: red side %s (%.2g B), green side %s (%.2g B), %s channel",
                 row_label("pianc1997.bank_clearance", rn), vr, row_label("pianc1997.bank_clearance", gn), vg, col);
        }
        add_item(r, "bank_clearance", "bank clearance (both sides)", (vr + vg) * B, (vr + vg) * B, (vr + vg) * B,
                 full);
    }
    /* Two-way: passing distance (speed) and encounter traffic density */
    if (c->channel.lanes == 2) {
        sfmt(rowname, sizeof rowname, "speed.%s", sp);
        if ((rc = need(x, "pianc1997.passing", rowname, col, "ship.speed_kn", &v, text, sizeof text))) return rc;
        add_item(r, "passing_distance", "passing distance", v * B, v * B, v * B, text);
        sfmt(rowname, sizeof rowname, "traffic.%s", fw_gl_class_name(FW_GL_KIND_TRAFFIC, c->channel.traffic));
        if ((rc = need(x, "pianc1997.passing", rowname, col, "channel.traffic", &v, text, sizeof text))) return rc;
        add_item(r, "traffic_density", "encounter traffic density", v * B, v * B, v * B, text);
    }
    finish(r);
    return FW_OK;
}

/* ----------------------------------------------------- USACE, Thoresen width */

static int range_pick(const ctx *x, double chosen, const char *field)
{
    fw_gl_result *r = x->r;
    finish(r);
    r->is_range = 1;
    if (!isnan(chosen)) {
        double lo = r->min_m / r->unit_m, hi = r->max_m / r->unit_m;
        if (chosen < lo - 1e-12 || chosen > hi + 1e-12)
            return fw_error_set(x->err, FW_EDOMAIN, field, "%g B is outside the method's range %.4g..%.4g B", chosen,
                                lo, hi);
        r->selected = 1;
        r->total_m = chosen * r->unit_m;
    } else {
        r->total_m = r->max_m; /* unselected: the conservative upper end */
    }
    r->ratio = r->total_m / r->unit_m;
    return FW_OK;
}

static int usace_width(const ctx *x)
{
    const double B = x->c->ship.beam_m;
    double lo, hi;
    char text[FW_GL_TEXT_MAX];
    int rc;
    if ((rc = need(x, "usace.width", "one_way", "min", "channel.lanes", &lo, text, sizeof text))) return rc;
    if ((rc = need(x, "usace.width", "one_way", "max", "channel.lanes", &hi, NULL, 0))) return rc;
    if (lo > hi) return fw_error_set(x->err, FW_EINVAL, "tables", "usace.width: min %g is above max %g", lo, hi);
    double val = isnan(x->c->width.usace_beams) ? hi : x->c->width.usace_beams;
    add_item(x->r, "channel_width", "one-way channel width", lo * B, val * B, hi * B, text);
    if ((rc = range_pick(x, x->c->width.usace_beams, "width.usace.beams"))) return rc;
    x->r->items[0].value_m = x->r->total_m;
    x->r->items[0].per_unit = x->r->ratio;
    return FW_OK;
}

static int thoresen_width(const ctx *x)
{
    const double B = x->c->ship.beam_m;
    static const char *const rows[3] = {"basic_lane", "cross_current", "bank_clearance"};
    static const char *const names[3] = {"manoeuvring lane", "cross current", "bank clearance (both sides)"};
    for (int i = 0; i < 3; i++) {
        double lo, hi;
        char text[FW_GL_TEXT_MAX];
        int rc;
        if (i == 1 && !(x->c->env.cross_current_kn > 0.0)) continue;
        if ((rc = need(x, "thoresen.width", rows[i], "min", "tables", &lo, text, sizeof text))) return rc;
        if ((rc = need(x, "thoresen.width", rows[i], "max", "tables", &hi, NULL, 0))) return rc;
        if (lo > hi) return fw_error_set(x->err, FW_EINVAL, "tables", "thoresen.width %s: min %g is above max %g",
                                         rows[i], lo, hi);
        add_item(x->r, rows[i], names[i], lo * B, hi * B, hi * B, text);
    }
    return range_pick(x, x->c->width.thoresen_beams, "width.thoresen.beams");
}

/* --------------------------------------------------------- Vietnam width */

static int vietnam_width(const ctx *x)
{
    const fw_gl_case *c = x->c;
    const fw_gl_width_opts *w = &c->width;
    fw_gl_result *r = x->r;
    const double B = c->ship.beam_m, L = c->ship.length_m, V = c->ship.speed_kn;
    char text[FW_GL_TEXT_MAX];
    int rc, cl1 = 0, cl2 = 0;

    if (isnan(L)) return fw_error_set(x->err, FW_EINVAL, "ship.length_m", "missing (Eq. 2.3 needs the overall length)");
    if (isnan(w->vn_bank_clearance_m))
        return fw_error_set(x->err, FW_EINVAL, "width.vietnam.bank_clearance_m",
                            "missing (C1 of Eq. 2.2 per side, in metres; the thesis gives no table for it)");
    if (isnan(w->vn_maintenance_m))
        return fw_error_set(x->err, FW_EINVAL, "width.vietnam.maintenance_m",
                            "missing (Delta B of Eq. 2.2, in metres; the thesis gives no table for it)");
    /* current: magnitude and incident angle */
    const double uc = c->env.cross_current_kn, ul = c->env.longitudinal_current_kn;
    double vc = isnan(w->vn_current_kn) ? hypot(uc, ul) : w->vn_current_kn;
    double ac = !isnan(w->vn_current_angle_deg) ? w->vn_current_angle_deg
                                                : (vc > 0.0 && isnan(w->vn_current_kn) ? atan2(uc, ul) / DEG : 90.0);
    const char *fc = isnan(w->vn_current_kn) ? "environment.cross_current_kn" : "width.vietnam.current_kn";
    double a1, a2;
    if ((rc = drift_angle(x, "vietnam.current_drift", vc / V, ac, fc, "current", &a1, &cl1))) return rc;
    /* wind */
    double vw;
    const char *fw = "width.vietnam.wind_kn";
    if (!isnan(w->vn_wind_kn)) vw = w->vn_wind_kn;
    else if (c->env.cross_wind_beaufort >= 0) {
        vw = fw_gl_beaufort_upper_kn(c->env.cross_wind_beaufort);
        fw = "environment.cross_wind_beaufort";
    } else {
        vw = c->env.cross_wind_kn;
        fw = "environment.cross_wind_kn";
    }
    double aw = isnan(w->vn_wind_angle_deg) ? 90.0 : w->vn_wind_angle_deg;
    if ((rc = drift_angle(x, "vietnam.wind_drift", vw / V, aw, fw, "wind", &a2, &cl2))) return rc;
    if (cl1) add_note(r, "current incident angle %g deg clamped to Table 2.2's columns 10..170 deg", ac);
    if (cl2) add_note(r, "wind incident angle %g deg clamped to Table 2.3's columns 10..170 deg", aw);
    double drift;
    if (!isnan(w->vn_drift_distance_m)) drift = w->vn_drift_distance_m;
    else if ((rc = limit(x, "vietnam.constants", "drift_distance_m", &drift))) return rc;

    const double a = (a1 + a2) * DEG;
    sfmt(text, sizeof text,
             "Eq. 2.3: Table 2.2 Vc/V = %.3f at %.0f deg -> a1 = %.2f deg; Table 2.3 Vw/V = %.2f at %.0f deg -> a2 = %.2f deg",
             vc / V, ac, a1, vw / V, aw, a2);
    add_item(r, "length_projection", "L sin(a1 + a2)", L * sin(a), L * sin(a), L * sin(a), text);
    sfmt(text, sizeof text, "Eq. 2.3: a1 + a2 = %.2f deg", a1 + a2);
    add_item(r, "beam_projection", "B cos(a1 + a2)", B * cos(a), B * cos(a), B * cos(a), text);
    add_item(r, "drift_distance", "drift distance t V_max sin a0", drift, drift, drift,
             isnan(w->vn_drift_distance_m) ? "Eq. 2.3: maximum drift distance, usually 3.0 m (vietnam.constants)"
                                           : "Eq. 2.3: drift distance given in the case");
    double c1 = w->vn_bank_clearance_m;
    add_item(r, "bank_clearance", "bank clearance 2 C1", 2.0 * c1, 2.0 * c1, 2.0 * c1, "Eq. 2.2: C1 given in the case");
    add_item(r, "maintenance", "maintenance dredging Delta B", w->vn_maintenance_m, w->vn_maintenance_m,
             w->vn_maintenance_m, "Eq. 2.2: Delta B given in the case");
    finish(r);
    return FW_OK;
}

int fw_gl_width(const fw_gl_tables *t, const fw_gl_case *c, fw_gl_method method, fw_gl_result *out, fw_error *err)
{
    int rc;
    if (!out) return fw_error_set(err, FW_EINVAL, NULL, "no result");
    if (!fw_gl_method_name(method)) return fw_error_set(err, FW_EINVAL, NULL, "invalid method %d", (int)method);
    if ((rc = fw_gl_case_check(c, err))) return rc;
    result_init(out, method, 0, c->ship.beam_m);
    ctx x = {t, c, out, err};
    if (method != FW_GL_PIANC1997 && c->channel.lanes != 1)
        return fw_error_set(err, FW_EDOMAIN, "channel.lanes", "the thesis gives the %s width for one-way channels only",
                            fw_gl_method_name(method));
    switch (method) {
    case FW_GL_PIANC1997: return pianc_width(&x);
    case FW_GL_USACE: return usace_width(&x);
    case FW_GL_THORESEN: return thoresen_width(&x);
    case FW_GL_VIETNAM: return vietnam_width(&x);
    }
    return FW_EINVAL;
}

/* ------------------------------------------------------------------ depths */

static int pianc_depth(const ctx *x)
{
    const fw_gl_case *c = x->c;
    const fw_gl_depth_opts *d = &c->depth;
    fw_gl_result *r = x->r;
    char text[FW_GL_TEXT_MAX];
    int rc;
    if (isnan(d->squat_m))
        return fw_error_set(x->err, FW_EINVAL, "depth.squat_m", "missing (S_max of Eq. 2.4, in metres)");
    add_item(r, "squat", "squat S_max", d->squat_m, d->squat_m, d->squat_m, "Eq. 2.4: maximum squat given in the case");
    double beta;
    if (!isnan(d->wave_response_m)) {
        beta = d->wave_response_m;
        sfmt(text, sizeof text, "Eq. 2.4: wave-induced motion given in the case");
    } else if (c->env.hs_m > 0.0) {
        if (isnan(d->rao))
            return fw_error_set(x->err, FW_EINVAL, "depth.pianc1997.rao",
                                "missing (combined heave/pitch/roll response per metre of Hs, for beta = rao Hs)");
        beta = d->rao * c->env.hs_m;
        sfmt(text, sizeof text, "Eq. 2.4: beta = rao x Hs = %.3g x %.3g m", d->rao, c->env.hs_m);
    } else {
        beta = 0.0;
        sfmt(text, sizeof text, "Eq. 2.4: no waves (Hs = 0)");
    }
    add_item(r, "wave_response", "wave-induced motion beta", beta, beta, beta, text);
    double ms;
    if (!isnan(d->pianc_margin_m)) {
        ms = d->pianc_margin_m;
        sfmt(text, sizeof text, "Eq. 2.4: safety margin given in the case");
    } else if ((rc = need(x, "pianc1997.depth_margin", fw_gl_class_name(FW_GL_KIND_PIANC_BOTTOM, d->pianc_bottom), "value",
                          "depth.pianc1997.bottom", &ms, text, sizeof text)))
        return rc;
    add_item(r, "safety_margin", "remaining safety margin m_s", ms, ms, ms, text);
    if (d->tide_m != 0.0)
        add_item(r, "tide", "tidal elevation -H_t", -d->tide_m, -d->tide_m, -d->tide_m,
                 "Eq. 2.4: tide above the reference level, subtracted");
    finish(r);
    /* lumped ratio */
    double hs_low, ratio;
    const char *row;
    if ((rc = limit(x, "pianc1997.class_limits", "hs_low_max_m", &hs_low))) return rc;
    if (c->channel.type == FW_GL_INNER) row = "sheltered";
    else if (c->env.hs_m <= hs_low) row = "waves_up_to_1m";
    else row = "higher_waves";
    if ((rc = need(x, "pianc1997.depth_ratio", row, "value", "environment.hs_m", &ratio, r->lumped_row,
                   sizeof r->lumped_row)))
        return rc;
    r->has_lumped = 1;
    r->lumped_ratio = ratio;
    r->lumped_m = ratio * c->ship.draft_m;
    return FW_OK;
}

static int usace_depth(const ctx *x)
{
    const fw_gl_case *c = x->c;
    const fw_gl_depth_opts *d = &c->depth;
    fw_gl_result *r = x->r;
    char text[FW_GL_TEXT_MAX], full[FW_GL_TEXT_MAX];
    double f, lim;
    int rc;
    if (isnan(d->squat_m)) return fw_error_set(x->err, FW_EINVAL, "depth.squat_m", "missing (the squat, in metres)");
    if (isnan(d->usace_other_m))
        return fw_error_set(x->err, FW_EINVAL, "depth.usace.other_m",
                            "missing (allowances for dredging, sounding errors, tidal correction..., in metres)");
    int cls = d->usace_draft_class;
    if (cls < 0) {
        if ((rc = limit(x, "usace.depth", "deep_draft_above_m", &lim))) return rc;
        cls = c->ship.draft_m > lim ? FW_GL_DRAFT_DEEP : FW_GL_DRAFT_SHALLOW;
    }
    if ((rc = need(x, "usace.depth", cls == FW_GL_DRAFT_DEEP ? "waves_deep_draft" : "waves_shallow_draft", "value",
                   "depth.usace.draft_class", &f, text, sizeof text)))
        return rc;
    sfmt(full, sizeof full, "%s: %.3g x Hs = %.3g x %.3g m", text, f, f, c->env.hs_m);
    add_item(r, "waves", "waves", f * c->env.hs_m, f * c->env.hs_m, f * c->env.hs_m, full);
    add_item(r, "squat", "squat", d->squat_m, d->squat_m, d->squat_m, "squat given in the case");
    add_item(r, "other", "other allowances", d->usace_other_m, d->usace_other_m, d->usace_other_m,
             "dredging, sounding errors, tidal correction... given in the case");
    finish(r);
    return FW_OK;
}

static int thoresen_depth(const ctx *x)
{
    const fw_gl_case *c = x->c;
    char text[FW_GL_TEXT_MAX];
    double f;
    int rc;
    if ((rc = need(x, "thoresen.depth", c->channel.type == FW_GL_OUTER ? "exposed" : "protected", "value",
                   "channel.type", &f, text, sizeof text)))
        return rc;
    double v = f * c->ship.draft_m;
    add_item(x->r, "clearance", "underkeel clearance", v, v, v, text);
    finish(x->r);
    return FW_OK;
}

static int vietnam_depth(const ctx *x)
{
    const fw_gl_case *c = x->c;
    const fw_gl_depth_opts *d = &c->depth;
    fw_gl_result *r = x->r;
    const double T = c->ship.draft_m, B = c->ship.beam_m, L = c->ship.length_m, V = c->ship.speed_kn;
    char text[FW_GL_TEXT_MAX], full[FW_GL_TEXT_MAX];
    double v;
    int rc;
    size_t ti = 0;

    if (isnan(L)) return fw_error_set(x->err, FW_EINVAL, "ship.length_m", "missing (Table A.5 needs the overall length)");
    /* Z1, Table A.4 */
    double f1;
    if ((rc = need(x, "vietnam.sailing", fw_gl_class_name(FW_GL_KIND_VN_SOIL, d->vn_soil), "value",
                   "depth.vietnam.soil", &f1, text, sizeof text)))
        return rc;
    const double z1 = f1 * T;
    /* Z0, Eq. A.1 */
    double heel;
    if (!isnan(d->vn_heel_deg)) {
        heel = d->vn_heel_deg;
        sfmt(full, sizeof full, "Eq. A.1: heel angle %.3g deg given in the case", heel);
    } else {
        const char *row;
        if (c->ship.type == FW_GL_SHIP_TANKER) row = "tanker";
        else {
            double dwt_lim;
            if (isnan(c->ship.dwt_t))
                return fw_error_set(x->err, FW_EINVAL, "ship.dwt_t",
                                    "missing (Eq. A.1 chooses the heel angle of a non-tanker by its deadweight)");
            if ((rc = limit(x, "vietnam.constants", "cargo_dwt_limit_t", &dwt_lim))) return rc;
            row = c->ship.dwt_t >= dwt_lim ? "cargo_large" : "cargo_small";
        }
        if ((rc = need(x, "vietnam.heel", row, "value", "ship.type", &heel, NULL, 0))) return rc;
        sfmt(full, sizeof full, "Eq. A.1: heel angle %.3g deg (vietnam.heel %s)", heel, row);
    }
    double z0 = 0.5 * B * sin(heel * DEG) - z1;
    if (z0 < 0.0) {
        size_t n = strlen(full);
        sfmt(full + n, sizeof full - n, "; B/2 sin a - Z1 = %.3g m < 0, taken as 0", z0);
        z0 = 0.0;
    }
    add_item(r, "unbalanced_loading", "unbalanced loading Z0", z0, z0, z0, full);
    add_item(r, "sailing", "sailing and steering Z1", z1, z1, z1, text);
    /* Z2, Table A.5 with K2 */
    {
        double h3 = isnan(d->vn_h3_m) ? fw_gl_rayleigh_ratio(0.03) * c->env.hs_m : d->vn_h3_m;
        const char *fh = isnan(d->vn_h3_m) ? "environment.hs_m" : "depth.vietnam.h3_m";
        if ((rc = fw_gl_table_find("vietnam.waves", NULL, NULL, &ti, NULL, NULL, NULL)))
            return fw_error_set(x->err, FW_ERANGE, NULL, "internal: no table vietnam.waves");
        const fw_gl_table_info *info = &fw_gl_default_tables[ti];
        double lmin = axis_min(info->row_axis, info->nrows), lmax = axis_max(info->row_axis, info->nrows);
        double hmin = axis_min(info->col_axis, info->ncols), hmax = axis_max(info->col_axis, info->ncols);
        if (L < lmin)
            return fw_error_set(x->err, FW_EDOMAIN, "ship.length_m", "%g m is shorter than Table A.5's shortest ship (%g m)",
                                L, lmin);
        if (h3 > hmax)
            return fw_error_set(x->err, FW_EDOMAIN, fh, "H_3%% = %.3g m is beyond Table A.5 (largest %g m)", h3, hmax);
        double Lc = L;
        if (L > lmax) {
            Lc = lmax;
            add_note(r, "ship length %g m beyond Table A.5: the %g m row is used (conservative)", L, lmax);
        }
        double z2t = h3 < hmin ? bilinear(x, ti, Lc, hmin) * (h3 / hmin) : bilinear(x, ti, Lc, h3);
        if (isnan(z2t))
            return fw_error_set(x->err, FW_EDOMAIN, fh, "Table A.5 has a not-applicable cell at L = %g m, H = %g m", Lc, h3);
        double ang = isnan(d->vn_wave_angle_deg) ? 180.0 : d->vn_wave_angle_deg;
        double phi = ang <= 90.0 ? ang : 180.0 - ang;
        size_t tk = 0;
        if ((rc = fw_gl_table_find("vietnam.wave_direction", NULL, NULL, &tk, NULL, NULL, NULL)))
            return fw_error_set(x->err, FW_ERANGE, NULL, "internal: no table vietnam.wave_direction");
        const fw_gl_table_info *ik = &fw_gl_default_tables[tk];
        size_t rk = 0;
        for (size_t i = 0; i < ik->nrows; i++)
            if (phi >= ik->row_axis[i]) rk = i;
        double k2 = fw_gl_tables_get(x->t, tk, rk, 0);
        if (!(k2 > 0.0))
            return fw_error_set(x->err, FW_EDOMAIN, "depth.vietnam.wave_angle_deg",
                                "the K2 factor for %g deg is not applicable or not positive", phi);
        double z2 = z2t / k2;
        sfmt(full, sizeof full, "Table A.5 at L = %.0f m, H_3%% = %.3g m%s: %.3g m / K2 %.2g (%s)", Lc, h3,
                 isnan(d->vn_h3_m) ? " (1.324 Hs)" : "", z2t, k2, ik->row_labels[rk]);
        add_item(r, "waves", "waves Z2", z2, z2, z2, full);
    }
    /* Z3, Table A.6 */
    {
        if ((rc = fw_gl_table_find("vietnam.squat", NULL, NULL, &ti, NULL, NULL, NULL)))
            return fw_error_set(x->err, FW_ERANGE, NULL, "internal: no table vietnam.squat");
        const fw_gl_table_info *info = &fw_gl_default_tables[ti];
        const size_t n = info->nrows;
        double vmin = info->row_axis[0], vmax = info->row_axis[n - 1] + 1.0; /* last row spans 11-12 kn */
        if (V > vmax)
            return fw_error_set(x->err, FW_EDOMAIN, "ship.speed_kn", "%g kn is beyond Table A.6 (up to %g kn)", V, vmax);
        double Vc = V;
        if (V < vmin) {
            Vc = vmin;
            add_note(r, "speed %g kn below Table A.6: the %g kn row is used (conservative)", V, vmin);
        }
        if (Vc > info->row_axis[n - 1]) Vc = info->row_axis[n - 1]; /* inside the 11-12 kn row */
        size_t r0, r1;
        double wr;
        axis_pos(info->row_axis, n, Vc, &r0, &r1, &wr);
        double lo, hi;
        const char *what;
        int canal = d->vn_channel == FW_GL_VN_CANAL;
        if (canal) {
            double a = fw_gl_tables_get(x->t, ti, r0, 2), b = fw_gl_tables_get(x->t, ti, r1, 2);
            lo = hi = wr == 0.0 ? a : (wr == 1.0 ? b : (1.0 - wr) * a + wr * b);
            what = "canal-type channel";
        } else {
            double a0 = fw_gl_tables_get(x->t, ti, r0, 0), b0 = fw_gl_tables_get(x->t, ti, r1, 0);
            double a1 = fw_gl_tables_get(x->t, ti, r0, 1), b1 = fw_gl_tables_get(x->t, ti, r1, 1);
            lo = wr == 0.0 ? a0 : (wr == 1.0 ? b0 : (1.0 - wr) * a0 + wr * b0);
            hi = wr == 0.0 ? a1 : (wr == 1.0 ? b1 : (1.0 - wr) * a1 + wr * b1);
            what = "dredged-type channel";
        }
        if (isnan(lo) || isnan(hi))
            return fw_error_set(x->err, FW_EDOMAIN, canal ? "depth.vietnam.channel" : "ship.speed_kn",
                                "Table A.6 gives no %s squat at %g kn ('-')", what, V);
        if (lo > hi) { double s = lo; lo = hi; hi = s; }
        double z3 = d->vn_squat_pick == FW_GL_PICK_MAX ? hi : (d->vn_squat_pick == FW_GL_PICK_MIN ? lo : 0.5 * (lo + hi));
        if (wr == 0.0 || wr == 1.0)
            sfmt(full, sizeof full, "Table A.6: %s, %s, %s", info->row_labels[wr == 0.0 ? r0 : r1], what,
                     lo == hi ? "single value" : fw_gl_class_name(FW_GL_KIND_PICK, d->vn_squat_pick));
        else
            sfmt(full, sizeof full, "Table A.6: %g kn between %s and %s, %s, %s", V, info->row_labels[r0],
                     info->row_labels[r1], what, lo == hi ? "single value" : fw_gl_class_name(FW_GL_KIND_PICK, d->vn_squat_pick));
        add_item(r, "squat", "squat Z3", lo, z3, hi, full);
        double dmin;
        if ((rc = limit(x, "vietnam.constants", "squat_min_depth_m", &dmin))) return rc;
        double depth = isnan(c->channel.depth_m) ? T : c->channel.depth_m;
        if (depth < dmin) add_note(r, "Table A.6 applies to water depths of at least %g m", dmin);
    }
    /* Z4 */
    {
        double z4, zmax;
        if (!isnan(d->vn_siltation_m)) {
            z4 = d->vn_siltation_m;
            sfmt(full, sizeof full, "App. A.2: siltation allowance given in the case");
        } else {
            if ((rc = limit(x, "vietnam.constants", "siltation_m", &z4))) return rc;
            sfmt(full, sizeof full, "App. A.2: usual siltation allowance (vietnam.constants)");
        }
        if ((rc = limit(x, "vietnam.constants", "siltation_max_m", &zmax))) return rc;
        if (z4 > zmax) add_note(r, "siltation allowance %g m exceeds the practice's maximum %g m", z4, zmax);
        add_item(r, "siltation", "siltation Z4", z4, z4, z4, full);
    }
    /* the squat item may be a range; the depth is a single value */
    finish(r);
    r->min_m = r->max_m = r->total_m;
    /* lumped ratio of Ch. 2.2.4 */
    if ((rc = need(x, "vietnam.depth_ratio", c->channel.type == FW_GL_OUTER ? "outer" : "inner", "value", "channel.type",
                   &v, r->lumped_row, sizeof r->lumped_row)))
        return rc;
    r->has_lumped = 1;
    r->lumped_ratio = v;
    r->lumped_m = v * T;
    return FW_OK;
}

int fw_gl_depth(const fw_gl_tables *t, const fw_gl_case *c, fw_gl_method method, fw_gl_result *out, fw_error *err)
{
    int rc;
    if (!out) return fw_error_set(err, FW_EINVAL, NULL, "no result");
    if (!fw_gl_method_name(method)) return fw_error_set(err, FW_EINVAL, NULL, "invalid method %d", (int)method);
    if ((rc = fw_gl_case_check(c, err))) return rc;
    result_init(out, method, 1, c->ship.draft_m);
    ctx x = {t, c, out, err};
    switch (method) {
    case FW_GL_PIANC1997: return pianc_depth(&x);
    case FW_GL_USACE: return usace_depth(&x);
    case FW_GL_THORESEN: return thoresen_depth(&x);
    case FW_GL_VIETNAM: return vietnam_depth(&x);
    }
    return FW_EINVAL;
}

int fw_gl_depth_figures(const fw_gl_tables *t, double lpp_m, double beam_m, double draft_m, double speed_kn,
                        int channel_type, double hs_m, double *pianc_ratio, double *usace_factor, fw_error *err)
{
    if (!pianc_ratio || !usace_factor) return fw_error_set(err, FW_EINVAL, NULL, "no result");
    *pianc_ratio = NAN;
    *usace_factor = NAN;
    fw_gl_case gc;
    fw_gl_case_init(&gc);
    gc.ship.length_m = lpp_m;
    gc.ship.beam_m = beam_m;
    gc.ship.draft_m = draft_m;
    gc.ship.speed_kn = speed_kn > 0.0 ? speed_kn : 1.0;
    gc.channel.type = channel_type;
    gc.env.cross_wind_kn = 0.0;
    gc.env.hs_m = hs_m;
    gc.depth.squat_m = 0.0;
    gc.depth.wave_response_m = 0.0;
    gc.depth.usace_other_m = 0.0;
    fw_gl_result *r = malloc(sizeof *r);
    if (!r) return fw_error_set(err, FW_ENOMEM, NULL, "guidelines: out of memory");
    int rc = fw_gl_depth(t, &gc, FW_GL_PIANC1997, r, err);
    if (rc == FW_OK) {
        *pianc_ratio = r->has_lumped ? r->lumped_ratio : NAN;
        rc = fw_gl_depth(t, &gc, FW_GL_USACE, r, err);
    }
    if (rc == FW_OK)
        for (size_t i = 0; i < r->nitems; i++)
            if (strcmp(r->items[i].key, "waves") == 0) *usace_factor = r->items[i].value_m / hs_m;
    free(r);
    return rc;
}
