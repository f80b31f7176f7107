/*
 * guidelines_pianc.c — channel width (Eq. 2.1, Tables A.1-A.3, two lanes) and depth (Eq. 2.4 and
 * the lumped depth/draft ratio) after PIANC 1997 (thesis Ch. 2.2, App. A; docs/guidelines.md).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guidelines_internal.h"

/* ------------------------------------------------------------ PIANC width */

static const char *speed_class(const gl_ctx *x, double v, int *rc)
{
    double mod, fast;
    if ((*rc = gl_limit(x, "pianc1997.class_limits", "speed_moderate_above_kn", &mod))) return NULL;
    if ((*rc = gl_limit(x, "pianc1997.class_limits", "speed_fast_above_kn", &fast))) return NULL;
    if (v > fast) return "fast";
    if (v > mod) return "moderate";
    return "slow";
}

/* Table A.3 (2): the class of the cross wind (mild, moderate, severe), by Beaufort number when given,
 * else in knots; *field is the case field it came from. */
static int wind_class(const gl_ctx *x, const char **cls, const char **field)
{
    const fw_gl_case *c = x->c;
    double lim1, lim2, lim3;
    int rc;
    if (c->env.cross_wind_beaufort >= 0) {
        *field = "environment.cross_wind_beaufort";
        if ((rc = gl_limit(x, "pianc1997.class_limits", "wind_mild_max_beaufort", &lim1))) return rc;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "wind_moderate_max_beaufort", &lim2))) return rc;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "wind_severe_max_beaufort", &lim3))) return rc;
        double b = c->env.cross_wind_beaufort;
        if (b <= lim1) *cls = "mild";
        else if (b <= lim2) *cls = "moderate";
        else if (b <= lim3) *cls = "severe";
        else
            return fw_error_set(x->err, FW_EDOMAIN, *field,
                                "Beaufort %d is beyond Table A.3 (2) (severe wind ends at Beaufort %g)",
                                c->env.cross_wind_beaufort, lim3);
    } else {
        *field = "environment.cross_wind_kn";
        if ((rc = gl_limit(x, "pianc1997.class_limits", "wind_mild_max_kn", &lim1))) return rc;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "wind_moderate_max_kn", &lim2))) return rc;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "wind_severe_max_kn", &lim3))) return rc;
        double w = c->env.cross_wind_kn;
        if (w <= lim1) *cls = "mild";
        else if (w <= lim2) *cls = "moderate";
        else if (w <= lim3) *cls = "severe";
        else
            return fw_error_set(x->err, FW_EDOMAIN, *field,
                                "%g kn is beyond Table A.3 (2) (severe wind ends at %g kn)", w, lim3);
    }
    return FW_OK;
}

/* Table A.3 (3): the class of the cross current (negligible, low, moderate, strong). */
static int cross_current_class(const gl_ctx *x, const char *field, const char **cls)
{
    double lim1, lim2, lim3, lim4;
    int rc;
    if ((rc = gl_limit(x, "pianc1997.class_limits", "cross_current_negligible_below_kn", &lim1))) return rc;
    if ((rc = gl_limit(x, "pianc1997.class_limits", "cross_current_low_max_kn", &lim2))) return rc;
    if ((rc = gl_limit(x, "pianc1997.class_limits", "cross_current_moderate_max_kn", &lim3))) return rc;
    if ((rc = gl_limit(x, "pianc1997.class_limits", "cross_current_strong_max_kn", &lim4))) return rc;
    double u = x->c->env.cross_current_kn;
    if (u < lim1) *cls = "negligible";
    else if (u <= lim2) *cls = "low";
    else if (u <= lim3) *cls = "moderate";
    else if (u <= lim4) *cls = "strong";
    else
        return fw_error_set(x->err, FW_EDOMAIN, field, "%g kn is beyond Table A.3 (3) (strong current ends at %g kn)",
                            u, lim4);
    return FW_OK;
}

/* Table A.2: the bank clearance, red and green sides, one item. */
static int bank_clearance(const gl_ctx *x, const char *sp, const char *col)
{
    const fw_gl_case *c = x->c;
    const double B = c->ship.beam_m;
    char rowname[64], full[FW_GL_TEXT_MAX];
    double vr, vg;
    char tr[FW_GL_TEXT_MAX], tg[FW_GL_TEXT_MAX];
    int rc;
    gl_sfmt(rowname, sizeof rowname, "%s.%s", fw_gl_class_name(FW_GL_KIND_BANK, c->channel.bank_red), sp);
    if ((rc = gl_need(x, "pianc1997.bank_clearance", rowname, col, "ship.speed_kn", &vr, tr, sizeof tr))) return rc;
    gl_sfmt(rowname, sizeof rowname, "%s.%s", fw_gl_class_name(FW_GL_KIND_BANK, c->channel.bank_green), sp);
    if ((rc = gl_need(x, "pianc1997.bank_clearance", rowname, col, "ship.speed_kn", &vg, tg, sizeof tg))) return rc;
    if (c->channel.bank_red == c->channel.bank_green) {
        gl_sfmt(full, sizeof full, "2 x %s", tr);
    } else {
        char rn[64], gn[64];
        gl_sfmt(rn, sizeof rn, "%s.%s", fw_gl_class_name(FW_GL_KIND_BANK, c->channel.bank_red), sp);
        gl_sfmt(gn, sizeof gn, "%s.%s", fw_gl_class_name(FW_GL_KIND_BANK, c->channel.bank_green), sp);
        gl_sfmt(full, sizeof full, "Table A.2: red side %s (%.2g B), green side %s (%.2g B), %s channel",
                gl_row_label("pianc1997.bank_clearance", rn), vr, gl_row_label("pianc1997.bank_clearance", gn), vg, col);
    }
    gl_add_item(x->r, "bank_clearance", "bank clearance (both sides)", (vr + vg) * B, (vr + vg) * B, (vr + vg) * B,
                full);
    return FW_OK;
}

/* Two-way channels: the passing distance (by speed) and the encounter traffic density, two items. */
static int passing(const gl_ctx *x, const char *sp, const char *col)
{
    const fw_gl_case *c = x->c;
    const double B = c->ship.beam_m;
    char rowname[64], text[FW_GL_TEXT_MAX];
    double v;
    int rc;
    gl_sfmt(rowname, sizeof rowname, "speed.%s", sp);
    if ((rc = gl_need(x, "pianc1997.passing", rowname, col, "ship.speed_kn", &v, text, sizeof text))) return rc;
    gl_add_item(x->r, "passing_distance", "passing distance", v * B, v * B, v * B, text);
    gl_sfmt(rowname, sizeof rowname, "traffic.%s", fw_gl_class_name(FW_GL_KIND_TRAFFIC, c->channel.traffic));
    if ((rc = gl_need(x, "pianc1997.passing", rowname, col, "channel.traffic", &v, text, sizeof text))) return rc;
    gl_add_item(x->r, "traffic_density", "encounter traffic density", v * B, v * B, v * B, text);
    return FW_OK;
}

/* Eq. 2.1: the width as the sum of Tables A.1-A.3 (and A.2, the passing terms for two lanes). */
int gl_pianc_width(const gl_ctx *x)
{
    const fw_gl_case *c = x->c;
    fw_gl_result *r = x->r;
    const double B = c->ship.beam_m, T = c->ship.draft_m;
    const char *col = c->channel.type == FW_GL_OUTER ? "outer" : "inner";
    const double k = c->channel.lanes == 2 ? 2.0 : 1.0; /* Eq. 2.1 doubled for two lanes (PIANC 1997) */
    char rowname[64], text[FW_GL_TEXT_MAX], full[FW_GL_TEXT_MAX];
    double v, lim1, lim2;
    int rc = 0;

    const char *sp = speed_class(x, c->ship.speed_kn, &rc);
    if (rc) return rc;
    if (isnan(c->channel.depth_m))
        return fw_error_set(x->err, FW_EINVAL, "channel.depth_m",
                            "missing (the PIANC width needs the water depth for Table A.3 items 7 and 8)");

#define ITEM(KEY, NAME, TABLE, ROW, FIELD)                                                                           \
    do {                                                                                                             \
        if ((rc = gl_need(x, TABLE, ROW, col, FIELD, &v, text, sizeof text))) return rc;                             \
        if (k == 2.0) gl_sfmt(full, sizeof full, "2 x %s", text);                                                    \
        else gl_sfmt(full, sizeof full, "%s", text);                                                                 \
        gl_add_item(r, KEY, NAME, k * v * B, k * v * B, k * v * B, full);                                            \
    } while (0)

    /* Table A.1 */
    {
        const char *m = fw_gl_class_name(FW_GL_KIND_MANOEUVRABILITY, c->ship.manoeuvrability);
        if ((rc = gl_need(x, "pianc1997.basic_lane", m, "value", "ship.manoeuvrability", &v, text, sizeof text)))
            return rc;
        if (k == 2.0) gl_sfmt(full, sizeof full, "2 x %s", text);
        else gl_sfmt(full, sizeof full, "%s", text);
        gl_add_item(r, "basic_lane", "basic manoeuvring lane", k * v * B, k * v * B, k * v * B, full);
    }
    /* Table A.3 (1) */
    if (c->ship.speed_kn < 5.0) gl_add_note(r, "speed %.3g kn is below the slow class (5-8 kn) of Table A.3; taken as slow",
                                         c->ship.speed_kn);
    ITEM("speed", "vessel speed", "pianc1997.speed", sp, "ship.speed_kn");
    /* (2) cross wind */
    {
        const char *cls = "";
        const char *field = "";
        if ((rc = wind_class(x, &cls, &field))) return rc;
        gl_sfmt(rowname, sizeof rowname, "%s.%s", cls, sp);
        ITEM("cross_wind", "cross wind", "pianc1997.cross_wind", rowname, strcmp(sp, "fast") == 0 ? "ship.speed_kn" : field);
    }
    /* (3) cross current */
    {
        const char *field = "environment.cross_current_kn", *cls = "";
        if ((rc = cross_current_class(x, field, &cls))) return rc;
        gl_sfmt(rowname, sizeof rowname, "%s.%s", cls, sp);
        ITEM("cross_current", "cross current", "pianc1997.cross_current", rowname,
             strcmp(cls, "strong") == 0 ? field : (strcmp(sp, "fast") == 0 ? "ship.speed_kn" : field));
    }
    /* (4) longitudinal current */
    {
        const char *cls;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "longitudinal_low_max_kn", &lim1))) return rc;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "longitudinal_moderate_max_kn", &lim2))) return rc;
        double u = c->env.longitudinal_current_kn;
        cls = u <= lim1 ? "low" : (u <= lim2 ? "moderate" : "strong");
        gl_sfmt(rowname, sizeof rowname, "%s.%s", cls, sp);
        ITEM("longitudinal_current", "longitudinal current", "pianc1997.longitudinal_current", rowname,
             strcmp(sp, "fast") == 0 ? "ship.speed_kn" : "environment.longitudinal_current_kn");
    }
    /* (5) waves */
    {
        const char *cls;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "hs_low_max_m", &lim1))) return rc;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "hs_high_min_m", &lim2))) return rc;
        double h = c->env.hs_m;
        cls = h <= lim1 ? "low" : (h < lim2 ? "moderate" : "high");
        gl_sfmt(rowname, sizeof rowname, "%s.%s", cls, sp);
        ITEM("waves", "waves", "pianc1997.waves", rowname, "environment.hs_m");
    }
    /* (6) aids to navigation */
    ITEM("aids", "aids to navigation", "pianc1997.aids", fw_gl_class_name(FW_GL_KIND_AIDS, c->channel.aids),
         "channel.aids");
    /* (7) bottom surface, (8) depth */
    {
        double deep, med;
        double ratio = c->channel.depth_m / T;
        if ((rc = gl_limit(x, "pianc1997.class_limits", "depth_deep_min_ratio", &deep))) return rc;
        const char *bs = ratio >= deep ? "deep" : fw_gl_class_name(FW_GL_KIND_BOTTOM_SURFACE, c->channel.bottom_surface);
        ITEM("bottom_surface", "bottom surface", "pianc1997.bottom_surface", bs, "channel.bottom_surface");
        if ((rc = gl_limit(x, "pianc1997.class_limits",
                        c->channel.type == FW_GL_OUTER ? "depth_outer_medium_min_ratio" : "depth_inner_medium_min_ratio",
                        &med)))
            return rc;
        const char *dc = ratio >= deep ? "deep" : (ratio >= med ? "medium" : "shallow");
        ITEM("depth", "depth of waterway", "pianc1997.depth", dc, "channel.depth_m");
        /* name the band of this channel type and the ratio that chose it */
        fw_gl_item *it = &r->items[r->nitems - 1];
        char band[64];
        if (ratio >= deep) gl_sfmt(band, sizeof band, "depth >= %gT", deep);
        else if (ratio >= med) gl_sfmt(band, sizeof band, "%gT <= depth < %gT", med, deep);
        else gl_sfmt(band, sizeof band, "depth < %gT", med);
        gl_sfmt(it->table_row, sizeof it->table_row, "%sTable A.3 (8): depth of waterway: %s, %s channel (d/T = %.3f)",
             k == 2.0 ? "2 x " : "", band, col, ratio);
    }
    /* (9) cargo hazard */
    ITEM("cargo_hazard", "cargo hazard", "pianc1997.cargo_hazard",
         fw_gl_class_name(FW_GL_KIND_CARGO_HAZARD, c->channel.cargo_hazard), "channel.cargo_hazard");
#undef ITEM
    if ((rc = bank_clearance(x, sp, col))) return rc;
    if (c->channel.lanes == 2 && (rc = passing(x, sp, col))) return rc;
    gl_finish(r);
    return FW_OK;
}


int gl_pianc_depth(const gl_ctx *x)
{
    const fw_gl_case *c = x->c;
    const fw_gl_depth_opts *d = &c->depth;
    fw_gl_result *r = x->r;
    char text[FW_GL_TEXT_MAX];
    int rc;
    if (isnan(d->squat_m))
        return fw_error_set(x->err, FW_EINVAL, "depth.squat_m", "missing (S_max of Eq. 2.4, in metres)");
    gl_add_item(r, "squat", "squat S_max", d->squat_m, d->squat_m, d->squat_m, "Eq. 2.4: maximum squat given in the case");
    double beta;
    if (!isnan(d->wave_response_m)) {
        beta = d->wave_response_m;
        gl_sfmt(text, sizeof text, "Eq. 2.4: wave-induced motion given in the case");
    } else if (c->env.hs_m > 0.0) {
        if (isnan(d->rao))
            return fw_error_set(x->err, FW_EINVAL, "depth.pianc1997.rao",
                                "missing (combined heave/pitch/roll response per metre of Hs, for beta = rao Hs)");
        beta = d->rao * c->env.hs_m;
        gl_sfmt(text, sizeof text, "Eq. 2.4: beta = rao x Hs = %.3g x %.3g m", d->rao, c->env.hs_m);
    } else {
        beta = 0.0;
        gl_sfmt(text, sizeof text, "Eq. 2.4: no waves (Hs = 0)");
    }
    gl_add_item(r, "wave_response", "wave-induced motion beta", beta, beta, beta, text);
    double ms;
    if (!isnan(d->pianc_margin_m)) {
        ms = d->pianc_margin_m;
        gl_sfmt(text, sizeof text, "Eq. 2.4: safety margin given in the case");
    } else if ((rc = gl_need(x, "pianc1997.depth_margin", fw_gl_class_name(FW_GL_KIND_PIANC_BOTTOM, d->pianc_bottom), "value",
                          "depth.pianc1997.bottom", &ms, text, sizeof text)))
        return rc;
    gl_add_item(r, "safety_margin", "remaining safety margin m_s", ms, ms, ms, text);
    if (d->tide_m != 0.0)
        gl_add_item(r, "tide", "tidal elevation -H_t", -d->tide_m, -d->tide_m, -d->tide_m,
                 "Eq. 2.4: tide above the reference level, subtracted");
    gl_finish(r);
    /* lumped ratio */
    double hs_low, ratio;
    const char *row;
    if ((rc = gl_limit(x, "pianc1997.class_limits", "hs_low_max_m", &hs_low))) return rc;
    if (c->channel.type == FW_GL_INNER) row = "sheltered";
    else if (c->env.hs_m <= hs_low) row = "waves_up_to_1m";
    else row = "higher_waves";
    if ((rc = gl_need(x, "pianc1997.depth_ratio", row, "value", "environment.hs_m", &ratio, r->lumped_row,
                   sizeof r->lumped_row)))
        return rc;
    r->has_lumped = 1;
    r->lumped_ratio = ratio;
    r->lumped_m = ratio * c->ship.draft_m;
    return FW_OK;
}

