/*
 * bench_fft.c — the built-in FFT against FFTW (FFTW_ESTIMATE plans), in one
 * binary: make FFT=fftw build/fftw/bench_fft && ./build/fftw/bench_fft
 *
 * For each length: the median over 9 samples of the time per forward complex
 * transform (c2c) and per real forward transform (r2c), out of place, with
 * preallocated scratch. Each sample repeats the transform until it lasts at
 * least 50 ms. Figures are printed, never asserted. Built without FFTW
 * (FFT=builtin) it prints the built-in figures only.
 *
 * Columns: "fftw" is the FFTW back end as fairway uses it (fft_fftw.c:
 * FFTW_ESTIMATE | FFTW_UNALIGNED, which rules out FFTW's SIMD codelets);
 * "fftw-simd" is, for reference, FFTW_ESTIMATE on fftw_malloc'ed (aligned)
 * arrays, which may use SSE2/AVX. The goal lines use the "fftw" column.
 *
 * FFTW's Bluestein and buffered plans malloc a buffer on every execute; with
 * glibc such buffers above the initial 128 KiB mmap threshold cost an
 * mmap/munmap and page faults per call until glibc raises its threshold (which
 * it does after the first large free). The benchmark frees one large block up
 * front so that FFTW is timed in that steady state.
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "fairway/fft.h"
#include "base/fft_internal.h"

#include "bench_util.h"

#ifdef FW_FFT_FFTW
#include <fftw3.h>
#endif

#define SAMPLES 9
#define MIN_SAMPLE_S 0.05

typedef struct {
    int (*run)(const void *plan, const void *in, void *out, fw_complex *scratch);
    const void *plan;
    const void *in;
    void *out;
    fw_complex *scratch;
} job;

/* Allocate, touch and free a large block (see the note at the top). */
static void warm_malloc(void)
{
    volatile char *p = malloc((size_t)8 << 20);
    if (p) {
        p[0] = 1;
        free((void *)p);
    }
}

static double sample(const job *j, long reps)
{
    double t0 = bench_now();
    long r;
    for (r = 0; r < reps; r++) j->run(j->plan, j->in, j->out, j->scratch);
    return bench_now() - t0;
}

/* Median seconds per call. */
static double median_time(const job *j)
{
    double t[SAMPLES];
    long reps = 1;
    int i;
    sample(j, 1); /* warm up */
    while (sample(j, reps) < MIN_SAMPLE_S) reps *= 2;
    for (i = 0; i < SAMPLES; i++) t[i] = sample(j, reps) / (double)reps;
    qsort(t, SAMPLES, sizeof t[0], bench_cmp_double);
    return t[SAMPLES / 2];
}

static int bi_c2c(const void *p, const void *in, void *out, fw_complex *sc)
{
    return fw_fft_builtin_c2c(p, in, out, FW_FFT_FORWARD, sc);
}
static int bi_r2c(const void *p, const void *in, void *out, fw_complex *sc)
{
    return fw_fft_builtin_r2c(p, in, out, sc);
}
#ifdef FW_FFT_FFTW
static int fw_c2c(const void *p, const void *in, void *out, fw_complex *sc)
{
    return fw_fft_fftw_c2c(p, in, out, FW_FFT_FORWARD, sc);
}
static int fw_r2c(const void *p, const void *in, void *out, fw_complex *sc)
{
    return fw_fft_fftw_r2c(p, in, out, sc);
}
/* reference: plain fftw_execute of an aligned plan (in/out are the plan's arrays) */
static int simd_run(const void *p, const void *in, void *out, fw_complex *sc)
{
    (void)in;
    (void)out;
    (void)sc;
    fftw_execute((const fftw_plan)p);
    return 0;
}
#endif

static const size_t sizes[] = {1024, 1018, 8198, 65536, 4096, 1000, 7919};
#define NSIZES (sizeof sizes / sizeof sizes[0])

static int is_pow2(size_t n) { return n && !(n & (n - 1)); }

int main(void)
{
    double t_bi[NSIZES][2], t_fw[NSIZES][2], t_simd[NSIZES][2];
    size_t i, j, k;
    unsigned long long s = 12345;

    warm_malloc();
    printf("FFT benchmark: median of %d samples (each >= %.0f ms), time per forward transform\n",
           SAMPLES, 1e3 * MIN_SAMPLE_S);
#ifdef FW_FFT_FFTW
    printf("fftw: FFTW_ESTIMATE | FFTW_UNALIGNED plans, new-array execute, through fft_fftw.c\n");
    printf("fftw-simd: FFTW_ESTIMATE on aligned arrays (reference only)\n");
    printf("ratio = builtin / fftw; ratio-simd = builtin / fftw-simd; (B) = Bluestein pass\n\n");
    printf("%7s  %-4s %10s %13s %8s %15s %11s   %s\n", "n", "kind", "fftw [us]", "builtin [us]",
           "ratio", "fftw-simd [us]", "ratio-simd", "built-in radices");
#else
    printf("built without FFTW (FFT=builtin): built-in figures only\n\n");
    printf("%7s  %-4s %13s   %s\n", "n", "kind", "builtin [us]", "built-in radices");
#endif
    for (i = 0; i < NSIZES; i++) {
        const size_t n = sizes[i];
        fw_complex *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
        double *xr = malloc(n * sizeof *xr);
        fw_fft_builtin *pb = fw_fft_builtin_plan_new(n, NULL);
        fw_complex *sb = pb ? malloc(fw_fft_builtin_scratch_size(pb) * sizeof *sb) : NULL;
        size_t rad[64], nr;
        char radtxt[256];
        int len = 0;
#ifdef FW_FFT_FFTW
        fw_fft_fftw *pf = fw_fft_fftw_plan_new(n, NULL);
        fw_complex *sf = pf ? malloc(fw_fft_fftw_scratch_size(pf) * sizeof *sf) : NULL;
        if (!pf || !sf) {
            fprintf(stderr, "bench_fft: out of memory\n");
            return 1;
        }
#endif
        if (!x || !y || !xr || !pb || !sb) {
            fprintf(stderr, "bench_fft: out of memory\n");
            return 1;
        }
        for (j = 0; j < n; j++) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            x[j].re = (double)(s >> 11) / 9007199254740992.0 - 0.5;
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            x[j].im = (double)(s >> 11) / 9007199254740992.0 - 0.5;
            xr[j] = x[j].re;
        }
        nr = fw_fft_builtin_factors(pb, rad, 64);
        radtxt[0] = '\0';
        for (k = 0; k < nr && k < 64 && len < 200; k++)
            len += snprintf(radtxt + len, sizeof radtxt - (size_t)len, "%s%zu%s", k ? "x" : "",
                            rad[k], rad[k] > FW_FFT_BUILTIN_GENERIC_MAX ? "(B)" : "");
        for (k = 0; k < 2; k++) {
            job jb;
            jb.run = k == 0 ? bi_c2c : bi_r2c;
            jb.plan = pb;
            jb.in = k == 0 ? (const void *)x : (const void *)xr;
            jb.out = y;
            jb.scratch = sb;
            t_bi[i][k] = median_time(&jb);
#ifdef FW_FFT_FFTW
            {
                job jf = jb;
                fftw_complex *a = fftw_malloc(n * sizeof *a), *b = fftw_malloc(n * sizeof *b);
                fftw_plan ps;
                jf.run = k == 0 ? fw_c2c : fw_r2c;
                jf.plan = pf;
                jf.scratch = sf;
                t_fw[i][k] = median_time(&jf);
                if (!a || !b) {
                    fprintf(stderr, "bench_fft: out of memory\n");
                    return 1;
                }
                ps = k == 0 ? fftw_plan_dft_1d((int)n, a, b, FFTW_FORWARD, FFTW_ESTIMATE)
                            : fftw_plan_dft_r2c_1d((int)n, (double *)a, b, FFTW_ESTIMATE);
                if (!ps) {
                    fprintf(stderr, "bench_fft: FFTW planning failed\n");
                    return 1;
                }
                for (j = 0; j < n; j++) {
                    a[j][0] = x[j].re;
                    a[j][1] = x[j].im;
                }
                if (k == 1)
                    for (j = 0; j < n; j++) ((double *)a)[j] = xr[j];
                jf.run = simd_run;
                jf.plan = ps;
                t_simd[i][k] = median_time(&jf);
                fftw_destroy_plan(ps);
                fftw_free(a);
                fftw_free(b);
            }
            printf("%7zu  %-4s %10.2f %13.2f %8.2f %15.2f %11.2f   %s\n", n, k == 0 ? "c2c" : "r2c",
                   1e6 * t_fw[i][k], 1e6 * t_bi[i][k], t_bi[i][k] / t_fw[i][k],
                   1e6 * t_simd[i][k], t_bi[i][k] / t_simd[i][k], radtxt);
#else
            t_fw[i][k] = t_simd[i][k] = 0.0;
            printf("%7zu  %-4s %13.2f   %s\n", n, k == 0 ? "c2c" : "r2c", 1e6 * t_bi[i][k], radtxt);
#endif
            fflush(stdout);
        }
        free(x);
        free(y);
        free(xr);
        free(sb);
        fw_fft_builtin_plan_free(pb);
#ifdef FW_FFT_FFTW
        free(sf);
        fw_fft_fftw_plan_free(pf);
#endif
    }
#ifdef FW_FFT_FFTW
    printf("\n");
    for (i = 0; i < NSIZES; i++) {
        const size_t n = sizes[i];
        double goal = is_pow2(n) ? 3.0 : n == 8198 ? 5.0 : 0.0;
        if (goal == 0.0) continue;
        for (k = 0; k < 2; k++) {
            double r = t_bi[i][k] / t_fw[i][k];
            printf("goal: built-in within %.0fx of FFTW, %s n=%zu: ratio %.2f  %s"
                   "  (vs fftw-simd %.2f)\n", goal, k == 0 ? "c2c" : "r2c", n, r,
                   r <= goal ? "met" : "NOT MET", t_bi[i][k] / t_simd[i][k]);
        }
    }
#else
    (void)t_fw;
    (void)t_simd;
    (void)is_pow2;
#endif
    return 0;
}
