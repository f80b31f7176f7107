/* Harmonic tide, meteorological residual, level statistics and the Cam Pha
 * K1-O1 calibration (thesis Ch. 6.3.1, Table 6.1). See fairway/tide.h and
 * docs/environment.md. */
#include "fairway/tide.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fairway/numeric.h"

#define DEG (FW_PI / 180.0)

static const struct {
    const char *name;
    double speed;
} standard_speeds[] = {
    {"M2", 28.9841042}, {"S2", 30.0000000}, {"N2", 28.4397295}, {"K2", 30.0821373},
    {"K1", 15.0410686}, {"O1", 13.9430356}, {"P1", 14.9589314}, {"Q1", 13.3986609},
    {"M4", 57.9682084}, {"MS4", 58.9841042},
};

double fw_tide_standard_speed(const char *name)
{
    if (!name) return NAN;
    for (size_t i = 0; i < sizeof standard_speeds / sizeof standard_speeds[0]; i++)
        if (strcmp(name, standard_speeds[i].name) == 0) return standard_speeds[i].speed;
    return NAN;
}

void fw_tide_init(fw_tide *t, double z0_m)
{
    if (!t) return;
    memset(t, 0, sizeof *t);
    t->z0_m = z0_m;
}

int fw_tide_add(fw_tide *t, const char *name, double amplitude_m, double phase_deg,
                double speed_deg_h, fw_error *err)
{
    if (!t) return fw_error_set(err, FW_EINVAL, "tide", "tide is NULL");
    if (t->n >= FW_TIDE_MAX_CONSTITUENTS)
        return fw_error_set(err, FW_EINVAL, "constituents", "at most %d constituents", FW_TIDE_MAX_CONSTITUENTS);
    const char *nm = name ? name : "";
    if (strlen(nm) >= FW_TIDE_NAME_MAX)
        return fw_error_set(err, FW_EINVAL, "name", "constituent name '%s' longer than %d characters", nm,
                            FW_TIDE_NAME_MAX - 1);
    if (isnan(speed_deg_h)) {
        speed_deg_h = fw_tide_standard_speed(nm);
        if (isnan(speed_deg_h))
            return fw_error_set(err, FW_EINVAL, "speed_deg_h",
                                "constituent '%s' has no standard speed: give speed_deg_h", nm);
    }
    if (!(amplitude_m >= 0.0) || !isfinite(amplitude_m))
        return fw_error_set(err, FW_EINVAL, "amplitude_m", "constituent '%s': amplitude must be finite >= 0, got %g", nm,
                            amplitude_m);
    if (!isfinite(phase_deg))
        return fw_error_set(err, FW_EINVAL, "phase_deg", "constituent '%s': phase must be finite", nm);
    if (!(speed_deg_h > 0.0) || !isfinite(speed_deg_h))
        return fw_error_set(err, FW_EINVAL, "speed_deg_h", "constituent '%s': speed must be finite > 0, got %g", nm,
                            speed_deg_h);
    fw_tide_constituent *c = &t->c[t->n++];
    memset(c, 0, sizeof *c);
    memcpy(c->name, nm, strlen(nm) + 1);
    c->amplitude_m = amplitude_m;
    c->phase_deg = phase_deg;
    c->speed_deg_h = speed_deg_h;
    return FW_OK;
}

int fw_tide_validate(const fw_tide *t, fw_error *err)
{
    if (!t) return fw_error_set(err, FW_EINVAL, "tide", "tide is NULL");
    if (!isfinite(t->z0_m)) return fw_error_set(err, FW_EINVAL, "z0_m", "mean level must be finite");
    if (t->n == 0) return fw_error_set(err, FW_EINVAL, "constituents", "empty tide: no constituents");
    if (t->n > FW_TIDE_MAX_CONSTITUENTS)
        return fw_error_set(err, FW_EINVAL, "constituents", "%zu constituents, at most %d", t->n,
                            FW_TIDE_MAX_CONSTITUENTS);
    for (size_t i = 0; i < t->n; i++) {
        const fw_tide_constituent *c = &t->c[i];
        if (!(c->amplitude_m >= 0.0) || !isfinite(c->amplitude_m))
            return fw_error_set(err, FW_EINVAL, "amplitude_m", "constituent %zu (%.7s): amplitude must be finite >= 0, got %g",
                                i, c->name, c->amplitude_m);
        if (!isfinite(c->phase_deg))
            return fw_error_set(err, FW_EINVAL, "phase_deg", "constituent %zu (%.7s): phase must be finite", i, c->name);
        if (!(c->speed_deg_h > 0.0) || !isfinite(c->speed_deg_h))
            return fw_error_set(err, FW_EINVAL, "speed_deg_h", "constituent %zu (%.7s): speed must be finite > 0, got %g",
                                i, c->name, c->speed_deg_h);
    }
    const fw_tide_residual *r = &t->residual;
    if (!isfinite(r->mean_m)) return fw_error_set(err, FW_EINVAL, "residual.mean_m", "must be finite");
    if (!(r->sd_m >= 0.0) || !isfinite(r->sd_m))
        return fw_error_set(err, FW_EINVAL, "residual.sd_m", "must be finite >= 0, got %g", r->sd_m);
    if (!(r->corr_time_h >= 0.0) || !isfinite(r->corr_time_h))
        return fw_error_set(err, FW_EINVAL, "residual.corr_time_h", "must be finite >= 0, got %g", r->corr_time_h);
    return FW_OK;
}

double fw_tide_astro(const fw_tide *t, double t_hours)
{
    if (!t || !isfinite(t_hours)) return NAN;
    double z = t->z0_m;
    for (size_t i = 0; i < t->n && i < FW_TIDE_MAX_CONSTITUENTS; i++) {
        const fw_tide_constituent *c = &t->c[i];
        /* reduce the phase in degrees first: keeps cos accurate for long times */
        double ph = fmod(c->speed_deg_h * t_hours - c->phase_deg, 360.0);
        z += c->amplitude_m * cos(ph * DEG);
    }
    return z;
}

int fw_tide_level(const fw_tide *t, double t_hours, double *level_m, fw_error *err)
{
    int rc = fw_tide_validate(t, err);
    if (rc) return rc;
    if (!level_m) return fw_error_set(err, FW_EINVAL, "level", "output is NULL");
    if (!isfinite(t_hours)) return fw_error_set(err, FW_EINVAL, "t_hours", "time must be finite");
    *level_m = fw_tide_astro(t, t_hours);
    return FW_OK;
}

void fw_tide_state_init(fw_tide_state *s)
{
    if (!s) return;
    s->started = 0;
    s->t_h = 0.0;
    s->r_m = 0.0;
}

/* Next residual at t (no validation). */
static double residual_next(const fw_tide_residual *r, fw_tide_state *s, fw_rng *rng, double t)
{
    double x;
    if (r->sd_m == 0.0) {
        x = r->mean_m;
    } else if (!s->started || r->corr_time_h == 0.0) {
        x = r->mean_m + r->sd_m * fw_rng_normal(rng);
    } else {
        double rho = exp(-(t - s->t_h) / r->corr_time_h);
        x = r->mean_m + rho * (s->r_m - r->mean_m) + r->sd_m * sqrt(1.0 - rho * rho) * fw_rng_normal(rng);
    }
    s->started = 1;
    s->t_h = t;
    s->r_m = x;
    return x;
}

int fw_tide_sample(const fw_tide *t, fw_tide_state *s, fw_rng *rng, double t_hours,
                   double *level_m, fw_error *err)
{
    int rc = fw_tide_validate(t, err);
    if (rc) return rc;
    if (!s || !rng || !level_m) return fw_error_set(err, FW_EINVAL, NULL, "NULL state, generator or output");
    if (!isfinite(t_hours)) return fw_error_set(err, FW_EINVAL, "t_hours", "time must be finite");
    if (s->started && t->residual.corr_time_h > 0.0 && t_hours < s->t_h)
        return fw_error_set(err, FW_EINVAL, "t_hours", "time %g h before the previous sample %g h", t_hours, s->t_h);
    *level_m = fw_tide_astro(t, t_hours) + residual_next(&t->residual, s, rng, t_hours);
    return FW_OK;
}

int fw_tide_series(const fw_tide *t, fw_rng *rng, double t0_h, double dt_h, size_t n,
                   double *z_m, fw_error *err)
{
    int rc = fw_tide_validate(t, err);
    if (rc) return rc;
    if (!rng || (!z_m && n > 0)) return fw_error_set(err, FW_EINVAL, NULL, "NULL generator or output");
    if (!isfinite(t0_h)) return fw_error_set(err, FW_EINVAL, "t0_h", "start time must be finite");
    if (!(dt_h > 0.0) || !isfinite(dt_h))
        return fw_error_set(err, FW_EINVAL, "dt_h", "time step must be finite > 0, got %g", dt_h);
    fw_tide_state s;
    fw_tide_state_init(&s);
    for (size_t i = 0; i < n; i++) {
        double ti = t0_h + (double)i * dt_h;
        z_m[i] = fw_tide_astro(t, ti) + residual_next(&t->residual, &s, rng, ti);
    }
    return FW_OK;
}

/* ---- long-run exceedance ---- */

#define EXC_NU 4000
#define EXC_NR 29
#define EXC_RSPAN 7.0

static double g_cos(double y, double a2)
{
    if (a2 == 0.0) return y < 0.0 ? 1.0 : (y == 0.0 ? 0.5 : 0.0);
    double c = y / a2;
    if (c <= -1.0) return 1.0;
    if (c >= 1.0) return 0.0;
    return acos(c) / FW_PI;
}

/* P(Z0 + A1 cos U + A2 cos V + R > z) for the (validated, n <= 2) tide. */
static double exc_prob(const fw_tide *t, double z)
{
    /* the larger amplitude goes into the closed-form G, the smaller is integrated */
    double a1 = t->c[0].amplitude_m, a2 = t->n > 1 ? t->c[1].amplitude_m : 0.0;
    if (a1 > a2) {
        double tmp = a1;
        a1 = a2;
        a2 = tmp;
    }
    double mu = t->residual.mean_m, sd = t->residual.sd_m;
    double rn[EXC_NR], wn[EXC_NR];
    int nr;
    if (sd > 0.0) {
        double h = 2.0 * EXC_RSPAN / (EXC_NR - 1), wsum = 0.0;
        for (int j = 0; j < EXC_NR; j++) {
            double x = -EXC_RSPAN + j * h;
            rn[j] = mu + sd * x;
            wn[j] = exp(-0.5 * x * x) * ((j == 0 || j == EXC_NR - 1) ? 0.5 : 1.0);
            wsum += wn[j];
        }
        for (int j = 0; j < EXC_NR; j++) wn[j] /= wsum;
        nr = EXC_NR;
    } else {
        rn[0] = mu;
        wn[0] = 1.0;
        nr = 1;
    }
    double s = 0.0;
    int nu = a1 > 0.0 ? EXC_NU : 1;
    for (int i = 0; i < nu; i++) {
        double u = FW_PI * (i + 0.5) / nu;
        double base = z - t->z0_m - a1 * cos(u);
        double si = 0.0;
        for (int j = 0; j < nr; j++) si += wn[j] * g_cos(base - rn[j], a2);
        s += si;
    }
    return s / nu;
}

static int exc_check(const fw_tide *t, fw_error *err)
{
    int rc = fw_tide_validate(t, err);
    if (rc) return rc;
    if (t->n > 2)
        return fw_error_set(err, FW_EINVAL, "constituents",
                            "long-run exceedance is implemented for at most 2 constituents, got %zu (use a generated record)",
                            t->n);
    return FW_OK;
}

int fw_tide_exceedance_prob(const fw_tide *t, double z_m, double *p, fw_error *err)
{
    int rc = exc_check(t, err);
    if (rc) return rc;
    if (!p) return fw_error_set(err, FW_EINVAL, "p", "output is NULL");
    if (isnan(z_m)) return fw_error_set(err, FW_EINVAL, "z_m", "level is NaN");
    *p = exc_prob(t, z_m);
    return FW_OK;
}

typedef struct {
    const fw_tide *t;
    double p;
} exc_ctx;

static double exc_f(double z, void *vctx)
{
    const exc_ctx *c = vctx;
    return exc_prob(c->t, z) - c->p;
}

int fw_tide_exceedance_level(const fw_tide *t, double p, double *z_m, fw_error *err)
{
    int rc = exc_check(t, err);
    if (rc) return rc;
    if (!z_m) return fw_error_set(err, FW_EINVAL, "z_m", "output is NULL");
    if (!(p > 0.0 && p < 1.0)) return fw_error_set(err, FW_EINVAL, "p", "probability must be in (0, 1), got %g", p);
    double span = t->c[0].amplitude_m + (t->n > 1 ? t->c[1].amplitude_m : 0.0);
    double mid = t->z0_m + t->residual.mean_m;
    double w = span + (EXC_RSPAN + 1.0) * t->residual.sd_m + 1e-3;
    exc_ctx c = {t, p};
    return fw_root_brent(exc_f, &c, mid - w, mid + w, 1e-7, 0.0, 200, z_m, err);
}

/* ---- statistics ---- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double quantile_sorted(const double *s, size_t n, double q)
{
    double h = (double)(n - 1) * q;
    size_t lo = (size_t)floor(h);
    if (lo >= n - 1) return s[n - 1];
    double f = h - (double)lo;
    return s[lo] + f * (s[lo + 1] - s[lo]);
}

static int sorted_copy(const double *z, size_t n, double **out, fw_error *err)
{
    if (!z) return fw_error_set(err, FW_EINVAL, "levels", "levels are NULL");
    if (n < 2) return fw_error_set(err, FW_EINVAL, "levels", "need at least 2 levels, got %zu", n);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(z[i])) return fw_error_set(err, FW_EINVAL, "levels", "level %zu is not finite", i);
    double *s = malloc(n * sizeof *s);
    if (!s) return fw_error_set(err, FW_ENOMEM, NULL, "cannot allocate %zu levels", n);
    memcpy(s, z, n * sizeof *s);
    qsort(s, n, sizeof *s, cmp_double);
    *out = s;
    return FW_OK;
}

int fw_level_exceedance(const double *z_m, size_t n, double p, double *level_m, fw_error *err)
{
    if (!(p >= 0.0 && p <= 1.0)) return fw_error_set(err, FW_EINVAL, "p", "probability must be in [0, 1], got %g", p);
    if (!level_m) return fw_error_set(err, FW_EINVAL, "level", "output is NULL");
    double *s = NULL;
    int rc = sorted_copy(z_m, n, &s, err);
    if (rc) return rc;
    *level_m = quantile_sorted(s, n, 1.0 - p);
    free(s);
    return FW_OK;
}

int fw_level_stats_compute(const double *z_m, size_t n, fw_level_stats *out, fw_error *err)
{
    if (!out) return fw_error_set(err, FW_EINVAL, "stats", "output is NULL");
    double *s = NULL;
    int rc = sorted_copy(z_m, n, &s, err);
    if (rc) return rc;
    double sum = 0.0;
    for (size_t i = 0; i < n; i++) sum += s[i];
    double mean = sum / (double)n, ss = 0.0;
    for (size_t i = 0; i < n; i++) ss += (s[i] - mean) * (s[i] - mean);
    out->n = n;
    out->mean_m = mean;
    out->sd_m = sqrt(ss / (double)(n - 1));
    out->min_m = s[0];
    out->max_m = s[n - 1];
    out->p1_m = quantile_sorted(s, n, 0.99);
    out->p99_m = quantile_sorted(s, n, 0.01);
    free(s);
    return FW_OK;
}

/* ---- calibration ---- */

static int targets_check(const fw_tide_targets *g, fw_error *err)
{
    if (!g) return fw_error_set(err, FW_EINVAL, "targets", "targets are NULL");
    if (!isfinite(g->mean_m) || !isfinite(g->p1_m) || !isfinite(g->p99_m))
        return fw_error_set(err, FW_EINVAL, "targets", "target levels must be finite");
    if (!(g->p1_m > g->p99_m))
        return fw_error_set(err, FW_EINVAL, "targets", "P1%% (%g m) must be above P99%% (%g m)", g->p1_m, g->p99_m);
    return FW_OK;
}

typedef struct {
    fw_tide *t;
    double ratio, zc;
} cal_ctx;

static double cal_f(double a, void *vctx)
{
    cal_ctx *c = vctx;
    c->t->c[0].amplitude_m = a;
    c->t->c[1].amplitude_m = c->ratio * a;
    return exc_prob(c->t, c->zc) - 0.01;
}

int fw_tide_calibrate_k1o1(const fw_tide_targets *target, double ratio_o1_k1,
                           const fw_tide_residual *residual, fw_tide *out,
                           fw_tide_calib_info *info, fw_error *err)
{
    int rc = targets_check(target, err);
    if (rc) return rc;
    if (!out) return fw_error_set(err, FW_EINVAL, "tide", "output is NULL");
    if (!(ratio_o1_k1 >= 0.0) || !isfinite(ratio_o1_k1))
        return fw_error_set(err, FW_EINVAL, "ratio_o1_k1", "amplitude ratio must be finite >= 0, got %g", ratio_o1_k1);
    fw_tide t;
    fw_tide_init(&t, 0.0);
    if (residual) t.residual = *residual;
    t.z0_m = target->mean_m - t.residual.mean_m;
    if ((rc = fw_tide_add(&t, "K1", 1.0, 0.0, NAN, err))) return rc;
    if ((rc = fw_tide_add(&t, "O1", ratio_o1_k1, 0.0, NAN, err))) return rc;
    if ((rc = fw_tide_validate(&t, err))) return rc;
    double h = 0.5 * (target->p1_m - target->p99_m);
    cal_ctx c = {&t, ratio_o1_k1, target->mean_m + h};
    double lo = 1e-9 * h, hi = 100.0 * h, a = 0.0;
    if (cal_f(lo, &c) >= 0.0)
        return fw_error_set(err, FW_ENOROOT, "residual.sd_m",
                            "the residual alone exceeds mean + %g m more than 1%% of the time", h);
    fw_root_info ri;
    rc = fw_root_brent_ex(cal_f, &c, lo, hi, 1e-7, 0.0, 200, &a, &ri, err);
    if (rc) return rc;
    t.c[0].amplitude_m = a;
    t.c[1].amplitude_m = ratio_o1_k1 * a;
    if (info) {
        info->iterations = ri.iterations;
        info->mean_m = t.z0_m + t.residual.mean_m;
        if ((rc = fw_tide_exceedance_level(&t, 0.01, &info->p1_m, err))) return rc;
        if ((rc = fw_tide_exceedance_level(&t, 0.99, &info->p99_m, err))) return rc;
    }
    *out = t;
    return FW_OK;
}

int fw_tide_check_stats(const fw_level_stats *gen, const fw_tide_targets *target, double tol_m,
                        fw_tide_check *out, fw_error *err)
{
    int rc = targets_check(target, err);
    if (rc) return rc;
    if (!gen || !out) return fw_error_set(err, FW_EINVAL, NULL, "NULL statistics or output");
    if (!(tol_m >= 0.0)) return fw_error_set(err, FW_EINVAL, "tol_m", "tolerance must be >= 0, got %g", tol_m);
    out->d_mean_m = gen->mean_m - target->mean_m;
    out->d_p1_m = gen->p1_m - target->p1_m;
    out->d_p99_m = gen->p99_m - target->p99_m;
    double m = fabs(out->d_mean_m);
    if (fabs(out->d_p1_m) > m) m = fabs(out->d_p1_m);
    if (fabs(out->d_p99_m) > m) m = fabs(out->d_p99_m);
    out->max_abs_m = m;
    out->pass = m <= tol_m;
    return FW_OK;
}

/* ---- time-series source ---- */

static double series_t(const fw_level_series *s, size_t i)
{
    return s->t_h ? s->t_h[i] : s->t0_h + (double)i * s->dt_h;
}

int fw_level_series_validate(const fw_level_series *s, fw_error *err)
{
    if (!s || !s->z_m) return fw_error_set(err, FW_EINVAL, "levels", "level series is NULL");
    if (s->n < 2) return fw_error_set(err, FW_EINVAL, "levels", "a level series needs at least 2 samples, got %zu", s->n);
    if (!s->t_h) {
        if (!isfinite(s->t0_h)) return fw_error_set(err, FW_EINVAL, "t0_h", "start time must be finite");
        if (!(s->dt_h > 0.0) || !isfinite(s->dt_h))
            return fw_error_set(err, FW_EINVAL, "dt_h", "time step must be finite > 0, got %g", s->dt_h);
    }
    for (size_t i = 0; i < s->n; i++) {
        if (!isfinite(s->z_m[i])) return fw_error_set(err, FW_EINVAL, "levels", "level %zu is not finite", i);
        if (s->t_h) {
            if (!isfinite(s->t_h[i])) return fw_error_set(err, FW_EINVAL, "times", "time %zu is not finite", i);
            if (i > 0 && !(s->t_h[i] > s->t_h[i - 1]))
                return fw_error_set(err, FW_EINVAL, "times", "times must increase: sample %zu (%g h) after %g h", i,
                                    s->t_h[i], s->t_h[i - 1]);
        }
    }
    return FW_OK;
}

int fw_level_series_at(const fw_level_series *s, double t_hours, double *level_m, fw_error *err)
{
    if (!s || !s->z_m || s->n < 2 || !level_m)
        return fw_error_set(err, FW_EINVAL, "levels", "invalid level series or NULL output");
    double ta = series_t(s, 0), tb = series_t(s, s->n - 1);
    if (!(t_hours >= ta && t_hours <= tb))
        return fw_error_set(err, FW_EDOMAIN, "t_hours", "time %g h outside the level series [%g, %g] h", t_hours, ta, tb);
    size_t i;
    if (!s->t_h) {
        double x = (t_hours - s->t0_h) / s->dt_h;
        i = (size_t)floor(x);
        if (i >= s->n - 1) i = s->n - 2;
    } else {
        size_t lo = 0, hi = s->n - 1; /* t[lo] <= t < t[hi] invariant (or t == t[hi]) */
        while (hi - lo > 1) {
            size_t m = lo + (hi - lo) / 2;
            if (s->t_h[m] <= t_hours) lo = m;
            else hi = m;
        }
        i = lo;
    }
    double t0 = series_t(s, i), t1 = series_t(s, i + 1);
    double f = (t_hours - t0) / (t1 - t0);
    if (f < 0.0) f = 0.0;
    if (f > 1.0) f = 1.0;
    *level_m = s->z_m[i] + f * (s->z_m[i + 1] - s->z_m[i]);
    return FW_OK;
}
