/* Linear dispersion relation and encounter frequency (thesis Eq. 5.6-5.7). */
#include "fairway/waves.h"

#include <float.h>
#include <math.h>

double fw_dispersion_kd(double y)
{
    if (!(y >= 0.0)) return NAN;
    if (y == 0.0) return 0.0;
    if (isinf(y)) return y;
    /* Deep water: tanh(x) == 1 in double for x > 19.06; then x = y. */
    if (y > 20.0) return y;
    /* The root is bracketed: tanh x < 1 and tanh x < x give x > y and
     * x > sqrt(y); tanh being increasing, x <= y / tanh(lo). Start from
     * Eckart's approximation x = y / sqrt(tanh y) (within 5%), then
     * Newton steps kept inside the shrinking bracket. */
    double lo = sqrt(y) > y ? sqrt(y) : y;
    double hi = y / tanh(lo);
    double x = (y < 1e-8) ? sqrt(y) * (1.0 + y / 6.0) : y / sqrt(tanh(y));
    if (!(x >= lo && x <= hi)) x = 0.5 * (lo + hi);
    for (int it = 0; it < 60; it++) {
        double t = tanh(x);
        double f = x * t - y;
        if (f == 0.0) return x;
        if (f > 0.0) hi = x; else lo = x;
        double fp = t + x * (1.0 - t * t); /* d/dx x tanh x = tanh x + x sech^2 x */
        double xn = x - f / fp;
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        if (fabs(xn - x) <= 2.0 * DBL_EPSILON * xn) return xn;
        x = xn;
    }
    return x;
}

int fw_wave_number(double omega, double depth, double g, double *k, fw_error *err)
{
    if (!k) return fw_error_set(err, FW_EINVAL, NULL, "wave number: NULL output");
    if (!(omega >= 0.0) || isinf(omega))
        return fw_error_set(err, FW_EINVAL, "omega_rad_s", "omega must be finite and >= 0, got %g", omega);
    if (!(depth > 0.0))
        return fw_error_set(err, FW_EINVAL, "depth_m", "water depth must be > 0, got %g", depth);
    if (!(g > 0.0) || isinf(g))
        return fw_error_set(err, FW_EINVAL, "g", "gravity must be finite and > 0, got %g", g);
    if (isinf(depth)) {
        *k = omega * omega / g;
        return FW_OK;
    }
    *k = fw_dispersion_kd(omega * omega * depth / g) / depth;
    return FW_OK;
}

double fw_group_velocity(double omega, double k, double depth, double g)
{
    if (!(k > 0.0)) /* long-wave limit: c_g -> sqrt(g d) (infinite in deep water) */
        return isinf(depth) ? INFINITY : sqrt(g * depth);
    double c = omega / k;
    if (isinf(depth)) return 0.5 * c;
    double kd = k * depth;
    double n = (kd > 350.0) ? 0.5 : 0.5 * (1.0 + 2.0 * kd / sinh(2.0 * kd));
    return n * c;
}

double fw_encounter_omega(double omega, double k, double speed, double delta)
{
    return omega - k * speed * cos(delta);
}
