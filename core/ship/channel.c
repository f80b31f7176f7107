/* Ship particulars and channel geometry (docs/squat.md). */
#include "fairway/channel.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void fw_ship_init(fw_ship *ship)
{
    if (!ship) return;
    memset(ship, 0, sizeof *ship);
    ship->critical_point_x_m = NAN;
}

static int positive(double v)
{
    return isfinite(v) && v > 0.0;
}

int fw_ship_validate(const fw_ship *s, fw_error *err)
{
    if (!s) return fw_error_set(err, FW_EINVAL, "ship", "no ship given");
    if (!positive(s->lpp_m)) return fw_error_set(err, FW_EINVAL, "lpp_m", "must be > 0 (got %g)", s->lpp_m);
    if (!positive(s->beam_m)) return fw_error_set(err, FW_EINVAL, "beam_m", "must be > 0 (got %g)", s->beam_m);
    if (!positive(s->draft_m)) return fw_error_set(err, FW_EINVAL, "draft_m", "must be > 0 (got %g)", s->draft_m);
    if (s->beam_m >= s->lpp_m)
        return fw_error_set(err, FW_EINVAL, "beam_m", "must be smaller than lpp_m (%g >= %g)", s->beam_m, s->lpp_m);
    if (s->draft_m >= s->lpp_m)
        return fw_error_set(err, FW_EINVAL, "draft_m", "must be smaller than lpp_m (%g >= %g)", s->draft_m, s->lpp_m);
    double cb = s->block_coefficient;
    if (!(isfinite(cb) && cb > 0.3 && cb <= 1.0))
        return fw_error_set(err, FW_EINVAL, "block_coefficient", "must lie in (0.3, 1] (got %g)", cb);
    double cwp = s->waterplane_coefficient;
    if (cwp != 0.0 && !(isfinite(cwp) && cwp >= cb && cwp <= 1.0))
        return fw_error_set(err, FW_EINVAL, "waterplane_coefficient",
                            "must be 0 (not given) or lie in [block_coefficient, 1] = [%g, 1] (got %g)", cb, cwp);
    double cm = s->midship_coefficient;
    if (cm != 0.0 && !(isfinite(cm) && cm >= cb && cm <= 1.0))
        return fw_error_set(err, FW_EINVAL, "midship_coefficient",
                            "must be 0 (not given) or lie in [block_coefficient, 1] = [%g, 1] (got %g)", cb, cm);
    double x = s->critical_point_x_m;
    if (!isnan(x) && !(isfinite(x) && fabs(x) <= 0.5 * s->lpp_m))
        return fw_error_set(err, FW_EINVAL, "critical_point_x_m",
                            "must lie on the hull, |x| <= lpp_m / 2 = %g m from midships (got %g)", 0.5 * s->lpp_m,
                            x);
    return FW_OK;
}

double fw_ship_midship_coefficient(const fw_ship *s)
{
    return s->midship_coefficient > 0.0 ? s->midship_coefficient : FW_SHIP_DEFAULT_MIDSHIP_COEFFICIENT;
}

double fw_ship_midship_area(const fw_ship *s)
{
    return fw_ship_midship_coefficient(s) * s->beam_m * s->draft_m;
}

double fw_ship_displacement_volume(const fw_ship *s)
{
    return s->block_coefficient * s->lpp_m * s->beam_m * s->draft_m;
}

double fw_ship_critical_x(const fw_ship *s)
{
    return isnan(s->critical_point_x_m) ? -0.5 * s->lpp_m : s->critical_point_x_m;
}

double fw_ship_influence_width(const fw_ship *s)
{
    return 7.04 * pow(s->block_coefficient, -0.85) * s->beam_m;
}

const char *fw_channel_kind_name(fw_channel_kind kind)
{
    switch (kind) {
    case FW_CHANNEL_AUTO: return "auto";
    case FW_CHANNEL_UNRESTRICTED: return "unrestricted";
    case FW_CHANNEL_RESTRICTED: return "restricted";
    case FW_CHANNEL_CANAL: return "canal";
    }
    return "?";
}

int fw_channel_kind_parse(const char *name, fw_channel_kind *kind, fw_error *err)
{
    static const fw_channel_kind all[] = {FW_CHANNEL_AUTO, FW_CHANNEL_UNRESTRICTED, FW_CHANNEL_RESTRICTED,
                                          FW_CHANNEL_CANAL};
    if (name) {
        for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
            if (strcmp(name, fw_channel_kind_name(all[i])) == 0) {
                *kind = all[i];
                return FW_OK;
            }
        if (strcmp(name, "open") == 0) {
            *kind = FW_CHANNEL_UNRESTRICTED;
            return FW_OK;
        }
    }
    return fw_error_set(err, FW_EINVAL, "kind", "unknown channel kind '%s' (auto, unrestricted, restricted, canal)",
                        name ? name : "(null)");
}

static int kind_ok(fw_channel_kind k)
{
    return k == FW_CHANNEL_AUTO || k == FW_CHANNEL_UNRESTRICTED || k == FW_CHANNEL_RESTRICTED || k == FW_CHANNEL_CANAL;
}

/* Validate with field names prefixed by `prefix` ("" or "segments[i]."). */
static int segment_check(const fw_channel_segment *g, const char *prefix, fw_error *err)
{
    char field[FW_ERROR_FIELD_MAX];
#define SEG_FAIL(name, ...)                                         \
    do {                                                            \
        snprintf(field, sizeof field, "%s%s", prefix, name);        \
        return fw_error_set(err, FW_EINVAL, field, __VA_ARGS__);    \
    } while (0)
    if (!positive(g->length_m)) SEG_FAIL("length_m", "must be > 0 (got %g)", g->length_m);
    if (!positive(g->depth_below_datum_m)) SEG_FAIL("depth_below_datum_m", "must be > 0 (got %g)", g->depth_below_datum_m);
    if (!positive(g->bottom_width_m)) SEG_FAIL("bottom_width_m", "must be > 0 (got %g)", g->bottom_width_m);
    if (!(isfinite(g->side_slope) && g->side_slope >= 0.0))
        SEG_FAIL("side_slope", "must be >= 0 horizontal per vertical (got %g)", g->side_slope);
    if (!(isfinite(g->trench_height_m) && g->trench_height_m >= 0.0))
        SEG_FAIL("trench_height_m", "must be >= 0 (0 = banks above water; got %g)", g->trench_height_m);
    if (!kind_ok(g->kind)) SEG_FAIL("kind", "invalid channel kind %d", (int)g->kind);
#undef SEG_FAIL
    return FW_OK;
}

int fw_channel_segment_validate(const fw_channel_segment *seg, fw_error *err)
{
    if (!seg) return fw_error_set(err, FW_EINVAL, "segments", "no segment given");
    return segment_check(seg, "", err);
}

int fw_channel_validate(const fw_channel *ch, fw_error *err)
{
    if (!ch || !ch->segments || ch->count == 0)
        return fw_error_set(err, FW_EINVAL, "segments", "a channel needs at least one segment");
    for (size_t i = 0; i < ch->count; i++) {
        char prefix[32];
        snprintf(prefix, sizeof prefix, "segments[%zu].", i);
        int rc = segment_check(&ch->segments[i], prefix, err);
        if (rc) return rc;
    }
    return FW_OK;
}

double fw_channel_length(const fw_channel *ch)
{
    double sum = 0.0;
    if (!ch || !ch->segments) return 0.0;
    for (size_t i = 0; i < ch->count; i++) sum += ch->segments[i].length_m;
    return sum;
}

double fw_trapezoid_area(double h, double w, double n)
{
    return h * (w + n * h);
}

double fw_trapezoid_surface_width(double h, double w, double n)
{
    return w + 2.0 * n * h;
}

double fw_blockage(double as, double ac)
{
    return ac > 0.0 ? as / ac : NAN;
}

/* Does the segment's cut have submerged banks at water depth h? */
static int is_trench(const fw_channel_segment *g, double h)
{
    return g->trench_height_m > 0.0 && g->trench_height_m < h;
}

fw_channel_kind fw_channel_classify(const fw_channel_segment *g, const fw_ship *ship, double water_level_m)
{
    double h = g->depth_below_datum_m + water_level_m;
    double fb = fw_ship_influence_width(ship);
    if (is_trench(g, h))
        return g->bottom_width_m + 2.0 * g->side_slope * g->trench_height_m < fb ? FW_CHANNEL_RESTRICTED
                                                                                 : FW_CHANNEL_UNRESTRICTED;
    return fw_trapezoid_surface_width(h, g->bottom_width_m, g->side_slope) < fb ? FW_CHANNEL_CANAL
                                                                                : FW_CHANNEL_UNRESTRICTED;
}

/* Wetted area within |y| <= half of a symmetric section: bed at depth h for
 * |y| <= w/2, then banks rising 1 in n up to the overbank at depth `floor`
 * (0 when the banks emerge), which extends without limit. */
static double area_within(double h, double w, double n, double floor, double half)
{
    double a = 0.5 * w;
    if (half <= a) return 2.0 * half * h;
    double rest = half - a;           /* horizontal distance beyond the toe of the bank */
    double rise = h - floor;          /* height of the bank below the water */
    double run = n * rise;            /* its horizontal extent */
    double on_slope = rest < run ? rest : run;
    double area = a * h;
    if (on_slope > 0.0) area += on_slope * h - on_slope * on_slope / (2.0 * n);
    if (rest > on_slope) area += (rest - on_slope) * floor;
    return 2.0 * area;
}

int fw_channel_section_at(const fw_channel_segment *g, const fw_ship *ship, double water_level_m,
                          fw_channel_section *out, fw_error *err)
{
    int rc;
    if ((rc = fw_ship_validate(ship, err))) return rc;
    if ((rc = fw_channel_segment_validate(g, err))) return rc;
    if (!isfinite(water_level_m))
        return fw_error_set(err, FW_EINVAL, "water_level_m", "must be finite (got %g)", water_level_m);
    double h = g->depth_below_datum_m + water_level_m;
    if (!(h > 0.0))
        return fw_error_set(err, FW_EDOMAIN, "water_level_m",
                            "no water: depth below datum %g m + water level %g m = %g m", g->depth_below_datum_m,
                            water_level_m, h);
    fw_channel_section s;
    double w = g->bottom_width_m, n = g->side_slope;
    int trench = is_trench(g, h);
    s.water_depth_m = h;
    s.trapezoid_area_m2 = fw_trapezoid_area(h, w, n);
    s.surface_width_m = fw_trapezoid_surface_width(h, w, n);
    s.bank_top_width_m = trench ? w + 2.0 * n * g->trench_height_m : s.surface_width_m;
    s.trench_ratio = trench ? g->trench_height_m / h : 1.0;
    s.influence_width_m = fw_ship_influence_width(ship);
    s.kind = g->kind == FW_CHANNEL_AUTO ? fw_channel_classify(g, ship, water_level_m) : g->kind;
    if (g->kind == FW_CHANNEL_CANAL)
        s.effective_area_m2 = s.trapezoid_area_m2;
    else if (g->kind == FW_CHANNEL_UNRESTRICTED)
        s.effective_area_m2 = s.influence_width_m * h;
    else
        s.effective_area_m2 = area_within(h, w, n, trench ? h - g->trench_height_m : 0.0, 0.5 * s.influence_width_m);
    *out = s;
    return FW_OK;
}
