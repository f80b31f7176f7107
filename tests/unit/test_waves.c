/* Dispersion relation (Eq. 5.7) and encounter frequency (Eq. 5.6).
 * Expected values: a naive bisection in long double written here, the
 * shallow- and deep-water limits, and finite differences of omega(k). */
#include <check.h>
#include <float.h>
#include <math.h>

#include "fairway.h"


/* Reference root of x tanh x = y by 200 bisections in long double. */
static long double ref_kd(long double y)
{
    long double lo = 0.0L, hi = (y > 1.0L ? y : 1.0L) + 1.0L;
    for (int i = 0; i < 200; i++) {
        long double mid = 0.5L * (lo + hi);
        if (mid * tanhl(mid) < y) lo = mid; else hi = mid;
    }
    return 0.5L * (lo + hi);
}

START_TEST(dispersion_all_depths)
{
    double worst = 0.0;
    for (double e = -12.0; e <= 3.0; e += 0.01) {
        double y = pow(10.0, e);
        double x = fw_dispersion_kd(y);
        long double r = ref_kd((long double)y);
        double rel = (double)fabsl(((long double)x - r) / r);
        if (rel > worst) worst = rel;
    }
    /* machine precision: a few ulps */
    ck_assert_msg(worst < 4.0 * DBL_EPSILON, "worst relative error %g", worst);
    /* limits */
    ck_assert_double_eq(fw_dispersion_kd(0.0), 0.0);
    ck_assert_double_eq_tol(fw_dispersion_kd(1e-200), 1e-100, 1e-115);
    ck_assert_double_eq(fw_dispersion_kd(50.0), 50.0);
    ck_assert(isnan(fw_dispersion_kd(-1.0)));
    ck_assert(isnan(fw_dispersion_kd(NAN)));
}
END_TEST

START_TEST(wave_number_limits)
{
    const double g = 9.81;
    double k;
    fw_error err = {0};
    /* deep water */
    ck_assert_int_eq(fw_wave_number(1.0, INFINITY, g, &k, &err), FW_OK);
    ck_assert_double_eq_tol(k, 1.0 / g, 1e-16);
    ck_assert_int_eq(fw_wave_number(1.0, 1000.0, g, &k, &err), FW_OK);
    ck_assert_double_eq_tol(k, 1.0 / g, 1e-16);
    /* shallow water: x tanh x = y gives x = sqrt(y) (1 + y/6 + O(y^2)), i.e.
     * k -> omega / sqrt(g d) with a relative correction y/6 = omega^2 d / (6 g) */
    ck_assert_int_eq(fw_wave_number(0.001, 10.0, g, &k, &err), FW_OK);
    double y = 0.001 * 0.001 * 10.0 / g;
    ck_assert_double_eq_tol(k, 0.001 / sqrt(g * 10.0) * (1.0 + y / 6.0), 1e-12 * k);
    /* T = 10 s in d = 20 m, against the long-double bisection */
    ck_assert_int_eq(fw_wave_number(2.0 * FW_PI / 10.0, 20.0, g, &k, &err), FW_OK);
    double kr = (double)(ref_kd((long double)(pow(2.0 * FW_PI / 10.0, 2) * 20.0 / g)) / 20.0L);
    ck_assert_double_eq_tol(k, kr, 4e-16 * kr);
    ck_assert_int_eq(fw_wave_number(0.0, 10.0, g, &k, &err), FW_OK);
    ck_assert_double_eq(k, 0.0);
    ck_assert_int_eq(fw_wave_number(-1.0, 10.0, g, &k, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "omega_rad_s");
    ck_assert_int_eq(fw_wave_number(1.0, 0.0, g, &k, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "depth_m");
    ck_assert_int_eq(fw_wave_number(1.0, 10.0, -g, &k, &err), FW_EINVAL);
    ck_assert_int_eq(fw_wave_number(NAN, 10.0, g, &k, &err), FW_EINVAL);
}
END_TEST

START_TEST(group_velocity_derivative)
{
    const double g = 9.81;
    const double depths[] = {5.0, 20.0, 200.0, INFINITY};
    for (size_t i = 0; i < 4; i++) {
        double d = depths[i];
        for (double k = 0.005; k < 2.0; k *= 1.7) {
            double h = 1e-5 * k;
            double wp = sqrt(g * (k + h) * (isinf(d) ? 1.0 : tanh((k + h) * d)));
            double wm = sqrt(g * (k - h) * (isinf(d) ? 1.0 : tanh((k - h) * d)));
            double w = sqrt(g * k * (isinf(d) ? 1.0 : tanh(k * d)));
            double cg = fw_group_velocity(w, k, d, g);
            ck_assert_double_eq_tol(cg, (wp - wm) / (2.0 * h), 1e-7 * cg);
        }
    }
    ck_assert_double_eq_tol(fw_group_velocity(0.0, 0.0, 10.0, g), sqrt(g * 10.0), 1e-12);
}
END_TEST

START_TEST(encounter_headings)
{
    const double w = 0.6, k = w * w / 9.81, V = 5.0;
    ck_assert_double_eq_tol(fw_encounter_omega(w, k, V, FW_PI), w + k * V, 1e-15); /* head seas */
    ck_assert_double_eq_tol(fw_encounter_omega(w, k, V, 0.0), w - k * V, 1e-15); /* following */
    ck_assert_double_eq_tol(fw_encounter_omega(w, k, V, 0.5 * FW_PI), w, 1e-15);  /* beam */
    /* following seas, ship faster than the waves' phase speed: negative */
    ck_assert(fw_encounter_omega(1.5, 1.5 * 1.5 / 9.81, 8.0, 0.0) < 0.0);
}
END_TEST

Suite *waves_suite(void);
Suite *waves_suite(void)
{
    Suite *s = suite_create("waves");
    TCase *tc = tcase_create("dispersion");
    tcase_add_test(tc, dispersion_all_depths);
    tcase_add_test(tc, wave_number_limits);
    tcase_add_test(tc, group_velocity_derivative);
    tcase_add_test(tc, encounter_headings);
    suite_add_tcase(s, tc);
    return s;
}
