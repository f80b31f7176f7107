/* Parametric wave spectra (thesis Eq. 5.38, ITTC/Bretschneider, JONSWAP) and moments. */
#include "fairway/spectrum.h"

#include <math.h>
#include <stdlib.h>

#include "fairway/numeric.h"

/* JONSWAP peak-enhancement exponent r(omega). */
static double jonswap_r(const fw_spectrum *s, double w)
{
    double sigma = (w <= s->wp_rad_s) ? 0.07 : 0.09;
    double d = (w - s->wp_rad_s) / (sigma * s->wp_rad_s);
    return exp(-0.5 * d * d);
}

static double base_eval(const fw_spectrum *s, double w)
{
    if (!(w > 0.0)) return 0.0;
    double w2 = w * w, w4 = w2 * w2;
    double e = s->b / w4;
    if (e > 745.0) return 0.0; /* exp underflows */
    return s->a / (w4 * w) * exp(-e);
}

/* Integral over the peak band of w^n S_base(w) (gamma^r(w) - 1), where the
 * JONSWAP factor differs from 1 by more than 1e-22 relative. The integrand
 * is smooth on each side of wp (sigma changes there), so each side is
 * integrated with composite Simpson on 400 intervals (h = sigma/40): the
 * error is below 1e-10 of m0 (2e-11 at gamma = 3.3, 8e-11 at gamma = 20,
 * against a 2,000,000-interval quadrature; the unit test checks 1e-9). */
static double jonswap_excess(const fw_spectrum *s, int n)
{
    const int m = 400;
    double lg = log(s->gamma);
    double total = 0.0;
    for (int side = 0; side < 2; side++) {
        double lo = side == 0 ? s->wp_rad_s * (1.0 - 10.0 * 0.07) : s->wp_rad_s;
        double hi = side == 0 ? s->wp_rad_s : s->wp_rad_s * (1.0 + 10.0 * 0.09);
        double h = (hi - lo) / m, sum = 0.0;
        for (int i = 0; i <= m; i++) {
            double w = lo + h * i;
            if (side == 0 && i == m) w = s->wp_rad_s;
            double f = pow(w, n) * base_eval(s, w) * expm1(lg * jonswap_r(s, w));
            double c = (i == 0 || i == m) ? 1.0 : ((i & 1) ? 4.0 : 2.0);
            sum += c * f;
        }
        total += sum * h / 3.0;
    }
    return total;
}

static double base_moment(const fw_spectrum *s, int n)
{
    if (n >= 4) return INFINITY;
    return 0.25 * s->a * pow(s->b, (n - 4) / 4.0) * tgamma(1.0 - n / 4.0);
}

int fw_spectrum_init(fw_spectrum *s, const fw_sea_params *p, fw_error *err)
{
    if (!s || !p) return fw_error_set(err, FW_EINVAL, NULL, "spectrum: NULL argument");
    if (!isfinite(p->hs_m) || p->hs_m <= 0.0)
        return fw_error_set(err, FW_EINVAL, "hs_m", "must be a positive number of metres, got %g", p->hs_m);
    if (p->hs_m > 30.0)
        return fw_error_set(err, FW_EINVAL, "hs_m", "%g m is outside the supported range (0, 30] m", p->hs_m);
    int has_tz = p->tz_s != 0.0, has_tp = p->tp_s != 0.0;
    if (has_tz && has_tp)
        return fw_error_set(err, FW_EINVAL, "tp_s", "give either tz_s or tp_s, not both");
    if (!has_tz && !has_tp)
        return fw_error_set(err, FW_EINVAL, p->kind == FW_SPECTRUM_PM_MODIFIED ? "tz_s" : "tp_s",
                            "a wave period is required (%s)", p->kind == FW_SPECTRUM_PM_MODIFIED ? "tz_s" : "tp_s");
    const char *pf = has_tz ? "tz_s" : "tp_s";
    double per = has_tz ? p->tz_s : p->tp_s;
    if (!isfinite(per) || per < 0.5 || per > 40.0)
        return fw_error_set(err, FW_EINVAL, pf, "%g s is outside the supported range 0.5..40 s", per);

    s->kind = p->kind;
    s->hs_m = p->hs_m;
    s->gamma = 1.0;
    s->norm = 1.0;
    double hs2 = p->hs_m * p->hs_m;
    switch (p->kind) {
    case FW_SPECTRUM_PM_MODIFIED: {
        double tz = has_tz ? per : per * pow(4.0 * 497.0 / 5.0, 0.25) / (2.0 * FW_PI);
        double tz4 = tz * tz * tz * tz;
        s->a = 124.0 * hs2 / tz4;
        s->b = 497.0 / tz4;
        break;
    }
    case FW_SPECTRUM_BRETSCHNEIDER:
    case FW_SPECTRUM_JONSWAP: {
        if (p->kind == FW_SPECTRUM_JONSWAP && has_tz)
            return fw_error_set(err, FW_EINVAL, "tz_s", "the jonswap spectrum takes tp_s, not tz_s");
        double wp4;
        if (has_tz) {
            double q = 2.0 * FW_PI / per;
            wp4 = (q * q * q * q / FW_PI) / 1.25;
        } else {
            double wp = 2.0 * FW_PI / per;
            wp4 = wp * wp * wp * wp;
        }
        s->a = 5.0 / 16.0 * hs2 * wp4;
        s->b = 1.25 * wp4;
        break;
    }
    default:
        return fw_error_set(err, FW_EINVAL, "spectrum", "unknown spectrum kind %d", (int)p->kind);
    }
    s->wp_rad_s = pow(0.8 * s->b, 0.25);
    if (p->kind == FW_SPECTRUM_JONSWAP) {
        double g = p->gamma == 0.0 ? 3.3 : p->gamma;
        if (!isfinite(g) || g < 1.0 || g > 20.0)
            return fw_error_set(err, FW_EINVAL, "gamma", "%g is outside the supported range 1..20", g);
        s->gamma = g;
        /* m0 of base + excess must be Hs^2/16. */
        double m0b = base_moment(s, 0);
        s->norm = m0b / (m0b + jonswap_excess(s, 0));
    }
    return FW_OK;
}

double fw_spectrum_eval(const fw_spectrum *s, double omega)
{
    double v = base_eval(s, omega);
    if (s->kind == FW_SPECTRUM_JONSWAP && v > 0.0)
        v *= s->norm * pow(s->gamma, jonswap_r(s, omega));
    return v;
}

void fw_spectrum_eval_n(const fw_spectrum *s, const double *omega, double *out, size_t n)
{
    for (size_t i = 0; i < n; i++) out[i] = fw_spectrum_eval(s, omega[i]);
}

double fw_spectrum_moment_exact(const fw_spectrum *s, int n)
{
    double m = base_moment(s, n);
    if (s->kind == FW_SPECTRUM_JONSWAP && isfinite(m))
        m = s->norm * (m + jonswap_excess(s, n));
    return m;
}

int fw_moments_sampled(const double *omega, const double *s, size_t n, int simpson,
                       fw_moments *out, fw_error *err)
{
    if (!omega || !s || !out) return fw_error_set(err, FW_EINVAL, NULL, "moments: NULL argument");
    if (n < 2) return fw_error_set(err, FW_EINVAL, "omega_rad_s", "at least 2 frequencies are needed, got %zu", n);
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(omega[i]) || omega[i] < 0.0)
            return fw_error_set(err, FW_EINVAL, "omega_rad_s", "frequency %zu is negative or not finite", i);
        if (i > 0 && !(omega[i] > omega[i - 1]))
            return fw_error_set(err, FW_EINVAL, "omega_rad_s", "frequencies must be strictly increasing (at %zu)", i);
        if (!isfinite(s[i]) || s[i] < 0.0)
            return fw_error_set(err, FW_EINVAL, "spectrum", "spectral value %zu is negative or not finite", i);
    }
    double *buf = malloc(n * sizeof *buf);
    if (!buf) return fw_error_set(err, FW_ENOMEM, NULL, "moments: out of memory");
    double m[5];
    static const int ord[5] = {-1, 0, 1, 2, 4};
    for (int k = 0; k < 5; k++) {
        /* a sample at omega = 0 is left out of m_-1 only */
        size_t i0 = (ord[k] < 0 && omega[0] == 0.0) ? 1 : 0;
        for (size_t i = i0; i < n; i++) {
            double w = omega[i];
            double f = ord[k] == -1 ? 1.0 / w : ord[k] == 0 ? 1.0 : ord[k] == 1 ? w : ord[k] == 2 ? w * w : (w * w) * (w * w);
            buf[i] = f * s[i];
        }
        m[k] = simpson ? fw_simpson(omega + i0, buf + i0, n - i0) : fw_trapz(omega + i0, buf + i0, n - i0);
    }
    free(buf);
    out->m_1 = m[0];
    out->m0 = m[1];
    out->m1 = m[2];
    out->m2 = m[3];
    out->m4 = m[4];
    if (!(out->m0 > 0.0)) return fw_error_set(err, FW_EDOMAIN, "spectrum", "the spectrum has zero energy on this grid");
    out->hm0_m = 4.0 * sqrt(out->m0);
    out->tz_s = out->m2 > 0.0 ? 2.0 * FW_PI * sqrt(out->m0 / out->m2) : 0.0;
    out->t01_s = out->m1 > 0.0 ? 2.0 * FW_PI * out->m0 / out->m1 : 0.0;
    out->te_s = out->m_1 > 0.0 ? 2.0 * FW_PI * out->m_1 / out->m0 : 0.0;
    size_t ip = 0;
    for (size_t i = 1; i < n; i++)
        if (s[i] > s[ip]) ip = i;
    out->tp_s = omega[ip] > 0.0 ? 2.0 * FW_PI / omega[ip] : 0.0;
    return FW_OK;
}

int fw_grid_uniform(double lo, double hi, size_t n, double *out, fw_error *err)
{
    if (n < 2) return fw_error_set(err, FW_EINVAL, "n", "a grid needs at least 2 points, got %zu", n);
    if (!isfinite(lo) || !isfinite(hi) || !(hi > lo))
        return fw_error_set(err, FW_EINVAL, "max", "grid bounds must be finite with max > min (got %g, %g)", lo, hi);
    for (size_t i = 0; i < n; i++) out[i] = lo + (hi - lo) * ((double)i / (double)(n - 1));
    out[n - 1] = hi;
    return FW_OK;
}
