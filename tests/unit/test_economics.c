/* Net present value and risk-reduction benefit (thesis Eq. 2.7-2.8; core/design/economics.c).
 * Expected values: the annuity closed form (1 - (1 + r)^-N) / r, direct sums in
 * long double written here, and hand arithmetic. */
#include <check.h>
#include <float.h>
#include <math.h>

#include "fairway/economics.h"

Suite *economics_suite(void);

START_TEST(npv_closed_forms)
{
    /* investment 1000 now, net benefit 100 at the end of years 1..20, r = 5%:
     * NPV = -1000 + 100 (1 - 1.05^-20)/0.05 = -1000 + 1246.2210342 = 246.2210342 */
    double b[21] = {0}, c[21] = {0}, npv;
    c[0] = 1000.0;
    for (int t = 1; t <= 20; t++) b[t] = 100.0;
    ck_assert_int_eq(fw_npv(b, c, 21, 0.05, &npv, NULL), FW_OK);
    double want = -1000.0 + 100.0 * (1.0 - pow(1.05, -20.0)) / 0.05;
    ck_assert_double_eq_tol(npv, want, 1e-10);
    ck_assert_double_eq_tol(npv, 246.2210342, 1e-7);
    /* rate 0: the plain sum; NULL streams are zero */
    ck_assert_int_eq(fw_npv(b, c, 21, 0.0, &npv, NULL), FW_OK);
    ck_assert_double_eq(npv, 1000.0);
    ck_assert_int_eq(fw_npv(NULL, c, 21, 0.05, &npv, NULL), FW_OK);
    ck_assert_double_eq(npv, -1000.0); /* year 0 is not discounted */
    ck_assert_int_eq(fw_npv(b, NULL, 0, 0.05, &npv, NULL), FW_OK);
    ck_assert_double_eq(npv, 0.0);
    /* an arbitrary stream against a long-double sum */
    double s[40];
    long double ref = 0.0L;
    for (int t = 0; t < 40; t++) {
        s[t] = (t % 3 == 0 ? -1.0 : 1.0) * (1000.0 + 37.0 * t);
        ref += (long double)s[t] / powl(1.0L + 0.07L, (long double)t);
    }
    ck_assert_int_eq(fw_npv(s, NULL, 40, 0.07, &npv, NULL), FW_OK);
    ck_assert_double_eq_tol(npv, (double)ref, 1e-9);
    /* tiny rate: accurate, no cancellation in log1p */
    ck_assert_int_eq(fw_npv(b, c, 21, 1e-12, &npv, NULL), FW_OK);
    ck_assert_double_eq_tol(npv, 1000.0 - 100.0 * 210.0 * 1e-12, 1e-9);
}
END_TEST

START_TEST(present_value_constant)
{
    double pv, npv;
    ck_assert_int_eq(fw_present_value_constant(100.0, 0.05, 1, 20, &pv, NULL), FW_OK);
    ck_assert_double_eq_tol(pv, 100.0 * (1.0 - pow(1.05, -20.0)) / 0.05, 1e-10);
    ck_assert_int_eq(fw_present_value_constant(100.0, 0.0, 1, 20, &pv, NULL), FW_OK);
    ck_assert_double_eq(pv, 2000.0);
    ck_assert_int_eq(fw_present_value_constant(100.0, 0.05, 5, 4, &pv, NULL), FW_OK);
    ck_assert_double_eq(pv, 0.0);
    /* agrees with fw_npv for years 3..12 */
    double b[13] = {0};
    for (int t = 3; t <= 12; t++) b[t] = 250.0;
    ck_assert_int_eq(fw_npv(b, NULL, 13, 0.08, &npv, NULL), FW_OK);
    ck_assert_int_eq(fw_present_value_constant(250.0, 0.08, 3, 12, &pv, NULL), FW_OK);
    ck_assert_double_eq_tol(pv, npv, 1e-10);
    /* year 0 included: 1 + annuity */
    ck_assert_int_eq(fw_present_value_constant(1.0, 0.05, 0, 20, &pv, NULL), FW_OK);
    ck_assert_double_eq_tol(pv, 1.0 + (1.0 - pow(1.05, -20.0)) / 0.05, 1e-12);
    ck_assert_double_eq_tol(fw_discount_factor(0.05, 10.0), 0.6139132535407591, 1e-15);
    ck_assert_double_eq(fw_discount_factor(0.05, 0.0), 1.0);
    ck_assert(isnan(fw_discount_factor(-1.0, 1.0)));
    ck_assert(isnan(fw_discount_factor(0.05, -1.0)));
}
END_TEST

START_TEST(risk_and_errors)
{
    double br, npv, x[2] = {1.0, NAN};
    fw_error e = {0};
    /* Eq. 2.8: a grounding costing 20 M with acceptable probability 1.68e-5 */
    ck_assert_int_eq(fw_risk_reduction_benefit(20e6, 1.68e-5, &br, &e), FW_OK);
    ck_assert_double_eq_tol(br, 336.0, 1e-9);
    ck_assert_int_eq(fw_risk_reduction_benefit(-1.0, 0.1, &br, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "consequence");
    ck_assert_int_eq(fw_risk_reduction_benefit(1.0, 1.1, &br, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "probability");
    ck_assert_int_eq(fw_npv(x, NULL, 2, 0.05, &npv, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "benefit");
    ck_assert_int_eq(fw_npv(NULL, x, 2, 0.05, &npv, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "cost");
    ck_assert_int_eq(fw_npv(x, NULL, 1, -1.0, &npv, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "rate");
    ck_assert_int_eq(fw_npv(x, NULL, 1, NAN, &npv, &e), FW_EINVAL);
    ck_assert_int_eq(fw_present_value_constant(INFINITY, 0.05, 1, 2, &npv, &e), FW_EINVAL);
}
END_TEST

Suite *economics_suite(void)
{
    Suite *s = suite_create("economics");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, npv_closed_forms);
    tcase_add_test(tc, present_value_constant);
    tcase_add_test(tc, risk_and_errors);
    suite_add_tcase(s, tc);
    return s;
}
