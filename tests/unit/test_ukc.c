/* First passage, minimum safe clearance, Ochi extremes, sub-passages.
 * Expected values: the round trip P(beta(alpha)) = alpha (Eq. 5.24-5.25 solved
 * independently), the Rayleigh (eps = 0) and half-normal (eps = 1) limits of
 * Ochi's distribution, the closed-form extreme of n Rayleigh maxima, and a
 * Monte Carlo of synthesised Gaussian records (Rice's crossing rate and the
 * first-passage probability within the simulation's confidence interval). */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "fairway.h"


START_TEST(beta_round_trip)
{
    const double alphas[] = {1e-9, 1e-6, 1e-4, 1e-2, 0.1, 0.5};
    const double m0s[] = {0.01, 0.09, 0.5};
    const double ths[] = {600.0, 3600.0, 36000.0};
    for (size_t a = 0; a < 6; a++)
        for (size_t i = 0; i < 3; i++)
            for (size_t t = 0; t < 3; t++) {
                double m0 = m0s[i], m2 = m0 * 0.5, beta;
                ck_assert_int_eq(fw_beta_for_alpha(m0, m2, ths[t], alphas[a], &beta, NULL), FW_OK);
                ck_assert(beta > 0.0);
                double p = fw_p_touch(m0, m2, beta, ths[t]);
                ck_assert_msg(fabs(p / alphas[a] - 1.0) < 1e-9, "alpha %g got %.17g", alphas[a], p);
            }
    /* the printed Eq. 5.28 (T_h^2) would not round-trip: it differs from ours */
    double m0 = 0.09, m2 = 0.045, th = 3600.0, alpha = 1e-4, beta;
    fw_beta_for_alpha(m0, m2, th, alpha, &beta, NULL);
    double printed = sqrt(m0) * sqrt(-2.0 * log(-log(1.0 - alpha) / (th * th / (2 * FW_PI) * sqrt(m2 / m0))));
    ck_assert(fabs(printed - beta) > 0.1 * beta);
    /* a short transit where even zero clearance keeps P below alpha */
    ck_assert_int_eq(fw_beta_for_alpha(0.09, 0.045, 1.0, 0.5, &beta, NULL), FW_OK);
    ck_assert_double_eq(beta, 0.0);
    fw_error err = {0};
    ck_assert_int_eq(fw_beta_for_alpha(0.09, 0.045, 100.0, 1.0, &beta, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "alpha");
    ck_assert_int_eq(fw_beta_for_alpha(0.09, 0.045, 0.0, 0.1, &beta, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "duration_s");
}
END_TEST

START_TEST(ochi_limits)
{
    for (double u = 0.0; u < 6.0; u += 0.25) {
        /* eps = 0: Rayleigh; eps = 1: half of a normal (positive maxima of white noise) */
        ck_assert_double_eq_tol(fw_ochi_maxima_sf(u, 0.0), exp(-0.5 * u * u), 1e-15);
        ck_assert_double_eq_tol(fw_ochi_maxima_sf(u, 1.0), 2.0 * fw_norm_sf(u), 1e-15);
        ck_assert_double_eq_tol(fw_ochi_maxima_pdf(u, 0.0), u * exp(-0.5 * u * u), 1e-15);
        /* pdf = -d sf / du for an intermediate bandwidth */
        double h = 1e-5, e = 0.6;
        if (u > 0.0) {
            double d = -(fw_ochi_maxima_sf(u + h, e) - fw_ochi_maxima_sf(u - h, e)) / (2 * h);
            ck_assert_double_eq_tol(d, fw_ochi_maxima_pdf(u, e), 1e-8);
        }
    }
    /* the pdf integrates to 1 */
    double s = 0.0, h = 1e-3;
    for (int i = 0; i <= 12000; i++) {
        double f = fw_ochi_maxima_pdf(i * h, 0.45);
        s += (i == 0 || i == 12000) ? f : (i % 2 ? 4 * f : 2 * f);
    }
    ck_assert_double_eq_tol(s * h / 3.0, 1.0, 1e-9);
    /* far tail without cancellation */
    ck_assert(fw_ochi_maxima_sf(12.0, 0.3) > 0.0);
    ck_assert_double_eq_tol(fw_ochi_maxima_sf(12.0, 0.0) / exp(-72.0), 1.0, 1e-12);
}
END_TEST

START_TEST(extreme_rayleigh)
{
    /* m2^2 = m0 m4: eps = 0; with m0 = 1, m2 = m4 = 1: n = th / 2pi maxima, all positive */
    double th = 2.0 * FW_PI * 5000.0, alpha = 1e-3;
    fw_extreme x;
    ck_assert_int_eq(fw_extreme_value(1.0, 1.0, 1.0, th, alpha, &x, NULL), FW_OK);
    ck_assert_double_eq_tol(x.eps, 0.0, 1e-12);
    ck_assert_double_eq_tol(x.n_maxima, 5000.0, 1e-9);
    double q = -expm1(log1p(-alpha) / 5000.0);
    double u = sqrt(-2.0 * log(q));
    ck_assert_double_eq_tol(x.eta_bar_m, u, 1e-10);
    /* Eq. 5.37 is its large-n, small-alpha asymptote */
    ck_assert(fabs(x.eta_asymptotic_m / x.eta_bar_m - 1.0) < 0.01);
    /* a broader spectrum: eta_bar grows with m0 scale */
    fw_extreme y;
    ck_assert_int_eq(fw_extreme_value(4.0, 2.0, 3.0, 3600.0, 1e-4, &y, NULL), FW_OK);
    ck_assert(y.eps > 0.0 && y.eps < 1.0);
    fw_extreme z;
    ck_assert_int_eq(fw_extreme_value(1.0, 0.5, 0.75, 3600.0, 1e-4, &z, NULL), FW_OK);
    ck_assert_double_eq_tol(y.eta_bar_m, 2.0 * z.eta_bar_m, 1e-9);
}
END_TEST

START_TEST(subpassages)
{
    fw_subpassage s[3] = {{0.04, 0.02, 300.0, 0.0}, {0.09, 0.05, 600.0, 0.0}, {0.06, 0.03, 450.0, 0.0}};
    double beta[3], pe[3];
    const double alpha = 1e-3;
    ck_assert_int_eq(fw_beta_subpassage(s, 3, alpha, beta, NULL), FW_OK);
    for (int i = 0; i < 3; i++) s[i].clearance_m = beta[i];
    double p = fw_p_touch_passage(s, 3, pe);
    ck_assert_double_eq_tol(p / alpha, 1.0, 1e-9);
    for (int i = 0; i < 3; i++) ck_assert_double_eq_tol(pe[i], 1.0 - pow(1.0 - alpha, 1.0 / 3.0), 1e-12);
    /* one sub-passage is Eq. 5.28 */
    double b1;
    ck_assert_int_eq(fw_beta_subpassage(s, 1, alpha, &b1, NULL), FW_OK);
    double b2;
    fw_beta_for_alpha(s[0].m0, s[0].m2, s[0].duration_s, alpha, &b2, NULL);
    ck_assert_double_eq_tol(b1, b2, 1e-15);
}
END_TEST

/* A PM-shaped response spectrum cut off at 2 rad/s, so that records sampled at
 * dt = 0.25 s resolve every crossing (>= 12 samples per period). */
static double cut_density(double w, void *ctx)
{
    return w <= 2.0 ? fw_spectrum_eval((const fw_spectrum *)ctx, w) : 0.0;
}

/* Monte Carlo: records of a Gaussian process with that spectrum (as the
 * response), random amplitudes. */
START_TEST(simulation_matches_rice_poisson)
{
    fw_sea_params sp = {FW_SPECTRUM_PM_MODIFIED, 1.0, 8.0, 0.0, 0.0};
    fw_spectrum s;
    ck_assert_int_eq(fw_spectrum_init(&s, &sp, NULL), FW_OK);
    const size_t n = 1 << 20;
    const double dt = 0.25;
    const int R = 4;
    double *x = malloc(n * sizeof *x);
    /* moments of the discrete spectrum synthesised */
    double dw = 2 * FW_PI / (n * dt), m0 = 0, m2 = 0;
    for (size_t k = 1; k < n / 2; k++) {
        double v = cut_density(k * dw, &s) * dw;
        m0 += v;
        m2 += v * (k * dw) * (k * dw);
    }
    const double level = 2.0 * sqrt(m0), beta = 3.2 * sqrt(m0), th = 1800.0;
    const size_t win = (size_t)(th / dt);
    double crossings = 0.0, windows = 0.0, hit = 0.0;
    for (int r = 0; r < R; r++) {
        fw_rng g;
        fw_rng_init(&g, 99, (uint64_t)r);
        ck_assert_int_eq(fw_synth_gaussian(cut_density, &s, n, dt, 1, &g, x, NULL), FW_OK);
        for (size_t j = 1; j < n; j++)
            if (x[j - 1] < level && x[j] >= level) crossings += 1.0;
        for (size_t w0 = 0; w0 + win <= n; w0 += win) {
            int touched = 0;
            for (size_t j = w0 + 1; j < w0 + win && !touched; j++)
                if (x[j - 1] > -beta && x[j] <= -beta) touched = 1; /* keel reaches the bottom */
            hit += touched;
            windows += 1.0;
        }
    }
    free(x);
    /* Rice: expected up-crossings of `level` = nu(level) * total time (exact in expectation);
     * Poisson-like counts: standard error ~ sqrt(count) (clustering makes it somewhat larger) */
    double expect = fw_crossing_rate(m0, m2, level) * (double)n * dt * R;
    ck_assert_msg(fabs(crossings - expect) < 4.0 * sqrt(expect), "crossings %g expected %g", crossings, expect);
    /* first passage in windows of th: binomial 99.7% interval */
    double p = fw_p_touch(m0, m2, beta, th), ph = hit / windows;
    double se = sqrt(p * (1 - p) / windows);
    ck_assert_msg(fabs(ph - p) < 3.0 * se, "first passage %g (of %g windows), Poisson %g, se %g", ph, windows, p, se);
}
END_TEST

Suite *ukc_suite(void);
Suite *ukc_suite(void)
{
    Suite *s = suite_create("ukc");
    TCase *tc = tcase_create("risk");
    tcase_add_test(tc, beta_round_trip);
    tcase_add_test(tc, ochi_limits);
    tcase_add_test(tc, extreme_rayleigh);
    tcase_add_test(tc, subpassages);
    tcase_add_test(tc, simulation_matches_rice_poisson);
    tcase_set_timeout(tc, 120);
    suite_add_tcase(s, tc);
    return s;
}
