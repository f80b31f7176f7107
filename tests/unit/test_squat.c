/* Squat (core/ship/squat.c; docs/squat.md).
 *
 * Reference case, computed by hand: the 65,000 DWT bulk carrier of thesis
 * Table 5.1 (L 274 m, B 32 m, T 13 m, C_B 0.8142, C_M 0.98 by default) at
 * 10 kn in a trapezoidal cut W = 150 m, side slope 3, 14 m below datum, at a
 * water level of +2 m: h = 16 m, h/T = 1.230769.
 *
 *   A_s = 0.98 * 32 * 13 = 407.68 m^2;  A_c = 16 (150 + 3 * 16) = 3168 m^2
 *   S = 407.68 / 3168 = 0.1286869        (canal: surface width 246 m < F_B 268.29 m)
 *   Barrass, Eq. 5.39:  S^(2/3) = exp((2/3) ln 0.1286869) = exp(-1.366915) = 0.2548920
 *                       10^2.08 = 120.22644
 *                       S_max = 0.8142 * 0.2548920 * 120.22644 / 30 = 0.8316987 m
 *   Barrass 1979, S_2 = S/(1-S) = 0.1476930: S_2^(2/3) = 0.2794087 -> 0.9116955 m
 *   short forms: 0.8142 * 100/100 = 0.8142 m (open), 0.8142 * 100/50 = 1.6284 m (confined)
 *   Barrass K: K = 5.74 S^0.76 = 5.74 * 0.2104971 = 1.2082531 -> 0.9837597 m
 *   Huuska/ICORELS: V = 10 * 1852/3600 = 5.144444 m/s, sqrt(g h) = sqrt(9.80665 * 16) = 12.526229
 *                   Fnh = 0.4106938, Fnh^2 = 0.1686694, sqrt(1 - Fnh^2) = 0.9117733
 *                   vol/L^2 = 92805.7728 / 75076 = 1.2361577
 *                   K_s = 7.45 * 0.1286869 + 0.76 = 1.7187172
 *                   S = 2.4 * 1.2361577 * 0.1686694 / 0.9117733 * 1.7187172 = 0.9432763 m
 *   Eryuzlu: V/sqrt(gT) = 5.144444 / 11.290990 = 0.4556239, ^2.289 = 0.1654056
 *            h^2/T = 19.692308, (h/T)^-2.972 = 0.5395045, K_b = 3.1/sqrt(150/32) = 1.4318287
 *            S = 0.298 * 19.692308 * 0.1654056 * 0.5395045 * 1.4318287 = 0.7498065 m
 * (the digits were checked with a short double-precision script as well).
 *
 * No trustworthy published worked example with all inputs given was found for
 * these formulae, so the checks are the hand values above, limits and
 * monotonicity.
 */
#include <check.h>
#include <math.h>
#include <string.h>

#include "fairway/squat.h"

Suite *squat_suite(void);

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
    g.length_m = 12000.0;
    g.depth_below_datum_m = depth;
    g.bottom_width_m = w;
    g.side_slope = n;
    g.name = "test";
    return g;
}

static fw_squat_options method(fw_squat_method m)
{
    fw_squat_options o;
    memset(&o, 0, sizeof o);
    o.method = m;
    return o;
}

#define KN FW_KNOT_M_S

static double squat_of(fw_squat_method m, const fw_ship *s, const fw_channel_segment *g, double wl, double v_kn)
{
    fw_squat_options o = method(m);
    fw_squat_result r;
    fw_error e = {0};
    int rc = fw_squat(s, g, wl, v_kn * KN, &o, &r, &e);
    ck_assert_msg(rc == FW_OK, "%s: %s: %s", fw_squat_method_name(m), e.field, e.message);
    return r.squat_m;
}

START_TEST(barrass_eq539_by_hand)
{
    fw_ship s = bulk();
    fw_channel_segment g = cut(150, 3, 14);
    fw_squat_result r;
    fw_error e = {0};
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, NULL, &r, &e), FW_OK); /* NULL options: Eq. 5.39 */
    ck_assert_int_eq(r.method, FW_SQUAT_BARRASS);
    ck_assert_double_eq_tol(r.squat_m, 0.8316987, 5e-7);
    ck_assert_double_eq_tol(r.blockage, 0.12868686868686868, 1e-15);
    ck_assert_double_eq_tol(r.h_over_t, 16.0 / 13.0, 1e-15);
    ck_assert_double_eq_tol(r.water_depth_m, 16.0, 1e-12);
    ck_assert_double_eq_tol(r.fnh, 0.4106938, 5e-7);
    ck_assert_int_eq(r.kind, FW_CHANNEL_CANAL);
    ck_assert_int_eq(r.where, FW_SQUAT_AT_BOW); /* C_B > 0.7 */
    ck_assert_int_eq(r.valid, 1);
    ck_assert_uint_eq(r.flags, 0);
    ck_assert_str_eq(r.warning, "");
    /* the same through the formula written out */
    double S = 407.68 / 3168.0;
    ck_assert_double_eq_tol(r.squat_m, 0.8142 * pow(S, 2.0 / 3.0) * pow(10.0, 2.08) / 30.0, 1e-13);
}
END_TEST

START_TEST(other_methods_by_hand)
{
    fw_ship s = bulk();
    fw_channel_segment g = cut(150, 3, 14);
    ck_assert_double_eq_tol(squat_of(FW_SQUAT_BARRASS_1979, &s, &g, 2.0, 10.0), 0.9116955, 5e-7);
    ck_assert_double_eq_tol(squat_of(FW_SQUAT_BARRASS_OPEN, &s, &g, 2.0, 10.0), 0.8142, 1e-12);
    ck_assert_double_eq_tol(squat_of(FW_SQUAT_BARRASS_CONFINED, &s, &g, 2.0, 10.0), 1.6284, 1e-12);
    ck_assert_double_eq_tol(squat_of(FW_SQUAT_BARRASS_K, &s, &g, 2.0, 10.0), 0.9837597, 5e-7);
    ck_assert_double_eq_tol(squat_of(FW_SQUAT_HUUSKA, &s, &g, 2.0, 10.0), 0.9432763, 5e-7);
    ck_assert_double_eq_tol(squat_of(FW_SQUAT_ERYUZLU, &s, &g, 2.0, 10.0), 0.7498065, 5e-7);

    fw_squat_options o = method(FW_SQUAT_HUUSKA);
    fw_squat_result r;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_double_eq_tol(r.factor, 1.7187172, 5e-7);
    ck_assert_double_eq_tol(r.blockage, 0.12868686868686868, 1e-15);
    ck_assert_int_eq(r.where, FW_SQUAT_AT_BOW);
    /* the bulk carrier is outside Huuska's C_B 0.6-0.8 and L/B 5.5-8.5 (8.5625) */
    ck_assert_int_eq(r.valid, 0);
    ck_assert_uint_eq(r.flags, FW_SQUAT_OUT_CB | FW_SQUAT_OUT_L_B);
    ck_assert_ptr_nonnull(strstr(r.warning, "C_B = 0.8142 outside Huuska/ICORELS's range 0.6-0.8"));
    ck_assert_ptr_nonnull(strstr(r.warning, "L/B = 8.56"));
    /* C_s is an option */
    o.huuska_cs = 1.2;
    fw_squat_result r2;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r2, NULL), FW_OK);
    ck_assert_double_eq_tol(r2.squat_m, 0.5 * r.squat_m, 1e-14);

    o = method(FW_SQUAT_BARRASS_K);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_double_eq_tol(r.factor, 1.2082531, 5e-7);
    ck_assert_int_eq(r.valid, 1);

    o = method(FW_SQUAT_ERYUZLU);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_double_eq_tol(r.factor, 3.1 / sqrt(150.0 / 32.0), 1e-14);
    ck_assert_int_eq(r.valid, 1);
}
END_TEST

START_TEST(zero_speed)
{
    fw_ship s = bulk();
    fw_channel_segment g = cut(150, 3, 14);
    for (int m = 0; m < FW_SQUAT_METHOD_COUNT; m++) {
        fw_squat_options o = method((fw_squat_method)m);
        fw_squat_result r;
        ck_assert_int_eq(fw_squat(&s, &g, 2.0, 0.0, &o, &r, NULL), FW_OK);
        ck_assert_double_eq(r.squat_m, 0.0);
        ck_assert_double_eq(r.fnh, 0.0);
    }
}
END_TEST

START_TEST(monotone_in_speed_and_blockage)
{
    fw_ship s = bulk();
    for (int m = 0; m < FW_SQUAT_METHOD_COUNT; m++) {
        /* speed: strictly increasing from 1 to 14 kn (Fnh up to 0.575) */
        fw_channel_segment g = cut(150, 3, 14);
        double prev = 0.0;
        for (double v = 1.0; v <= 14.0; v += 0.5) {
            double sq = squat_of((fw_squat_method)m, &s, &g, 2.0, v);
            ck_assert_msg(sq > prev, "%s: not increasing at %g kn", fw_squat_method_name((fw_squat_method)m), v);
            prev = sq;
        }
        /* blockage: narrowing the canal never lowers the squat (strictly for
         * the methods that use the width) */
        prev = INFINITY;
        for (double w = 60.0; w <= 170.0; w += 5.0) { /* K of Barrass K within (1, 2) */
            g = cut(w, 3, 14);
            double sq = squat_of((fw_squat_method)m, &s, &g, 2.0, 10.0);
            if (m == FW_SQUAT_BARRASS_OPEN || m == FW_SQUAT_BARRASS_CONFINED)
                ck_assert_double_eq_tol(sq, prev == INFINITY ? sq : prev, 1e-15);
            else
                ck_assert_msg(sq < prev, "%s: not decreasing in width at %g m", fw_squat_method_name((fw_squat_method)m),
                              w);
            prev = sq;
        }
    }
    /* Eq. 5.39 scales as S^(2/3) and V^2.08 exactly */
    fw_channel_segment g = cut(150, 3, 14);
    double a = squat_of(FW_SQUAT_BARRASS, &s, &g, 2.0, 5.0), b = squat_of(FW_SQUAT_BARRASS, &s, &g, 2.0, 10.0);
    ck_assert_double_eq_tol(b / a, pow(2.0, 2.08), 1e-12);
}
END_TEST

START_TEST(open_water)
{
    /* a wide flat channel 16 m deep: unrestricted, A_c = F_B h, S = 407.68 / (268.288 * 16) = 0.09497 */
    fw_ship s = bulk();
    fw_channel_segment g = cut(1000, 0, 14);
    const double fb = 7.04 * pow(0.8142, -0.85) * 32.0, S = 407.68 / (fb * 16.0);
    fw_squat_options o = method(FW_SQUAT_BARRASS);
    fw_squat_result r;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_int_eq(r.kind, FW_CHANNEL_UNRESTRICTED);
    ck_assert_double_eq_tol(r.blockage, S, 1e-14);
    ck_assert_double_eq_tol(r.blockage, 0.09497, 1e-5);
    ck_assert_double_eq_tol(r.squat_m, 0.8142 * pow(S, 2.0 / 3.0) * pow(10.0, 2.08) / 30.0, 1e-13);
    ck_assert_int_eq(r.valid, 0); /* S below Barrass's 0.100 */
    ck_assert_uint_eq(r.flags, FW_SQUAT_OUT_BLOCKAGE);
    ck_assert_ptr_nonnull(strstr(r.warning, "blockage S"));

    /* Barrass K: K = 5.74 S^0.76 = 0.9592 < 1, clipped: the open-water short form */
    o = method(FW_SQUAT_BARRASS_K);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_double_eq(r.factor, 1.0);
    ck_assert_double_eq_tol(r.squat_m, 0.8142, 1e-12);
    ck_assert_uint_eq(r.flags, FW_SQUAT_K_CLIPPED);
    ck_assert_int_eq(r.valid, 0);

    /* the open-water short form is in its element here, the confined one is not */
    o = method(FW_SQUAT_BARRASS_OPEN);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_int_eq(r.valid, 1);
    o = method(FW_SQUAT_BARRASS_CONFINED);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_uint_eq(r.flags, FW_SQUAT_OUT_KIND);
    ck_assert_ptr_nonnull(strstr(r.warning, "not meant for the channel kind unrestricted"));

    /* Huuska: K_s = 1 in open water; Eryuzlu K_b = 1 */
    o = method(FW_SQUAT_HUUSKA);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_double_eq(r.factor, 1.0);
    ck_assert_double_eq_tol(r.squat_m, 0.9432763 / 1.7187172, 1e-6);
    o = method(FW_SQUAT_ERYUZLU);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_double_eq(r.factor, 1.0);
    ck_assert_double_eq_tol(r.squat_m, 0.7498065 / 1.4318287, 1e-6);

    /* the open-water short form used in the canal is flagged */
    g = cut(150, 3, 14);
    o = method(FW_SQUAT_BARRASS_OPEN);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_uint_eq(r.flags, FW_SQUAT_OUT_KIND);
}
END_TEST

START_TEST(huuska_restricted)
{
    /* the same cut as a 4 m trench: S_h = 407.68/3168 on the canal-equivalent trapezoid */
    fw_ship s = bulk();
    fw_channel_segment g = cut(150, 3, 14);
    g.trench_height_m = 4.0;
    fw_squat_options o = method(FW_SQUAT_HUUSKA);
    fw_squat_result r;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_int_eq(r.kind, FW_CHANNEL_RESTRICTED);
    ck_assert_double_eq_tol(r.blockage, 0.12868686868686868, 1e-15);
    /* K1 not given: 1, flagged as an assumption (not a range violation) */
    ck_assert(r.flags & FW_SQUAT_K1_ASSUMED);
    ck_assert_double_eq_tol(r.squat_m, 0.9432763, 5e-7);
    ck_assert_ptr_nonnull(strstr(r.warning, "K1 not given"));
    /* K1 = 2: s1 = 0.0643434, K_s = 7.45 s1 + 0.76 = 1.2393586 */
    o.huuska_k1 = 2.0;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert(!(r.flags & FW_SQUAT_K1_ASSUMED));
    ck_assert_double_eq_tol(r.factor, 7.45 * 0.12868686868686868 / 2.0 + 0.76, 1e-14);
    ck_assert_double_eq_tol(r.squat_m, 0.9432763 / 1.7187172 * 1.2393586, 1e-6);
    /* a huge K1 leaves the open-water value: K_s = max(1, 7.45 s1 + 0.76) */
    o.huuska_k1 = 100.0;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_double_eq(r.factor, 1.0);

    /* Barrass in the trench uses the section within F_B: 648 + 12 F_B */
    const double fb = 7.04 * pow(0.8142, -0.85) * 32.0;
    o = method(FW_SQUAT_BARRASS);
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 10.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert_double_eq_tol(r.blockage, 407.68 / (648.0 + 12.0 * fb), 1e-14);
}
END_TEST

START_TEST(where_and_flags)
{
    fw_ship s = bulk();
    fw_channel_segment g = cut(150, 3, 14);
    fw_squat_result r;
    s.block_coefficient = 0.65;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 8.0 * KN, NULL, &r, NULL), FW_OK);
    ck_assert_int_eq(r.where, FW_SQUAT_AT_STERN);
    s.block_coefficient = 0.7;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 8.0 * KN, NULL, &r, NULL), FW_OK);
    ck_assert_int_eq(r.where, FW_SQUAT_EVEN_KEEL);
    ck_assert_str_eq(fw_squat_where_name(r.where), "even keel");
    s.block_coefficient = 0.9;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 8.0 * KN, NULL, &r, NULL), FW_OK);
    ck_assert_uint_eq(r.flags, FW_SQUAT_OUT_CB);
    ck_assert_ptr_nonnull(strstr(r.warning, "C_B = 0.9 outside Barrass's range 0.5-0.85"));
    s = bulk();
    /* deep water for Barrass: h/T = 20/13 = 1.54 > 1.4 */
    ck_assert_int_eq(fw_squat(&s, &g, 6.0, 8.0 * KN, NULL, &r, NULL), FW_OK);
    ck_assert(r.flags & FW_SQUAT_OUT_H_T);
    ck_assert_int_eq(r.valid, 0);
    /* Fnh above 0.7: 18 kn in 16 m, Fnh = 9.26 / 12.526 = 0.739 */
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 18.0 * KN, NULL, &r, NULL), FW_OK);
    ck_assert(r.flags & FW_SQUAT_OUT_FNH);
    ck_assert_ptr_nonnull(strstr(r.warning, "Fnh = 0.739"));
    /* the warning text never overflows, even with every flag set */
    fw_squat_options o = method(FW_SQUAT_HUUSKA);
    s.block_coefficient = 0.95;
    s.lpp_m = 100.0;
    s.beam_m = 40.0;
    s.draft_m = 7.0; /* B/T 5.7, L/B 2.5, h/T 2.29 all outside */
    g.trench_height_m = 4.0;
    ck_assert_int_eq(fw_squat(&s, &g, 2.0, 18.0 * KN, &o, &r, NULL), FW_OK);
    ck_assert(strlen(r.warning) < FW_SQUAT_WARNING_MAX);
    ck_assert(r.flags & FW_SQUAT_OUT_B_T);
    ck_assert(r.flags & FW_SQUAT_OUT_L_B);
    ck_assert(r.flags & FW_SQUAT_OUT_H_T);
}
END_TEST

static void expect_error(const fw_ship *s, const fw_channel_segment *g, double wl, double v_m_s,
                         const fw_squat_options *o, int code, const char *field)
{
    fw_squat_result r;
    memset(&r, 0x5a, sizeof r);
    unsigned char before[sizeof r];
    memcpy(before, &r, sizeof r);
    fw_error e = {0};
    ck_assert_int_eq(fw_squat(s, g, wl, v_m_s, o, &r, &e), code);
    ck_assert_int_eq(e.code, code);
    ck_assert_str_eq(e.field, field);
    ck_assert(strlen(e.message) > 0);
    ck_assert(memcmp(before, &r, sizeof r) == 0); /* out untouched */
}

START_TEST(errors)
{
    fw_ship s = bulk();
    fw_channel_segment g = cut(150, 3, 14);
    /* zero or negative dimensions */
    fw_ship bad = s;
    bad.lpp_m = 0.0;
    expect_error(&bad, &g, 2.0, 5.0, NULL, FW_EINVAL, "lpp_m");
    bad = s;
    bad.draft_m = -13.0;
    expect_error(&bad, &g, 2.0, 5.0, NULL, FW_EINVAL, "draft_m");
    fw_channel_segment gb = g;
    gb.bottom_width_m = 0.0;
    expect_error(&s, &gb, 2.0, 5.0, NULL, FW_EINVAL, "bottom_width_m");
    gb = g;
    gb.depth_below_datum_m = -14.0;
    expect_error(&s, &gb, 2.0, 5.0, NULL, FW_EINVAL, "depth_below_datum_m");
    /* speed */
    expect_error(&s, &g, 2.0, -1.0, NULL, FW_EINVAL, "speed_kn");
    expect_error(&s, &g, 2.0, NAN, NULL, FW_EINVAL, "speed_kn");
    /* no water; no clearance left (h = 14 - 3.5 = 10.5 < T = 13; and h = T exactly) */
    expect_error(&s, &g, -20.0, 5.0, NULL, FW_EDOMAIN, "water_level_m");
    expect_error(&s, &g, -3.5, 5.0, NULL, FW_EDOMAIN, "draft_m");
    expect_error(&s, &g, -1.0, 5.0, NULL, FW_EDOMAIN, "draft_m");
    /* Fnh >= 1: sqrt(g 16) = 12.526 m/s = 24.35 kn */
    expect_error(&s, &g, 2.0, 25.0 * KN, NULL, FW_EDOMAIN, "speed_kn");
    expect_error(&s, &g, 2.0, sqrt(FW_GRAVITY * 16.0), NULL, FW_EDOMAIN, "speed_kn");
    for (int m = 0; m < FW_SQUAT_METHOD_COUNT; m++) {
        fw_squat_options o = method((fw_squat_method)m);
        expect_error(&s, &g, 2.0, 24.5 * KN, &o, FW_EDOMAIN, "speed_kn");
        /* just below critical every method is finite */
        fw_squat_result r;
        ck_assert_int_eq(fw_squat(&s, &g, 2.0, 0.999 * sqrt(FW_GRAVITY * 16.0), &o, &r, NULL), FW_OK);
        ck_assert(isfinite(r.squat_m) && r.squat_m > 0.0);
    }
    /* the ship wider than a canal; a midship section that fills the channel */
    fw_channel_segment narrow = cut(20, 0, 14);
    narrow.kind = FW_CHANNEL_CANAL;
    expect_error(&s, &narrow, 2.0, 5.0, NULL, FW_EDOMAIN, "beam_m");
    fw_channel_segment vee = cut(1, 2, 12); /* h = 14: A = 14 (1 + 28) = 406 < 407.68, surface 57 m */
    expect_error(&s, &vee, 2.0, 5.0, NULL, FW_EDOMAIN, "bottom_width_m");
    /* options */
    fw_squat_options o = method((fw_squat_method)42);
    expect_error(&s, &g, 2.0, 5.0, &o, FW_EINVAL, "squat.method");
    o = method(FW_SQUAT_HUUSKA);
    o.huuska_k1 = 0.5;
    expect_error(&s, &g, 2.0, 5.0, &o, FW_EINVAL, "squat.huuska_k1");
    o = method(FW_SQUAT_HUUSKA);
    o.huuska_cs = -2.4;
    expect_error(&s, &g, 2.0, 5.0, &o, FW_EINVAL, "squat.huuska_cs");
    o = method(FW_SQUAT_BARRASS);
    o.gravity = NAN;
    expect_error(&s, &g, 2.0, 5.0, &o, FW_EINVAL, "gravity");
}
END_TEST

START_TEST(names)
{
    for (int m = 0; m < FW_SQUAT_METHOD_COUNT; m++) {
        fw_squat_method back;
        ck_assert_int_eq(fw_squat_method_parse(fw_squat_method_name((fw_squat_method)m), &back, NULL), FW_OK);
        ck_assert_int_eq(back, m);
    }
    fw_squat_method m;
    ck_assert_int_eq(fw_squat_method_parse("icorels", &m, NULL), FW_OK);
    ck_assert_int_eq(m, FW_SQUAT_HUUSKA);
    fw_error e = {0};
    ck_assert_int_eq(fw_squat_method_parse("tuck", &m, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "squat.method");
    ck_assert_int_eq(fw_squat_method_parse(NULL, &m, &e), FW_EINVAL);
    ck_assert_str_eq(fw_squat_method_name((fw_squat_method)99), "?");
    ck_assert_str_eq(fw_squat_method_name(FW_SQUAT_BARRASS), "barrass");
}
END_TEST

Suite *squat_suite(void)
{
    Suite *s = suite_create("squat");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, barrass_eq539_by_hand);
    tcase_add_test(tc, other_methods_by_hand);
    tcase_add_test(tc, zero_speed);
    tcase_add_test(tc, monotone_in_speed_and_blockage);
    tcase_add_test(tc, open_water);
    tcase_add_test(tc, huuska_restricted);
    tcase_add_test(tc, where_and_flags);
    tcase_add_test(tc, errors);
    tcase_add_test(tc, names);
    suite_add_tcase(s, tc);
    return s;
}
