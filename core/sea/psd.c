/* Welch PSD of record ensembles, half-power bandwidth, Eq. 4.7 (thesis Ch. 4.2). */
#include "fairway/psd.h"

#include <math.h>
#include <stdlib.h>

#include "fairway/fft.h"

fw_welch_opts fw_welch_defaults(void)
{
    fw_welch_opts o;
    o.segment = 0;
    o.overlap = 0.5;
    o.window = FW_WINDOW_HANN;
    o.detrend = FW_DETREND_CONSTANT;
    return o;
}

size_t fw_welch_nfreq(size_t segment) { return segment / 2 + 1; }

size_t fw_welch_segment(const fw_welch_opts *opts, size_t n)
{
    size_t L = opts ? opts->segment : 0;
    if (L == 0) L = n < 256 ? n : 256;
    return L;
}

static double window_value(fw_window w, size_t j, size_t L)
{
    double x = 2.0 * FW_PI * (double)j / (double)L;
    switch (w) {
    case FW_WINDOW_HANN: return 0.5 - 0.5 * cos(x);
    case FW_WINDOW_HAMMING: return 0.54 - 0.46 * cos(x);
    case FW_WINDOW_BLACKMAN: return 0.42 - 0.5 * cos(x) + 0.08 * cos(2.0 * x);
    case FW_WINDOW_BOXCAR: default: return 1.0;
    }
}

int fw_welch(const double *const *records, size_t n_records, size_t n, double dt,
             const fw_welch_opts *opts, double *omega, double *psd, fw_error *err)
{
    fw_welch_opts o = opts ? *opts : fw_welch_defaults();
    if (!records || n_records == 0) return fw_error_set(err, FW_EINVAL, "records", "no records given");
    if (n < 2) return fw_error_set(err, FW_EINVAL, "records", "records need at least 2 samples, got %zu", n);
    if (!(dt > 0.0) || isinf(dt)) return fw_error_set(err, FW_EINVAL, "dt", "dt must be a positive number of seconds, got %g", dt);
    if (!(o.overlap >= 0.0 && o.overlap < 1.0))
        return fw_error_set(err, FW_EINVAL, "overlap", "overlap must be in [0, 1), got %g", o.overlap);
    if ((int)o.window < 0 || (int)o.window > FW_WINDOW_BOXCAR)
        return fw_error_set(err, FW_EINVAL, "window", "unknown window %d", (int)o.window);
    if ((int)o.detrend < 0 || (int)o.detrend > FW_DETREND_NONE)
        return fw_error_set(err, FW_EINVAL, "detrend", "unknown detrend %d", (int)o.detrend);
    size_t L = fw_welch_segment(&o, n);
    if (L < 2 || L > n)
        return fw_error_set(err, FW_EINVAL, "segment", "segment length must be in 2..%zu (the record length), got %zu", n, L);
    for (size_t r = 0; r < n_records; r++) {
        if (!records[r]) return fw_error_set(err, FW_EINVAL, "records", "record %zu is NULL", r);
        for (size_t j = 0; j < n; j++)
            if (!isfinite(records[r][j]))
                return fw_error_set(err, FW_EINVAL, "records", "record %zu sample %zu is not finite", r, j);
    }
    size_t noverlap = (size_t)floor(o.overlap * (double)L);
    if (noverlap >= L) noverlap = L - 1;
    size_t step = L - noverlap;
    size_t nseg = (n - noverlap) / step;
    size_t nf = fw_welch_nfreq(L);

    fw_fft_plan *plan = fw_fft_plan_new(L, err);
    if (!plan) return err ? err->code : FW_ENOMEM;
    double *win = malloc(L * sizeof *win);
    double *seg = malloc(L * sizeof *seg);
    fw_complex *spec = malloc(nf * sizeof *spec);
    if (!win || !seg || !spec) {
        free(win); free(seg); free(spec); fw_fft_plan_free(plan);
        return fw_error_set(err, FW_ENOMEM, NULL, "welch: out of memory");
    }
    double wss = 0.0;
    for (size_t j = 0; j < L; j++) {
        win[j] = window_value(o.window, j, L);
        wss += win[j] * win[j];
    }
    for (size_t k = 0; k < nf; k++) psd[k] = 0.0;

    /* For the linear detrend: t_j = j - (L-1)/2 has zero mean. */
    double tt = 0.0;
    for (size_t j = 0; j < L; j++) {
        double t = (double)j - 0.5 * (double)(L - 1);
        tt += t * t;
    }
    int rc = FW_OK;
    for (size_t r = 0; r < n_records && rc == FW_OK; r++) {
        for (size_t s = 0; s < nseg; s++) {
            const double *x = records[r] + s * step;
            double mean = 0.0, slope = 0.0;
            if (o.detrend != FW_DETREND_NONE) {
                for (size_t j = 0; j < L; j++) mean += x[j];
                mean /= (double)L;
            }
            if (o.detrend == FW_DETREND_LINEAR) {
                for (size_t j = 0; j < L; j++) slope += ((double)j - 0.5 * (double)(L - 1)) * x[j];
                slope /= tt;
            }
            for (size_t j = 0; j < L; j++) {
                double t = (double)j - 0.5 * (double)(L - 1);
                seg[j] = win[j] * (x[j] - mean - slope * t);
            }
            rc = fw_fft_r2c(plan, seg, spec);
            if (rc != FW_OK) {
                fw_error_set(err, rc, NULL, "welch: FFT failed (%s)", fw_strerror(rc));
                break;
            }
            for (size_t k = 0; k < nf; k++) psd[k] += spec[k].re * spec[k].re + spec[k].im * spec[k].im;
        }
    }
    free(win); free(seg); free(spec); fw_fft_plan_free(plan);
    if (rc != FW_OK) return rc;

    /* density in Hz: |X|^2 / (fs sum w^2) = |X|^2 dt / sum w^2; to rad/s: / (2 pi) */
    double scale = dt / (wss * (double)(nseg * n_records)) / (2.0 * FW_PI);
    for (size_t k = 0; k < nf; k++) {
        double c = (k == 0 || (L % 2 == 0 && k == L / 2)) ? 1.0 : 2.0;
        psd[k] *= c * scale;
        omega[k] = 2.0 * FW_PI * (double)k / ((double)L * dt);
    }
    return FW_OK;
}

int fw_half_power_bandwidth(const double *omega, const double *s, size_t n, double *bh,
                            double *w0, double *w1, double *w2, fw_error *err)
{
    if (!omega || !s || !bh || n < 2) return fw_error_set(err, FW_EINVAL, "psd", "bandwidth needs at least 2 samples");
    size_t ip = 0;
    for (size_t i = 1; i < n; i++)
        if (s[i] > s[ip]) ip = i;
    double half = 0.5 * s[ip];
    if (!(half > 0.0)) return fw_error_set(err, FW_EDOMAIN, "psd", "the spectrum is zero everywhere");
    /* upper half-power point */
    size_t j = ip;
    while (j + 1 < n && s[j + 1] > half) j++;
    if (j + 1 >= n)
        return fw_error_set(err, FW_EDOMAIN, "psd", "the spectrum does not fall to half its peak above the peak frequency");
    double hi = omega[j] + (omega[j + 1] - omega[j]) * (s[j] - half) / (s[j] - s[j + 1]);
    double lo;
    if (ip == 0) {
        lo = omega[0];
    } else {
        size_t i = ip;
        while (i > 0 && s[i - 1] > half) i--;
        if (i == 0) lo = omega[0]; /* does not fall to half below: the lower point is the grid start */
        else lo = omega[i - 1] + (omega[i] - omega[i - 1]) * (half - s[i - 1]) / (s[i] - s[i - 1]);
    }
    *bh = hi - lo;
    if (w0) *w0 = omega[ip];
    if (w1) *w1 = lo;
    if (w2) *w2 = hi;
    return FW_OK;
}

double fw_psd_eps2(double total_samples, double dt, double bh)
{
    if (!(total_samples > 0.0) || !(dt > 0.0) || !(bh > 0.0)) return NAN;
    return 3.5044 / pow(total_samples * dt * bh, 0.8);
}

double fw_psd_samples_needed(double eps2, double dt, double bh)
{
    if (!(eps2 > 0.0) || !(dt > 0.0) || !(bh > 0.0)) return NAN;
    return pow(3.5044 / eps2, 1.25) / (bh * dt);
}
