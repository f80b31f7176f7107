/* Benchmark: one 2-D section solve (fw_section2d_solve: heave radiation,
 * Froude-Krylov and Haskind diffraction) for a midship-like section
 * (B = 25.4 m, T = 9.5 m, bilge radius 2.5 m; the S175's midship section)
 * with the default 24 panels + lid, in deep water and at h/T = 1.3 and 2.0.
 * Each sample sweeps 40 frequencies 0.2..1.6 rad/s in head seas; the figure is
 * the median over 9 samples (each >= 50 ms) of the time per solve [us].
 * Prints figures, asserts nothing. Run with `make bench`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fairway/section2d.h"
#include "fairway/waves.h"

#include "bench_util.h"

static volatile double sink;

#define NF 40

static double bench(const fw_section2d *s, double depth)
{
    enum { SAMPLES = 9 };
    const double g = 9.81, rho = 1025.0;
    double t[SAMPLES], w[NF], k[NF];
    for (int i = 0; i < NF; i++) {
        w[i] = 0.2 + 1.4 * i / (NF - 1.0);
        fw_wave_number(w[i], depth, g, &k[i], NULL);
    }
    for (int r = 0; r < SAMPLES; r++) {
        long reps = 0;
        double t0 = bench_now(), t1;
        do {
            for (int i = 0; i < NF; i++) {
                fw_section2d_wave wv = {w[i], k[i], FW_PI};
                fw_section2d_hydro hd;
                if (fw_section2d_solve(s, w[i], depth, rho, g, &wv, &hd, NULL) == 0) sink += hd.a33;
            }
            reps += NF;
            t1 = bench_now();
        } while (t1 - t0 < 0.05);
        t[r] = (t1 - t0) / reps;
    }
    qsort(t, SAMPLES, sizeof t[0], bench_cmp_double);
    return t[SAMPLES / 2];
}

int main(void)
{
    /* starboard half: keel centre -> bilge arc -> waterline */
    const double hb = 12.7, T = 9.5, r = 2.5;
    double y[16], z[16];
    int n = 0;
    y[n] = 0.0; z[n] = -T; n++;
    for (int i = 0; i <= 8; i++) {
        double a = -0.5 * FW_PI + 0.5 * FW_PI * i / 8.0;
        y[n] = hb - r + r * cos(a);
        z[n] = -T + r + r * sin(a);
        n++;
    }
    y[n] = hb; z[n] = 0.0; n++;
    fw_error err = {0};
    fw_section2d *s = fw_section2d_new(y, z, (size_t)n, NULL, &err);
    if (!s) {
        fprintf(stderr, "bench_section2d: %s\n", err.message);
        return 1;
    }
    printf("section2d solve, 24 panels + lid, %d frequencies 0.2..1.6 rad/s (median of 9 samples)\n", NF);
    printf("%-32s %12s\n", "case", "time [us]");
    printf("%-32s %12.1f\n", "deep water", 1e6 * bench(s, INFINITY));
    printf("%-32s %12.1f\n", "h/T = 2.0", 1e6 * bench(s, 2.0 * T));
    printf("%-32s %12.1f\n", "h/T = 1.3", 1e6 * bench(s, 1.3 * T));
    printf("%-32s %12.1f\n", "h/T = 1.1", 1e6 * bench(s, 1.1 * T));
    fw_section2d_free(s);
    return 0;
}
