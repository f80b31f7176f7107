/* Ship particulars and channel geometry (core/ship/channel.c; docs/squat.md).
 *
 * The ship is the 65,000 DWT bulk carrier of thesis Table 5.1: L = 274 m,
 * B = 32 m, T = 13 m, C_B = 0.8142 (C_M not given: 0.98).
 * Expected values by hand:
 *   A_s = 0.98 * 32 * 13                    = 407.68 m^2
 *   volume = 0.8142 * 274 * 32 * 13        = 92805.7728 m^3
 *   F_B = 7.04 * 0.8142^-0.85 * 32: ln 0.8142 = -0.205549, * -0.85 = 0.174717,
 *         e^0.174717 = 1.190909, F_B = 7.04 * 1.190909 * 32 = 268.2880 m
 *   trapezoid W = 150, n = 3 at h = 16: A = 16 (150 + 48) = 3168 m^2, surface 246 m
 *   the same cut as a trench h_T = 4 at h = 16 (overbanks at 12 m), within F_B:
 *         12 m over the whole F_B plus the trench below it, 4 (150 + 174)/2 = 648:
 *         A = 648 + 12 F_B = 3867.456 m^2
 */
#include <check.h>
#include <math.h>
#include <string.h>

#include "fairway/channel.h"

Suite *channel_suite(void);

static fw_ship bulk(void)
{
    fw_ship s;
    fw_ship_init(&s);
    s.lpp_m = 274.0;
    s.beam_m = 32.0;
    s.draft_m = 13.0;
    s.block_coefficient = 0.8142;
    return s;
}

static fw_channel_segment cut(double w, double n, double depth)
{
    fw_channel_segment g;
    memset(&g, 0, sizeof g);
    g.length_m = 1000.0;
    g.depth_below_datum_m = depth;
    g.bottom_width_m = w;
    g.side_slope = n;
    return g;
}

#define FB_BULK (7.04 * pow(0.8142, -0.85) * 32.0)

START_TEST(ship_defaults)
{
    fw_ship s = bulk();
    ck_assert_int_eq(fw_ship_validate(&s, NULL), FW_OK);
    ck_assert(isnan(s.critical_point_x_m));
    ck_assert_double_eq_tol(fw_ship_critical_x(&s), -137.0, 1e-12);
    ck_assert_double_eq_tol(fw_ship_midship_coefficient(&s), 0.98, 1e-15);
    ck_assert_double_eq_tol(fw_ship_midship_area(&s), 407.68, 1e-10);
    ck_assert_double_eq_tol(fw_ship_displacement_volume(&s), 92805.7728, 1e-8);
    ck_assert_double_eq_tol(fw_ship_influence_width(&s), 268.2880, 5e-4);
    s.midship_coefficient = 0.995;
    s.critical_point_x_m = 100.0;
    ck_assert_int_eq(fw_ship_validate(&s, NULL), FW_OK);
    ck_assert_double_eq_tol(fw_ship_midship_area(&s), 0.995 * 416.0, 1e-10);
    ck_assert_double_eq(fw_ship_critical_x(&s), 100.0);
    s.critical_point_x_m = 0.0; /* midships is a legitimate point */
    ck_assert_double_eq(fw_ship_critical_x(&s), 0.0);
    fw_ship_init(NULL);
}
END_TEST

static void expect_ship_error(fw_ship s, const char *field)
{
    fw_error e = {0};
    ck_assert_int_eq(fw_ship_validate(&s, &e), FW_EINVAL);
    ck_assert_int_eq(e.code, FW_EINVAL);
    ck_assert_str_eq(e.field, field);
    ck_assert(strlen(e.message) > 0);
}

START_TEST(ship_errors)
{
    fw_ship s;
    s = bulk(); s.lpp_m = 0.0; expect_ship_error(s, "lpp_m");
    s = bulk(); s.lpp_m = NAN; expect_ship_error(s, "lpp_m");
    s = bulk(); s.lpp_m = INFINITY; expect_ship_error(s, "lpp_m");
    s = bulk(); s.beam_m = -32.0; expect_ship_error(s, "beam_m");
    s = bulk(); s.draft_m = 0.0; expect_ship_error(s, "draft_m");
    s = bulk(); s.draft_m = 274.0; expect_ship_error(s, "draft_m");
    s = bulk(); s.beam_m = 300.0; expect_ship_error(s, "beam_m");
    s = bulk(); s.block_coefficient = 0.3; expect_ship_error(s, "block_coefficient");
    s = bulk(); s.block_coefficient = 1.01; expect_ship_error(s, "block_coefficient");
    s = bulk(); s.block_coefficient = 0.0; expect_ship_error(s, "block_coefficient");
    s = bulk(); s.waterplane_coefficient = 0.7; expect_ship_error(s, "waterplane_coefficient");
    s = bulk(); s.waterplane_coefficient = 1.2; expect_ship_error(s, "waterplane_coefficient");
    s = bulk(); s.midship_coefficient = 0.8; expect_ship_error(s, "midship_coefficient");
    s = bulk(); s.midship_coefficient = -0.98; expect_ship_error(s, "midship_coefficient");
    s = bulk(); s.critical_point_x_m = -137.5; expect_ship_error(s, "critical_point_x_m");
    s = bulk(); s.critical_point_x_m = INFINITY; expect_ship_error(s, "critical_point_x_m");
    /* the boundaries themselves are accepted */
    s = bulk(); s.block_coefficient = 1.0; s.midship_coefficient = 1.0; s.waterplane_coefficient = 1.0;
    s.critical_point_x_m = 137.0;
    ck_assert_int_eq(fw_ship_validate(&s, NULL), FW_OK);
    fw_error e = {0};
    ck_assert_int_eq(fw_ship_validate(NULL, &e), FW_EINVAL);
}
END_TEST

START_TEST(trapezoid)
{
    ck_assert_double_eq_tol(fw_trapezoid_area(16.0, 150.0, 3.0), 3168.0, 1e-9);
    ck_assert_double_eq_tol(fw_trapezoid_surface_width(16.0, 150.0, 3.0), 246.0, 1e-12);
    ck_assert_double_eq_tol(fw_trapezoid_area(10.0, 200.0, 0.0), 2000.0, 1e-12); /* rectangle */
    ck_assert_double_eq(fw_trapezoid_surface_width(10.0, 200.0, 0.0), 200.0);
    ck_assert_double_eq_tol(fw_blockage(407.68, 3168.0), 0.12868686868686868, 1e-15);
    ck_assert(isnan(fw_blockage(1.0, 0.0)));
}
END_TEST

START_TEST(channel_validation)
{
    fw_channel_segment segs[3] = {cut(150, 3, 14), cut(160, 3, 13), cut(-5, 3, 12)};
    fw_channel ch = {segs, 3};
    fw_error e = {0};
    ck_assert_int_eq(fw_channel_validate(&ch, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "segments[2].bottom_width_m");
    ck_assert_str_eq(e.message, "must be > 0 (got -5)");
    segs[2].bottom_width_m = 170.0;
    ck_assert_int_eq(fw_channel_validate(&ch, &e), FW_OK);
    ck_assert_double_eq(fw_channel_length(&ch), 3000.0);

    segs[1].length_m = 0.0;
    ck_assert_int_eq(fw_channel_validate(&ch, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "segments[1].length_m");
    segs[1].length_m = 1000.0;
    segs[0].depth_below_datum_m = -1.0;
    ck_assert_int_eq(fw_channel_validate(&ch, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "segments[0].depth_below_datum_m");
    segs[0].depth_below_datum_m = 14.0;
    segs[0].side_slope = -1.0;
    ck_assert_int_eq(fw_channel_validate(&ch, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "segments[0].side_slope");
    segs[0].side_slope = 3.0;
    segs[0].trench_height_m = NAN;
    ck_assert_int_eq(fw_channel_validate(&ch, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "segments[0].trench_height_m");
    segs[0].trench_height_m = 0.0;
    segs[0].kind = (fw_channel_kind)9;
    ck_assert_int_eq(fw_channel_validate(&ch, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "segments[0].kind");
    segs[0].kind = FW_CHANNEL_AUTO;

    /* a lone segment names its fields without the prefix */
    fw_channel_segment bad = cut(0.0, 3, 14);
    ck_assert_int_eq(fw_channel_segment_validate(&bad, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "bottom_width_m");

    fw_channel empty = {segs, 0};
    ck_assert_int_eq(fw_channel_validate(&empty, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "segments");
    ck_assert_int_eq(fw_channel_validate(NULL, &e), FW_EINVAL);
}
END_TEST

START_TEST(classification)
{
    fw_ship s = bulk();
    /* canal: surface width 246 m < F_B 268.3 m */
    fw_channel_segment g = cut(150, 3, 14);
    ck_assert_int_eq(fw_channel_classify(&g, &s, 2.0), FW_CHANNEL_CANAL);
    /* at a higher water level the surface width 150 + 6 * 20 = 270 m exceeds F_B */
    ck_assert_int_eq(fw_channel_classify(&g, &s, 6.0), FW_CHANNEL_UNRESTRICTED);
    /* a trench of 4 m: bank-top width 174 m < F_B */
    g.trench_height_m = 4.0;
    ck_assert_int_eq(fw_channel_classify(&g, &s, 2.0), FW_CHANNEL_RESTRICTED);
    /* the banks emerge when h <= h_T (h = 14 - 10.5 = 3.5 <= 4): a canal again */
    ck_assert_int_eq(fw_channel_classify(&g, &s, -10.5), FW_CHANNEL_CANAL);
    /* a wide trench: its banks lie beyond the width of influence */
    g.bottom_width_m = 300.0;
    ck_assert_int_eq(fw_channel_classify(&g, &s, 2.0), FW_CHANNEL_UNRESTRICTED);

    ck_assert_str_eq(fw_channel_kind_name(FW_CHANNEL_RESTRICTED), "restricted");
    ck_assert_str_eq(fw_channel_kind_name((fw_channel_kind)7), "?");
    fw_channel_kind k;
    ck_assert_int_eq(fw_channel_kind_parse("canal", &k, NULL), FW_OK);
    ck_assert_int_eq(k, FW_CHANNEL_CANAL);
    ck_assert_int_eq(fw_channel_kind_parse("open", &k, NULL), FW_OK);
    ck_assert_int_eq(k, FW_CHANNEL_UNRESTRICTED);
    fw_error e = {0};
    ck_assert_int_eq(fw_channel_kind_parse("lake", &k, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "kind");
}
END_TEST

START_TEST(sections)
{
    fw_ship s = bulk();
    fw_channel_section x;
    const double fb = FB_BULK;

    /* canal: the whole trapezoid */
    fw_channel_segment g = cut(150, 3, 14);
    ck_assert_int_eq(fw_channel_section_at(&g, &s, 2.0, &x, NULL), FW_OK);
    ck_assert_int_eq(x.kind, FW_CHANNEL_CANAL);
    ck_assert_double_eq_tol(x.water_depth_m, 16.0, 1e-12);
    ck_assert_double_eq_tol(x.trapezoid_area_m2, 3168.0, 1e-9);
    ck_assert_double_eq_tol(x.effective_area_m2, 3168.0, 1e-9);
    ck_assert_double_eq_tol(x.surface_width_m, 246.0, 1e-12);
    ck_assert_double_eq_tol(x.bank_top_width_m, 246.0, 1e-12);
    ck_assert_double_eq(x.trench_ratio, 1.0);
    ck_assert_double_eq_tol(x.influence_width_m, fb, 1e-9);

    /* trench h_T = 4: A = 648 + 12 F_B (header comment) */
    g.trench_height_m = 4.0;
    ck_assert_int_eq(fw_channel_section_at(&g, &s, 2.0, &x, NULL), FW_OK);
    ck_assert_int_eq(x.kind, FW_CHANNEL_RESTRICTED);
    ck_assert_double_eq_tol(x.effective_area_m2, 648.0 + 12.0 * fb, 1e-9);
    ck_assert_double_eq_tol(x.effective_area_m2, 3867.456, 1e-3);
    ck_assert_double_eq_tol(x.trapezoid_area_m2, 3168.0, 1e-9);
    ck_assert_double_eq_tol(x.bank_top_width_m, 174.0, 1e-12);
    ck_assert_double_eq_tol(x.trench_ratio, 0.25, 1e-15);

    /* a canal with its slopes partly inside F_B (W = 250 < F_B < 346): auto is
     * unrestricted and the area within F_B is 2 [a h + r h - r^2/(2n)],
     * a = 125, r = F_B/2 - 125 */
    g = cut(250, 3, 14);
    ck_assert_int_eq(fw_channel_section_at(&g, &s, 2.0, &x, NULL), FW_OK);
    ck_assert_int_eq(x.kind, FW_CHANNEL_UNRESTRICTED);
    double r = fb / 2.0 - 125.0;
    ck_assert_double_eq_tol(x.effective_area_m2, 2.0 * (125.0 * 16.0 + r * 16.0 - r * r / 6.0), 1e-9);

    /* a wide flat channel: F_B h */
    g = cut(1000, 0, 14);
    ck_assert_int_eq(fw_channel_section_at(&g, &s, 2.0, &x, NULL), FW_OK);
    ck_assert_int_eq(x.kind, FW_CHANNEL_UNRESTRICTED);
    ck_assert_double_eq_tol(x.effective_area_m2, 16.0 * fb, 1e-9);

    /* forced kinds: canal = whole trapezoid (Eq. 5.39 literally), unrestricted = F_B h */
    g = cut(250, 3, 14);
    g.kind = FW_CHANNEL_CANAL;
    ck_assert_int_eq(fw_channel_section_at(&g, &s, 2.0, &x, NULL), FW_OK);
    ck_assert_int_eq(x.kind, FW_CHANNEL_CANAL);
    ck_assert_double_eq_tol(x.effective_area_m2, 16.0 * (250.0 + 48.0), 1e-9);
    g = cut(150, 3, 14);
    g.kind = FW_CHANNEL_UNRESTRICTED;
    ck_assert_int_eq(fw_channel_section_at(&g, &s, 2.0, &x, NULL), FW_OK);
    ck_assert_double_eq_tol(x.effective_area_m2, 16.0 * fb, 1e-9);

    /* vertical banks narrower than F_B: the rectangle */
    g = cut(200, 0, 14);
    ck_assert_int_eq(fw_channel_section_at(&g, &s, 2.0, &x, NULL), FW_OK);
    ck_assert_int_eq(x.kind, FW_CHANNEL_CANAL);
    ck_assert_double_eq_tol(x.effective_area_m2, 3200.0, 1e-9);

    /* no water */
    fw_error e = {0};
    g = cut(150, 3, 14);
    ck_assert_int_eq(fw_channel_section_at(&g, &s, -14.0, &x, &e), FW_EDOMAIN);
    ck_assert_str_eq(e.field, "water_level_m");
    ck_assert_int_eq(fw_channel_section_at(&g, &s, NAN, &x, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "water_level_m");
    s.draft_m = -1.0;
    ck_assert_int_eq(fw_channel_section_at(&g, &s, 2.0, &x, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "draft_m");
}
END_TEST

START_TEST(effective_area_continuous)
{
    /* the AUTO area is continuous across the kind boundaries: sweep the water
     * level through canal -> unrestricted (surface width crosses F_B) and the
     * trench height through restricted -> canal (h_T crosses h) */
    fw_ship s = bulk();
    fw_channel_section x;
    fw_channel_segment g = cut(150, 3, 14);
    double prev = NAN;
    for (double wl = 0.0; wl <= 8.0; wl += 0.01) {
        ck_assert_int_eq(fw_channel_section_at(&g, &s, wl, &x, NULL), FW_OK);
        if (!isnan(prev)) ck_assert_msg(fabs(x.effective_area_m2 - prev) < 0.01 * 300.0, "jump at wl %g", wl);
        ck_assert(x.effective_area_m2 > prev || isnan(prev));
        prev = x.effective_area_m2;
    }
    g.trench_height_m = 15.0;
    prev = NAN;
    for (double wl = -1.0; wl <= 3.0; wl += 0.001) {
        ck_assert_int_eq(fw_channel_section_at(&g, &s, wl, &x, NULL), FW_OK);
        if (!isnan(prev)) ck_assert_msg(fabs(x.effective_area_m2 - prev) < 1.0, "jump at wl %g", wl);
        prev = x.effective_area_m2;
    }
}
END_TEST

Suite *channel_suite(void)
{
    Suite *s = suite_create("channel");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, ship_defaults);
    tcase_add_test(tc, ship_errors);
    tcase_add_test(tc, trapezoid);
    tcase_add_test(tc, channel_validation);
    tcase_add_test(tc, classification);
    tcase_add_test(tc, sections);
    tcase_add_test(tc, effective_area_continuous);
    suite_add_tcase(s, tc);
    return s;
}
