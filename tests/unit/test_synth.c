/* Gaussian record synthesis.
 * Expected values: a naive sum of cosines written here (same phases from the
 * same generator stream), the exact variance sum S(w_k) dw (orthogonality of
 * the harmonics over one period), Rice's zero up-crossing rate
 * (1/2 pi) sqrt(m2/m0) and the Welch estimate of long records. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "fairway.h"


static fw_spectrum pm(double hs, double tz)
{
    fw_sea_params p = {FW_SPECTRUM_PM_MODIFIED, hs, tz, 0.0, 0.0};
    fw_spectrum s;
    ck_assert_int_eq(fw_spectrum_init(&s, &p, NULL), FW_OK);
    return s;
}

START_TEST(synth_matches_naive_sum)
{
    fw_spectrum s = pm(2.0, 6.0);
    const size_t sizes[] = {64, 65, 250};
    for (size_t t = 0; t < 3; t++) {
        size_t n = sizes[t];
        const double dt = 0.5;
        double *x = malloc(n * sizeof *x);
        fw_rng g;
        fw_rng_init(&g, 42, 7);
        ck_assert_int_eq(fw_synth_gaussian(fw_spectrum_density_cb, &s, n, dt, 0, &g, x, NULL), FW_OK);
        fw_rng h;
        fw_rng_init(&h, 42, 7);
        double dw = 2.0 * FW_PI / (n * dt);
        size_t kmax = (n % 2 == 0) ? n / 2 - 1 : n / 2;
        double *a = malloc((kmax + 1) * sizeof *a), *ph = malloc((kmax + 1) * sizeof *ph);
        double var = 0.0;
        for (size_t k = 1; k <= kmax; k++) {
            a[k] = sqrt(2.0 * fw_spectrum_eval(&s, k * dw) * dw);
            ph[k] = 2.0 * FW_PI * fw_rng_uniform(&h);
            var += 0.5 * a[k] * a[k];
        }
        double maxerr = 0.0, mean = 0.0, ms = 0.0;
        for (size_t j = 0; j < n; j++) {
            double v = 0.0;
            for (size_t k = 1; k <= kmax; k++) v += a[k] * cos(k * dw * j * dt + ph[k]);
            if (fabs(v - x[j]) > maxerr) maxerr = fabs(v - x[j]);
            mean += x[j];
            ms += x[j] * x[j];
        }
        ck_assert_msg(maxerr < 1e-12 * sqrt(var) * 4.0, "n=%zu maxerr %g", n, maxerr);
        ck_assert_double_eq_tol(mean / n, 0.0, 1e-13);
        ck_assert_double_eq_tol(ms / n, var, 1e-12 * var);
        free(x); free(a); free(ph);
    }
}
END_TEST

START_TEST(synth_statistics)
{
    /* One long record with random amplitudes: crossing rate and Welch PSD. */
    fw_spectrum s = pm(1.5, 7.0);
    const size_t n = 1 << 17;
    const double dt = 0.25;
    double *x = malloc(n * sizeof *x);
    fw_rng g;
    fw_rng_init(&g, 2026, 0);
    ck_assert_int_eq(fw_synth_gaussian(fw_spectrum_density_cb, &s, n, dt, 1, &g, x, NULL), FW_OK);
    /* moments of the discrete spectrum actually synthesised */
    double dw = 2.0 * FW_PI / (n * dt), m0 = 0.0, m2 = 0.0;
    for (size_t k = 1; k < n / 2; k++) {
        double v = fw_spectrum_eval(&s, k * dw) * dw;
        m0 += v;
        m2 += v * (k * dw) * (k * dw);
    }
    size_t up = 0;
    double ms = 0.0;
    for (size_t j = 0; j < n; j++) {
        ms += x[j] * x[j];
        if (j > 0 && x[j - 1] < 0.0 && x[j] >= 0.0) up++;
    }
    ms /= n;
    /* ~4500 crossings and ~32768 s / (Tz * a few) independent stretches:
     * a 5% band is > 4 standard errors for both */
    ck_assert(fabs(ms / m0 - 1.0) < 0.05);
    double rate = up / (n * dt), rice = sqrt(m2 / m0) / (2.0 * FW_PI);
    ck_assert_msg(fabs(rate / rice - 1.0) < 0.05, "rate %g rice %g", rate, rice);
    /* Welch of the record: m0 and Tz within a few percent */
    fw_welch_opts o = fw_welch_defaults();
    o.segment = 1024;
    size_t nf = fw_welch_nfreq(1024);
    double *w = malloc(nf * sizeof *w), *p = malloc(nf * sizeof *p);
    const double *rec[1] = {x};
    ck_assert_int_eq(fw_welch(rec, 1, n, dt, &o, w, p, NULL), FW_OK);
    fw_moments m;
    ck_assert_int_eq(fw_moments_sampled(w, p, nf, 0, &m, NULL), FW_OK);
    ck_assert(fabs(m.m0 / m0 - 1.0) < 0.05);
    ck_assert(fabs(m.tz_s / (2.0 * FW_PI * sqrt(m0 / m2)) - 1.0) < 0.03);
    free(x); free(w); free(p);
}
END_TEST

START_TEST(synth_reproducible_and_errors)
{
    fw_spectrum s = pm(2.0, 6.0);
    double a[128], b[128], c[128];
    fw_rng g;
    fw_rng_init(&g, 5, 1);
    ck_assert_int_eq(fw_synth_gaussian(fw_spectrum_density_cb, &s, 128, 0.5, 1, &g, a, NULL), FW_OK);
    fw_rng_init(&g, 5, 1);
    ck_assert_int_eq(fw_synth_gaussian(fw_spectrum_density_cb, &s, 128, 0.5, 1, &g, b, NULL), FW_OK);
    fw_rng_init(&g, 5, 2);
    ck_assert_int_eq(fw_synth_gaussian(fw_spectrum_density_cb, &s, 128, 0.5, 1, &g, c, NULL), FW_OK);
    int same = 1, differ = 0;
    for (int j = 0; j < 128; j++) {
        same &= a[j] == b[j];
        differ |= a[j] != c[j];
    }
    ck_assert(same);
    ck_assert(differ);
    fw_error err = {0};
    ck_assert_int_eq(fw_synth_gaussian(fw_spectrum_density_cb, &s, 1, 0.5, 0, &g, a, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "n");
    ck_assert_int_eq(fw_synth_gaussian(fw_spectrum_density_cb, &s, 128, -0.5, 0, &g, a, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "dt");
}
END_TEST

Suite *synth_suite(void);
Suite *synth_suite(void)
{
    Suite *s = suite_create("synth");
    TCase *tc = tcase_create("gaussian");
    tcase_add_test(tc, synth_matches_naive_sum);
    tcase_add_test(tc, synth_statistics);
    tcase_add_test(tc, synth_reproducible_and_errors);
    tcase_set_timeout(tc, 60);
    suite_add_tcase(s, tc);
    return s;
}
