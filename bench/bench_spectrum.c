/* Benchmark: evaluate a wave spectrum and its moments on 400 frequencies.
 * Prints median times; asserts nothing. Run with `make bench`. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "fairway.h"

#include "bench_util.h"

static volatile double sink;

static double bench(fw_sea_params p, int with_init)
{
    enum { N = 400, SAMPLES = 9 };
    double w[N], s[N], t[SAMPLES];
    fw_spectrum spec;
    fw_spectrum_init(&spec, &p, NULL);
    fw_grid_uniform(0.1 * spec.wp_rad_s, 20.0 * spec.wp_rad_s, N, w, NULL);
    for (int k = 0; k < SAMPLES; k++) {
        long reps = 0;
        double t0 = bench_now(), t1;
        do {
            for (int r = 0; r < 100; r++) {
                if (with_init) fw_spectrum_init(&spec, &p, NULL);
                fw_spectrum_eval_n(&spec, w, s, N);
                fw_moments m;
                fw_moments_sampled(w, s, N, 0, &m, NULL);
                sink += m.m0;
            }
            reps += 100;
            t1 = bench_now();
        } while (t1 - t0 < 0.05);
        t[k] = (t1 - t0) / reps;
    }
    qsort(t, SAMPLES, sizeof t[0], bench_cmp_double);
    return t[SAMPLES / 2];
}

int main(void)
{
    printf("spectrum + moments on 400 frequencies (median of 9 samples of >= 50 ms)\n");
    printf("%-32s %12s\n", "case", "time [us]");
    fw_sea_params pm = {FW_SPECTRUM_PM_MODIFIED, 2.0, 8.0, 0.0, 0.0};
    fw_sea_params br = {FW_SPECTRUM_BRETSCHNEIDER, 2.0, 0.0, 10.0, 0.0};
    fw_sea_params js = {FW_SPECTRUM_JONSWAP, 2.0, 0.0, 10.0, 3.3};
    printf("%-32s %12.2f\n", "pm-modified (eval + moments)", 1e6 * bench(pm, 0));
    printf("%-32s %12.2f\n", "bretschneider (eval + moments)", 1e6 * bench(br, 0));
    printf("%-32s %12.2f\n", "jonswap (eval + moments)", 1e6 * bench(js, 0));
    printf("%-32s %12.2f\n", "jonswap (init + eval + moments)", 1e6 * bench(js, 1));
    return 0;
}
