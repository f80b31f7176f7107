/* Hull offsets, hydrostatics, resampling and the hull from particulars
 * (core/ship/hull.c, core/ship/hull_particulars.c; docs/strip_hull.md).
 *
 * Independent references used:
 *  - S175: the VERES (ShipX) data-check hydrostatics in
 *    /work/shared/data/s175-veres/input.hyd (a peer tool on the same offsets):
 *    displacement 24,609.62 t at rho 1.025 t/m^3, LCB 84.953 m forward of the
 *    AP, KB 5.207 m, C_B 0.569, C_W 0.709, C_M 0.966, GMl 204.436 m and GMt
 *    0.996 m with VCG 9.55 m.
 *  - box barge and V-section (wedge) prism: closed forms by hand.
 *  - the particulars method: the worked example of
 *    /work/shared/notes/strip-theory.md section 3 (L_R ~ 93.0 m, L_E ~ 59.4 m,
 *    parallel middle body ~ 121.7 m), alpha/mu by a naive Simpson integration
 *    inside the test.
 *  - resampling: a naive reference inside the test that integrates the
 *    piecewise-linear hull exactly (the hull the resampling interpolates).
 * Fixtures are read from $FW_FIXTURES (default "fixtures") + "/hull/...". */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixture.h"
#include "fairway/hull.h"
#include "ship/hull_internal.h"


Suite *hull_suite(void);

static char *read_fixture(const char *rel, size_t *len) { return fw_test_read_fixture(rel, len, 1); }

static fw_hull *load_csv(const char *rel, double lpp, fw_error *err)
{
    size_t len = 0;
    char *text = read_fixture(rel, &len);
    fw_hull *h = fw_hull_from_csv(text, len, lpp, err);
    free(text);
    return h;
}

static fw_hull *s175(void)
{
    fw_error e = {0};
    fw_hull *h = load_csv("hull/s175_offsets.csv", 175.0, &e);
    ck_assert_msg(h != NULL, "%s: %s", e.field, e.message);
    return h;
}

static fw_hydrostatics hydro(const fw_hull *h, double t, double kg)
{
    fw_hydrostatics hs;
    fw_error e = {0};
    int rc = fw_hull_hydrostatics(h, t, 1025.0, kg, &hs, &e);
    ck_assert_msg(rc == FW_OK, "%s: %s", e.field, e.message);
    return hs;
}

#define REL(a, b) (fabs((a) - (b)) / fabs(b))

/* ------------------------------------------------------------------ */
/* S175 against VERES                                                  */

START_TEST(s175_matches_veres)
{
    fw_hull *h = s175();
    ck_assert_uint_eq(fw_hull_n_stations(h), 24);
    ck_assert_double_eq_tol(fw_hull_max_draft(h), 11.0, 1e-12);
    fw_hydrostatics hs = hydro(h, 9.5, 9.55);
    /* the acceptance of docs/strip_hull.md: within 0.5 % of VERES */
    ck_assert_msg(REL(hs.displacement_kg / 1000.0, 24609.62) < 0.005, "displacement %.2f t", hs.displacement_kg / 1000.0);
    ck_assert_msg(REL(hs.lcb_m + 87.5, 84.953) < 0.005, "LCB %.3f m from AP", hs.lcb_m + 87.5);
    ck_assert_msg(REL(hs.kb_m, 5.207) < 0.005, "KB %.4f", hs.kb_m);
    ck_assert_msg(REL(hs.cb, 0.569) < 0.005, "Cb %.4f", hs.cb);
    ck_assert_msg(REL(hs.cwp, 0.709) < 0.005, "Cw %.4f", hs.cwp);
    ck_assert_msg(REL(hs.cm, 0.966) < 0.005, "Cm %.4f", hs.cm);
    ck_assert_msg(REL(hs.gml_lcb_m, 204.436) < 0.005, "GMl %.3f", hs.gml_lcb_m);
    ck_assert_msg(REL(hs.gmt_m, 0.996) < 0.005, "GMt %.4f", hs.gmt_m);
    ck_assert_msg(REL(hs.cp, 0.589) < 0.005, "Cp %.4f", hs.cp);
    /* achieved (docs/strip_hull.md): displacement +0.025 %, LCB and KB to the printed digits */
    ck_assert_msg(REL(hs.displacement_kg / 1000.0, 24609.62) < 0.0005, "displacement %.2f t", hs.displacement_kg / 1000.0);
    ck_assert_double_eq_tol(hs.lcb_m + 87.5, 84.953, 0.001);
    ck_assert_double_eq_tol(hs.kb_m, 5.207, 0.0005);
    ck_assert_double_eq_tol(hs.bwl_m, 25.4, 1e-9);
    /* GM_L about the LCF is smaller by A_wp (LCF - LCB)^2 / V (parallel axes) */
    double d = hs.lcf_m - hs.lcb_m;
    ck_assert_double_eq_tol(hs.gml_lcb_m - hs.gml_m, hs.awp_m2 * d * d / hs.volume_m3, 1e-9);
    ck_assert_double_eq_tol(hs.gml_m, hs.kb_m + hs.bml_m - 9.55, 1e-9);
    ck_assert_double_eq_tol(hs.cp, hs.cb / hs.cm, 1e-12);
    /* the aftmost station (1.66 m aft of the AP) has a wetted transom at 9.5 m:
     * keel 9.02 m above base, waterline half-breadth 0.85 m (an offset) */
    double y[64], z[64];
    size_t n = 0;
    fw_error e = {0};
    ck_assert_int_eq(fw_hull_section_contour(h, 0, 9.5, y, z, 64, &n, &e), FW_OK);
    ck_assert_double_eq_tol(fw_hull_station_x(h, 0), -89.1625, 1e-12);
    ck_assert_uint_ge(n, 2);
    ck_assert_double_eq_tol(z[0], 9.02 - 9.5, 1e-12);
    ck_assert_double_eq(y[0], 0.0);
    ck_assert_double_eq(z[n - 1], 0.0);
    ck_assert_double_eq_tol(y[n - 1], 0.85, 1e-12);
    /* but not at 8.5 m (the keels of the three aftmost stations are at 8.2, 8.72, 9.02 m) */
    ck_assert_int_eq(fw_hull_section_contour(h, 0, 8.5, y, z, 64, &n, &e), FW_OK);
    ck_assert_uint_eq(n, 0);
    fw_hull_free(h);
}
END_TEST

START_TEST(s175_midship_contour)
{
    fw_hull *h = s175();
    size_t mid = 12;
    ck_assert_double_eq_tol(fw_hull_station_x(h, mid), 0.0, 1e-12);
    double y[64], z[64];
    size_t n = 0;
    fw_error e = {0};
    ck_assert_int_eq(fw_hull_section_contour(h, mid, 9.5, y, z, 64, &n, &e), FW_OK);
    /* offsets of station 13 below 9.5 m: (0,0) (4.95,.14) (9.91,.27) (10.96,.5) (11.74,1) (12.44,2)
     * (12.68,3) (12.7,4), then the waterline point (12.7, 9.5): 9 points */
    ck_assert_uint_eq(n, 9);
    ck_assert_double_eq(y[0], 0.0);
    ck_assert_double_eq_tol(z[0], -9.5, 1e-12);
    ck_assert_double_eq_tol(y[1], 4.95, 1e-12);
    ck_assert_double_eq_tol(z[1], 0.14 - 9.5, 1e-12);
    ck_assert_double_eq_tol(y[8], 12.7, 1e-12);
    ck_assert_double_eq(z[8], 0.0);
    for (size_t k = 1; k < n; k++) ck_assert(z[k] >= z[k - 1]);
    /* too small a buffer: FW_ERANGE "cap" and the size needed */
    ck_assert_int_eq(fw_hull_section_contour(h, mid, 9.5, y, z, 3, &n, &e), FW_ERANGE);
    ck_assert_str_eq(e.field, "cap");
    ck_assert_uint_eq(n, 9);
    /* drafts outside (0, max_draft] */
    ck_assert_int_eq(fw_hull_section_contour(h, mid, 11.5, y, z, 64, &n, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "draft_m");
    ck_assert_int_eq(fw_hull_section_contour(h, mid, 0.0, y, z, 64, &n, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "draft_m");
    ck_assert_int_eq(fw_hull_section_contour(h, 24, 9.5, y, z, 64, &n, &e), FW_EINVAL);
    fw_hydrostatics hs;
    ck_assert_int_eq(fw_hull_hydrostatics(h, 11.01, 1025.0, NAN, &hs, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "draft_m");
    ck_assert_ptr_nonnull(strstr(e.message, "highest offset"));
    ck_assert_int_eq(fw_hull_hydrostatics(h, 9.5, 0.0, NAN, &hs, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "rho_kg_m3");
    ck_assert_int_eq(fw_hull_hydrostatics(h, 9.5, 1025.0, NAN, &hs, &e), FW_OK);
    ck_assert(isnan(hs.gml_m) && isnan(hs.gmt_m) && isnan(hs.gml_lcb_m));
    fw_hull_free(h);
}
END_TEST

/* ------------------------------------------------------------------ */
/* closed forms                                                        */

/* prismatic hull: n stations uniformly over [-L/2, L/2], each with the same contour */
static fw_hull *prism(size_t n, double lpp, const double *yc, const double *zc, size_t m, int reverse)
{
    double *x = malloc(n * sizeof *x), *y = malloc(n * m * sizeof *y), *z = malloc(n * m * sizeof *z);
    size_t *np = malloc(n * sizeof *np);
    for (size_t i = 0; i < n; i++) {
        x[i] = -0.5 * lpp + lpp * (double)i / (double)(n - 1);
        np[i] = m;
        for (size_t j = 0; j < m; j++) {
            size_t q = reverse ? m - 1 - j : j;
            y[i * m + j] = yc[q];
            z[i * m + j] = zc[q];
        }
    }
    fw_error e = {0};
    fw_hull *h = fw_hull_from_offsets(n, x, np, y, z, lpp, &e);
    ck_assert_msg(h != NULL, "%s: %s", e.field, e.message);
    free(x);
    free(y);
    free(z);
    free(np);
    return h;
}

START_TEST(box_barge)
{
    /* L 100, B 20, depth 10, T 6: V = L B T, KB = T/2, A_wp = L B, I_T = B^3 L / 12,
     * I_L by the trapezoidal rule on x^2 (exact for the rule): B (L^3/12 + L h^2/6), h = L/(n-1) */
    const double yc[] = {0.0, 10.0, 10.0}, zc[] = {0.0, 0.0, 10.0};
    const double L = 100.0, B = 20.0, T = 6.0;
    fw_hull *h = prism(11, L, yc, zc, 3, 0);
    fw_hydrostatics hs = hydro(h, T, 5.0);
    ck_assert_double_eq_tol(hs.volume_m3, L * B * T, 1e-9);
    ck_assert_double_eq_tol(hs.displacement_kg, 1025.0 * L * B * T, 1e-6);
    ck_assert_double_eq_tol(hs.lcb_m, 0.0, 1e-12);
    ck_assert_double_eq_tol(hs.kb_m, T / 2.0, 1e-12);
    ck_assert_double_eq_tol(hs.awp_m2, L * B, 1e-9);
    ck_assert_double_eq_tol(hs.lcf_m, 0.0, 1e-12);
    ck_assert_double_eq_tol(hs.it_m4, B * B * B * L / 12.0, 1e-6);
    double hh = L / 10.0;
    ck_assert_double_eq_tol(hs.il_m4, B * (L * L * L / 12.0 + L * hh * hh / 6.0), 1e-5);
    ck_assert_double_eq_tol(hs.bmt_m, B * B / (12.0 * T), 1e-12);
    ck_assert_double_eq_tol(hs.gmt_m, T / 2.0 + B * B / (12.0 * T) - 5.0, 1e-12);
    ck_assert_double_eq_tol(hs.cb, 1.0, 1e-12);
    ck_assert_double_eq_tol(hs.cm, 1.0, 1e-12);
    ck_assert_double_eq_tol(hs.cwp, 1.0, 1e-12);
    ck_assert_double_eq_tol(hs.cp, 1.0, 1e-12);
    ck_assert_double_eq_tol(hs.lwl_m, L, 1e-12);
    ck_assert_double_eq_tol(hs.bwl_m, B, 1e-12);
    ck_assert_double_eq_tol(hs.am_m2, B * T, 1e-12);
    fw_hull_free(h);
    /* fine stations: I_L -> B L^3 / 12 (relative error 2 h^2 / L^2 = 5e-5 for 201 stations) */
    h = prism(201, L, yc, zc, 3, 0);
    hs = hydro(h, T, NAN);
    ck_assert_msg(REL(hs.il_m4, B * L * L * L / 12.0) < 5.01e-5, "I_L %.6e", hs.il_m4);
    ck_assert_msg(REL(hs.il_m4, B * L * L * L / 12.0) > 4.99e-5, "I_L %.6e", hs.il_m4);
    fw_hull_free(h);
    /* the same barge from the CSV fixture (first station deck -> keel) */
    fw_error e = {0};
    h = load_csv("hull/box_barge.csv", L, &e);
    ck_assert_msg(h != NULL, "%s", e.message);
    hs = hydro(h, T, NAN);
    ck_assert_double_eq_tol(hs.volume_m3, L * B * T, 1e-9);
    ck_assert_double_eq_tol(hs.kb_m, T / 2.0, 1e-12);
    hh = L / 4.0;
    ck_assert_double_eq_tol(hs.il_m4, B * (L * L * L / 12.0 + L * hh * hh / 6.0), 1e-5);
    /* T = depth (the highest offset) is allowed */
    hs = hydro(h, 10.0, NAN);
    ck_assert_double_eq_tol(hs.volume_m3, L * B * 10.0, 1e-9);
    fw_hull_free(h);
}
END_TEST

START_TEST(wedge_prism)
{
    /* V section from the keel (0, 0) to (10, 10): at T the waterline breadth is b = 2 T, the area
     * b T / 2 = T^2, the centroid 2T/3 above the keel, I_T = b^3 L / 12, C_M = C_B = 1/2, C_WP = 1 */
    const double yc[] = {0.0, 10.0}, zc[] = {0.0, 10.0};
    const double L = 80.0, T = 6.0, b = 2.0 * T;
    fw_hull *h = prism(9, L, yc, zc, 2, 0);
    fw_hydrostatics hs = hydro(h, T, NAN);
    ck_assert_double_eq_tol(hs.volume_m3, T * T * L, 1e-9);
    ck_assert_double_eq_tol(hs.kb_m, 2.0 * T / 3.0, 1e-12);
    ck_assert_double_eq_tol(hs.awp_m2, b * L, 1e-9);
    ck_assert_double_eq_tol(hs.it_m4, b * b * b * L / 12.0, 1e-6);
    ck_assert_double_eq_tol(hs.bmt_m, b * b / (6.0 * T), 1e-12);
    ck_assert_double_eq_tol(hs.cm, 0.5, 1e-12);
    ck_assert_double_eq_tol(hs.cb, 0.5, 1e-12);
    ck_assert_double_eq_tol(hs.cwp, 1.0, 1e-12);
    ck_assert_double_eq_tol(hs.cp, 1.0, 1e-12);
    ck_assert_double_eq_tol(hs.bwl_m, b, 1e-12);
    /* the wetted contour: keel at -T, waterline point (T, 0) */
    double y[8], z[8];
    size_t n = 0;
    fw_error e = {0};
    ck_assert_int_eq(fw_hull_section_contour(h, 4, T, y, z, 8, &n, &e), FW_OK);
    ck_assert_uint_eq(n, 2);
    ck_assert_double_eq_tol(z[0], -T, 1e-12);
    ck_assert_double_eq_tol(y[1], T, 1e-12);
    fw_hull_free(h);
}
END_TEST

START_TEST(orientation_and_flat_bottom)
{
    /* keel -> deck, deck -> keel and a contour without the centre-plane keel point all give the
     * same hull (the reader reverses and adds (0, z_keel)) */
    const double yc[] = {0.0, 4.0, 7.5, 9.0, 9.5, 8.0}, zc[] = {0.0, 0.2, 1.0, 3.0, 8.0, 12.0};
    fw_hull *a = prism(7, 60.0, yc, zc, 6, 0);
    fw_hull *b = prism(7, 60.0, yc, zc, 6, 1);
    fw_hydrostatics ha = hydro(a, 7.0, 6.0), hb = hydro(b, 7.0, 6.0);
    ck_assert_double_eq(ha.volume_m3, hb.volume_m3);
    ck_assert_double_eq(ha.kb_m, hb.kb_m);
    ck_assert_double_eq(ha.it_m4, hb.it_m4);
    ck_assert_double_eq(ha.gml_m, hb.gml_m);
    /* the S175 (given deck -> keel) reversed point by point into keel -> deck */
    fw_hull *s = s175();
    size_t ns = fw_hull_n_stations(s);
    double x[32], ys[512], zs[512];
    size_t np[32], k = 0;
    for (size_t i = 0; i < ns; i++) {
        const double *py, *pz;
        size_t m = fw_hull_station_points(s, i, &py, &pz);
        x[i] = fw_hull_station_x(s, i);
        np[i] = m;
        for (size_t j = 0; j < m; j++, k++) {
            ys[k] = py[j];
            zs[k] = pz[j];
        }
    }
    fw_error e = {0};
    fw_hull *s2 = fw_hull_from_offsets(ns, x, np, ys, zs, 175.0, &e);
    ck_assert_ptr_nonnull(s2);
    fw_hydrostatics h1 = hydro(s, 9.5, 9.55), h2 = hydro(s2, 9.5, 9.55);
    ck_assert_double_eq(h1.volume_m3, h2.volume_m3);
    ck_assert_double_eq(h1.lcb_m, h2.lcb_m);
    ck_assert_double_eq(h1.kb_m, h2.kb_m);
    ck_assert_double_eq(h1.il_m4, h2.il_m4);
    fw_hull_free(s);
    fw_hull_free(s2);
    /* flat bottom given without its centre-plane point */
    const double yf[] = {10.0, 10.0}, zf[] = {0.0, 10.0};
    fw_hull *f = prism(5, 100.0, yf, zf, 2, 0);
    fw_hydrostatics hf = hydro(f, 6.0, NAN);
    ck_assert_double_eq_tol(hf.volume_m3, 100.0 * 20.0 * 6.0, 1e-9);
    double y[8], z[8];
    size_t n = 0;
    ck_assert_int_eq(fw_hull_section_contour(f, 2, 6.0, y, z, 8, &n, &e), FW_OK);
    ck_assert_uint_eq(n, 3);
    ck_assert_double_eq(y[0], 0.0);
    ck_assert_double_eq_tol(z[0], -6.0, 1e-12);
    ck_assert_double_eq_tol(y[1], 10.0, 1e-12);
    ck_assert_double_eq_tol(z[1], -6.0, 1e-12);
    fw_hull_free(f);
    fw_hull_free(a);
    fw_hull_free(b);
}
END_TEST

/* ------------------------------------------------------------------ */
/* bad input                                                           */

static void expect_bad(size_t ns, const double *x, const size_t *np, const double *y, const double *z,
                       const char *field, const char *words)
{
    fw_error e = {0};
    fw_hull *h = fw_hull_from_offsets(ns, x, np, y, z, 100.0, &e);
    ck_assert_ptr_null(h);
    ck_assert_int_eq(e.code, FW_EINVAL);
    ck_assert_msg(strcmp(e.field, field) == 0, "field '%s' (expected '%s'): %s", e.field, field, e.message);
    ck_assert_msg(strstr(e.message, words) != NULL, "message '%s' lacks '%s'", e.message, words);
}

START_TEST(bad_offsets)
{
    const double y3[] = {0, 10, 10, 0, 10, 10, 0, 10, 10}, z3[] = {0, 0, 10, 0, 0, 10, 0, 0, 10};
    const size_t n3[] = {3, 3, 3};
    const double xo[] = {-50, 10, 0};
    expect_bad(3, xo, n3, y3, z3, "x_m", "out of order");
    const double xe[] = {-50, 0, 0};
    expect_bad(3, xe, n3, y3, z3, "x_m", "out of order");
    const double x3[] = {-50, 0, 50};
    const double yn[] = {0, 10, 10, 0, -1, 10, 0, 10, 10};
    expect_bad(3, x3, n3, yn, z3, "y_m", "negative half-breadth");
    /* a contour that crosses itself: (0,0) (10,0) (10,6) (4,2) (12,2) (12,10) */
    const double yc[] = {0, 10, 10, 0, 10, 10, 4, 12, 12, 0, 10, 10}, zc[] = {0, 0, 10, 0, 0, 6, 2, 2, 10, 0, 0, 10};
    const size_t nc[] = {3, 6, 3};
    expect_bad(3, x3, nc, yc, zc, "z_m", "crosses itself");
    /* doubling back along a line */
    const double yd[] = {0, 10, 10, 0, 10, 5, 10, 0, 10, 10}, zd[] = {0, 0, 10, 0, 0, 0, 10, 0, 0, 10};
    const size_t nd[] = {3, 4, 3};
    expect_bad(3, x3, nd, yd, zd, "z_m", "crosses itself");
    /* an overhang: z goes up and down without crossing */
    const double yv[] = {0, 10, 10, 0, 6, 10, 11, 0, 10, 10}, zv[] = {0, 0, 10, 0, 4, 3, 10, 0, 0, 10};
    const size_t nv[] = {3, 4, 3};
    expect_bad(3, x3, nv, yv, zv, "z_m", "not monotonic");
    const double znan[] = {0, 0, 10, 0, NAN, 10, 0, 0, 10};
    expect_bad(3, x3, n3, y3, znan, "z_m", "finite");
    const double zneg[] = {0, 0, 10, -1, 0, 10, 0, 0, 10};
    expect_bad(3, x3, n3, y3, zneg, "z_m", "base line");
    const size_t n1[] = {3, 1, 5};
    expect_bad(3, x3, n1, y3, z3, "n_points", "at least 2");
    const double zflat[] = {0, 0, 10, 5, 5, 5, 0, 0, 10};
    expect_bad(3, x3, n3, y3, zflat, "z_m", "same height");
    fw_error e = {0};
    ck_assert_ptr_null(fw_hull_from_offsets(3, x3, n3, y3, z3, -1.0, &e));
    ck_assert_str_eq(e.field, "lpp_m");
    ck_assert_ptr_null(fw_hull_from_offsets(1, x3, n3, y3, z3, 100.0, &e));
    ck_assert_str_eq(e.field, "n_station");
    fw_hull_free(NULL);
}
END_TEST

START_TEST(bad_csv_fixtures)
{
    static const struct {
        const char *file, *field, *words;
    } cases[] = {
        {"hull/bad/stations_out_of_order.csv", "x_m", "out of order"},
        {"hull/bad/self_crossing.csv", "z_m", "crosses itself"},
        {"hull/bad/overhang.csv", "z_m", "not monotonic"},
        {"hull/bad/negative_half_breadth.csv", "y_m", "negative half-breadth"},
        {"hull/bad/station_repeated.csv", "station", "appears again"},
        {"hull/bad/two_x_in_station.csv", "x_m", "one x per station"},
        {"hull/bad/one_point_station.csv", "station", "needs at least 2"},
        {"hull/bad/not_a_number.csv", "z_m", "not a finite number"},
        {"hull/bad/missing_column.csv", "file", "no column 'z_m'"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fw_error e = {0};
        fw_hull *h = load_csv(cases[i].file, 100.0, &e);
        ck_assert_msg(h == NULL, "%s accepted", cases[i].file);
        ck_assert_msg(strcmp(e.field, cases[i].field) == 0, "%s: field '%s': %s", cases[i].file, e.field, e.message);
        ck_assert_msg(strstr(e.message, cases[i].words) != NULL, "%s: '%s'", cases[i].file, e.message);
        ck_assert_msg(strstr(e.message, "line ") != NULL, "%s: no line in '%s'", cases[i].file, e.message);
    }
    /* the low offsets load, but 9.5 m is above them */
    fw_error e = {0};
    fw_hull *h = load_csv("hull/bad/low_offsets.csv", 175.0, &e);
    ck_assert_ptr_nonnull(h);
    fw_hydrostatics hs;
    ck_assert_int_eq(fw_hull_hydrostatics(h, 9.5, 1025.0, NAN, &hs, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "draft_m");
    fw_hull_free(h);
    const char *empty = "# nothing\n";
    ck_assert_ptr_null(fw_hull_from_csv(empty, strlen(empty), 100.0, &e));
    ck_assert_str_eq(e.field, "file");
}
END_TEST

/* ------------------------------------------------------------------ */
/* resampling                                                          */

/* Naive reference: the exact integrals of the hull whose contours vary linearly in x
 * at equal height between stations, by a 2000-step midpoint rule in x of the
 * linearly interpolated station values A, b, y_wl (which is what equal-height
 * interpolation gives). */
static void linear_hull_reference(const fw_hull *h, double t, double *v, double *il, double *it)
{
    size_t n = fw_hull_n_stations(h);
    double *a = malloc(n * sizeof *a), *yw = malloc(n * sizeof *yw);
    for (size_t i = 0; i < n; i++) {
        double y[128], z[128];
        size_t m = 0;
        fw_error e = {0};
        ck_assert_int_eq(fw_hull_section_contour(h, i, t, y, z, 128, &m, &e), FW_OK);
        double s = 0.0;
        for (size_t j = 0; j + 1 < m; j++) s += (z[j + 1] - z[j]) * (y[j] + y[j + 1]);
        a[i] = s;
        yw[i] = m ? y[m - 1] : 0.0;
    }
    double sv = 0.0, sb = 0.0, sxb = 0.0, sxxb = 0.0, sy3 = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        double x0 = fw_hull_station_x(h, i), x1 = fw_hull_station_x(h, i + 1);
        int steps = 2000;
        for (int k = 0; k < steps; k++) {
            double f = (k + 0.5) / steps, x = x0 + f * (x1 - x0), dx = (x1 - x0) / steps;
            double aa = (1 - f) * a[i] + f * a[i + 1], yy = (1 - f) * yw[i] + f * yw[i + 1];
            sv += aa * dx;
            sb += 2 * yy * dx;
            sxb += x * 2 * yy * dx;
            sxxb += x * x * 2 * yy * dx;
            sy3 += (2.0 / 3.0) * yy * yy * yy * dx;
        }
    }
    *v = sv;
    *il = sxxb - sxb * sxb / sb;
    *it = sy3;
    free(a);
    free(yw);
}

START_TEST(resample_s175)
{
    fw_hull *h = s175();
    fw_error e = {0};
    fw_hull *r = fw_hull_resample(h, 41, &e);
    ck_assert_msg(r != NULL, "%s", e.message);
    ck_assert_uint_eq(fw_hull_n_stations(r), 41);
    /* cosine spacing between the end stations, which are kept */
    double x0 = fw_hull_station_x(h, 0), x1 = fw_hull_station_x(h, 23);
    ck_assert_double_eq(fw_hull_station_x(r, 0), x0);
    ck_assert_double_eq(fw_hull_station_x(r, 40), x1);
    ck_assert_double_eq_tol(fw_hull_station_x(r, 20), 0.5 * (x0 + x1), 1e-9);
    ck_assert_double_eq_tol(fw_hull_station_x(r, 1), 0.5 * (x0 + x1) - 0.5 * (x1 - x0) * cos(FW_PI / 40.0), 1e-9);
    ck_assert_double_eq(fw_hull_max_draft(r), 11.0);
    fw_hydrostatics a = hydro(h, 9.5, 9.55), b = hydro(r, 9.5, 9.55);
    /* the brief's 0.3 %: */
    ck_assert_msg(REL(b.volume_m3, a.volume_m3) < 0.003, "V %.2f vs %.2f", b.volume_m3, a.volume_m3);
    ck_assert_msg(REL(b.kb_m, a.kb_m) < 0.003, "KB");
    ck_assert_msg(REL(b.awp_m2, a.awp_m2) < 0.003, "Awp");
    ck_assert_msg(REL(b.am_m2, a.am_m2) < 0.003, "Am");
    ck_assert_msg(REL(b.cb, a.cb) < 0.003 && REL(b.cm, a.cm) < 0.003 && REL(b.cwp, a.cwp) < 0.003 && REL(b.cp, a.cp) < 0.003,
                  "coefficients");
    ck_assert_msg(fabs(b.lcb_m - a.lcb_m) < 0.003 * 175.0 && fabs(b.lcf_m - a.lcf_m) < 0.003 * 175.0, "LCB/LCF");
    /* the waterplane moments follow the piecewise-linear hull, not the 24-station trapezoidal
     * rule (which differs from it by +0.6 % in I_T, -0.4 % in I_L): check them against the
     * exact integrals of that hull */
    double vr, ilr, itr;
    linear_hull_reference(h, 9.5, &vr, &ilr, &itr);
    ck_assert_msg(REL(b.volume_m3, vr) < 0.003, "V %.2f vs ref %.2f", b.volume_m3, vr);
    ck_assert_msg(REL(b.il_m4, ilr) < 0.003, "I_L %.5e vs ref %.5e", b.il_m4, ilr);
    ck_assert_msg(REL(b.it_m4, itr) < 0.003, "I_T %.5e vs ref %.5e", b.it_m4, itr);
    /* and the GM_L of VERES stays within its 0.5 % */
    ck_assert_msg(REL(b.gml_lcb_m, 204.436) < 0.005, "GMl %.3f", b.gml_lcb_m);
    fw_hull_free(r);
    /* more stations converge on the reference */
    r = fw_hull_resample(h, 201, &e);
    b = hydro(r, 9.5, NAN);
    ck_assert_msg(REL(b.volume_m3, vr) < 1e-4, "V %.3f vs ref %.3f", b.volume_m3, vr);
    ck_assert_msg(REL(b.il_m4, ilr) < 1e-3, "I_L %.5e vs ref %.5e", b.il_m4, ilr);
    ck_assert_msg(REL(b.it_m4, itr) < 1e-3, "I_T %.5e vs ref %.5e", b.it_m4, itr);
    fw_hull_free(r);
    ck_assert_ptr_null(fw_hull_resample(h, 1, &e));
    ck_assert_str_eq(e.field, "n_station");
    fw_hull_free(h);
}
END_TEST

START_TEST(resample_interpolates_at_equal_height)
{
    /* two box stations of half-breadth 10 (keel at 0) and 6 (keel at 2): at the midpoint the
     * contour is y = 5 below z = 2 (half of the first, the second absent), 8 above */
    const double x[] = {-10.0, 10.0};
    const size_t np[] = {3, 3};
    const double y[] = {0, 10, 10, 0, 6, 6}, z[] = {0, 0, 10, 2, 2, 10};
    fw_error e = {0};
    fw_hull *h = fw_hull_from_offsets(2, x, np, y, z, 20.0, &e);
    ck_assert_ptr_nonnull(h);
    fw_hull *r = fw_hull_resample(h, 3, &e);
    ck_assert_msg(r != NULL, "%s", e.message);
    ck_assert_double_eq_tol(fw_hull_station_x(r, 1), 0.0, 1e-12);
    double yy[16], zz[16];
    size_t n = 0;
    ck_assert_int_eq(fw_hull_section_contour(r, 1, 6.0, yy, zz, 16, &n, &e), FW_OK);
    double area = 0.0;
    for (size_t j = 0; j + 1 < n; j++) area += (zz[j + 1] - zz[j]) * (yy[j] + yy[j + 1]);
    /* full area at T = 6: 2 * (5 * 2 + 8 * 4) = 84 = mean of 120 and 48 */
    ck_assert_double_eq_tol(area, 84.0, 1e-12);
    ck_assert_double_eq_tol(yy[n - 1], 8.0, 1e-12);
    fw_hull_free(r);
    fw_hull_free(h);
}
END_TEST

/* ------------------------------------------------------------------ */
/* hull from particulars                                               */

static double simpson_end(double a0, double p, int moment)
{
    int n = 20000;
    double s = 0.0;
    for (int k = 0; k <= n; k++) {
        double u = (double)k / n, f = a0 + (1 - a0) * (1 - pow(1 - u, p));
        if (moment) f *= u;
        s += f * (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2));
    }
    return s / (3.0 * n);
}

START_TEST(area_curve_note_example)
{
    /* alpha and mu of the note against a naive Simpson integration */
    const double ps[] = {1.0, 1.7, 2.0, 3.5};
    for (int i = 0; i < 4; i++) {
        ck_assert_double_eq_tol(fw_area_curve_alpha(0.05, ps[i]), simpson_end(0.05, ps[i], 0), 1e-9);
        ck_assert_double_eq_tol(fw_area_curve_mu(0.05, ps[i]), simpson_end(0.05, ps[i], 1), 1e-9);
    }
    /* the note: L 274, C_B 0.8142, C_M 0.995, LCB 2 % L forward, p 2, a_F 0.05, a_A 0
     * -> L_R ~ 93.0 m, L_E ~ 59.4 m, parallel middle body ~ 121.7 m */
    fw_area_curve c = {274.0, 0.0, 0.0, 2.0, 2.0, 0.0, 0.05};
    fw_error e = {0};
    ck_assert_int_eq(fw_area_curve_solve(&c, 0.8142 / 0.995, 137.0 + 0.02 * 274.0, &e), FW_OK);
    ck_assert_double_eq_tol(c.l_run, 93.0, 0.05);
    ck_assert_double_eq_tol(c.l_entrance, 59.4, 0.05);
    ck_assert_double_eq_tol(274.0 - c.l_run - c.l_entrance, 121.7, 0.05);
    /* and the curve integrates (naively) to C_P and the LCB */
    double s = 0.0, sx = 0.0;
    int n = 27400;
    for (int k = 0; k < n; k++) {
        double x = (k + 0.5) * 274.0 / n, a = fw_area_curve_eval(&c, x);
        s += a * 274.0 / n;
        sx += x * a * 274.0 / n;
    }
    ck_assert_double_eq_tol(s / 274.0, 0.8142 / 0.995, 1e-6);
    ck_assert_double_eq_tol(sx / s, 137.0 + 5.48, 1e-4);
}
END_TEST

static fw_hull_particulars parts(double L, double B, double T, double cb)
{
    fw_hull_particulars p = {L, B, T, cb, NAN, NAN, NAN, 0};
    return p;
}

static void check_reproduces(const fw_hull_particulars *p, double cm, double cwp, double lcb)
{
    fw_error e = {0};
    fw_hull *h = fw_hull_from_particulars(p, &e);
    ck_assert_msg(h != NULL, "%s: %s", e.field, e.message);
    ck_assert_uint_eq(fw_hull_n_stations(h), p->n_station ? p->n_station : 41);
    ck_assert_double_eq_tol(fw_hull_max_draft(h), 1.5 * p->draft_m, 1e-9);
    fw_hydrostatics hs = hydro(h, p->draft_m, NAN);
    double lbt = p->lpp_m * p->beam_m * p->draft_m;
    /* stated tolerance 1e-4 relative (docs/strip_hull.md: the discrete equations are solved) */
    ck_assert_msg(REL(hs.volume_m3, p->cb * lbt) < 1e-4, "V %.3f vs %.3f", hs.volume_m3, p->cb * lbt);
    ck_assert_msg(REL(hs.cb, p->cb) < 1e-4, "cb %.6f", hs.cb);
    ck_assert_msg(REL(hs.cm, cm) < 1e-4, "cm %.6f vs %.6f", hs.cm, cm);
    ck_assert_msg(REL(hs.cwp, cwp) < 1e-4, "cwp %.6f vs %.6f", hs.cwp, cwp);
    ck_assert_msg(fabs(hs.lcb_m - lcb) < 1e-4 * p->lpp_m, "lcb %.4f vs %.4f", hs.lcb_m, lcb);
    ck_assert_double_eq_tol(hs.bwl_m, p->beam_m, 1e-9);
    /* every station's wetted contour is usable: closed ends have none */
    size_t n = fw_hull_n_stations(h), wet = 0;
    for (size_t i = 0; i < n; i++) {
        double y[128], z[128];
        size_t m = 0;
        ck_assert_int_eq(fw_hull_section_contour(h, i, p->draft_m, y, z, 128, &m, &e), FW_OK);
        if (m) {
            wet++;
            ck_assert_double_eq(y[0], 0.0);
            ck_assert_double_eq(z[m - 1], 0.0);
        }
    }
    ck_assert_uint_eq(wet, n - 2);
    fw_hull_free(h);
}

START_TEST(particulars_reproduce)
{
    /* S175-like (all given: the VERES coefficients) */
    fw_hull_particulars p = parts(175.0, 25.4, 9.5, 0.5687);
    p.cm = 0.9662;
    p.cwp = 0.7089;
    p.lcb_m = -2.547;
    check_reproduces(&p, 0.9662, 0.7089, -2.547);
    /* Cam Pha 65,000 DWT bulk carrier (thesis Table 5.1), defaults: C_M (Kerlen), C_WP = (1+2 C_B)/3,
     * LCB = (-13.5 + 19.4 C_P) % L */
    p = parts(274.0, 32.0, 13.0, 0.8142);
    double cm = 1.006 - 0.0056 * pow(0.8142, -3.56), cp = 0.8142 / cm;
    check_reproduces(&p, cm, (1.0 + 2.0 * 0.8142) / 3.0, (-13.5 + 19.4 * cp) / 100.0 * 274.0);
    /* the same with the project's C_M 0.98 and 31 stations */
    p.cm = 0.98;
    p.n_station = 31;
    cp = 0.8142 / 0.98;
    check_reproduces(&p, 0.98, (1.0 + 2.0 * 0.8142) / 3.0, (-13.5 + 19.4 * cp) / 100.0 * 274.0);
    /* a fine hull (p below 2) and a full one with an LCB far forward (p above 2) */
    p = parts(100.0, 16.0, 5.0, 0.52);
    p.cm = 0.95;
    check_reproduces(&p, 0.95, (1.0 + 1.04) / 3.0, fmax(-13.5 + 19.4 * 0.52 / 0.95, -5.0) / 100.0 * 100.0);
    p = parts(300.0, 50.0, 18.0, 0.90);
    p.lcb_m = 0.03 * 300.0;
    cm = 1.006 - 0.0056 * pow(0.9, -3.56);
    check_reproduces(&p, cm, (1.0 + 1.8) / 3.0, 9.0);
}
END_TEST

START_TEST(particulars_bad)
{
    fw_error e = {0};
    fw_hull_particulars p = parts(274.0, 32.0, 13.0, 0.30);
    ck_assert_ptr_null(fw_hull_from_particulars(&p, &e));
    ck_assert_str_eq(e.field, "cb");
    p = parts(274.0, 32.0, -13.0, 0.8);
    ck_assert_ptr_null(fw_hull_from_particulars(&p, &e));
    ck_assert_str_eq(e.field, "draft_m");
    p = parts(274.0, 0.0, 13.0, 0.8);
    ck_assert_ptr_null(fw_hull_from_particulars(&p, &e));
    ck_assert_str_eq(e.field, "beam_m");
    p = parts(274.0, 32.0, 13.0, 0.8);
    p.cwp = 0.80; /* <= C_P */
    ck_assert_ptr_null(fw_hull_from_particulars(&p, &e));
    ck_assert_str_eq(e.field, "cwp");
    p = parts(274.0, 32.0, 13.0, 0.8);
    p.cm = 0.79;
    ck_assert_ptr_null(fw_hull_from_particulars(&p, &e));
    ck_assert_str_eq(e.field, "cm");
    p = parts(274.0, 32.0, 13.0, 0.8);
    p.lcb_m = 0.2 * 274.0;
    ck_assert_ptr_null(fw_hull_from_particulars(&p, &e));
    ck_assert_str_eq(e.field, "lcb_m");
    /* reachable in range but not by any area curve: C_P 0.92 with LCB 8 % forward */
    p = parts(100.0, 20.0, 5.0, 0.92);
    p.lcb_m = 8.0;
    ck_assert_ptr_null(fw_hull_from_particulars(&p, &e));
    ck_assert_str_eq(e.field, "lcb_m");
    p = parts(274.0, 32.0, 13.0, 0.8);
    p.n_station = 3;
    ck_assert_ptr_null(fw_hull_from_particulars(&p, &e));
    ck_assert_str_eq(e.field, "n_station");
}
END_TEST

Suite *hull_suite(void)
{
    Suite *s = suite_create("hull");
    TCase *tc = tcase_create("hull");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, s175_matches_veres);
    tcase_add_test(tc, s175_midship_contour);
    tcase_add_test(tc, box_barge);
    tcase_add_test(tc, wedge_prism);
    tcase_add_test(tc, orientation_and_flat_bottom);
    tcase_add_test(tc, bad_offsets);
    tcase_add_test(tc, bad_csv_fixtures);
    tcase_add_test(tc, resample_s175);
    tcase_add_test(tc, resample_interpolates_at_equal_height);
    tcase_add_test(tc, area_curve_note_example);
    tcase_add_test(tc, particulars_reproduce);
    tcase_add_test(tc, particulars_bad);
    suite_add_tcase(s, tc);
    return s;
}
