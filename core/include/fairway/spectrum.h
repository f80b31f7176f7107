/*
 * fairway/spectrum.h — parametric wave spectra and spectral moments.
 *
 * All spectra are one-sided, in angular frequency: S(omega) [m^2 s/rad],
 * omega [rad/s] > 0, with m_n = integral_0^inf omega^n S(omega) d omega.
 *
 *  FW_SPECTRUM_PM_MODIFIED  thesis Eq. 5.38, (Hs, Tz):
 *      S = 124 Hs^2 / (Tz^4 w^5) * exp(-497 / (w Tz)^4)
 *      m0 = 124 Hs^2 / (4 * 497) (= 0.0624 Hs^2, not Hs^2/16).
 *  FW_SPECTRUM_BRETSCHNEIDER  ITTC/Bretschneider two-parameter, (Hs, Tp):
 *      S = (5/16) Hs^2 wp^4 / w^5 * exp(-(5/4) (wp/w)^4),  wp = 2 pi / Tp;
 *      m0 = Hs^2 / 16 exactly.
 *  FW_SPECTRUM_JONSWAP  (Hs, Tp, gamma):
 *      S = C(gamma) * S_bretschneider(w) * gamma^r,
 *      r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma = 0.07 (w <= wp), 0.09 (w > wp);
 *      C(gamma) is computed numerically so that m0 = Hs^2 / 16 exactly
 *      (not the Goda approximation 1 - 0.287 ln gamma, which is within ~1%).
 *
 * A fw_spectrum is a small caller-owned value: fill it with fw_spectrum_init()
 * and evaluate it as often as needed; it holds no pointers.
 */
#ifndef FAIRWAY_SPECTRUM_H
#define FAIRWAY_SPECTRUM_H

#include "fairway/common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum fw_spectrum_kind {
    FW_SPECTRUM_PM_MODIFIED = 1,
    FW_SPECTRUM_BRETSCHNEIDER = 2,
    FW_SPECTRUM_JONSWAP = 3
} fw_spectrum_kind;

/* Parameters as given by the user; give exactly one period (the other is 0).
 * PM_MODIFIED takes tz_s as in Eq. 5.38, or tp_s (the spectral peak,
 *   Tp = 2 pi Tz / (4*497/5)^(1/4) = 1.40707 Tz).
 * BRETSCHNEIDER takes tp_s, or tz_s meaning the spectral 2 pi sqrt(m0/m2)
 *   (then (5/4) wp^4 = (2 pi / Tz)^4 / pi, so the moments give back Tz exactly).
 * JONSWAP takes tp_s and gamma (1 <= gamma <= 20; gamma = 1 is Bretschneider). */
typedef struct fw_sea_params {
    fw_spectrum_kind kind;
    double hs_m;
    double tz_s;   /* 0 if not given */
    double tp_s;   /* 0 if not given */
    double gamma;  /* JONSWAP only; 0 means the default 3.3 */
} fw_sea_params;

typedef struct fw_spectrum {
    fw_spectrum_kind kind;
    double hs_m;     /* significant wave height [m] */
    double a;        /* S = a w^-5 exp(-b w^-4) [* jonswap factor] */
    double b;
    double wp_rad_s; /* peak frequency [rad/s] */
    double gamma;    /* 1 unless JONSWAP */
    double norm;     /* JONSWAP normalisation C(gamma); 1 otherwise */
} fw_spectrum;

/* Validate `p` and fill `s`. Errors (FW_EINVAL, field named in err):
 * hs_m not finite or <= 0 ("hs_m"); the needed period missing, <= 0 or
 * outside 0.5..40 s ("tz_s"/"tp_s"); both periods given ("tp_s");
 * gamma outside [1, 20] ("gamma"). */
int fw_spectrum_init(fw_spectrum *s, const fw_sea_params *p, fw_error *err);

/* S(omega) [m^2 s/rad]; 0 for omega <= 0 (and where it underflows). */
double fw_spectrum_eval(const fw_spectrum *s, double omega);

/* Evaluate on n frequencies. */
void fw_spectrum_eval_n(const fw_spectrum *s, const double *omega, double *out, size_t n);

/* Exact moment m_n over (0, inf) for the PM-modified and Bretschneider forms,
 * -1 <= n < 4 (m_n = (a/4) b^((n-4)/4) Gamma(1 - n/4)); m_4 and above diverge
 * (returns +inf). For JONSWAP computed by quadrature to ~1e-12 relative.
 * Needed for tests and for the spectral-tail warnings of later modules. */
double fw_spectrum_moment_exact(const fw_spectrum *s, int n);

/* Spectral moments and derived wave parameters. */
typedef struct fw_moments {
    double m_1, m0, m1, m2, m4;  /* m_1 is the moment of order -1 */
    double hm0_m;                /* 4 sqrt(m0) */
    double tz_s;                 /* 2 pi sqrt(m0 / m2) */
    double t01_s;                /* 2 pi m0 / m1 (mean period) */
    double te_s;                 /* 2 pi m_-1 / m0 (energy period) */
    double tp_s;                 /* 2 pi / omega at the largest sample */
} fw_moments;

/* Moments of sampled values S(omega_i), i = 0..n-1, omega strictly
 * increasing and >= 0, by the trapezoid rule on the given (possibly
 * non-uniform) grid (Simpson's rule when `simpson` is non-zero). Samples at
 * omega = 0 are skipped in m_-1. Derived periods are 0 when undefined.
 * FW_EINVAL if n < 2, omega not increasing, or a value not finite or
 * negative; FW_EDOMAIN if m0 == 0. */
int fw_moments_sampled(const double *omega, const double *s, size_t n, int simpson,
                       fw_moments *out, fw_error *err);

/* Uniform grid of n points from lo to hi inclusive (n >= 2) into out. */
int fw_grid_uniform(double lo, double hi, size_t n, double *out, fw_error *err);

#ifdef __cplusplus
}
#endif
#endif
