/* Welch PSD, half-power bandwidth and Eq. 4.7.
 * Expected values: scipy.signal.welch (peer tool, tests/peer/psd_reference.py ->
 * psd_scipy_ref.h), Parseval's theorem, Gaussian-peak closed forms, and the
 * thesis's own worked example of Eq. 4.7 (Ch. 4.2.3). */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "fairway.h"
#include "psd_scipy_ref.h"


static double record_value(int j)
{
    double dj = (double)j;
    return sin(0.3 * dj) + 0.5 * cos(1.1 * dj + 0.2) + 0.2 * sin(0.017 * dj * dj) + 1e-3 * dj + 2.0;
}

static void check_case(fw_window win, size_t seg, double overlap, fw_detrend det, const double *ref_x,
                       const double *ref_xy, const double *ref_f, size_t nref)
{
    static double x[PSD_REF_N], y[PSD_REF_N];
    for (int j = 0; j < PSD_REF_N; j++) {
        x[j] = record_value(j);
        y[j] = 0.5 * record_value(j + 17);
    }
    fw_welch_opts o = fw_welch_defaults();
    o.window = win;
    o.segment = seg;
    o.overlap = overlap;
    o.detrend = det;
    size_t nf = fw_welch_nfreq(seg);
    ck_assert_uint_eq(nf, nref);
    double *w = malloc(nf * sizeof *w), *s = malloc(nf * sizeof *s);
    const double *one[1] = {x};
    const double *two[2] = {x, y};
    fw_error err = {0};
    ck_assert_int_eq(fw_welch(one, 1, PSD_REF_N, PSD_REF_DT, &o, w, s, &err), FW_OK);
    double peak = 0.0;
    for (size_t k = 0; k < nf; k++) if (ref_x[k] > peak) peak = ref_x[k];
    for (size_t k = 0; k < nf; k++) {
        /* scipy's density is per Hz; ours per rad/s: S_w = S_f / (2 pi), w = 2 pi f */
        ck_assert_double_eq_tol(w[k], 2.0 * FW_PI * ref_f[k], 1e-12);
        ck_assert_double_eq_tol(s[k] * 2.0 * FW_PI, ref_x[k], 1e-10 * peak);
    }
    ck_assert_int_eq(fw_welch(two, 2, PSD_REF_N, PSD_REF_DT, &o, w, s, &err), FW_OK);
    for (size_t k = 0; k < nf; k++) ck_assert_double_eq_tol(s[k] * 2.0 * FW_PI, ref_xy[k], 1e-10 * peak);
    free(w);
    free(s);
}

START_TEST(welch_matches_scipy)
{
    check_case(FW_WINDOW_HANN, 64, 0.5, FW_DETREND_CONSTANT, psd_ref_hann64_x, psd_ref_hann64_xy, psd_ref_hann64_f,
               sizeof psd_ref_hann64_f / sizeof(double));
    check_case(FW_WINDOW_HAMMING, 100, 0.25, FW_DETREND_LINEAR, psd_ref_hamming100_x, psd_ref_hamming100_xy,
               psd_ref_hamming100_f, sizeof psd_ref_hamming100_f / sizeof(double));
    check_case(FW_WINDOW_BOXCAR, 65, 0.0, FW_DETREND_NONE, psd_ref_boxcar65_x, psd_ref_boxcar65_xy,
               psd_ref_boxcar65_f, sizeof psd_ref_boxcar65_f / sizeof(double));
    check_case(FW_WINDOW_BLACKMAN, 128, 0.5, FW_DETREND_CONSTANT, psd_ref_blackman128_x, psd_ref_blackman128_xy,
               psd_ref_blackman128_f, sizeof psd_ref_blackman128_f / sizeof(double));
}
END_TEST

/* Parseval: one boxcar segment over the whole record, no detrend: the sum of
 * S over the bins times d omega is the mean square, exactly (even and odd n). */
START_TEST(welch_parseval)
{
    for (size_t n = 99; n <= 100; n++) {
        double x[100], ms = 0.0;
        for (size_t j = 0; j < n; j++) {
            x[j] = record_value((int)j * 3) - 1.7;
            ms += x[j] * x[j];
        }
        ms /= (double)n;
        fw_welch_opts o = fw_welch_defaults();
        o.window = FW_WINDOW_BOXCAR;
        o.detrend = FW_DETREND_NONE;
        o.segment = n;
        o.overlap = 0.0;
        double w[51], s[51];
        const double *rec[1] = {x};
        const double dt = 0.25;
        ck_assert_int_eq(fw_welch(rec, 1, n, dt, &o, w, s, NULL), FW_OK);
        double dw = 2.0 * FW_PI / ((double)n * dt), sum = 0.0;
        for (size_t k = 0; k < fw_welch_nfreq(n); k++) sum += s[k] * dw;
        ck_assert_double_eq_tol(sum, ms, 1e-13 * ms);
    }
}
END_TEST

START_TEST(welch_errors)
{
    double x[10] = {0};
    const double *rec[1] = {x};
    double w[10], s[10];
    fw_error err = {0};
    fw_welch_opts o = fw_welch_defaults();
    ck_assert_int_eq(fw_welch(rec, 1, 10, 0.0, &o, w, s, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "dt");
    o.overlap = 1.0;
    ck_assert_int_eq(fw_welch(rec, 1, 10, 1.0, &o, w, s, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "overlap");
    o = fw_welch_defaults();
    o.segment = 11;
    ck_assert_int_eq(fw_welch(rec, 1, 10, 1.0, &o, w, s, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "segment");
    ck_assert_int_eq(fw_welch(rec, 0, 10, 1.0, NULL, w, s, &err), FW_EINVAL);
    x[3] = NAN;
    ck_assert_int_eq(fw_welch(rec, 1, 10, 1.0, NULL, w, s, &err), FW_EINVAL);
    ck_assert_str_eq(err.field, "records");
}
END_TEST

/* Gaussian peak exp(-(w-w0)^2 / (2 s^2)): half-power points at w0 -+ s sqrt(2 ln 2). */
START_TEST(bandwidth_gaussian_peak)
{
    enum { N = 4001 };
    static double w[N], s[N];
    const double sig = 0.1, w0 = 1.0;
    for (int i = 0; i < N; i++) {
        w[i] = 3.0 * i / (N - 1.0);
        s[i] = exp(-0.5 * pow((w[i] - w0) / sig, 2));
    }
    double bh, p, lo, hi;
    ck_assert_int_eq(fw_half_power_bandwidth(w, s, N, &bh, &p, &lo, &hi, NULL), FW_OK);
    double exact = 2.0 * sig * sqrt(2.0 * log(2.0));
    ck_assert_double_eq_tol(bh, exact, 1e-6); /* linear interpolation, h = 7.5e-4 */
    ck_assert_double_eq_tol(p, w0, 3.0 / (N - 1.0)); /* the grid sample nearest the peak */
    ck_assert(lo < w0 && hi > w0);
    /* peak at zero: B_h = omega_2 */
    for (int i = 0; i < N; i++) s[i] = exp(-0.5 * pow(w[i] / sig, 2));
    ck_assert_int_eq(fw_half_power_bandwidth(w, s, N, &bh, NULL, NULL, NULL, NULL), FW_OK);
    ck_assert_double_eq_tol(bh, sig * sqrt(2.0 * log(2.0)), 1e-6);
    /* never falls to half above the peak */
    for (int i = 0; i < N; i++) s[i] = 1.0 + w[i];
    fw_error err = {0};
    ck_assert_int_eq(fw_half_power_bandwidth(w, s, N, &bh, NULL, NULL, NULL, &err), FW_EDOMAIN);
}
END_TEST

/* Thesis Ch. 4.2.3 (Ennore): B_h = 0.04 rad/s, N = 900 x 8 = 7200 samples at
 * dt = 1 s gives eps^2 = 0.0378, and eps^2 = 0.05 needs N "about 5070". */
START_TEST(eq_4_7_worked_example)
{
    ck_assert_double_eq_tol(fw_psd_eps2(7200.0, 1.0, 0.04), 0.0378, 0.00005);
    double n = fw_psd_samples_needed(0.05, 1.0, 0.04);
    ck_assert(fabs(n - 5070.0) < 15.0);
    /* inverse relation and dt scaling (T_r = N dt is what counts) */
    ck_assert_double_eq_tol(fw_psd_eps2(fw_psd_samples_needed(0.01, 0.5, 0.02), 0.5, 0.02), 0.01, 1e-14);
    ck_assert_double_eq_tol(fw_psd_eps2(7200.0, 1.0, 0.04), fw_psd_eps2(14400.0, 0.5, 0.04), 1e-15);
    ck_assert(isnan(fw_psd_eps2(0.0, 1.0, 0.04)));
    ck_assert(isnan(fw_psd_samples_needed(0.05, 1.0, -1.0)));
}
END_TEST

Suite *psd_suite(void);
Suite *psd_suite(void)
{
    Suite *s = suite_create("psd");
    TCase *tc = tcase_create("welch");
    tcase_add_test(tc, welch_matches_scipy);
    tcase_add_test(tc, welch_parseval);
    tcase_add_test(tc, welch_errors);
    tcase_add_test(tc, bandwidth_gaussian_peak);
    tcase_add_test(tc, eq_4_7_worked_example);
    suite_add_tcase(s, tc);
    return s;
}
