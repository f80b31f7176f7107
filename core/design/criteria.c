/* Poisson safety criteria (thesis Eq. 2.6, Table 2.7). See fairway/criteria.h. */
#include "fairway/criteria.h"

#include <float.h>
#include <math.h>

/* log k! by summation (k <= FW_CRIT_MAX_EVENTS: at most 1000 logs). */
static double log_factorial(unsigned k)
{
    double s = 0.0;
    for (unsigned i = 2; i <= k; i++) s += log((double)i);
    return s;
}

static int bad_lambda(double lambda)
{
    return !(lambda >= 0.0) || !isfinite(lambda);
}

double fw_poisson_pmf(double lambda, unsigned k)
{
    if (bad_lambda(lambda) || k > FW_CRIT_MAX_EVENTS) return NAN;
    if (lambda == 0.0) return k == 0 ? 1.0 : 0.0;
    return exp(-lambda + (double)k * log(lambda) - log_factorial(k));
}

double fw_poisson_tail(double lambda, unsigned k)
{
    if (bad_lambda(lambda) || k > FW_CRIT_MAX_EVENTS) return NAN;
    if (k == 0) return 1.0;
    if (lambda == 0.0) return 0.0;
    if (k == 1) return -expm1(-lambda);
    if (lambda < (double)k) {
        /* upper sum: terms fall off geometrically (ratio lambda/j < 1) */
        double term = fw_poisson_pmf(lambda, k), sum = 0.0;
        for (unsigned j = k + 1; term > 0.0; j++) {
            sum += term;
            if (term < sum * 1e-17 || j > k + 200000u) break;
            term *= lambda / (double)j;
        }
        return sum;
    }
    /* lambda >= k: P(X <= k-1) is at most ~0.6, so 1 - it loses nothing */
    double low = 0.0, lf = 0.0, ll = log(lambda);
    for (unsigned j = 0; j < k; j++) {
        if (j > 1) lf += log((double)j);
        low += exp(-lambda + (double)j * ll - lf);
    }
    return 1.0 - low;
}

/* f(lambda) - p for the mode; increasing in lambda on the search interval. */
static double crit_f(double lambda, unsigned k, fw_crit_mode mode, double p)
{
    return (mode == FW_CRIT_EXACTLY ? fw_poisson_pmf(lambda, k) : fw_poisson_tail(lambda, k)) - p;
}

int fw_poisson_intensity(double p, unsigned k, fw_crit_mode mode, double *lambda, fw_error *err)
{
    if (!(p > 0.0 && p < 1.0))
        return fw_error_set(err, FW_EINVAL, "probability", "must be in (0, 1), got %g", p);
    if (k < 1 || k > FW_CRIT_MAX_EVENTS)
        return fw_error_set(err, FW_EINVAL, "events", "must be a whole number in 1..%d, got %u", FW_CRIT_MAX_EVENTS, k);
    if (mode != FW_CRIT_AT_LEAST && mode != FW_CRIT_EXACTLY)
        return fw_error_set(err, FW_EINVAL, NULL, "invalid criterion mode %d", (int)mode);
    if (mode == FW_CRIT_AT_LEAST && k == 1) {
        *lambda = -log1p(-p);
        return FW_OK;
    }
    double lo, hi;
    if (mode == FW_CRIT_EXACTLY) {
        /* P(X = k) rises on (0, k] to its maximum at lambda = k */
        hi = (double)k;
        double pmax = fw_poisson_pmf(hi, k);
        if (p > pmax)
            return fw_error_set(err, FW_EDOMAIN, "probability",
                                "%g is above the largest possible P(exactly %u) = %.6g (at intensity %u)", p, k, pmax, k);
    } else {
        hi = (double)k;
        while (crit_f(hi, k, mode, p) < 0.0) {
            hi *= 2.0;
            if (hi > 1e7) return fw_error_set(err, FW_ENOROOT, "probability", "no intensity found for %g", p);
        }
    }
    /* a positive lower end, then bisection on log(lambda) */
    lo = hi;
    while (crit_f(lo, k, mode, p) > 0.0) {
        hi = lo;
        lo *= 0.5;
        if (lo < 1e-300) return fw_error_set(err, FW_ERANGE, "probability", "the intensity for %g underflows", p);
    }
    for (int it = 0; it < 200 && hi - lo > 2.0 * DBL_EPSILON * hi; it++) {
        double mid = sqrt(lo * hi);
        if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
        if (!(mid > lo && mid < hi)) break;
        if (crit_f(mid, k, mode, p) < 0.0) lo = mid;
        else hi = mid;
    }
    double flo = crit_f(lo, k, mode, p), fhi = crit_f(hi, k, mode, p);
    *lambda = (fabs(flo) < fabs(fhi)) ? lo : hi;
    return FW_OK;
}

static int check_common(unsigned k, fw_crit_mode mode, double years, double n, fw_error *err)
{
    if (k < 1 || k > FW_CRIT_MAX_EVENTS)
        return fw_error_set(err, FW_EINVAL, "events", "must be a whole number in 1..%d, got %u", FW_CRIT_MAX_EVENTS, k);
    if (mode != FW_CRIT_AT_LEAST && mode != FW_CRIT_EXACTLY)
        return fw_error_set(err, FW_EINVAL, NULL, "invalid criterion mode %d", (int)mode);
    if (!(years > 0.0) || !isfinite(years))
        return fw_error_set(err, FW_EINVAL, "years", "must be a positive number of years, got %g", years);
    if (!(n > 0.0) || !isfinite(n))
        return fw_error_set(err, FW_EINVAL, "transits_per_year", "must be a positive number, got %g", n);
    return FW_OK;
}

static void fill(fw_criterion *c, unsigned k, fw_crit_mode mode, double years, double n, double p, double lambda)
{
    c->mode = mode;
    c->events = k;
    c->years = years;
    c->transits_per_year = n;
    c->probability = p;
    c->intensity = lambda;
    c->annual_rate = lambda / years;
    c->per_transit = lambda / (years * n);
    c->return_period_years = years / lambda;
    c->transits_between_events = years * n / lambda;
}

int fw_criterion_from_probability(double p, unsigned k, fw_crit_mode mode, double years, double n,
                                  fw_criterion *out, fw_error *err)
{
    int rc;
    double lambda;
    if (!(p > 0.0 && p < 1.0))
        return fw_error_set(err, FW_EINVAL, "probability", "must be in (0, 1), got %g", p);
    if ((rc = check_common(k, mode, years, n, err))) return rc;
    if ((rc = fw_poisson_intensity(p, k, mode, &lambda, err))) return rc;
    fill(out, k, mode, years, n, p, lambda);
    return FW_OK;
}

int fw_criterion_from_intensity(double lambda, unsigned k, fw_crit_mode mode, double years, double n,
                                fw_criterion *out, fw_error *err)
{
    int rc;
    if (!(lambda > 0.0) || !isfinite(lambda))
        return fw_error_set(err, FW_EINVAL, "intensity", "must be a positive number of events, got %g", lambda);
    if ((rc = check_common(k, mode, years, n, err))) return rc;
    double p = mode == FW_CRIT_EXACTLY ? fw_poisson_pmf(lambda, k) : fw_poisson_tail(lambda, k);
    fill(out, k, mode, years, n, p, lambda);
    return FW_OK;
}

int fw_criterion_from_per_transit(double pt, unsigned k, fw_crit_mode mode, double years, double n,
                                  fw_criterion *out, fw_error *err)
{
    int rc;
    if (!(pt > 0.0 && pt < 1.0))
        return fw_error_set(err, FW_EINVAL, "per_transit", "must be in (0, 1), got %g", pt);
    if ((rc = check_common(k, mode, years, n, err))) return rc;
    double lambda = pt * years * n;
    if (!isfinite(lambda)) return fw_error_set(err, FW_ERANGE, "per_transit", "the intensity overflows");
    return fw_criterion_from_intensity(lambda, k, mode, years, n, out, err);
}
