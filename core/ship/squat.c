/* Squat: thesis Eq. 5.39 (Barrass) and the PIANC empirical formulae
 * (docs/squat.md gives sources and validity ranges). */
#include "fairway/squat.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const method_names[FW_SQUAT_METHOD_COUNT] = {
    "barrass", "barrass-1979", "barrass-open", "barrass-confined", "barrass-k", "huuska", "eryuzlu"};

const char *fw_squat_method_name(fw_squat_method m)
{
    return (unsigned)m < FW_SQUAT_METHOD_COUNT ? method_names[m] : "?";
}

int fw_squat_method_parse(const char *name, fw_squat_method *m, fw_error *err)
{
    if (name) {
        for (unsigned i = 0; i < FW_SQUAT_METHOD_COUNT; i++)
            if (strcmp(name, method_names[i]) == 0) {
                *m = (fw_squat_method)i;
                return FW_OK;
            }
        if (strcmp(name, "icorels") == 0) {
            *m = FW_SQUAT_HUUSKA;
            return FW_OK;
        }
    }
    return fw_error_set(err, FW_EINVAL, "squat.method",
                        "unknown squat method '%s' (barrass, barrass-1979, barrass-open, barrass-confined, "
                        "barrass-k, huuska, eryuzlu)",
                        name ? name : "(null)");
}

const char *fw_squat_where_name(fw_squat_where w)
{
    switch (w) {
    case FW_SQUAT_AT_BOW: return "bow";
    case FW_SQUAT_AT_STERN: return "stern";
    case FW_SQUAT_EVEN_KEEL: return "even keel";
    }
    return "?";
}

/* Published validity ranges (docs/squat.md). NaN = no bound. */
typedef struct squat_limits {
    double cb_lo, cb_hi, ht_lo, ht_hi, s_lo, s_hi, bt_lo, bt_hi, lb_lo, lb_hi;
    unsigned kinds; /* bit (1 << fw_channel_kind) for each kind the formula is meant for */
    const char *who;
} squat_limits;

#define KIND_BIT(k) (1u << (unsigned)(k))
#define ALL_KINDS (KIND_BIT(FW_CHANNEL_UNRESTRICTED) | KIND_BIT(FW_CHANNEL_RESTRICTED) | KIND_BIT(FW_CHANNEL_CANAL))

static const squat_limits limits[FW_SQUAT_METHOD_COUNT] = {
    /* Barrass: C_B 0.5-0.85, h/T 1.1-1.4, S 0.100-0.265 (Barrass 2004; PIANC 2014) */
    [FW_SQUAT_BARRASS] = {0.5, 0.85, 1.1, 1.4, 0.100, 0.265, NAN, NAN, NAN, NAN, ALL_KINDS, "Barrass"},
    [FW_SQUAT_BARRASS_1979] = {0.5, 0.85, 1.1, 1.4, 0.100, 0.265, NAN, NAN, NAN, NAN, ALL_KINDS, "Barrass"},
    [FW_SQUAT_BARRASS_OPEN] = {0.5, 0.85, 1.1, 1.4, NAN, NAN, NAN, NAN, NAN, NAN, KIND_BIT(FW_CHANNEL_UNRESTRICTED),
                               "Barrass open water"},
    [FW_SQUAT_BARRASS_CONFINED] = {0.5, 0.85, 1.1, 1.4, NAN, NAN, NAN, NAN, NAN, NAN,
                                   KIND_BIT(FW_CHANNEL_RESTRICTED) | KIND_BIT(FW_CHANNEL_CANAL),
                                   "Barrass confined channel"},
    [FW_SQUAT_BARRASS_K] = {0.5, 0.85, 1.1, 1.4, NAN, NAN, NAN, NAN, NAN, NAN, ALL_KINDS, "Barrass K"},
    /* Huuska/ICORELS: C_B 0.6-0.8, B/T 2.19-3.5, L/B 5.5-8.5, h/T 1.1-2.0 (PIANC 1997, 2014) */
    [FW_SQUAT_HUUSKA] = {0.6, 0.8, 1.1, 2.0, NAN, NAN, 2.19, 3.5, 5.5, 8.5, ALL_KINDS, "Huuska/ICORELS"},
    /* Eryuzlu et al. 1994: C_B >= 0.8, h/T 1.08-2.75 */
    [FW_SQUAT_ERYUZLU] = {0.8, NAN, 1.08, 2.75, NAN, NAN, NAN, NAN, NAN, NAN, ALL_KINDS, "Eryuzlu"},
};

/* Depth Froude number above which PIANC's formulae are not meant to be used. */
#define FNH_LIMIT 0.7

static void warn_add(fw_squat_result *r, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void warn_add(fw_squat_result *r, const char *fmt, ...)
{
    size_t used = strlen(r->warning);
    if (used + 1 >= sizeof r->warning) return;
    if (used > 0) {
        int k = snprintf(r->warning + used, sizeof r->warning - used, "; ");
        if (k < 0) return;
        used = strlen(r->warning);
        if (used + 1 >= sizeof r->warning) return;
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->warning + used, sizeof r->warning - used, fmt, ap);
    va_end(ap);
}

static int outside(double v, double lo, double hi)
{
    return (!isnan(lo) && v < lo) || (!isnan(hi) && v > hi);
}

static void check_range(fw_squat_result *r, unsigned flag, const char *what, double v, double lo, double hi,
                        const char *who)
{
    if (!outside(v, lo, hi)) return;
    r->flags |= flag;
    if (isnan(hi))
        warn_add(r, "%s = %.4g below %s's range (>= %g)", what, v, who, lo);
    else if (isnan(lo))
        warn_add(r, "%s = %.4g above %s's range (<= %g)", what, v, who, hi);
    else
        warn_add(r, "%s = %.4g outside %s's range %g-%g", what, v, who, lo, hi);
}

static int check_options(const fw_squat_options *o, fw_error *err)
{
    if ((unsigned)o->method >= FW_SQUAT_METHOD_COUNT)
        return fw_error_set(err, FW_EINVAL, "squat.method", "invalid squat method %d", (int)o->method);
    if (!(isfinite(o->huuska_cs) && o->huuska_cs >= 0.0))
        return fw_error_set(err, FW_EINVAL, "squat.huuska_cs", "must be > 0, or 0 for 2.4 (got %g)", o->huuska_cs);
    if (!(isfinite(o->huuska_k1) && (o->huuska_k1 == 0.0 || o->huuska_k1 >= 1.0)))
        return fw_error_set(err, FW_EINVAL, "squat.huuska_k1", "must be >= 1, or 0 for not given (got %g)",
                            o->huuska_k1);
    if (!(isfinite(o->gravity) && o->gravity >= 0.0))
        return fw_error_set(err, FW_EINVAL, "gravity", "must be > 0, or 0 for standard gravity (got %g)", o->gravity);
    return FW_OK;
}

int fw_squat(const fw_ship *ship, const fw_channel_segment *seg, double water_level_m, double speed_m_s,
             const fw_squat_options *opt, fw_squat_result *out, fw_error *err)
{
    static const fw_squat_options defaults = {FW_SQUAT_BARRASS, 0.0, 0.0, 0.0};
    const fw_squat_options *o = opt ? opt : &defaults;
    int rc;
    if ((rc = check_options(o, err))) return rc;
    if (!(isfinite(speed_m_s) && speed_m_s >= 0.0))
        return fw_error_set(err, FW_EINVAL, "speed_kn", "must be >= 0 and finite (got %g kn)", speed_m_s / FW_KNOT_M_S);
    fw_channel_section sec;
    if ((rc = fw_channel_section_at(seg, ship, water_level_m, &sec, err))) return rc;

    const double g = o->gravity > 0.0 ? o->gravity : FW_GRAVITY;
    const double h = sec.water_depth_m, T = ship->draft_m, B = ship->beam_m, L = ship->lpp_m;
    const double cb = ship->block_coefficient;
    if (T >= h)
        return fw_error_set(err, FW_EDOMAIN, "draft_m",
                            "no clearance left: draft %g m >= water depth %g m (%g m below datum + water level %g m)",
                            T, h, seg->depth_below_datum_m, water_level_m);
    if (sec.kind == FW_CHANNEL_CANAL && B >= sec.surface_width_m)
        return fw_error_set(err, FW_EDOMAIN, "beam_m", "the ship (%g m) is wider than the canal at the surface (%g m)",
                            B, sec.surface_width_m);
    const double as = fw_ship_midship_area(ship);
    const double s_barrass = as / sec.effective_area_m2;
    if (!(s_barrass < 1.0))
        return fw_error_set(err, FW_EDOMAIN, "bottom_width_m",
                            "the midship section (%g m^2) fills the channel section (%g m^2)", as,
                            sec.effective_area_m2);
    const double fnh = speed_m_s / sqrt(g * h);
    if (!(fnh < 1.0))
        return fw_error_set(err, FW_EDOMAIN, "speed_kn",
                            "depth Froude number %.4g >= 1 at %g kn in %g m of water: the squat formulae are for "
                            "subcritical speed only",
                            fnh, speed_m_s / FW_KNOT_M_S, h);

    fw_squat_result r;
    memset(&r, 0, sizeof r);
    r.fnh = fnh;
    r.h_over_t = h / T;
    r.water_depth_m = h;
    r.kind = sec.kind;
    r.method = o->method;
    r.factor = 1.0;
    r.blockage = s_barrass;
    const double vkn = speed_m_s / FW_KNOT_M_S;
    const squat_limits *lim = &limits[o->method];

    switch (o->method) {
    case FW_SQUAT_BARRASS:
        r.squat_m = cb * pow(s_barrass, 2.0 / 3.0) * pow(vkn, 2.08) / 30.0;
        break;
    case FW_SQUAT_BARRASS_1979:
        r.squat_m = cb * pow(s_barrass / (1.0 - s_barrass), 2.0 / 3.0) * pow(vkn, 2.08) / 30.0;
        break;
    case FW_SQUAT_BARRASS_OPEN:
        r.squat_m = cb * vkn * vkn / 100.0;
        break;
    case FW_SQUAT_BARRASS_CONFINED:
        r.squat_m = cb * vkn * vkn / 50.0;
        break;
    case FW_SQUAT_BARRASS_K: {
        double k = 5.74 * pow(s_barrass, 0.76);
        if (k < 1.0 || k > 2.0) {
            r.flags |= FW_SQUAT_K_CLIPPED;
            warn_add(&r, "Barrass K = 5.74 S^0.76 = %.4g for S = %.4g clipped to %g (S outside 0.100-0.265)", k,
                     s_barrass, k < 1.0 ? 1.0 : 2.0);
            k = k < 1.0 ? 1.0 : 2.0;
        }
        r.factor = k;
        r.squat_m = k * cb * vkn * vkn / 100.0;
        break;
    }
    case FW_SQUAT_HUUSKA: {
        double cs = o->huuska_cs > 0.0 ? o->huuska_cs : 2.4;
        double ks = 1.0;
        if (sec.kind != FW_CHANNEL_UNRESTRICTED) {
            double sh = as / sec.trapezoid_area_m2, s1 = sh;
            r.blockage = sh;
            if (sec.kind == FW_CHANNEL_RESTRICTED) {
                double k1 = o->huuska_k1;
                if (k1 == 0.0) {
                    k1 = 1.0;
                    r.flags |= FW_SQUAT_K1_ASSUMED;
                    warn_add(&r,
                             "Huuska K1 not given for the restricted channel (h_T/h = %.3g): K1 = 1, the trench "
                             "treated as a canal (upper bound)",
                             sec.trench_ratio);
                }
                s1 = sh / k1;
            }
            ks = 7.45 * s1 + 0.76;
            if (ks < 1.0) ks = 1.0;
        }
        r.factor = ks;
        double f2 = fnh * fnh;
        r.squat_m = cs * fw_ship_displacement_volume(ship) / (L * L) * f2 / sqrt(1.0 - f2) * ks;
        break;
    }
    case FW_SQUAT_ERYUZLU: {
        double kb = 1.0;
        if (sec.kind != FW_CHANNEL_UNRESTRICTED) {
            double wb = seg->bottom_width_m / B;
            if (wb < 9.61) kb = 3.1 / sqrt(wb);
        }
        r.factor = kb;
        r.squat_m = 0.298 * h * h / T * pow(speed_m_s / sqrt(g * T), 2.289) * pow(h / T, -2.972) * kb;
        break;
    }
    }

    /* where the maximum sinkage is: Barrass's rule on C_B; the others predict the bow */
    if (o->method <= FW_SQUAT_BARRASS_K)
        r.where = fabs(cb - 0.7) < 1e-9 ? FW_SQUAT_EVEN_KEEL : (cb > 0.7 ? FW_SQUAT_AT_BOW : FW_SQUAT_AT_STERN);
    else
        r.where = FW_SQUAT_AT_BOW;

    check_range(&r, FW_SQUAT_OUT_CB, "C_B", cb, lim->cb_lo, lim->cb_hi, lim->who);
    check_range(&r, FW_SQUAT_OUT_H_T, "h/T", r.h_over_t, lim->ht_lo, lim->ht_hi, lim->who);
    check_range(&r, FW_SQUAT_OUT_BLOCKAGE, "blockage S", r.blockage, lim->s_lo, lim->s_hi, lim->who);
    check_range(&r, FW_SQUAT_OUT_B_T, "B/T", B / T, lim->bt_lo, lim->bt_hi, lim->who);
    check_range(&r, FW_SQUAT_OUT_L_B, "L/B", L / B, lim->lb_lo, lim->lb_hi, lim->who);
    if (fnh > FNH_LIMIT) {
        r.flags |= FW_SQUAT_OUT_FNH;
        warn_add(&r, "Fnh = %.3g above %g, where the empirical squat formulae lose validity", fnh, FNH_LIMIT);
    }
    if (!(lim->kinds & KIND_BIT(sec.kind))) {
        r.flags |= FW_SQUAT_OUT_KIND;
        warn_add(&r, "%s is not meant for the channel kind %s", lim->who, fw_channel_kind_name(sec.kind));
    }
    r.valid = (r.flags & FW_SQUAT_RANGE_FLAGS) == 0;
    *out = r;
    return FW_OK;
}
