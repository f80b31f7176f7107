/* Sea-state sampling from scatter tables, Gamma alternative, persistence
 * (thesis Ch. 6.3.1, Tables 6.2-6.3). See fairway/climate.h and
 * docs/environment.md. */
#include "fairway/climate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/stats.h"

struct fw_climate {
    size_t n_hs, n_tz, n_dir;
    double *hs_edges, *tz_edges, *angle;
    double *p_hs_tz;  /* normalised joint */
    double *cdf_cell; /* cumulative over the joint cells */
    double *p_hs, *p_tz, *cdf_tz;
    double *p_dir, *cdf_dir;      /* direction marginal */
    double *cdf_dir_given_hs;     /* n_hs rows of n_dir cumulative */
    double gamma_shape, gamma_scale;
};

void fw_climate_free(fw_climate *c)
{
    if (!c) return;
    free(c->hs_edges);
    free(c->tz_edges);
    free(c->angle);
    free(c->p_hs_tz);
    free(c->cdf_cell);
    free(c->p_hs);
    free(c->p_tz);
    free(c->cdf_tz);
    free(c->p_dir);
    free(c->cdf_dir);
    free(c->cdf_dir_given_hs);
    free(c);
}

static int check_edges(const double *e, size_t n, const char *field, fw_error *err)
{
    if (!e) return fw_error_set(err, FW_EINVAL, field, "class edges are NULL");
    for (size_t i = 0; i <= n; i++) {
        if (!isfinite(e[i])) return fw_error_set(err, FW_EINVAL, field, "edge %zu is not finite", i);
        if (i == 0 && e[0] < 0.0) return fw_error_set(err, FW_EINVAL, field, "first edge is negative (%g)", e[0]);
        if (i > 0 && !(e[i] > e[i - 1]))
            return fw_error_set(err, FW_EINVAL, field, "edges must increase: edge %zu (%g) after %g", i, e[i], e[i - 1]);
    }
    return FW_OK;
}

/* Cells finite, >= 0, not all zero; sum within tol of total. */
static int check_table(const double *p, size_t nr, size_t nc, const char *field, double total, double tol,
                       double *sum_out, fw_error *err)
{
    if (!p || nr == 0 || nc == 0) return fw_error_set(err, FW_EINVAL, field, "empty table (no cells)");
    double s = 0.0;
    for (size_t i = 0; i < nr; i++)
        for (size_t j = 0; j < nc; j++) {
            double v = p[i * nc + j];
            if (!isfinite(v)) return fw_error_set(err, FW_EINVAL, field, "%s[%zu][%zu] is not finite", field, i, j);
            if (v < 0.0) return fw_error_set(err, FW_EINVAL, field, "%s[%zu][%zu] is negative (%g)", field, i, j, v);
            s += v;
        }
    *sum_out = s;
    if (s == 0.0) return fw_error_set(err, FW_EINVAL, field, "empty table: all %zu cells are zero", nr * nc);
    if (fabs(s - total) > tol * total)
        return fw_error_set(err, FW_EINVAL, field, "%s sums to %.6g, expected %g within %.3g%%", field, s, total,
                            100.0 * tol);
    return FW_OK;
}

static void cumulate(const double *p, size_t n, double *cdf)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++) s += p[i];
    double c = 0.0;
    for (size_t i = 0; i < n; i++) {
        c += p[i];
        cdf[i] = c / s;
    }
    /* the last nonzero entry and all after it are exactly 1 */
    for (size_t i = n; i-- > 0;) {
        cdf[i] = 1.0;
        if (p[i] > 0.0) break;
    }
}

/* First index with cdf[k] > u (u in (0, 1)). */
static size_t pick(const double *cdf, size_t n, double u)
{
    size_t lo = 0, hi = n - 1;
    while (lo < hi) {
        size_t m = lo + (hi - lo) / 2;
        if (cdf[m] > u) hi = m;
        else lo = m + 1;
    }
    return lo;
}

static double *dup(const double *src, size_t n)
{
    double *d = malloc((n ? n : 1) * sizeof *d);
    if (d && src) memcpy(d, src, n * sizeof *d);
    return d;
}

/* ---- Gamma fit of the Hs marginal ---- */

/* Class probabilities of Gamma(k, theta): bottom class takes everything
 * below its upper edge, top class the whole upper tail. */
static void gamma_probs(const double *e, size_t n, double k, double th, double *out)
{
    double prev = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (i == n - 1) {
            out[i] = fw_gamma_sf(e[i], k, th);
        } else {
            double c = fw_gamma_cdf(e[i + 1], k, th);
            out[i] = c - prev;
            prev = c;
        }
    }
}

static int fit_moments(const double *e, const double *p, size_t n, double *k, double *th, fw_error *err)
{
    double m1 = 0.0, m2 = 0.0, shep = 0.0;
    for (size_t i = 0; i < n; i++) {
        double mid = 0.5 * (e[i] + e[i + 1]), w = e[i + 1] - e[i];
        m1 += p[i] * mid;
        m2 += p[i] * mid * mid;
        shep += p[i] * w * w / 12.0;
    }
    double var = m2 - m1 * m1 - shep;
    if (!(m1 > 0.0) || !(var > 0.0))
        return fw_error_set(err, FW_EDOMAIN, "gamma_fit",
                            "method of moments: mean %g, corrected variance %g: no Gamma fit", m1, var);
    *k = m1 * m1 / var;
    *th = var / m1;
    return FW_OK;
}

typedef struct {
    const double *e, *p;
    size_t n;
    double *work;
} ml_ctx;

/* negative grouped log-likelihood at shape k, mean mu */
static double ml_nll(const ml_ctx *c, double k, double mu)
{
    gamma_probs(c->e, c->n, k, mu / k, c->work);
    double s = 0.0;
    for (size_t i = 0; i < c->n; i++) {
        if (c->p[i] == 0.0) continue;
        double q = c->work[i];
        if (!(q > 0.0)) return HUGE_VAL;
        s -= c->p[i] * log(q);
    }
    return s;
}

#define GOLD 0.38196601125010515

/* golden-section minimum of the profile over log mu for fixed k */
static double ml_profile(const ml_ctx *c, double k, double lmu0, double *best_mu)
{
    double a = lmu0 - 2.0, b = lmu0 + 2.0;
    double x1 = a + GOLD * (b - a), x2 = b - GOLD * (b - a);
    double f1 = ml_nll(c, k, exp(x1)), f2 = ml_nll(c, k, exp(x2));
    for (int it = 0; it < 80 && b - a > 1e-10; it++) {
        if (f1 < f2) {
            b = x2; x2 = x1; f2 = f1;
            x1 = a + GOLD * (b - a);
            f1 = ml_nll(c, k, exp(x1));
        } else {
            a = x1; x1 = x2; f1 = f2;
            x2 = b - GOLD * (b - a);
            f2 = ml_nll(c, k, exp(x2));
        }
    }
    double x = f1 < f2 ? x1 : x2;
    *best_mu = exp(x);
    return f1 < f2 ? f1 : f2;
}

static int fit_grouped_ml(const double *e, const double *p, size_t n, double *k, double *th, fw_error *err)
{
    double k0, th0;
    int rc = fit_moments(e, p, n, &k0, &th0, err);
    if (rc) return rc;
    double *work = malloc(n * sizeof *work);
    if (!work) return fw_error_set(err, FW_ENOMEM, NULL, "cannot allocate the Gamma fit");
    ml_ctx c = {e, p, n, work};
    double lmu0 = log(k0 * th0), mu;
    double a = log(k0) - 3.0, b = log(k0) + 3.0;
    double x1 = a + GOLD * (b - a), x2 = b - GOLD * (b - a);
    double f1 = ml_profile(&c, exp(x1), lmu0, &mu), f2 = ml_profile(&c, exp(x2), lmu0, &mu);
    for (int it = 0; it < 80 && b - a > 1e-9; it++) {
        if (f1 < f2) {
            b = x2; x2 = x1; f2 = f1;
            x1 = a + GOLD * (b - a);
            f1 = ml_profile(&c, exp(x1), lmu0, &mu);
        } else {
            a = x1; x1 = x2; f1 = f2;
            x2 = b - GOLD * (b - a);
            f2 = ml_profile(&c, exp(x2), lmu0, &mu);
        }
    }
    double kk = exp(f1 < f2 ? x1 : x2);
    double fbest = ml_profile(&c, kk, lmu0, &mu);
    free(work);
    if (!isfinite(fbest)) return fw_error_set(err, FW_ENOCONV, "gamma_fit", "grouped maximum likelihood failed");
    *k = kk;
    *th = mu / kk;
    return FW_OK;
}

/* fw_climate_new with a status: *out is the climate, NULL on failure. */
static int climate_make(const fw_climate_spec *spec, fw_climate **out, fw_climate_info *info, fw_error *err)
{
    if (!out) return fw_error_set(err, FW_EINVAL, "climate", "output is NULL");
    *out = NULL;
    if (!spec) return fw_error_set(err, FW_EINVAL, "climate", "spec is NULL");
    const fw_climate_spec *s = spec;
    double total = s->total == 0.0 ? 100.0 : s->total, tol = s->tol == 0.0 ? 0.005 : s->tol;
    if (!(total > 0.0) || !isfinite(total)) return fw_error_set(err, FW_EINVAL, "total", "must be finite > 0, got %g", total);
    if (!(tol > 0.0 && tol < 1.0)) return fw_error_set(err, FW_EINVAL, "tol", "must be in (0, 1), got %g", tol);
    if (s->n_hs == 0 || s->n_tz == 0)
        return fw_error_set(err, FW_EINVAL, "p_hs_tz", "empty table: %zu Hs classes x %zu Tz classes", s->n_hs, s->n_tz);
    int rc;
    if ((rc = check_edges(s->hs_edges_m, s->n_hs, "hs_edges_m", err))) return rc;
    if ((rc = check_edges(s->tz_edges_s, s->n_tz, "tz_edges_s", err))) return rc;
    double sum_tz = 0.0, sum_dir = 0.0;
    if ((rc = check_table(s->p_hs_tz, s->n_hs, s->n_tz, "p_hs_tz", total, tol, &sum_tz, err))) return rc;
    double mismatch = 0.0;
    if (s->n_dir > 0) {
        if (!s->dir_angle_deg) return fw_error_set(err, FW_EINVAL, "dir_angle_deg", "direction angles are NULL");
        for (size_t k = 0; k < s->n_dir; k++)
            if (isinf(s->dir_angle_deg[k]))
                return fw_error_set(err, FW_EINVAL, "dir_angle_deg", "angle %zu is infinite", k);
        if ((rc = check_table(s->p_hs_dir, s->n_hs, s->n_dir, "p_hs_dir", total, tol, &sum_dir, err))) return rc;
        for (size_t i = 0; i < s->n_hs; i++) {
            double a = 0.0, b = 0.0;
            for (size_t j = 0; j < s->n_tz; j++) a += s->p_hs_tz[i * s->n_tz + j];
            for (size_t k = 0; k < s->n_dir; k++) b += s->p_hs_dir[i * s->n_dir + k];
            if (fabs(a - b) > mismatch) mismatch = fabs(a - b);
            if (fabs(a - b) > tol * total || (a > 0.0 && b == 0.0))
                return fw_error_set(err, FW_EINVAL, "p_hs_dir",
                                    "p_hs_dir row %zu sums to %.6g but p_hs_tz row %zu to %.6g (the Hs marginals must agree)",
                                    i, b, i, a);
        }
    } else if (s->p_hs_dir) {
        return fw_error_set(err, FW_EINVAL, "p_hs_dir", "a direction table needs n_dir > 0");
    }
    if ((s->gamma_shape != 0.0 || s->gamma_scale != 0.0) &&
        !(s->gamma_shape > 0.0 && s->gamma_scale > 0.0 && isfinite(s->gamma_shape) && isfinite(s->gamma_scale)))
        return fw_error_set(err, FW_EINVAL, "gamma_shape", "given Gamma parameters must both be finite > 0 (%g, %g)",
                            s->gamma_shape, s->gamma_scale);
    if (s->gamma_fit != FW_GAMMA_FIT_MOMENTS && s->gamma_fit != FW_GAMMA_FIT_GROUPED_ML)
        return fw_error_set(err, FW_EINVAL, "gamma_fit", "unknown Gamma fit method %d", (int)s->gamma_fit);

    fw_climate *c = calloc(1, sizeof *c);
    if (!c) return fw_error_set(err, FW_ENOMEM, NULL, "cannot allocate the climate");
    size_t nh = s->n_hs, nt = s->n_tz, nd = s->n_dir;
    c->n_hs = nh;
    c->n_tz = nt;
    c->n_dir = nd;
    c->hs_edges = dup(s->hs_edges_m, nh + 1);
    c->tz_edges = dup(s->tz_edges_s, nt + 1);
    c->p_hs_tz = dup(NULL, nh * nt);
    c->cdf_cell = dup(NULL, nh * nt);
    c->p_hs = dup(NULL, nh);
    c->p_tz = dup(NULL, nt);
    c->cdf_tz = dup(NULL, nt);
    int ok = c->hs_edges && c->tz_edges && c->p_hs_tz && c->cdf_cell && c->p_hs && c->p_tz && c->cdf_tz;
    if (ok && nd > 0) {
        c->angle = dup(s->dir_angle_deg, nd);
        c->p_dir = dup(NULL, nd);
        c->cdf_dir = dup(NULL, nd);
        c->cdf_dir_given_hs = dup(NULL, nh * nd);
        ok = c->angle && c->p_dir && c->cdf_dir && c->cdf_dir_given_hs;
    }
    if (!ok) {
        fw_climate_free(c);
        return fw_error_set(err, FW_ENOMEM, NULL, "cannot allocate the climate");
    }
    for (size_t i = 0; i < nh * nt; i++) c->p_hs_tz[i] = s->p_hs_tz[i] / sum_tz;
    cumulate(c->p_hs_tz, nh * nt, c->cdf_cell);
    for (size_t i = 0; i < nh; i++) {
        double a = 0.0;
        for (size_t j = 0; j < nt; j++) a += c->p_hs_tz[i * nt + j];
        c->p_hs[i] = a;
    }
    for (size_t j = 0; j < nt; j++) {
        double a = 0.0;
        for (size_t i = 0; i < nh; i++) a += c->p_hs_tz[i * nt + j];
        c->p_tz[j] = a;
    }
    cumulate(c->p_tz, nt, c->cdf_tz);
    if (nd > 0) {
        for (size_t k = 0; k < nd; k++) {
            double a = 0.0;
            for (size_t i = 0; i < nh; i++) a += s->p_hs_dir[i * nd + k];
            c->p_dir[k] = a / sum_dir;
        }
        cumulate(c->p_dir, nd, c->cdf_dir);
        for (size_t i = 0; i < nh; i++) {
            double b = 0.0;
            for (size_t k = 0; k < nd; k++) b += s->p_hs_dir[i * nd + k];
            if (b > 0.0) cumulate(s->p_hs_dir + i * nd, nd, c->cdf_dir_given_hs + i * nd);
            else cumulate(c->p_dir, nd, c->cdf_dir_given_hs + i * nd); /* class never drawn */
        }
    }
    if (s->gamma_shape > 0.0) {
        c->gamma_shape = s->gamma_shape;
        c->gamma_scale = s->gamma_scale;
    } else {
        rc = s->gamma_fit == FW_GAMMA_FIT_GROUPED_ML
                 ? fit_grouped_ml(c->hs_edges, c->p_hs, nh, &c->gamma_shape, &c->gamma_scale, err)
                 : fit_moments(c->hs_edges, c->p_hs, nh, &c->gamma_shape, &c->gamma_scale, err);
        if (rc) {
            fw_climate_free(c);
            return rc;
        }
    }
    if (info) {
        info->sum_hs_tz = sum_tz;
        info->sum_hs_dir = sum_dir;
        info->normalised = sum_tz != total || (nd > 0 && sum_dir != total);
        info->max_row_mismatch = mismatch;
        info->gamma_shape = c->gamma_shape;
        info->gamma_scale = c->gamma_scale;
    }
    *out = c;
    return FW_OK;
}

fw_climate *fw_climate_new(const fw_climate_spec *spec, fw_climate_info *info, fw_error *err)
{
    fw_climate *c = NULL;
    int rc = climate_make(spec, &c, info, err);
    if (rc != FW_OK) {
        if (err) err->code = rc;
        return NULL;
    }
    return c;
}

size_t fw_climate_n_hs(const fw_climate *c) { return c ? c->n_hs : 0; }
size_t fw_climate_n_tz(const fw_climate *c) { return c ? c->n_tz : 0; }
size_t fw_climate_n_dir(const fw_climate *c) { return c ? c->n_dir : 0; }
const double *fw_climate_p_hs_tz(const fw_climate *c) { return c ? c->p_hs_tz : NULL; }
const double *fw_climate_p_hs(const fw_climate *c) { return c ? c->p_hs : NULL; }
const double *fw_climate_p_tz(const fw_climate *c) { return c ? c->p_tz : NULL; }
const double *fw_climate_p_dir(const fw_climate *c) { return c ? c->p_dir : NULL; }

int fw_climate_gamma_class_probs(const fw_climate *c, double *out, fw_error *err)
{
    if (!c || !out) return fw_error_set(err, FW_EINVAL, NULL, "NULL climate or output");
    gamma_probs(c->hs_edges, c->n_hs, c->gamma_shape, c->gamma_scale, out);
    return FW_OK;
}

static double within(fw_rng *rng, const double *e, size_t i)
{
    return fw_rng_uniform_range(rng, e[i], e[i + 1]);
}

static int class_of(const double *e, size_t n, double x)
{
    size_t i = 0;
    while (i + 1 < n && x >= e[i + 1]) i++;
    return (int)i;
}

int fw_climate_sample(const fw_climate *c, fw_climate_mode mode, fw_rng *rng, fw_seastate *out, fw_error *err)
{
    if (!c || !rng || !out) return fw_error_set(err, FW_EINVAL, NULL, "NULL climate, generator or output");
    size_t ih, it;
    if (mode == FW_CLIMATE_TABLE) {
        size_t cell = pick(c->cdf_cell, c->n_hs * c->n_tz, fw_rng_uniform(rng));
        ih = cell / c->n_tz;
        it = cell % c->n_tz;
        out->hs_m = within(rng, c->hs_edges, ih);
        out->tz_s = within(rng, c->tz_edges, it);
    } else if (mode == FW_CLIMATE_GAMMA) {
        out->hs_m = fw_rng_gamma(rng, c->gamma_shape, c->gamma_scale);
        ih = (size_t)class_of(c->hs_edges, c->n_hs, out->hs_m);
        it = pick(c->cdf_tz, c->n_tz, fw_rng_uniform(rng));
        out->tz_s = within(rng, c->tz_edges, it);
    } else {
        return fw_error_set(err, FW_EINVAL, "mode", "unknown climate mode %d", (int)mode);
    }
    out->hs_class = (int)ih;
    out->tz_class = (int)it;
    if (c->n_dir > 0) {
        const double *cdf = mode == FW_CLIMATE_TABLE ? c->cdf_dir_given_hs + ih * c->n_dir : c->cdf_dir;
        size_t k = pick(cdf, c->n_dir, fw_rng_uniform(rng));
        out->dir_class = (int)k;
        out->angle_deg = c->angle[k];
    } else {
        out->dir_class = -1;
        out->angle_deg = NAN;
    }
    return FW_OK;
}

int fw_climate_persist(const fw_climate *c, fw_climate_mode mode, double tau_h, double dt_h, fw_rng *rng,
                       fw_seastate *state, int *changed, fw_error *err)
{
    if (!c || !rng || !state) return fw_error_set(err, FW_EINVAL, NULL, "NULL climate, generator or state");
    if (!(tau_h >= 0.0)) return fw_error_set(err, FW_EINVAL, "tau_h", "mean duration must be >= 0, got %g", tau_h);
    if (!(dt_h >= 0.0) || !isfinite(dt_h))
        return fw_error_set(err, FW_EINVAL, "dt_h", "time step must be finite >= 0, got %g", dt_h);
    double q = tau_h == 0.0 ? (dt_h == 0.0 ? 1.0 : 0.0) : exp(-dt_h / tau_h);
    int redraw = !(fw_rng_uniform(rng) < q);
    if (redraw) {
        int rc = fw_climate_sample(c, mode, rng, state, err);
        if (rc) return rc;
    }
    if (changed) *changed = redraw;
    return FW_OK;
}

int fw_climate_series(const fw_climate *c, fw_climate_mode mode, double tau_h, double dt_h, fw_rng *rng,
                      size_t n, fw_seastate *out, fw_error *err)
{
    if (n == 0) return FW_OK;
    if (!out) return fw_error_set(err, FW_EINVAL, NULL, "output is NULL");
    int rc = fw_climate_sample(c, mode, rng, &out[0], err);
    for (size_t i = 1; i < n && rc == FW_OK; i++) {
        out[i] = out[i - 1];
        rc = fw_climate_persist(c, mode, tau_h, dt_h, rng, &out[i], NULL, err);
    }
    return rc;
}
