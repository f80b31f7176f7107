/*
 * Philox-4x64-10 counter-based generator and the variates built on it.
 * Algorithms: docs/numerics.md. Written for fairway from the published
 * descriptions (Salmon et al. 2011; Marsaglia & Bray 1964; Marsaglia & Tsang
 * 2000; Hörmann 1993).
 */
#include "fairway/common.h"
#include "fairway/rng.h"
#include "fairway/stats.h"

#include <math.h>

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

/* Philox-4x64 constants (Salmon et al. 2011, Random123). */
#define PHILOX_M0 UINT64_C(0xD2E7470EE14C6C93)
#define PHILOX_M1 UINT64_C(0xCA5A826395121157)
#define PHILOX_W0 UINT64_C(0x9E3779B97F4A7C15) /* golden ratio */
#define PHILOX_W1 UINT64_C(0xBB67AE8584CAA73B) /* sqrt(3) - 1 */

/* Full 64 x 64 -> 128-bit product from four 32 x 32 -> 64 products, so the
 * result is the same with or without a native 128-bit type. */
static void mul128(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32;
    uint64_t b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
    *lo = (mid << 32) | (p00 & 0xFFFFFFFFu);
    *hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

void fw_rng_philox4x64(const uint64_t ctr[4], const uint64_t key[2], uint64_t out[4])
{
    uint64_t x0 = ctr[0], x1 = ctr[1], x2 = ctr[2], x3 = ctr[3];
    uint64_t k0 = key[0], k1 = key[1];
    for (int round = 0; round < 10; round++) {
        uint64_t hi0, lo0, hi1, lo1;
        if (round > 0) {
            k0 += PHILOX_W0;
            k1 += PHILOX_W1;
        }
        mul128(PHILOX_M0, x0, &hi0, &lo0);
        mul128(PHILOX_M1, x2, &hi1, &lo1);
        x0 = hi1 ^ x1 ^ k0;
        x1 = lo1;
        x2 = hi0 ^ x3 ^ k1;
        x3 = lo0;
    }
    out[0] = x0;
    out[1] = x1;
    out[2] = x2;
    out[3] = x3;
}

void fw_rng_init(fw_rng *r, uint64_t seed, uint64_t stream)
{
    r->key[0] = seed;
    r->key[1] = stream;
    r->ctr[0] = r->ctr[1] = r->ctr[2] = r->ctr[3] = 0;
    r->buf[0] = r->buf[1] = r->buf[2] = r->buf[3] = 0;
    r->pos = 4;
    r->have_spare = 0;
    r->spare = 0.0;
}

uint64_t fw_rng_u64(fw_rng *r)
{
    if (r->pos >= 4) {
        /* 256-bit increment, then one block (numpy's order). */
        if (++r->ctr[0] == 0 && ++r->ctr[1] == 0 && ++r->ctr[2] == 0)
            ++r->ctr[3];
        fw_rng_philox4x64(r->ctr, r->key, r->buf);
        r->pos = 0;
    }
    return r->buf[r->pos++];
}

double fw_rng_uniform(fw_rng *r)
{
    uint64_t k;
    do {
        k = fw_rng_u64(r) >> 11;
    } while (k == 0);
    return (double)k * 0x1p-53; /* exact: k < 2^53 */
}

double fw_rng_uniform_range(fw_rng *r, double a, double b)
{
    if (!isfinite(a) || !isfinite(b) || !(a <= b) || !isfinite(b - a))
        return NAN;
    if (a == b)
        return a;
    return a + (b - a) * fw_rng_uniform(r);
}

double fw_rng_normal(fw_rng *r)
{
    double u, v, s;
    if (r->have_spare) {
        r->have_spare = 0;
        return r->spare;
    }
    do {
        u = 2.0 * fw_rng_uniform(r) - 1.0; /* exact */
        v = 2.0 * fw_rng_uniform(r) - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    s = sqrt(-2.0 * log(s) / s);
    r->spare = v * s;
    r->have_spare = 1;
    return u * s;
}

double fw_rng_exponential(fw_rng *r, double rate)
{
    if (!(rate > 0.0) || !isfinite(rate))
        return NAN;
    return -log(fw_rng_uniform(r)) / rate;
}

/* Marsaglia-Tsang for shape >= 1, unit scale. */
static double gamma_mt(fw_rng *r, double shape)
{
    const double d = shape - 1.0 / 3.0;
    const double c = 1.0 / sqrt(9.0 * d);
    for (;;) {
        double x, v, u;
        do {
            x = fw_rng_normal(r);
            v = 1.0 + c * x;
        } while (v <= 0.0);
        v = v * v * v;
        u = fw_rng_uniform(r);
        if (u < 1.0 - 0.0331 * (x * x) * (x * x))
            return d * v;
        if (log(u) < 0.5 * x * x + d * (1.0 - v + log(v)))
            return d * v;
    }
}

double fw_rng_gamma(fw_rng *r, double shape, double scale)
{
    if (!(shape > 0.0) || !isfinite(shape) || !(scale > 0.0) || !isfinite(scale))
        return NAN;
    if (shape >= 1.0)
        return gamma_mt(r, shape) * scale;
    /* Boost: G(k) = G(k+1) * U^(1/k); the gamma draw comes first. */
    {
        double g = gamma_mt(r, shape + 1.0);
        double u = fw_rng_uniform(r);
        return g * exp(log(u) / shape) * scale;
    }
}

double fw_rng_chisq(fw_rng *r, double k)
{
    if (!(k > 0.0) || !isfinite(k))
        return NAN;
    return fw_rng_gamma(r, 0.5 * k, 2.0);
}

double fw_rng_lognormal(fw_rng *r, double mu, double sigma)
{
    if (!isfinite(mu) || !(sigma >= 0.0) || !isfinite(sigma))
        return NAN;
    return exp(mu + sigma * fw_rng_normal(r));
}

/* log(k!) - [(k + 1/2) log k - k + log sqrt(2 pi)] for integer k >= 1: the
 * Stirling remainder, by its asymptotic series for k > 15, directly below. */
static double stirling_remainder(double k)
{
    if (k > 15.0) {
        double z = 1.0 / (k * k);
        return (1.0 / 12.0 - z * (1.0 / 360.0 - z * (1.0 / 1260.0 - z * (1.0 / 1680.0 - z / 1188.0)))) / k;
    }
    return fw_lgamma(k + 1.0) - ((k + 0.5) * log(k) - k + 0.91893853320467274);
}

/* log of the Poisson probability of k (an integer >= 0) at mean lambda > 0,
 * in a form without the cancellation of k log(lambda) - lambda - log k!. */
static double poisson_logpmf(double k, double lambda)
{
    if (k == 0.0)
        return -lambda;
    /* k log(lambda/k) + (k - lambda) - log sqrt(2 pi k) - remainder(k) */
    return k * log1p((lambda - k) / k) + (k - lambda) - 0.5 * log(2.0 * FW_PI * k) -
           stirling_remainder(k);
}

double fw_rng_poisson(fw_rng *r, double lambda)
{
    if (!(lambda >= 0.0) || !isfinite(lambda))
        return NAN;
    if (lambda == 0.0)
        return 0.0;
    if (lambda < 10.0) {
        /* Sequential-search inversion. The cumulative sum is accurate to a
         * few ulps; a uniform beyond what it reaches (probability ~1e-15) is
         * redrawn rather than clamped, so the law stays exact. */
        const double p0 = exp(-lambda);
        for (;;) {
            double u = fw_rng_uniform(r);
            double p = p0;
            double k = 0.0;
            while (u > p && k < 200.0) {
                u -= p;
                k += 1.0;
                p *= lambda / k;
            }
            if (u <= p)
                return k;
        }
    }
    {
        /* PTRS: Hörmann, "The transformed rejection method for generating
         * Poisson random variables", Insurance: Math. & Econ. 12 (1993). */
        const double slam = sqrt(lambda);
        const double b = 0.931 + 2.53 * slam;
        const double a = -0.059 + 0.02483 * b;
        const double inv_alpha = 1.1239 + 1.1328 / (b - 3.4);
        const double v_r = 0.9277 - 3.6224 / (b - 2.0);
        for (;;) {
            double u = fw_rng_uniform(r) - 0.5;
            double v = fw_rng_uniform(r);
            double us = 0.5 - fabs(u);
            double k = floor((2.0 * a / us + b) * u + lambda + 0.43);
            if (us >= 0.07 && v <= v_r)
                return k;
            if (k < 0.0 || (us < 0.013 && v > us))
                continue;
            if (log(v) + log(inv_alpha) - log(a / (us * us) + b) <= poisson_logpmf(k, lambda))
                return k;
        }
    }
}

uint64_t fw_rng_index(fw_rng *r, uint64_t n)
{
    uint64_t threshold, x;
    if (n == 0)
        return 0;
    threshold = (0 - n) % n; /* 2^64 mod n: the short last block */
    do {
        x = fw_rng_u64(r);
    } while (x < threshold);
    return x % n;
}
