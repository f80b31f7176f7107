/* Sea-state sampling, Gamma alternative, persistence and generation checks
 * (thesis Ch. 6.3.1, 6.3.3; core/sea/climate.c, core/sim/gencheck.c).
 *
 * Expected values: the Cam Pha tables (Table 6.2/6.3, printed totals 100.37%),
 * class frequencies by chi-square at fixed seeds (p-values asserted > 0.01),
 * the persistence chain's closed forms (mean steps between redraws
 * 1/(1 - q), lag-1 autocorrelation q = exp(-dt/tau)), hand-computed
 * chi-square statistics and Kolmogorov's Q(1) = 0.26999967. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/climate.h"
#include "fairway/gencheck.h"
#include "fairway/stats.h"
#include "campha/campha_tables.h"

Suite *climate_suite(void);

static fw_climate *make_campha(fw_gamma_fit fit, fw_climate_info *info)
{
    double ang[8];
    fw_climate_spec s = campha_spec(ang);
    s.gamma_fit = fit;
    fw_climate *c = NULL;
    fw_error e = {0};
    c = fw_climate_new(&s, info, &e);
    int rc = c ? FW_OK : e.code;
    ck_assert_msg(rc == FW_OK, "%s", e.message);
    return c;
}

START_TEST(campha_tables_load)
{
    fw_climate_info info;
    fw_climate *c = make_campha(FW_GAMMA_FIT_MOMENTS, &info);
    ck_assert_double_eq_tol(info.sum_hs_tz, 100.37, 1e-9);
    ck_assert_double_eq_tol(info.sum_hs_dir, 100.37, 1e-9);
    ck_assert_int_eq(info.normalised, 1);
    ck_assert(info.max_row_mismatch < 1e-9);
    const double *ph = fw_climate_p_hs(c);
    double s = 0.0;
    for (int i = 0; i < 8; i++) s += ph[i];
    ck_assert_double_eq_tol(s, 1.0, 1e-12);
    ck_assert_double_eq_tol(ph[0], 42.96 / 100.37, 1e-12);
    ck_assert_double_eq_tol(fw_climate_p_tz(c)[1], 26.99 / 100.37, 1e-12);
    ck_assert_double_eq_tol(fw_climate_p_dir(c)[3], 26.25 / 100.37, 1e-12);
    ck_assert(info.gamma_shape > 0.5 && info.gamma_shape < 5.0);
    fw_climate_free(c);
    fw_climate_free(NULL);
}
END_TEST

static int new_err(fw_climate_spec *s, fw_error *e)
{
    fw_climate *c = NULL;
    memset(e, 0, sizeof *e);
    c = fw_climate_new(s, NULL, e);
    int rc = c ? FW_OK : e->code;
    ck_assert(c == NULL || rc == FW_OK);
    fw_climate_free(c);
    return rc;
}

START_TEST(bad_tables)
{
    double ang[8], cells[64], dcells[64];
    fw_error e;
    fw_climate_spec s = campha_spec(ang);
    memcpy(cells, campha_hs_tz, sizeof cells);
    memcpy(dcells, campha_hs_dir, sizeof dcells);
    s.p_hs_tz = cells;
    s.p_hs_dir = dcells;

    cells[10] = -0.1; /* negative cell */
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    ck_assert_msg(strstr(e.message, "p_hs_tz[1][2] is negative") != NULL, "%s", e.message);
    cells[10] = 6.56;

    cells[0] = 22.25; /* sums to 110.37 */
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    ck_assert_msg(strstr(e.message, "sums to 110.37") != NULL, "%s", e.message);
    ck_assert_str_eq(e.field, "p_hs_tz");
    cells[0] = 12.25;

    cells[0] = 11.70; /* sums to 99.82: inside 0.5%, but row 0 now disagrees with Table 6.3 by 0.55 */
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    ck_assert_msg(strstr(e.message, "row 0") != NULL, "%s", e.message);
    cells[0] = 12.25;

    s.tol = 0.001; /* 100.37 is then outside the tolerance */
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    ck_assert_msg(strstr(e.message, "sums to 100.37, expected 100 within 0.1%") != NULL, "%s", e.message);
    s.tol = 0.0;

    double zeros[64] = {0};
    s.p_hs_tz = zeros; /* all-zero table */
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    ck_assert_msg(strstr(e.message, "empty") != NULL, "%s", e.message);
    s.p_hs_tz = cells;

    s.n_tz = 0; /* no cells */
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    ck_assert_msg(strstr(e.message, "empty") != NULL, "%s", e.message);
    s.n_tz = 8;

    cells[5] = NAN;
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    cells[5] = 0.48;

    double edges[9];
    memcpy(edges, campha_hs_edges, sizeof edges);
    edges[3] = edges[2];
    s.hs_edges_m = edges;
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "hs_edges_m");
    s.hs_edges_m = campha_hs_edges;

    dcells[63] = 0.0; /* top Hs class has no direction */
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    dcells[63] = 0.01;

    s.gamma_shape = -1.0;
    s.gamma_scale = 1.0;
    ck_assert_int_eq(new_err(&s, &e), FW_EINVAL);
    s.gamma_shape = 0.0;
    s.gamma_scale = 0.0;

    ck_assert_int_eq(new_err(&s, &e), FW_OK);
}
END_TEST

#define NSAMP 20000

START_TEST(table_sampling_frequencies)
{
    fw_climate *c = make_campha(FW_GAMMA_FIT_MOMENTS, NULL);
    fw_seastate *st = malloc(NSAMP * sizeof *st);
    fw_rng r;
    fw_rng_init(&r, 20080601, 0);
    fw_error e = {0};
    int bad = 0; /* (no ck_assert in hot loops: Check logs every assertion) */
    for (int i = 0; i < NSAMP; i++) {
        bad += fw_climate_sample(c, FW_CLIMATE_TABLE, &r, &st[i], &e) != FW_OK;
        const fw_seastate *s = &st[i];
        bad += !(s->hs_m >= campha_hs_edges[s->hs_class] && s->hs_m <= campha_hs_edges[s->hs_class + 1]);
        bad += !(s->tz_s >= campha_tz_edges[s->tz_class] && s->tz_s <= campha_tz_edges[s->tz_class + 1]);
        bad += !(campha_hs_tz[s->hs_class * 8 + s->tz_class] > 0.0);
        bad += !(campha_hs_dir[s->hs_class * 8 + s->dir_class] > 0.0);
        bad += !(s->dir_class == 7 ? isnan(s->angle_deg) : s->angle_deg == 108.0 + 22.5 * s->dir_class);
    }
    ck_assert_int_eq(bad, 0);
    static const fw_climate_check_kind kinds[] = {FW_CHECK_HS_TZ, FW_CHECK_HS, FW_CHECK_TZ, FW_CHECK_DIR};
    for (size_t k = 0; k < 4; k++) {
        fw_gof g;
        ck_assert_int_eq(fw_climate_check(c, kinds[k], st, NSAMP, &g, &e), FW_OK);
        ck_assert_msg(g.p_value > 0.01, "kind %d: chi2 %g dof %g p %g", (int)kinds[k], g.stat, g.dof, g.p_value);
        ck_assert(g.dof >= 1.0);
    }
    /* the joint test pools the rare cells: 64 cells, of which the < 5-expected ones pooled */
    fw_gof g;
    fw_climate_check(c, FW_CHECK_HS_TZ, st, NSAMP, &g, &e);
    ck_assert(g.pooled > 0 && g.cells < 64);
    free(st);
    fw_climate_free(c);
}
END_TEST

START_TEST(gamma_alternative)
{
    fw_climate_info im, iml;
    fw_climate *cm = make_campha(FW_GAMMA_FIT_MOMENTS, &im);
    fw_climate *c = make_campha(FW_GAMMA_FIT_GROUPED_ML, &iml);
    /* method of moments on midpoints with Sheppard's correction, by hand */
    const double *p = fw_climate_p_hs(cm);
    double m1 = 0, m2 = 0;
    for (int i = 0; i < 8; i++) {
        double mid = 0.25 + 0.5 * i;
        m1 += p[i] * mid;
        m2 += p[i] * mid * mid;
    }
    double var = m2 - m1 * m1 - 0.25 / 12.0;
    ck_assert_double_eq_tol(im.gamma_shape, m1 * m1 / var, 1e-12);
    ck_assert_double_eq_tol(im.gamma_scale, var / m1, 1e-12);
    /* grouped ML is a stationary point of the grouped likelihood: nudging
     * either parameter by 1% must not increase it */
    double q[8];
    ck_assert_int_eq(fw_climate_gamma_class_probs(c, q, NULL), FW_OK);
    double ll0 = 0;
    for (int i = 0; i < 8; i++) ll0 += p[i] * log(q[i]);
    for (int d = 0; d < 4; d++) {
        double k = iml.gamma_shape * (d == 0 ? 1.01 : d == 1 ? 0.99 : 1.0);
        double th = iml.gamma_scale * (d == 2 ? 1.01 : d == 3 ? 0.99 : 1.0);
        double ll = 0, prev = 0;
        for (int i = 0; i < 8; i++) {
            double cdf = i == 7 ? 1.0 : fw_gamma_cdf(campha_hs_edges[i + 1], k, th);
            ll += p[i] * log(cdf - prev);
            prev = cdf;
        }
        ck_assert_msg(ll <= ll0 + 1e-12, "d %d: %.15g > %.15g", d, ll, ll0);
    }
    /* samples of the Gamma mode follow the Gamma class probabilities and the Tz marginal */
    fw_seastate *st = malloc(NSAMP * sizeof *st);
    fw_rng r;
    fw_rng_init(&r, 7, 3);
    int bad = 0;
    for (int i = 0; i < NSAMP; i++) bad += fw_climate_sample(c, FW_CLIMATE_GAMMA, &r, &st[i], NULL) != FW_OK;
    ck_assert_int_eq(bad, 0);
    fw_gof g;
    ck_assert_int_eq(fw_climate_check(c, FW_CHECK_HS_GAMMA, st, NSAMP, &g, NULL), FW_OK);
    ck_assert_msg(g.p_value > 0.01, "gamma: chi2 %g p %g", g.stat, g.p_value);
    ck_assert_int_eq(fw_climate_check(c, FW_CHECK_TZ, st, NSAMP, &g, NULL), FW_OK);
    ck_assert_msg(g.p_value > 0.01, "tz: chi2 %g p %g", g.stat, g.p_value);
    ck_assert_int_eq(fw_climate_check(c, FW_CHECK_DIR, st, NSAMP, &g, NULL), FW_OK);
    ck_assert_msg(g.p_value > 0.01, "dir: chi2 %g p %g", g.stat, g.p_value);
    free(st);
    fw_climate_free(c);
    fw_climate_free(cm);
}
END_TEST

START_TEST(grouped_ml_recovers_parameters)
{
    /* a table of exact Gamma(2.2, 0.35) class probabilities is fitted back */
    double edges[21], cells[20], ph[20];
    for (int i = 0; i <= 20; i++) edges[i] = 0.25 * i;
    double prev = 0.0;
    for (int i = 0; i < 20; i++) {
        double cdf = i == 19 ? 1.0 : fw_gamma_cdf(edges[i + 1], 2.2, 0.35);
        cells[i] = cdf - prev;
        prev = cdf;
    }
    double tz_edges[2] = {4.0, 6.0};
    fw_climate_spec s = {0};
    s.n_hs = 20;
    s.n_tz = 1;
    s.hs_edges_m = edges;
    s.tz_edges_s = tz_edges;
    s.p_hs_tz = cells;
    s.total = 1.0;
    s.gamma_fit = FW_GAMMA_FIT_GROUPED_ML;
    fw_climate *c = NULL;
    fw_climate_info info;
    fw_error e = {0};
    ck_assert((c = fw_climate_new(&s, &info, &e)) != NULL);
    ck_assert_msg(fabs(info.gamma_shape - 2.2) < 1e-4 && fabs(info.gamma_scale - 0.35) < 1e-5, "%.10g %.10g",
                  info.gamma_shape, info.gamma_scale);
    ck_assert_int_eq(info.normalised, 0);
    ck_assert_int_eq(fw_climate_check(c, FW_CHECK_DIR, NULL, 0, &(fw_gof){0}, &e), FW_EINVAL);
    (void)ph;
    fw_climate_free(c);
}
END_TEST

START_TEST(persistence_marginal_and_duration)
{
    fw_climate *c = make_campha(FW_GAMMA_FIT_MOMENTS, NULL);
    const double tau = 4.0, dt = 1.0, q = exp(-dt / tau);
    const int nsteps = 300000, thin = 30;
    fw_seastate s, *kept = malloc((size_t)(nsteps / thin) * sizeof *kept);
    fw_rng r;
    fw_rng_init(&r, 11, 0);
    ck_assert_int_eq(fw_climate_sample(c, FW_CLIMATE_TABLE, &r, &s, NULL), FW_OK);
    long redraws = 0, nk = 0, cell_runs = 0, cell_steps = 0, fails = 0;
    double sx = 0, sxx = 0, sxy = 0, prev = s.hs_m;
    int prev_cell = s.hs_class * 8 + s.tz_class;
    for (int i = 0; i < nsteps; i++) {
        int ch = 0;
        fails += fw_climate_persist(c, FW_CLIMATE_TABLE, tau, dt, &r, &s, &ch, NULL) != FW_OK;
        redraws += ch;
        sx += s.hs_m;
        sxx += s.hs_m * s.hs_m;
        sxy += s.hs_m * prev;
        prev = s.hs_m;
        int cell = s.hs_class * 8 + s.tz_class;
        if (prev_cell == 0) cell_steps++;
        if (prev_cell == 0 && cell != 0) cell_runs++;
        prev_cell = cell;
        if (i % thin == 0) kept[nk++] = s;
    }
    ck_assert_int_eq((int)fails, 0);
    /* mean number of steps between redraws = 1/(1 - q) */
    double mean_run = (double)nsteps / (double)redraws, want = 1.0 / (1.0 - q);
    ck_assert_msg(fabs(mean_run / want - 1.0) < 0.02, "run %g want %g", mean_run, want);
    /* lag-1 autocorrelation of Hs = q */
    double m = sx / nsteps, v = sxx / nsteps - m * m, rho = (sxy / nsteps - m * m) / v;
    ck_assert_msg(fabs(rho - q) < 0.02, "rho %g q %g", rho, q);
    /* runs of the most frequent cell (Hs 0-0.5, Tz 3-5: pi = 12.25/100.37... cell 0) last 1/((1-q)(1-pi)) steps */
    double pi0 = fw_climate_p_hs_tz(c)[0], cell_run = (double)cell_steps / (double)cell_runs;
    double want_cell = 1.0 / ((1.0 - q) * (1.0 - pi0));
    ck_assert_msg(fabs(cell_run / want_cell - 1.0) < 0.05, "cell run %g want %g", cell_run, want_cell);
    /* the thinned states (correlation exp(-30/4) = 5e-4) follow the table */
    fw_gof g;
    ck_assert_int_eq(fw_climate_check(c, FW_CHECK_HS_TZ, kept, (size_t)nk, &g, NULL), FW_OK);
    ck_assert_msg(g.p_value > 0.01, "chi2 %g dof %g p %g", g.stat, g.dof, g.p_value);
    ck_assert_int_eq(fw_climate_check(c, FW_CHECK_DIR, kept, (size_t)nk, &g, NULL), FW_OK);
    ck_assert_msg(g.p_value > 0.01, "dir chi2 %g p %g", g.stat, g.p_value);
    free(kept);
    fw_climate_free(c);
}
END_TEST

START_TEST(persistence_limits_and_series)
{
    fw_climate *c = make_campha(FW_GAMMA_FIT_MOMENTS, NULL);
    fw_rng r;
    fw_rng_init(&r, 5, 1);
    fw_seastate seq[50];
    ck_assert_int_eq(fw_climate_series(c, FW_CLIMATE_TABLE, INFINITY, 1.0, &r, 50, seq, NULL), FW_OK);
    for (int i = 1; i < 50; i++) ck_assert(seq[i].hs_m == seq[0].hs_m && seq[i].tz_s == seq[0].tz_s);
    ck_assert_int_eq(fw_climate_series(c, FW_CLIMATE_TABLE, 0.0, 1.0, &r, 50, seq, NULL), FW_OK);
    for (int i = 1; i < 50; i++) ck_assert(seq[i].hs_m != seq[i - 1].hs_m);
    /* same seed and stream, same sequence */
    fw_seastate a[20], b[20];
    fw_rng_init(&r, 9, 4);
    fw_climate_series(c, FW_CLIMATE_GAMMA, 6.0, 0.5, &r, 20, a, NULL);
    fw_rng_init(&r, 9, 4);
    fw_climate_series(c, FW_CLIMATE_GAMMA, 6.0, 0.5, &r, 20, b, NULL);
    for (int i = 0; i < 20; i++)
        ck_assert(a[i].hs_m == b[i].hs_m && a[i].tz_s == b[i].tz_s && a[i].hs_class == b[i].hs_class &&
                  a[i].tz_class == b[i].tz_class && a[i].dir_class == b[i].dir_class);
    fw_error e = {0};
    ck_assert_int_eq(fw_climate_persist(c, FW_CLIMATE_TABLE, -1.0, 1.0, &r, &a[0], NULL, &e), FW_EINVAL);
    ck_assert_str_eq(e.field, "tau_h");
    ck_assert_int_eq(fw_climate_sample(c, (fw_climate_mode)7, &r, &a[0], &e), FW_EINVAL);
    fw_climate_free(c);
}
END_TEST

START_TEST(gof_chisq_hand)
{
    /* counts 30, 50, 20 against 0.25, 0.5, 0.25: (30-25)^2/25 + 0 + (20-25)^2/25 = 2, dof 2, p = e^-1 */
    double cnt[3] = {30, 50, 20}, p[3] = {0.25, 0.5, 0.25};
    fw_gof g;
    ck_assert_int_eq(fw_gof_chisq(cnt, p, 3, 0, 0.0, &g, NULL), FW_OK);
    ck_assert_double_eq_tol(g.stat, 2.0, 1e-12);
    ck_assert_double_eq(g.dof, 2.0);
    ck_assert_double_eq_tol(g.p_value, exp(-1.0), 1e-12);
    /* pooling: expected 2, 2 below 5 are pooled into one cell of expected 4,
     * still < 5, then merged with the smallest regular cell (expected 16) */
    double cnt2[4] = {80, 16, 1, 3}, p2[4] = {0.80, 0.16, 0.02, 0.02};
    ck_assert_int_eq(fw_gof_chisq(cnt2, p2, 4, 0, 5.0, &g, NULL), FW_OK);
    ck_assert_int_eq((int)g.cells, 2);
    ck_assert_int_eq((int)g.pooled, 2);
    ck_assert_double_eq_tol(g.stat, 0.0, 1e-12);
    /* impossible cell observed */
    double cnt3[3] = {10, 10, 1}, p3[3] = {0.5, 0.5, 0.0};
    ck_assert_int_eq(fw_gof_chisq(cnt3, p3, 3, 0, 5.0, &g, NULL), FW_OK);
    ck_assert(isinf(g.stat) && g.p_value == 0.0);
    fw_error e = {0};
    double neg[2] = {-1, 3}, pp[2] = {0.5, 0.5};
    ck_assert_int_eq(fw_gof_chisq(neg, pp, 2, 0, 5.0, &g, &e), FW_EINVAL);
    double c2[2] = {10, 10};
    ck_assert_int_eq(fw_gof_chisq(c2, pp, 2, 1, 5.0, &g, &e), FW_EDOMAIN);
}
END_TEST

START_TEST(gof_exponential)
{
    ck_assert_double_eq_tol(fw_kolmogorov_sf(1.0), 0.26999967167735456, 1e-12);
    ck_assert_double_eq_tol(fw_kolmogorov_sf(1.3580986393225505), 0.05, 1e-6);
    enum { N = 5000 };
    double *x = malloc(N * sizeof *x);
    fw_rng r;
    fw_rng_init(&r, 2008, 0);
    const double rate = 10.0 / 360.0; /* 10 ships per 360 days, per day */
    for (int i = 0; i < N; i++) x[i] = fw_rng_exponential(&r, rate);
    fw_gof g;
    ck_assert_int_eq(fw_gof_ks_exponential(x, N, rate, &g, NULL), FW_OK);
    ck_assert_msg(g.p_value > 0.01 && g.stat < 0.03, "D %g p %g", g.stat, g.p_value);
    ck_assert_int_eq(fw_gof_chisq_exponential(x, N, rate, 20, 0, &g, NULL), FW_OK);
    ck_assert_msg(g.p_value > 0.01 && g.dof == 19.0, "chi2 %g p %g", g.stat, g.p_value);
    /* a wrong rate is rejected */
    ck_assert_int_eq(fw_gof_ks_exponential(x, N, 1.2 * rate, &g, NULL), FW_OK);
    ck_assert_msg(g.p_value < 1e-6, "D %g p %g", g.stat, g.p_value);
    ck_assert_int_eq(fw_gof_chisq_exponential(x, N, 1.2 * rate, 20, 0, &g, NULL), FW_OK);
    ck_assert(g.p_value < 1e-6);
    fw_error e = {0};
    x[3] = -1.0;
    ck_assert_int_eq(fw_gof_ks_exponential(x, N, rate, &g, &e), FW_EINVAL);
    ck_assert_int_eq(fw_gof_ks_exponential(x, N, 0.0, &g, &e), FW_EINVAL);
    free(x);
}
END_TEST

Suite *climate_suite(void)
{
    Suite *s = suite_create("climate");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, campha_tables_load);
    tcase_add_test(tc, bad_tables);
    tcase_add_test(tc, table_sampling_frequencies);
    tcase_add_test(tc, gamma_alternative);
    tcase_add_test(tc, grouped_ml_recovers_parameters);
    tcase_add_test(tc, persistence_marginal_and_duration);
    tcase_add_test(tc, persistence_limits_and_series);
    tcase_add_test(tc, gof_chisq_hand);
    tcase_add_test(tc, gof_exponential);
    suite_add_tcase(s, tc);
    return s;
}
