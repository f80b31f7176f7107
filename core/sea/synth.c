/* Gaussian record synthesis by random phases and one inverse real FFT. */
#include "fairway/synth.h"

#include <math.h>
#include <stdlib.h>

#include "fairway/fft.h"
#include "fairway/spectrum.h"

double fw_spectrum_density_cb(double omega, void *ctx)
{
    return fw_spectrum_eval((const fw_spectrum *)ctx, omega);
}

int fw_synth_gaussian(fw_spectral_density_fn density, void *ctx, size_t n, double dt,
                      int random_amplitudes, fw_rng *rng, double *out, fw_error *err)
{
    if (!density || !rng || !out) return fw_error_set(err, FW_EINVAL, NULL, "synth: NULL argument");
    if (n < 2) return fw_error_set(err, FW_EINVAL, "n", "a record needs at least 2 samples, got %zu", n);
    if (!(dt > 0.0) || isinf(dt)) return fw_error_set(err, FW_EINVAL, "dt", "dt must be a positive number of seconds, got %g", dt);
    size_t nf = n / 2 + 1;
    fw_complex *c = calloc(nf, sizeof *c);
    if (!c) return fw_error_set(err, FW_ENOMEM, NULL, "synth: out of memory");
    double dw = 2.0 * FW_PI / ((double)n * dt);
    size_t kmax = (n % 2 == 0) ? n / 2 - 1 : n / 2; /* highest bin below Nyquist */
    for (size_t k = 1; k <= kmax; k++) {
        double w = dw * (double)k;
        double s = density(w, ctx);
        if (!isfinite(s) || s < 0.0) {
            free(c);
            return fw_error_set(err, FW_EINVAL, "spectrum", "spectral density at omega = %g rad/s is negative or not finite", w);
        }
        double a = sqrt(2.0 * s * dw);
        if (random_amplitudes) /* Rayleigh with E[R^2] = 1 */
            a *= sqrt(-log(fw_rng_uniform(rng)));
        double phi = 2.0 * FW_PI * fw_rng_uniform(rng);
        /* c2r computes x_j = c_0 + 2 Re sum_k c_k e^{+2 pi i jk/n} (+ Nyquist) */
        c[k].re = 0.5 * a * cos(phi);
        c[k].im = 0.5 * a * sin(phi);
    }
    fw_fft_plan *plan = fw_fft_plan_new(n, err);
    if (!plan) { free(c); return err ? err->code : FW_ENOMEM; }
    int rc = fw_fft_c2r(plan, c, out);
    fw_fft_plan_free(plan);
    free(c);
    if (rc != FW_OK) return fw_error_set(err, rc, NULL, "synth: FFT failed (%s)", fw_strerror(rc));
    return FW_OK;
}
