/* Poisson safety criteria (thesis Eq. 2.6, Table 2.7; core/design/criteria.c).
 *
 * Expected values: closed forms (k = 1: lambda = -ln(1 - P); k = 2: P = 1 - e^-L (1 + L)),
 * long-double sums of the Poisson series written here, and the rows of Table 2.7:
 *
 *   case  P     k     N    n    printed lambda / per transit    exact (docs/guidelines.md)
 *   1     10%   >= 2  25   250  0.532 / 8.510e-5                 0.53181 / 8.5090e-5
 *   2     10%   >= 2  100  250  0.112 / 0.448e-5                 0.53181 / 2.1273e-5; 0.112 is the
 *                                                                P(exactly 1) = 10% root 0.11183
 *   3     10%   >= 1  100  250  0.105 / 0.042e-5                 0.10536 / 0.4214e-5 (x10 erratum)
 *   4     10%   >= 1  25   250  0.105 / 1.680e-5                 0.10536 / 1.6858e-5, 237.3 years
 *   5     2.8%  >= 1  25   250  0.028 / 0.448e-5                 0.028399 / 0.4544e-5 (rounded lambda)
 *   6     10%   >= 1  25   350  0.105 / 1.200e-5                 0.10536 / 1.2041e-5
 */
#include <check.h>
#include <float.h>
#include <math.h>

#include "fairway/criteria.h"

Suite *criteria_suite(void);

/* P(X >= k) by the long-double series sum_{j >= k} e^-L L^j / j!. */
static long double ref_tail(long double lambda, unsigned k)
{
    long double term = expl(-lambda), sum = 0.0L;
    for (unsigned j = 1; j <= k; j++) term *= lambda / (long double)j;
    for (unsigned j = k + 1; j < k + 5000; j++) {
        sum += term;
        term *= lambda / (long double)j;
        if (term < sum * 1e-22L) break;
    }
    return sum;
}

START_TEST(closed_form_k1)
{
    static const double ps[] = {1e-15, 1e-9, 1e-4, 0.028, 0.1, 0.5, 0.9, 0.999999};
    for (size_t i = 0; i < sizeof ps / sizeof ps[0]; i++) {
        double lambda;
        ck_assert_int_eq(fw_poisson_intensity(ps[i], 1, FW_CRIT_AT_LEAST, &lambda, NULL), FW_OK);
        double want = (double)-log1pl(-(long double)ps[i]);
        ck_assert_msg(fabs(lambda - want) <= 2 * DBL_EPSILON * want, "p %g: %.17g vs %.17g", ps[i], lambda, want);
        double back = fw_poisson_tail(lambda, 1);
        ck_assert_msg(fabs(back - ps[i]) <= 4 * DBL_EPSILON * ps[i], "tail(p %g) = %.17g", ps[i], back);
    }
}
END_TEST

START_TEST(tail_accuracy)
{
    static const double lambdas[] = {1e-8, 1e-3, 0.1, 0.5318, 1.0, 3.0, 10.0, 49.7, 200.0};
    static const unsigned ks[] = {1, 2, 3, 5, 10, 50};
    double worst = 0.0;
    for (size_t i = 0; i < sizeof lambdas / sizeof lambdas[0]; i++)
        for (size_t j = 0; j < sizeof ks / sizeof ks[0]; j++) {
            long double ref = ref_tail((long double)lambdas[i], ks[j]);
            if (ref < 1e-300L) continue;
            double got = fw_poisson_tail(lambdas[i], ks[j]);
            double rel = (double)fabsl(((long double)got - ref) / ref);
            if (rel > worst) worst = rel;
            ck_assert_msg(rel < 1e-12, "lambda %g k %u: %.17g vs %.17Lg", lambdas[i], ks[j], got, ref);
        }
    (void)worst;
    /* k = 2 closed form for small lambda: 1 - e^-L (1 + L) = L^2/2 - L^3/3 + L^4/8 - ... */
    double l = 1e-6, t = fw_poisson_tail(l, 2);
    ck_assert_double_eq_tol(t, l * l / 2.0 - l * l * l / 3.0 + l * l * l * l / 8.0, 2e-27);
    ck_assert_double_eq(fw_poisson_tail(0.0, 3), 0.0);
    ck_assert_double_eq(fw_poisson_tail(2.0, 0), 1.0);
    ck_assert(isnan(fw_poisson_tail(-1.0, 1)));
    ck_assert(isnan(fw_poisson_pmf(NAN, 1)));
    /* the pmf sums to one */
    long double s = 0.0L;
    for (unsigned k = 0; k < 200; k++) s += fw_poisson_pmf(7.5, k);
    ck_assert_double_eq_tol((double)s, 1.0, 1e-14);
}
END_TEST

START_TEST(root_finder)
{
    static const double ps[] = {1e-12, 1e-6, 0.01, 0.1, 0.5, 0.99};
    static const unsigned ks[] = {2, 3, 10, 50};
    for (size_t i = 0; i < sizeof ps / sizeof ps[0]; i++)
        for (size_t j = 0; j < sizeof ks / sizeof ks[0]; j++) {
            double lambda;
            ck_assert_int_eq(fw_poisson_intensity(ps[i], ks[j], FW_CRIT_AT_LEAST, &lambda, NULL), FW_OK);
            double back = (double)ref_tail((long double)lambda, ks[j]);
            ck_assert_msg(fabs(back - ps[i]) < 1e-12 * ps[i] + 1e-300, "p %g k %u: tail(%.17g) = %.17g", ps[i], ks[j],
                          lambda, back);
        }
    /* exactly one event: the smaller root of L e^-L = P */
    double lambda;
    ck_assert_int_eq(fw_poisson_intensity(0.1, 1, FW_CRIT_EXACTLY, &lambda, NULL), FW_OK);
    ck_assert_double_eq_tol(lambda * exp(-lambda), 0.1, 1e-15);
    ck_assert(lambda < 1.0);
    ck_assert_double_eq_tol(lambda, 0.111832559158963, 1e-13);
    fw_error e = {0};
    ck_assert_int_eq(fw_poisson_intensity(0.5, 1, FW_CRIT_EXACTLY, &lambda, &e), FW_EDOMAIN); /* max 1/e */
    ck_assert_int_eq(fw_poisson_intensity(0.0, 1, FW_CRIT_AT_LEAST, &lambda, &e), FW_EINVAL);
    ck_assert_int_eq(fw_poisson_intensity(1.0, 1, FW_CRIT_AT_LEAST, &lambda, &e), FW_EINVAL);
    ck_assert_int_eq(fw_poisson_intensity(0.1, 0, FW_CRIT_AT_LEAST, &lambda, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "events");
}
END_TEST

START_TEST(table_2_7)
{
    fw_criterion c;
    fw_error e = {0};
    /* case 4 (the Euro-Maas criterion): 0.105 and 1.68e-5 */
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 1, FW_CRIT_AT_LEAST, 25, 250, &c, &e), FW_OK);
    ck_assert_double_eq_tol(round(c.intensity * 1000.0) / 1000.0, 0.105, 1e-12);
    ck_assert_double_eq_tol(c.intensity, -log(0.9), 1e-16);
    ck_assert_double_eq_tol(c.per_transit, -log(0.9) / 6250.0, 1e-20);
    ck_assert_double_eq_tol(trunc(c.per_transit * 1e7) / 100.0, 1.68, 1e-12); /* 1.6858e-5 */
    ck_assert_double_eq_tol(0.105 / 6250.0, 1.68e-5, 1e-20);                  /* the thesis's arithmetic */
    ck_assert_double_eq_tol(c.return_period_years, 237.28, 0.005);           /* "237 years" */
    ck_assert_double_eq_tol(c.annual_rate, c.intensity / 25.0, 1e-18);
    ck_assert_double_eq_tol(c.transits_between_events, 1.0 / c.per_transit, 1e-6);
    /* case 1: at least 2 in 25 years: 0.532, 8.51e-5 */
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 2, FW_CRIT_AT_LEAST, 25, 250, &c, &e), FW_OK);
    ck_assert_double_eq_tol(c.intensity, 0.532, 5e-4);
    ck_assert_double_eq_tol(c.per_transit, 8.509e-5, 1e-9); /* printed 8.510e-5 */
    ck_assert_double_eq_tol(1.0 - exp(-c.intensity) * (1.0 + c.intensity), 0.1, 1e-15);
    /* case 2 as printed (0.112, 0.448e-5) is P(exactly 1 in 100 years) = 10% */
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 1, FW_CRIT_EXACTLY, 100, 250, &c, &e), FW_OK);
    ck_assert_double_eq_tol(c.intensity, 0.112, 5e-4);
    ck_assert_double_eq_tol(c.per_transit, 0.447e-5, 1e-8);
    /* ... while "at least 2 in 100 years" gives 0.532 and 2.13e-5 */
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 2, FW_CRIT_AT_LEAST, 100, 250, &c, &e), FW_OK);
    ck_assert_double_eq_tol(c.per_transit, 2.127e-5, 1e-8);
    /* case 3: 0.105 and 0.421e-5 (printed 0.042e-5) */
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 1, FW_CRIT_AT_LEAST, 100, 250, &c, &e), FW_OK);
    ck_assert_double_eq_tol(c.per_transit, 0.4214e-5, 1e-9);
    /* case 5: 0.028, 0.454e-5 (printed 0.448e-5 = 0.028/6250) */
    ck_assert_int_eq(fw_criterion_from_probability(0.028, 1, FW_CRIT_AT_LEAST, 25, 250, &c, &e), FW_OK);
    ck_assert_double_eq_tol(c.intensity, 0.0284, 5e-5);
    ck_assert_double_eq_tol(c.per_transit, 0.4544e-5, 1e-9);
    /* case 6: 350 arrivals a year: 1.204e-5 */
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 1, FW_CRIT_AT_LEAST, 25, 350, &c, &e), FW_OK);
    ck_assert_double_eq_tol(c.per_transit, 1.2041e-5, 1e-9);
}
END_TEST

START_TEST(reverse)
{
    fw_criterion a, b;
    fw_error e = {0};
    for (unsigned k = 1; k <= 4; k++) {
        ck_assert_int_eq(fw_criterion_from_probability(0.1, k, FW_CRIT_AT_LEAST, 25, 250, &a, &e), FW_OK);
        ck_assert_int_eq(fw_criterion_from_per_transit(a.per_transit, k, FW_CRIT_AT_LEAST, 25, 250, &b, &e), FW_OK);
        ck_assert_double_eq_tol(b.probability, 0.1, 1e-13);
        ck_assert_double_eq_tol(b.intensity, a.intensity, 1e-14);
        ck_assert_int_eq(fw_criterion_from_intensity(a.intensity, k, FW_CRIT_AT_LEAST, 25, 250, &b, &e), FW_OK);
        ck_assert_double_eq_tol(b.probability, 0.1, 1e-13);
    }
    /* the thesis's rounded 1.68e-5 per transit back: P = 1 - exp(-0.105) */
    ck_assert_int_eq(fw_criterion_from_per_transit(1.68e-5, 1, FW_CRIT_AT_LEAST, 25, 250, &b, &e), FW_OK);
    ck_assert_double_eq_tol(b.probability, -expm1(-0.105), 1e-15);
    ck_assert_double_eq_tol(b.return_period_years, 25.0 / 0.105, 1e-9);
    /* bad input names the option */
    ck_assert_int_eq(fw_criterion_from_per_transit(0.0, 1, FW_CRIT_AT_LEAST, 25, 250, &b, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "per_transit");
    ck_assert_int_eq(fw_criterion_from_probability(1.5, 1, FW_CRIT_AT_LEAST, 25, 250, &b, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "probability");
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 1, FW_CRIT_AT_LEAST, 0, 250, &b, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "years");
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 1, FW_CRIT_AT_LEAST, -25, 250, &b, &e), FW_EINVAL);
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 1, FW_CRIT_AT_LEAST, 25, 0, &b, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "transits_per_year");
    ck_assert_int_eq(fw_criterion_from_intensity(-1.0, 1, FW_CRIT_AT_LEAST, 25, 250, &b, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "intensity");
    ck_assert_int_eq(fw_criterion_from_probability(0.1, 1001, FW_CRIT_AT_LEAST, 25, 250, &b, &e), FW_EINVAL);
}
END_TEST

Suite *criteria_suite(void)
{
    Suite *s = suite_create("criteria");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, closed_form_k1);
    tcase_add_test(tc, tail_accuracy);
    tcase_add_test(tc, root_finder);
    tcase_add_test(tc, table_2_7);
    tcase_add_test(tc, reverse);
    suite_add_tcase(s, tc);
    return s;
}
