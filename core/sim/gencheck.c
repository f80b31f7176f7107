/* Goodness-of-fit checks of generated samples (thesis Ch. 6.3.3). See fairway/gencheck.h. */
#include "fairway/gencheck.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/stats.h"

int fw_gof_chisq(const double *counts, const double *prob, size_t m, size_t n_fitted, double min_expected,
                 fw_gof *out, fw_error *err)
{
    if (!counts || !prob || !out || m == 0) return fw_error_set(err, FW_EINVAL, NULL, "no cells");
    if (min_expected == 0.0) min_expected = 5.0;
    if (!(min_expected > 0.0) || !isfinite(min_expected))
        return fw_error_set(err, FW_EINVAL, "min_expected", "must be finite > 0, got %g", min_expected);
    double n = 0.0, ps = 0.0;
    for (size_t k = 0; k < m; k++) {
        if (!(counts[k] >= 0.0) || !isfinite(counts[k]))
            return fw_error_set(err, FW_EINVAL, "counts", "count %zu is negative or not finite", k);
        if (!(prob[k] >= 0.0) || !isfinite(prob[k]))
            return fw_error_set(err, FW_EINVAL, "prob", "probability %zu is negative or not finite", k);
        n += counts[k];
        ps += prob[k];
    }
    if (n == 0.0) return fw_error_set(err, FW_EINVAL, "counts", "no samples");
    if (ps == 0.0) return fw_error_set(err, FW_EINVAL, "prob", "all probabilities are zero");
    memset(out, 0, sizeof *out);
    out->n = (size_t)n;
    double stat = 0.0, pool_o = 0.0, pool_e = 0.0;
    size_t cells = 0, pooled = 0, smallest = m;
    double small_e = HUGE_VAL, small_o = 0.0;
    for (size_t k = 0; k < m; k++) {
        double e = n * prob[k] / ps;
        if (e == 0.0) {
            if (counts[k] > 0.0) {
                out->stat = HUGE_VAL;
                out->p_value = 0.0;
                out->dof = (double)m - 1.0 - (double)n_fitted;
                out->cells = m;
                return FW_OK;
            }
            continue; /* an impossible empty cell carries no information */
        }
        if (e < min_expected) {
            pool_o += counts[k];
            pool_e += e;
            pooled++;
            continue;
        }
        if (e < small_e) {
            small_e = e;
            small_o = counts[k];
            smallest = k;
        }
        stat += (counts[k] - e) * (counts[k] - e) / e;
        cells++;
    }
    if (pooled > 0) {
        if (pool_e < min_expected && smallest < m) {
            /* merge the pooled cell into the smallest regular cell */
            stat -= (small_o - small_e) * (small_o - small_e) / small_e;
            pool_o += small_o;
            pool_e += small_e;
            cells--;
        }
        stat += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        cells++;
    }
    double dof = (double)cells - 1.0 - (double)n_fitted;
    out->stat = stat;
    out->dof = dof;
    out->cells = cells;
    out->pooled = pooled;
    if (dof < 1.0)
        return fw_error_set(err, FW_EDOMAIN, "dof", "%zu cells after pooling leave %g degrees of freedom", cells, dof);
    out->p_value = fw_chisq_sf(stat, dof);
    return FW_OK;
}

double fw_kolmogorov_sf(double lambda)
{
    if (isnan(lambda)) return NAN;
    if (lambda <= 0.0) return 1.0;
    if (lambda < 0.2) return 1.0; /* Q > 1 - 1e-20: the alternating series is slow there */
    double s = 0.0, sign = 1.0;
    for (int j = 1; j <= 100; j++) {
        double t = exp(-2.0 * (double)j * (double)j * lambda * lambda);
        s += sign * t;
        sign = -sign;
        if (t < 1e-17 * s) break;
    }
    double q = 2.0 * s;
    return q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int check_sample(const double *x, size_t n, double rate, fw_error *err)
{
    if (!x || n == 0) return fw_error_set(err, FW_EINVAL, "samples", "no samples");
    if (!(rate > 0.0) || !isfinite(rate)) return fw_error_set(err, FW_EINVAL, "rate", "must be finite > 0, got %g", rate);
    for (size_t i = 0; i < n; i++)
        if (!(x[i] >= 0.0) || !isfinite(x[i]))
            return fw_error_set(err, FW_EINVAL, "samples", "sample %zu is negative or not finite (%g)", i, x[i]);
    return FW_OK;
}

int fw_gof_ks_exponential(const double *x, size_t n, double rate, fw_gof *out, fw_error *err)
{
    int rc = check_sample(x, n, rate, err);
    if (rc) return rc;
    if (!out) return fw_error_set(err, FW_EINVAL, NULL, "output is NULL");
    double *s = malloc(n * sizeof *s);
    if (!s) return fw_error_set(err, FW_ENOMEM, NULL, "cannot allocate %zu samples", n);
    memcpy(s, x, n * sizeof *s);
    qsort(s, n, sizeof *s, cmp_double);
    double d = 0.0;
    for (size_t i = 0; i < n; i++) {
        double f = -expm1(-rate * s[i]);
        double hi = (double)(i + 1) / (double)n - f, lo = f - (double)i / (double)n;
        if (hi > d) d = hi;
        if (lo > d) d = lo;
    }
    free(s);
    double sn = sqrt((double)n);
    memset(out, 0, sizeof *out);
    out->stat = d;
    out->n = n;
    out->p_value = fw_kolmogorov_sf((sn + 0.12 + 0.11 / sn) * d);
    return FW_OK;
}

int fw_gof_chisq_exponential(const double *x, size_t n, double rate, size_t bins, size_t n_fitted, fw_gof *out,
                             fw_error *err)
{
    int rc = check_sample(x, n, rate, err);
    if (rc) return rc;
    if (bins < 2) return fw_error_set(err, FW_EINVAL, "bins", "need at least 2 bins, got %zu", bins);
    double *cnt = calloc(bins, sizeof *cnt), *p = malloc(bins * sizeof *p);
    if (!cnt || !p) {
        free(cnt);
        free(p);
        return fw_error_set(err, FW_ENOMEM, NULL, "cannot allocate %zu bins", bins);
    }
    for (size_t j = 0; j < bins; j++) p[j] = 1.0 / (double)bins;
    for (size_t i = 0; i < n; i++) {
        double f = -expm1(-rate * x[i]); /* bin j holds F in [j/bins, (j+1)/bins) */
        size_t j = (size_t)(f * (double)bins);
        if (j >= bins) j = bins - 1;
        cnt[j] += 1.0;
    }
    rc = fw_gof_chisq(cnt, p, bins, n_fitted, 5.0, out, err);
    free(cnt);
    free(p);
    return rc;
}

int fw_climate_check(const fw_climate *c, fw_climate_check_kind kind, const fw_seastate *s, size_t n, fw_gof *out,
                     fw_error *err)
{
    if (!c || !s || !out) return fw_error_set(err, FW_EINVAL, NULL, "NULL climate, samples or output");
    size_t nh = fw_climate_n_hs(c), nt = fw_climate_n_tz(c), nd = fw_climate_n_dir(c), m;
    switch (kind) {
    case FW_CHECK_HS_TZ: m = nh * nt; break;
    case FW_CHECK_HS:
    case FW_CHECK_HS_GAMMA: m = nh; break;
    case FW_CHECK_TZ: m = nt; break;
    case FW_CHECK_DIR:
        if (nd == 0) return fw_error_set(err, FW_EINVAL, "kind", "the climate has no direction table");
        m = nd;
        break;
    default: return fw_error_set(err, FW_EINVAL, "kind", "unknown check %d", (int)kind);
    }
    double *cnt = calloc(m, sizeof *cnt), *p = malloc(m * sizeof *p);
    if (!cnt || !p) {
        free(cnt);
        free(p);
        return fw_error_set(err, FW_ENOMEM, NULL, "cannot allocate %zu cells", m);
    }
    int rc = FW_OK;
    for (size_t i = 0; i < n && rc == FW_OK; i++) {
        long k;
        switch (kind) {
        case FW_CHECK_HS_TZ: k = (long)s[i].hs_class * (long)nt + s[i].tz_class; break;
        case FW_CHECK_TZ: k = s[i].tz_class; break;
        case FW_CHECK_DIR: k = s[i].dir_class; break;
        default: k = s[i].hs_class; break;
        }
        if (k < 0 || (size_t)k >= m || s[i].hs_class < 0 || (size_t)s[i].hs_class >= nh || s[i].tz_class < 0 ||
            (size_t)s[i].tz_class >= nt)
            rc = fw_error_set(err, FW_EINVAL, "samples", "sea state %zu has a class outside the table", i);
        else
            cnt[k] += 1.0;
    }
    if (rc == FW_OK) {
        const double *src = NULL;
        switch (kind) {
        case FW_CHECK_HS_TZ: src = fw_climate_p_hs_tz(c); break;
        case FW_CHECK_HS: src = fw_climate_p_hs(c); break;
        case FW_CHECK_TZ: src = fw_climate_p_tz(c); break;
        case FW_CHECK_DIR: src = fw_climate_p_dir(c); break;
        default: rc = fw_climate_gamma_class_probs(c, p, err); break;
        }
        if (src) memcpy(p, src, m * sizeof *p);
        if (rc == FW_OK) rc = fw_gof_chisq(cnt, p, m, 0, 5.0, out, err);
    }
    free(cnt);
    free(p);
    return rc;
}
