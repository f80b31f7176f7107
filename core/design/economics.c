/* Net present value and risk-reduction benefit (thesis Eq. 2.7–2.8). See fairway/economics.h. */
#include "fairway/economics.h"

#include <math.h>

double fw_discount_factor(double rate, double t)
{
    if (!(rate > -1.0) || !isfinite(rate) || !(t >= 0.0) || !isfinite(t)) return NAN;
    if (t == 0.0) return 1.0;
    return exp(-t * log1p(rate));
}

static int check_rate(double rate, fw_error *err)
{
    if (!(rate > -1.0) || !isfinite(rate))
        return fw_error_set(err, FW_EINVAL, "rate", "the discount rate must be a finite number > -1, got %g", rate);
    return FW_OK;
}

int fw_npv(const double *benefit, const double *cost, size_t n, double rate, double *npv, fw_error *err)
{
    int rc;
    if (!npv) return fw_error_set(err, FW_EINVAL, NULL, "no result");
    if ((rc = check_rate(rate, err))) return rc;
    /* Neumaier-compensated sum: long lifetimes mix large and small terms */
    double s = 0.0, comp = 0.0;
    const double lr = log1p(rate);
    for (size_t t = 0; t < n; t++) {
        double b = benefit ? benefit[t] : 0.0, c = cost ? cost[t] : 0.0;
        if (!isfinite(b)) return fw_error_set(err, FW_EINVAL, "benefit", "element %zu is not a finite number", t);
        if (!isfinite(c)) return fw_error_set(err, FW_EINVAL, "cost", "element %zu is not a finite number", t);
        double term = (b - c) * (t == 0 ? 1.0 : exp(-(double)t * lr));
        double u = s + term;
        comp += fabs(s) >= fabs(term) ? (s - u) + term : (term - u) + s;
        s = u;
    }
    *npv = s + comp;
    if (!isfinite(*npv)) return fw_error_set(err, FW_ERANGE, NULL, "the net present value overflows");
    return FW_OK;
}

int fw_present_value_constant(double amount, double rate, unsigned first, unsigned last, double *pv, fw_error *err)
{
    int rc;
    if (!pv) return fw_error_set(err, FW_EINVAL, NULL, "no result");
    if ((rc = check_rate(rate, err))) return rc;
    if (!isfinite(amount)) return fw_error_set(err, FW_EINVAL, "amount", "must be a finite number, got %g", amount);
    if (last < first) {
        *pv = 0.0;
        return FW_OK;
    }
    double f;
    double cnt = (double)last - (double)first + 1.0;
    if (rate == 0.0) {
        f = cnt;
    } else {
        /* sum_{t=first}^{last} v^t = v^first (1 - v^cnt) / (1 - v), v = 1/(1+r);
         * 1 - v^cnt = -expm1(-cnt lr), 1 - v = -expm1(-lr): no cancellation */
        double lr = log1p(rate);
        f = exp(-(double)first * lr) * expm1(-cnt * lr) / expm1(-lr);
    }
    *pv = amount * f;
    if (!isfinite(*pv)) return fw_error_set(err, FW_ERANGE, NULL, "the present value overflows");
    return FW_OK;
}

int fw_risk_reduction_benefit(double consequence, double probability, double *benefit, fw_error *err)
{
    if (!benefit) return fw_error_set(err, FW_EINVAL, NULL, "no result");
    if (!(consequence >= 0.0) || !isfinite(consequence))
        return fw_error_set(err, FW_EINVAL, "consequence", "must be a finite amount >= 0, got %g", consequence);
    if (!(probability >= 0.0 && probability <= 1.0))
        return fw_error_set(err, FW_EINVAL, "probability", "must be in [0, 1], got %g", probability);
    *benefit = consequence * probability;
    return FW_OK;
}
