/*
 * guidelines_vietnam.c — channel width and depth after the Vietnamese standard (thesis Ch. 2.2,
 * App. A: Eq. 2.2-2.3 for the width, Eq. 2.5 with Tables A.4-A.6 and Eq. A.1 for the depth, plus
 * the lumped ratio of Ch. 2.2.4; docs/guidelines.md).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "guidelines_internal.h"

#define DEG (FW_PI / 180.0)

/* --------------------------------------------------------- Vietnam width */

int gl_vietnam_width(const gl_ctx *x)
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
    if ((rc = gl_drift_angle(x, "vietnam.current_drift", vc / V, ac, fc, "current", &a1, &cl1))) return rc;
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
    if ((rc = gl_drift_angle(x, "vietnam.wind_drift", vw / V, aw, fw, "wind", &a2, &cl2))) return rc;
    if (cl1) gl_add_note(r, "current incident angle %g deg clamped to Table 2.2's columns 10..170 deg", ac);
    if (cl2) gl_add_note(r, "wind incident angle %g deg clamped to Table 2.3's columns 10..170 deg", aw);
    double drift;
    if (!isnan(w->vn_drift_distance_m)) drift = w->vn_drift_distance_m;
    else if ((rc = gl_limit(x, "vietnam.constants", "drift_distance_m", &drift))) return rc;

    const double a = (a1 + a2) * DEG;
    gl_sfmt(text, sizeof text,
             "Eq. 2.3: Table 2.2 Vc/V = %.3f at %.0f deg -> a1 = %.2f deg; Table 2.3 Vw/V = %.2f at %.0f deg -> a2 = %.2f deg",
             vc / V, ac, a1, vw / V, aw, a2);
    gl_add_item(r, "length_projection", "L sin(a1 + a2)", L * sin(a), L * sin(a), L * sin(a), text);
    gl_sfmt(text, sizeof text, "Eq. 2.3: a1 + a2 = %.2f deg", a1 + a2);
    gl_add_item(r, "beam_projection", "B cos(a1 + a2)", B * cos(a), B * cos(a), B * cos(a), text);
    gl_add_item(r, "drift_distance", "drift distance t V_max sin a0", drift, drift, drift,
             isnan(w->vn_drift_distance_m) ? "Eq. 2.3: maximum drift distance, usually 3.0 m (vietnam.constants)"
                                           : "Eq. 2.3: drift distance given in the case");
    double c1 = w->vn_bank_clearance_m;
    gl_add_item(r, "bank_clearance", "bank clearance 2 C1", 2.0 * c1, 2.0 * c1, 2.0 * c1, "Eq. 2.2: C1 given in the case");
    gl_add_item(r, "maintenance", "maintenance dredging Delta B", w->vn_maintenance_m, w->vn_maintenance_m,
             w->vn_maintenance_m, "Eq. 2.2: Delta B given in the case");
    gl_finish(r);
    return FW_OK;
}


/* Z2, Table A.5 (by overall length and H_3%, the longest row for a longer ship, linear to 0 below
 * the smallest height) divided by K2 of the wave direction. */
static int waves_z2(const gl_ctx *x)
{
    const fw_gl_case *c = x->c;
    const fw_gl_depth_opts *d = &c->depth;
    fw_gl_result *r = x->r;
    const double L = c->ship.length_m;
    char full[FW_GL_TEXT_MAX];
    int rc;
    size_t ti = 0;
    double h3 = isnan(d->vn_h3_m) ? fw_gl_rayleigh_ratio(0.03) * c->env.hs_m : d->vn_h3_m;
    const char *fh = isnan(d->vn_h3_m) ? "environment.hs_m" : "depth.vietnam.h3_m";
    if ((rc = fw_gl_table_find("vietnam.waves", NULL, NULL, &ti, NULL, NULL, NULL)))
        return fw_error_set(x->err, FW_ERANGE, NULL, "internal: no table vietnam.waves");
    const fw_gl_table_info *info = &fw_gl_default_tables[ti];
    double lmin = gl_axis_min(info->row_axis, info->nrows), lmax = gl_axis_max(info->row_axis, info->nrows);
    double hmin = gl_axis_min(info->col_axis, info->ncols), hmax = gl_axis_max(info->col_axis, info->ncols);
    if (L < lmin)
        return fw_error_set(x->err, FW_EDOMAIN, "ship.length_m", "%g m is shorter than Table A.5's shortest ship (%g m)",
                            L, lmin);
    if (h3 > hmax)
        return fw_error_set(x->err, FW_EDOMAIN, fh, "H_3%% = %.3g m is beyond Table A.5 (largest %g m)", h3, hmax);
    double Lc = L;
    if (L > lmax) {
        Lc = lmax;
        gl_add_note(r, "ship length %g m beyond Table A.5: the %g m row is used (conservative)", L, lmax);
    }
    double z2t = h3 < hmin ? gl_bilinear(x, ti, Lc, hmin) * (h3 / hmin) : gl_bilinear(x, ti, Lc, h3);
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
    gl_sfmt(full, sizeof full, "Table A.5 at L = %.0f m, H_3%% = %.3g m%s: %.3g m / K2 %.2g (%s)", Lc, h3,
             isnan(d->vn_h3_m) ? " (1.324 Hs)" : "", z2t, k2, ik->row_labels[rk]);
    gl_add_item(r, "waves", "waves Z2", z2, z2, z2, full);
    return FW_OK;
}

/* Z3, Table A.6 (by speed; dredged-type range or canal-type value, the end of a range as picked),
 * with the note of the table's least water depth. */
static int squat_z3(const gl_ctx *x)
{
    const fw_gl_case *c = x->c;
    const fw_gl_depth_opts *d = &c->depth;
    fw_gl_result *r = x->r;
    const double T = c->ship.draft_m, V = c->ship.speed_kn;
    char full[FW_GL_TEXT_MAX];
    int rc;
    size_t ti = 0;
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
        gl_add_note(r, "speed %g kn below Table A.6: the %g kn row is used (conservative)", V, vmin);
    }
    if (Vc > info->row_axis[n - 1]) Vc = info->row_axis[n - 1]; /* inside the 11-12 kn row */
    size_t r0, r1;
    double wr;
    gl_axis_pos(info->row_axis, n, Vc, &r0, &r1, &wr);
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
        gl_sfmt(full, sizeof full, "Table A.6: %s, %s, %s", info->row_labels[wr == 0.0 ? r0 : r1], what,
                 lo == hi ? "single value" : fw_gl_class_name(FW_GL_KIND_PICK, d->vn_squat_pick));
    else
        gl_sfmt(full, sizeof full, "Table A.6: %g kn between %s and %s, %s, %s", V, info->row_labels[r0],
                 info->row_labels[r1], what, lo == hi ? "single value" : fw_gl_class_name(FW_GL_KIND_PICK, d->vn_squat_pick));
    gl_add_item(r, "squat", "squat Z3", lo, z3, hi, full);
    double dmin;
    if ((rc = gl_limit(x, "vietnam.constants", "squat_min_depth_m", &dmin))) return rc;
    double depth = isnan(c->channel.depth_m) ? T : c->channel.depth_m;
    if (depth < dmin) gl_add_note(r, "Table A.6 applies to water depths of at least %g m", dmin);
    return FW_OK;
}

/* Eq. 2.5: the depth T + Z0 + Z1 + Z2 + Z3 + Z4 (Tables A.4-A.6, Eq. A.1), and the lumped ratio. */
int gl_vietnam_depth(const gl_ctx *x)
{
    const fw_gl_case *c = x->c;
    const fw_gl_depth_opts *d = &c->depth;
    fw_gl_result *r = x->r;
    const double T = c->ship.draft_m, B = c->ship.beam_m, L = c->ship.length_m;
    char text[FW_GL_TEXT_MAX], full[FW_GL_TEXT_MAX];
    double v;
    int rc;

    if (isnan(L)) return fw_error_set(x->err, FW_EINVAL, "ship.length_m", "missing (Table A.5 needs the overall length)");
    /* Z1, Table A.4 */
    double f1;
    if ((rc = gl_need(x, "vietnam.sailing", fw_gl_class_name(FW_GL_KIND_VN_SOIL, d->vn_soil), "value",
                   "depth.vietnam.soil", &f1, text, sizeof text)))
        return rc;
    const double z1 = f1 * T;
    /* Z0, Eq. A.1 */
    double heel;
    if (!isnan(d->vn_heel_deg)) {
        heel = d->vn_heel_deg;
        gl_sfmt(full, sizeof full, "Eq. A.1: heel angle %.3g deg given in the case", heel);
    } else {
        const char *row;
        if (c->ship.type == FW_GL_SHIP_TANKER) row = "tanker";
        else {
            double dwt_lim;
            if (isnan(c->ship.dwt_t))
                return fw_error_set(x->err, FW_EINVAL, "ship.dwt_t",
                                    "missing (Eq. A.1 chooses the heel angle of a non-tanker by its deadweight)");
            if ((rc = gl_limit(x, "vietnam.constants", "cargo_dwt_limit_t", &dwt_lim))) return rc;
            row = c->ship.dwt_t >= dwt_lim ? "cargo_large" : "cargo_small";
        }
        if ((rc = gl_need(x, "vietnam.heel", row, "value", "ship.type", &heel, NULL, 0))) return rc;
        gl_sfmt(full, sizeof full, "Eq. A.1: heel angle %.3g deg (vietnam.heel %s)", heel, row);
    }
    double z0 = 0.5 * B * sin(heel * DEG) - z1;
    if (z0 < 0.0) {
        size_t n = strlen(full);
        gl_sfmt(full + n, sizeof full - n, "; B/2 sin a - Z1 = %.3g m < 0, taken as 0", z0);
        z0 = 0.0;
    }
    gl_add_item(r, "unbalanced_loading", "unbalanced loading Z0", z0, z0, z0, full);
    gl_add_item(r, "sailing", "sailing and steering Z1", z1, z1, z1, text);
    /* Z2, Table A.5 with K2 */
    if ((rc = waves_z2(x))) return rc;
    /* Z3, Table A.6 */
    if ((rc = squat_z3(x))) return rc;
    /* Z4 */
    {
        double z4, zmax;
        if (!isnan(d->vn_siltation_m)) {
            z4 = d->vn_siltation_m;
            gl_sfmt(full, sizeof full, "App. A.2: siltation allowance given in the case");
        } else {
            if ((rc = gl_limit(x, "vietnam.constants", "siltation_m", &z4))) return rc;
            gl_sfmt(full, sizeof full, "App. A.2: usual siltation allowance (vietnam.constants)");
        }
        if ((rc = gl_limit(x, "vietnam.constants", "siltation_max_m", &zmax))) return rc;
        if (z4 > zmax) gl_add_note(r, "siltation allowance %g m exceeds the practice's maximum %g m", z4, zmax);
        gl_add_item(r, "siltation", "siltation Z4", z4, z4, z4, full);
    }
    /* the squat item may be a range; the depth is a single value */
    gl_finish(r);
    r->min_m = r->max_m = r->total_m;
    /* lumped ratio of Ch. 2.2.4 */
    if ((rc = gl_need(x, "vietnam.depth_ratio", c->channel.type == FW_GL_OUTER ? "outer" : "inner", "value", "channel.type",
                   &v, r->lumped_row, sizeof r->lumped_row)))
        return rc;
    r->has_lumped = 1;
    r->lumped_ratio = v;
    r->lumped_m = v * T;
    return FW_OK;
}

