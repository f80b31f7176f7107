/* Harmonic tide, residual, level statistics, calibration and the level
 * series source (thesis Ch. 6.3.1, Table 6.1; core/sea/tide.c).
 *
 * Closed forms: for z = Z0 + A cos(theta), theta uniform, z > Z0 + A cos(pi p)
 * <=> |theta| < pi p, so the level exceeded a fraction p of the time is
 * Z0 + A cos(pi p) exactly: P1% = Z0 + 0.99951 A, P99% = Z0 - 0.99951 A.
 * Table 6.1: mean 2.30 m, P1% 4.22 m, P99% 0.38 m above chart datum. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/gencheck.h"
#include "fairway/tide.h"

Suite *tide_suite(void);


START_TEST(speeds_and_validation)
{
    ck_assert_double_eq(fw_tide_standard_speed("K1"), 15.0410686);
    ck_assert_double_eq(fw_tide_standard_speed("O1"), 13.9430356);
    ck_assert_double_eq(fw_tide_standard_speed("M2"), 28.9841042);
    ck_assert(isnan(fw_tide_standard_speed("X9")));
    ck_assert(isnan(fw_tide_standard_speed(NULL)));
    fw_tide t;
    fw_error e = {0};
    fw_tide_init(&t, 2.3);
    ck_assert_int_eq(fw_tide_validate(&t, &e), FW_EINVAL); /* empty tide */
    ck_assert_str_eq(e.field, "constituents");
    ck_assert_msg(strstr(e.message, "empty tide") != NULL, "%s", e.message);
    double z;
    ck_assert_int_eq(fw_tide_level(&t, 0.0, &z, &e), FW_EINVAL);
    ck_assert_int_eq(fw_tide_add(&t, "Z7", 1.0, 0.0, NAN, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "speed_deg_h");
    ck_assert_int_eq(fw_tide_add(&t, "K1", -1.0, 0.0, NAN, &e), FW_EINVAL);
    ck_assert_int_eq(fw_tide_add(&t, "K1", 1.0, 0.0, NAN, &e), FW_OK);
    ck_assert_double_eq(t.c[0].speed_deg_h, 15.0410686);
    ck_assert_int_eq(fw_tide_validate(&t, &e), FW_OK);
    t.residual.sd_m = -0.1;
    ck_assert_int_eq(fw_tide_validate(&t, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "residual.sd_m");
    t.residual.sd_m = 0.0;
    t.residual.corr_time_h = NAN;
    ck_assert_int_eq(fw_tide_validate(&t, &e), FW_EINVAL);
    t.residual.corr_time_h = 0.0;
    ck_assert_int_eq(fw_tide_level(&t, INFINITY, &z, &e), FW_EINVAL);
    for (int i = 1; i < FW_TIDE_MAX_CONSTITUENTS; i++) ck_assert_int_eq(fw_tide_add(&t, "", 0.1, 0, 10.0 + i, &e), FW_OK);
    ck_assert_int_eq(fw_tide_add(&t, "", 0.1, 0, 10.0, &e), FW_EINVAL); /* full */
}
END_TEST

START_TEST(astro_values)
{
    fw_tide t;
    fw_tide_init(&t, 2.0);
    fw_tide_add(&t, "K1", 1.0, 30.0, NAN, NULL);
    fw_tide_add(&t, "M2", 0.5, 0.0, NAN, NULL);
    double z;
    ck_assert_int_eq(fw_tide_level(&t, 0.0, &z, NULL), FW_OK);
    ck_assert_double_eq_tol(z, 2.0 + cos(-30.0 * FW_PI / 180.0) + 0.5, 1e-14);
    double th = 1234.5;
    double want = 2.0 + cos((15.0410686 * th - 30.0) * FW_PI / 180.0) + 0.5 * cos(28.9841042 * th * FW_PI / 180.0);
    ck_assert_double_eq_tol(fw_tide_astro(&t, th), want, 1e-11);
    ck_assert(isnan(fw_tide_astro(NULL, 0.0)));
}
END_TEST

START_TEST(single_constituent_closed_form)
{
    fw_tide t;
    fw_tide_init(&t, 2.0);
    fw_tide_add(&t, "", 1.5, 40.0, 15.0, NULL); /* period 24 h */
    static const double ps[] = {0.01, 0.1, 0.25, 0.5, 0.9, 0.99};
    for (size_t i = 0; i < 6; i++) {
        double z, want = 2.0 + 1.5 * cos(FW_PI * ps[i]), p;
        ck_assert_int_eq(fw_tide_exceedance_level(&t, ps[i], &z, NULL), FW_OK);
        ck_assert_msg(fabs(z - want) < 2e-5, "p %g: %.8f vs %.8f", ps[i], z, want);
        ck_assert_int_eq(fw_tide_exceedance_prob(&t, want, &p, NULL), FW_OK);
        ck_assert_msg(fabs(p - ps[i]) < 1e-5, "p %g: %.8f", ps[i], p);
    }
    /* a sampled record over whole periods: 1000 samples per period, 50 periods */
    enum { N = 50000 };
    double *z = malloc(N * sizeof *z);
    fw_rng r;
    fw_rng_init(&r, 1, 0);
    ck_assert_int_eq(fw_tide_series(&t, &r, 0.0, 24.0 / 1000.0, N, z, NULL), FW_OK);
    fw_level_stats st;
    ck_assert_int_eq(fw_level_stats_compute(z, N, &st, NULL), FW_OK);
    ck_assert_double_eq_tol(st.mean_m, 2.0, 1e-9);
    ck_assert_double_eq_tol(st.p1_m, 2.0 + 1.5 * cos(0.01 * FW_PI), 2e-3);
    ck_assert_double_eq_tol(st.p99_m, 2.0 - 1.5 * cos(0.01 * FW_PI), 2e-3);
    ck_assert_double_eq_tol(st.max_m, 3.5, 1e-4);
    ck_assert_double_eq_tol(st.min_m, 0.5, 1e-4);
    ck_assert_double_eq_tol(st.sd_m, 1.5 / sqrt(2.0), 1e-4);
    double l;
    ck_assert_int_eq(fw_level_exceedance(z, N, 0.25, &l, NULL), FW_OK);
    ck_assert_double_eq_tol(l, 2.0 + 1.5 * cos(0.25 * FW_PI), 2e-3);
    free(z);
}
END_TEST

START_TEST(empirical_quantile_rule)
{
    /* type 7: level exceeded by fraction p = quantile at 1 - p, h = (n-1)(1-p) */
    double z[5] = {4, 1, 3, 2, 5}, l;
    ck_assert_int_eq(fw_level_exceedance(z, 5, 0.1, &l, NULL), FW_OK); /* h = 3.6 */
    ck_assert_double_eq_tol(l, 4.6, 1e-12);
    ck_assert_int_eq(fw_level_exceedance(z, 5, 0.0, &l, NULL), FW_OK);
    ck_assert_double_eq(l, 5.0);
    ck_assert_int_eq(fw_level_exceedance(z, 5, 1.0, &l, NULL), FW_OK);
    ck_assert_double_eq(l, 1.0);
    fw_error e = {0};
    ck_assert_int_eq(fw_level_exceedance(z, 1, 0.5, &l, &e), FW_EINVAL);
    z[2] = NAN;
    ck_assert_int_eq(fw_level_exceedance(z, 5, 0.5, &l, &e), FW_EINVAL);
}
END_TEST

START_TEST(residual_statistics)
{
    fw_tide t;
    fw_tide_init(&t, 0.0);
    fw_tide_add(&t, "K1", 0.0, 0.0, NAN, NULL);
    t.residual.mean_m = 0.0223;
    t.residual.sd_m = 0.0132;
    enum { N = 40000 };
    double *z = malloc(N * sizeof *z);
    fw_rng r;
    fw_rng_init(&r, 3, 0);
    const double dt = 0.5;
    for (int pass = 0; pass < 2; pass++) {
        t.residual.corr_time_h = pass ? 6.0 : 0.0;
        ck_assert_int_eq(fw_tide_series(&t, &r, 0.0, dt, N, z, NULL), FW_OK);
        double m = 0, v = 0, c = 0;
        for (int i = 0; i < N; i++) m += z[i];
        m /= N;
        for (int i = 0; i < N; i++) v += (z[i] - m) * (z[i] - m);
        for (int i = 1; i < N; i++) c += (z[i] - m) * (z[i - 1] - m);
        double sd = sqrt(v / (N - 1)), rho = c / v, want_rho = pass ? exp(-dt / 6.0) : 0.0;
        /* effective sample size N (1 - rho)/(1 + rho) for the AR(1) mean */
        double neff = N * (1 - want_rho) / (1 + want_rho);
        ck_assert_msg(fabs(m - 0.0223) < 4 * 0.0132 / sqrt(neff), "pass %d mean %g", pass, m);
        ck_assert_msg(fabs(sd / 0.0132 - 1) < 0.03, "pass %d sd %g", pass, sd);
        ck_assert_msg(fabs(rho - want_rho) < 0.02, "pass %d rho %g want %g", pass, rho, want_rho);
    }
    /* the sequential sampler refuses time going backwards with a correlated residual */
    fw_tide_state s;
    fw_tide_state_init(&s);
    double l;
    ck_assert_int_eq(fw_tide_sample(&t, &s, &r, 10.0, &l, NULL), FW_OK);
    ck_assert_int_eq(fw_tide_sample(&t, &s, &r, 10.5, &l, NULL), FW_OK);
    ck_assert_int_eq(fw_tide_sample(&t, &s, &r, 9.0, &l, NULL), FW_EINVAL);
    free(z);
}
END_TEST

static const fw_tide_targets TABLE_6_1 = {2.30, 4.22, 0.38};

START_TEST(campha_calibration)
{
    fw_tide_residual res = {0.0223, 0.0132, 0.0};
    fw_tide t;
    fw_tide_calib_info info;
    fw_error e = {0};
    ck_assert_int_eq(fw_tide_calibrate_k1o1(&TABLE_6_1, 1.0, &res, &t, &info, &e), FW_OK);
    ck_assert_int_eq((int)t.n, 2);
    ck_assert_str_eq(t.c[0].name, "K1");
    ck_assert_str_eq(t.c[1].name, "O1");
    ck_assert_double_eq_tol(t.z0_m, 2.30 - 0.0223, 1e-12);
    ck_assert_double_eq_tol(t.c[0].amplitude_m, t.c[1].amplitude_m, 1e-15);
    /* the documented fit: A = 0.9909 m each */
    ck_assert_msg(fabs(t.c[0].amplitude_m - 0.99087) < 5e-5, "A %.6f", t.c[0].amplitude_m);
    ck_assert_double_eq_tol(info.mean_m, 2.30, 1e-12);
    ck_assert_double_eq_tol(info.p1_m, 4.22, 1e-4);
    ck_assert_double_eq_tol(info.p99_m, 0.38, 1e-4);
    /* a generated 360-day record at 15 min reproduces Table 6.1 to 1 cm */
    enum { N = 360 * 96 };
    double *z = malloc(N * sizeof *z);
    fw_rng r;
    fw_level_stats st;
    fw_tide_check chk;
    for (unsigned rep = 0; rep < 3; rep++) {
        fw_rng_init(&r, 2008, rep);
        ck_assert_int_eq(fw_tide_series(&t, &r, 0.0, 0.25, N, z, NULL), FW_OK);
        ck_assert_int_eq(fw_level_stats_compute(z, N, &st, NULL), FW_OK);
        ck_assert_int_eq(fw_tide_check_stats(&st, &TABLE_6_1, 0.01, &chk, NULL), FW_OK);
        ck_assert_msg(chk.pass, "rep %u: mean %.4f P1 %.4f P99 %.4f", rep, st.mean_m, st.p1_m, st.p99_m);
        ck_assert(st.max_m < 2.30 + 2 * 0.9909 + 0.1);
    }
    /* the single-constituent limit (ratio 0) has the closed form within the residual's effect */
    ck_assert_int_eq(fw_tide_calibrate_k1o1(&TABLE_6_1, 0.0, &res, &t, &info, &e), FW_OK);
    ck_assert_msg(fabs(t.c[0].amplitude_m - 1.92 / cos(0.01 * FW_PI)) < 0.01, "A %.6f", t.c[0].amplitude_m);
    ck_assert_double_eq_tol(info.p1_m, 4.22, 1e-4);
    /* without residual the ratio-0 fit is the closed form exactly */
    ck_assert_int_eq(fw_tide_calibrate_k1o1(&TABLE_6_1, 0.0, NULL, &t, &info, &e), FW_OK);
    ck_assert_double_eq_tol(t.c[0].amplitude_m, 1.92 / cos(0.01 * FW_PI), 2e-5);
    /* check_stats flags a miss */
    st.p1_m += 0.05;
    fw_tide_check_stats(&st, &TABLE_6_1, 0.01, &chk, NULL);
    ck_assert(!chk.pass && chk.max_abs_m > 0.04);
    /* bad targets and an overwhelming residual */
    fw_tide_targets bad = {2.30, 0.38, 4.22};
    ck_assert_int_eq(fw_tide_calibrate_k1o1(&bad, 1.0, &res, &t, NULL, &e), FW_EINVAL);
    fw_tide_residual big = {0.0, 1.0, 0.0};
    ck_assert_int_eq(fw_tide_calibrate_k1o1(&TABLE_6_1, 1.0, &big, &t, NULL, &e), FW_ENOROOT);
    ck_assert_int_eq(fw_tide_calibrate_k1o1(&TABLE_6_1, -1.0, &res, &t, NULL, &e), FW_EINVAL);
    free(z);
}
END_TEST

START_TEST(two_constituents_against_record)
{
    /* K1 + 0.5 O1: long-run exceedance against a 10-year record */
    fw_tide t;
    fw_tide_init(&t, 1.0);
    fw_tide_add(&t, "K1", 0.8, 10.0, NAN, NULL);
    fw_tide_add(&t, "O1", 0.4, 200.0, NAN, NULL);
    enum { N = 10 * 365 * 12 };
    double *z = malloc(N * sizeof *z);
    fw_rng r;
    fw_rng_init(&r, 1, 0);
    ck_assert_int_eq(fw_tide_series(&t, &r, 0.0, 2.0 + 1e-3, N, z, NULL), FW_OK);
    static const double ps[] = {0.01, 0.2, 0.5, 0.99};
    for (int i = 0; i < 4; i++) {
        double a, b;
        ck_assert_int_eq(fw_tide_exceedance_level(&t, ps[i], &a, NULL), FW_OK);
        ck_assert_int_eq(fw_level_exceedance(z, N, ps[i], &b, NULL), FW_OK);
        ck_assert_msg(fabs(a - b) < 5e-3, "p %g: exact %.5f record %.5f", ps[i], a, b);
    }
    fw_tide_add(&t, "M2", 0.1, 0.0, NAN, NULL);
    double p;
    fw_error e = {0};
    ck_assert_int_eq(fw_tide_exceedance_prob(&t, 1.0, &p, &e), FW_EINVAL);
    free(z);
}
END_TEST

START_TEST(level_series_source)
{
    double z[4] = {1.0, 2.0, 0.0, 4.0};
    fw_level_series s = {NULL, z, 4, 10.0, 0.5};
    fw_error e = {0};
    double l;
    ck_assert_int_eq(fw_level_series_validate(&s, &e), FW_OK);
    ck_assert_int_eq(fw_level_series_at(&s, 10.0, &l, &e), FW_OK);
    ck_assert_double_eq(l, 1.0);
    ck_assert_int_eq(fw_level_series_at(&s, 10.25, &l, &e), FW_OK);
    ck_assert_double_eq_tol(l, 1.5, 1e-15);
    ck_assert_int_eq(fw_level_series_at(&s, 11.5, &l, &e), FW_OK);
    ck_assert_double_eq(l, 4.0);
    ck_assert_int_eq(fw_level_series_at(&s, 11.50001, &l, &e), FW_EDOMAIN);
    ck_assert_str_eq(e.field, "t_hours");
    ck_assert_int_eq(fw_level_series_at(&s, 9.9, &l, &e), FW_EDOMAIN);
    double t[4] = {0.0, 1.0, 3.0, 7.0};
    fw_level_series u = {t, z, 4, 0.0, 0.0};
    ck_assert_int_eq(fw_level_series_validate(&u, &e), FW_OK);
    ck_assert_int_eq(fw_level_series_at(&u, 2.0, &l, &e), FW_OK);
    ck_assert_double_eq_tol(l, 1.0, 1e-15);
    ck_assert_int_eq(fw_level_series_at(&u, 6.0, &l, &e), FW_OK);
    ck_assert_double_eq_tol(l, 3.0, 1e-15);
    ck_assert_int_eq(fw_level_series_at(&u, 3.0, &l, &e), FW_OK);
    ck_assert_double_eq(l, 0.0);
    ck_assert_int_eq(fw_level_series_at(&u, -0.1, &l, &e), FW_EDOMAIN);
    t[2] = 1.0;
    ck_assert_int_eq(fw_level_series_validate(&u, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "times");
    u.n = 1;
    ck_assert_int_eq(fw_level_series_validate(&u, &e), FW_EINVAL);
    s.dt_h = 0.0;
    ck_assert_int_eq(fw_level_series_validate(&s, &e), FW_EINVAL);
}
END_TEST

Suite *tide_suite(void)
{
    Suite *s = suite_create("tide");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, speeds_and_validation);
    tcase_add_test(tc, astro_values);
    tcase_add_test(tc, single_constituent_closed_form);
    tcase_add_test(tc, empirical_quantile_rule);
    tcase_add_test(tc, residual_statistics);
    tcase_add_test(tc, campha_calibration);
    tcase_add_test(tc, two_constituents_against_record);
    tcase_add_test(tc, level_series_source);
    suite_add_tcase(s, tc);
    return s;
}
