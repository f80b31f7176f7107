/* Wave spectra and moments.
 * Expected values: closed forms of the moments (m_n = (a/4) b^((n-4)/4) Gamma(1-n/4)
 * for S = a w^-5 exp(-b w^-4), derived by the substitution u = b w^-4), the
 * stated Eq. 5.38 check (Hs = 2 m, Tz = 8 s: m0 = 0.24950 m^2), an
 * independent fine-grid quadrature written in this test, and the published
 * Goda/DNV approximation of the JONSWAP normalisation. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "fairway.h"


/* naive composite Simpson of w^n S(w) on [lo, hi] with m (even) intervals,
 * in log-frequency to resolve the steep low-frequency flank */
static double ref_moment(const fw_spectrum *s, int n, double lo, double hi, int m)
{
    double a = log(lo), b = log(hi), h = (b - a) / m, sum = 0.0;
    for (int i = 0; i <= m; i++) {
        double w = exp(a + h * i);
        double f = pow(w, n + 1) * fw_spectrum_eval(s, w); /* dw = w du */
        sum += (i == 0 || i == m) ? f : (i % 2 ? 4.0 * f : 2.0 * f);
    }
    return sum * h / 3.0;
}

static fw_spectrum make(fw_spectrum_kind k, double hs, double tz, double tp, double gamma)
{
    fw_sea_params p = {k, hs, tz, tp, gamma};
    fw_spectrum s;
    fw_error err = {0};
    ck_assert_msg(fw_spectrum_init(&s, &p, &err) == FW_OK, "%s", err.message);
    return s;
}

START_TEST(pm_modified_eq_5_38)
{
    fw_spectrum s = make(FW_SPECTRUM_PM_MODIFIED, 2.0, 8.0, 0.0, 0.0);
    /* pointwise: Eq. 5.38 as printed */
    for (double w = 0.2; w < 3.0; w += 0.1) {
        double e = 124.0 * 4.0 / (pow(8.0, 4) * pow(w, 5)) * exp(-497.0 / pow(w * 8.0, 4));
        /* rounding of the exponent's argument (up to ~76 here) is amplified by it */
        ck_assert_double_eq_tol(fw_spectrum_eval(&s, w), e, 1e-13 * e + 1e-300);
    }
    /* m0 = 124 Hs^2 / (4 * 497) exactly */
    double m0 = 124.0 * 4.0 / (4.0 * 497.0);
    ck_assert_double_eq_tol(fw_spectrum_moment_exact(&s, 0), m0, 1e-15);
    ck_assert_double_eq_tol(ref_moment(&s, 0, 0.05, 200.0, 20000), m0, 1e-9);
    /* Tz from the exact moments: 2 pi Tz / (497 pi)^(1/4) (0.045% below Tz) */
    double tz = 2.0 * FW_PI * sqrt(fw_spectrum_moment_exact(&s, 0) / fw_spectrum_moment_exact(&s, 2));
    ck_assert_double_eq_tol(tz, 2.0 * FW_PI * 8.0 / pow(497.0 * FW_PI, 0.25), 1e-12);
    ck_assert_double_eq_tol(fw_spectrum_moment_exact(&s, 2), ref_moment(&s, 2, 0.05, 2e4, 40000), 1e-6);
    ck_assert_double_eq_tol(fw_spectrum_moment_exact(&s, -1), ref_moment(&s, -1, 0.05, 200.0, 20000), 1e-9);
    ck_assert(isinf(fw_spectrum_moment_exact(&s, 4)));
    /* peak at wp^4 = (4/5) 497 / Tz^4 */
    double wp = pow(0.8 * 497.0, 0.25) / 8.0;
    ck_assert_double_eq_tol(s.wp_rad_s, wp, 1e-15);
    ck_assert(fw_spectrum_eval(&s, wp) > fw_spectrum_eval(&s, wp * (1 + 1e-4)));
    ck_assert(fw_spectrum_eval(&s, wp) > fw_spectrum_eval(&s, wp * (1 - 1e-4)));
}
END_TEST

/* The Eq. 5.38 check (Hs = 2 m, Tz = 8 s), on the CLI's default grid (400 points, 0.1 wp .. 20 wp). */
START_TEST(pm_modified_sampled_moments)
{
    fw_spectrum s = make(FW_SPECTRUM_PM_MODIFIED, 2.0, 8.0, 0.0, 0.0);
    enum { N = 400 };
    double w[N], v[N];
    ck_assert_int_eq(fw_grid_uniform(0.1 * s.wp_rad_s, 20.0 * s.wp_rad_s, N, w, NULL), FW_OK);
    fw_spectrum_eval_n(&s, w, v, N);
    fw_moments m;
    ck_assert_int_eq(fw_moments_sampled(w, v, N, 0, &m, NULL), FW_OK);
    ck_assert(fabs(m.m0 / 0.24950 - 1.0) < 1e-3);
    ck_assert(fabs(m.tz_s / 8.0 - 1.0) < 5e-3);
    ck_assert_double_eq_tol(m.hm0_m, 4.0 * sqrt(m.m0), 1e-15);
    ck_assert_double_eq_tol(m.t01_s, 2.0 * FW_PI * m.m0 / m.m1, 1e-12);
    ck_assert_double_eq_tol(m.te_s, 2.0 * FW_PI * m.m_1 / m.m0, 1e-12);
    ck_assert(fabs(m.tp_s - 2.0 * FW_PI / s.wp_rad_s) < 2.0 * FW_PI / s.wp_rad_s * 0.03); /* grid spacing */
    /* Simpson on the same grid agrees with the trapezoid rule closely */
    fw_moments ms;
    ck_assert_int_eq(fw_moments_sampled(w, v, N, 1, &ms, NULL), FW_OK);
    ck_assert(fabs(ms.m0 / m.m0 - 1.0) < 1e-4);
}
END_TEST

START_TEST(bretschneider_closed_forms)
{
    fw_spectrum s = make(FW_SPECTRUM_BRETSCHNEIDER, 3.0, 0.0, 10.0, 0.0);
    ck_assert_double_eq_tol(fw_spectrum_moment_exact(&s, 0), 9.0 / 16.0, 1e-15);
    ck_assert_double_eq_tol(ref_moment(&s, 0, 0.05, 400.0, 20000), 9.0 / 16.0, 1e-9);
    ck_assert_double_eq_tol(s.wp_rad_s, 2.0 * FW_PI / 10.0, 1e-15);
    /* given Tz instead: the spectral moments return that Tz exactly */
    fw_spectrum z = make(FW_SPECTRUM_BRETSCHNEIDER, 3.0, 7.0, 0.0, 0.0);
    double tz = 2.0 * FW_PI * sqrt(fw_spectrum_moment_exact(&z, 0) / fw_spectrum_moment_exact(&z, 2));
    ck_assert_double_eq_tol(tz, 7.0, 1e-12);
    /* the modified PM of Eq. 5.38 is a Bretschneider shape with its own m0 */
    fw_spectrum p = make(FW_SPECTRUM_PM_MODIFIED, 3.0, 7.0, 0.0, 0.0);
    fw_spectrum b = make(FW_SPECTRUM_BRETSCHNEIDER, 3.0, 0.0, 2.0 * FW_PI / p.wp_rad_s, 0.0);
    for (double w = 0.3; w < 3.0; w += 0.1) {
        double ratio = fw_spectrum_eval(&p, w) / fw_spectrum_eval(&b, w);
        ck_assert_double_eq_tol(ratio, 124.0 / 497.0 * 4.0, 1e-12);
    }
    /* PM-modified given tp_s: the same spectrum as given the equivalent tz_s */
    fw_spectrum q = make(FW_SPECTRUM_PM_MODIFIED, 3.0, 0.0, 2.0 * FW_PI / p.wp_rad_s, 0.0);
    ck_assert_double_eq_tol(q.b, p.b, 1e-14 * p.b);
}
END_TEST

START_TEST(jonswap_normalisation)
{
    fw_spectrum b = make(FW_SPECTRUM_BRETSCHNEIDER, 2.5, 0.0, 9.0, 0.0);
    fw_spectrum j1 = make(FW_SPECTRUM_JONSWAP, 2.5, 0.0, 9.0, 1.0);
    for (double w = 0.3; w < 3.0; w += 0.05)
        ck_assert_double_eq_tol(fw_spectrum_eval(&j1, w), fw_spectrum_eval(&b, w), 1e-15);
    const double gammas[] = {1.5, 3.3, 7.0, 20.0};
    for (size_t i = 0; i < 4; i++) {
        fw_spectrum j = make(FW_SPECTRUM_JONSWAP, 2.5, 0.0, 9.0, gammas[i]);
        double want = 2.5 * 2.5 / 16.0;
        ck_assert_double_eq_tol(ref_moment(&j, 0, 0.05, 400.0, 200000), want, 1e-9);
        ck_assert_double_eq_tol(fw_spectrum_moment_exact(&j, 0), want, 1e-12);
        ck_assert_double_eq_tol(fw_spectrum_moment_exact(&j, 2), ref_moment(&j, 2, 0.05, 4e4, 400000), 1e-7);
        /* Goda / DNV-RP-C205: C = 1 - 0.287 ln(gamma), an approximation that
         * DNV gives for 1 <= gamma <= 7 (it degrades above: 0.140 vs 0.230 at 20) */
        if (gammas[i] <= 7.0) ck_assert(fabs(j.norm / (1.0 - 0.287 * log(gammas[i])) - 1.0) < 0.02);
        /* the peak stays at wp */
        ck_assert(fw_spectrum_eval(&j, j.wp_rad_s) > fw_spectrum_eval(&j, j.wp_rad_s * 1.001));
        ck_assert(fw_spectrum_eval(&j, j.wp_rad_s) > fw_spectrum_eval(&j, j.wp_rad_s * 0.999));
    }
    fw_spectrum d = make(FW_SPECTRUM_JONSWAP, 2.5, 0.0, 9.0, 0.0);
    ck_assert_double_eq(d.gamma, 3.3);
}
END_TEST

START_TEST(spectrum_errors)
{
    fw_spectrum s;
    fw_error err = {0};
    fw_sea_params p = {FW_SPECTRUM_PM_MODIFIED, -1.0, 8.0, 0.0, 0.0};
    ck_assert_int_eq(fw_spectrum_init(&s, &p, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "hs_m");
    p.hs_m = NAN;
    ck_assert_int_eq(fw_spectrum_init(&s, &p, &err), FW_EINVAL);
    p.hs_m = 2.0;
    p.tz_s = 0.1;
    ck_assert_int_eq(fw_spectrum_init(&s, &p, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "tz_s");
    p.tz_s = 0.0;
    ck_assert_int_eq(fw_spectrum_init(&s, &p, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "tz_s");
    p.tz_s = 8.0;
    p.tp_s = 10.0;
    ck_assert_int_eq(fw_spectrum_init(&s, &p, &err), FW_EINVAL);
    p = (fw_sea_params){FW_SPECTRUM_JONSWAP, 2.0, 0.0, 10.0, 25.0};
    ck_assert_int_eq(fw_spectrum_init(&s, &p, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "gamma");
    p = (fw_sea_params){FW_SPECTRUM_JONSWAP, 2.0, 8.0, 0.0, 3.3};
    ck_assert_int_eq(fw_spectrum_init(&s, &p, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "tz_s");
    p = (fw_sea_params){(fw_spectrum_kind)99, 2.0, 8.0, 0.0, 0.0};
    ck_assert_int_eq(fw_spectrum_init(&s, &p, &err), FW_EINVAL);
    /* sampled moments */
    double w[3] = {0.1, 0.1, 0.3}, v[3] = {1, 1, 1};
    fw_moments m;
    ck_assert_int_eq(fw_moments_sampled(w, v, 3, 0, &m, &err), FW_EINVAL);
    ck_assert_int_eq(fw_moments_sampled(w, v, 1, 0, &m, &err), FW_EINVAL);
    double w2[3] = {0.0, 0.1, 0.3}, z[3] = {0, 0, 0};
    ck_assert_int_eq(fw_moments_sampled(w2, z, 3, 0, &m, &err), FW_EDOMAIN);
    v[1] = -1.0;
    ck_assert_int_eq(fw_moments_sampled(w2, v, 3, 0, &m, &err), FW_EINVAL);
    /* a sample at omega = 0 is skipped in m_-1 only */
    double v2[3] = {5.0, 1.0, 1.0};
    ck_assert_int_eq(fw_moments_sampled(w2, v2, 3, 0, &m, &err), FW_OK);
    ck_assert(isfinite(m.m_1));
    ck_assert_double_eq_tol(m.m0, 0.05 * 6.0 + 0.1 * 2.0, 1e-15);
    ck_assert_double_eq_tol(m.m_1, 0.2 * 0.5 * (1.0 / 0.1 + 1.0 / 0.3), 1e-14);
    double g[4];
    ck_assert_int_eq(fw_grid_uniform(1.0, 1.0, 4, g, &err), FW_EINVAL);
    ck_assert_int_eq(fw_grid_uniform(0.0, 1.0, 1, g, &err), FW_EINVAL);
}
END_TEST

Suite *spectrum_suite(void);
Suite *spectrum_suite(void)
{
    Suite *s = suite_create("spectrum");
    TCase *tc = tcase_create("spectra");
    tcase_add_test(tc, pm_modified_eq_5_38);
    tcase_add_test(tc, pm_modified_sampled_moments);
    tcase_add_test(tc, bretschneider_closed_forms);
    tcase_add_test(tc, jonswap_normalisation);
    tcase_add_test(tc, spectrum_errors);
    tcase_set_timeout(tc, 60);
    suite_add_tcase(s, tc);
    return s;
}
